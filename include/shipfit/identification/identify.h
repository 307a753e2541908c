// Output-error identification of the coefficients of any model family from measured trials
// (docs/identification.md in this repository, after the project notes on Ceres 2.1).
//
// Each trial is simulated open loop with its recorded rudder angle and inputs (revolutions, wind,
// current; linearly interpolated) by the library's stepper (fixed-step RK4) under ceres::Jet;
// residuals are (simulated - measured) / sigma for every channel present at every sample (x, y in
// m, psi in deg unwrapped, u, v in m/s, r in deg/s). Each trial's initial state [u, v, r, x, y,
// psi] is estimated together with the coefficients, anchored to the first sample. The approach
// speed of an Abkowitz expansion is the model's reference speed (U0, or U0 n / n0), a given one,
// or, when asked for, the estimated initial surge speed of each trial.
// Multiple shooting splits each trial into segments whose node states are parameters, joined by
// continuity residuals; a single-shooting polish follows when it helps.
//
//   FitConfig config;                              // which coefficients are free, priors, bounds
//   config.free = {"Yv", "Yr", "Nv", "Nr"};
//   IdentificationOptions options;                 // shooting, sigmas, solver settings
//   IdentificationSummary summary;
//   std::vector<double> p = model.parameters();    // start values in, fitted values out
//   Identify(model, trials, config, options, &p, &summary);
//   std::cout << summary.BriefReport();
//
// Coefficients are fitted in scaled form theta_j = p_j / s_j, with s_j = |start value| (or a
// typical prime magnitude when the start is zero), so the solver, the bounds and the
// identifiability report all work with O(1) numbers.
#ifndef SHIPFIT_IDENTIFICATION_IDENTIFY_H_
#define SHIPFIT_IDENTIFICATION_IDENTIFY_H_

#include <array>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <ceres/types.h>

#include "shipfit/core/enum_table.h"
#include "shipfit/core/json.h"
#include "shipfit/manoeuvres/inputs.h"
#include "shipfit/models/model.h"
#include "shipfit/trials/trajectory.h"

