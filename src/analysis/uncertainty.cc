#include "shipfit/analysis/uncertainty.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include "parallel_for.h"
#include "shipfit/analysis/manoeuvre_characteristics.h"
#include "shipfit/analysis/sensitivity.h"
#include "shipfit/core/angles.h"
#include "shipfit/core/error.h"
#include "shipfit/core/options.h"
#include "shipfit/core/text.h"

namespace shipfit {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// A FIT.json correlation matrix is written with 12 significant digits: its diagonal is 1 and it is
// symmetric to far better than this.
constexpr double kCorrelationTolerance = 1e-6;
// At most this many failure messages are kept in the summary.
constexpr std::size_t kMaxFailureMessages = 10;

// Standard normal deviates from a std::mt19937_64 by the Box-Muller transform on 53-bit uniforms.
// Unlike std::normal_distribution (whose algorithm the standard leaves to the library), the stream
// depends on the seed alone.
class NormalStream {
 public:
  explicit NormalStream(std::uint64_t seed) : engine_(seed) {}

  double Next() {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    constexpr double kTwoToMinus53 = 1.0 / 9007199254740992.0;
    const double u1 = (static_cast<double>(engine_() >> 11) + 1.0) * kTwoToMinus53;  // (0, 1]
    const double u2 = static_cast<double>(engine_() >> 11) * kTwoToMinus53;          // [0, 1)
    const double radius = std::sqrt(-2.0 * std::log(u1));
    const double angle = 2.0 * kPi * u2;
    spare_ = radius * std::sin(angle);
    has_spare_ = true;
    return radius * std::cos(angle);
  }

 private:
  std::mt19937_64 engine_;
  double spare_ = 0.0;
  bool has_spare_ = false;
};

std::string Format(const char* format, double value) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), format, value);
  return buf;
}

const Json& Member(const Json& object, const char* key, Json::Type type, const std::string& where) {
  const Json& value = object[key];
  if (value.type() != type) {
    const char* kinds[] = {"null", "a boolean", "a number", "a string", "an array", "an object"};
    throw InputError(where + ": '" + key + "' must be " + kinds[static_cast<int>(type)]);
  }
  return value;
}

}  // namespace

bool CoefficientDistribution::IsValid(const Model& model, std::string* why) const {
  const Eigen::Index n = static_cast<Eigen::Index>(indices.size());
  if (n == 0) {
    *why = "the distribution varies no coefficient";
    return false;
  }
  if (static_cast<Eigen::Index>(names.size()) != n || mean.size() != n || covariance.rows() != n ||
      covariance.cols() != n) {
    *why = "the distribution's names, mean and covariance have different sizes";
    return false;
  }
  for (Eigen::Index a = 0; a < n; ++a) {
    const int idx = indices[static_cast<std::size_t>(a)];
    if (idx < 0 || idx >= model.NumParameters() || (a > 0 && idx <= indices[static_cast<std::size_t>(a - 1)])) {
      *why = "the distribution's coefficient indices must be valid and increasing";
      return false;
    }
    if (!std::isfinite(mean(a)) || !(covariance(a, a) >= 0)) {
      *why = "coefficient " + names[static_cast<std::size_t>(a)] + ": mean not finite or negative variance";
      return false;
    }
    for (Eigen::Index b = 0; b < n; ++b) {
      const double c = covariance(a, b);
      if (!std::isfinite(c) || std::abs(c - covariance(b, a)) > 1e-12 * std::max(1e-300, std::abs(c))) {
        *why = "the covariance must be finite and symmetric";
        return false;
      }
    }
  }
  return true;
}

