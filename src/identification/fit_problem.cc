// The samples of the trials, their start states and the Ceres problem of one stage of Identify()
// (fit_problem.h).
#include "fit_problem.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "shipfit/core/angles.h"
#include "shipfit/core/error.h"
#include "shipfit/trials/measured_line.h"

namespace shipfit::internal {

namespace {

struct SegmentSpec {
  int i0 = 0;          // first sample (node time)
  int i1 = 0;          // last sample integrated to
  bool measure_last = false;  // the sample i1 is measured in this segment (last segment only)
  bool continuity = false;    // compare the state at i1 with the next node
};

// Residuals of one segment: every measured channel at every sample, then (optionally) the
// continuity gap to the next node. Parameter blocks: theta (if any free), node, [first node of the
// trial, for U0], [next node].
class SegmentResidual {
 public:
  SegmentResidual(const Model* model, const std::vector<double>* base, const FreeMap* free,
                  const TrialSamples* samples, const SegmentSpec& seg, const double* sigma_state,
                  const double* sigma_continuity, bool has_first, bool speed_from_first, std::atomic<int>* rejected)
      : model_(model), base_(base), free_(free), samples_(samples), seg_(seg), has_first_(has_first),
        speed_from_first_(speed_from_first), rejected_(rejected) {
    for (int s = 0; s < kMotionStates; ++s) {
      sigma_[s] = sigma_state[s];
      sigma_c_[s] = sigma_continuity[s];
      if (!samples->measured[s].empty()) present_.push_back(s);
    }
  }

  int NumResiduals() const {
    const int measured_samples = seg_.i1 - seg_.i0 + (seg_.measure_last ? 1 : 0);
    return measured_samples * static_cast<int>(present_.size()) + (seg_.continuity ? kMotionStates : 0);
  }

  template <typename T>
  bool operator()(T const* const* blocks, T* residuals) const {
    int b = 0;
    const int nfree = static_cast<int>(free_->index.size());
    const T* theta = nfree > 0 ? blocks[b++] : nullptr;
    const T* node = blocks[b++];
    const T* first = has_first_ ? blocks[b++] : node;
    const T* next = seg_.continuity ? blocks[b++] : nullptr;
    std::vector<T> p(base_->size());
    for (int j = 0; j < nfree; ++j) {
      const std::size_t jj = static_cast<std::size_t>(j);
      p[static_cast<std::size_t>(free_->index[jj])] = free_->scale[jj] * theta[j];
    }
    Coefficients<T> coefficients;
    coefficients.p = p.data();
    coefficients.p_fixed = base_->data();
    coefficients.free_mask = free_->mask.data();
    T x[kMotionStates];
    for (int s = 0; s < kMotionStates; ++s) x[s] = node[s];
    const T approach_speed = speed_from_first_ ? first[kU] : T(samples_->reference_speed);
    int r = 0;
    auto measure = [&](int i, const T* xs) {
      if (i < seg_.i1 || seg_.measure_last) {
        const std::size_t ii = static_cast<std::size_t>(i);
        const double w = samples_->weight_sqrt.empty() ? 1.0 : samples_->weight_sqrt[ii];
        for (int s : present_) {
          const double m = samples_->measured[s][ii];
          // A missing sample (NaN) or a masked one (weight 0) contributes a zero residual.
          residuals[r++] = std::isfinite(m) && w > 0 ? (xs[s] - m) * (w / sigma_[s]) : T(0.0);
        }
      }
      return true;
    };
    measure(seg_.i0, x);
    std::string why;
    if (!IntegrateTrial(*model_, coefficients, *samples_, seg_.i0, seg_.i1, approach_speed, x, measure, &why)) {
      if (std::getenv("SHIPFIT_DEBUG_DIVERGENCE") != nullptr) std::fprintf(stderr, "rejected: %s\n", why.c_str());
      rejected_->fetch_add(1);
      return false;
    }
    if (next != nullptr) {
      for (int s = 0; s < kMotionStates; ++s) residuals[r++] = (x[s] - next[s]) / sigma_c_[s];
    }
    return true;
  }

