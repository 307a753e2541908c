// The covariance, identifiability and per-trial parts of an identification summary
// (fit_problem.h).
#include <cmath>
#include <cstdlib>
#include <limits>

#include <map>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/SVD>
#include <Eigen/SparseCholesky>

#include "fit_problem.h"
#include "shipfit/core/text.h"

namespace shipfit::internal {

namespace {

// SolverSettings::dense_covariance_parameters: up to it the classic covariance is the pseudo-inverse of
// J^T J from the SVD of the dense Jacobian (rank-revealing); above it the node states are eliminated from
// J^T J by a sparse Cholesky factorisation (Schur complement), at a cost that grows with the number of
// segments, not with its cube. SolverSettings::jackknife_covariance_parameters: up to it the jackknife
// (CR3) form of the robust covariance, above it the CR1 form (cheaper, a little optimistic).
// Smallest singular value of J relative to the largest (Ceres's min_reciprocal_condition_number 1e-14 of
// J^T J): below it the coefficients are not identifiable and there is no covariance.
constexpr double kMinSingularValueRatio = 1e-7;

// The Jacobian of a stage's problem with its columns in a fixed order: theta, then the variable node
// states trial by trial, node by node. (Ceres's Covariance orders the parameter blocks by their heap
// addresses, so its last digits depended on where the blocks were allocated.)
struct OrderedJacobian {
  int nfree = 0;
  int np = 0;  // columns
  std::vector<ceres::ResidualBlockId> residual_blocks;
  ceres::CRSMatrix crs;
  std::vector<double> residuals;
};

bool EvaluateOrdered(ceres::Problem* problem, std::vector<double>* theta, int nfree, NodeStates* nodes, int threads,
                     OrderedJacobian* out) {
  ceres::Problem::EvaluateOptions eo;
  eo.parameter_blocks = {theta->data()};
  for (auto& nd : *nodes) {
    for (auto& node : nd) {
      if (problem->HasParameterBlock(node.data()) && !problem->IsParameterBlockConstant(node.data())) {
        eo.parameter_blocks.push_back(node.data());
      }
    }
  }
  problem->GetResidualBlocks(&eo.residual_blocks);
  eo.num_threads = threads;
  double cost = 0.0;
  if (!problem->Evaluate(eo, &cost, &out->residuals, nullptr, &out->crs)) return false;
  out->nfree = nfree;
  out->np = out->crs.num_cols;
  out->residual_blocks = eo.residual_blocks;
  return true;
}

using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// J^T J split into the coefficients (t) and the node states (n): H_tt dense, H_nt dense, H_nn sparse.
struct Information {
  Eigen::MatrixXd htt, hnt;
  Eigen::SparseMatrix<double> hnn;
};

Information Accumulate(const OrderedJacobian& j) {
  const int nf = j.nfree, nn = j.np - j.nfree;
  Information info;
  info.htt = Eigen::MatrixXd::Zero(nf, nf);
  info.hnt = Eigen::MatrixXd::Zero(nn, nf);
  // The node-state part is summed densely over each run of rows with the same columns (the rows of one
  // residual block) and handed to the sparse matrix once per run: a few triplets per segment.
  std::vector<Eigen::Triplet<double>> triplets;
  std::vector<int> node_cols;
  Eigen::MatrixXd run;
  auto flush = [&] {
    for (std::size_t a = 0; a < node_cols.size(); ++a) {
      for (std::size_t b = 0; b < node_cols.size(); ++b) {
        triplets.emplace_back(node_cols[a], node_cols[b], run(static_cast<Eigen::Index>(a), static_cast<Eigen::Index>(b)));
      }
    }
    node_cols.clear();
  };
  const ceres::CRSMatrix& crs = j.crs;
  std::vector<int> cols;
  for (int row = 0; row < crs.num_rows; ++row) {
    const int a = crs.rows[static_cast<std::size_t>(row)], b = crs.rows[static_cast<std::size_t>(row) + 1];
    cols.clear();
    for (int p = a; p < b; ++p) {
      if (crs.cols[static_cast<std::size_t>(p)] >= nf) cols.push_back(crs.cols[static_cast<std::size_t>(p)] - nf);
    }
    if (cols != node_cols) {
      flush();
      node_cols = cols;
      run = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(cols.size()), static_cast<Eigen::Index>(cols.size()));
    }
    int k = 0;  // index of p among the node columns of the row
    for (int p = a; p < b; ++p) {
      const int cp = crs.cols[static_cast<std::size_t>(p)];
      const double vp = crs.values[static_cast<std::size_t>(p)];
      int l = 0;
      for (int q = a; q < b; ++q) {
        const int cq = crs.cols[static_cast<std::size_t>(q)];
        const double v = vp * crs.values[static_cast<std::size_t>(q)];
        if (cp < nf && cq < nf) {
          info.htt(cp, cq) += v;
        } else if (cp >= nf && cq < nf) {
          info.hnt(cp - nf, cq) += v;
        } else if (cp >= nf && cq >= nf) {
          run(k, l) += v;
        }
        if (cq >= nf) ++l;
      }
      if (cp >= nf) ++k;
    }
  }
  flush();
  info.hnn.resize(nn, nn);
  info.hnn.setFromTriplets(triplets.begin(), triplets.end());
  return info;
}

// The theta rows of (J^T J)^-1 as their Schur form: S = H_tt - H_nt^T H_nn^-1 H_nt (the coefficients'
// information with the node states eliminated) and W = H_nn^-1 H_nt, so that the theta rows are
// [S^-1, -S^-1 W^T]. False when H_nn or S is singular (not identifiable).
bool SchurComplement(const Information& info, Eigen::MatrixXd* s, Eigen::MatrixXd* w) {
  if (info.hnn.rows() == 0) {
    *s = info.htt;
    *w = Eigen::MatrixXd::Zero(0, info.htt.cols());
  } else {
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(info.hnn);
    if (ldlt.info() != Eigen::Success || !(ldlt.vectorD().array() > 0).all()) return false;
    *w = ldlt.solve(info.hnt);
    *s = info.htt - info.hnt.transpose() * *w;
  }
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(*s);
  if (eig.info() != Eigen::Success) return false;
  const double largest = eig.eigenvalues().maxCoeff();
  return largest > 0 && eig.eigenvalues().minCoeff() > largest * kMinSingularValueRatio * kMinSingularValueRatio;
}

// The classic covariance of theta, (J^T J)^-1's theta block: by the SVD of the dense Jacobian for ordinary
// problems (as Ceres's DENSE_SVD), by the Schur complement above `dense_limit` parameters.
bool ClassicCovariance(const OrderedJacobian& j, const Information& info, int dense_limit, Eigen::MatrixXd* cov) {
  const int nf = j.nfree;
  if (j.np > dense_limit) {
    Eigen::MatrixXd s, w;
    if (!SchurComplement(info, &s, &w)) return false;
    *cov = s.ldlt().solve(Eigen::MatrixXd::Identity(nf, nf));
    return cov->allFinite();
  }
  Eigen::MatrixXd dense = Eigen::MatrixXd::Zero(j.crs.num_rows, j.np);
  for (int row = 0; row < j.crs.num_rows; ++row) {
    for (int k = j.crs.rows[static_cast<std::size_t>(row)]; k < j.crs.rows[static_cast<std::size_t>(row) + 1]; ++k) {
      dense(row, j.crs.cols[static_cast<std::size_t>(k)]) = j.crs.values[static_cast<std::size_t>(k)];
    }
  }
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(dense, Eigen::ComputeThinV);
  const Eigen::VectorXd& sv = svd.singularValues();
  if (sv.size() < j.np || !(sv(0) > 0) || sv(j.np - 1) < sv(0) * kMinSingularValueRatio) return false;
  const Eigen::MatrixXd vt = svd.matrixV().topRows(nf);
  *cov = vt * sv.cwiseInverse().cwiseAbs2().asDiagonal() * vt.transpose();
  return cov->allFinite();
}

// The cluster of every row of the Jacobian: the time blocks of cluster_length seconds of each trial (rows that
// are not measurements, priors and anchors, are clusters of their own). Returns the number of clusters, or -1
// when the rows do not match their blocks.
int RowClusters(ceres::Problem* problem, const OrderedJacobian& j, const FitData& data, double cluster_length,
                std::vector<int>* row_cluster) {
  std::map<std::pair<int, long>, int> index;
  int next = 0;
  for (ceres::ResidualBlockId id : j.residual_blocks) {
    const int rows = problem->GetCostFunctionForResidualBlock(id)->num_residuals();
    const auto it = data.block_rows.find(id);
    for (int r = 0; r < rows; ++r) {
      if (it == data.block_rows.end() || r >= static_cast<int>(it->second.times.size())) {
        row_cluster->push_back(next++);
        continue;
      }
      const int k = it->second.trial;
      const double t0 = data.samples[static_cast<std::size_t>(k)].t.front();
      const long block = static_cast<long>(std::floor((it->second.times[static_cast<std::size_t>(r)] - t0) / cluster_length));
      auto [slot, added] = index.emplace(std::make_pair(k, block), next);
      if (added) ++next;
      row_cluster->push_back(slot->second);
    }
  }
  return static_cast<int>(row_cluster->size()) == j.crs.num_rows ? next : -1;
}

// CR3, the delete-one-cluster jackknife in one Gauss-Newton step: theta_(-g) - theta = (J^T J - J_g^T J_g)^-1
// J_g^T r_g; V = (G - 1) / G sum (d_g - mean)(d_g - mean)^T. CR1 understates the errors by ~20 % with a few dozen
// clusters and nuisance initial states (the fitted residuals are smaller than the noise). Small problems only.
bool JackknifeCovariance(const OrderedJacobian& j, const std::vector<int>& row_cluster, int g_count,
                         const Eigen::MatrixXd& scores, Eigen::MatrixXd* cov) {
  const int np = j.np, nfree = j.nfree;
  const ceres::CRSMatrix& crs = j.crs;
  // The information of the rows `rows` (all when null).
  auto information = [&](const std::vector<int>* rows) {
    Eigen::MatrixXd h = Eigen::MatrixXd::Zero(np, np);
    const int count = rows != nullptr ? static_cast<int>(rows->size()) : crs.num_rows;
    for (int i = 0; i < count; ++i) {
      const int row = rows != nullptr ? (*rows)[static_cast<std::size_t>(i)] : i;
      const int a = crs.rows[static_cast<std::size_t>(row)], b = crs.rows[static_cast<std::size_t>(row) + 1];
      for (int p = a; p < b; ++p) {
        for (int q = a; q < b; ++q) {
          h(crs.cols[static_cast<std::size_t>(p)], crs.cols[static_cast<std::size_t>(q)]) +=
              crs.values[static_cast<std::size_t>(p)] * crs.values[static_cast<std::size_t>(q)];
        }
      }
    }
    return h;
  };
  const Eigen::MatrixXd h = information(nullptr);
  Eigen::LDLT<Eigen::MatrixXd> ldlt(h);
  if (ldlt.info() != Eigen::Success || !ldlt.isPositive()) return false;
  std::vector<std::vector<int>> rows_of(static_cast<std::size_t>(g_count));
  for (int row = 0; row < crs.num_rows; ++row) rows_of[static_cast<std::size_t>(row_cluster[static_cast<std::size_t>(row)])].push_back(row);
  Eigen::MatrixXd d(nfree, g_count);
  for (int c = 0; c < g_count; ++c) {
    Eigen::LDLT<Eigen::MatrixXd> without(h - information(&rows_of[static_cast<std::size_t>(c)]));
    const Eigen::VectorXd step = without.info() == Eigen::Success && without.isPositive()
                                     ? Eigen::VectorXd(without.solve(scores.col(c)))
                                     : Eigen::VectorXd(ldlt.solve(scores.col(c)));  // the cluster holds a node alone
    d.col(c) = step.head(nfree);
  }
  const double g = static_cast<double>(g_count);
  const Eigen::VectorXd mean = d.rowwise().mean();
  const Eigen::MatrixXd centred = d.colwise() - mean;
  *cov = (g - 1.0) / g * centred * centred.transpose();
  return true;
}

// The cluster-robust covariance of the scaled coefficients theta: CR3 for small problems, else CR1 (G / (G - 1)
// (N - 1) / (N - P)) B (sum_g J_g^T r_g r_g^T J_g) B^T with B the theta rows of (J^T J)^-1 in their Schur form,
// so that its cost grows linearly with the number of segments. False (with *why) when it cannot be computed.
bool RobustCovariance(ceres::Problem* problem, const OrderedJacobian& j, const Information& info, const FitData& data,
                      double cluster_length, int jackknife_limit, Eigen::MatrixXd* cov, int* clusters,
                      std::string* why) {
  std::vector<int> row_cluster;
  const int g_count = RowClusters(problem, j, data, cluster_length, &row_cluster);
  if (g_count < 0) {
    *why = "the residual rows do not match their blocks";
    return false;
  }
  const double n = static_cast<double>(j.crs.num_rows), g = static_cast<double>(g_count);
  if (g_count < 2 || n <= j.np) {
    *why = "too few clusters or residuals";
    return false;
  }
  Eigen::MatrixXd scores = Eigen::MatrixXd::Zero(j.np, g_count);
  for (int row = 0; row < j.crs.num_rows; ++row) {
    const double res = j.residuals[static_cast<std::size_t>(row)];
    const int c = row_cluster[static_cast<std::size_t>(row)];
    for (int p = j.crs.rows[static_cast<std::size_t>(row)]; p < j.crs.rows[static_cast<std::size_t>(row) + 1]; ++p) {
      scores(j.crs.cols[static_cast<std::size_t>(p)], c) += j.crs.values[static_cast<std::size_t>(p)] * res;
    }
  }
  *clusters = g_count;
  if (j.np <= jackknife_limit) {
    if (!JackknifeCovariance(j, row_cluster, g_count, scores, cov)) {
      *why = "J^T J is not positive definite";
      return false;
    }
  } else {
    Eigen::MatrixXd s, w;
    if (!SchurComplement(info, &s, &w)) {
      *why = "J^T J is not positive definite";
      return false;
    }
    const int nf = j.nfree;
    const Eigen::MatrixXd reduced = scores.topRows(nf) - w.transpose() * scores.bottomRows(j.np - nf);
    const Eigen::MatrixXd projected = s.ldlt().solve(reduced);  // nfree x G
    *cov = g / (g - 1.0) * (n - 1.0) / (n - j.np) * projected * projected.transpose();
  }
  if (!cov->allFinite()) {
    *why = "the robust covariance is not finite";
    return false;
  }
  return true;
}

// Identifiability: the SVD of the Jacobian's coefficient columns scaled by |p_j|.
void ReportIdentifiability(const OrderedJacobian& j, const std::vector<double>& theta, IdentificationSummary* summary) {
  const int nfree = j.nfree;
  Eigen::MatrixXd jt = Eigen::MatrixXd::Zero(j.crs.num_rows, nfree);
  for (int row = 0; row < j.crs.num_rows; ++row) {
    for (int k = j.crs.rows[static_cast<std::size_t>(row)]; k < j.crs.rows[static_cast<std::size_t>(row) + 1]; ++k) {
      const int col = j.crs.cols[static_cast<std::size_t>(k)];
      if (col < nfree) jt(row, col) = j.crs.values[static_cast<std::size_t>(k)];
    }
  }
  for (int col = 0; col < nfree; ++col) {
    // d r / d p_j * |p_j| = d r / d theta_j * |p_j| / s_j.
    const double pj = std::abs(theta[static_cast<std::size_t>(col)]);
    const double norm = jt.col(col).norm();
    jt.col(col) *= pj > 1e-12 ? pj : (norm > 0 ? 1.0 / norm : 1.0);
  }
  if (!jt.allFinite()) {
    summary->message += (summary->message.empty() ? "" : "; ") +
                        std::string("the Jacobian is not finite: no identifiability report");
    return;
  }
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(jt, Eigen::ComputeThinV);
  summary->singular_values = svd.singularValues();
  const double smin = svd.singularValues()(nfree - 1);
  summary->condition_number = smin > 0 ? svd.singularValues()(0) / smin : std::numeric_limits<double>::infinity();
  summary->weakest_combination = svd.matrixV().col(nfree - 1);
}

}  // namespace