namespace {

// One coefficient of a FIT.json report, as listed there.
struct FitEntry {
  std::string name;
  int index;
  double value;      // stored convention
  double std_error;
  std::size_t position;  // in the FIT.json list
};

// The fitted coefficients of FIT.json's 'coefficients' list; each must be in the set, once, with a standard error.
std::vector<FitEntry> ReadFitEntries(const Model& model, const Ship& ship, const CoefficientSet& set,
                                     const Json& coefficients, const std::string& fit_file) {
  std::vector<FitEntry> entries;
  for (std::size_t k = 0; k < coefficients.size(); ++k) {
    const std::string where = fit_file + ": coefficients[" + std::to_string(k) + "]";
    const Json& c = coefficients[k];
    if (c.type() != Json::Type::kObject) throw InputError(where + " is not an object");
    const std::string name = Member(c, "name", Json::Type::kString, where).AsString();
    const int idx = model.IndexOf(name);
    if (idx < 0) {
      throw InputError(fit_file + ": coefficient '" + name + "' is not in set '" + set.name + "' of ship '" +
                       ship.id + "'");
    }
    for (const FitEntry& e : entries) {
      if (e.index == idx) throw InputError(fit_file + ": coefficient '" + name + "' is listed twice");
    }
    const double value = Member(c, "value", Json::Type::kNumber, where + " (" + name + ")").AsNumber();
    if (c["std_error"].type() != Json::Type::kNumber) {
      throw InputError(fit_file + ": coefficient '" + name +
                       "' has no standard error (the fit's covariance was not available); use --sigma instead");
    }
    const double se = c["std_error"].AsNumber();
    if (!(se >= 0) || !std::isfinite(se) || !std::isfinite(value)) {
      throw InputError(fit_file + ": coefficient '" + name + "': value and std_error must be finite, std_error >= 0");
    }
    entries.push_back({name, idx, value, se, k});
  }
  return entries;
}

// For each position in correlation.names, the entry it names: every fitted coefficient exactly once.
std::vector<std::size_t> CorrelationOrder(const Json& corr_names, const std::vector<FitEntry>& entries,
                                          const std::string& fit_file) {
  const std::size_t n = entries.size();
  std::vector<std::size_t> entry_of(n, n);
  for (std::size_t a = 0; a < n; ++a) {
    if (corr_names[a].type() != Json::Type::kString) throw InputError(fit_file + ": correlation.names must be strings");
    for (std::size_t e = 0; e < n; ++e) {
      if (entries[e].name == corr_names[a].AsString()) entry_of[a] = e;
    }
    if (entry_of[a] == n) {
      throw InputError(fit_file + ": correlation names '" + corr_names[a].AsString() +
                       "', which is not among the fitted coefficients");
    }
    for (std::size_t b = 0; b < a; ++b) {
      if (entry_of[b] == entry_of[a]) throw InputError(fit_file + ": correlation names a coefficient twice");
    }
  }
  return entry_of;
}

// The correlation matrix of FIT.json, rearranged into entry order and checked: unit diagonal, symmetric,
// entries in [-1, 1] (all up to kCorrelationTolerance, since the report rounds them).
Eigen::MatrixXd ReadCorrelation(const Json& fit, const std::vector<FitEntry>& entries, const std::string& fit_file) {
  const Json& correlation = Member(fit, "correlation", Json::Type::kObject, fit_file);
  const Json& corr_names = Member(correlation, "names", Json::Type::kArray, fit_file + ": correlation");
  const Json& matrix = Member(correlation, "matrix", Json::Type::kArray, fit_file + ": correlation");
  const std::size_t n = entries.size();
  if (matrix.size() == 0) {
    throw InputError(fit_file + ": the correlation matrix is empty (the fit's covariance was not available); "
                     "use --sigma instead");
  }
  if (corr_names.size() != n || matrix.size() != n) {
    throw InputError(fit_file + ": correlation.names and correlation.matrix must list the " + std::to_string(n) +
                     " fitted coefficients");
  }
  const std::vector<std::size_t> entry_of = CorrelationOrder(corr_names, entries, fit_file);
  Eigen::MatrixXd rho(n, n);  // in entry order
  for (std::size_t a = 0; a < n; ++a) {
    const Json& row = matrix[a];
    if (row.type() != Json::Type::kArray || row.size() != n) {
      throw InputError(fit_file + ": correlation.matrix row " + std::to_string(a + 1) + " must hold " +
                       std::to_string(n) + " numbers");
    }
    for (std::size_t b = 0; b < n; ++b) {
      if (row[b].type() != Json::Type::kNumber || !std::isfinite(row[b].AsNumber())) {
        throw InputError(fit_file + ": correlation.matrix has an entry that is not a number");
      }
      rho(static_cast<Eigen::Index>(entry_of[a]), static_cast<Eigen::Index>(entry_of[b])) = row[b].AsNumber();
    }
  }
  for (Eigen::Index a = 0; a < static_cast<Eigen::Index>(n); ++a) {
    if (std::abs(rho(a, a) - 1.0) > kCorrelationTolerance) {
      throw InputError(fit_file + ": the correlation of '" + entries[static_cast<std::size_t>(a)].name +
                       "' with itself is " + FormatDouble(rho(a, a)) + ", not 1");
    }
    for (Eigen::Index b = 0; b < static_cast<Eigen::Index>(n); ++b) {
      if (std::abs(rho(a, b) - rho(b, a)) > kCorrelationTolerance || std::abs(rho(a, b)) > 1.0 + kCorrelationTolerance) {
        throw InputError(fit_file + ": the correlation matrix is not symmetric with entries in [-1, 1]");
      }
    }
  }
  return rho;
}

}  // namespace

