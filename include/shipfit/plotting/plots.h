// The figures of shipfit (docs/plots.md): trajectory, time histories, zigzag, fit residuals,
// sensitivity tornado, Monte-Carlo histograms, intervals and bands. Each builder returns a Figure
// (figure.h); Figure::ToSvg(id) gives the SVG.
//
//   Trajectory run = ReadTrajectoryCsv("turn35.csv");
//   std::string text;
//   ManoeuvreCharacteristics c = ComputeCharacteristics(run, ManoeuvreSpec::Parse("turn:35"), 160.93, 7.7175, &text);
//   TrajectoryPlotOptions o;
//   o.ship = ShipOutline{160.93, 0.0};          // B = 0: L/7 (documented assumption)
//   o.characteristics = &c;                     // execute, 90/180 deg points, dimension lines
//   std::string svg = TrajectoryPlot({{"prediction", &run}}, o).ToSvg("trajectory");
//
// Series are drawn in SeriesColour order unless a colour is given: the first series is the
// reference (its outlines, events and characteristics are drawn); measured trials are drawn thin
// with markers. Angles are plotted in degrees, times in seconds on the record's clock.
#ifndef SHIPFIT_PLOTTING_PLOTS_H_
#define SHIPFIT_PLOTTING_PLOTS_H_

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "shipfit/characteristics/characteristics.h"
#include "shipfit/core/json.h"
#include "shipfit/plotting/figure.h"
#include "shipfit/trials/trajectory.h"

