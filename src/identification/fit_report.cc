// The covariance, identifiability and per-trial parts of an identification summary
// (fit_problem.h).
#include <cmath>
#include <cstdlib>
#include <limits>

#include <map>

#include <Eigen/Cholesky>
#include <Eigen/SVD>
#include <glog/logging.h>

#include "fit_problem.h"
#include "shipfit/core/text.h"

namespace shipfit::internal {

// Covariance of the scaled coefficients (Ceres, DENSE_SVD), scaled by the residual variance, and
// the identifiability report: the SVD of the Jacobian's coefficient columns scaled by |p_j|.
namespace {

// Largest number of parameters (coefficients and node states) for the dense bread of the robust covariance.
constexpr int kMaxRobustParameters = 3000;
// Above this many parameters the classic covariance is computed by sparse QR instead of dense SVD.
constexpr int kMaxDenseCovarianceParameters = 1000;
// Up to this many, the jackknife (CR3) form; above it the CR1 form (cheaper, a little optimistic).
constexpr int kMaxJackknifeParameters = 150;

// CR1 for a large multiple-shooting problem: the coefficients' rows of (J^T J)^-1 from Ceres's sparse QR
// covariance (blocks theta x every parameter block: the node states are eliminated by the sparse factorisation,
// at a cost that grows with the number of segments, not its cube), then B (sum_g J_g^T r_g r_g^T J_g) B^T.
bool SparseRobustCovariance(ceres::Problem* problem, const double* theta, const std::vector<double*>& blocks,
                            int nfree, int threads, const ceres::CRSMatrix& crs, const std::vector<double>& residuals,
                            const std::vector<int>& row_cluster, int g_count, Eigen::MatrixXd* cov, int* clusters,
                            std::string* why) {
  ceres::Covariance::Options o;
  o.algorithm_type = ceres::SPARSE_QR;
  o.num_threads = threads;
  ceres::Covariance covariance(o);
  std::vector<std::pair<const double*, const double*>> pairs;
  for (const double* b : blocks) pairs.push_back({theta, b});
  if (!covariance.Compute(pairs, problem)) {
    *why = "the sparse covariance could not be computed (rank deficient)";
    return false;
  }
  int np = 0;
  std::vector<int> offset, size;
  for (std::size_t k = 0; k < blocks.size(); ++k) {
    offset.push_back(np);
    size.push_back(k == 0 ? nfree : kFitStates);
    np += size.back();
  }
  Eigen::MatrixXd bread(nfree, np);
  for (std::size_t k = 0; k < blocks.size(); ++k) {
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> m(nfree, size[k]);
    covariance.GetCovarianceBlock(theta, blocks[k], m.data());
    bread.block(0, offset[k], nfree, size[k]) = m;
  }
  Eigen::MatrixXd projected = Eigen::MatrixXd::Zero(nfree, g_count);
  for (int row = 0; row < crs.num_rows; ++row) {
    const double res = residuals[static_cast<std::size_t>(row)];
    const int g = row_cluster[static_cast<std::size_t>(row)];
    for (int p = crs.rows[static_cast<std::size_t>(row)]; p < crs.rows[static_cast<std::size_t>(row) + 1]; ++p) {
      projected.col(g) += bread.col(crs.cols[static_cast<std::size_t>(p)]) * (crs.values[static_cast<std::size_t>(p)] * res);
    }
  }
  const double n = static_cast<double>(crs.num_rows), g = static_cast<double>(g_count);
  if (g_count < 2 || n <= np) {
    *why = "too few clusters or residuals";
    return false;
  }
  *cov = g / (g - 1.0) * (n - 1.0) / (n - np) * projected * projected.transpose();
  *clusters = g_count;
  return cov->allFinite();
}

// The cluster-robust covariance of the scaled coefficients theta (CR1: G / (G - 1) (N - 1) / (N - P)),
// (J^T J)^-1 (sum_g J_g^T r_g r_g^T J_g) (J^T J)^-1 over the clusters g: the time blocks of cluster_length
// seconds of each trial (rows that are not measurements, priors and anchors, are clusters of their own).
// False (with *why) when it cannot be computed.
bool RobustCovariance(ceres::Problem* problem, std::vector<double>* theta, const FreeMap& free, NodeStates* nodes,
                      int threads, const FitData& data, double cluster_length, Eigen::MatrixXd* cov, int* clusters,
                      std::string* why) {
  const int nfree = free.size();
  ceres::Problem::EvaluateOptions eo;
  eo.parameter_blocks = {theta->data()};
  for (auto& nd : *nodes) {
    for (auto& node : nd) eo.parameter_blocks.push_back(node.data());
  }
  problem->GetResidualBlocks(&eo.residual_blocks);
  eo.num_threads = threads;
  const int np = nfree + kFitStates * (static_cast<int>(eo.parameter_blocks.size()) - 1);
  ceres::CRSMatrix crs;
  std::vector<double> residuals;
  double cost = 0.0;
  if (!problem->Evaluate(eo, &cost, &residuals, nullptr, &crs)) {
    *why = "the residuals could not be evaluated";
    return false;
  }
  // The cluster of each row.
  std::vector<int> row_cluster;
  std::map<std::pair<int, long>, int> index;
  int next = 0;
  for (ceres::ResidualBlockId id : eo.residual_blocks) {
    const int rows = problem->GetCostFunctionForResidualBlock(id)->num_residuals();
    const auto it = data.block_rows.find(id);
    for (int r = 0; r < rows; ++r) {
      if (it == data.block_rows.end() || r >= static_cast<int>(it->second.times.size())) {
        row_cluster.push_back(next++);
        continue;
      }
      const int k = it->second.trial;
      const double t0 = data.samples[static_cast<std::size_t>(k)].t.front();
      const long block = static_cast<long>(std::floor((it->second.times[static_cast<std::size_t>(r)] - t0) / cluster_length));
      auto [slot, added] = index.emplace(std::make_pair(k, block), next);
      if (added) ++next;
      row_cluster.push_back(slot->second);
    }
  }
  if (static_cast<int>(row_cluster.size()) != crs.num_rows) {
    *why = "the residual rows do not match their blocks";
    return false;
  }
  const int g_count = next;
  if (np > kMaxRobustParameters) {
    return SparseRobustCovariance(problem, theta->data(), eo.parameter_blocks, nfree, threads, crs, residuals,
                                  row_cluster, g_count, cov, clusters, why);
  }
  Eigen::MatrixXd h = Eigen::MatrixXd::Zero(np, np);
  Eigen::MatrixXd scores = Eigen::MatrixXd::Zero(np, g_count);
  for (int row = 0; row < crs.num_rows; ++row) {
    const int a = crs.rows[static_cast<std::size_t>(row)], b = crs.rows[static_cast<std::size_t>(row) + 1];
    const double res = residuals[static_cast<std::size_t>(row)];
    for (int p = a; p < b; ++p) {
      const int cp = crs.cols[static_cast<std::size_t>(p)];
      const double vp = crs.values[static_cast<std::size_t>(p)];
      scores(cp, row_cluster[static_cast<std::size_t>(row)]) += vp * res;
      for (int q = a; q < b; ++q) h(cp, crs.cols[static_cast<std::size_t>(q)]) += vp * crs.values[static_cast<std::size_t>(q)];
    }
  }
  Eigen::LDLT<Eigen::MatrixXd> ldlt(h);
  if (ldlt.info() != Eigen::Success || !ldlt.isPositive()) {
    *why = "J^T J is not positive definite";
    return false;
  }
  const double n = static_cast<double>(crs.num_rows);
  const double g = static_cast<double>(g_count);
  if (g_count < 2 || n <= np) {
    *why = "too few clusters or residuals";
    return false;
  }
  *clusters = g_count;
  if (np <= kMaxJackknifeParameters) {
    // CR3, the delete-one-cluster jackknife in one Gauss-Newton step: theta_(-g) - theta = (J^T J - J_g^T J_g)^-1
    // J_g^T r_g; V = (G - 1) / G sum (d_g - mean)(d_g - mean)^T. CR1 understates the errors by ~20 % with a few
    // dozen clusters and nuisance initial states (the fitted residuals are smaller than the noise).
    std::vector<std::vector<int>> rows_of(static_cast<std::size_t>(g_count));
    for (int row = 0; row < crs.num_rows; ++row) rows_of[static_cast<std::size_t>(row_cluster[static_cast<std::size_t>(row)])].push_back(row);
    Eigen::MatrixXd d(nfree, g_count);
    for (int c = 0; c < g_count; ++c) {
      Eigen::MatrixXd hg = Eigen::MatrixXd::Zero(np, np);
      for (int row : rows_of[static_cast<std::size_t>(c)]) {
        const int a = crs.rows[static_cast<std::size_t>(row)], b = crs.rows[static_cast<std::size_t>(row) + 1];
        for (int p = a; p < b; ++p) {
          for (int q = a; q < b; ++q) {
            hg(crs.cols[static_cast<std::size_t>(p)], crs.cols[static_cast<std::size_t>(q)]) +=
                crs.values[static_cast<std::size_t>(p)] * crs.values[static_cast<std::size_t>(q)];
          }
        }
      }
      Eigen::LDLT<Eigen::MatrixXd> without(h - hg);
      const Eigen::VectorXd step = without.info() == Eigen::Success && without.isPositive()
                                       ? Eigen::VectorXd(without.solve(scores.col(c)))
                                       : Eigen::VectorXd(ldlt.solve(scores.col(c)));  // the cluster holds a node alone
      d.col(c) = step.head(nfree);
    }
    const Eigen::VectorXd mean = d.rowwise().mean();
    const Eigen::MatrixXd centred = d.colwise() - mean;
    *cov = (g - 1.0) / g * centred * centred.transpose();
  } else {
    // CR1: only the coefficients' rows of the bread B = (J^T J)^-1; G / (G - 1) (N - 1) / (N - P).
    Eigen::MatrixXd unit = Eigen::MatrixXd::Zero(np, nfree);
    for (int j = 0; j < nfree; ++j) unit(j, j) = 1.0;
    const Eigen::MatrixXd bread = ldlt.solve(unit).transpose();  // nfree x np
    const Eigen::MatrixXd projected = bread * scores;             // nfree x G
    const double correction = g / (g - 1.0) * (n - 1.0) / (n - np);
    *cov = correction * projected * projected.transpose();
  }
  if (!cov->allFinite()) {
    *why = "the robust covariance is not finite";
    return false;
  }
  return true;
}

}  // namespace

void ReportCovarianceAndIdentifiability(ceres::Problem* problem, std::vector<double>* theta, const FreeMap& free,
                                        NodeStates* nodes, int threads, const FitData& data, double cluster_length,
                                        IdentificationSummary* summary) {
  const int nfree = static_cast<int>(free.index.size());
  ceres::Covariance::Options co;
  // Dense SVD (rank-revealing) for ordinary problems; a large multiple-shooting problem (node states of many
  // segments) by sparse QR, whose cost grows with the segments instead of their cube.
  int total = nfree;
  for (const auto& nd : *nodes) total += kFitStates * static_cast<int>(nd.size());
  co.algorithm_type = total > kMaxDenseCovarianceParameters ? ceres::SPARSE_QR : ceres::DENSE_SVD;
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
    summary->covariance_classic = summary->covariance;
    summary->covariance_ok = true;
    summary->covariance_kind = "classic (residuals independent)";
    Eigen::MatrixXd robust;
    std::string why;
    if (cluster_length > 0) {
      if (RobustCovariance(problem, theta, free, nodes, threads, data, cluster_length, &robust, &summary->clusters,
                           &why)) {
        summary->covariance = s.asDiagonal() * robust * s.asDiagonal();
        summary->covariance_kind = "cluster-robust (" + std::to_string(summary->clusters) + " clusters: time blocks of " +
                                   FormatDouble(cluster_length) + " s)";
      } else {
        summary->notes.push_back("robust covariance not computed (" + why + "): the standard errors are the classic "
                                 "ones, which take the residuals as independent");
      }
    }
    summary->correlation.resize(nfree, nfree);
    for (int a = 0; a < nfree; ++a) {
      for (int b = 0; b < nfree; ++b) {
        summary->correlation(a, b) =
            summary->covariance(a, b) / std::sqrt(summary->covariance(a, a) * summary->covariance(b, b));
      }
      auto& e = summary->coefficients[static_cast<std::size_t>(a)];
      e.std_error = std::sqrt(summary->covariance(a, a));
      e.std_error_classic = std::sqrt(summary->covariance_classic(a, a));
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
