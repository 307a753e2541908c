#include "shipfit/workflows/write_back.h"

#include <cstdio>
#include <ctime>

#include "shipfit/core/error.h"
#include "shipfit/core/text.h"

namespace shipfit {

namespace {

Quantity Rounded(double value, int digits) {
  if (digits <= 0) return Quantity::FromValue(value);
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.*g", digits, value);
  Quantity q{buf, 0.0};
  ParseDouble(q.text, &q.value);
  return q;
}

}  // namespace

std::vector<FittedCoefficient> FittedCoefficients(const Model& model, const IdentificationSummary& summary) {
  std::vector<FittedCoefficient> out;
  out.reserve(summary.coefficients.size());
  for (const CoefficientEstimate& e : summary.coefficients) {
    const double sign = model.ConventionSign(e.index);
    out.push_back({e.name, e.start * sign, e.value * sign, e.std_error, e.at_bound});
  }
  return out;
}

Eigen::MatrixXd StoredCorrelation(const Model& model, const IdentificationSummary& summary) {
  if (!summary.covariance_ok) return Eigen::MatrixXd();
  const Eigen::Index n = static_cast<Eigen::Index>(summary.coefficients.size());
  Eigen::MatrixXd rho(n, n);
  for (Eigen::Index a = 0; a < n; ++a) {
    for (Eigen::Index b = 0; b < n; ++b) {
      rho(a, b) = model.ConventionSign(summary.coefficients[static_cast<std::size_t>(a)].index) *
                  model.ConventionSign(summary.coefficients[static_cast<std::size_t>(b)].index) *
                  summary.correlation(a, b);
    }
  }
  return rho;
}

void WriteBack(const std::vector<FittedCoefficient>& fitted, const WriteBackOptions& options, CoefficientSet* set) {
  for (const FittedCoefficient& f : fitted) {
    if (set->Find(f.name) == nullptr) {
      throw InputError("write-back: coefficient '" + f.name + "' is not in set '" + set->name + "'");
    }
  }
  const std::string date = options.date.empty() ? TodayUtc() : options.date;
  for (const FittedCoefficient& f : fitted) {
    Coefficient* c = set->Find(f.name);
    c->quantity = Rounded(f.value, options.value_digits);
    if (f.std_error >= 0) c->std_error = Rounded(f.std_error, options.std_error_digits);
    c->provenance = Provenance::kFitted;
    c->date = date;
    c->source = options.source;
  }
}

std::string FitSource(const std::string& tool, const std::vector<std::string>& trial_files) {
  std::string files;
  for (const std::string& f : trial_files) files += (files.empty() ? "" : " ") + f;
  return tool + " fit to " + files;
}

std::string TodayUtc() {
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&now, &tm);
  char buf[32];
  std::strftime(buf, sizeof(buf), "%Y-%m-%d", &tm);
  return buf;
}

}  // namespace shipfit