namespace shipfit {

enum class ShootingType { kSingle, kMultiple, kAuto };
constexpr EnumEntry<ShootingType> kShootingTypeTable[] = {
    {ShootingType::kSingle, "single"}, {ShootingType::kMultiple, "multiple"}, {ShootingType::kAuto, "auto"}};
enum class LossType { kNone, kHuber, kCauchy };
constexpr EnumEntry<LossType> kLossTypeTable[] = {
    {LossType::kNone, "none"}, {LossType::kHuber, "huber"}, {LossType::kCauchy, "cauchy"}};
// How the solve ended; the names are Ceres's termination types (FIT.json "termination"). A cost
// that is not finite is kFailure whatever Ceres said.
enum class IdentificationTermination { kConvergence, kNoConvergence, kFailure, kUserSuccess, kUserFailure };
constexpr EnumEntry<IdentificationTermination> kIdentificationTerminationTable[] = {
    {IdentificationTermination::kConvergence, "CONVERGENCE"},
    {IdentificationTermination::kNoConvergence, "NO_CONVERGENCE"},
    {IdentificationTermination::kFailure, "FAILURE"},
    {IdentificationTermination::kUserSuccess, "USER_SUCCESS"},
    {IdentificationTermination::kUserFailure, "USER_FAILURE"}};
// How each trial's initial state [u, v, r, x, y, psi] enters the fit (docs/identification.md):
// kEstimated: free, anchored to the first sample with the measurement sigmas (clean synthetic
// trials); kMeasured: the average of the first samples over initial_window, held fixed (real
// trials: the state is what was measured, not a free knob the fit can tune to hide model error);
// kPrior: free, with a tight Gaussian prior (initial_sigma) around that measured average.
enum class InitialStateMode { kEstimated, kMeasured, kPrior };
constexpr EnumEntry<InitialStateMode> kInitialStateModeTable[] = {{InitialStateMode::kEstimated, "estimated"},
                                                                  {InitialStateMode::kMeasured, "measured"},
                                                                  {InitialStateMode::kPrior, "prior"}};

// Prior sigmas of the initial state in file units (m/s, deg/s, deg, m), for kPrior.
struct InitialStateSigmas {
  double u = 0.01, v = 0.01, r_degps = 0.05, psi_deg = 0.5, x = 0.1, y = 0.1;
  // Parses "u=0.01,v=0.01,r=0.05,psi=0.5,x=0.1,y=0.1" (any subset).
  bool Parse(const std::string& text, std::string* why);
};

// Where the approach (reference) speed of an Abkowitz expansion comes from (docs/environment.md).
enum class ReferenceSpeedSource { kModel, kGiven, kFirstSample };
constexpr EnumEntry<ReferenceSpeedSource> kReferenceSpeedSourceTable[] = {
    {ReferenceSpeedSource::kModel, "model"},
    {ReferenceSpeedSource::kGiven, "given"},
    {ReferenceSpeedSource::kFirstSample, "first-sample"}};

struct Prior {
  double mean = 0.0;   // shipfit convention
  double sigma = 0.0;  // > 0
};

// Which coefficients are free, held by priors, bounded. Names are the set's coefficient names.
struct FitConfig {
  std::vector<std::string> free;
  std::map<std::string, Prior> priors;                          // internal convention
  std::map<std::string, std::pair<double, double>> bounds;      // internal convention, lo < hi (+-inf: open)
  // Where each bound comes from, for the report: "physical: <reason>", "user", or "user, within physical".
  std::map<std::string, std::string> bound_sources;
};

struct ChannelSigmas {
  // Measurement standard deviations in file units: m, deg, m/s, deg/s.
  double x = 1.0, y = 1.0, psi_deg = 0.1, u = 0.02, v = 0.02, r_degps = 0.01;
  // Sigma of a channel in SI (m, rad, m/s, rad/s).
  double Si(Channel c) const;
  // Parses "psi=0.1,x=1,y=1,u=0.02,v=0.02,r=0.01" (any subset; the rest keep their values).
  // False with *why set on an unknown channel or a value that is not a positive number.
  bool Parse(const std::string& text, std::string* why);
};

// The settings of the Ceres solver in each stage of Identify() (ceres::Solver::Options). The
// defaults are the tuned ones (docs/identification.md): change them to study the solver, not to
// fit.
struct SolverSettings {
  // Linear solver of the multiple-shooting stage: its Jacobian is block sparse (node states couple
  // only neighbouring segments).
  ceres::LinearSolverType multiple_shooting_linear_solver = ceres::SPARSE_NORMAL_CHOLESKY;
  // Linear solver of single shooting and of the single-shooting polish: few, dense parameters.
  ceres::LinearSolverType single_shooting_linear_solver = ceres::DENSE_QR;
  ceres::TrustRegionStrategyType trust_region_strategy = ceres::LEVENBERG_MARQUARDT;
  // Scaled coefficients and whitened residuals make Gauss-Newton steps good from the start: a
  // large initial trust region takes them (5 instead of 13 iterations on BM_FitMariner8), and
  // Levenberg-Marquardt shrinks it at once when a step fails.
  double initial_trust_region_radius = 1e8;
  // A step whose simulation diverges is an invalid step: allow enough of them in a row for the
  // radius to shrink to a safe one.
  int max_num_consecutive_invalid_steps = 20;
  double function_tolerance = 1e-10;
  double gradient_tolerance = 1e-12;
  double parameter_tolerance = 1e-10;
  // With IdentificationOptions::check_gradients: central differences of a rollout; entries near
  // 1e-8 carry ~1e-4 relative noise.
  double gradient_check_relative_precision = 1e-3;
  double gradient_check_numeric_derivative_relative_step_size = 1e-7;
  // A long fit says so before it starts (IdentificationOptions::verbose): when samples x free
  // coefficients of a stage reach time_iteration_above (about 0.4 s an iteration for the Mariner on
  // one core), one residual and Jacobian evaluation is timed, and when it takes more than
  // note_iteration_above_s "note: one iteration will take about N s (M samples, K free
  // coefficients)" goes to stderr. Ordinary fits evaluate nothing extra.
  double time_iteration_above = 5e5;
  double note_iteration_above_s = 3.0;
  // The covariance (docs/identification.md, "Long records"): up to this many parameters (free coefficients
  // and variable node states) the classic covariance comes from the SVD of the dense Jacobian; above it the
  // node states are eliminated by a sparse Cholesky factorisation of J^T J (Schur complement), at a cost
  // linear in the number of segments. Both use one fixed column order, so the result does not depend on
  // where the parameter blocks sit in memory.
  int dense_covariance_parameters = 1000;
  // Up to this many parameters the cluster-robust covariance is the jackknife (CR3), above it CR1.
  int jackknife_covariance_parameters = 150;
};

constexpr double kContinuityBeforePolish = 1.0;
constexpr double kContinuityMultiple = 0.02;

struct IdentificationOptions {
  ShootingType shooting = ShootingType::kAuto;  // kAuto: multiple shooting, then a single-shooting polish
  double segment_length = 60.0;   // [s], multiple shooting
  double max_step = 1.0;          // [s] largest RK4 step; substeps per sample interval follow.
                                  // Mariner 700 s turn at h = 1 s: heading error 2e-4 deg,
                                  // position 2 mm (docs/identification.md)
  ChannelSigmas sigmas;
  // The inputs besides the rudder: constants (and self-propulsion) given here; each trial's
  // recorded channels (n_rps, wind, current) are added per trial.
  InputSchedule inputs;
  // Default: the set's reference speed (docs/environment.md); `fit --reference-speed U` selects
  // kGiven; kFirstSample ties it to each trial's estimated initial surge speed (the formulation
  // before the model-family seam).
  ReferenceSpeedSource reference = ReferenceSpeedSource::kModel;  // the set's U0 (or U0 n / n0)
  double reference_speed = 0.0;   // [m/s] with kGiven
  InitialStateMode initial_state = InitialStateMode::kEstimated;
  double initial_window = 1.0;    // [s] averaging window of the measured initial state
  InitialStateSigmas initial_sigma;
  // Divergence against each trial's own record: a simulated speed beyond envelope_speed x the
  // largest measured speed, or a yaw rate beyond envelope_yaw x the largest measured one, is a
  // diverged simulation (besides the model's DivergenceLimits). 0 switches a check off.
  double envelope_speed = 2.0;
  double envelope_yaw = 3.0;
  // Continuity sigma = factor * measurement sigma of each state; 0 = the shooting's own:
  // kContinuityBeforePolish under kAuto (the multiple-shooting stage only leads the polish, gaps at the noise
  // level help it along), kContinuityMultiple under kMultiple (its result is the answer: with correlated
  // noise, gaps as large as the noise let the node states absorb it and bias the coefficients; docs/
  // identification.md, "Long records").
  double continuity_factor = 0.0;
  double ContinuityFactor() const;
  // The standard errors: the cluster-robust (sandwich) covariance with each trial's time blocks of this
  // many seconds as clusters (residuals of a record sampled at 10 Hz are correlated over seconds; the
  // classic covariance then understates the errors many times); 0 = the classic covariance only
  // (docs/identification.md, "Honest standard errors").
  double cluster_length = 10.0;   // [s]
  double initial_state_factor = 1.0;  // initial-state prior sigma = factor * measurement sigma
  LossType loss = LossType::kNone;
  double loss_scale = 1.0;
  int max_iterations = 100;       // per stage
  int threads = 1;
  SolverSettings solver;
  bool verbose = true;            // one line per iteration on stderr
  std::function<bool()> cancel;   // return true to stop the solve (GUI)
  // Called after every solver iteration with the iteration number (from 0, restarting in each
  // stage: multiple shooting, then the single-shooting polish) and the cost; may be empty. Runs on
  // the thread that called Identify(): a GUI copies the numbers into atomics for its window.
  std::function<void(int iteration, double cost)> progress;
  // Tests: Ceres checks every cost function's Jacobian against numeric differences at every
  // evaluation (GradientChecker); a mismatch ends the solve with FAILURE.
  bool check_gradients = false;

