#include "shipfit/workflows/analysis.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <utility>
#include <vector>

#include "shipfit/core/enum_table.h"
#include "shipfit/core/text.h"
#include "shipfit/integrators/tableau.h"
#include "shipfit/version.h"

namespace shipfit {

namespace {

Json OptionalJson(const std::optional<double>& value) { return value ? Json(*value) : Json(); }

std::string OptionalCsv(const std::optional<double>& value) { return value ? FormatDouble(*value) : std::string(); }

Json StringArray(const std::vector<std::string>& texts) {
  Json a = Json::Array();
  for (const std::string& t : texts) a.Push(t);
  return a;
}

// The keys SENS.json and the report's SENS.json-like object share, in their order.
Json EntryJson(const SensitivityEntry& e) {
  Json j = Json::Object();
  j.Set("coefficient", e.coefficient).Set("metric", e.metric).Set("value", e.value);
  j.Set("elasticity", OptionalJson(e.elasticity)).Set("minus10", OptionalJson(e.minus));
  j.Set("plus10", OptionalJson(e.plus)).Set("rank", e.rank > 0 ? Json(e.rank) : Json());
  j.Set("coefficient_value", e.coefficient_value);
  return j;
}

}  // namespace

Json SensitivityDocument(const Ship& ship, const CoefficientSet& set, const ManoeuvreSpec& manoeuvre,
                         const SensitivityOptions& options, const SensitivitySummary& summary,
                         const std::string& command) {
  Json elasticities = Json::Array();
  for (const SensitivityEntry& e : summary.entries) {
    Json j = EntryJson(e);
    j.Set("step", e.step);
    j.Set("derivative", OptionalJson(e.derivative)).Set("secant_elasticity", OptionalJson(e.secant_elasticity));
    if (!e.note.empty()) j.Set("note", e.note);
    elasticities.Push(j);
  }
  Json base = Json::Object();
  for (std::size_t m = 0; m < summary.metrics.size(); ++m) base.Set(summary.metrics[m], summary.base_values[m]);
  Json coefficients = Json::Array();
  for (const std::string& name : summary.coefficients) {
    const Coefficient* c = set.Find(name);
    coefficients.Push(Json::Object().Set("name", name).Set("value", c != nullptr ? c->value() : 0.0));
  }
  Json method = Json::Object();
  method.Set("derivative", "central difference, step h = relative_step * |value| (absolute step for zero values)");
  method.Set("relative_step", options.relative_step).Set("zero_coefficient_step", options.zero_coefficient_step);
  method.Set("tornado_fraction", options.tornado_fraction);
  method.Set("integrator", EnumToString(kIntegratorTypeTable, options.simulation.integrator.type));
  method.Set("tolerance", options.simulation.integrator.tolerance);
  method.Set("duration", "until the manoeuvre is complete");
  method.Set("convention", "coefficient_value and derivative in the set's stored convention (rudder_sign '" +
                               EnumToString(kRudderSignTable, set.rudder_sign) + "')");
  Json report = Json::Object();
  report.Set("shipfit_version", SHIPFIT_VERSION_STRING).Set("command", command);
  report.Set("ship", ship.id).Set("set", set.name).Set("manoeuvre", manoeuvre.text);
  report.Set("method", method).Set("simulations", summary.simulations);
  report.Set("failed_simulations", summary.failed_simulations).Set("time_s", summary.seconds);
  report.Set("base", base).Set("coefficients", coefficients).Set("elasticities", elasticities);
  report.Set("base_characteristics", ToJson(summary.base_characteristics)).Set("notes", StringArray(summary.notes));
  return report;
}

std::string SensitivityCsv(const SensitivitySummary& summary) {
  std::string csv = "coefficient,metric,value,elasticity,minus10,plus10,rank\n";
  for (const SensitivityEntry& e : summary.entries) {
    csv += e.coefficient + "," + e.metric + "," + FormatDouble(e.value) + "," + OptionalCsv(e.elasticity) + "," +
           OptionalCsv(e.minus) + "," + OptionalCsv(e.plus) + "," + (e.rank > 0 ? std::to_string(e.rank) : "") + "\n";
  }
  return csv;
}

Json SensitivityStudyJson(const ManoeuvreSpec& manoeuvre, const SensitivitySummary& summary) {
  Json elasticities = Json::Array();
  for (const SensitivityEntry& e : summary.entries) {
    Json j = EntryJson(e);
    if (!e.note.empty()) j.Set("note", e.note);
    elasticities.Push(j);
  }
  Json data = Json::Object();
  data.Set("manoeuvre", manoeuvre.text).Set("tornado_fraction", summary.tornado_fraction);
  data.Set("elasticities", elasticities);
  return data;
}

Json SeedJson(std::uint64_t seed) {
  if (seed < 1000000000000ULL) return Json(static_cast<double>(seed));
  return Json(std::to_string(seed));
}

Json UncertaintyMetricsJson(const UncertaintySummary& summary) {
  Json metrics = Json::Object();
  for (const MetricStatistics& m : summary.metrics) {
    metrics.Set(m.name, Json::Object()
                            .Set("nominal", m.nominal)
                            .Set("mean", m.mean)
                            .Set("std", m.std)
                            .Set("q025", m.q025)
                            .Set("q975", m.q975)
                            .Set("min", m.min)
                            .Set("max", m.max));
  }
  return metrics;
}

Json UncertaintyDocument(const Model& model, const Ship& ship, const CoefficientSet& set,
                         const ManoeuvreSpec& manoeuvre, const CoefficientDistribution& distribution,
                         const UncertaintyOptions& options, const UncertaintySummary& summary,
                         const UncertaintyDocumentOptions& document) {
  Json coefficients = Json::Array();
  for (std::size_t i = 0; i < distribution.indices.size(); ++i) {
    const int idx = distribution.indices[i];
    const Eigen::Index k = static_cast<Eigen::Index>(i);
    coefficients.Push(Json::Object()
                          .Set("name", distribution.names[i])
                          .Set("mean", model.ConventionSign(idx) * distribution.mean(k))
                          .Set("std", std::sqrt(distribution.covariance(k, k))));
  }
  Json report = Json::Object();
  report.Set("shipfit_version", SHIPFIT_VERSION_STRING).Set("command", document.command);
  report.Set("ship", ship.id).Set("set", set.name).Set("manoeuvre", manoeuvre.text);
  report.Set("source", summary.source);
  if (!document.from_fit.empty()) {
    report.Set("from_fit", document.from_fit);
  } else {
    report.Set("sigma", document.sigma);
  }
  report.Set("samples", summary.samples).Set("failed", summary.failed);
  report.Set("seed", SeedJson(summary.seed)).Set("threads", summary.threads);
  report.Set("integrator", EnumToString(kIntegratorTypeTable, options.simulation.integrator.type));
  report.Set("tolerance", options.simulation.integrator.tolerance);
  report.Set("duration", "until the manoeuvre is complete");
  report.Set("quantiles", "linear interpolation between order statistics (Hyndman-Fan type 7)");
  report.Set("convention", "coefficient means in the set's stored convention (rudder_sign '" +
                               EnumToString(kRudderSignTable, set.rudder_sign) + "')");
  report.Set("coefficients", coefficients).Set("metrics", UncertaintyMetricsJson(summary));
  report.Set("failures", StringArray(summary.failures)).Set("notes", StringArray(summary.notes));
  report.Set("time_s", summary.seconds);
  return report;
}

Json UncertaintyStudyJson(const ManoeuvreSpec& manoeuvre, const UncertaintySummary& summary) {
  Json data = Json::Object();
  data.Set("manoeuvre", manoeuvre.text).Set("samples", summary.samples).Set("failed", summary.failed);
  data.Set("metrics", UncertaintyMetricsJson(summary));
  return data;
}

CoefficientDistribution FitCovarianceDistribution(const IdentificationSummary& summary) {
  CoefficientDistribution d;
  d.source = "fit";
  const int n = static_cast<int>(summary.coefficients.size());
  std::vector<std::pair<int, int>> order;  // (model index, position in the fit)
  for (int k = 0; k < n; ++k) order.emplace_back(summary.coefficients[static_cast<std::size_t>(k)].index, k);
  std::sort(order.begin(), order.end());
  d.mean.resize(n);
  d.covariance.resize(n, n);
  for (int a = 0; a < n; ++a) {
    const CoefficientEstimate& e = summary.coefficients[static_cast<std::size_t>(order[a].second)];
    d.indices.push_back(e.index);
    d.names.push_back(e.name);
    d.mean(a) = e.value;
    for (int b = 0; b < n; ++b) d.covariance(a, b) = summary.covariance(order[a].second, order[b].second);
  }
  d.notes.push_back("covariance of the fit (Ceres, scaled by the residual variance)");
  return d;
}

}  // namespace shipfit
