#include "shipfit/verification/convergence.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <tuple>

#include "shipfit/core/error.h"
#include "shipfit/core/json.h"

namespace shipfit {
namespace {

// A value printed with 6 decimals (docs/standards.md §8) is matched to half a unit in its last
// place.
constexpr double kSixDecimals = 5e-7;
// T3 states 1e-8 for the values it prints with 8 decimals.
constexpr double kT3Tolerance = 1e-8;
// Exact rational values computed in double: the inputs carry ~1e-16 relative rounding, amplified
// by the differences ε21, ε32 (~1e-3 of the solutions).
constexpr double kRationalTolerance = 1e-12;
// φ = T + C·h^p must return p and T to ~1e-12 (standards.md T4).
constexpr double kExactModelTolerance = 1e-12;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

ConvergenceStudy Assess(double s1, double s2, double s3, double r21, double r32,
                        const ConvergenceOptions& options = ConvergenceOptions()) {
  ConvergenceStudy study;
  AssessConvergence(s1, s2, s3, r21, r32, options, &study);
  return study;
}

// Every quantity that exists only for monotonic convergence with an observed order.
void ExpectNoMonotonicQuantities(const ConvergenceStudy& s) {
  EXPECT_TRUE(std::isnan(s.p));
  EXPECT_EQ(s.order_method, OrderMethod::kNone);
  EXPECT_TRUE(std::isnan(s.extrapolated));
  EXPECT_TRUE(std::isnan(s.e_ext21));
  EXPECT_TRUE(std::isnan(s.gci_fine21));
  EXPECT_TRUE(std::isnan(s.gci_coarse21));
  EXPECT_TRUE(std::isnan(s.gci_medium32));
  EXPECT_TRUE(std::isnan(s.asymptotic_ratio));
  EXPECT_TRUE(std::isnan(s.richardson_error));
  EXPECT_TRUE(std::isnan(s.corrected));
  EXPECT_TRUE(std::isnan(s.correction_factor));
  EXPECT_TRUE(std::isnan(s.u_correction_factor));
  EXPECT_TRUE(std::isnan(s.u_c_correction_factor));
  EXPECT_TRUE(std::isnan(s.order_ratio));
  EXPECT_TRUE(std::isnan(s.u_factor_of_safety));
  EXPECT_TRUE(std::isnan(s.u_gci));
}

TEST(ConvergenceType, TableRoundTripsEveryEntry) {
  for (const auto& entry : kConvergenceTypeTable) {
    ConvergenceType back = ConvergenceType::kMonotonic;
    EXPECT_EQ(ConvergenceTypeToString(entry.value), entry.name);
    ASSERT_TRUE(StringToConvergenceType(entry.name, &back));
    EXPECT_EQ(back, entry.value);
  }
  ConvergenceType unchanged = ConvergenceType::kDivergent;
  EXPECT_FALSE(StringToConvergenceType("converged", &unchanged));
  EXPECT_EQ(unchanged, ConvergenceType::kDivergent);
  EXPECT_EQ(ConvergenceTypeNames(),
            (std::vector<std::string>{"monotonic", "oscillatory", "divergent", "not_assessable"}));
}

TEST(ConvergenceOptions, DefaultsAreValidAndBadFieldsAreNamed) {
  ConvergenceOptions options;
  std::string why;
  EXPECT_TRUE(options.IsValid(&why));
  EXPECT_EQ(options.safety_factor, 1.25);
  EXPECT_EQ(options.formal_order, 4.0);

  options.safety_factor = 0.5;
  EXPECT_FALSE(options.IsValid(&why));
  EXPECT_NE(why.find("Fs"), std::string::npos) << why;
  EXPECT_FALSE(options.IsValid(nullptr));

  options = ConvergenceOptions();
  options.formal_order = 0.0;
  EXPECT_FALSE(options.IsValid(&why));
  EXPECT_NE(why.find("p_th"), std::string::npos) << why;

  options = ConvergenceOptions();
  options.max_order_iterations = 0;
  EXPECT_FALSE(options.IsValid(&why));
  options = ConvergenceOptions();
  options.order_tolerance = kNaN;
  EXPECT_FALSE(options.IsValid(&why));
}

// T1: Celik et al. (2008) Table 1, first column. The ratios come from the cell counts.
TEST(CelikT1, MatchesPublishedAndDoublePrecisionValues) {
  const double n1 = 18000.0, n2 = 8000.0, n3 = 4500.0;
  const double r21 = std::sqrt(n1 / n2);  // 2-D: h = (A/N)^(1/2)
  const double r32 = std::sqrt(n2 / n3);
  EXPECT_DOUBLE_EQ(r21, 1.5);
  EXPECT_DOUBLE_EQ(r32, 4.0 / 3.0);

  ConvergenceStudy s;
  EXPECT_TRUE(AssessConvergence(6.063, 5.972, 5.863, r21, r32, ConvergenceOptions(), &s));
  EXPECT_EQ(s.type, ConvergenceType::kMonotonic);
  EXPECT_EQ(s.order_method, OrderMethod::kFixedPoint);
  EXPECT_GT(s.order_iterations, 1);
  EXPECT_TRUE(s.message.empty()) << s.message;

  // Published (rounded) values with the stated tolerances.
  EXPECT_NEAR(s.p, 1.53, 0.005);
  EXPECT_NEAR(s.extrapolated, 6.1685, 6e-5);
  EXPECT_NEAR(100.0 * s.e_a21, 1.5, 0.05);
  EXPECT_NEAR(100.0 * s.e_ext21, 1.7, 0.05);
  EXPECT_NEAR(100.0 * s.gci_fine21, 2.2, 0.05);

  // Double-precision values (regression).
  EXPECT_NEAR(s.p, 1.533969, kSixDecimals);
  EXPECT_NEAR(s.extrapolated, 6.168496, kSixDecimals);
  EXPECT_NEAR(100.0 * s.e_a21, 1.500907, kSixDecimals);
  EXPECT_NEAR(100.0 * s.e_ext21, 1.710232, kSixDecimals);
  EXPECT_NEAR(100.0 * s.gci_fine21, 2.174987, kSixDecimals);
  EXPECT_NEAR(s.convergence_ratio, 0.834862, kSixDecimals);

  // The JSON percent keys are 100 times the fractions.
  const Json j = ToJson(s);
  EXPECT_EQ(j["convergence"].AsString(), "monotonic");
  EXPECT_DOUBLE_EQ(j["p"].AsNumber(), s.p);
  EXPECT_DOUBLE_EQ(j["extrapolated"].AsNumber(), s.extrapolated);
  EXPECT_DOUBLE_EQ(j["e_a_percent"].AsNumber(), 100.0 * s.e_a21);
  EXPECT_DOUBLE_EQ(j["e_ext_percent"].AsNumber(), 100.0 * s.e_ext21);
  EXPECT_DOUBLE_EQ(j["gci_fine_percent"].AsNumber(), 100.0 * s.gci_fine21);
  EXPECT_NEAR(j["gci_fine_percent"].AsNumber(), 2.174987, kSixDecimals);
}

TEST(CelikT1, StepsFromCellCountsGiveTheSameStudy) {
  const double h1 = 1.0 / std::sqrt(18000.0), h2 = 1.0 / std::sqrt(8000.0),
               h3 = 1.0 / std::sqrt(4500.0);
  ConvergenceStudy s;
  EXPECT_TRUE(AssessSteps(h1, h2, h3, 6.063, 5.972, 5.863, ConvergenceOptions(), &s));
  EXPECT_NEAR(s.r21, 1.5, 1e-14);
  EXPECT_NEAR(s.r32, 4.0 / 3.0, 1e-14);
  EXPECT_NEAR(s.p, 1.533969, kSixDecimals);
  EXPECT_NEAR(100.0 * s.gci_fine21, 2.174987, kSixDecimals);
}

TEST(CelikT1, RoundingTheRatioMovesTheOrder) {
  // The trap recorded in T1: r32 = 1.333 instead of 4/3 gives p = 1.5372.
  const ConvergenceStudy s = Assess(6.063, 5.972, 5.863, 1.5, 1.333);
  EXPECT_NEAR(s.p, 1.5372, 5e-5);
  EXPECT_GT(std::fabs(s.p - 1.533969), 0.003);
}

// T2: Roache's NASA NPARC example, constant r = 2, Fs = 1.25.
TEST(RoacheT2, FineAndCoarseGciOfBothPairs) {
  ConvergenceStudy s;
  EXPECT_TRUE(AssessConvergence(0.970500, 0.968540, 0.961780, 2.0, 2.0, ConvergenceOptions(), &s));
  EXPECT_EQ(s.type, ConvergenceType::kMonotonic);
  EXPECT_EQ(s.order_method, OrderMethod::kClosedForm);
  EXPECT_EQ(s.order_iterations, 0);
  EXPECT_NEAR(s.p, 1.786170, kSixDecimals);
  EXPECT_NEAR(s.extrapolated, 0.971300, kSixDecimals);
  EXPECT_NEAR(s.e_a21, 0.0020196, 5e-8);
  EXPECT_NEAR(s.e_ext21, 0.000824, kSixDecimals);
  EXPECT_NEAR(s.gci_fine21, 0.001031, kSixDecimals);
  EXPECT_NEAR(s.gci_coarse21, 0.003555, kSixDecimals);
  // Pair 23: GCI_fine23 is the GCI of the medium solution.
  EXPECT_NEAR(s.gci_medium32, 0.003562, kSixDecimals);
  const double e_a32 = std::fabs((0.968540 - 0.961780) / 0.968540);
  EXPECT_NEAR(e_a32, 0.0069796, 5e-8);
  EXPECT_NEAR(s.gci_medium32, 1.25 * e_a32 / (std::pow(2.0, s.p) - 1.0), 1e-15);
  // Reported only: GCI_23/(r^p·GCI_12) = f1/f2 for a single triplet.
  EXPECT_NEAR(s.asymptotic_ratio, 1.002024, kSixDecimals);
  EXPECT_NEAR(s.asymptotic_ratio, 0.970500 / 0.968540, 1e-13);

  const Json j = ToJson(s);
  EXPECT_NEAR(j["gci_fine_percent"].AsNumber(), 0.1031, 5e-5);
  EXPECT_NEAR(j["gci_medium_percent"].AsNumber(), 0.3562, 5e-5);
  EXPECT_DOUBLE_EQ(j["gci_medium_percent"].AsNumber(), 100.0 * s.gci_medium32);
  EXPECT_NEAR(j["e_a_percent"].AsNumber(), 0.20196, 5e-6);
}

// T3: ITTC correction factor and factor of safety on the T2 data, p_th = 2.
TEST(IttcT3, CorrectionFactorAndFactorOfSafety) {
  ConvergenceOptions options;
  options.formal_order = 2.0;
  const ConvergenceStudy s = Assess(0.970500, 0.968540, 0.961780, 2.0, 2.0, options);
  ASSERT_TRUE(s.HasEstimate());

  // Values printed with 8 decimals: the stated 1e-8.
  EXPECT_NEAR(s.richardson_error, -0.00080033, kT3Tolerance);
  EXPECT_NEAR(s.u_correction_factor, 0.00109433, kT3Tolerance);
  EXPECT_NEAR(s.u_c_correction_factor, 0.00014483, kT3Tolerance);
  EXPECT_NEAR(s.u_factor_of_safety, 0.00135327, kT3Tolerance);
  EXPECT_NEAR(s.u_gci, 0.00100042, kT3Tolerance);
  // Values printed with 6 decimals: half a unit in the last place.
  EXPECT_NEAR(s.convergence_ratio, 0.289941, kSixDecimals);
  EXPECT_NEAR(s.corrected, 0.971300, kSixDecimals);
  EXPECT_NEAR(s.correction_factor, 0.816327, kSixDecimals);
  EXPECT_NEAR(s.order_ratio, 0.893085, kSixDecimals);
  // |1 − C| = 0.183673 selects the outer branch for U and the inner one for U_c.
  EXPECT_GE(std::fabs(1.0 - s.correction_factor), 0.125);
  EXPECT_LT(std::fabs(1.0 - s.correction_factor), 0.25);

  // Exact: with constant r, r^p = ε32/ε21 = 0.00676/0.00196 = 169/49, so C = 40/49 and
  // δ*_RE = ε21·49/120.
  const double delta = -0.00196 * 49.0 / 120.0;
  EXPECT_NEAR(s.correction_factor, 40.0 / 49.0, kRationalTolerance);
  EXPECT_NEAR(s.richardson_error, delta, kRationalTolerance * 1e-3);
  EXPECT_NEAR(s.corrected, 0.970500 - delta, kRationalTolerance);
  EXPECT_NEAR(s.extrapolated, s.corrected, 1e-15);
  EXPECT_NEAR(s.u_correction_factor, (2.0 * 9.0 / 49.0 + 1.0) * std::fabs(delta), 1e-15);
  EXPECT_NEAR(s.u_c_correction_factor, (2.4 * 81.0 / 2401.0 + 0.1) * std::fabs(delta), 1e-15);

  const Json j = ToJson(s);
  EXPECT_DOUBLE_EQ(j["richardson_error"].AsNumber(), s.richardson_error);
  EXPECT_DOUBLE_EQ(j["corrected"].AsNumber(), s.corrected);
  EXPECT_DOUBLE_EQ(j["U_correction_factor"].AsNumber(), s.u_correction_factor);
  EXPECT_DOUBLE_EQ(j["U_factor_of_safety"].AsNumber(), s.u_factor_of_safety);
  EXPECT_DOUBLE_EQ(j["formal_order"].AsNumber(), 2.0);
}

TEST(IttcT3, CorrectionFactorNearOneUsesTheInnerBranches) {
  // φ = 1 + h^2 with p_th = 2: C = 1, so U = 1.1·|δ*| and U_c = 0.1·|δ*|;
  // P = 1: U_FS = 1.6·|δ*|.
  ConvergenceOptions options;
  options.formal_order = 2.0;
  const ConvergenceStudy s = Assess(2.0, 5.0, 17.0, 2.0, 2.0, options);
  EXPECT_NEAR(s.correction_factor, 1.0, 1e-15);
  EXPECT_NEAR(s.u_correction_factor, 1.1 * 1.0, 1e-14);  // |δ*| = 3/3 = 1
  EXPECT_NEAR(s.u_c_correction_factor, 0.1 * 1.0, 1e-14);
  EXPECT_NEAR(s.u_factor_of_safety, 1.6, 1e-14);
  // P > 1 branch: p_th = 1 gives P = 2, U_FS = (3.2 + 14.8)·|δ*|.
  options.formal_order = 1.0;
  const ConvergenceStudy t = Assess(2.0, 5.0, 17.0, 2.0, 2.0, options);
  EXPECT_NEAR(t.order_ratio, 2.0, 1e-15);
  EXPECT_NEAR(t.u_factor_of_safety, 18.0, 1e-13);
}

// T4: φ(h) = 1 + h² at h = 1, 2, 4.
TEST(ClosedFormT4, QuadraticGivesExactOrderLimitAndGci) {
  ConvergenceStudy s;
  EXPECT_TRUE(AssessSteps(1.0, 2.0, 4.0, 2.0, 5.0, 17.0, ConvergenceOptions(), &s));
  EXPECT_NEAR(s.p, 2.0, 1e-15);
  EXPECT_NEAR(s.extrapolated, 1.0, 1e-15);
  EXPECT_NEAR(s.convergence_ratio, 0.25, 1e-15);
  // Fractions in the study, percent in JSON.
  EXPECT_NEAR(s.e_a21, 1.5, 1e-15);
  EXPECT_NEAR(s.gci_fine21, 0.625, 1e-15);
  EXPECT_NEAR(s.e_ext21, 1.0, 1e-15);
  const Json j = ToJson(s);
  EXPECT_NEAR(j["e_a_percent"].AsNumber(), 150.0, 1e-13);
  EXPECT_NEAR(j["gci_fine_percent"].AsNumber(), 62.5, 1e-13);
  EXPECT_NEAR(j["e_ext_percent"].AsNumber(), 100.0, 1e-13);

  ConvergenceOptions fs3;
  fs3.safety_factor = 3.0;
  const ConvergenceStudy t = Assess(2.0, 5.0, 17.0, 2.0, 2.0, fs3);
  EXPECT_NEAR(t.gci_fine21, 1.5, 1e-15);
  EXPECT_NEAR(ToJson(t)["gci_fine_percent"].AsNumber(), 150.0, 1e-13);
  EXPECT_DOUBLE_EQ(ToJson(t)["fs"].AsNumber(), 3.0);
}

// Checks that φ = T + C·h^p at h1 = 1, r21·h1, r32·r21·h1 returns p and T.
void ExpectRecoversModel(double p, double t, double c, double r21, double r32) {
  SCOPED_TRACE("p = " + std::to_string(p) + ", T = " + std::to_string(t) +
               ", C = " + std::to_string(c) + ", r21 = " + std::to_string(r21) +
               ", r32 = " + std::to_string(r32));
  const double h1 = 1.0, h2 = r21 * h1, h3 = r32 * h2;
  auto phi = [&](double h) { return t + c * std::pow(h, p); };
  ConvergenceStudy s;
  ASSERT_TRUE(AssessConvergence(phi(h1), phi(h2), phi(h3), r21, r32, ConvergenceOptions(), &s))
      << s.message;
  EXPECT_EQ(s.type, ConvergenceType::kMonotonic);
  EXPECT_NEAR(s.p, p, kExactModelTolerance * p);
  EXPECT_NEAR(s.extrapolated, t, kExactModelTolerance * std::fabs(t));
  EXPECT_NEAR(s.corrected, t, kExactModelTolerance * std::fabs(t));
  EXPECT_NEAR(s.richardson_error, c * std::pow(h1, p), kExactModelTolerance * std::fabs(c));
  EXPECT_EQ(s.order_method, r21 == r32 ? OrderMethod::kClosedForm : OrderMethod::kFixedPoint);
}

// Any φ = T + C·h^p returns p and T, for constant and varying ratios.
TEST(ExactModel, RecoversOrderAndLimit) {
  const double sqrt2 = std::sqrt(2.0);
  // r32 >= r21: 0 < R < 1 for every p > 0.
  const std::tuple<double, double> ratios[] = {
      {2.0, 2.0}, {sqrt2, sqrt2}, {1.3, 1.7}, {1.25, 1.5}, {1.5, 2.0}};
  for (double p : {0.5, 1.0, 2.0, 3.7, 4.0}) {
    for (double t : {1.0, -3.5, 20.0}) {
      for (double c : {0.8, -2.0, 5.0}) {
        for (const auto& [r21, r32] : ratios) ExpectRecoversModel(p, t, c, r21, r32);
        // T1's ratios (r32 < r21): R < 1 needs p > 1 (p = 1 on equally spaced steps is R = 1).
        if (p > 1.0) ExpectRecoversModel(p, t, c, 1.5, 4.0 / 3.0);
      }
    }
  }
}

TEST(ExactModel, VaryingRatioCanLookDivergentByR) {
  // φ = 1 + h^0.5 with r21 = 2, r32 = 1.2 converges, yet R = 3.07 > 1: the ITTC bands assume a
  // constant ratio. shipfit keeps the classification and says that an order would exist.
  auto phi = [](double h) { return 1.0 + std::sqrt(h); };
  ConvergenceStudy s;
  EXPECT_FALSE(AssessSteps(1.0, 2.0, 2.4, phi(1.0), phi(2.0), phi(2.4), ConvergenceOptions(), &s));
  EXPECT_EQ(s.type, ConvergenceType::kDivergent);
  EXPECT_FALSE(s.oscillatory_divergence);
  EXPECT_GT(s.convergence_ratio, 1.0);
  EXPECT_NE(s.message.find("a positive observed order exists"), std::string::npos) << s.message;
  // A genuinely diverging sequence gets no such note.
  EXPECT_FALSE(AssessSteps(1.0, 2.0, 2.4, 1.0, 2.0, 2.1, ConvergenceOptions(), &s));
  EXPECT_EQ(s.message.find("note"), std::string::npos) << s.message;
}

TEST(ExactModel, LargeCoarseRatioFallsBackToBisection) {
  // r32 >> r21: Celik's fixed point does not contract; the same equation is bisected.
  for (double p : {1.0, 2.0, 4.0}) {
    const double r21 = 1.1, r32 = 2.5;
    const double h1 = 1.0, h2 = r21 * h1, h3 = r32 * h2;
    auto phi = [&](double h) { return 3.0 + 0.5 * std::pow(h, p); };
    ConvergenceStudy s;
    ASSERT_TRUE(AssessSteps(h1, h2, h3, phi(h1), phi(h2), phi(h3), ConvergenceOptions(), &s))
        << s.message;
    EXPECT_EQ(s.order_method, OrderMethod::kBisection);
    EXPECT_NEAR(s.p, p, kExactModelTolerance * p);
    EXPECT_NEAR(s.extrapolated, 3.0, kExactModelTolerance * 3.0);
  }
}

TEST(ExactModel, NoPositiveOrderIsReportedNotGuessed) {
  // 0 < R < 1, but ε32/ε21 = 2 < ln r32/ln r21 = ln 3/ln 1.1: no p > 0 solves the error model.
  ConvergenceStudy s;
  EXPECT_FALSE(AssessConvergence(1.0, 1.125, 1.375, 1.1, 3.0, ConvergenceOptions(), &s));
  EXPECT_EQ(s.type, ConvergenceType::kMonotonic);
  EXPECT_FALSE(s.HasEstimate());
  ExpectNoMonotonicQuantities(s);
  EXPECT_NE(s.message.find("no positive observed order"), std::string::npos) << s.message;
  const Json j = ToJson(s);
  EXPECT_EQ(j["convergence"].AsString(), "monotonic");
  EXPECT_TRUE(j["p"].IsNull());
  EXPECT_TRUE(j["gci_fine_percent"].IsNull());
  EXPECT_FALSE(j["has_estimate"].AsBool());
}

// T5: classification.
TEST(ClassificationT5, OscillatoryConvergenceUsesHalfRange) {
  ConvergenceStudy s;
  EXPECT_TRUE(AssessConvergence(1.0, 1.1, 0.95, 2.0, 2.0, ConvergenceOptions(), &s));
  EXPECT_EQ(s.type, ConvergenceType::kOscillatory);
  EXPECT_NEAR(s.convergence_ratio, -0.6667, 5e-5);
  EXPECT_NEAR(s.u_oscillatory, 0.075, 1e-15);
  EXPECT_TRUE(s.message.empty()) << s.message;
  ExpectNoMonotonicQuantities(s);
  const Json j = ToJson(s);
  EXPECT_EQ(j["convergence"].AsString(), "oscillatory");
  EXPECT_NEAR(j["U_oscillatory"].AsNumber(), 0.075, 1e-15);
  EXPECT_TRUE(j["divergence"].IsNull());
  for (const char* key : {"p", "extrapolated", "e_ext_percent", "gci_fine_percent",
                          "gci_medium_percent", "richardson_error", "corrected"}) {
    EXPECT_TRUE(j[key].IsNull()) << key;
  }
  EXPECT_NEAR(j["e_a_percent"].AsNumber(), 10.0, 1e-12);  // |S1 − S2|/|S1| exists for any type
}

TEST(ClassificationT5, OscillatoryDivergence) {
  ConvergenceStudy s;
  EXPECT_FALSE(AssessConvergence(1.0, 1.3, 1.1, 2.0, 2.0, ConvergenceOptions(), &s));
  EXPECT_EQ(s.type, ConvergenceType::kDivergent);
  EXPECT_TRUE(s.oscillatory_divergence);
  EXPECT_NEAR(s.convergence_ratio, -1.5, 1e-12);
  ExpectNoMonotonicQuantities(s);
  EXPECT_TRUE(std::isnan(s.u_oscillatory));
  EXPECT_NE(s.message.find("oscillatory divergence"), std::string::npos) << s.message;
  const Json j = ToJson(s);
  EXPECT_EQ(j["convergence"].AsString(), "divergent");
  EXPECT_EQ(j["divergence"].AsString(), "oscillatory");
  EXPECT_TRUE(j["U_oscillatory"].IsNull());
}

TEST(ClassificationT5, MonotonicDivergence) {
  ConvergenceStudy s;
  EXPECT_FALSE(AssessConvergence(1.0, 1.2, 1.3, 2.0, 2.0, ConvergenceOptions(), &s));
  EXPECT_EQ(s.type, ConvergenceType::kDivergent);
  EXPECT_FALSE(s.oscillatory_divergence);
  EXPECT_NEAR(s.convergence_ratio, 2.0, 1e-12);
  ExpectNoMonotonicQuantities(s);
  const Json j = ToJson(s);
  EXPECT_EQ(j["convergence"].AsString(), "divergent");
  EXPECT_EQ(j["divergence"].AsString(), "monotonic");
  EXPECT_TRUE(j["p"].IsNull());
}

TEST(ClassificationT5, DegenerateCasesAreNotAssessable) {
  struct Case {
    double s1, s2, s3;
    bool has_ratio;  // R defined (ε32 != 0)
    double ratio;
    const char* note;
  };
  const Case cases[] = {
      {1.0, 1.0, 1.1, true, 0.0, "R = 0"},           // T5: ε21 = 0
      {1.0, 1.5, 1.5, false, 0.0, "epsilon32 = 0"},  // ε32 = 0
      {2.0, 2.0, 2.0, false, 0.0, "identical"},      // both zero
      {1.0, 1.5, 2.0, true, 1.0, "|R| = 1"},         // R = 1 exactly
      {1.0, 1.5, 1.0, true, -1.0, "|R| = 1"},        // R = −1 exactly
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.note);
    ConvergenceStudy s;
    EXPECT_FALSE(AssessConvergence(c.s1, c.s2, c.s3, 2.0, 2.0, ConvergenceOptions(), &s));
    EXPECT_EQ(s.type, ConvergenceType::kNotAssessable);
    EXPECT_FALSE(s.HasEstimate());
    ExpectNoMonotonicQuantities(s);
    EXPECT_TRUE(std::isnan(s.u_oscillatory));
    EXPECT_NE(s.message.find(c.note), std::string::npos) << s.message;
    const Json j = ToJson(s);
    EXPECT_EQ(j["convergence"].AsString(), "not_assessable");
    if (c.has_ratio) {
      EXPECT_EQ(j["R"].AsNumber(), c.ratio);
    } else {
      EXPECT_TRUE(j["R"].IsNull());
    }
    EXPECT_FALSE(j["message"].IsNull());
  }
}

TEST(Convergence, ZeroFineSolutionKeepsAbsoluteEstimates) {
  // S1 = 0: the relative quantities divide by S1 and are absent; δ*_RE and the U's are not.
  ConvergenceStudy s;
  EXPECT_TRUE(AssessConvergence(0.0, 0.25, 1.25, 2.0, 2.0, ConvergenceOptions(), &s));
  EXPECT_NEAR(s.p, 2.0, 1e-15);
  EXPECT_TRUE(std::isnan(s.e_a21));
  EXPECT_TRUE(std::isnan(s.gci_fine21));
  EXPECT_TRUE(std::isnan(s.asymptotic_ratio));
  EXPECT_NEAR(s.richardson_error, 0.25 / 3.0, 1e-15);
  EXPECT_NEAR(s.u_gci, 1.25 * 0.25 / 3.0, 1e-15);
  EXPECT_NEAR(s.gci_medium32, 1.25 * 4.0 / 3.0, 1e-14);
  EXPECT_NE(s.message.find("S1 = 0"), std::string::npos) << s.message;
  EXPECT_TRUE(ToJson(s)["gci_fine_percent"].IsNull());
}

TEST(Convergence, BadInputThrowsInputError) {
  const ConvergenceOptions options;
  ConvergenceStudy s;
  EXPECT_THROW(AssessConvergence(1.0, 1.1, 1.2, 1.0, 2.0, options, &s), InputError);
  EXPECT_THROW(AssessConvergence(1.0, 1.1, 1.2, 0.5, 2.0, options, &s), InputError);
  EXPECT_THROW(AssessConvergence(1.0, 1.1, 1.2, 2.0, 1.0, options, &s), InputError);
  EXPECT_THROW(AssessConvergence(1.0, 1.1, 1.2, 2.0, -2.0, options, &s), InputError);
  EXPECT_THROW(AssessConvergence(1.0, 1.1, 1.2, kNaN, 2.0, options, &s), InputError);
  EXPECT_THROW(AssessConvergence(1.0, 1.1, 1.2, 2.0, kInf, options, &s), InputError);
  EXPECT_THROW(AssessConvergence(kNaN, 1.1, 1.2, 2.0, 2.0, options, &s), InputError);
  EXPECT_THROW(AssessConvergence(1.0, kNaN, 1.2, 2.0, 2.0, options, &s), InputError);
  EXPECT_THROW(AssessConvergence(1.0, 1.1, kInf, 2.0, 2.0, options, &s), InputError);

  ConvergenceOptions bad_fs;
  bad_fs.safety_factor = kNaN;
  EXPECT_THROW(AssessConvergence(1.0, 1.1, 1.2, 2.0, 2.0, bad_fs, &s), InputError);

  try {
    AssessConvergence(1.0, 1.1, 1.2, 0.5, 2.0, options, &s);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("r21 = 0.5"), std::string::npos) << what;
    EXPECT_NE(what.find("> 1"), std::string::npos) << what;
  }
  try {
    AssessConvergence(1.0, kNaN, 1.2, 2.0, 2.0, options, &s);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("medium"), std::string::npos) << e.what();
  }
}

