// The covariance, identifiability and per-trial parts of an identification summary
// (fit_problem.h).
#include <cmath>
#include <cstdlib>
#include <limits>

#include <Eigen/SVD>
#include <glog/logging.h>

#include "fit_problem.h"

namespace shipfit::internal {

// Covariance of the scaled coefficients (Ceres, DENSE_SVD), scaled by the residual variance, and
// the identifiability report: the SVD of the Jacobian's coefficient columns scaled by |p_j|.
void ReportCovarianceAndIdentifiability(ceres::Problem* problem, std::vector<double>* theta, const FreeMap& free,
                                        NodeStates* nodes, int threads, IdentificationSummary* summary) {
  const int nfree = static_cast<int>(free.index.size());
  ceres::Covariance::Options co;
  co.algorithm_type = ceres::DENSE_SVD;
  co.num_threads = threads;
  ceres::Covariance covariance(co);
  std::vector<std::pair<const double*, const double*>> blocks = {{theta->data(), theta->data()}};
  // Ceres reports a rank-deficient Jacobian on glog's error stream; the summary says it in words
  // (not identifiable, with the weakest combination), so the log line is silenced here.
  const int log_level = FLAGS_minloglevel;
  FLAGS_minloglevel = google::GLOG_FATAL;
  const bool computed = covariance.Compute(blocks, problem);
  FLAGS_minloglevel = log_level;
  if (computed) {
    Eigen::MatrixXd c_theta(nfree, nfree);
    covariance.GetCovarianceBlock(theta->data(), theta->data(), c_theta.data());
    Eigen::VectorXd s(nfree);
    for (int j = 0; j < nfree; ++j) s[j] = free.scale[static_cast<std::size_t>(j)];
    summary->covariance = s.asDiagonal() * c_theta * s.asDiagonal() * summary->residual_variance;
    summary->covariance_ok = true;
    summary->correlation.resize(nfree, nfree);
    for (int a = 0; a < nfree; ++a) {
      for (int b = 0; b < nfree; ++b) {
        summary->correlation(a, b) =
            summary->covariance(a, b) / std::sqrt(summary->covariance(a, a) * summary->covariance(b, b));
      }
      auto& e = summary->coefficients[static_cast<std::size_t>(a)];
      e.std_error = std::sqrt(summary->covariance(a, a));
      if (e.prior) e.posterior_prior_ratio = e.std_error / e.prior->sigma;
    }
  } else {
    summary->message += (summary->message.empty() ? "" : "; ") +
                        std::string("covariance not computable: the free coefficients are not identifiable "
                                    "from these trials (see the weakest combination)");
  }
  // Identifiability: SVD of the column-scaled Jacobian of the coefficient columns.
  ceres::Problem::EvaluateOptions eo;
  eo.parameter_blocks = {theta->data()};
  for (auto& nd : *nodes) {
    for (auto& node : nd) eo.parameter_blocks.push_back(node.data());
  }
  eo.num_threads = threads;
  ceres::CRSMatrix crs;
  double cost = 0.0;
  if (problem->Evaluate(eo, &cost, nullptr, nullptr, &crs)) {
    Eigen::MatrixXd j = Eigen::MatrixXd::Zero(crs.num_rows, nfree);
    for (int row = 0; row < crs.num_rows; ++row) {
      for (int k = crs.rows[static_cast<std::size_t>(row)]; k < crs.rows[static_cast<std::size_t>(row) + 1]; ++k) {
        const int col = crs.cols[static_cast<std::size_t>(k)];
        if (col < nfree) j(row, col) = crs.values[static_cast<std::size_t>(k)];
      }
    }
    for (int col = 0; col < nfree; ++col) {
      // d r / d p_j * |p_j| = d r / d theta_j * |p_j| / s_j.
      const double pj = std::abs((*theta)[static_cast<std::size_t>(col)]);
      const double norm = j.col(col).norm();
      j.col(col) *= pj > 1e-12 ? pj : (norm > 0 ? 1.0 / norm : 1.0);
    }
    if (!j.allFinite()) {
      summary->message += (summary->message.empty() ? "" : "; ") +
                          std::string("the Jacobian is not finite: no identifiability report");
      return;
    }
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(j, Eigen::ComputeThinV);
    summary->singular_values = svd.singularValues();
    const double smin = svd.singularValues()(nfree - 1);
    summary->condition_number = smin > 0 ? svd.singularValues()(0) / smin : std::numeric_limits<double>::infinity();
    summary->weakest_combination = svd.matrixV().col(nfree - 1);
  }
}

namespace {

// The RMS residual per channel of an open-loop re-simulation from x0 (-1 where a channel is absent
// or the simulation diverges), and optionally the re-simulated record.
void ResidualRms(const Model& model, const std::vector<double>& p, const TrialSamples& samples,
                 const FitState& x0, bool speed_from_first, std::array<double, kNumChannels>* out,
                 Trajectory* traj, std::string* divergence = nullptr) {
  out->fill(-1.0);
  std::vector<FitState> states;
  if (!Resimulate(model, p, samples, x0, &states, speed_from_first, divergence)) return;
  for (int s = 0; s < kFitStates; ++s) {
    const auto& m = samples.measured[s];
    if (m.empty()) continue;
    double sum = 0.0;
    int count = 0;
    for (std::size_t i = 0; i < m.size(); ++i) {
      const bool masked = !samples.weight_sqrt.empty() && samples.weight_sqrt[i] == 0.0;
      if (!std::isfinite(m[i]) || masked) continue;
      const double e = states[i][static_cast<std::size_t>(s)] - m[i];
      sum += e * e;
      ++count;
    }
    if (count > 0) (*out)[static_cast<std::size_t>(kStateChannel[s])] = std::sqrt(sum / count);
  }
  if (traj != nullptr) {
    traj->t = samples.t;
    for (int s = 0; s < kFitStates; ++s) {
      auto& ch = (*traj)[kStateChannel[s]];
      ch.clear();
      for (const auto& st : states) ch.push_back(st[static_cast<std::size_t>(s)]);
    }
    (*traj)[Channel::kDelta] = samples.delta;
  }
}

}  // namespace

// A trial's report: its estimated initial state, the RMS before (start coefficients, guessed
// initial state) and after (fitted, estimated initial state), and the re-simulated record.
TrialReport ReportTrial(const Model& model, const std::string& file, const TrialSamples& samples,
                        const FitState& initial_state, const std::vector<double>& start,
                        const std::vector<double>& fitted, bool speed_from_first) {
  TrialReport report;
  report.file = file;
  report.initial_state = initial_state;
  ResidualRms(model, start, samples, GuessState(samples, 0, samples.reference_speed), speed_from_first,
              &report.rms_before, nullptr);
  std::string divergence;
  ResidualRms(model, fitted, samples, initial_state, speed_from_first, &report.rms_after, &report.resimulated,
              &divergence);
  if (!divergence.empty()) {
    report.diverged = true;
    report.divergence_reason = divergence;
    const auto at = divergence.rfind(" at t = ");
    if (at != std::string::npos) report.divergence_time = std::atof(divergence.c_str() + at + 8);
  }
  return report;
}
}  // namespace shipfit::internal
