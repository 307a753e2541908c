// Three-solution convergence study: ITTC 7.5-03-01-01, Roache GCI, Celik et al. (2008).
// Formulas and sources: docs/verification.md, docs/standards.md §7.
#include "shipfit/verification/convergence.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "shipfit/core/error.h"
#include "shipfit/core/text.h"

namespace shipfit {

std::string ConvergenceTypeToString(ConvergenceType type) {
  return EnumToString(kConvergenceTypeTable, type);
}

bool StringToConvergenceType(const std::string& name, ConvergenceType* type) {
  return EnumFromString(kConvergenceTypeTable, name, type);
}

std::vector<std::string> ConvergenceTypeNames() { return EnumNames(kConvergenceTypeTable); }

std::string OrderMethodToString(OrderMethod method) {
  return EnumToString(kOrderMethodTable, method);
}

bool ConvergenceOptions::IsValid(std::string* why) const {
  auto fail = [why](const std::string& reason) {
    if (why != nullptr) *why = reason;
    return false;
  };
  if (!std::isfinite(safety_factor) || safety_factor < 1.0) {
    return fail("safety factor Fs = " + FormatDouble(safety_factor) +
                " must be a finite number >= 1");
  }
  if (!std::isfinite(formal_order) || formal_order <= 0.0) {
    return fail("formal order p_th = " + FormatDouble(formal_order) +
                " must be a finite number > 0");
  }
  if (!(order_tolerance > 0.0 && order_tolerance <= 1e-3)) {
    return fail("order tolerance = " + FormatDouble(order_tolerance) + " must be in (0, 1e-3]");
  }
  if (max_order_iterations < 1) {
    return fail("max_order_iterations = " + std::to_string(max_order_iterations) + " must be >= 1");
  }
  return true;
}

namespace {

// ln(e^x − 1) for x > 0, without overflow for large x and without cancellation for small x.
double LogExpm1(double x) {
  return x > 30.0 ? x + std::log1p(-std::exp(-x)) : std::log(std::expm1(x));
}

// r^p − 1, accurate for r^p near 1.
double PowMinusOne(double r, double p) { return std::expm1(p * std::log(r)); }

// The observed order of an error model S_i = T + C·h_i^p, from ratio = ε32/ε21 > 0 (monotonic
// behaviour) and the refinement ratios. The model gives
//   ratio = m(p) = r21^p·(r32^p − 1)/(r21^p − 1),
// i.e. Celik's p = |ln(ε32/ε21) + q(p)|/ln r21, q(p) = ln[(r21^p − 1)/(r32^p − 1)] (s = +1).
// m is strictly increasing on p > 0 with m(0+) = ln r32/ln r21, so a positive order exists iff
// ratio > ln r32/ln r21, and it is unique; that is checked first. Celik's absolute value keeps
// the iteration at positive p when the first iterate (q = 0) overshoots, but a fixed point with
// a negative bracket solves the mirrored equation, not the model: such a result, like an
// iteration that does not settle, falls back to bisection on the same monotone equation.
struct OrderSolution {
  double p = ConvergenceStudy::kAbsent;
  OrderMethod method = OrderMethod::kNone;
  int iterations = 0;
  std::string failure;  // why no order, when p is absent
};

OrderSolution SolveObservedOrder(double ratio, double r21, double r32,
                                 const ConvergenceOptions& options) {
  OrderSolution out;
  const double log_ratio = std::log(ratio);
  const double log_r21 = std::log(r21);
  const double log_r32 = std::log(r32);

  if (r21 == r32) {
    // Constant ratio: q(p) = 0 and p = ln(ε32/ε21)/ln r, positive because ratio = 1/R > 1.
    out.p = log_ratio / log_r21;
    out.method = OrderMethod::kClosedForm;
    if (!(std::isfinite(out.p) && out.p > 0.0)) {
      out.p = ConvergenceStudy::kAbsent;
      out.method = OrderMethod::kNone;
      out.failure = "no positive observed order: ln(epsilon32/epsilon21) <= 0";
    }
    return out;
  }

  if (!(log_ratio > std::log(log_r32 / log_r21))) {
    out.failure =
        "no positive observed order exists for epsilon32/epsilon21 = " + FormatDouble(ratio) +
        " with r21 = " + FormatDouble(r21) + " and r32 = " + FormatDouble(r32) +
        " (needs epsilon32/epsilon21 > ln r32/ln r21 = " + FormatDouble(log_r32 / log_r21) + ")";
    return out;
  }

  // f(p) = ln m(p) − ln ratio: increasing, with a single root on p > 0.
  auto f = [&](double p) {
    return p * log_r21 + LogExpm1(p * log_r32) - LogExpm1(p * log_r21) - log_ratio;
  };

  // Celik et al. (2008): fixed-point iteration starting from q = 0.
  double p = log_ratio / log_r21;
  for (int k = 1; k <= options.max_order_iterations && std::isfinite(p) && p > 0.0; ++k) {
    const double bracket = log_ratio + LogExpm1(p * log_r21) - LogExpm1(p * log_r32);
    const double next = std::fabs(bracket) / log_r21;
    if (std::isfinite(next) && next > 0.0 &&
        std::fabs(next - p) <= options.order_tolerance * next) {
      if (bracket > 0.0) {
        out.p = next;
        out.method = OrderMethod::kFixedPoint;
        out.iterations = k;
        return out;
      }
      break;  // the mirrored root: not a solution of the error model
    }
    p = next;
  }

  // The iteration does not contract when r32 is much larger than r21 (|g'(p)| > 1), or it found
  // the mirrored root; solve the same monotone equation by bisection. f(0+) < 0 by the existence
  // check above.
  double lo = 0.0;
  double hi = std::max(1.0, std::fabs(log_ratio / log_r21));
  int iterations = 0;
  while (f(hi) <= 0.0) {
    lo = hi;
    hi *= 2.0;
    if (++iterations > 2000 || !std::isfinite(hi)) {
      out.failure = "observed order could not be bracketed";
      return out;
    }
  }
  while (hi - lo > options.order_tolerance * hi) {
    const double mid = 0.5 * (lo + hi);
    if (mid <= lo || mid >= hi) break;  // no representable point left between them
    if (f(mid) > 0.0) {
      hi = mid;
    } else {
      lo = mid;
    }
    ++iterations;
  }
  out.p = 0.5 * (lo + hi);
  out.method = OrderMethod::kBisection;
  out.iterations = iterations;
  return out;
}

void RequireFinite(double value, const char* what) {
  if (!std::isfinite(value)) {
    throw InputError(std::string(what) + " is not a finite number (" + FormatDouble(value) + ")");
  }
}

void RequireRefining(double r, const char* name, const char* definition) {
  RequireFinite(r, name);
  if (!(r > 1.0)) {
    throw InputError(std::string("refinement ratio ") + name + " = " + FormatDouble(r) +
                     " must be > 1 (" + definition + "; solutions are given fine, medium, coarse)");
  }
}

// Fills the Richardson, GCI and ITTC quantities of a monotonically converging study with order p.
void FillMonotonic(ConvergenceStudy* s) {
  const double p = s->p;
  const double fs = s->safety_factor;
  const double r21_p_minus_1 = PowMinusOne(s->r21, p);  // r21^p − 1 > 0
  const double r21_p = r21_p_minus_1 + 1.0;
  const double r32_p_minus_1 = PowMinusOne(s->r32, p);

  // Richardson extrapolation: δ*_RE = ε21/(r21^p − 1); φ_ext21 = S_C = S1 − δ*_RE, the same
  // number as Celik's (r21^p·φ1 − φ2)/(r21^p − 1) written without the cancellation.
  s->richardson_error = s->epsilon21 / r21_p_minus_1;
  s->corrected = s->fine - s->richardson_error;
  s->extrapolated = s->corrected;

  // Relative errors and GCIs (Roache; Celik et al. 2008), only where the divisor is non-zero.
  if (s->fine != 0.0) {
    s->gci_fine21 = fs * s->e_a21 / r21_p_minus_1;
    s->gci_coarse21 = fs * s->e_a21 * r21_p / r21_p_minus_1;
  }
  if (s->extrapolated != 0.0) {
    s->e_ext21 = std::fabs((s->extrapolated - s->fine) / s->extrapolated);
  }
  if (s->medium != 0.0) {
    const double e_a32 = std::fabs(s->epsilon32 / s->medium);
    s->gci_medium32 = fs * e_a32 / r32_p_minus_1;
    if (s->fine != 0.0 && s->gci_fine21 > 0.0) {
      s->asymptotic_ratio = s->gci_medium32 / (r21_p * s->gci_fine21);
    }
  }

  // ITTC 7.5-03-01-01 correction-factor variant (Stern et al. 2001, 2006).
  const double abs_delta = std::fabs(s->richardson_error);
  s->correction_factor = r21_p_minus_1 / PowMinusOne(s->r21, s->formal_order);
  const double one_minus_c = 1.0 - s->correction_factor;
  const double abs_one_minus_c = std::fabs(one_minus_c);
  s->u_correction_factor = abs_one_minus_c < 0.125
                               ? (9.6 * one_minus_c * one_minus_c + 1.1) * abs_delta
                               : (2.0 * abs_one_minus_c + 1.0) * abs_delta;
  s->u_c_correction_factor = abs_one_minus_c < 0.25
                                 ? (2.4 * one_minus_c * one_minus_c + 0.1) * abs_delta
                                 : abs_one_minus_c * abs_delta;

  // Factor-of-safety variant (Xing & Stern 2010), P = p/p_th > 0 here.
  const double order_ratio = p / s->formal_order;
  s->order_ratio = order_ratio;
  s->u_factor_of_safety = order_ratio <= 1.0
                              ? (1.6 * order_ratio + 2.45 * (1.0 - order_ratio)) * abs_delta
                              : (1.6 * order_ratio + 14.8 * (order_ratio - 1.0)) * abs_delta;

  // The GCI as an absolute uncertainty of S1.
  s->u_gci = fs * abs_delta;

  std::vector<std::string> notes;
  if (s->fine == 0.0) notes.push_back("S1 = 0: e_a21 and GCI_fine21 are undefined");
  if (s->medium == 0.0) notes.push_back("S2 = 0: GCI_medium32 is undefined");
  if (s->extrapolated == 0.0) notes.push_back("phi_ext21 = 0: e_ext21 is undefined");
  for (std::size_t i = 0; i < notes.size(); ++i) {
    s->message += (i > 0 ? "; " : "") + notes[i];
  }
}

std::string Number(double value) {
  if (std::isnan(value)) return "-";
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "%.7g", value);
  return buffer;
}

std::string Percent(double fraction) {
  return std::isnan(fraction) ? "-" : Number(100.0 * fraction) + " %";
}

Json NumberOrNull(double value) { return std::isfinite(value) ? Json(value) : Json(); }

Json PercentOrNull(double fraction) {
  return std::isfinite(fraction) ? Json(100.0 * fraction) : Json();
}

}  // namespace