 private:
  const Model* model_;
  const std::vector<double>* base_;
  const FreeMap* free_;
  const TrialSamples* samples_;
  SegmentSpec seg_;
  bool has_first_;
  bool speed_from_first_;
  std::atomic<int>* rejected_;
  double sigma_[kMotionStates];
  double sigma_c_[kMotionStates];
  std::vector<int> present_;
};

// (theta_j * s_j - mean) / sigma: a Gaussian prior on one free coefficient.
class PriorCost : public ceres::CostFunction {
 public:
  PriorCost(int n, int j, double scale, const Prior& prior) : j_(j), scale_(scale), prior_(prior) {
    set_num_residuals(1);
    mutable_parameter_block_sizes()->push_back(n);
  }
  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override {
    residuals[0] = (parameters[0][j_] * scale_ - prior_.mean) / prior_.sigma;
    if (jacobians != nullptr && jacobians[0] != nullptr) {
      const int n = parameter_block_sizes()[0];
      for (int k = 0; k < n; ++k) jacobians[0][k] = 0.0;
      jacobians[0][j_] = scale_ / prior_.sigma;
    }
    return true;
  }

 private:
  int j_;
  double scale_;
  Prior prior_;
};

// (node_s - y_s) / sigma_s for the measured states of a trial's first sample.
class AnchorCost : public ceres::CostFunction {
 public:
  AnchorCost(std::vector<int> states, std::vector<double> values, std::vector<double> sigmas)
      : states_(std::move(states)), values_(std::move(values)), sigmas_(std::move(sigmas)) {
    set_num_residuals(static_cast<int>(states_.size()));
    mutable_parameter_block_sizes()->push_back(kMotionStates);
  }
  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override {
    const std::size_t m = states_.size();
    for (std::size_t k = 0; k < m; ++k) {
      residuals[k] = (parameters[0][states_[k]] - values_[k]) / sigmas_[k];
    }
    if (jacobians != nullptr && jacobians[0] != nullptr) {
      std::fill(jacobians[0], jacobians[0] + m * kMotionStates, 0.0);
      for (std::size_t k = 0; k < m; ++k) jacobians[0][k * kMotionStates + states_[k]] = 1.0 / sigmas_[k];
    }
    return true;
  }

