// The pieces of Identify() (identify.cc), private to the identification module:
//  - fit_problem.cc: the trials' samples and start states, and the Ceres problem of one stage
//    (parameter blocks of the scaled coefficients and the node states, bounds, priors, anchors of
//    the initial states, the residual blocks of the shooting segments);
//  - fit_solve.cc: the stages (multiple shooting, single-shooting polish) with options.solver;
//  - fit_report.cc: covariance, identifiability and the per-trial report.
#ifndef SHIPFIT_IDENTIFICATION_FIT_PROBLEM_H_
#define SHIPFIT_IDENTIFICATION_FIT_PROBLEM_H_

#include <array>
#include <atomic>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <ceres/ceres.h>

#include "shipfit/identification/identify.h"
#include "trial_simulation.h"

namespace shipfit::internal {

// Motion state s (models/model.h, kU ... kPsi) <-> its trajectory channel.
constexpr Channel kStateChannel[kMotionStates] = {Channel::kU, Channel::kV, Channel::kR,
                                                  Channel::kX, Channel::kY, Channel::kPsi};
static_assert(kStateChannel[kU] == Channel::kU && kStateChannel[kV] == Channel::kV &&
                  kStateChannel[kR] == Channel::kR && kStateChannel[kX0] == Channel::kX &&
                  kStateChannel[kY0] == Channel::kY && kStateChannel[kPsi] == Channel::kPsi,
              "the fit's channels follow the models' state layout");

// A motion state (the model state without the rudder) as a Ceres parameter block: a node state.
using FitState = std::array<double, kMotionStates>;
// Per trial, the node states of its shooting segments (the first is the initial state), and the
// sample index of each node.
using NodeStates = std::vector<std::vector<FitState>>;
using NodeSamples = std::vector<std::vector<int>>;

// The free coefficients: the fit works with theta_j = p[index_j] / scale_j.
struct FreeMap {
  std::vector<int> index;     // into the model parameters
  std::vector<double> scale;  // p = scale * theta
  std::vector<unsigned char> mask;  // per model parameter: 1 when free
  int size() const { return static_cast<int>(index.size()); }
};

// What the problem of every stage is built from. Fixed during the fit, except initial_states
// (the polish starts from the multiple-shooting initial states) and the rejection counter.
struct FitData {
  const Model* model = nullptr;
  const FitConfig* config = nullptr;
  const IdentificationOptions* options = nullptr;
  const std::vector<double>* base = nullptr;  // the model parameters; the free ones come from theta
  FreeMap free;
  std::vector<TrialSamples> samples;
  std::vector<FitState> initial_states;  // start of each trial's first node
  double sigma_state[kMotionStates] = {};   // measurement sigma of each state, SI
  double sigma_continuity[kMotionStates] = {};
  bool speed_from_first = false;         // ReferenceSpeedSource::kFirstSample
  std::atomic<int> rejected{0};          // evaluations rejected because the simulation diverged
  // The measurement rows of the residual blocks of the current stage's problem: the trial and the time of
  // each row (the clusters of the robust covariance). Rebuilt by BuildFitProblem.
  struct BlockRows {
    int trial = 0;
    std::vector<double> times;  // one per residual row
  };
  std::map<ceres::ResidualBlockId, BlockRows> block_rows;
};

// A trial's samples, inputs, reference speed, envelope and RK4 substeps. Notes on unused inputs go
// to *notes. @throws InputError naming the trial for inputs that cannot be prepared.
TrialSamples BuildSamples(const Model& model, const Trial& trial, const IdentificationOptions& options,
                          std::vector<std::string>* notes);

// A guess of the full state at sample i: measured channels as they are, the rest from finite
// differences of positions and heading (or the approach values).
FitState GuessState(const TrialSamples& s, int i, double design_speed);

// The measured initial state (docs/identification.md): the measured lines of the first `window`
// seconds at the first time (trials/measured_line.h); u, v, r from their columns, else from the
// slopes of positions and heading rotated into body axes; what nothing measures from GuessState.
FitState MeasuredState(const Trajectory& d, const TrialSamples& s, double window, double design_speed);

// Open-loop re-simulation of a whole trial (double) from the initial state x0; false on divergence
// (*why says where and why).
bool Resimulate(const Model& model, const std::vector<double>& p, const TrialSamples& s, const FitState& x0,
                std::vector<FitState>* states, bool speed_from_first, std::string* why = nullptr);

// The problem of one stage: theta (bounds, priors) and, per trial, the node states (anchors or
// priors of the first one) and the residual blocks of the segments. With empty node lists the
// nodes are placed (every options.segment_length seconds when `multiple`, else the first sample
// only) and started from data->initial_states and GuessState. The problem refers to *theta and
// the node arrays: keep them alive and in place while it lives.
std::unique_ptr<ceres::Problem> BuildFitProblem(FitData* data, bool multiple, std::vector<double>* theta,
                                                NodeStates* nodes, NodeSamples* node_samples);

// The result of the stages: the problem whose solution is reported, its nodes, and what Ceres said.
struct FitSolution {
  std::unique_ptr<ceres::Problem> problem;
  NodeStates nodes;
  NodeSamples node_samples;
  ceres::Solver::Summary solver_summary;  // iterations of all stages; termination of the last one
  double initial_cost = -1.0;             // of the first stage
  int iterations = -1;                    // over all stages, when a polish ran (else -1)
  std::vector<std::string> stages_run;    // e.g. {"multiple:60", "single polish"}
};

// Runs the stages: single shooting, or multiple shooting followed (kAuto) by a single-shooting
// polish when the estimate simulates open loop. theta holds the start on entry, the result on exit.
FitSolution SolveFit(FitData* data, bool use_multiple, std::vector<double>* theta);

// Covariance of the scaled coefficients (Ceres, DENSE_SVD), scaled by the residual variance, and
// the identifiability report: the SVD of the Jacobian's coefficient columns scaled by |p_j|.
// With data's block_rows and cluster_length > 0, the cluster-robust (sandwich) covariance with the
// trials' time blocks of cluster_length seconds as clusters replaces the classic one downstream
// (summary->covariance; the classic stays in covariance_classic).
void ReportCovarianceAndIdentifiability(ceres::Problem* problem, std::vector<double>* theta, const FreeMap& free,
                                        NodeStates* nodes, int threads, const FitData& data, double cluster_length,
                                        IdentificationSummary* summary);

// A trial's report: its estimated initial state, the RMS before (start coefficients, guessed
// initial state) and after (fitted, estimated initial state), and the re-simulated record.
TrialReport ReportTrial(const Model& model, const std::string& file, const TrialSamples& samples,
                        const FitState& initial_state, const std::vector<double>& start,
                        const std::vector<double>& fitted, bool speed_from_first);

}  // namespace shipfit::internal

#endif  // SHIPFIT_IDENTIFICATION_FIT_PROBLEM_H_
