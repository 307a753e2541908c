// Convergence of three systematically refined solutions: the numerical-uncertainty estimate of
// ITTC 7.5-03-01-01 (Rev 03, 2017; Stern et al. 2001, Xing & Stern 2010), Roache's grid
// convergence index (GCI) and the procedure of Celik et al. (2008), JFE 130(7):078001.
// Definitions, sources and JSON keys: docs/verification.md and docs/standards.md §7.
//
// shipfit applies it to time-step convergence (U_T): a characteristic S is computed at three
// steps h1 < h2 < h3 (fine, medium, coarse), typically h, r·h, r²·h with r = 2 or √2. With
// ε21 = S2 − S1, ε32 = S3 − S2 and R = ε21/ε32:
//
//   0 < R < 1    monotonic convergence:   observed order p, Richardson extrapolation, GCI, ITTC
//                                         correction-factor and factor-of-safety uncertainties
//  −1 < R < 0    oscillatory convergence: U = (S_U − S_L)/2, half the range of the solutions
//   |R| > 1      divergence (monotonic for R > 1, oscillatory for R < −1): no estimate
//   R = 0, ε32 = 0, |R| = 1               not assessable (shipfit never divides by zero)
//
// Worked example (Roache's NPARC example, test vector T2):
//
//   shipfit::ConvergenceOptions options;          // Fs = 1.25, p_th = 4
//   options.formal_order = 2.0;                   // a second-order discretisation
//   shipfit::ConvergenceStudy study;
//   if (shipfit::AssessConvergence(0.970500, 0.968540, 0.961780, 2.0, 2.0, options, &study)) {
//     // study.p = 1.786170, study.extrapolated = 0.971300, study.gci_fine21 = 0.001031
//   }
//   std::string text = shipfit::ToJson(study).Dump();
//
// Common mistakes:
//  - Passing the solutions coarse first. The fine solution (smallest step) is S1, and the
//    refinement ratios are r21 = h2/h1 > 1 and r32 = h3/h2 > 1. AssessSteps() takes the steps
//    themselves and computes the ratios.
//  - Rounding a ratio. Celik's T1 example has r32 = √(8000/4500) = 4/3; using 1.333 moves p in
//    the third decimal. Compute ratios from the steps or cell counts.
//  - Reading relative quantities as percent. e_a21, e_ext21, gci_fine21 and gci_medium32 are
//    fractions (0.015 = 1.5 %); the JSON keys ending in _percent are 100 times them.
//  - Classifying by R when r21 and r32 differ a lot. The R bands above assume (near) constant r,
//    as ITTC does; with very different ratios a positive order may not exist even for 0 < R < 1,
//    in which case the study says so in `message`.
//  - Gating on the asymptotic ratio GCI_23/(r21^p·GCI_12). With one triplet it reduces to
//    S1/S2 and carries no independent information: it is reported, never tested.
#ifndef SHIPFIT_VERIFICATION_CONVERGENCE_H_
#define SHIPFIT_VERIFICATION_CONVERGENCE_H_

#include <limits>
#include <string>
#include <vector>

#include "shipfit/core/enum_table.h"
#include "shipfit/core/json.h"

namespace shipfit {

// How the three solutions behave as the step is refined, classified by R = ε21/ε32.
enum class ConvergenceType {
  kMonotonic,      // 0 < R < 1
  kOscillatory,    // −1 < R < 0
  kDivergent,      // |R| > 1; ConvergenceStudy::oscillatory_divergence tells R < −1 from R > 1
  kNotAssessable,  // R = 0 (ε21 = 0), ε32 = 0, or |R| = 1
};

inline constexpr EnumEntry<ConvergenceType> kConvergenceTypeTable[] = {
    {ConvergenceType::kMonotonic, "monotonic"},
    {ConvergenceType::kOscillatory, "oscillatory"},
    {ConvergenceType::kDivergent, "divergent"},
    {ConvergenceType::kNotAssessable, "not_assessable"},
};

std::string ConvergenceTypeToString(ConvergenceType type);
// False (and *type untouched) when `name` is not in kConvergenceTypeTable.
bool StringToConvergenceType(const std::string& name, ConvergenceType* type);
std::vector<std::string> ConvergenceTypeNames();

// How the observed order p was obtained.
enum class OrderMethod {
  kNone,        // p not computed (no monotonic convergence, or no positive order exists)
  kClosedForm,  // r21 = r32: p = ln(ε32/ε21)/ln r
  kFixedPoint,  // Celik et al. (2008) fixed-point iteration on q(p)
  kBisection,   // the fixed-point iteration did not settle; same equation solved by bisection
};

inline constexpr EnumEntry<OrderMethod> kOrderMethodTable[] = {
    {OrderMethod::kNone, "none"},
    {OrderMethod::kClosedForm, "closed_form"},
    {OrderMethod::kFixedPoint, "fixed_point"},
    {OrderMethod::kBisection, "bisection"},
};

std::string OrderMethodToString(OrderMethod method);

struct ConvergenceOptions {
  // Fs of the GCI (Roache): 1.25 with three solutions and an observed order, which is always the
  // case here. Raise to 3 for Roache's two-solution conservatism. Must be >= 1.
  double safety_factor = 1.25;
  // p_th, the formal order of the scheme, used by the ITTC correction factor C and by the factor
  // of safety P = p/p_th. 4 for RK4; use 2 when characteristics come from linearly interpolated
  // crossings (docs/standards.md §7). Must be > 0.
  double formal_order = 4.0;
  // Celik's fixed-point iteration for p (r21 != r32) stops when two iterates differ by at most
  // order_tolerance·p. Lower only if you need p beyond ~1e-12 relative; must be in (0, 1e-3].
  double order_tolerance = 1e-14;
  // Iterations allowed before falling back to bisection on the same equation (the fixed point
  // contracts slowly, or not at all, when r32 is much larger than r21). Must be >= 1.
  int max_order_iterations = 500;