bool ConvergenceStudy::HasEstimate() const {
  return (type == ConvergenceType::kMonotonic && std::isfinite(p)) ||
         type == ConvergenceType::kOscillatory;
}

std::string ConvergenceStudy::BriefReport() const {
  std::string out;
  switch (type) {
    case ConvergenceType::kMonotonic:
      out = "monotonic convergence: R = " + Number(convergence_ratio);
      if (std::isfinite(p)) {
        out += ", p = " + Number(p) + ", GCI_fine = " + Percent(gci_fine21) +
               ", delta*_RE = " + Number(richardson_error);
      }
      break;
    case ConvergenceType::kOscillatory:
      out = "oscillatory convergence: R = " + Number(convergence_ratio) +
            ", U = " + Number(u_oscillatory);
      break;
    case ConvergenceType::kDivergent:
      out = "divergent: R = " + Number(convergence_ratio);  // the message names the kind
      break;
    case ConvergenceType::kNotAssessable:
      out = "not assessable";
      break;
  }
  if (!message.empty()) out += " (" + message + ")";
  return out;
}

std::string ConvergenceStudy::FullReport() const {
  std::string out = "Convergence study (ITTC 7.5-03-01-01, Roache GCI, Celik et al. 2008)\n";
  auto row = [&out](const std::string& name, const std::string& value) {
    char buffer[160];
    std::snprintf(buffer, sizeof(buffer), "  %-34s %s\n", name.c_str(), value.c_str());
    out += buffer;
  };
  std::string convergence = ConvergenceTypeToString(type);
  if (type == ConvergenceType::kDivergent) {
    convergence += oscillatory_divergence ? " (oscillatory, R < -1)" : " (monotonic, R > 1)";
  }
  row("S1 (fine)", Number(fine));
  row("S2 (medium)", Number(medium));
  row("S3 (coarse)", Number(coarse));
  row("r21 = h2/h1", Number(r21));
  row("r32 = h3/h2", Number(r32));
  row("Fs (safety factor)", Number(safety_factor));
  row("p_th (formal order)", Number(formal_order));
  row("epsilon21 = S2 - S1", Number(epsilon21));
  row("epsilon32 = S3 - S2", Number(epsilon32));
  row("R = epsilon21/epsilon32", Number(convergence_ratio));
  row("convergence", convergence);
  row("p (observed order)", Number(p) + (order_method == OrderMethod::kNone
                                             ? ""
                                             : "  (" + OrderMethodToString(order_method) + ")"));
  row("phi_ext21 (extrapolated)", Number(extrapolated));
  row("e_a21", Percent(e_a21));
  row("e_ext21", Percent(e_ext21));
  row("GCI_fine21", Percent(gci_fine21));
  row("GCI_coarse21", Percent(gci_coarse21));
  row("GCI_medium32 (GCI_fine23)", Percent(gci_medium32));
  row("GCI_23/(r21^p GCI_12) (info only)", Number(asymptotic_ratio));
  row("delta*_RE (Richardson error)", Number(richardson_error));
  row("S_C = S1 - delta*_RE", Number(corrected));
  row("C (correction factor)", Number(correction_factor));
  row("U (correction factor)", Number(u_correction_factor));
  row("U_c (correction factor)", Number(u_c_correction_factor));
  row("P = p/p_th", Number(order_ratio));
  row("U (factor of safety)", Number(u_factor_of_safety));
  row("U_GCI = Fs |delta*_RE|", Number(u_gci));
  row("U (oscillatory, half range)", Number(u_oscillatory));
  if (!message.empty()) out += "  note: " + message + "\n";
  return out;
}