TEST(AssessSteps, RejectsStepsThatDoNotRefine) {
  const ConvergenceOptions options;
  ConvergenceStudy s;
  EXPECT_THROW(AssessSteps(0.2, 0.1, 0.4, 1.0, 1.1, 1.2, options, &s), InputError);
  EXPECT_THROW(AssessSteps(0.1, 0.1, 0.4, 1.0, 1.1, 1.2, options, &s), InputError);
  EXPECT_THROW(AssessSteps(0.1, 0.2, 0.2, 1.0, 1.1, 1.2, options, &s), InputError);
  EXPECT_THROW(AssessSteps(0.4, 0.2, 0.1, 1.0, 1.1, 1.2, options, &s), InputError);
  EXPECT_THROW(AssessSteps(0.0, 0.2, 0.4, 1.0, 1.1, 1.2, options, &s), InputError);
  EXPECT_THROW(AssessSteps(-0.1, 0.2, 0.4, 1.0, 1.1, 1.2, options, &s), InputError);
  EXPECT_THROW(AssessSteps(0.1, kNaN, 0.4, 1.0, 1.1, 1.2, options, &s), InputError);
  EXPECT_THROW(AssessSteps(0.1, 0.2, 0.4, 1.0, kNaN, 1.2, options, &s), InputError);
  try {
    AssessSteps(0.2, 0.1, 0.4, 1.0, 1.1, 1.2, options, &s);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("steps do not refine"), std::string::npos) << e.what();
  }
}

