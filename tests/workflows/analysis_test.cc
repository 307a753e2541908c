// The analyses' documents (SENS.json, UQ.json and the report's short forms) and the fit's covariance
// as a distribution, on the Mariner.
#include "shipfit/workflows/analysis.h"

#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "shipfit/coefficients/database.h"
#include "test_utilities/shipped_ship.h"
#include "test_utilities/test_paths.h"

namespace shipfit {
namespace {

// The shipped Mariner (test_utilities/shipped_ship.h).
struct Mariner : testing::ShippedShip {
  Mariner() : testing::ShippedShip("coefficients/mariner.xml") {}
};

std::vector<std::string> Keys(const Json& j) {
  std::vector<std::string> keys;
  for (const auto& [key, value] : j.members()) keys.push_back(key);
  return keys;
}

TEST(AnalysisDocuments, SensitivityDocumentKeysAndNumbers) {
  Mariner m;
  const ManoeuvreSpec spec = ManoeuvreSpec::Parse("turn:35");
  SensitivityOptions options;
  options.coefficients = {"Nr", "Nd"};
  options.metrics = {"tactical_diameter_m"};
  SensitivitySummary summary;
  ComputeSensitivity(*m.model, spec, options, &summary);
  ASSERT_EQ(summary.entries.size(), 2u);

  const Json doc = SensitivityDocument(m.ship, m.set, spec, options, summary, "shipfit sensitivity ...");
  EXPECT_EQ(Keys(doc), (std::vector<std::string>{"shipfit_version", "command", "ship", "set", "manoeuvre", "method",
                                                  "simulations", "failed_simulations", "time_s", "base",
                                                  "coefficients", "elasticities", "base_characteristics", "notes"}));
  EXPECT_EQ(doc["command"].AsString(), "shipfit sensitivity ...");
  EXPECT_EQ(doc["manoeuvre"].AsString(), "turn:35");
  EXPECT_EQ(doc["method"]["relative_step"].AsNumber(), 1e-3);
  const Json& e = doc["elasticities"][0];
  EXPECT_EQ(e["coefficient"].AsString(), summary.entries[0].coefficient);
  EXPECT_EQ(e["metric"].AsString(), "tactical_diameter_m");
  ASSERT_TRUE(summary.entries[0].elasticity.has_value());
  EXPECT_EQ(e["elasticity"].AsNumber(), *summary.entries[0].elasticity);
  EXPECT_EQ(e["coefficient_value"].AsNumber(), m.set.Find(summary.entries[0].coefficient)->value());
  EXPECT_TRUE(e.Has("step") && e.Has("derivative") && e.Has("secant_elasticity"));
  // The Mariner's tactical diameter at 35 deg is several ship lengths (about 1000 m).
  EXPECT_GT(doc["base"]["tactical_diameter_m"].AsNumber(), 500.0);
  EXPECT_LT(doc["base"]["tactical_diameter_m"].AsNumber(), 2000.0);
  EXPECT_EQ(doc["base"]["tactical_diameter_m"].AsNumber(), summary.base_values[0]);

  // The report's short form: the same entries without the method's keys.
  const Json study = SensitivityStudyJson(spec, summary);
  EXPECT_EQ(Keys(study), (std::vector<std::string>{"manoeuvre", "tornado_fraction", "elasticities"}));
  EXPECT_EQ(study["tornado_fraction"].AsNumber(), 0.1);
  EXPECT_EQ(Keys(study["elasticities"][0]), (std::vector<std::string>{"coefficient", "metric", "value", "elasticity",
                                                                       "minus10", "plus10", "rank",
                                                                       "coefficient_value"}));
  EXPECT_EQ(study["elasticities"][1]["value"].AsNumber(), summary.entries[1].value);

  const std::string csv = SensitivityCsv(summary);
  EXPECT_EQ(csv.rfind("coefficient,metric,value,elasticity,minus10,plus10,rank\n", 0), 0u);
  EXPECT_NE(csv.find(summary.entries[1].coefficient + ",tactical_diameter_m,"), std::string::npos);
}

TEST(AnalysisDocuments, UncertaintyDocumentKeysAndNumbers) {
  Mariner m;
  const ManoeuvreSpec spec = ManoeuvreSpec::Parse("turn:35");
  const CoefficientDistribution distribution = RelativeSigmaDistribution(*m.model, 0.05, {"Nr", "Nd"});
  UncertaintyOptions options;
  options.samples = 8;
  options.seed = 3;
  options.metrics = {"tactical_diameter_m", "advance_m"};
  UncertaintySummary summary;
  PropagateUncertainty(*m.model, spec, distribution, options, &summary);
  ASSERT_EQ(summary.failed, 0);

  UncertaintyDocumentOptions document;
  document.command = "shipfit uncertainty ...";
  document.sigma = 0.05;
  const Json doc = UncertaintyDocument(*m.model, m.ship, m.set, spec, distribution, options, summary, document);
  EXPECT_EQ(Keys(doc), (std::vector<std::string>{"shipfit_version", "command", "ship", "set", "manoeuvre", "source",
                                                  "sigma", "samples", "failed", "seed", "threads", "integrator",
                                                  "tolerance", "duration", "quantiles", "convention", "coefficients",
                                                  "metrics", "failures", "notes", "time_s"}));
  EXPECT_EQ(doc["sigma"].AsNumber(), 0.05);
  EXPECT_EQ(doc["samples"].AsNumber(), 8);
  EXPECT_EQ(doc["seed"].AsNumber(), 3);
  ASSERT_EQ(doc["coefficients"].size(), 2u);
  // Std of a relative sigma: 5 % of |value|; the mean in the stored convention is the set's value.
  for (std::size_t i = 0; i < 2; ++i) {
    const Json& c = doc["coefficients"][i];
    const double stored = m.set.Find(c["name"].AsString())->value();
    EXPECT_NEAR(c["mean"].AsNumber(), stored, 1e-12 * std::abs(stored));
    EXPECT_NEAR(c["std"].AsNumber(), 0.05 * std::abs(stored), 1e-9 * std::abs(stored));
  }
  const Json& td = doc["metrics"]["tactical_diameter_m"];
  EXPECT_EQ(Keys(td), (std::vector<std::string>{"nominal", "mean", "std", "q025", "q975", "min", "max"}));
  EXPECT_EQ(td["mean"].AsNumber(), summary.metrics[0].mean);
  EXPECT_GT(td["std"].AsNumber(), 0.0);
  EXPECT_LE(td["min"].AsNumber(), td["q025"].AsNumber());

  document.from_fit = "fit.json";
  EXPECT_EQ(UncertaintyDocument(*m.model, m.ship, m.set, spec, distribution, options, summary, document)["from_fit"]
                .AsString(),
            "fit.json");
  const Json study = UncertaintyStudyJson(spec, summary);
  EXPECT_EQ(Keys(study), (std::vector<std::string>{"manoeuvre", "samples", "failed", "metrics"}));
  EXPECT_EQ(study["metrics"]["advance_m"]["q975"].AsNumber(), summary.metrics[1].q975);

  EXPECT_EQ(SeedJson(7).AsNumber(), 7);
  EXPECT_EQ(SeedJson(18446744073709551615ULL).AsString(), "18446744073709551615");
}

TEST(AnalysisDocuments, FitCovarianceDistributionIsOrderedByModelIndex) {
  IdentificationSummary fit;
  fit.coefficients.resize(2);
  fit.coefficients[0].name = "Nr";
  fit.coefficients[0].index = 9;
  fit.coefficients[0].value = -0.5;
  fit.coefficients[1].name = "Yv";
  fit.coefficients[1].index = 2;
  fit.coefficients[1].value = 1.5;
  fit.covariance.resize(2, 2);
  fit.covariance << 4.0, 1.0, 1.0, 9.0;
  fit.covariance_ok = true;
  const CoefficientDistribution d = FitCovarianceDistribution(fit);
  EXPECT_EQ(d.source, "fit");
  EXPECT_EQ(d.indices, (std::vector<int>{2, 9}));
  EXPECT_EQ(d.names, (std::vector<std::string>{"Yv", "Nr"}));
  EXPECT_EQ(d.mean(0), 1.5);
  EXPECT_EQ(d.mean(1), -0.5);
  EXPECT_EQ(d.covariance(0, 0), 9.0);
  EXPECT_EQ(d.covariance(1, 1), 4.0);
  EXPECT_EQ(d.covariance(0, 1), 1.0);
  ASSERT_EQ(d.notes.size(), 1u);
}

}  // namespace
}  // namespace shipfit
