// The FIT.json document of `shipfit fit` (docs/identification.md): every value in the set's own
// (stored) convention.
#include <cmath>

#include "shipfit/analysis/manoeuvre_characteristics.h"
#include "shipfit/coefficients/schema.h"
#include "shipfit/core/angles.h"
#include "shipfit/core/error.h"
#include "shipfit/manoeuvres/manoeuvre.h"
#include "shipfit/prediction/trial_manoeuvre.h"
#include "shipfit/version.h"
#include "shipfit/workflows/fit.h"

namespace shipfit {

namespace {

// Above this |correlation| a pair of estimates is flagged: the trials hardly tell them apart.
constexpr double kFlaggedCorrelation = 0.95;

Json CoefficientsJson(const Model& model, const IdentificationSummary& summary) {
  Json coefficients = Json::Array();
  const std::vector<FittedCoefficient> stored = FittedCoefficients(model, summary);
  for (std::size_t k = 0; k < summary.coefficients.size(); ++k) {
    const CoefficientEstimate& e = summary.coefficients[k];
    Json c = Json::Object();
    c.Set("name", e.name).Set("start", stored[k].start).Set("value", stored[k].value);
    c.Set("std_error", e.std_error >= 0 ? Json(e.std_error) : Json());
    c.Set("std_error_classic", e.std_error_classic >= 0 ? Json(e.std_error_classic) : Json());
    c.Set("relative_change", e.start != 0 ? Json((e.value - e.start) / e.start) : Json());
    c.Set("relative_std_error", e.std_error >= 0 && e.value != 0 ? Json(e.std_error / std::abs(e.value)) : Json());
    c.Set("at_bound", e.at_bound);
    if (e.prior) {
      c.Set("prior_sigma", e.prior->sigma);
      c.Set("posterior_prior_ratio", e.posterior_prior_ratio >= 0 ? Json(e.posterior_prior_ratio) : Json());
      c.Set("prior_dominated", e.posterior_prior_ratio > 0.9);
    }
    coefficients.Push(c);
  }
  return coefficients;
}

Json CorrelationJson(const Model& model, const IdentificationSummary& summary) {
  Json names = Json::Array();
  for (const auto& e : summary.coefficients) names.Push(e.name);
  Json correlation = Json::Object();
  correlation.Set("names", names);
  Json matrix = Json::Array();
  Json flagged = Json::Array();
  const Eigen::MatrixXd rho = StoredCorrelation(model, summary);
  for (Eigen::Index a = 0; a < rho.rows(); ++a) {
    std::vector<double> row;
    for (Eigen::Index b = 0; b < rho.cols(); ++b) {
      row.push_back(rho(a, b));
      if (b > a && std::abs(rho(a, b)) > kFlaggedCorrelation) {
        flagged.Push(Json::Object()
                         .Set("a", summary.coefficients[static_cast<std::size_t>(a)].name)
                         .Set("b", summary.coefficients[static_cast<std::size_t>(b)].name)
                         .Set("rho", rho(a, b)));
      }
    }
    matrix.Push(Json(row));
  }
  correlation.Set("matrix", matrix);
  correlation.Set("flagged_pairs", flagged);
  return correlation;
}

Json TrialJson(const Model& model, const Trial& trial, const TrialReport& tr) {
  static const char* const kChannelKeys[] = {"x_m", "y_m", "psi_deg", "u_mps", "v_mps", "r_degps", "delta_deg"};
  Json t = Json::Object();
  t.Set("file", tr.file);
  Json init = Json::Object();
  init.Set("u_mps", tr.initial_state[kU]).Set("v_mps", tr.initial_state[kV]);
  init.Set("r_degps", RadToDeg(tr.initial_state[kR])).Set("x_m", tr.initial_state[kX0]);
  init.Set("y_m", tr.initial_state[kY0]).Set("psi_deg", RadToDeg(tr.initial_state[kPsi]));
  t.Set("initial_state", init);
  Json before = Json::Object(), after = Json::Object();
  for (const auto& info : ChannelTable()) {
    const int c = static_cast<int>(info.channel);
    if (tr.rms_after[c] < 0 && tr.rms_before[c] < 0) continue;
    const double f = 1.0 / info.to_si;
    before.Set(kChannelKeys[c], tr.rms_before[c] >= 0 ? Json(tr.rms_before[c] * f) : Json());
    after.Set(kChannelKeys[c], tr.rms_after[c] >= 0 ? Json(tr.rms_after[c] * f) : Json());
  }
  t.Set("rms", after).Set("rms_before", before);
  t.Set("diverged", tr.diverged);
  t.Set("divergence_time_s", tr.diverged ? Json(tr.divergence_time) : Json());
  t.Set("divergence_reason", tr.diverged ? Json(tr.divergence_reason) : Json());
  // Characteristics measured vs re-simulated, when the trial names its manoeuvre.
  const std::string spec_text = ManoeuvreOfTrial(trial.data, ManoeuvreLookup::kCommentText).text;
  if (!spec_text.empty()) {
    try {
      const ManoeuvreSpec spec = ManoeuvreSpec::Parse(spec_text);
      std::string ignored;
      t.Set("manoeuvre", spec_text);
      t.Set("characteristics_measured",
            ToJson(ComputeCharacteristics(trial.data, spec, model.length(), tr.initial_state[kU], &ignored)));
      t.Set("characteristics_resimulated",
            ToJson(ComputeCharacteristics(tr.resimulated, spec, model.length(), tr.initial_state[kU], &ignored)));
    } catch (const InputError& e) {
      t.Set("characteristics_note", e.what());
    }
  }
  return t;
}

}  // namespace

Json FitReport(const Model& model, const Ship& ship, const CoefficientSet& set, const std::vector<Trial>& trials,
               const IdentificationOptions& identification, const std::string& command, const std::string& start_note,
               const IdentificationSummary& summary) {
  Json report = Json::Object();
  report.Set("shipfit_version", SHIPFIT_VERSION_STRING).Set("command", command);
  report.Set("ship", ship.id).Set("set", set.name).Set("start", start_note).Set("shooting", summary.shooting);
  report.Set("initial_cost", summary.initial_cost).Set("final_cost", summary.final_cost);
  report.Set("iterations", summary.iterations)
      .Set("termination", EnumToString(kIdentificationTerminationTable, summary.termination));
  report.Set("converged", summary.converged).Set("message", summary.message);
  report.Set("time_s", summary.seconds).Set("rejected_simulations", summary.rejected_simulations);
  report.Set("model_family", model.family().name);
  report.Set("reference_speed", summary.reference_speed);
  report.Set("initial_state", EnumToString(kInitialStateModeTable, identification.initial_state));
  Json notes = Json::Array();
  for (const std::string& n : summary.notes) notes.Push(n);
  report.Set("notes", notes);
  report.Set("num_residuals", summary.num_residuals).Set("residual_variance", summary.residual_variance);
  report.Set("coefficients", CoefficientsJson(model, summary));
  report.Set("correlation", CorrelationJson(model, summary));
  report.Set("covariance_ok", summary.covariance_ok);
  report.Set("condition_number", summary.condition_number);
  // Which covariance std_error, the correlations, the write-back, uncertainty and the report use.
  report.Set("std_error_kind", summary.covariance_kind.empty() ? Json() : Json(summary.covariance_kind));
  const Eigen::VectorXd& singular = summary.singular_values;
  const std::vector<double> sv(singular.data(), singular.data() + singular.size());
  report.Set("singular_values", Json(sv));
  Json weakest = Json::Array();
  for (int j = 0; j < summary.weakest_combination.size(); ++j) {
    weakest.Push(
        Json::Object().Set("name", summary.coefficients[j].name).Set("weight", summary.weakest_combination[j]));
  }
  report.Set("weakest_combination", weakest);
  Json trial_reports = Json::Array();
  for (std::size_t k = 0; k < summary.trials.size(); ++k) {
    trial_reports.Push(TrialJson(model, trials[k], summary.trials[k]));
  }
  report.Set("trials", trial_reports);
  return report;
}

}  // namespace shipfit
