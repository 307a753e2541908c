// The text reports of an identification summary (BriefReport, FullReport).
#include "shipfit/identification/identify.h"

#include <cmath>
#include <cstdio>
#include <string>

#include "shipfit/core/text.h"

namespace shipfit {

namespace {

// printf into a std::string (lines of the report are short).
template <typename... Args>
std::string Format(const char* format, Args... args) {
  char buf[512];
  std::snprintf(buf, sizeof(buf), format, args...);
  return buf;
}

std::string CoefficientTable(const std::vector<CoefficientEstimate>& coefficients) {
  std::string out = "coefficients (internal convention):\n";
  out += Format("  %-12s %14s %14s %12s %9s  %-5s %s\n", "name", "start", "fitted", "std error", "change", "bound",
                "prior (mean +- sigma)");
  for (const CoefficientEstimate& e : coefficients) {
    const std::string std_error = e.std_error >= 0 ? Format("%12.4g", e.std_error) : Format("%12s", "-");
    const std::string change = e.start != 0.0 ? Format("%+8.1f%%", 100.0 * (e.value - e.start) / std::abs(e.start))
                                              : Format("%9s", "-");
    const std::string prior = e.prior ? Format("%.6g +- %.3g", e.prior->mean, e.prior->sigma) : std::string("-");
    out += Format("  %-12s %14.6g %14.6g %s %s  %-5s %s\n", e.name.c_str(), e.start, e.value, std_error.c_str(),
                  change.c_str(), e.at_bound ? "yes" : "no", prior.c_str());
  }
  return out;
}

std::string IdentifiabilityReport(const IdentificationSummary& s) {
  std::string out = "identifiability (column-scaled Jacobian of the free coefficients):\n";
  out += Format("  condition number %.4g\n", s.condition_number);
  if (s.singular_values.size() > 0) {
    out += "  singular values";
    for (int k = 0; k < s.singular_values.size(); ++k) out += Format(" %.4g", s.singular_values[k]);
    out += "\n";
  }
  const int n = static_cast<int>(s.coefficients.size());
  if (s.covariance_ok && s.correlation.rows() == n) {
    int pairs = 0;
    for (int a = 0; a < n; ++a) {
      for (int b = a + 1; b < n; ++b) {
        if (std::abs(s.correlation(a, b)) > 0.95) {
          out += Format("  |correlation| > 0.95: %s and %s (%.3f)\n",
                        s.coefficients[static_cast<std::size_t>(a)].name.c_str(),
                        s.coefficients[static_cast<std::size_t>(b)].name.c_str(), s.correlation(a, b));
          ++pairs;
        }
      }
    }
    if (pairs == 0) out += "  no pair with |correlation| > 0.95\n";
  } else {
    out += "  covariance not available\n";
  }
  if (s.weakest_combination.size() == n && n > 0) {
    out += "  weakest combination:";
    for (int j = 0; j < n; ++j) {
      out += Format(" %+.3f %s", s.weakest_combination[j], s.coefficients[static_cast<std::size_t>(j)].name.c_str());
    }
    out += "\n";
  }
  return out;
}

std::string TrialTable(const std::vector<TrialReport>& trials) {
  static const char* const kNames[kNumChannels] = {"x", "y", "psi", "u", "v", "r", "delta"};
  std::string out = "trials (RMS per channel, SI: m, rad, m/s, rad/s; start -> fitted):\n";
  for (const TrialReport& t : trials) {
    out += "  " + t.file + "\n   ";
    for (int c = 0; c < kNumChannels; ++c) {
      const std::size_t k = static_cast<std::size_t>(c);
      if (t.rms_before[k] < 0 && t.rms_after[k] < 0) continue;
      out += Format(" %s %.4g -> %.4g", kNames[k], t.rms_before[k], t.rms_after[k]);
    }
    out += "\n";
    if (t.diverged) out += Format("    diverged at t = %.6g s: %s\n", t.divergence_time, t.divergence_reason.c_str());
  }
  return out;
}

}  // namespace

std::string IdentificationSummary::BriefReport() const {
  char buf[256];
  std::snprintf(buf, sizeof(buf), "fit %s (%s): cost %.6g -> %.6g in %d iterations, %.2f s; %s\n",
                converged ? "converged" : "did NOT converge", shooting.c_str(), initial_cost, final_cost, iterations,
                seconds, EnumToString(kIdentificationTerminationTable, termination).c_str());
  std::string out = buf;
  if (!message.empty()) out += "  " + message + "\n";
  return out;
}

std::string IdentificationSummary::FullReport() const {
  std::string out = BriefReport();
  out += CoefficientTable(coefficients);
  if (!coefficients.empty()) out += IdentifiabilityReport(*this);
  out += TrialTable(trials);
  return out;
}

}  // namespace shipfit