CoefficientDistribution DistributionFromFit(const Model& model, const Ship& ship, const CoefficientSet& set,
                                            const Json& fit, const std::string& fit_file) {
  if (fit.type() != Json::Type::kObject) throw InputError(fit_file + ": not a FIT.json report (not an object)");
  if (fit.Has("ship") && fit["ship"].type() == Json::Type::kString && fit["ship"].AsString() != ship.id) {
    throw InputError(fit_file + ": the fit is for ship '" + fit["ship"].AsString() + "', not '" + ship.id + "'");
  }
  const std::string fit_set = Member(fit, "set", Json::Type::kString, fit_file).AsString();
  if (fit_set != set.name) {
    throw InputError(fit_file + ": the fit is for coefficient set '" + fit_set + "', not '" + set.name +
                     "' (choose it with --set)");
  }
  const Json& coefficients = Member(fit, "coefficients", Json::Type::kArray, fit_file);
  if (coefficients.size() == 0) throw InputError(fit_file + ": 'coefficients' is empty");
  const std::vector<FitEntry> entries = ReadFitEntries(model, ship, set, coefficients, fit_file);
  const std::size_t n = entries.size();
  const Eigen::MatrixXd rho = ReadCorrelation(fit, entries, fit_file);

  // Internal convention, in model order.
  std::vector<std::size_t> order(n);
  for (std::size_t e = 0; e < n; ++e) order[e] = e;
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return entries[a].index < entries[b].index; });
  CoefficientDistribution d;
  d.source = "fit";
  d.mean.resize(static_cast<Eigen::Index>(n));
  d.covariance.resize(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(n));
  for (std::size_t a = 0; a < n; ++a) {
    const FitEntry& ea = entries[order[a]];
    const double sa = model.ConventionSign(ea.index);
    d.indices.push_back(ea.index);
    d.names.push_back(ea.name);
    d.mean(static_cast<Eigen::Index>(a)) = sa * ea.value;
    for (std::size_t b = 0; b < n; ++b) {
      const FitEntry& eb = entries[order[b]];
      const double sb = model.ConventionSign(eb.index);
      const double r = a == b ? 1.0
                              : 0.5 * (rho(static_cast<Eigen::Index>(order[a]), static_cast<Eigen::Index>(order[b])) +
                                       rho(static_cast<Eigen::Index>(order[b]), static_cast<Eigen::Index>(order[a])));
      d.covariance(static_cast<Eigen::Index>(a), static_cast<Eigen::Index>(b)) = sa * sb * ea.std_error * eb.std_error * r;
    }
  }
  if (fit["converged"].type() == Json::Type::kBool && !fit["converged"].AsBool()) {
    d.notes.push_back(fit_file + " reports a fit that did not converge");
  }
  d.notes.push_back(std::to_string(n) + " fitted coefficients from " + fit_file +
                    " (mean = fitted value, covariance from std_error and the correlation matrix); the other " +
                    std::to_string(model.NumParameters() - static_cast<int>(n)) + " at their set values");
  return d;
}

