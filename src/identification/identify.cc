// Identify(): the orchestration of an output-error fit. The problem of each stage is built in
// fit_problem.cc, the stages are solved in fit_solve.cc, the summary's covariance, identifiability
// and trial reports come from fit_report.cc (fit_problem.h).
#include "shipfit/identification/identify.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include <Eigen/Eigenvalues>
#include <Eigen/QR>

#include "fit_problem.h"
#include "shipfit/core/angles.h"
#include "shipfit/core/error.h"
#include "shipfit/core/text.h"

namespace shipfit {

using internal::FitData;
using internal::NodeSamples;
using internal::NodeStates;
using internal::FitSolution;
using internal::FitState;
using internal::FreeMap;
using internal::kStateChannel;
using internal::TrialSamples;

Trial PrepareTrial(const std::string& file, Trajectory data) {
  if (!data.Has(Channel::kDelta)) throw InputError(file + ": a trial needs the rudder angle column delta_deg");
  bool any = false;
  for (Channel c : {Channel::kX, Channel::kY, Channel::kPsi, Channel::kU, Channel::kV, Channel::kR}) {
    any = any || data.Has(c);
  }
  if (!any) throw InputError(file + ": a trial needs at least one of x_m, y_m, psi_deg, u_mps, v_mps, r_degps");
  if (data.Has(Channel::kX) != data.Has(Channel::kY)) {
    throw InputError(file + ": positions need both x_m and y_m");
  }
  // Limits that keep a fit finite in time and memory: a record of at most a day, gaps of at most
  // an hour between samples (a larger gap is two trials), at most 10^6 samples.
  if (data.t.size() > 1000000) throw InputError(file + ": more than 10^6 samples; split the record into trials");
  if (data.t.size() >= 2 && data.t.back() - data.t.front() > 86400.0) {
    throw InputError(file + ": the record spans more than 86400 s (a day); split it into trials");
  }
  for (std::size_t i = 1; i < data.t.size(); ++i) {
    if (data.t[i] - data.t[i - 1] > 3600.0) {
      throw InputError(file + ": a gap of " + FormatDouble(data.t[i] - data.t[i - 1]) + " s between samples at t = " +
                       FormatDouble(data.t[i - 1]) + " s (more than 3600 s); split the record into trials");
    }
  }
  if (data.Has(Channel::kPsi)) {
    auto& psi = data[Channel::kPsi];
    for (std::size_t i = 1; i < psi.size(); ++i) {
      const double jump = psi[i] - psi[i - 1];
      psi[i] -= 2.0 * kPi * std::round(jump / (2.0 * kPi));
    }
  }
  return Trial{file, std::move(data)};
}

namespace {

IdentificationTermination ToTermination(ceres::TerminationType type) {
  switch (type) {
    case ceres::CONVERGENCE: return IdentificationTermination::kConvergence;
    case ceres::NO_CONVERGENCE: return IdentificationTermination::kNoConvergence;
    case ceres::FAILURE: return IdentificationTermination::kFailure;
    case ceres::USER_SUCCESS: return IdentificationTermination::kUserSuccess;
    case ceres::USER_FAILURE: return IdentificationTermination::kUserFailure;
  }
  return IdentificationTermination::kFailure;
}

// The free coefficients and their scales, after checking the configuration against the model.
// @throws InputError for an unknown or repeated free name, a bound on a fixed coefficient,
// contradictory bounds or a start outside them, a prior on an unknown name or with sigma <= 0.
FreeMap BuildFreeMap(const Model& model, const FitConfig& config, const std::vector<double>& parameters) {
  FreeMap free;
  free.mask.assign(parameters.size(), 0);
  for (const std::string& name : config.free) {
    const int idx = model.IndexOf(name);
    if (idx < 0) throw InputError("free coefficient '" + name + "' is not in the set");
    if (std::find(free.index.begin(), free.index.end(), idx) != free.index.end()) {
      throw InputError("free coefficient '" + name + "' is given twice");
    }
    free.index.push_back(idx);
    free.mask[static_cast<std::size_t>(idx)] = 1;
    const double start = parameters[static_cast<std::size_t>(idx)];
    // Typical prime magnitude when the start is zero.
    free.scale.push_back(std::abs(start) > 1e-12 ? std::abs(start) : 1e-4);
  }
  for (const auto& [name, bound] : config.bounds) {
    if (std::find(config.free.begin(), config.free.end(), name) == config.free.end()) {
      throw InputError("bound on '" + name + "', which is not a free coefficient");
    }
    if (!(bound.first < bound.second)) {
      throw InputError("bound on '" + name + "': the lower bound must be below the upper");
    }
    const double start = parameters[static_cast<std::size_t>(model.IndexOf(name))];
    if (start < bound.first || start > bound.second) {
      throw InputError("bound on '" + name + "': the start value " + FormatDouble(start) + " lies outside it");
    }
  }
  for (const auto& [name, prior] : config.priors) {
    if (model.IndexOf(name) < 0) throw InputError("prior on '" + name + "', which is not in the set");
    if (!(prior.sigma > 0)) throw InputError("prior on '" + name + "': sigma must be positive");
  }
  return free;
}

// Which approach speed the fit uses, in words for the summary.
std::string DescribeReferenceSpeed(const Model& model, const IdentificationOptions& options, double first_speed) {
  switch (options.reference) {
    case ReferenceSpeedSource::kModel:
      return "the model's reference speed (" +
             (model.family().reference_speed ? "U0 = " + FormatDouble(first_speed) + " m/s"
                                                   : std::string("not used by this family")) + ")";
    case ReferenceSpeedSource::kGiven:
      return "--reference-speed " + FormatDouble(options.reference_speed) + " m/s";
    case ReferenceSpeedSource::kFirstSample:
      return "each trial's estimated initial surge speed";
  }
  return "";
}

// The samples and sigmas of the trials in *data; notes and the reference speed in
// *summary. @throws InputError when the trials hold fewer measurements than unknowns.
void PrepareTrials(const std::vector<Trial>& trials, FitData* data, IdentificationSummary* summary) {
  const Model& model = *data->model;
  const IdentificationOptions& options = *data->options;
  int measurements = 0;
  data->speed_from_first = options.reference == ReferenceSpeedSource::kFirstSample;
  for (const Trial& trial : trials) {
    data->samples.push_back(internal::BuildSamples(model, trial, options, &summary->notes));
    for (int s = 0; s < kMotionStates; ++s) {
      for (double m : data->samples.back().measured[s]) measurements += std::isfinite(m) ? 1 : 0;
    }
  }
  std::sort(summary->notes.begin(), summary->notes.end());
  summary->notes.erase(std::unique(summary->notes.begin(), summary->notes.end()), summary->notes.end());
  summary->reference_speed = DescribeReferenceSpeed(model, options, data->samples[0].reference_speed);
  const int unknowns = data->free.size() + kMotionStates * static_cast<int>(trials.size());
  if (measurements < unknowns) {
    throw InputError("the trials hold " + std::to_string(measurements) + " measurements, fewer than the " +
                     std::to_string(unknowns) + " unknowns (free coefficients and initial states)");
  }
  for (int s = 0; s < kMotionStates; ++s) {
    data->sigma_state[s] = options.sigmas.Si(kStateChannel[s]);
    data->sigma_continuity[s] = options.ContinuityFactor() * data->sigma_state[s];
  }
}

// Each trial's start of its initial state: guessed from the first samples (kEstimated) or the
// measured state of the initial window.
void StartStates(const std::vector<Trial>& trials, FitData* data) {
  const IdentificationOptions& options = *data->options;
  for (std::size_t k = 0; k < trials.size(); ++k) {
    const TrialSamples& s = data->samples[k];
    data->initial_states.push_back(options.initial_state == InitialStateMode::kEstimated
                                       ? internal::GuessState(s, 0, s.reference_speed)
                                       : internal::MeasuredState(trials[k].data, s, options.initial_window,
                                                                 s.reference_speed));
  }
}

// The start must simulate: fail with a clear message before Ceres does. A record that starts
// (almost) at rest is outside every manoeuvring model's range; with single shooting the start
// coefficients must simulate each whole trial open loop.
void CheckStart(const std::vector<Trial>& trials, const FitData& data, bool use_multiple) {
  const Model& model = *data.model;
  for (std::size_t k = 0; k < trials.size(); ++k) {
    const double u_start = data.initial_states[k][kU];
    const double u_ref = data.speed_from_first ? u_start : data.samples[k].reference_speed;
    if (!(u_start > model.limits().min_surge_fraction * u_ref)) {
      throw InputError(trials[k].file + ": the record starts at u = " + FormatDouble(u_start) +
                       " m/s, at rest for the model (reference speed " + FormatDouble(u_ref) +
                       " m/s): cut the acceleration from rest (shipfit import --from, relative to the execute)");
    }
    std::vector<FitState> states;
    std::string why;
    if (!use_multiple && !internal::Resimulate(model, *data.base, data.samples[k], data.initial_states[k], &states,
                                               data.speed_from_first, &why)) {
      throw InputError(trials[k].file + ": the start coefficients do not simulate this trial (the open-loop "
                       "simulation diverges: " + why + "); try --shooting multiple:30 or better start values");
    }
  }
}

// Costs, iterations, termination and message of the solve in *summary.
void ReportSolve(const FitSolution& solution, const IdentificationOptions& options, int rejected,
                 IdentificationSummary* summary) {
  const ceres::Solver::Summary& solver_summary = solution.solver_summary;
  summary->initial_cost = solution.initial_cost;
  summary->final_cost = solver_summary.final_cost;
  summary->iterations = solution.iterations >= 0 ? solution.iterations
                                                 : static_cast<int>(solver_summary.iterations.size()) - 1;
  summary->termination = ToTermination(solver_summary.termination_type);
  summary->converged = solver_summary.termination_type == ceres::CONVERGENCE;
  summary->usable = solver_summary.IsSolutionUsable();
  summary->message = solver_summary.message;
  // Stopped at the iteration limit while the cost still fell: the best (last accepted) values are
  // kept, and the message says what to change.
  if (solver_summary.termination_type == ceres::NO_CONVERGENCE && summary->usable) {
    summary->message = "stopped at the iteration limit (" + std::to_string(options.max_iterations) +
                       " per stage) while the cost was still falling: the best values so far are kept; rerun with "
                       "--max-iterations " + std::to_string(2 * options.max_iterations) +
                       " or start from them (--write-anyway writes them)";
  }
  // A non-finite cost is a failure, never a convergence (a sample of 1e300 makes the cost inf).
  if (!std::isfinite(solver_summary.final_cost) || !std::isfinite(solver_summary.initial_cost)) {
    summary->converged = false;
    summary->usable = false;
    summary->termination = IdentificationTermination::kFailure;
    summary->message = "the cost is not finite (a measured value is out of range, e.g. 1e300, or the model "
                       "overflows): check the trials";
  }
  summary->rejected_simulations = rejected;
  for (std::size_t k = 0; k < solution.stages_run.size(); ++k) {
    summary->shooting += (k ? " + " : "") + solution.stages_run[k];
  }
  summary->num_residuals = solution.problem->NumResiduals();
  summary->num_parameters = solution.problem->NumParameters();
  const int dof = solution.problem->NumResiduals() - solution.problem->NumParameters();
  summary->residual_variance = dof > 0 ? 2.0 * summary->final_cost / dof : 1.0;
}

// The free coefficients' start and fitted values, bounds and priors in *summary.
void ReportCoefficients(const FitConfig& config, const FreeMap& free, const std::vector<double>& start,
                        const std::vector<double>& fitted, IdentificationSummary* summary) {
  for (int j = 0; j < free.size(); ++j) {
    CoefficientEstimate e;
    e.index = free.index[static_cast<std::size_t>(j)];
    e.name = config.free[static_cast<std::size_t>(j)];
    e.start = start[static_cast<std::size_t>(e.index)];
    e.value = fitted[static_cast<std::size_t>(e.index)];
    auto it = config.bounds.find(e.name);
    if (it != config.bounds.end()) {
      // Within 1e-6 of the bound, relative to the bound or (a bound at 0) to the coefficient's scale.
      auto near = [&](double bound) {
        return std::isfinite(bound) &&
               std::abs(e.value - bound) <= 1e-6 * std::max(std::abs(bound), free.scale[static_cast<std::size_t>(j)]);
      };
      e.at_bound = near(it->second.first) || near(it->second.second);
    }
    auto pr = config.priors.find(e.name);
    if (pr != config.priors.end()) e.prior = pr->second;
    summary->coefficients.push_back(e);
  }
}

}  // namespace

bool SubsetSelectionOptions::IsValid(std::string* why) const {
  if (!(collinearity_threshold >= 1) || !std::isfinite(collinearity_threshold)) {
    *why = "the collinearity threshold must be at least 1";
    return false;
  }
  if (!(min_relative_sensitivity >= 0 && min_relative_sensitivity < 1)) {
    *why = "the relative sensitivity threshold must lie in [0, 1)";
    return false;
  }
  return true;
}

Json SubsetSelection::ToJson() const {
  Json ranking = Json::Array();
  for (std::size_t j = 0; j < candidates.size(); ++j) {
    ranking.Push(Json::Object().Set("name", candidates[j]).Set("sensitivity", sensitivity[j]));
  }
  Json by_size = Json::Array();
  for (std::size_t k = 0; k < collinearity.size(); ++k) {
    by_size.Push(Json::Object()
                     .Set("size", static_cast<int>(k + 1))
                     .Set("added", order[k])
                     .Set("collinearity_index", std::isfinite(collinearity[k]) ? Json(collinearity[k]) : Json()));
  }
  Json chosen_json = Json::Array();
  for (const std::string& c : chosen) chosen_json.Push(c);
  return Json::Object()
      .Set("method", "scaled sensitivity, column-pivoted QR, collinearity index (Brun, Reichert & Kunsch 2001)")
      .Set("threshold", threshold)
      .Set("ranking", ranking)
      .Set("subsets", by_size)
      .Set("chosen", chosen_json);
}

std::string SubsetSelection::Explain() const {
  std::string out = "identifiable subset (collinearity index <= " + FormatDouble(threshold) + "):\n";
  char buf[200];
  std::vector<std::size_t> by_sensitivity(candidates.size());
  for (std::size_t j = 0; j < by_sensitivity.size(); ++j) by_sensitivity[j] = j;
  std::sort(by_sensitivity.begin(), by_sensitivity.end(),
            [&](std::size_t a, std::size_t b) { return sensitivity[a] > sensitivity[b]; });
  out += "  sensitivity ranking:";
  for (std::size_t j : by_sensitivity) {
    std::snprintf(buf, sizeof(buf), " %s %.3g", candidates[j].c_str(), sensitivity[j]);
    out += buf;
  }
  out += "\n  size  added       collinearity index\n";
  for (std::size_t k = 0; k < collinearity.size(); ++k) {
    std::snprintf(buf, sizeof(buf), "  %4zu  %-10s  %10.3g%s\n", k + 1, order[k].c_str(), collinearity[k],
                  k + 1 == chosen.size() ? "   <- chosen" : "");
    out += buf;
  }
  out += "  chosen:";
  for (const std::string& c : chosen) out += " " + c;
  return out + "\n";
}

void SelectIdentifiableSubset(const Model& model, const std::vector<Trial>& trials,
                              const std::vector<std::string>& candidates, const std::vector<double>& parameters,
                              const IdentificationOptions& options, const SubsetSelectionOptions& selection,
                              SubsetSelection* result) {
  std::string why;
  if (!options.IsValid(&why)) throw InputError("fit options: " + why);
  if (!selection.IsValid(&why)) throw InputError("subset selection: " + why);
  if (trials.empty()) throw InputError("no trial to fit");
  if (candidates.empty()) throw InputError("--free auto: no candidate coefficient");
  *result = SubsetSelection();
  result->candidates = candidates;
  result->threshold = selection.collinearity_threshold;
  FitConfig config;
  config.free = candidates;
  IdentificationOptions single = options;
  single.shooting = ShootingType::kSingle;
  FitData data;
  data.model = &model;
  data.config = &config;
  data.options = &single;
  data.base = &parameters;
  data.free = BuildFreeMap(model, config, parameters);
  IdentificationSummary scratch;
  PrepareTrials(trials, &data, &scratch);
  StartStates(trials, &data);
  const int m = data.free.size();
  std::vector<double> theta(static_cast<std::size_t>(m));
  for (int j = 0; j < m; ++j) {
    const std::size_t jj = static_cast<std::size_t>(j);
    theta[jj] = parameters[static_cast<std::size_t>(data.free.index[jj])] / data.free.scale[jj];
  }
  NodeStates nodes(trials.size());
  NodeSamples node_samples(trials.size());
  std::unique_ptr<ceres::Problem> problem = internal::BuildFitProblem(&data, false, &theta, &nodes, &node_samples);
  ceres::Problem::EvaluateOptions eo;
  eo.parameter_blocks = {theta.data()};
  eo.num_threads = options.threads;
  ceres::CRSMatrix crs;
  double cost = 0.0;
  if (!problem->Evaluate(eo, &cost, nullptr, nullptr, &crs)) {
    throw InputError("--free auto: the trials do not simulate with the start values (the sensitivities cannot be "
                     "evaluated)");
  }
  Eigen::MatrixXd j = Eigen::MatrixXd::Zero(crs.num_rows, m);
  for (int row = 0; row < crs.num_rows; ++row) {
    for (int k = crs.rows[static_cast<std::size_t>(row)]; k < crs.rows[static_cast<std::size_t>(row) + 1]; ++k) {
      j(row, crs.cols[static_cast<std::size_t>(k)]) = crs.values[static_cast<std::size_t>(k)];
    }
  }
  // d r / d theta_j = d r / d p_j s_j: with s_j = |p_j| the scaled sensitivity.
  const double rows = std::max(1, crs.num_rows);
  double largest = 0.0;
  for (int c = 0; c < m; ++c) {
    result->sensitivity.push_back(j.col(c).norm() / std::sqrt(rows));
    largest = std::max(largest, result->sensitivity.back());
  }
  std::vector<int> kept;
  for (int c = 0; c < m; ++c) {
    if (result->sensitivity[static_cast<std::size_t>(c)] > selection.min_relative_sensitivity * largest) kept.push_back(c);
  }
  if (kept.empty()) throw InputError("--free auto: no candidate changes the simulated trials");
  // The pivoted QR of the scaled Jacobian orders the columns by what each adds that the earlier ones do not
  // explain; the collinearity index is computed on the columns normalised to unit length.
  Eigen::MatrixXd scaled(crs.num_rows, static_cast<Eigen::Index>(kept.size()));
  Eigen::MatrixXd s(crs.num_rows, static_cast<Eigen::Index>(kept.size()));
  for (std::size_t c = 0; c < kept.size(); ++c) {
    scaled.col(static_cast<Eigen::Index>(c)) = j.col(kept[c]);
    s.col(static_cast<Eigen::Index>(c)) = j.col(kept[c]) / j.col(kept[c]).norm();
  }
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(scaled);
  const auto& perm = qr.colsPermutation().indices();
  Eigen::MatrixXd prefix(crs.num_rows, 0);
  bool stopped = false;
  for (Eigen::Index k = 0; k < perm.size(); ++k) {
    const int c = kept[static_cast<std::size_t>(perm[k])];
    result->order.push_back(candidates[static_cast<std::size_t>(c)]);
    prefix.conservativeResize(Eigen::NoChange, k + 1);
    prefix.col(k) = s.col(perm[k]);
    const Eigen::MatrixXd gram = prefix.transpose() * prefix;
    const double lambda_min = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(gram, Eigen::EigenvaluesOnly).eigenvalues()(0);
    const double gamma = lambda_min > 0 ? 1.0 / std::sqrt(lambda_min) : std::numeric_limits<double>::infinity();
    result->collinearity.push_back(gamma);
    if (!stopped && gamma <= selection.collinearity_threshold) {
      result->chosen.push_back(result->order.back());
    } else {
      stopped = true;
    }
  }
}

bool Identify(const Model& model, const std::vector<Trial>& trials, const FitConfig& config,
              const IdentificationOptions& options, std::vector<double>* parameters,
              IdentificationSummary* summary) {
  const auto clock_start = std::chrono::steady_clock::now();
  std::string why;
  if (!options.IsValid(&why)) throw InputError("fit options: " + why);
  if (trials.empty()) throw InputError("no trial to fit");
  SHIPFIT_CHECK(static_cast<int>(parameters->size()) == model.NumParameters());
  *summary = IdentificationSummary();

  FitData data;
  data.model = &model;
  data.config = &config;
  data.options = &options;
  data.base = parameters;  // the start values until the results are written back
  data.free = BuildFreeMap(model, config, *parameters);
  const FreeMap& free = data.free;
  const int nfree = free.size();
  PrepareTrials(trials, &data, summary);
  StartStates(trials, &data);
  const std::vector<double> start_parameters = *parameters;

  double total_duration = 0.0;
  for (const auto& s : data.samples) total_duration = std::max(total_duration, s.t.back() - s.t.front());
  const bool use_multiple = options.shooting == ShootingType::kMultiple ||
                            (options.shooting == ShootingType::kAuto && total_duration > 1.5 * options.segment_length);
  std::vector<double> theta(static_cast<std::size_t>(nfree));
  for (int j = 0; j < nfree; ++j) {
    const std::size_t jj = static_cast<std::size_t>(j);
    theta[jj] = (*parameters)[static_cast<std::size_t>(free.index[jj])] / free.scale[jj];
  }
  CheckStart(trials, data, use_multiple);

  FitSolution solution = internal::SolveFit(&data, use_multiple, &theta);

  for (int j = 0; j < nfree; ++j) {
    const std::size_t jj = static_cast<std::size_t>(j);
    (*parameters)[static_cast<std::size_t>(free.index[jj])] = theta[jj] * free.scale[jj];
  }
  ReportSolve(solution, options, data.rejected.load(), summary);
  ReportCoefficients(config, free, start_parameters, *parameters, summary);
  if (nfree > 0 && summary->usable) {
    internal::ReportCovarianceAndIdentifiability(solution.problem.get(), &theta, free, &solution.nodes,
                                                 options.threads, data, options.cluster_length, summary);
  }
  for (std::size_t k = 0; k < trials.size(); ++k) {
    summary->trials.push_back(internal::ReportTrial(model, trials[k].file, data.samples[k], solution.nodes[k][0],
                                                    start_parameters, *parameters, data.speed_from_first));
  }
  summary->seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - clock_start).count();
  return summary->converged;
}

}  // namespace shipfit