TEST(AssessSteps, MatchesAssessConvergenceWithTheStepRatios) {
  ConvergenceStudy from_steps, from_ratios;
  AssessSteps(0.05, 0.1, 0.2, 0.970500, 0.968540, 0.961780, ConvergenceOptions(), &from_steps);
  AssessConvergence(0.970500, 0.968540, 0.961780, 2.0, 2.0, ConvergenceOptions(), &from_ratios);
  EXPECT_EQ(from_steps.r21, 2.0);
  EXPECT_EQ(from_steps.r32, 2.0);
  EXPECT_EQ(ToJson(from_steps).Dump(), ToJson(from_ratios).Dump());
}

TEST(ConvergenceStudyToJson, HasTheDocumentedKeysAndRoundTrips) {
  const ConvergenceStudy s = Assess(0.970500, 0.968540, 0.961780, 2.0, 2.0);
  const Json j = ToJson(s);
  for (const char* key : {"fine",
                          "medium",
                          "coarse",
                          "r21",
                          "r32",
                          "fs",
                          "formal_order",
                          "epsilon21",
                          "epsilon32",
                          "R",
                          "convergence",
                          "divergence",
                          "has_estimate",
                          "p",
                          "order_method",
                          "order_iterations",
                          "extrapolated",
                          "e_a_percent",
                          "e_ext_percent",
                          "gci_fine_percent",
                          "gci_coarse_percent",
                          "gci_medium_percent",
                          "asymptotic_ratio",
                          "richardson_error",
                          "corrected",
                          "correction_factor",
                          "U_correction_factor",
                          "Uc_correction_factor",
                          "order_ratio",
                          "U_factor_of_safety",
                          "U_gci",
                          "U_oscillatory",
                          "message"}) {
    EXPECT_TRUE(j.Has(key)) << key;
  }
  const Json back = Json::Parse(j.Dump(), "GCI.json");
  EXPECT_EQ(back["convergence"].AsString(), "monotonic");
  EXPECT_EQ(back["order_method"].AsString(), "closed_form");
  EXPECT_TRUE(back["has_estimate"].AsBool());
  // Json::Dump writes 12 significant digits.
  EXPECT_NEAR(back["p"].AsNumber(), s.p, 1e-11 * s.p);
  EXPECT_NEAR(back["R"].AsNumber(), s.convergence_ratio, 1e-11 * s.convergence_ratio);
  EXPECT_DOUBLE_EQ(back["fine"].AsNumber(), 0.970500);
  EXPECT_DOUBLE_EQ(back["fs"].AsNumber(), 1.25);
  EXPECT_TRUE(back["U_oscillatory"].IsNull());
  EXPECT_TRUE(back["divergence"].IsNull());
  EXPECT_TRUE(back["message"].IsNull());
}

TEST(ConvergenceStudy, ReportsNameTheClassificationAndQuantities) {
  const ConvergenceStudy mono = Assess(0.970500, 0.968540, 0.961780, 2.0, 2.0);
  EXPECT_NE(mono.BriefReport().find("monotonic convergence"), std::string::npos);
  EXPECT_NE(mono.BriefReport().find("p = 1.78617"), std::string::npos) << mono.BriefReport();
  const std::string full = mono.FullReport();
  EXPECT_NE(full.find("GCI_fine21"), std::string::npos);
  EXPECT_NE(full.find("0.1030826 %"), std::string::npos) << full;
  EXPECT_NE(full.find("U (oscillatory, half range)"), std::string::npos);

  const ConvergenceStudy div = Assess(1.0, 1.3, 1.1, 2.0, 2.0);
  EXPECT_NE(div.BriefReport().find("oscillatory divergence"), std::string::npos)
      << div.BriefReport();
  EXPECT_NE(div.FullReport().find("divergent (oscillatory, R < -1)"), std::string::npos)
      << div.FullReport();
  EXPECT_NE(Assess(1.0, 1.0, 1.1, 2.0, 2.0).BriefReport().find("not assessable"),
            std::string::npos);
}

}  // namespace
}  // namespace shipfit