CoefficientDistribution RelativeSigmaDistribution(const Model& model, double relative_sigma,
                                                  const std::vector<std::string>& names) {
  if (!(relative_sigma > 0 && relative_sigma <= 1)) {
    throw InputError("the relative sigma must lie in (0, 1], got " + FormatDouble(relative_sigma));
  }
  std::vector<int> chosen;
  if (names.empty()) {
    for (int i = 0; i < model.NumParameters(); ++i) chosen.push_back(i);
  } else {
    for (const std::string& name : names) {
      const int idx = model.IndexOf(name);
      if (idx < 0) throw InputError("coefficient '" + name + "' is not in the coefficient set");
      if (std::find(chosen.begin(), chosen.end(), idx) != chosen.end()) {
        throw InputError("coefficient '" + name + "' is given twice");
      }
      chosen.push_back(idx);
    }
    std::sort(chosen.begin(), chosen.end());
  }
  CoefficientDistribution d;
  d.source = "sigma";
  std::vector<std::string> zero;
  std::vector<double> means, sigmas;
  for (int idx : chosen) {
    const double p = model.parameters()[static_cast<std::size_t>(idx)];
    if (p == 0.0) {
      zero.push_back(model.names()[static_cast<std::size_t>(idx)]);
      continue;
    }
    d.indices.push_back(idx);
    d.names.push_back(model.names()[static_cast<std::size_t>(idx)]);
    means.push_back(p);
    sigmas.push_back(relative_sigma * std::abs(p));
  }
  if (d.indices.empty()) throw InputError("every chosen coefficient is zero: a relative sigma gives no spread");
  const Eigen::Index n = static_cast<Eigen::Index>(d.indices.size());
  d.mean = Eigen::Map<const Eigen::VectorXd>(means.data(), n);
  d.covariance = Eigen::MatrixXd::Zero(n, n);
  for (Eigen::Index a = 0; a < n; ++a) d.covariance(a, a) = sigmas[static_cast<std::size_t>(a)] * sigmas[static_cast<std::size_t>(a)];
  d.notes.push_back(std::to_string(n) + " coefficients with independent normal spread sigma = " +
                    FormatDouble(relative_sigma) + " x |value|");
  if (!zero.empty()) {
    std::string list;
    for (const std::string& z : zero) list += (list.empty() ? "" : ", ") + z;
    d.notes.push_back("zero in the set, held fixed: " + list);
  }
  return d;
}

Eigen::MatrixXd CovarianceFactor(const Eigen::MatrixXd& covariance, std::string* note) {
  SHIPFIT_CHECK(covariance.rows() == covariance.cols());
  note->clear();
  const Eigen::LLT<Eigen::MatrixXd> llt(covariance);
  if (llt.info() == Eigen::Success) {
    const Eigen::MatrixXd l = llt.matrixL();
    if (l.allFinite() && (l.diagonal().array() > 0).all()) return l;
  }
  // Not positive definite (round-off in a near-singular fit covariance, a zero std_error, or an
  // inconsistent correlation matrix): C ~ V diag(max(lambda, 0)) V^T.
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(covariance);
  SHIPFIT_CHECK(eig.info() == Eigen::Success);
  Eigen::VectorXd lambda = eig.eigenvalues();
  int clipped = 0;
  for (Eigen::Index i = 0; i < lambda.size(); ++i) {
    if (lambda(i) < 0) {
      ++clipped;
      lambda(i) = 0.0;
    }
  }
  *note = "the covariance is not positive definite (smallest eigenvalue " + Format("%.3g", eig.eigenvalues()(0)) +
          ", largest " + Format("%.3g", eig.eigenvalues()(lambda.size() - 1)) + "): " + std::to_string(clipped) +
          " negative eigenvalue(s) clipped to zero; samples drawn from the nearest positive semi-definite matrix";
  return eig.eigenvectors() * lambda.cwiseSqrt().asDiagonal();
}