namespace shipfit::plot {

// The ship drawn to scale. beam <= 0: L/7 (kAssumedBeamRatio), flagged in the caption.
constexpr double kAssumedLengthBeamRatio = 7.0;
struct ShipOutline {
  double length = 0.0;  // L [m]; 0: no outlines
  double beam = 0.0;    // B [m]
};
// The waterline outline of a ship of L x B centred at midship (north x, east y) with heading psi
// [rad]: a parallel middle body, a parabolic bow and a rounded stern. Returns (east, north) points.
void ShipOutlinePolygon(double length, double beam, double x_north, double y_east, double psi,
                        std::vector<double>* east, std::vector<double>* north);

struct TrackSeries {
  std::string label;
  const Trajectory* data = nullptr;
  bool measured = false;  // a trial: a thin dashed line with markers
  std::string colour;     // "" = SeriesColour(index)
};

struct TrajectoryPlotOptions {
  std::string title;
  std::string subtitle;
  ShipOutline ship;
  double outline_interval_s = 0.0;        // 0: about one outline per 2.5 L of track, a round number of s
  const ManoeuvreCharacteristics* characteristics = nullptr;  // of series[0] (ComputeCharacteristics of a turning circle)
  bool imo_limits = true;                 // draw the IMO advance and tactical-diameter limits
  int width = 860;
  int height = 780;
};
// x0/y0 track plot with equal axes (north up, east right): ship outlines at intervals, the rudder
// execute, the 90 and 180 deg points, dimension lines for advance, transfer and tactical diameter
// (class "dimension", data-dimension, data-value = the characteristics' values), the approach
// course and the IMO limits. @pre series non-empty, every data has x and y.
Figure TrajectoryPlot(const std::vector<TrackSeries>& series, const TrajectoryPlotOptions& options);

struct HistoryPlotOptions {
  std::string title;
  std::string subtitle;
  const ManoeuvreCharacteristics* characteristics = nullptr;  // of series[0]: execute times marked
  int width = 900;
  int panel_height = 150;
};
// Stacked time histories sharing the time axis: heading psi, yaw rate r, surge u, sway v, rudder
// (commanded delta_c, actual delta, effective delta_e at the rudder), drift angle beta and drift
// angle at the rudder beta_R (the first source paper's figures 3 and 5). Panels only for what some
// series records; beta of a series without the beta column is atan2(-v, u).
Figure HistoryPlot(const std::vector<TrackSeries>& series, const HistoryPlotOptions& options);

struct ZigzagPlotOptions {
  std::string title;
  std::string subtitle;
  const ManoeuvreCharacteristics* characteristics = nullptr;  // of series[0] (a zigzag): check lines, executes, overshoots
  int width = 900;
  int height = 500;
};
// Heading change psi - psi0 and rudder delta on one axis, the check headings, the executes and
// the overshoots annotated (class "overshoot", data-index, data-value = overshoots_deg).
Figure ZigzagPlot(const std::vector<TrackSeries>& series, const ZigzagPlotOptions& options);

struct ResidualSeries {
  std::string label;
  const Trajectory* measured = nullptr;
  const Trajectory* simulated = nullptr;  // interpolated at the measured times
  std::string colour;
};
struct ResidualPlotOptions {
  std::string title;
  std::string subtitle;
  // Measurement sigma per channel in the CSV units (m, deg, m/s, deg/s); <= 0: no band.
  std::array<double, kNumChannels> sigma{{1.0, 1.0, 0.1, 0.02, 0.02, 0.01, 0.0}};
  int width = 900;
  int panel_height = 200;
};
// Residual = measured - simulated per channel (x, y, psi, u, v, r present in both), one panel per
// channel in two columns, the RMS of each series written in the panel.
Figure ResidualPlot(const std::vector<ResidualSeries>& series, const ResidualPlotOptions& options);
// The residuals of one channel in the CSV's units at the measured times (psi wrapped to +-180
// deg); NaN where the simulation does not cover the time. Empty when either lacks the channel.
std::vector<double> ChannelResiduals(const Trajectory& measured, const Trajectory& simulated, Channel channel);

struct TornadoPlotOptions {
  std::string title;
  std::string subtitle;
  std::vector<std::string> metrics;  // empty: every metric of the JSON, in its order
  int top = 10;                      // coefficients per metric
  int columns = 2;
  int width = 900;
};
// Tornado chart per metric from a SENS.json-like object {"elasticities": [{"coefficient",
// "metric", "value", "elasticity", "minus10", "plus10"}]}: the change of the metric in % when the
// coefficient is 10 % lower / higher, largest first, the elasticity written at each bar.
// @throws InputError when there is no "elasticities" array or a requested metric has no entry.
Figure TornadoPlot(const Json& sensitivity, const TornadoPlotOptions& options);

// One held-out horizon of a cross-validation (CV.json): per fold the endpoint MSE of the start model
// and of the fitted one over the fold's held-out windows, and the same pooled over every fold.
struct CrossValidationPanel {
  double horizon_s = 0;
  std::vector<std::string> folds;        // labels, e.g. "1: turn35"
  std::vector<double> start, fitted;     // [m^2] per fold (NaN: no window)
  double pooled_start = 0, pooled_fitted = 0;
};
struct CrossValidationPlotOptions {
  std::string title;
  std::string subtitle;
  int width = 900;
};
// Horizontal grouped bars per fold (start vs fitted held-out endpoint MSE at one horizon), the pooled
// values as dashed lines; a fold whose fitted bar is shorter improved on its start.
Figure CrossValidationPlot(const CrossValidationPanel& panel, const CrossValidationPlotOptions& options);

struct HistogramPanel {
  std::string metric;            // NumericMetrics() key, e.g. "tactical_diameter_m"
  std::vector<double> values;    // the samples (non-finite ignored)
  std::optional<double> nominal;
  std::optional<double> limit;   // e.g. the IMO limit
  std::string limit_label;
};
struct HistogramPlotOptions {
  std::string title;
  std::string subtitle;
  int columns = 2;
  int width = 900;
  int panel_height = 240;
};
// Monte-Carlo histograms: bars, the 95 % interval shaded, nominal and mean lines, the limit.
Figure HistogramPlot(const std::vector<HistogramPanel>& panels, const HistogramPlotOptions& options);

struct IntervalPlotOptions {
  std::string title;
  std::string subtitle;
  std::vector<std::string> metrics;  // empty: every metric with a non-zero nominal
  int width = 900;
};
// From a UQ.json-like object {"metrics": {name: {"nominal", "mean", "std", "q025", "q975"}}}: the
// 95 % interval and the mean of each metric relative to its nominal value, in %.
// @throws InputError when "metrics" is missing or a requested metric is not there.
Figure IntervalPlot(const Json& uncertainty, const IntervalPlotOptions& options);

struct BandPanel {
  std::string title;
  std::string y_label;
  std::vector<double> t;
  std::vector<double> lo, hi;              // e.g. 2.5 % and 97.5 % quantiles
  std::vector<double> nominal;             // optional
  std::vector<std::vector<double>> samples;  // optional thin sample lines (same t)
};
struct BandPlotOptions {
  std::string title;
  std::string subtitle;
  std::string band_label = "95 % band";
  std::string x_label = "time t [s]";
  int width = 900;
  int panel_height = 220;
};
// Monte-Carlo bands of time histories, one panel each, sharing the time axis.
Figure BandPlot(const std::vector<BandPanel>& panels, const BandPlotOptions& options);

struct TrackCloudOptions {
  std::string title;
  std::string subtitle;
  std::string sample_label = "Monte-Carlo samples";
  ShipOutline ship;     // one outline at the start of the nominal track, for scale
  int width = 860;
  int height = 720;
};
// Monte-Carlo tracks: every sample's x0/y0 track thin and translucent, the nominal track on top,
// equal axes.
Figure TrackCloudPlot(const Trajectory& nominal, const std::vector<Trajectory>& samples, const TrackCloudOptions& options);

// Quantities of a trajectory for plots, in plot units (deg, deg/s, m/s, m): "psi", "r", "u", "v",
// "x", "y", "delta", "delta_c", "delta_eff", "beta", "beta_rudder", "U". Empty when absent
// ("beta" falls back to atan2(-v, u), "U" to sqrt(u^2 + v^2)).
std::vector<double> PlotQuantity(const Trajectory& trajectory, const std::string& name);
// Quantile band of a quantity over sample runs at times t: lo/hi the q_lo/q_hi quantiles of the
// runs that cover each time (linear interpolation), NaN with fewer than 2.
void QuantileBand(const std::vector<Trajectory>& runs, const std::string& quantity, const std::vector<double>& t,
                  double q_lo, double q_hi, std::vector<double>* lo, std::vector<double>* hi);

// A readable name and unit of a characteristic: "tactical_diameter_m" -> "tactical diameter", "m";
// "t90_s" -> "T90", "s"; "overshoots_deg_1" -> "overshoot 1", "deg".
std::string MetricLabel(const std::string& metric, std::string* unit = nullptr);

}  // namespace shipfit::plot

#endif  // SHIPFIT_PLOTTING_PLOTS_H_
