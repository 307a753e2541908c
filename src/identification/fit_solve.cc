// The stages of Identify() (fit_problem.h): multiple shooting, then a single-shooting polish, or
// single shooting alone, each solved by Ceres with options.solver.
#include <chrono>
#include <cstdio>
#include <utility>

#include "fit_problem.h"
#include "shipfit/core/text.h"

namespace shipfit::internal {

namespace {

// One line per iteration on stderr (verbose), the progress callback, and the cancel check.
class ProgressPrinter : public ceres::IterationCallback {
 public:
  ProgressPrinter(bool verbose, const std::function<bool()>& cancel,
                  const std::function<void(int, double)>& progress, const std::string& stage)
      : verbose_(verbose), cancel_(cancel), progress_(progress), stage_(stage) {}
  ceres::CallbackReturnType operator()(const ceres::IterationSummary& s) override {
    if (verbose_) {
      std::fprintf(stderr, "[%s] iter %3d  cost %.6e  step %.3e  tr_radius %.2e  %s  %.2f s\n", stage_.c_str(),
                   s.iteration, s.cost, s.step_norm, s.trust_region_radius,
                   s.step_is_successful ? "ok" : "rejected", s.cumulative_time_in_seconds);
    }
    if (progress_) progress_(s.iteration, s.cost);
    if (cancel_ && cancel_()) return ceres::SOLVER_ABORT;
    return ceres::SOLVER_CONTINUE;
  }

 private:
  bool verbose_;
  const std::function<bool()>& cancel_;
  const std::function<void(int, double)>& progress_;
  std::string stage_;
};

// Before a stage whose iterations will be long, the time of one (SolverSettings::time_iteration_above):
// one residual and Jacobian evaluation, timed, its rejections not counted.
void NoteIterationTime(FitData* data, ceres::Problem* problem) {
  const IdentificationOptions& options = *data->options;
  if (!options.verbose) return;
  std::size_t samples = 0;
  for (const TrialSamples& s : data->samples) samples += s.t.size();
  const std::size_t free = static_cast<std::size_t>(data->free.size());
  if (static_cast<double>(samples) * static_cast<double>(free) < options.solver.time_iteration_above) return;
  ceres::Problem::EvaluateOptions evaluate;
  evaluate.num_threads = options.threads;
  double cost = 0.0;
  ceres::CRSMatrix jacobian;
  const int rejected = data->rejected.load();
  const auto start = std::chrono::steady_clock::now();
  problem->Evaluate(evaluate, &cost, nullptr, nullptr, &jacobian);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  data->rejected = rejected;
  if (seconds <= options.solver.note_iteration_above_s) return;
  std::fprintf(stderr, "note: one iteration will take about %.*f s (%zu samples, %zu free coefficients)\n",
               seconds < 10.0 ? 1 : 0, seconds, samples, free);
}

// Builds and solves the problem of one stage; nodes hold the node states (placed when empty,
// updated in place).
std::unique_ptr<ceres::Problem> SolveStage(FitData* data, bool multiple, std::vector<double>* theta, NodeStates* nodes,
                                           NodeSamples* node_samples, ceres::Solver::Summary* out) {
  auto problem = BuildFitProblem(data, multiple, theta, nodes, node_samples);
  NoteIterationTime(data, problem.get());
  const IdentificationOptions& options = *data->options;
  const SolverSettings& settings = options.solver;
  ceres::Solver::Options so;
  so.linear_solver_type = multiple ? settings.multiple_shooting_linear_solver : settings.single_shooting_linear_solver;
  so.trust_region_strategy_type = settings.trust_region_strategy;
  so.initial_trust_region_radius = settings.initial_trust_region_radius;
  so.max_num_consecutive_invalid_steps = settings.max_num_consecutive_invalid_steps;
  so.max_num_iterations = options.max_iterations;
  so.num_threads = options.threads;
  so.function_tolerance = settings.function_tolerance;
  so.gradient_tolerance = settings.gradient_tolerance;
  so.parameter_tolerance = settings.parameter_tolerance;
  // Progress goes through ProgressPrinter, not Ceres's own logging.
  so.logging_type = ceres::SILENT;
  so.minimizer_progress_to_stdout = false;
  if (options.check_gradients) {
    so.check_gradients = true;
    so.gradient_check_relative_precision = settings.gradient_check_relative_precision;
    so.gradient_check_numeric_derivative_relative_step_size =
        settings.gradient_check_numeric_derivative_relative_step_size;
  }
  ProgressPrinter printer(options.verbose, options.cancel, options.progress, multiple ? "multiple" : "single");
  so.callbacks.push_back(&printer);
  ceres::Solve(so, problem.get(), out);
  return problem;
}

// Single-shooting polish from the multiple-shooting estimate (the true output-error optimum), when
// that estimate simulates every trial open loop; a failed polish keeps the multiple-shooting result.
void Polish(FitData* data, std::vector<double>* theta, FitSolution* out) {
  const std::size_t trials = data->samples.size();
  const FreeMap& free = data->free;
  const std::vector<double> theta_ms = *theta;
  bool simulates = true;
  std::vector<double> p_ms = *data->base;
  for (int j = 0; j < free.size(); ++j) {
    const std::size_t jj = static_cast<std::size_t>(j);
    p_ms[static_cast<std::size_t>(free.index[jj])] = (*theta)[jj] * free.scale[jj];
  }
  for (std::size_t k = 0; k < trials; ++k) {
    data->initial_states[k] = out->nodes[k][0];
    std::vector<FitState> states;
    simulates = simulates && Resimulate(*data->model, p_ms, data->samples[k], data->initial_states[k], &states,
                                        data->speed_from_first);
  }
  if (!simulates) {
    out->stages_run.push_back("single polish skipped: the estimate does not simulate open loop");
    return;
  }
  NodeStates single_nodes(trials);
  NodeSamples single_samples(trials);
  ceres::Solver::Summary polish;
  auto polished = SolveStage(data, false, theta, &single_nodes, &single_samples, &polish);
  if (!polish.IsSolutionUsable()) {
    *theta = theta_ms;
    out->stages_run.push_back("single polish failed, multiple-shooting result kept");
    return;
  }
  out->problem = std::move(polished);
  ceres::Solver::Summary& ss = out->solver_summary;
  ss.iterations.insert(ss.iterations.end(), polish.iterations.begin(), polish.iterations.end());
  out->iterations = static_cast<int>(ss.iterations.size());
  ss.termination_type = polish.termination_type;
  ss.message = polish.message;
  ss.final_cost = polish.final_cost;
  // Move, not copy: the problem holds pointers into these node arrays.
  out->nodes = std::move(single_nodes);
  out->node_samples = std::move(single_samples);
  out->stages_run.push_back("single polish");
}

}  // namespace

FitSolution SolveFit(FitData* data, bool use_multiple, std::vector<double>* theta) {
  const IdentificationOptions& options = *data->options;
  FitSolution out;
  out.nodes.resize(data->samples.size());
  out.node_samples.resize(data->samples.size());
  out.problem = SolveStage(data, use_multiple, theta, &out.nodes, &out.node_samples, &out.solver_summary);
  out.initial_cost = out.solver_summary.initial_cost;
  if (!use_multiple) {
    out.stages_run.push_back("single");
    return out;
  }
  out.stages_run.push_back("multiple:" + FormatDouble(options.segment_length));
  if (out.solver_summary.IsSolutionUsable() && options.shooting == ShootingType::kAuto) Polish(data, theta, &out);
  return out;
}

}  // namespace shipfit::internal