void DrawParameterSamples(const Model& model, const CoefficientDistribution& distribution, int count,
                          std::uint64_t seed, std::vector<std::vector<double>>* samples,
                          std::vector<std::string>* notes) {
  SHIPFIT_CHECK(samples != nullptr && count >= 0);
  std::string why;
  if (!distribution.IsValid(model, &why)) throw InputError("coefficient distribution: " + why);
  std::string note;
  const Eigen::MatrixXd factor = CovarianceFactor(distribution.covariance, &note);
  if (!note.empty() && notes != nullptr) notes->push_back(note);
  const Eigen::Index n = distribution.mean.size();
  NormalStream normal(seed);
  Eigen::VectorXd z(n);
  samples->assign(static_cast<std::size_t>(count), model.parameters());
  for (int s = 0; s < count; ++s) {
    for (Eigen::Index i = 0; i < n; ++i) z(i) = normal.Next();
    const Eigen::VectorXd p = distribution.mean + factor * z;
    std::vector<double>& out = (*samples)[static_cast<std::size_t>(s)];
    for (Eigen::Index i = 0; i < n; ++i) out[static_cast<std::size_t>(distribution.indices[static_cast<std::size_t>(i)])] = p(i);
  }
}

SimulationConfig UncertaintySimulationConfig() {
  SimulationConfig config;
  config.integrator.type = IntegratorType::kDormandPrince;
  config.integrator.tolerance = kDefaultTolerance;
  config.duration = 0.0;
  config.sample = 1.0;
  config.extra_channels = false;
  config.store = true;
  return config;
}

bool UncertaintyOptions::IsValid(std::string* why) const {
  if (samples < 2 || samples > 1000000) {
    *why = "samples must be at least 2 and at most 1000000, got " + std::to_string(samples);
    return false;
  }
  if (!CheckRange("threads", threads, 0, 256, why, "(0 = all cores)")) return false;
  return IsValidForCharacteristics(simulation, why);
}

double Quantile(const std::vector<double>& sorted, double q) {
  SHIPFIT_CHECK(!sorted.empty());
  const double h = (static_cast<double>(sorted.size()) - 1.0) * std::clamp(q, 0.0, 1.0);
  const std::size_t lo = static_cast<std::size_t>(std::floor(h));
  const std::size_t hi = std::min(lo + 1, sorted.size() - 1);
  return sorted[lo] + (h - static_cast<double>(lo)) * (sorted[hi] - sorted[lo]);
}

