#include "session.h"

#include "shipfit/core/text.h"

namespace shipfit::gui {

void Session::BeginFrame() {
  plots.clear();
  FitOutcome outcome;
  if (fit.TakeOutcome(&outcome)) {
    if (!outcome.ok) {
      state.log().Error("fit failed: " + outcome.error + " (the coefficients are unchanged)");
    } else if (outcome.cancelled) {
      state.log().Warning("fit cancelled after " + std::to_string(outcome.summary.iterations) +
                          " iteration(s); the partial result is shown, nothing is changed unless accepted");
    } else if (!outcome.summary.converged) {
      state.log().Warning("fit did not converge (" + EnumToString(kIdentificationTerminationTable, outcome.summary.termination) + ": " + outcome.summary.message +
                          "); review before accepting");
    } else {
      state.log().Info("fit converged: cost " + FormatValue(outcome.summary.initial_cost) + " -> " +
                       FormatValue(outcome.summary.final_cost) + " in " + std::to_string(outcome.summary.iterations) +
                       " iterations; accept it in the Fit tab");
    }
    fit_outcome = std::move(outcome);
  }
}

bool Session::ElasticitiesCurrent() const {
  return elasticity.latest_generation() == state.generation() && !elasticity.busy();
}

void Session::RequestElasticities() {
  const std::uint64_t generation = state.generation();
  if (elasticity.requested_generation() == generation) return;  // current or on the way
  const Model* model = state.model();
  if (model == nullptr) return;
  ElasticityRequest request;
  request.generation = generation;
  request.model = state.shared_model();
  request.spec = state.spec();
  request.options = ElasticityOptions(state.Config());
  elasticity.Request(std::move(request));
}

std::vector<std::string> Session::FitTrialFiles() const {
  std::vector<std::string> files;
  for (const std::string& f : Split(ui.fit_trials, ',')) {
    const std::string t = Trim(f);
    if (!t.empty()) files.push_back(t);
  }
  if (files.empty() && state.trial() != nullptr) files.push_back(state.trial()->path);
  return files;
}

bool Session::StartFit() {
  FitSetup setup = fit_setup;
  setup.trial_files = FitTrialFiles();
  return fit.Start(&state, setup);
}

bool Session::AcceptFit() {
  if (!fit_outcome || !fit_outcome->ok) {
    state.log().Error("accept fit: there is no finished fit to accept");
    return false;
  }
  const FitOutcome& o = *fit_outcome;
  if (!state.ApplyFittedValues(o.database_generation, o.ship_id, o.set_name, o.values, o.trial_files)) return false;
  fit_outcome.reset();
  return true;
}

}  // namespace shipfit::gui
