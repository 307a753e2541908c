#include "shipfit/workflows/validation.h"

#include <cmath>
#include <utility>

#include "shipfit/analysis/manoeuvre_characteristics.h"
#include "shipfit/core/error.h"
#include "shipfit/core/file.h"
#include "shipfit/core/text.h"
#include "shipfit/workflows/trial_analysis.h"
#include "shipfit/workflows/verification.h"

namespace shipfit {

double TrialApproachSpeed(const Trajectory& trial, double model_u0, std::string* source) {
  double parsed = 0.0;
  if (ParseDouble(trial.Comment("U0_mps"), &parsed) && parsed > 0) {
    *source = "trial comment U0_mps";
    return parsed;
  }
  if (trial.Has(Channel::kU) && trial[Channel::kU].front() > 0) {
    *source = "trial's first u sample";
    return trial[Channel::kU].front();
  }
  *source = "ship's U0";
  return model_u0;
}

std::map<std::string, double> ReadUncertaintyStd(const std::string& path, const std::string& ship,
                                                 const std::string& set, const std::string& manoeuvre) {
  const Json j = Json::Parse(ReadFile(path), path);
  for (const auto& [key, expected] : {std::pair<const char*, std::string>{"ship", ship}, {"set", set},
                                      {"manoeuvre", manoeuvre}}) {
    if (j[key].type() == Json::Type::kString && j[key].AsString() != expected) {
      throw InputError(path + ": the uncertainty is for " + key + " '" + j[key].AsString() + "', not '" + expected +
                       "'");
    }
  }
  return UncertaintyStd(j, path);
}

std::map<std::string, double> UncertaintyStd(const Json& document, const std::string& where) {
  const Json& metrics = document["metrics"];
  std::map<std::string, double> out;
  auto add = [&](const std::string& name, const Json& entry) {
    const Json& std_dev = entry["std"];
    if (std_dev.IsNull() && entry.type() == Json::Type::kObject && entry.Has("std")) return;
    if (std_dev.type() != Json::Type::kNumber || !std::isfinite(std_dev.AsNumber()) || std_dev.AsNumber() < 0) {
      throw InputError(where + ": metrics." + name + ".std must be a non-negative number");
    }
    out[name] = std_dev.AsNumber();
  };
  if (metrics.type() == Json::Type::kObject) {
    for (const auto& [name, entry] : metrics.members()) add(name, entry);
  } else if (metrics.type() == Json::Type::kArray) {
    for (std::size_t i = 0; i < metrics.size(); ++i) {
      const Json& entry = metrics[i];
      if (entry["name"].type() != Json::Type::kString) {
        throw InputError(where + ": metrics[" + std::to_string(i) + "] has no \"name\"");
      }
      add(entry["name"].AsString(), entry);
    }
  } else {
    throw InputError(where + ": expected {\"metrics\": {\"<metric>\": {\"mean\", \"std\", \"q025\", \"q975\"}}}");
  }
  return out;
}

std::vector<std::string> DefaultValidationMetrics(const ManoeuvreSpec& spec) {
  return TraitsOf(spec.type).default_metrics;
}

std::vector<std::string> ValidationMetrics(const std::vector<std::string>& requested, const ManoeuvreSpec& spec,
                                           const ManoeuvreCharacteristics& predicted,
                                           const ManoeuvreCharacteristics& measured) {
  std::vector<std::string> names = requested.empty() ? DefaultValidationMetrics(spec) : requested;
  const std::vector<std::string> defined = DefinedMetricNames(predicted);
  CheckMetricsDefined(names, defined, spec);
  if (names.empty()) {
    const std::map<std::string, double> s_metrics = NumericMetrics(predicted);
    const std::map<std::string, double> d_metrics = NumericMetrics(measured);
    for (const std::string& name : defined) {
      if (s_metrics.count(name) > 0 && d_metrics.count(name) > 0) names.push_back(name);
    }
  }
  return names;
}

void RunValidation(const Ship& ship, const CoefficientSet& set, const Model& model, const Trajectory& trial,
                   const ManoeuvreSpec& spec, const TrialValidationOptions& options, ValidationSummary* summary) {
  CheckZigzagRudder(options.trial, trial, spec);  // a turn is no zigzag to validate
  std::string u0_source;
  const double u0 = TrialApproachSpeed(trial, model.design_speed(), &u0_source);
  const double length = model.length();
  std::string text;
  const ManoeuvreCharacteristics measured = ComputeCharacteristics(trial, spec, length, u0, &text);
  SimulationConfig config = options.simulation;
  config.approach_speed = u0;
  std::string why;
  if (!config.IsValid(&why)) throw InputError(why);
  Trajectory run;
  const SimulationStatus status = Simulate(model, spec, config, &run);
  if (!status.ok()) {
    throw InputError((options.source.empty() ? "" : options.source + ": ") + "ship '" + ship.id + "', set '" +
                     set.name + "': " + status.message);
  }
  const ManoeuvreCharacteristics predicted = ComputeCharacteristics(run, spec, length, u0, &text);
  ValidationOptions validation;
  validation.metrics = ValidationMetrics(options.metrics, spec, predicted, measured);
  validation.uncertainty_std = options.uncertainty_std;
  validation.data_uncertainty_percent = options.data_uncertainty_percent;
  validation.ship = ship.id;
  validation.set = set.name;
  validation.trial = options.trial;
  validation.manoeuvre = spec.text;
  validation.u0 = u0;
  validation.u0_source = u0_source;
  validation.length = length;
  validation.uncertainty_file = options.uncertainty_file;
  Validate(predicted, measured, validation, summary);
  summary->u0 = u0;
  summary->u0_source = u0_source;
  summary->length = length;
}

namespace {

Json NumberOrNull(const std::optional<double>& v) { return v ? Json(*v) : Json(); }

std::optional<double> Find(const std::map<std::string, double>& metrics, const std::string& name) {
  const auto it = metrics.find(name);
  return it != metrics.end() ? std::optional<double>(it->second) : std::nullopt;
}

Json RowJson(const ValidationRow& r) {
  Json row = Json::Object();
  row.Set("metric", r.metric);
  row.Set("predicted", NumberOrNull(r.predicted));
  row.Set("measured", NumberOrNull(r.measured));
  row.Set("error_percent", NumberOrNull(r.error_percent));
  row.Set("E", NumberOrNull(r.e));
  row.Set("U_SN", NumberOrNull(r.u_sn));
  row.Set("U_D", NumberOrNull(r.u_d));
  row.Set("U_V", NumberOrNull(r.u_v));
  row.Set("validated", r.validated ? Json(*r.validated) : Json());
  return row;
}

}  // namespace

void Validate(const ManoeuvreCharacteristics& predicted, const ManoeuvreCharacteristics& measured,
              const ValidationOptions& options, ValidationSummary* summary) {
  *summary = ValidationSummary();
  const std::map<std::string, double> s_metrics = NumericMetrics(predicted);
  const std::map<std::string, double> d_metrics = NumericMetrics(measured);
  Json rows = Json::Array();
  for (const std::string& name : options.metrics) {
    ValidationRow r;
    r.metric = name;
    r.predicted = Find(s_metrics, name);
    r.measured = Find(d_metrics, name);
    if (r.predicted && r.measured) {
      const double s = *r.predicted, d = *r.measured;
      if (d != 0.0) r.error_percent = (s - d) / d * 100.0;
      r.e = d - s;
      const auto it = options.uncertainty_std.find(name);
      if (it != options.uncertainty_std.end()) {
        r.u_sn = options.coverage_factor * it->second;
        r.u_d = options.data_uncertainty_percent / 100.0 * std::abs(d);
        r.u_v = std::hypot(*r.u_d, *r.u_sn);
        r.validated = std::abs(*r.e) <= *r.u_v;
        ++summary->compared;
        if (*r.validated) ++summary->validated;
      }
    }
    rows.Push(RowJson(r));
    summary->rows.push_back(r);
  }

  Json& doc = summary->document;
  doc = Json::Object();
  doc.Set("ship", options.ship).Set("set", options.set).Set("trial", options.trial).Set("manoeuvre", options.manoeuvre);
  doc.Set("U0_mps", options.u0).Set("U0_source", options.u0_source).Set("L_m", options.length);
  doc.Set("uncertainty", options.uncertainty_file.empty() ? Json() : Json(options.uncertainty_file));
  doc.Set("coverage_factor", options.coverage_factor).Set("data_uncertainty_percent", options.data_uncertainty_percent);
  doc.Set("error_percent_definition", "(S - D)/D * 100").Set("E_definition", "D - S");
  doc.Set("rows", rows);
}

}  // namespace shipfit