void PropagateUncertainty(const Model& model, const ManoeuvreSpec& spec,
                          const CoefficientDistribution& distribution, const UncertaintyOptions& options,
                          UncertaintySummary* summary) {
  SHIPFIT_CHECK(summary != nullptr);
  const auto start_time = std::chrono::steady_clock::now();
  std::string why;
  if (!options.IsValid(&why)) throw InputError("uncertainty options: " + why);
  if (!distribution.IsValid(model, &why)) throw InputError("coefficient distribution: " + why);

  // Nominal run at the mean: it defines the metrics.
  std::vector<double> nominal = model.parameters();
  for (std::size_t i = 0; i < distribution.indices.size(); ++i) {
    nominal[static_cast<std::size_t>(distribution.indices[i])] = distribution.mean(static_cast<Eigen::Index>(i));
  }
  Trajectory run;
  ManoeuvreCharacteristics nominal_c;
  if (!SimulateCharacteristics(model, spec, options.simulation, nominal, &run, &nominal_c, &why)) {
    throw InputError("the nominal run of " + spec.text + " (coefficients at their mean) failed: " + why);
  }
  const std::vector<std::string> metrics = SelectMetrics(nominal_c, spec, options.metrics);
  const std::map<std::string, double> nominal_values = NumericMetrics(nominal_c);

  UncertaintySummary out;
  out.source = distribution.source;
  out.samples = options.samples;
  out.seed = options.seed;
  out.coefficients = distribution.names;
  out.notes = distribution.notes;

  // All samples first, serially from the seed; then the simulations in parallel.
  std::vector<std::vector<double>> samples;
  DrawParameterSamples(model, distribution, options.samples, options.seed, &samples, &out.notes);
  const std::size_t m = metrics.size();
  const int n = options.samples;
  std::vector<std::vector<double>> values(static_cast<std::size_t>(n));
  std::vector<std::string> reasons(static_cast<std::size_t>(n));
  std::vector<char> ok(static_cast<std::size_t>(n), 0);
  out.threads = internal::WorkerCount(options.threads, n);
  std::vector<Trajectory> workspaces(static_cast<std::size_t>(out.threads));
  internal::ParallelFor(n, out.threads, [&](int s, int worker) {
    const std::size_t k = static_cast<std::size_t>(s);
    ok[k] = SimulateMetrics(model, spec, options.simulation, samples[k], metrics,
                            &workspaces[static_cast<std::size_t>(worker)], &values[k], &reasons[k])
                ? 1
                : 0;
  });

  // Statistics, serially in sample order.
  out.failed = 0;
  out.sample_ok.assign(static_cast<std::size_t>(n), false);
  for (int s = 0; s < n; ++s) {
    const std::size_t k = static_cast<std::size_t>(s);
    out.sample_ok[k] = ok[k] != 0;
    if (ok[k]) continue;
    ++out.failed;
    if (out.failures.size() < kMaxFailureMessages) out.failures.push_back("sample " + std::to_string(s + 1) + ": " + reasons[k]);
  }
  if (options.keep_values) {
    out.values = Eigen::MatrixXd::Constant(n, static_cast<Eigen::Index>(m), kNaN);
    for (int s = 0; s < n; ++s) {
      if (!ok[static_cast<std::size_t>(s)]) continue;
      for (std::size_t j = 0; j < m; ++j) out.values(s, static_cast<Eigen::Index>(j)) = values[static_cast<std::size_t>(s)][j];
    }
  }
  const int good = n - out.failed;
  for (std::size_t j = 0; j < m; ++j) {
    MetricStatistics st;
    st.name = metrics[j];
    st.nominal = nominal_values.at(metrics[j]);
    std::vector<double> x;
    x.reserve(static_cast<std::size_t>(good));
    for (int s = 0; s < n; ++s) {
      if (ok[static_cast<std::size_t>(s)]) x.push_back(values[static_cast<std::size_t>(s)][j]);
    }
    if (x.size() >= 2) {
      double sum = 0.0;
      for (double v : x) sum += v;
      st.mean = sum / static_cast<double>(x.size());
      double ss = 0.0;
      for (double v : x) ss += (v - st.mean) * (v - st.mean);
      st.std = std::sqrt(ss / static_cast<double>(x.size() - 1));
      std::sort(x.begin(), x.end());
      st.q025 = Quantile(x, 0.025);
      st.q975 = Quantile(x, 0.975);
      st.min = x.front();
      st.max = x.back();
    } else {
      st.mean = st.std = st.q025 = st.q975 = st.min = st.max = kNaN;
    }
    out.metrics.push_back(st);
  }
  if (out.failed > 0) {
    out.notes.push_back(std::to_string(out.failed) + " of " + std::to_string(n) +
                        " samples failed (diverged, did not complete or missed a metric) and are excluded; the "
                        "statistics are conditional on success");
  }
  if (good < 2) out.notes.push_back("fewer than 2 successful samples: no statistics");
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_time).count();
  *summary = std::move(out);
}

std::string UncertaintySummary::BriefReport() const {
  char buf[256];
  std::snprintf(buf, sizeof(buf),
                "Monte Carlo: %d samples (%s, %zu coefficients), %d failed, seed %llu, %d thread%s, %.2f s\n", samples,
                source.c_str(), coefficients.size(), failed, static_cast<unsigned long long>(seed), threads,
                threads == 1 ? "" : "s", seconds);
  std::string out = buf;
  for (const std::string& n : notes) out += "note: " + n + "\n";
  for (const std::string& f : failures) out += "failed: " + f + "\n";
  return out;
}

std::string UncertaintySummary::Table() const {
  char buf[256];
  std::snprintf(buf, sizeof(buf), "%-28s %13s %13s %12s %13s %13s\n", "metric", "nominal", "mean", "std", "q2.5%",
                "q97.5%");
  std::string out = buf;
  for (const MetricStatistics& m : metrics) {
    std::snprintf(buf, sizeof(buf), "%-28s %13.6g %13.6g %12.4g %13.6g %13.6g\n", m.name.c_str(), m.nominal, m.mean,
                  m.std, m.q025, m.q975);
    out += buf;
  }
  return out;
}

}  // namespace shipfit