  // True when every field is usable; otherwise false with the reason in *why (may be null).
  bool IsValid(std::string* why) const;
};

// The result of one three-solution study. Quantities that do not exist for the convergence type
// are NaN (null in JSON). Relative quantities are fractions, not percent.
struct ConvergenceStudy {
  static constexpr double kAbsent = std::numeric_limits<double>::quiet_NaN();

  // Inputs, as given.
  double fine = kAbsent;           // S1, smallest step
  double medium = kAbsent;         // S2
  double coarse = kAbsent;         // S3, largest step
  double r21 = kAbsent;            // h2/h1 > 1
  double r32 = kAbsent;            // h3/h2 > 1
  double safety_factor = kAbsent;  // Fs
  double formal_order = kAbsent;   // p_th

  // Classification (always filled once the inputs are valid).
  double epsilon21 = kAbsent;          // S2 − S1
  double epsilon32 = kAbsent;          // S3 − S2
  double convergence_ratio = kAbsent;  // R = ε21/ε32; NaN when ε32 = 0
  ConvergenceType type = ConvergenceType::kNotAssessable;
  bool oscillatory_divergence = false;  // divergent with R < −1 (false for R > 1)

  // Order and Richardson extrapolation (Celik et al. 2008; Roache): monotonic convergence only.
  double p = kAbsent;  // observed order
  OrderMethod order_method = OrderMethod::kNone;
  int order_iterations = 0;       // fixed-point or bisection iterations used (0: closed form)
  double extrapolated = kAbsent;  // φ_ext21 = (r21^p·S1 − S2)/(r21^p − 1)
  double e_a21 = kAbsent;         // |(S1 − S2)/S1|, any type with S1 != 0
  double e_ext21 = kAbsent;       // |(φ_ext21 − S1)/φ_ext21|
  double gci_fine21 = kAbsent;    // Fs·e_a21/(r21^p − 1), relative to S1
  double gci_coarse21 = kAbsent;  // Fs·e_a21·r21^p/(r21^p − 1), Roache's GCI_coarse12
  double gci_medium32 = kAbsent;  // Fs·e_a32/(r32^p − 1), e_a32 = |(S2 − S3)/S2| (GCI_fine23)
  double asymptotic_ratio = kAbsent;  // GCI_23/(r21^p·GCI_12); reported only, ~S1/S2

  // ITTC 7.5-03-01-01 estimates for S1 (absolute, in the unit of S): monotonic convergence only.
  double richardson_error = kAbsent;       // δ*_RE = ε21/(r21^p − 1)
  double corrected = kAbsent;              // S_C = S1 − δ*_RE
  double correction_factor = kAbsent;      // C = (r21^p − 1)/(r21^p_th − 1)
  double u_correction_factor = kAbsent;    // U of the correction-factor variant
  double u_c_correction_factor = kAbsent;  // U_c, uncertainty of the corrected solution S_C
  double order_ratio = kAbsent;            // P = p/p_th
  double u_factor_of_safety = kAbsent;     // U of the factor-of-safety variant (Xing & Stern)
  double u_gci = kAbsent;                  // Fs·|δ*_RE| = GCI_fine21·|S1|, also for S1 = 0

  // Oscillatory convergence only: U = (S_U − S_L)/2 over the three solutions.
  double u_oscillatory = kAbsent;

  // Why an estimate is missing or limited (divergence, not assessable, no positive order, S1 = 0);
  // empty for a complete monotonic or oscillatory study.
  std::string message;

  // True when an uncertainty estimate exists: monotonic convergence with an observed order, or
  // oscillatory convergence.
  bool HasEstimate() const;
  // One line, e.g. "monotonic convergence: R = 0.2899408, p = 1.78617, GCI_fine = 0.1030826 %,
  // delta*_RE = -0.0008003333", followed by the message in parentheses when there is one.
  std::string BriefReport() const;
  // A readable multi-line table of inputs and every quantity ("-" for absent ones).
  std::string FullReport() const;
};

// Assesses three solutions by their refinement ratios.
// @param[in] fine, medium, coarse  S1, S2, S3 (finite), fine = smallest step or cell size.
// @param[in] r21, r32  refinement ratios h2/h1 and h3/h2, finite and > 1.
// @param[out] study  overwritten with the full study.
// @return study->HasEstimate().
// @throws InputError on a non-finite value, a ratio <= 1, or options that are not IsValid().
bool AssessConvergence(double fine, double medium, double coarse, double r21, double r32,
                       const ConvergenceOptions& options, ConvergenceStudy* study);

// Same, from the steps themselves (e.g. the three RK4 steps of `shipfit verify`):
// r21 = h2/h1, r32 = h3/h2. s1, s2, s3 are the solutions at h1, h2, h3.
// @pre  0 < h1 < h2 < h3, all finite; otherwise InputError ("steps do not refine").
bool AssessSteps(double h1, double h2, double h3, double s1, double s2, double s3,
                 const ConvergenceOptions& options, ConvergenceStudy* study);

// The study as a JSON object (docs/verification.md lists the keys). `convergence` is
// "monotonic", "oscillatory", "divergent" or "not_assessable"; relative quantities are written
// in percent (keys ending in _percent); absent quantities are null.
Json ToJson(const ConvergenceStudy& study);

}  // namespace shipfit

#endif  // SHIPFIT_VERIFICATION_CONVERGENCE_H_
