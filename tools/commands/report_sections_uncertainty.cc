// The uncertainty section: statistics, IMO risk, intervals, histograms, bands and track clouds.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "commands/metric_names.h"
#include "commands/report_context.h"
#include "shipfit/analysis/manoeuvre_characteristics.h"
#include "shipfit/analysis/sensitivity.h"
#include "shipfit/core/enum_table.h"
#include "shipfit/core/text.h"

namespace shipfit::tools::report {
namespace {

// The statistics table (with the IMO risk, also a finding) and the interval figure.
std::string UncertaintyTable(Context* c, const UncertaintyResult& r, const std::string& slug) {
  const StudyUncertainty& a = *r.a;
  const std::string id = "u-" + slug;
  std::string h;
  const Json& metrics = r.data["metrics"];
  const bool values = r.computed && r.summary.values.rows() > 0;
  html::Table table({"characteristic", N("nominal"), N("mean"), N("std"), N("95 % interval"), N("CoV"),
                     N("P(above IMO limit)")});
  for (const auto& [name, m] : metrics.members()) {
    std::string unit;
    const std::string label = plot::MetricLabel(name, &unit);
    const double mean = JNum(m, "mean"), sd = JNum(m, "std");
    std::string exceed = "\xE2\x80\x93";
    std::string rule;
    const std::optional<double> limit = r.computed ? ImoLimit(r.nominal_c, name, &rule) : std::nullopt;
    if (limit && values) {
      const auto it = std::find_if(r.summary.metrics.begin(), r.summary.metrics.end(),
                                   [&](const MetricStatistics& s) { return s.name == name; });
      const Eigen::Index col = it - r.summary.metrics.begin();
      int above = 0, ok = 0;
      for (Eigen::Index k = 0; k < r.summary.values.rows(); ++k) {
        const double v = r.summary.values(k, col);
        if (!std::isfinite(v)) continue;
        ++ok;
        above += v > *limit;
      }
      const double p = ok > 0 ? 100.0 * above / ok : kNaN;
      exceed = html::Fixed(p, 1) + "\xC2\xA0%";
      if (p > 0) {
        c->findings.push_back({p >= 50 ? "fail" : "warn",
                               html::Badge(p >= 50 ? "fail" : "warn", "IMO risk") + " <a href=\"#" + id + "\">" +
                                   Esc(a.spec.text) + "</a>: " + Esc(label) + " above the IMO limit (" +
                                   WithUnit(*limit, unit) + ") in " + html::Fixed(p, 1) + " % of the samples"});
      }
    }
    table.Row({Esc(label) + (unit.empty() ? "" : " [" + Esc(unit) + "]"), N(Num(JNum(m, "nominal"), 5)), N(Num(mean, 5)),
               N(Num(sd, 3)), N(Num(JNum(m, "q025"), 5) + " \xE2\x80\xA6 " + Num(JNum(m, "q975"), 5)),
               N(mean != 0 && std::isfinite(sd) ? html::Fixed(100 * sd / std::abs(mean), 1) + "\xC2\xA0%" : "\xE2\x80\x93"),
               N(exceed)});
  }
  h += table.Html();
  plot::IntervalPlotOptions io;
  io.title = "Uncertainty of the " + a.spec.Describe();
  io.subtitle = r.computed ? std::to_string(r.summary.samples - r.summary.failed) + " successful samples" : "reused";
  h += c->figures.Add(plot::IntervalPlot(r.data, io), "intervals-" + slug,
                      "95 % intervals of the characteristics of the " + Esc(a.spec.Describe()) +
                          " relative to their values with the nominal coefficients.");
  return h;
}

// Histograms of the main characteristics of the samples.
std::string UncertaintyHistograms(Context* c, const UncertaintyResult& r, const std::string& slug) {
  const StudyUncertainty& a = *r.a;
  const Json& metrics = r.data["metrics"];
  std::string h;
// Histograms.
std::vector<std::string> chosen = a.plot_metrics;
if (chosen.empty()) {
  for (const std::string& n : DefaultValidationMetrics(a.spec)) {
    if (metrics.Has(n)) chosen.push_back(n);
  }
  if (chosen.empty()) {
    for (const auto& [name, m] : metrics.members()) {
      if (chosen.size() < 4) chosen.push_back(name);
    }
  }
}
std::vector<plot::HistogramPanel> panels;
for (const std::string& n : chosen) {
  const auto it = std::find_if(r.summary.metrics.begin(), r.summary.metrics.end(),
                               [&](const MetricStatistics& s) { return s.name == n; });
  if (it == r.summary.metrics.end()) continue;
  const Eigen::Index col = it - r.summary.metrics.begin();
  plot::HistogramPanel p;
  p.metric = n;
  for (Eigen::Index k = 0; k < r.summary.values.rows(); ++k) p.values.push_back(r.summary.values(k, col));
  p.nominal = it->nominal;
  std::string rule;
  p.limit = ImoLimit(r.nominal_c, n, &rule);
  if (p.limit) p.limit_label = "IMO limit " + plot::FormatNumber(*p.limit, 4);
  panels.push_back(std::move(p));
}
plot::HistogramPlotOptions ho;
ho.title = "Monte-Carlo distributions: " + a.spec.Describe();
ho.subtitle = std::to_string(r.summary.samples) + " samples";
h += c->figures.Add(plot::HistogramPlot(panels, ho), "histograms-" + slug,
                    "Distributions of the main characteristics of the " + Esc(a.spec.Describe()) +
                        ": histogram of the samples, 95 % interval (shaded), nominal and mean values and the IMO "
                        "limit where one applies.");
  return h;
}

// Bands of the time histories and the track cloud of the re-simulated samples.
std::string UncertaintyBands(Context* c, const UncertaintyResult& r, const std::string& slug) {
  const StudyUncertainty& a = *r.a;
  std::string h;
// Bands of the time histories and the track cloud.
if (!r.band_runs.empty()) {
  const std::vector<double>& t = r.nominal_run.t;
  std::vector<plot::BandPanel> bands;
  const std::pair<const char*, const char*> quantities[] = {
      {"psi", "\xCF\x88 [deg]"}, {"r", "r [deg/s]"}, {"U", "U [m/s]"}};
  const char* titles[] = {"heading", "yaw rate", "speed"};
  for (int q = 0; q < 3; ++q) {
    plot::BandPanel bp;
    bp.title = titles[q];
    bp.y_label = quantities[q].second;
    bp.t = t;
    plot::QuantileBand(r.band_runs, quantities[q].first, t, 0.025, 0.975, &bp.lo, &bp.hi);
    bp.nominal = plot::PlotQuantity(r.nominal_run, quantities[q].first);
    for (std::size_t k = 0; k < r.band_runs.size() && k < 25; ++k) {
      std::vector<double> v = plot::PlotQuantity(r.band_runs[k], quantities[q].first);
      std::vector<double> on_t;
      for (double tt : t) {
        const auto& rt = r.band_runs[k].t;
        on_t.push_back(tt <= rt.back() && !v.empty() ? InterpolateLinear(rt, v, tt) : kNaN);
      }
      bp.samples.push_back(on_t);
    }
    bands.push_back(std::move(bp));
  }
  plot::BandPlotOptions bo;
  bo.title = "Monte-Carlo bands: " + a.spec.Describe();
  bo.subtitle = std::to_string(r.band_runs.size()) + " re-simulated samples (the first of the same draw)";
  bo.band_label = "95 % band of " + std::to_string(r.band_runs.size()) + " samples";
  h += c->figures.Add(plot::BandPlot(bands, bo), "bands-" + slug,
                      "Heading, yaw rate and speed of the " + Esc(a.spec.Describe()) +
                          ": 2.5 % to 97.5 % band of the samples (shaded), some samples (thin) and the nominal run.");
  plot::TrackCloudOptions to;
  to.title = "Monte-Carlo tracks: " + a.spec.Describe();
  to.subtitle = std::to_string(r.band_runs.size()) + " samples";
  to.ship = plot::ShipOutline{c->length, c->beam};
  h += c->figures.Add(plot::TrackCloudPlot(r.nominal_run, r.band_runs, to), "tracks-" + slug,
                      "Tracks of the " + Esc(a.spec.Describe()) + " for the sampled coefficients (thin) and the "
                      "nominal coefficients (black), equal axes.");
}
  return h;
}

// One analysis: what it sampled, its table and figures.
std::string UncertaintyAnalysis(Context* c, std::size_t i) {
  std::string h;
  UncertaintyResult& r = c->uncertainties[i];
  const StudyUncertainty& a = *r.a;
  const std::string slug = std::to_string(i + 1) + "-" + Slug(a.spec.text);
  const std::string id = "u-" + slug;
  h += "<h3 id=\"" + id + "\">" + Esc(a.spec.Describe()) + " <code>" + Esc(a.spec.text) + "</code></h3>\n";
  if (!r.error.empty()) {
    h += "<p class=\"note\">" + Esc(r.error) + "</p>\n";
    c->findings.push_back({"warn", html::Badge("warn", "uncertainty") + " " + Esc(r.error)});
    return h;
  }
  if (r.computed) {
    std::string dist = a.from_fit ? "the fit's covariance of " + std::to_string(r.distribution.names.size()) +
                                        " coefficients"
                                  : "independent normals with \xCF\x83 = " + Num(100 * a.sigma, 3) + " % of |p| on " +
                                        std::to_string(r.distribution.names.size()) + " coefficients";
    h += "<p>" + std::to_string(r.summary.samples) + " samples (seed " + std::to_string(a.seed) + ") from " + Esc(dist) +
         " of the " + (a.fitted ? "fitted" : "database") + " set: " + std::to_string(r.summary.failed) + " failed, " +
         Num(r.summary.seconds, 3) + " s.</p>\n";
    std::vector<std::string> notes = r.distribution.notes;
    for (const std::string& n : r.summary.notes) {
      if (std::find(notes.begin(), notes.end(), n) == notes.end()) notes.push_back(n);
    }
    for (const std::string& n : notes) h += "<p class=\"small\">" + Esc(n) + "</p>\n";
    if (r.summary.failed > 0) {
      c->findings.push_back({"warn", html::Badge("warn", "uncertainty") + " <a href=\"#" + id + "\">" + Esc(a.spec.text) +
                                         "</a>: " + std::to_string(r.summary.failed) + " of " +
                                         std::to_string(r.summary.samples) + " samples failed"});
    }
  } else {
    h += "<p>Reused from <code>" + Esc(a.file) + "</code>.</p>\n";
  }
  h += UncertaintyTable(c, r, slug);
  if (r.computed && r.summary.values.rows() > 0) {
    h += UncertaintyHistograms(c, r, slug);
    h += UncertaintyBands(c, r, slug);
  }
  return h;
}

}  // namespace

std::string UncertaintySection(Context* c) {
  if (c->uncertainties.empty()) return "";
  std::string h = "<h2 id=\"uncertainty\">Uncertainty</h2>\n";
  h += "<p>Monte-Carlo propagation of coefficient uncertainty to the characteristics "
       "(docs/sensitivity_uncertainty.md): coefficients drawn from a multivariate normal, each sample simulated to "
       "completion; failed samples (diverged, not complete) are left out of the statistics.</p>\n";
  for (std::size_t i = 0; i < c->uncertainties.size(); ++i) h += UncertaintyAnalysis(c, i);
  return h;
}

}  // namespace shipfit::tools::report