bool AssessConvergence(double fine, double medium, double coarse, double r21, double r32,
                       const ConvergenceOptions& options, ConvergenceStudy* study) {
  SHIPFIT_CHECK(study != nullptr);
  std::string why;
  if (!options.IsValid(&why)) throw InputError("invalid convergence options: " + why);
  RequireFinite(fine, "fine solution S1");
  RequireFinite(medium, "medium solution S2");
  RequireFinite(coarse, "coarse solution S3");
  RequireRefining(r21, "r21", "r21 = h2/h1");
  RequireRefining(r32, "r32", "r32 = h3/h2");

  ConvergenceStudy s;
  s.fine = fine;
  s.medium = medium;
  s.coarse = coarse;
  s.r21 = r21;
  s.r32 = r32;
  s.safety_factor = options.safety_factor;
  s.formal_order = options.formal_order;
  s.epsilon21 = medium - fine;
  s.epsilon32 = coarse - medium;
  if (fine != 0.0) s.e_a21 = std::fabs(s.epsilon21 / fine);

  // Classification by R = ε21/ε32 (ITTC); the degenerate cases first, so nothing divides by 0.
  if (!std::isfinite(s.epsilon21) || !std::isfinite(s.epsilon32)) {
    s.type = ConvergenceType::kNotAssessable;
    s.message = "the differences between the solutions overflow";
  } else if (s.epsilon32 == 0.0) {
    s.type = ConvergenceType::kNotAssessable;
    s.message =
        s.epsilon21 == 0.0
            ? "the three solutions are identical (epsilon21 = epsilon32 = 0): R is undefined"
            : "S3 = S2 (epsilon32 = 0): R = epsilon21/epsilon32 is undefined";
  } else {
    const double ratio = s.epsilon21 / s.epsilon32;  // R
    s.convergence_ratio = ratio;
    if (ratio == 0.0) {
      s.type = ConvergenceType::kNotAssessable;
      s.message = "S2 = S1 (epsilon21 = 0): R = 0";
    } else if (std::fabs(ratio) == 1.0) {
      s.type = ConvergenceType::kNotAssessable;
      s.message = "|R| = 1: the solution changes by the same amount at each refinement";
    } else if (ratio > 0.0 && ratio < 1.0) {
      s.type = ConvergenceType::kMonotonic;
    } else if (ratio < 0.0 && ratio > -1.0) {
      s.type = ConvergenceType::kOscillatory;
    } else {
      s.type = ConvergenceType::kDivergent;
      s.oscillatory_divergence = ratio < 0.0;
      s.message = std::string(s.oscillatory_divergence ? "oscillatory divergence (R < -1)"
                                                       : "monotonic divergence (R > 1)") +
                  ": no uncertainty estimate";
      // The R bands assume a constant ratio. With r32 < r21 a converging power law can have
      // 1 < R < ln r21/ln r32; say so rather than reclassify (docs/verification.md).
      const double threshold = std::log(r21) / std::log(r32);
      if (!s.oscillatory_divergence && r21 != r32 && ratio < threshold) {
        s.message +=
            "; note: with r21 != r32 a positive observed order exists for R < ln r21/ln r32 = " +
            FormatDouble(threshold) + ", but the classification by R assumes a constant ratio";
      }
    }
  }

  if (s.type == ConvergenceType::kMonotonic) {
    const OrderSolution order = SolveObservedOrder(s.epsilon32 / s.epsilon21, r21, r32, options);
    s.order_method = order.method;
    s.order_iterations = order.iterations;
    if (std::isfinite(order.p)) {
      s.p = order.p;
      FillMonotonic(&s);
    } else {
      s.message = order.failure + ": no uncertainty estimate";
    }
  } else if (s.type == ConvergenceType::kOscillatory) {
    const double upper = std::max({fine, medium, coarse});
    const double lower = std::min({fine, medium, coarse});
    s.u_oscillatory = 0.5 * (upper - lower);
  }

  *study = s;
  return study->HasEstimate();
}