  bool IsValid(std::string* why) const;
};

// `fit --reference-speed U`, Python's reference_speed=U: U > 0 selects kGiven with that speed, 0 the
// set's (kModel); the value is kept either way, so that IsValid() names a negative one.
void SetReferenceSpeed(double speed, IdentificationOptions* options);

// "single" | "multiple:SEGMENT_S" (decimal, 1 <= SEGMENT_S <= 1e4) | "auto" into options->shooting
// and options->segment_length. @throws InputError "WHAT: 'TEXT' is not ..." (`what` names the
// option, e.g. "--shooting").
void ParseShooting(const std::string& text, const std::string& what, IdentificationOptions* options);
// "single", "multiple:60" or "auto": the text ParseShooting reads back.
std::string ShootingToString(const IdentificationOptions& options);
// "none" | "huber:S" | "cauchy:S" (S > 0) into options->loss and options->loss_scale.
// @throws InputError "WHAT: 'TEXT' is not none, huber:S or cauchy:S".
void ParseLoss(const std::string& text, const std::string& what, IdentificationOptions* options);

struct CoefficientEstimate {
  std::string name;
  int index = -1;           // into the model's parameters
  double start = 0.0;       // internal convention
  double value = 0.0;
  double std_error = -1.0;  // < 0: not available; the cluster-robust one when computed, else the classic
  double std_error_classic = -1.0;  // from sigma^2 (J^T J)^-1, the residuals taken as independent
  bool at_bound = false;
  std::optional<Prior> prior;
  double posterior_prior_ratio = -1.0;
};

struct TrialReport {
  std::string file;
  // The motion state (models/model.h, kU ... kPsi): u, v, r [m/s, m/s, rad/s], x0, y0 [m], psi [rad].
  std::array<double, kMotionStates> initial_state{};
  std::array<double, kNumChannels> rms_before{};  // SI per channel, -1 when absent
  std::array<double, kNumChannels> rms_after{};
  Trajectory resimulated;  // open-loop re-simulation with the fitted coefficients (RK4, trial times)
  bool diverged = false;            // the re-simulation left the model's limits or the record's envelope
  double divergence_time = -1.0;    // [s]
  std::string divergence_reason;
};

struct IdentificationSummary {
  bool converged = false;
  bool usable = false;
  IdentificationTermination termination = IdentificationTermination::kFailure;
  std::string message;
  std::string shooting;     // what was run, e.g. "multiple:60 + single polish"
  double initial_cost = -1.0;
  double final_cost = -1.0;
  int iterations = -1;
  int rejected_simulations = 0;  // evaluations rejected because the simulation diverged
  double seconds = 0.0;
  int num_residuals = 0;
  int num_parameters = 0;
  double residual_variance = 1.0;  // 2 final_cost / (m - n)
  std::vector<CoefficientEstimate> coefficients;
  bool covariance_ok = false;
  Eigen::MatrixXd covariance;   // internal units, free coefficients: the one used downstream (robust when computed)
  Eigen::MatrixXd covariance_classic;
  // "cluster-robust (N clusters: time blocks of S s)" or "classic (residuals independent)".
  std::string covariance_kind;
  int clusters = 0;
  Eigen::MatrixXd correlation;
  double condition_number = -1.0;  // of the column-scaled Jacobian
  Eigen::VectorXd singular_values;
  Eigen::VectorXd weakest_combination;  // right singular vector of the smallest singular value
  std::vector<TrialReport> trials;
  std::string reference_speed;      // which approach speed was used, e.g. "U0 = 7.7175 m/s (the set's particular)"
  std::vector<std::string> notes;   // inputs given but not used, reported once

