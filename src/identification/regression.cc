#include "shipfit/identification/regression.h"

#include <cmath>

#include <Eigen/Dense>

#include "shipfit/core/error.h"
#include "shipfit/core/text.h"

namespace shipfit {

namespace {

// Value and first derivative at sample i of a local quadratic least-squares fit over
// [i - w, i + w] (clipped at the ends).
void LocalQuadratic(const std::vector<double>& t, const std::vector<double>& y, int i, int w, double* value,
                    double* slope) {
  const int n = static_cast<int>(t.size());
  const int a = std::max(0, i - w), b = std::min(n - 1, i + w);
  Eigen::MatrixXd A(b - a + 1, 3);
  Eigen::VectorXd rhs(b - a + 1);
  for (int k = a; k <= b; ++k) {
    const double dt = t[static_cast<std::size_t>(k)] - t[static_cast<std::size_t>(i)];
    A(k - a, 0) = 1.0;
    A(k - a, 1) = dt;
    A(k - a, 2) = dt * dt;
    rhs(k - a) = y[static_cast<std::size_t>(k)];
  }
  const Eigen::Vector3d c = A.colPivHouseholderQr().solve(rhs);
  *value = c(0);
  *slope = c(1);
}

// The body velocities u, v, r of a trial at every sample: measured, or from local quadratics of
// positions and heading. @throws InputError when the trial cannot give them.
void TrialVelocities(const Trial& trial, int w, std::vector<double>* u, std::vector<double>* v,
                     std::vector<double>* r) {
  const Trajectory& d = trial.data;
  const int n = static_cast<int>(d.size());
  const bool have_uv = d.Has(Channel::kU) && d.Has(Channel::kV);
  const bool have_pos = d.Has(Channel::kX) && d.Has(Channel::kPsi);
  if (!have_uv && !have_pos) {
    throw InputError(trial.file + ": --start regression needs u and v, or positions and heading");
  }
  if (!d.Has(Channel::kR) && !d.Has(Channel::kPsi)) {
    throw InputError(trial.file + ": --start regression needs r or the heading");
  }
  u->assign(static_cast<std::size_t>(n), 0.0);
  v->assign(static_cast<std::size_t>(n), 0.0);
  r->assign(static_cast<std::size_t>(n), 0.0);
  for (int i = 0; i < n; ++i) {
    double val, slope;
    if (d.Has(Channel::kR)) {
      (*r)[static_cast<std::size_t>(i)] = d[Channel::kR][static_cast<std::size_t>(i)];
    } else {
      LocalQuadratic(d.t, d[Channel::kPsi], i, w, &val, &slope);
      (*r)[static_cast<std::size_t>(i)] = slope;
    }
    if (have_uv) {
      (*u)[static_cast<std::size_t>(i)] = d[Channel::kU][static_cast<std::size_t>(i)];
      (*v)[static_cast<std::size_t>(i)] = d[Channel::kV][static_cast<std::size_t>(i)];
    } else {
      double xd, yd, psi;
      LocalQuadratic(d.t, d[Channel::kX], i, w, &val, &xd);
      LocalQuadratic(d.t, d[Channel::kY], i, w, &val, &yd);
      LocalQuadratic(d.t, d[Channel::kPsi], i, w, &psi, &slope);
      (*u)[static_cast<std::size_t>(i)] = std::cos(psi) * xd + std::sin(psi) * yd;
      (*v)[static_cast<std::size_t>(i)] = -std::sin(psi) * xd + std::cos(psi) * yd;
    }
  }
}

}  // namespace

void EquationErrorStart(const Model& model, const std::vector<Trial>& trials,
                        const std::vector<std::string>& free, std::vector<double>* parameters,
                        RegressionSummary* summary, int half_window, const InputSchedule& constant_inputs) {
  *summary = RegressionSummary();
  std::vector<int> columns;
  for (const std::string& name : free) {
    const int idx = model.IndexOf(name);
    SHIPFIT_CHECK(idx >= 0);
    Term term;
    std::string why;
    ParseTermName(name, &term, &why);
    if (term.IsAcceleration()) continue;
    columns.push_back(idx);
    summary->regressed.push_back(name);
  }
  if (columns.empty()) return;
  std::vector<double> base = *parameters;
  for (int idx : columns) base[static_cast<std::size_t>(idx)] = 0.0;

  std::vector<Eigen::RowVectorXd> rows;
  std::vector<double> targets;
  std::vector<int> equation_of_row;
  const int w = half_window;
  for (const Trial& trial : trials) {
    const Trajectory& d = trial.data;
    const int n = static_cast<int>(d.size());
    std::vector<double> u, v, r;
    TrialVelocities(trial, w, &u, &v, &r);
    // Approach speed: the surge speed at the start of the record (Abkowitz), and the inputs.
    double u0 = 0.0;
    {
      double slope;
      LocalQuadratic(d.t, u, 0, w, &u0, &slope);
    }
    InputSchedule inputs = constant_inputs;
    inputs.AddRecorded(d, trial.file);
    inputs.Prepare(model, u0, nullptr);
    for (int i = w; i < n - w; ++i) {
      double us, vs, rs, ud, vd, rd;
      LocalQuadratic(d.t, u, i, w, &us, &ud);
      LocalQuadratic(d.t, v, i, w, &vs, &vd);
      LocalQuadratic(d.t, r, i, w, &rs, &rd);
      const double delta = d[Channel::kDelta][static_cast<std::size_t>(i)];
      const double psi = d.Has(Channel::kPsi) ? d[Channel::kPsi][static_cast<std::size_t>(i)] : 0.0;
      const InputSample in = inputs.At(d.t[static_cast<std::size_t>(i)]);
      double a0[3];
      model.Accelerations<double>(base.data(), us, vs, rs, psi, delta, in, u0, a0, nullptr);
      Eigen::MatrixXd cols(3, static_cast<int>(columns.size()));
      for (std::size_t j = 0; j < columns.size(); ++j) {
        std::vector<double> pj = base;
        pj[static_cast<std::size_t>(columns[j])] = 1.0;
        double aj[3];
        model.Accelerations<double>(pj.data(), us, vs, rs, psi, delta, in, u0, aj, nullptr);
        for (int e = 0; e < 3; ++e) cols(e, static_cast<int>(j)) = aj[e] - a0[e];
      }
      const double measured[3] = {ud, vd, rd};
      for (int e = 0; e < 3; ++e) {
        rows.push_back(cols.row(e));
        targets.push_back(measured[e] - a0[e]);
        equation_of_row.push_back(e);
      }
      ++summary->samples;
    }
  }
  if (summary->samples < static_cast<int>(columns.size())) {
    throw InputError("--start regression: too few samples for " + std::to_string(columns.size()) + " coefficients");
  }
  // Each equation is weighted by the spread of its measured accelerations.
  double scale[3] = {0, 0, 0};
  int count[3] = {0, 0, 0};
  for (std::size_t k = 0; k < targets.size(); ++k) {
    scale[equation_of_row[k]] += targets[k] * targets[k];
    ++count[equation_of_row[k]];
  }
  for (int e = 0; e < 3; ++e) scale[e] = count[e] > 0 && scale[e] > 0 ? std::sqrt(scale[e] / count[e]) : 1.0;
  Eigen::MatrixXd A(static_cast<int>(rows.size()), static_cast<int>(columns.size()));
  Eigen::VectorXd b(static_cast<int>(rows.size()));
  for (std::size_t k = 0; k < rows.size(); ++k) {
    A.row(static_cast<int>(k)) = rows[k] / scale[equation_of_row[k]];
    b(static_cast<int>(k)) = targets[k] / scale[equation_of_row[k]];
  }
  // Column scaling so the rank test is meaningful.
  Eigen::VectorXd cn(A.cols());
  for (int j = 0; j < A.cols(); ++j) {
    cn(j) = A.col(j).norm();
    if (cn(j) == 0) {
      throw InputError("--start regression: coefficient " + summary->regressed[static_cast<std::size_t>(j)] +
                       " is not excited by these trials");
    }
    A.col(j) /= cn(j);
  }
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(A);
  qr.setThreshold(1e-10);
  if (qr.rank() < A.cols()) {
    throw InputError("--start regression: the regression is rank-deficient (" + std::to_string(qr.rank()) + " of " +
                     std::to_string(A.cols()) + "): the trials do not separate the free coefficients");
  }
  const Eigen::VectorXd c = qr.solve(b);
  for (std::size_t j = 0; j < columns.size(); ++j) {
    (*parameters)[static_cast<std::size_t>(columns[j])] = c(static_cast<int>(j)) / cn(static_cast<int>(j));
  }
  summary->message = std::to_string(summary->regressed.size()) + " coefficients from " +
                     std::to_string(summary->samples) + " samples";
}

}  // namespace shipfit