bool AssessSteps(double h1, double h2, double h3, double s1, double s2, double s3,
                 const ConvergenceOptions& options, ConvergenceStudy* study) {
  RequireFinite(h1, "step h1");
  RequireFinite(h2, "step h2");
  RequireFinite(h3, "step h3");
  if (!(h1 > 0.0 && h1 < h2 && h2 < h3)) {
    throw InputError(
        "steps do not refine: need 0 < h1 < h2 < h3 (fine, medium, coarse), got h1 = " +
        FormatDouble(h1) + ", h2 = " + FormatDouble(h2) + ", h3 = " + FormatDouble(h3));
  }
  return AssessConvergence(s1, s2, s3, h2 / h1, h3 / h2, options, study);
}

Json ToJson(const ConvergenceStudy& s) {
  Json j = Json::Object();
  j.Set("fine", NumberOrNull(s.fine));
  j.Set("medium", NumberOrNull(s.medium));
  j.Set("coarse", NumberOrNull(s.coarse));
  j.Set("r21", NumberOrNull(s.r21));
  j.Set("r32", NumberOrNull(s.r32));
  j.Set("fs", NumberOrNull(s.safety_factor));
  j.Set("formal_order", NumberOrNull(s.formal_order));
  j.Set("epsilon21", NumberOrNull(s.epsilon21));
  j.Set("epsilon32", NumberOrNull(s.epsilon32));
  j.Set("R", NumberOrNull(s.convergence_ratio));
  j.Set("convergence", ConvergenceTypeToString(s.type));
  j.Set("divergence", s.type == ConvergenceType::kDivergent
                          ? Json(s.oscillatory_divergence ? "oscillatory" : "monotonic")
                          : Json());
  j.Set("has_estimate", s.HasEstimate());
  j.Set("p", NumberOrNull(s.p));
  j.Set("order_method", OrderMethodToString(s.order_method));
  j.Set("order_iterations", s.order_iterations);
  j.Set("extrapolated", NumberOrNull(s.extrapolated));
  j.Set("e_a_percent", PercentOrNull(s.e_a21));
  j.Set("e_ext_percent", PercentOrNull(s.e_ext21));
  j.Set("gci_fine_percent", PercentOrNull(s.gci_fine21));
  j.Set("gci_coarse_percent", PercentOrNull(s.gci_coarse21));
  j.Set("gci_medium_percent", PercentOrNull(s.gci_medium32));
  j.Set("asymptotic_ratio", NumberOrNull(s.asymptotic_ratio));
  j.Set("richardson_error", NumberOrNull(s.richardson_error));
  j.Set("corrected", NumberOrNull(s.corrected));
  j.Set("correction_factor", NumberOrNull(s.correction_factor));
  j.Set("U_correction_factor", NumberOrNull(s.u_correction_factor));
  j.Set("Uc_correction_factor", NumberOrNull(s.u_c_correction_factor));
  j.Set("order_ratio", NumberOrNull(s.order_ratio));
  j.Set("U_factor_of_safety", NumberOrNull(s.u_factor_of_safety));
  j.Set("U_gci", NumberOrNull(s.u_gci));
  j.Set("U_oscillatory", NumberOrNull(s.u_oscillatory));
  j.Set("message", s.message.empty() ? Json() : Json(s.message));
  return j;
}

}  // namespace shipfit