  // One line: converged or not, stages, cost, iterations, time, termination (and the message).
  std::string BriefReport() const;
  // BriefReport() plus the coefficient table (start, fitted, std error, change, at bound, prior;
  // internal convention), the identifiability report (condition number, singular values,
  // |correlation| > 0.95 pairs, weakest combination) and per trial the RMS before and after and
  // any divergence.
  std::string FullReport() const;
  bool IsSolutionUsable() const { return usable; }
};

// A trial for identification: the record plus its name for reports.
struct Trial {
  std::string file;
  Trajectory data;  // t and delta required; psi unwrapped by PrepareTrial
};

// Validates a trial (t strictly increasing, delta present, at least one measured channel) and
// unwraps its heading. @throws InputError naming the file.
Trial PrepareTrial(const std::string& file, Trajectory data);

// Identifiable subsets (Brun, Reichert & Kunsch 2001, Water Resour. Res. 37(4)): the candidates ranked by
// their scaled trajectory sensitivity (the RMS over the residuals of d r / d p_j |p_j|, residuals whitened by
// the measurement sigmas, at the start values and the trials' start states), ordered by column-pivoted QR of
// that Jacobian, and the largest prefix whose collinearity index gamma_k = 1 / sqrt(lambda_min(S^T S)) (S: the
// prefix's columns normalised to unit length) stays at or below the threshold.
struct SubsetSelectionOptions {
  double collinearity_threshold = 15.0;
  // A candidate whose sensitivity is below this fraction of the largest is not identifiable: left out.
  double min_relative_sensitivity = 1e-3;
  bool IsValid(std::string* why) const;
};

struct SubsetSelection {
  std::vector<std::string> candidates;
  std::vector<double> sensitivity;   // per candidate
  std::vector<std::string> order;    // column-pivoted QR order (the insensitive ones left out)
  std::vector<double> collinearity;  // gamma of the first k of `order`, k = 1, 2, ...
  std::vector<std::string> chosen;   // the largest prefix of `order` with gamma <= threshold
  double threshold = 15.0;
  Json ToJson() const;                // FIT.json "selection"
  std::string Explain() const;        // the ranking, the index per subset size and the choice, as text
};

// @throws InputError as Identify() for candidates or trials that cannot be evaluated.
void SelectIdentifiableSubset(const Model& model, const std::vector<Trial>& trials,
                              const std::vector<std::string>& candidates, const std::vector<double>& parameters,
                              const IdentificationOptions& options, const SubsetSelectionOptions& selection,
                              SubsetSelection* result);

// Runs the fit. `parameters` holds the start values (internal convention) on entry and the fitted
// ones on exit, also when the fit did not converge (the caller decides whether to keep them).
// @throws InputError for a configuration that cannot be fitted: unknown free name, contradictory
// bounds, fewer samples than unknowns, a start that does not simulate.
bool Identify(const Model& model, const std::vector<Trial>& trials, const FitConfig& config,
              const IdentificationOptions& options, std::vector<double>* parameters,
              IdentificationSummary* summary);

}  // namespace shipfit

#endif  // SHIPFIT_IDENTIFICATION_IDENTIFY_H_