// Covariance of the scaled coefficients, scaled by the residual variance (classic) or cluster-robust, and the
// identifiability report, all from one evaluation of the Jacobian in a fixed column order.
void ReportCovarianceAndIdentifiability(ceres::Problem* problem, std::vector<double>* theta, const FreeMap& free,
                                        NodeStates* nodes, int threads, const FitData& data, double cluster_length,
                                        IdentificationSummary* summary) {
  const int nfree = static_cast<int>(free.index.size());
  OrderedJacobian j;
  if (!EvaluateOrdered(problem, theta, nfree, nodes, threads, &j)) {
    summary->message += (summary->message.empty() ? "" : "; ") +
                        std::string("the Jacobian could not be evaluated: no covariance or identifiability report");
    return;
  }
  const Information info = Accumulate(j);
  Eigen::MatrixXd c_theta;
  const SolverSettings& settings = data.options->solver;
  if (ClassicCovariance(j, info, settings.dense_covariance_parameters, &c_theta)) {
    Eigen::VectorXd s(nfree);
    for (int k = 0; k < nfree; ++k) s[k] = free.scale[static_cast<std::size_t>(k)];
    summary->covariance = s.asDiagonal() * c_theta * s.asDiagonal() * summary->residual_variance;
    summary->covariance_classic = summary->covariance;
    summary->covariance_ok = true;
    summary->covariance_kind = "classic (residuals independent)";
    Eigen::MatrixXd robust;
    std::string why;
    if (cluster_length > 0) {
      if (RobustCovariance(problem, j, info, data, cluster_length, settings.jackknife_covariance_parameters, &robust,
                           &summary->clusters, &why)) {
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
  ReportIdentifiability(j, *theta, summary);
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
  for (int s = 0; s < kMotionStates; ++s) {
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
    for (int s = 0; s < kMotionStates; ++s) {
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