 private:
  std::vector<int> states_;
  std::vector<double> values_;
  std::vector<double> sigmas_;
};

}  // namespace

// A trial's samples, inputs and reference speed. Notes on unused inputs go to *notes.
TrialSamples BuildSamples(const Model& model, const Trial& trial, const IdentificationOptions& options,
                          std::vector<std::string>* notes) {
  const double max_step = options.max_step;
  TrialSamples s;
  const Trajectory& d = trial.data;
  s.t = d.t;
  s.delta = d[Channel::kDelta];
  for (int k = 0; k < kMotionStates; ++k) {
    if (d.Has(kStateChannel[k])) s.measured[k] = d[kStateChannel[k]];
  }
  InputSchedule inputs = options.inputs;
  inputs.AddRecorded(d, trial.file);
  const double n_start = inputs.n.given ? inputs.n.At(d.t.front()) : 0.0;
  s.reference_speed = options.reference == ReferenceSpeedSource::kGiven ? options.reference_speed
                                                                         : model.ReferenceSpeed(n_start);
  try {
    inputs.Prepare(model, s.reference_speed, notes);
  } catch (const InputError& e) {
    throw InputError(trial.file + ": " + e.what());
  }
  for (double t : s.t) s.inputs.push_back(inputs.At(t));
  if (!d.weight.empty()) {
    for (double w : d.weight) s.weight_sqrt.push_back(std::sqrt(w));
  }
  // The record's envelope: its largest speed (from u, v or the positions) and yaw rate (from r or
  // the heading), ignoring masked and missing samples.
  double speed = 0.0, yaw = 0.0;
  const std::size_t n = s.t.size();
  auto ok = [&](int k, std::size_t i) {
    return !s.measured[k].empty() && std::isfinite(s.measured[k][i]) && (s.weight_sqrt.empty() || s.weight_sqrt[i] > 0);
  };
  for (std::size_t i = 0; i < n; ++i) {
    if (ok(kU, i)) speed = std::max(speed, std::hypot(s.measured[kU][i], ok(kV, i) ? s.measured[kV][i] : 0.0));
    if (ok(kR, i)) yaw = std::max(yaw, std::abs(s.measured[kR][i]));
    if (i + 1 < n) {
      const double dt = s.t[i + 1] - s.t[i];
      if (ok(kX0, i) && ok(kX0, i + 1) && ok(kY0, i) && ok(kY0, i + 1) && s.measured[kU].empty()) {
        const double dx = s.measured[kX0][i + 1] - s.measured[kX0][i];
        const double dy = s.measured[kY0][i + 1] - s.measured[kY0][i];
        speed = std::max(speed, std::hypot(dx, dy) / dt);
      }
      if (ok(kPsi, i) && ok(kPsi, i + 1) && s.measured[kR].empty()) {
        yaw = std::max(yaw, std::abs(s.measured[kPsi][i + 1] - s.measured[kPsi][i]) / dt);
      }
    }
  }
  // (Not under the gradient checker, which probes states far from the record at the start.)
  const bool envelope = !options.check_gradients;
  if (envelope && options.envelope_speed > 0 && speed > 0) {
    s.max_speed = options.envelope_speed * std::max(speed, s.reference_speed);
  }
  if (envelope && options.envelope_yaw > 0 && yaw > 0) {
    // At least the yaw rate of a tight turn at the reference speed (r' = 0.5), so that straight
    // records keep room to turn.
    s.max_yaw_rate = options.envelope_yaw * std::max(yaw, 0.5 * s.reference_speed / model.length());
  }
  for (std::size_t i = 0; i + 1 < s.t.size(); ++i) {
    s.substeps.push_back(std::max(1, static_cast<int>(std::ceil((s.t[i + 1] - s.t[i]) / max_step - 1e-9))));
  }
  return s;
}

// A guess of the full state at sample i: measured channels as they are, the rest from finite
// differences of positions and heading (or the approach values).
FitState GuessState(const TrialSamples& s, int i, double design_speed) {
  FitState x{};
  const std::size_t n = s.t.size();
  const std::size_t a = static_cast<std::size_t>(std::max(0, i - 1));
  const std::size_t b = std::min(n - 1, static_cast<std::size_t>(i) + 1);
  const double dt = s.t[b] - s.t[a];
  const std::size_t ii = static_cast<std::size_t>(i);
  auto finite = [&](int k, std::size_t j) { return !s.measured[k].empty() && std::isfinite(s.measured[k][j]); };
  const bool pos = finite(kX0, ii) && finite(kX0, a) && finite(kX0, b) && finite(kY0, ii) && finite(kY0, a) &&
                   finite(kY0, b);
  const bool psi = finite(kPsi, ii) && finite(kPsi, a) && finite(kPsi, b);
  x[kPsi] = psi ? s.measured[kPsi][ii] : 0.0;
  x[kX0] = pos ? s.measured[kX0][ii] : 0.0;
  x[kY0] = pos ? s.measured[kY0][ii] : 0.0;
  x[kU] = design_speed;
  x[kV] = 0.0;
  x[kR] = 0.0;
  if (pos && dt > 0) {
    const double xd = (s.measured[kX0][b] - s.measured[kX0][a]) / dt;
    const double yd = (s.measured[kY0][b] - s.measured[kY0][a]) / dt;
    const double c = std::cos(x[kPsi]), sn = std::sin(x[kPsi]);
    x[kU] = c * xd + sn * yd;
    x[kV] = -sn * xd + c * yd;
  }
  if (psi && dt > 0) x[kR] = (s.measured[kPsi][b] - s.measured[kPsi][a]) / dt;
  for (int k : {kU, kV, kR}) {
    if (finite(k, ii)) x[static_cast<std::size_t>(k)] = s.measured[k][ii];
  }
  if (!(x[kU] > 0.05 * design_speed)) x[kU] = design_speed;
  return x;
}

// The measured initial state (docs/identification.md): the measured lines of the first `window`
// seconds at the first time (trials/measured_line.h); u, v, r from their columns, else from the
// slopes of positions and heading rotated into body axes; what nothing measures from GuessState.
FitState MeasuredState(const Trajectory& d, const TrialSamples& s, double window, double design_speed) {
  FitState x = GuessState(s, 0, design_speed);
  const double t0 = d.t.front();
  double value[kMotionStates], slope[kMotionStates];
  bool have[kMotionStates];
  for (int k = 0; k < kMotionStates; ++k) have[k] = MeasuredLine(d, kStateChannel[k], t0, window, &value[k], &slope[k]);
  for (int k : {kX0, kY0, kPsi}) {
    if (have[k]) x[static_cast<std::size_t>(k)] = value[k];
  }
  const double c = std::cos(x[kPsi]), sn = std::sin(x[kPsi]);
  const bool track = have[kX0] && have[kY0];
  if (have[kU]) x[kU] = value[kU];
  else if (track) x[kU] = c * slope[kX0] + sn * slope[kY0];
  if (have[kV]) x[kV] = value[kV];
  else if (track) x[kV] = -sn * slope[kX0] + c * slope[kY0];
  if (have[kR]) x[kR] = value[kR];
  else if (have[kPsi]) x[kR] = slope[kPsi];
  return x;
}

// Open-loop re-simulation of a whole trial (double) from the initial state x0; false on divergence.
bool Resimulate(const Model& model, const std::vector<double>& p, const TrialSamples& s, const FitState& x0,
                std::vector<FitState>* states, bool speed_from_first, std::string* why) {
  FitState x = x0;
  states->assign(1, x);
  Coefficients<double> coefficients;
  coefficients.p = p.data();
  const double approach = speed_from_first ? x0[kU] : s.reference_speed;
  auto keep = [&](int, const double* xs) {
    FitState row;
    for (int k = 0; k < kMotionStates; ++k) row[static_cast<std::size_t>(k)] = xs[k];
    states->push_back(row);
    return true;
  };
  return internal::IntegrateTrial(model, coefficients, s, 0, static_cast<int>(s.t.size()) - 1, approach, x.data(), keep,
                                  why);
}

namespace {

// theta's parameter block with its bounds, and the priors on the free coefficients.
void AddCoefficients(const FitData& data, double* theta, ceres::Problem* problem) {
  const FreeMap& free = data.free;
  const int nfree = free.size();
  if (nfree == 0) return;
  problem->AddParameterBlock(theta, nfree);
  for (int j = 0; j < nfree; ++j) {
    const std::size_t jj = static_cast<std::size_t>(j);
    const std::string& name = data.config->free[jj];
    auto it = data.config->bounds.find(name);
    if (it != data.config->bounds.end()) {
      // A one-sided range (Yv <= 0) bounds one side only.
      if (std::isfinite(it->second.first)) problem->SetParameterLowerBound(theta, j, it->second.first / free.scale[jj]);
      if (std::isfinite(it->second.second)) problem->SetParameterUpperBound(theta, j, it->second.second / free.scale[jj]);
    }
    auto pr = data.config->priors.find(name);
    if (pr != data.config->priors.end()) {
      problem->AddResidualBlock(new PriorCost(nfree, j, free.scale[jj], pr->second), nullptr, theta);
    }
  }
}

// The nodes of trial k: the first sample, and with multiple shooting one every segment_length
// seconds (none within the last 3 samples); started from the initial state and GuessState.
void PlaceNodes(const FitData& data, std::size_t k, bool multiple, std::vector<int>* ns, std::vector<FitState>* nd) {
  const TrialSamples& s = data.samples[k];
  const int n = static_cast<int>(s.t.size());
  const double segment_length = data.options->segment_length;
  ns->push_back(0);
  if (multiple) {
    double next_time = s.t[0] + segment_length;
    for (int i = 1; i < n - 1; ++i) {
      if (s.t[static_cast<std::size_t>(i)] >= next_time - 1e-9 && (n - 1 - i) >= 3) {
        ns->push_back(i);
        next_time = s.t[static_cast<std::size_t>(i)] + segment_length;
      }
    }
  }
  nd->clear();
  for (int i : *ns) nd->push_back(i == 0 ? data.initial_states[k] : GuessState(s, i, s.reference_speed));
}

// How trial k's initial state (its first node) enters: held at the measured state, a tight prior
// around it, or free and anchored to the first sample (options.initial_state).
void AddInitialState(const FitData& data, std::size_t k, std::vector<FitState>* nd, ceres::Problem* problem) {
  const IdentificationOptions& options = *data.options;
  const TrialSamples& s = data.samples[k];
  if (options.initial_state == InitialStateMode::kMeasured) {
    (*nd)[0] = data.initial_states[k];
    problem->SetParameterBlockConstant((*nd)[0].data());
  } else if (options.initial_state == InitialStateMode::kPrior) {
    // A tight prior around the measured initial state, on every state.
    const InitialStateSigmas& is = options.initial_sigma;
    const std::vector<double> sig = {is.u, is.v, DegToRad(is.r_degps), is.x, is.y, DegToRad(is.psi_deg)};
    const std::vector<double> val(data.initial_states[k].begin(), data.initial_states[k].end());
    problem->AddResidualBlock(new AnchorCost({kU, kV, kR, kX0, kY0, kPsi}, val, sig), nullptr, (*nd)[0].data());
  } else {
    // Unobservable entries of the first node are held: positions when no position is measured,
    // heading when neither heading nor positions are.
    std::vector<int> held;
    if (s.measured[kX0].empty()) held = {kX0, kY0};
    if (s.measured[kPsi].empty() && s.measured[kX0].empty()) held.push_back(kPsi);
    if (!held.empty()) problem->SetManifold((*nd)[0].data(), new ceres::SubsetManifold(kMotionStates, held));
    // Anchor of the first node to the first sample.
    std::vector<int> st;
    std::vector<double> val, sig;
    for (int q = 0; q < kMotionStates; ++q) {
      if (!s.measured[q].empty() && std::isfinite(s.measured[q][0])) {
        st.push_back(q);
        val.push_back(s.measured[q][0]);
        sig.push_back(options.initial_state_factor * data.sigma_state[q]);
      }
    }
    if (!st.empty()) problem->AddResidualBlock(new AnchorCost(st, val, sig), nullptr, (*nd)[0].data());
  }
}

// The residual blocks of trial k's segments, each with the robust loss of the options.
void AddSegments(FitData* data, std::size_t k, double* theta, const std::vector<int>& ns, std::vector<FitState>* nd,
                 ceres::Problem* problem) {
  const IdentificationOptions& options = *data->options;
  const TrialSamples& s = data->samples[k];
  const int n = static_cast<int>(s.t.size());
  const int nfree = data->free.size();
  const bool speed_from_first = data->speed_from_first;
  for (std::size_t seg = 0; seg < ns.size(); ++seg) {
    SegmentSpec spec;
    spec.i0 = ns[seg];
    const bool last_segment = seg + 1 == ns.size();
    spec.i1 = last_segment ? n - 1 : ns[seg + 1];
    spec.measure_last = last_segment;
    spec.continuity = !last_segment;
    auto* functor = new SegmentResidual(data->model, data->base, &data->free, &s, spec, data->sigma_state,
                                        data->sigma_continuity, seg > 0 && speed_from_first, speed_from_first,
                                        &data->rejected);
    auto* cost = new ceres::DynamicAutoDiffCostFunction<SegmentResidual, 16>(functor);
    std::vector<double*> blocks;
    if (nfree > 0) {
      cost->AddParameterBlock(nfree);
      blocks.push_back(theta);
    }
    cost->AddParameterBlock(kMotionStates);
    blocks.push_back((*nd)[seg].data());
    if (seg > 0 && speed_from_first) {
      cost->AddParameterBlock(kMotionStates);
      blocks.push_back((*nd)[0].data());
    }
    if (!last_segment) {
      cost->AddParameterBlock(kMotionStates);
      blocks.push_back((*nd)[seg + 1].data());
    }
    cost->SetNumResiduals(functor->NumResiduals());
    ceres::LossFunction* loss = nullptr;
    if (options.loss == LossType::kHuber) loss = new ceres::HuberLoss(options.loss_scale);
    if (options.loss == LossType::kCauchy) loss = new ceres::CauchyLoss(options.loss_scale);
    const ceres::ResidualBlockId id = problem->AddResidualBlock(cost, loss, blocks);
    // The time of each row: the measured channels of every sample, then the continuity gap at the segment's end.
    FitData::BlockRows rows;
    rows.trial = static_cast<int>(k);
    int present = 0;
    for (int st = 0; st < kMotionStates; ++st) present += s.measured[st].empty() ? 0 : 1;
    const int last = spec.measure_last ? spec.i1 : spec.i1 - 1;
    for (int i = spec.i0; i <= last; ++i) {
      for (int c = 0; c < present; ++c) rows.times.push_back(s.t[static_cast<std::size_t>(i)]);
    }
    if (spec.continuity) {
      for (int c = 0; c < kMotionStates; ++c) rows.times.push_back(s.t[static_cast<std::size_t>(spec.i1)]);
    }
    data->block_rows[id] = std::move(rows);
  }
}

}  // namespace

std::unique_ptr<ceres::Problem> BuildFitProblem(FitData* data, bool multiple, std::vector<double>* theta,
                                                NodeStates* nodes, NodeSamples* node_samples) {
  ceres::Problem::Options problem_options;
  auto problem = std::make_unique<ceres::Problem>(problem_options);
  data->block_rows.clear();
  double* theta_ptr = theta->data();
  AddCoefficients(*data, theta_ptr, problem.get());
  for (std::size_t k = 0; k < data->samples.size(); ++k) {
    std::vector<int>& ns = (*node_samples)[k];
    auto& nd = (*nodes)[k];
    if (ns.empty()) PlaceNodes(*data, k, multiple, &ns, &nd);
    for (auto& node : nd) problem->AddParameterBlock(node.data(), kMotionStates);
    AddInitialState(*data, k, &nd, problem.get());
    AddSegments(data, k, theta_ptr, ns, &nd, problem.get());
  }
  return problem;
}

}  // namespace shipfit::internal
