#include "fit_job.h"

#include <chrono>
#include <exception>

#include "shipfit/core/error.h"
#include "shipfit/core/text.h"
#include "shipfit/workflows/fit.h"

namespace shipfit::gui {

namespace {

double Now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace

std::set<std::string> FitSetup::Preset(const CoefficientSet& set, bool linear) {
  try {
    const std::vector<std::string> free = SelectFreeCoefficients(set, linear ? "linear" : "nonlinear", "");
    return std::set<std::string>(free.begin(), free.end());
  } catch (const InputError&) {
    return {};  // the set has no such coefficient: nothing ticked
  }
}

FitJob::~FitJob() {
  cancel_.store(true);
  Join();
}

void FitJob::Join() {
  if (thread_.joinable()) thread_.join();
}

double FitJob::seconds() const {
  const double start = start_time_.load();
  if (start <= 0) return 0.0;
  const double end = end_time_.load();
  return (end >= 0 ? end : Now()) - start;
}

std::vector<double> FitJob::CostHistory() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return history_;
}

bool FitJob::TakeOutcome(FitOutcome* outcome) {
  if (running_.load()) return false;
  std::lock_guard<std::mutex> lock(mutex_);
  if (!outcome_) return false;
  *outcome = std::move(*outcome_);
  outcome_.reset();
  return true;
}

bool FitJob::Start(AppState* state, const FitSetup& setup) {
  MessageLog& log = state->log();
  if (running_.load()) {
    log.Error("fit: a fit is already running (cancel it first)");
    return false;
  }
  Join();  // a finished thread
  const Model* model = state->model();
  if (model == nullptr) {
    log.Error("fit: no model to fit: " + state->model_error());
    return false;
  }
  if (setup.free.empty()) {
    log.Error("fit: no free coefficient (tick them in the Fit column of the Coefficients tab, or use a preset)");
    return false;
  }
  for (const std::string& name : setup.free) {
    if (model->IndexOf(name) < 0) {
      log.Error("fit: free coefficient '" + name + "' is not in the model of set '" + state->set()->name +
                "' (with the linear equations only degree-1 terms are in the model)");
      return false;
    }
  }
  if (setup.trial_files.empty()) {
    log.Error("fit: give at least one trial CSV");
    return false;
  }
  Request request;
  request.subject = *state->model_subject();
  request.simulation = state->Config();
  request.current_spec = state->spec();
  FitOutcome outcome;
  try {
    for (const std::string& file : setup.trial_files) {
      Trajectory data = ReadTrajectoryCsv(file);
      outcome.measured.push_back(data);
      request.trials.push_back(PrepareTrial(file, std::move(data)));
    }
  } catch (const std::exception& e) {
    log.Error(std::string("fit: ") + e.what());
    return false;
  }
  // The workflow's text settings for the Fit tab's: the free list (in name order), no physical
  // ranges as bounds, the shooting of the tab; the defaults otherwise.
  FitWorkflowOptions& options = request.options;
  IdentificationOptions& identification = options.identification;
  for (const std::string& name : setup.free) options.setup.free += (options.setup.free.empty() ? "" : ",") + name;
  options.setup.default_bounds = false;
  identification.shooting = setup.shooting;
  identification.segment_length = setup.segment_length;
  identification.max_iterations = setup.max_iterations;
  identification.verbose = false;
  identification.threads = 1;
  options.setup.shooting = ShootingToString(identification);
  options.tool = "shipfit-gui";
  std::string why;
  if (!identification.IsValid(&why)) {
    log.Error("fit: " + why);
    return false;
  }
  identification.cancel = [this] { return cancel_.load(); };
  identification.progress = [this](int iteration, double cost) {
    if (iteration == 0) stage_.fetch_add(1);
    iteration_.store(iteration);
    cost_.store(cost);
    std::lock_guard<std::mutex> lock(mutex_);
    history_.push_back(cost);
  };
  outcome.start = model->parameters();
  outcome.ship_id = state->ship()->id;
  outcome.set_name = state->set()->name;
  outcome.database_generation = state->database_generation();
  outcome.trial_files = setup.trial_files;

  {
    std::lock_guard<std::mutex> lock(mutex_);
    history_.clear();
    outcome_.reset();
  }
  cancel_.store(false);
  iteration_.store(-1);
  stage_.store(0);
  cost_.store(0.0);
  start_time_.store(Now());
  end_time_.store(-1.0);
  running_.store(true);
  log.Info("fit started: " + std::to_string(setup.free.size()) + " free (" + options.setup.free + "), " +
           std::to_string(setup.trial_files.size()) + " trial(s)");
  thread_ = std::thread(&FitJob::Run, this, std::move(request), std::move(outcome));
  return true;
}

void FitJob::Run(Request request, FitOutcome outcome) {
  outcome.fitted = outcome.start;
  FitWorkflowResult result;
  try {
    RunFitWorkflow(request.subject, request.trials, request.options, &result);
    outcome.ok = true;
  } catch (const std::exception& e) {
    outcome.error = e.what();
  }
  outcome.cancelled = cancel_.load();
  outcome.summary = std::move(result.summary);
  if (outcome.ok) {
    outcome.fitted = std::move(result.parameters);
    outcome.values = std::move(result.fitted);
    outcome.report = std::move(result.report);
    // Before/after comparison on the first trial's manoeuvre.
    try {
      const std::string text = ManoeuvreOfTrial(request.trials.front().data, ManoeuvreLookup::kCommentText).text;
      const ManoeuvreSpec spec = text.empty() ? request.current_spec : ManoeuvreSpec::Parse(text);
      outcome.comparison_manoeuvre = spec.text;
      const Model& model = *result.model;
      outcome.before = AppState::SimulateRun(model, outcome.start, spec, request.simulation, request.subject.ship);
      outcome.after = AppState::SimulateRun(model, outcome.fitted, spec, request.simulation, request.subject.ship);
    } catch (const std::exception& e) {
      outcome.before.error = outcome.after.error = e.what();
    }
  }
  {
    std::lock_guard<std::mutex> lock(mutex_);
    outcome.cost_history = history_;
    outcome_ = std::move(outcome);
  }
  end_time_.store(Now());
  running_.store(false);
}

}  // namespace shipfit::gui
