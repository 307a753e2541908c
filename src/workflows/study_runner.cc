// RunStudy: the computations of `shipfit report` (the HTML is the tool's; docs/report.md).
#include "shipfit/workflows/study.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <utility>

#include "shipfit/analysis/manoeuvre_characteristics.h"
#include "shipfit/analysis/sensitivity.h"
#include "shipfit/analysis/uncertainty.h"
#include "shipfit/core/enum_table.h"
#include "shipfit/core/error.h"
#include "shipfit/core/threads.h"
#include "shipfit/core/text.h"
#include "shipfit/manoeuvres/simulate.h"
#include "shipfit/prediction/predict.h"
#include "shipfit/prediction/trial_manoeuvre.h"
#include "shipfit/workflows/analysis.h"
#include "shipfit/workflows/crossval.h"
#include "shipfit/workflows/fit.h"
#include "shipfit/workflows/trial_analysis.h"
#include "shipfit/workflows/validation.h"

namespace shipfit {

namespace {

// What one RunStudy() works on.
struct Run {
  const Study& study;
  const StudyOptions& options;
  StudyResult* c;
  const Ship& ship() const { return study.ship(); }
  const CoefficientSet& set() const { return study.set(); }
  void Progress(const std::string& line) const {
    if (options.progress) options.progress(line);
  }
};

// A propelled model (MMG) runs at its self-propulsion revolutions unless the study says otherwise.
void DefaultInputs(const Model& model, InputSchedule* inputs) {
  if (model.NeedsRevolutions() && !inputs->n.given) inputs->SetSelfPropelled();
}

// Simulates a manoeuvre as `shipfit simulate` does (Dormand-Prince, tolerance 1e-8, 1 s samples,
// every extra channel), with the comments the characteristics need. Not RunManoeuvre(): its
// RUN.json adds keys (U0_mps, integrator_steps, rpm_rps) that the report's tables would list as
// characteristics, and its run file's comments are the CLI's provenance.
Trajectory SimulateRun(const Model& model, const ManoeuvreSpec& spec, double u0, const std::string& context) {
  SimulationConfig config;
  DefaultInputs(model, &config.inputs);
  config.integrator.type = IntegratorType::kDormandPrince;
  config.integrator.tolerance = kReferenceTolerance;
  config.approach_speed = u0;
  config.sample = 1.0;
  Trajectory run;
  const SimulationStatus status = Simulate(model, spec, config, &run);
  if (!status.ok()) throw InputError(context + ": " + spec.text + ": " + status.message);
  std::string executes;
  for (double t : status.execute_times) executes += (executes.empty() ? "" : " ") + FormatDouble(t);
  run.comments = {"manoeuvre: " + spec.text, "U0_mps: " + FormatDouble(u0), "L_m: " + FormatDouble(model.length()),
                  "execute_times_s: " + executes};
  return run;
}

ManoeuvreCharacteristics Characteristics(const Trajectory& run, const ManoeuvreSpec& spec, double length, double u0) {
  std::string text;
  return ComputeCharacteristics(run, spec, length, u0, &text);
}

void Preflight(const Run& run) {
  StudyResult* c = run.c;
  const Study& s = run.study;
  c->db_model = BuildModel(run.ship(), run.set(), ModelOptions());
  c->length = c->db_model->length();
  c->u0 = c->db_model->design_speed();
  if (const auto b = run.ship().Get("B")) c->beam = *b, c->beam_assumed = false;

  // Trials: characteristics of the record (a trial that does not fit its manoeuvre fails here).
  for (const StudyTrial& t : s.trials) {
    StudyTrialResult r;
    r.u0 = TrialApproachSpeed(t.data, c->u0, &r.u0_source);
    try {
      CheckZigzagRudder(t.path, t.data, t.spec);  // a turn analysed as a zigzag would "pass"
      r.measured_c = Characteristics(t.data, t.spec, c->length, r.u0);
    } catch (const InputError& e) {
      throw InputError(s.Where(t.line, "<trial file=\"" + t.file + "\">: " + e.what()));
    }
    c->trials.push_back(std::move(r));
  }
  if (s.fit) {
    for (std::size_t k : s.fit->trials) {
      try {
        c->fit_trials.push_back(PrepareTrial(s.trials[k].path, s.trials[k].data));
      } catch (const InputError& e) {
        throw InputError(s.Where(s.fit->line, std::string("<fit>: ") + e.what()));
      }
    }
  }
  // Manoeuvres with the database coefficients (fast): a spec that cannot be simulated fails here.
  for (const StudyManoeuvre& m : s.manoeuvres) {
    StudyManoeuvreResult r;
    r.m = &m;
    r.u0 = m.speed > 0 ? m.speed : c->u0;
    try {
      if (!m.run_file.empty()) {
        r.db_run = ReadTrajectoryCsv(m.run_file);
        double parsed = 0;
        if (ParseDouble(r.db_run.Comment("U0_mps"), &parsed) && parsed > 0) r.u0 = parsed;
      } else {
        r.db_run = SimulateRun(*c->db_model, m.spec, r.u0, "ship '" + run.ship().id + "', set '" + run.set().name + "'");
      }
      r.db_c = Characteristics(r.db_run, m.spec, c->length, r.u0);
    } catch (const InputError& e) {
      throw InputError(s.Where(m.line, "<manoeuvre spec=\"" + m.spec.text + "\">: " + e.what()));
    }
    for (std::size_t k = 0; k < s.trials.size(); ++k) {
      if (s.trials[k].spec.text == m.spec.text) r.trials.push_back(k), c->trials[k].shown = true;
    }
    c->manoeuvres.push_back(std::move(r));
  }
  // Metric names of the analyses, against one base run of each manoeuvre.
  auto check_metrics = [&](int line, const char* element, const ManoeuvreSpec& spec, const SimulationConfig& config,
                           const std::vector<std::string>& metrics, const std::vector<std::string>& plot_metrics) {
    Trajectory run;
    ManoeuvreCharacteristics base;
    std::string why;
    SimulationConfig with_inputs = config;
    DefaultInputs(*c->db_model, &with_inputs.inputs);
    if (!SimulateCharacteristics(*c->db_model, spec, with_inputs, c->db_model->parameters(), &run, &base, &why)) {
      throw InputError(s.Where(line, std::string("<") + element + ">: manoeuvre " + spec.text + ": " + why));
    }
    try {
      const std::vector<std::string> selected = SelectMetrics(base, spec, metrics);
      for (const std::string& m : plot_metrics) {
        if (std::find(selected.begin(), selected.end(), m) == selected.end()) {
          throw InputError("plot_metrics: '" + m + "' is not among the analysed metrics (" + JoinNames(selected) + ")");
        }
      }
    } catch (const InputError& e) {
      throw InputError(s.Where(line, std::string("<") + element + ">: " + e.what()));
    }
  };
  for (const StudySensitivity& a : s.sensitivities) {
    if (a.file.empty()) check_metrics(a.line, "sensitivity", a.spec, SensitivitySimulationConfig(), a.metrics, {});
  }
  for (const StudyUncertainty& a : s.uncertainties) {
    if (!a.file.empty()) continue;
    check_metrics(a.line, "uncertainty", a.spec, UncertaintySimulationConfig(), a.metrics, a.plot_metrics);
    if (!a.from_fit) {
      try {
        RelativeSigmaDistribution(*c->db_model, a.sigma, a.coefficients);
      } catch (const InputError& e) {
        throw InputError(s.Where(a.line, std::string("<uncertainty>: ") + e.what()));
      }
    }
  }
  if (s.fit && s.fit->prior_sigma > 0) {
    for (const std::string& n : s.fit->free) {
      if (c->db_model->parameters()[static_cast<std::size_t>(c->db_model->IndexOf(n))] == 0.0) {
        throw InputError(s.Where(s.fit->line, "<fit>: prior_sigma: '" + n + "' starts at zero"));
      }
    }
  }
}

// The <fit>: `shipfit fit` with the study's settings; the fitted set keeps the shortest text of
// every fitted value (Quantity::FromValue), so its model has the fitted doubles exactly.
void RunFit(const Run& run) {
  StudyResult* c = run.c;
  const Study& s = run.study;
  const StudyFit& f = *s.fit;
  FitWorkflowOptions options;
  for (const std::string& n : f.free) options.setup.free += (options.setup.free.empty() ? "" : ",") + n;
  options.setup.shooting = f.shooting_text;
  options.setup.sigma = f.sigma_text;
  options.setup.prior_sigma = f.prior_sigma;
  DefaultInputs(*c->db_model, &options.identification.inputs);
  options.identification.max_iterations = f.max_iterations;
  options.identification.threads = ThreadCount(run.options.threads);
  options.identification.verbose = false;
  options.write_back.value_digits = 0;
  options.write_back.std_error_digits = 0;
  options.write_back.source = "shipfit report fit";
  FitWorkflowResult fit;
  try {
    RunFitWorkflow(s.db, s.ship_id, s.set_name, c->fit_trials, options, &fit);
  } catch (const InputError& e) {
    throw InputError(s.Where(f.line, std::string("<fit>: ") + e.what()));
  }
  c->has_fit = true;
  c->fit = std::move(fit.summary);
  c->fit_report = std::move(fit.report);
  c->fitted_parameters = std::move(fit.parameters);
  const Ship& fitted_ship = fit.database.FindShip(s.ship_id);
  c->fitted_set = fitted_ship.FindSet(s.set_name);
  c->fit_model = BuildModel(fitted_ship, c->fitted_set, ModelOptions());
}

void RunPredictions(const Run& run) {
  StudyResult* c = run.c;
  const Study& s = run.study;
  for (StudyManoeuvreResult& r : c->manoeuvres) {
    if (!c->fit_model) break;
    try {
      r.fit_run = SimulateRun(*c->fit_model, r.m->spec, r.u0, "fitted coefficients");
      r.fit_c = Characteristics(r.fit_run, r.m->spec, c->length, r.u0);
      r.has_fit = true;
    } catch (const InputError& e) {
      r.fit_error = e.what();
    }
  }
  for (std::size_t k = 0; k < c->trials.size(); ++k) {
    StudyTrialResult& r = c->trials[k];
    const StudyTrial& t = s.trials[k];
    try {
      r.db_run = SimulateRun(*c->db_model, t.spec, r.u0, "database coefficients");
      r.db_c = Characteristics(r.db_run, t.spec, c->length, r.u0);
    } catch (const InputError& e) {
      throw InputError(s.Where(t.line, "<trial file=\"" + t.file + "\">: " + e.what()));
    }
    if (c->fit_model) {
      try {
        r.fit_run = SimulateRun(*c->fit_model, t.spec, r.u0, "fitted coefficients");
        r.fit_c = Characteristics(r.fit_run, t.spec, c->length, r.u0);
        r.has_fit = true;
      } catch (const InputError& e) {
        r.fit_error = e.what();
      }
    }
    // The held-out measure: the trial predicted from its own measured state and inputs.
    try {
      PredictionOptions options;
      DefaultInputs(*c->db_model, &options.inputs);
      Trajectory data = t.data;
      if (ManoeuvreOfTrial(data, ManoeuvreLookup::kCommentText).comment.empty()) {
        data.comments.push_back("manoeuvre: " + t.spec.text);
      }
      const std::vector<PredictionTrial> one = {{t.file, data}};
      PredictionSummary db_summary;
      Predict(*c->db_model, one, options, &db_summary);
      r.db_prediction = db_summary.trials.front();
      if (c->fit_model) {
        PredictionSummary fit_summary;
        Predict(*c->fit_model, one, options, &fit_summary);
        r.fit_prediction = fit_summary.trials.front();
      }
    } catch (const InputError& e) {
      r.prediction_error = e.what();
    }
  }
}

void RunSensitivity(const Run& run, const StudySensitivity& a) {
  StudyResult* c = run.c;
  StudySensitivityResult r;
  r.a = &a;
  if (!a.file.empty()) {
    r.data = a.reused;
    c->sensitivities.push_back(std::move(r));
    return;
  }
  SensitivityOptions options;
  DefaultInputs(c->model(a.fitted), &options.simulation.inputs);
  options.coefficients = a.coefficients;
  options.metrics = a.metrics;
  options.threads = run.options.threads;
  SensitivitySummary summary;
  ComputeSensitivity(c->model(a.fitted), a.spec, options, &summary);
  r.data = SensitivityStudyJson(a.spec, summary);
  r.computed = true;
  r.simulations = summary.simulations;
  r.failed = summary.failed_simulations;
  r.seconds = summary.seconds;
  r.notes = summary.notes;
  c->sensitivities.push_back(std::move(r));
}

void RunUncertainty(const Run& run, const StudyUncertainty& a) {
  StudyResult* c = run.c;
  const Study& s = run.study;
  StudyUncertaintyResult r;
  r.a = &a;
  if (!a.file.empty()) {
    r.data = a.reused;
    c->uncertainties.push_back(std::move(r));
    return;
  }
  const Model& model = c->model(a.fitted);
  if (a.from_fit) {
    if (!c->fit.covariance_ok) {
      r.error = "the fit has no covariance (the free coefficients are not identifiable): no uncertainty from the fit";
      c->uncertainties.push_back(std::move(r));
      return;
    }
    r.distribution = FitCovarianceDistribution(c->fit);
  } else {
    r.distribution = RelativeSigmaDistribution(model, a.sigma, a.coefficients);
  }
  UncertaintyOptions options;
  DefaultInputs(model, &options.simulation.inputs);
  options.samples = a.samples;
  options.seed = a.seed;
  options.threads = run.options.threads;
  options.metrics = a.metrics;
  options.keep_values = true;
  try {
    PropagateUncertainty(model, a.spec, r.distribution, options, &r.summary);
  } catch (const InputError& e) {
    throw InputError(s.Where(a.line, std::string("<uncertainty>: ") + e.what()));
  }
  r.computed = true;
  r.data = UncertaintyStudyJson(a.spec, r.summary);
  // Nominal run and the runs of the bands (the first band_samples draws of the same stream).
  const double u0 = model.design_speed();
  r.nominal_run = SimulateRun(model, a.spec, u0, "uncertainty nominal");
  r.nominal_c = Characteristics(r.nominal_run, a.spec, c->length, u0);
  if (a.band_samples > 0) {
    std::vector<std::vector<double>> samples;
    DrawParameterSamples(model, r.distribution, std::min(a.band_samples, a.samples), a.seed, &samples, nullptr);
    SimulationConfig config = UncertaintySimulationConfig();
    DefaultInputs(model, &config.inputs);
    config.extra_channels = true;
    for (const std::vector<double>& p : samples) {
      Trajectory run;
      const SimulationStatus status = Simulate(model, a.spec, config, &run, &p);
      if (status.ok()) r.band_runs.push_back(std::move(run));
    }
  }
  c->uncertainties.push_back(std::move(r));
}

// The uncertainty analysis that gives U_SN for a trial's manoeuvre: the first of the same spec with
// metrics; -1 when none.
// The <crossval>: `shipfit crossval` with the study's settings over its trials (or the reused CV.json).
void RunCrossval(const Run& run, const StudyCrossval& a) {
  StudyResult* c = run.c;
  StudyCrossvalResult r;
  r.a = &a;
  if (!a.file.empty()) {
    r.data = a.reused;
    c->crossval = std::move(r);
    return;
  }
  const Study& s = run.study;
  CrossValidationOptions options;
  options.fit.setup = a.setup;
  options.fit.setup.where = " of ship '" + s.ship_id + "' (" + s.ship_path + ")";
  // Records with their revolutions (n_rps) are fitted and predicted with them, as `shipfit crossval` does;
  // a propelled model's trials without them run at the self-propulsion revolutions.
  bool recorded_n = true;
  for (std::size_t k : a.trials) recorded_n = recorded_n && s.trials[k].data.FindExtra("n_rps") != nullptr;
  if (!recorded_n) DefaultInputs(*c->db_model, &options.fit.identification.inputs);
  options.fit.identification.initial_state = a.initial_state;
  options.fit.identification.max_iterations = a.max_iterations;
  options.fit.identification.verbose = false;
  options.fit.command = "shipfit report " + s.path;
  options.folds = a.folds;
  options.threads = run.options.threads;
  options.prediction.horizons = a.horizons;
  options.prediction.inputs = options.fit.identification.inputs;
  std::vector<PredictionTrial> trials;
  for (std::size_t k : a.trials) {
    Trajectory data = s.trials[k].data;
    if (ManoeuvreOfTrial(data, ManoeuvreLookup::kCommentText).comment.empty()) {
      data.comments.push_back("manoeuvre: " + s.trials[k].spec.text);
    }
    trials.push_back({s.trials[k].path, std::move(data)});
  }
  const auto start = std::chrono::steady_clock::now();
  CrossValidationResult cv;
  try {
    std::string why;
    if (!options.IsValid(&why)) throw InputError(why);
    RunCrossValidation(s.db, s.ship_id, s.set_name, trials, options, &cv);
  } catch (const InputError& e) {
    throw InputError(s.Where(a.line, std::string("<crossval>: ") + e.what()));
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  r.data = ToJson(cv);
  r.computed = true;
  c->crossval = std::move(r);
}

int UncertaintyFor(const StudyResult& result, const ManoeuvreSpec& spec) {
  for (std::size_t k = 0; k < result.uncertainties.size(); ++k) {
    const StudyUncertaintyResult& u = result.uncertainties[k];
    if (u.a->spec.text == spec.text && u.data["metrics"].type() == Json::Type::kObject) return static_cast<int>(k);
  }
  return -1;
}

// Every trial against its database and fitted predictions (Validate), after the uncertainties.
void RunValidations(const Run& run) {
  StudyResult& result = *run.c;
  for (std::size_t k = 0; k < result.trials.size(); ++k) {
    StudyTrialResult& r = result.trials[k];
    const StudyTrial& t = run.study.trials[k];
    ValidationOptions options;
    options.metrics = ValidationMetrics({}, t.spec, r.db_c, r.measured_c);
    options.data_uncertainty_percent = t.data_uncertainty_percent;
    options.trial = t.path;
    options.manoeuvre = t.spec.text;
    options.u0 = r.u0;
    options.u0_source = r.u0_source;
    options.length = result.length;
    r.validation_uncertainty = UncertaintyFor(result, t.spec);
    const StudyUncertaintyResult* uq =
        r.validation_uncertainty >= 0 ? &result.uncertainties[static_cast<std::size_t>(r.validation_uncertainty)]
                                      : nullptr;
    ValidationOptions db_options = options, fit_options = options;
    if (uq != nullptr) {
      const std::map<std::string, double> std_dev = UncertaintyStd(uq->data, "<uncertainty> of " + t.spec.text);
      (uq->a->fitted ? fit_options : db_options).uncertainty_std = std_dev;
    }
    Validate(r.db_c, r.measured_c, db_options, &r.db_validation);
    if (r.has_fit) Validate(r.fit_c, r.measured_c, fit_options, &r.fit_validation);
  }
}

}  // namespace

void RunStudy(const Study& study, const StudyOptions& options, StudyResult* result) {
  *result = StudyResult();
  const Run run{study, options, result};
  Preflight(run);
  run.Progress("checked the study and simulated the manoeuvres with the database coefficients");
  if (study.fit) {
    RunFit(run);
    run.Progress(std::string("fit ") + (result->fit.converged ? "converged" : "did not converge") + " in " +
                 std::to_string(result->fit.iterations) + " iterations");
  }
  RunPredictions(run);
  run.Progress("simulated the trials' manoeuvres" + std::string(result->fit_model ? " and the fitted predictions" : ""));
  for (const StudySensitivity& a : study.sensitivities) {
    RunSensitivity(run, a);
    run.Progress("sensitivity of " + a.spec.text + (a.file.empty() ? "" : " (reused)"));
  }
  for (const StudyUncertainty& a : study.uncertainties) {
    RunUncertainty(run, a);
    run.Progress("uncertainty of " + a.spec.text + (a.file.empty() ? "" : " (reused)"));
  }
  RunValidations(run);
  if (study.crossval) {
    RunCrossval(run, *study.crossval);
    run.Progress("cross-validation" + std::string(study.crossval->file.empty() ? "" : " (reused)") + ": " +
                 result->crossval->data["verdict"].AsString());
  }
}

}  // namespace shipfit
