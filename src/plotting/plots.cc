#include "shipfit/plotting/plots.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>

#include "shipfit/core/angles.h"
#include "shipfit/core/error.h"

namespace shipfit::plot {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

const char* Colour(const TrackSeries& s, int index) { return s.colour.empty() ? SeriesColour(index) : s.colour.c_str(); }

double Num(const Json* j, const std::string& key) {
  if (j == nullptr) return kNaN;
  const Json& v = (*j)[key];
  return v.type() == Json::Type::kNumber ? v.AsNumber() : kNaN;
}

// A metric of the characteristics (the metric table's name), NaN when absent or not reached.
double Metric(const ManoeuvreCharacteristics* c, const char* name) {
  if (c == nullptr) return kNaN;
  const std::optional<double> v = FindMetric(*c, name);
  return v ? *v : kNaN;
}

// A list metric of the characteristics (overshoots_deg), empty when absent.
std::vector<double> MetricList(const ManoeuvreCharacteristics* c, const char* name) {
  if (c == nullptr || c->empty()) return {};
  for (const MetricDefinition& row : MetricTable(c->kind())) {
    if (row.values != nullptr && std::string(row.name) == name) return row.values(*c).value_or(std::vector<double>());
  }
  return {};
}

// The turn side of a turning circle or zigzag: -1 port, else +1.
int Side(const ManoeuvreCharacteristics* c) {
  if (c == nullptr) return 1;
  if (c->turning) return c->turning->frame.side > 0 ? 1 : -1;
  if (c->zigzag) return c->zigzag->frame.side > 0 ? 1 : -1;
  return 1;
}

const ExtraColumn* Extra(const Trajectory& t, const std::string& name) {
  for (const ExtraColumn& e : t.extra) {
    if (e.name == name && e.values.size() == t.size()) return &e;
  }
  return nullptr;
}

// Linear interpolation, NaN outside the record.
double At(const std::vector<double>& t, const std::vector<double>& v, double time) {
  if (t.empty() || v.size() != t.size() || !(time >= t.front() - 1e-9) || !(time <= t.back() + 1e-9)) return kNaN;
  return InterpolateLinear(t, v, time);
}

std::string Fmt(const char* format, double v) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), format, v);
  std::string s = buf;
  if (!s.empty() && s[0] == '-') s = "\xE2\x88\x92" + s.substr(1);
  return s;
}

std::string DataValue(double v) {
  char buf[40];
  std::snprintf(buf, sizeof(buf), "%.12g", v);
  return buf;
}

double Quantile7(std::vector<double> sorted, double q) {
  if (sorted.empty()) return kNaN;
  std::sort(sorted.begin(), sorted.end());
  const double h = (static_cast<double>(sorted.size()) - 1) * q;
  const std::size_t lo = static_cast<std::size_t>(std::floor(h));
  const std::size_t hi = std::min(sorted.size() - 1, lo + 1);
  return sorted[lo] + (h - static_cast<double>(lo)) * (sorted[hi] - sorted[lo]);
}

// A round interval in seconds at or above `raw`.
double RoundInterval(double raw) {
  for (double v : {5.0, 10.0, 15.0, 20.0, 30.0, 40.0, 45.0, 60.0, 90.0, 120.0, 150.0, 180.0, 240.0, 300.0, 360.0,
                   480.0, 600.0, 900.0, 1200.0, 1800.0}) {
    if (v >= raw) return v;
  }
  return 3600.0;
}

std::string Ordinal(int k) {
  const char* suffix = "th";
  if (k % 100 < 11 || k % 100 > 13) {
    if (k % 10 == 1) suffix = "st";
    if (k % 10 == 2) suffix = "nd";
    if (k % 10 == 3) suffix = "rd";
  }
  return std::to_string(k) + suffix;
}

// Places a label at (east, north) pushed away from a centre point.
void LabelAway(Axes* ax, double px, double py, double cx, double cy, const std::string& text, const std::string& cls) {
  double dx = px - cx, dy = py - cy;
  const double n = std::hypot(dx, dy);
  if (n > 0) dx /= n, dy /= n;
  else dx = 1, dy = 0;
  const Anchor anchor = dx > 0.35 ? Anchor::kStart : (dx < -0.35 ? Anchor::kEnd : Anchor::kMiddle);
  ax->AddText(px, py, text, anchor, dx * 12, -dy * 12 + 4, 11.5, palette::kText, cls, 0, true);
}

LineStyle SeriesLine(const TrackSeries& s, int index, double sample_interval) {
  LineStyle st;
  st.colour = Colour(s, index);
  if (s.measured) {
    st.width = 1.3;
    st.dash = "5 3";
    st.marker = Marker::kCircle;
    st.marker_size = 4.5;
    st.marker_filled = false;
    st.marker_every = std::max(1, static_cast<int>(std::lround(30.0 / std::max(sample_interval, 1e-3))));
  } else {
    st.width = 2.2;
  }
  return st;
}

double SampleInterval(const Trajectory& t) {
  return t.size() >= 2 ? (t.t.back() - t.t.front()) / static_cast<double>(t.size() - 1) : 1.0;
}

std::string Caption(const std::vector<std::string>& parts) {
  std::string s;
  for (const std::string& p : parts) {
    if (p.empty()) continue;
    s += (s.empty() ? "" : " ") + p;
  }
  return s;
}

}  // namespace

// ---- quantities ---------------------------------------------------------------------------------

std::vector<double> PlotQuantity(const Trajectory& trajectory, const std::string& name) {
  auto channel = [&](Channel c, double scale) {
    std::vector<double> v = trajectory[c];
    for (double& x : v) x *= scale;
    return v;
  };
  auto extra = [&](const char* column) {
    const ExtraColumn* e = Extra(trajectory, column);
    return e != nullptr ? e->values : std::vector<double>();
  };
  if (name == "x") return channel(Channel::kX, 1.0);
  if (name == "y") return channel(Channel::kY, 1.0);
  if (name == "psi") return channel(Channel::kPsi, kRadToDeg);
  if (name == "r") return channel(Channel::kR, kRadToDeg);
  if (name == "u") return channel(Channel::kU, 1.0);
  if (name == "v") return channel(Channel::kV, 1.0);
  if (name == "delta") return channel(Channel::kDelta, kRadToDeg);
  if (name == "delta_c") return extra("delta_c_deg");
  if (name == "delta_eff") return extra("delta_eff_deg");
  if (name == "beta_rudder") return extra("beta_rudder_deg");
  if (name == "beta" || name == "U") {
    std::vector<double> v = extra(name == "beta" ? "beta_deg" : "U_mps");
    if (!v.empty() || !trajectory.Has(Channel::kU) || !trajectory.Has(Channel::kV)) return v;
    const auto& u = trajectory[Channel::kU];
    const auto& w = trajectory[Channel::kV];
    for (std::size_t i = 0; i < u.size(); ++i) {
      v.push_back(name == "beta" ? RadToDeg(std::atan2(-w[i], u[i])) : std::hypot(u[i], w[i]));
    }
    return v;
  }
  return {};
}

void QuantileBand(const std::vector<Trajectory>& runs, const std::string& quantity, const std::vector<double>& t,
                  double q_lo, double q_hi, std::vector<double>* lo, std::vector<double>* hi) {
  std::vector<std::vector<double>> values;
  for (const Trajectory& r : runs) values.push_back(PlotQuantity(r, quantity));
  lo->assign(t.size(), kNaN);
  hi->assign(t.size(), kNaN);
  std::vector<double> at;
  for (std::size_t i = 0; i < t.size(); ++i) {
    at.clear();
    for (std::size_t k = 0; k < runs.size(); ++k) {
      const double v = At(runs[k].t, values[k], t[i]);
      if (std::isfinite(v)) at.push_back(v);
    }
    if (at.size() < 2) continue;
    (*lo)[i] = Quantile7(at, q_lo);
    (*hi)[i] = Quantile7(at, q_hi);
  }
}

std::string MetricLabel(const std::string& metric, std::string* unit) {
  std::string base = metric;
  std::string index;
  const auto us = base.rfind('_');
  if (us != std::string::npos && us + 1 < base.size() &&
      base.find_first_not_of("0123456789", us + 1) == std::string::npos) {
    index = base.substr(us + 1);
    base = base.substr(0, us);
  }
  static const std::pair<const char*, const char*> kSuffixes[] = {{"_degps", "deg/s"}, {"_mps", "m/s"},
                                                                  {"_deg", "deg"},     {"_percent", "%"},
                                                                  {"_m", "m"},         {"_s", "s"},
                                                                  {"_L", "L"}};
  std::string u;
  for (const auto& [suffix, name] : kSuffixes) {
    const std::string s = suffix;
    if (base.size() > s.size() && base.compare(base.size() - s.size(), s.size(), s) == 0) {
      base = base.substr(0, base.size() - s.size());
      u = name;
      break;
    }
  }
  if (base == "t90") base = "T90";
  else if (base == "t180") base = "T180";
  else if (base == "overshoots") base = "overshoot";
  else if (base == "overshoot_times") base = "overshoot time";
  else if (base == "execute_times") base = "execute time";
  for (char& c : base) c = c == '_' ? ' ' : c;
  if (!index.empty()) base += " " + index;
  if (unit != nullptr) *unit = u;
  return base;
}

// ---- ship outline -----------------------------------------------------------------------------

void ShipOutlinePolygon(double length, double beam, double x_north, double y_east, double psi,
                        std::vector<double>* east, std::vector<double>* north) {
  // Half-breadth along the hull, xb/L from -0.5 (stern) to +0.5 (bow).
  auto half = [&](double s) {
    if (s >= 0.15) {
      const double f = (s - 0.15) / 0.35;
      return 0.5 * beam * (1.0 - f * f);
    }
    if (s <= -0.32) {
      const double f = (s + 0.5) / 0.18;  // 0 at the transom .. 1 at the start of the parallel body
      return 0.5 * beam * (0.62 + 0.38 * std::sin(0.5 * M_PI * f));
    }
    return 0.5 * beam;
  };
  std::vector<std::pair<double, double>> body;  // (xb, yb): starboard side stern to bow, port side back
  const int n = 24;
  for (int i = 0; i <= n; ++i) {
    const double s = -0.5 + static_cast<double>(i) / n;
    body.emplace_back(s * length, half(s));
  }
  for (int i = n - 1; i >= 0; --i) {
    const double s = -0.5 + static_cast<double>(i) / n;
    body.emplace_back(s * length, -half(s));
  }
  east->clear(), north->clear();
  const double c = std::cos(psi), sn = std::sin(psi);
  for (const auto& [xb, yb] : body) {
    north->push_back(x_north + c * xb - sn * yb);
    east->push_back(y_east + sn * xb + c * yb);
  }
}

// ---- trajectory ---------------------------------------------------------------------------------

namespace {

// Ship outlines to scale along the reference track (series[0]), at multiples of the interval from the execute.
void AddShipOutlines(const std::vector<TrackSeries>& series, const TrajectoryPlotOptions& o, double t_exec,
                     double length, double beam, Axes* ax, std::vector<std::string>* caption) {
  const Trajectory& ref = *series[0].data;
  double path = 0;
  for (std::size_t i = 1; i < ref.size(); ++i) {
    path += std::hypot(ref[Channel::kX][i] - ref[Channel::kX][i - 1], ref[Channel::kY][i] - ref[Channel::kY][i - 1]);
  }
  const double duration = ref.t.back() - ref.t.front();
  double interval = o.outline_interval_s;
  if (!(interval > 0)) interval = RoundInterval(path > 0 ? 2.5 * length / (path / duration) : duration / 10);
  const char* colour = Colour(series[0], 0);
  const std::string label = "ship outline every " + FormatNumber(interval, 3) + " s";
  bool first = true;
  const double k0 = std::ceil((ref.t.front() - t_exec) / interval - 1e-9);
  for (double k = k0; t_exec + k * interval <= ref.t.back() + 1e-9; k += 1) {
    const double t = t_exec + k * interval;
    std::vector<double> e, n;
    ShipOutlinePolygon(length, beam, At(ref.t, ref[Channel::kX], t), At(ref.t, ref[Channel::kY], t),
                       At(ref.t, ref[Channel::kPsi], t), &e, &n);
    FillStyle fs{colour, 0.14, colour, 1.0, 0.9};
    ax->AddPolygon(e, n, fs, first ? label : "", "ship-outline",
                   {{"data-time", DataValue(t)}, {"data-length", DataValue(length)}, {"data-beam", DataValue(beam)}});
    first = false;
  }
  caption->push_back("Ship outlines to scale every " + FormatNumber(interval, 3) + " s: L = " +
                     FormatNumber(length, 4) + " m, B = " + FormatNumber(beam, 3) + " m" +
                     (o.ship.beam > 0 ? "." : " (B = L/7 assumed: the ship has no particular B)."));
}

// The manoeuvre frame of the reference run (xi along the approach course from the execute position, eta to
// starboard), mapped to plot coordinates (east, north).
struct TurnFrame {
  const Trajectory& ref;
  double xe, ye;  // north and east at the execute
  double cp, sp;  // cos and sin of the approach course
  double E(double xi, double eta) const { return ye + sp * xi + cp * eta; }
  double N(double xi, double eta) const { return xe + cp * xi - sp * eta; }
  double XiOf(double t) const {
    return cp * (At(ref.t, ref[Channel::kX], t) - xe) + sp * (At(ref.t, ref[Channel::kY], t) - ye);
  }
};

// What the annotations of a turn are placed from: the characteristics, the turn side s, the plot scale and the
// end of the approach course line.
struct TurnMarks {
  double t_exec, length, advance, transfer, tactical, t90, t180;
  int s;
  double scale, xi_end;
};

// IMO limits: advance <= 4.5 L, tactical diameter <= 5 L.
void AddImoLimits(const TurnFrame& f, const TurnMarks& k, Axes* ax) {
  const int s = k.s;
  const double scale = k.scale;
  LineStyle lim{palette::kReddishPurple, 1.4, "8 4"};
  const double a_lim = 4.5 * k.length, d_lim = 5.0 * k.length;
  const double eta_hi = s * 1.15 * std::max(std::isfinite(k.tactical) ? k.tactical : d_lim, d_lim);
  ax->AddLine({f.E(a_lim, -s * 0.2 * scale), f.E(a_lim, eta_hi)}, {f.N(a_lim, -s * 0.2 * scale), f.N(a_lim, eta_hi)},
              lim, "IMO MSC.137(76) limits", "imo-limit",
              {{"data-limit", "advance"}, {"data-value", DataValue(a_lim)}});
  ax->AddText(f.E(a_lim, -s * 0.2 * scale), f.N(a_lim, -s * 0.2 * scale), "advance limit 4.5 L",
              s > 0 ? Anchor::kStart : Anchor::kEnd, 0, -5, 10.5, palette::kReddishPurple, "imo-limit-label");
  const double xi_hi = std::max(a_lim, k.xi_end);
  ax->AddLine({f.E(0, s * d_lim), f.E(xi_hi, s * d_lim)}, {f.N(0, s * d_lim), f.N(xi_hi, s * d_lim)}, lim, "",
              "imo-limit", {{"data-limit", "tactical_diameter"}, {"data-value", DataValue(d_lim)}});
  const double xi180 = std::isfinite(k.t180) ? f.XiOf(k.t_exec + k.t180) : kNaN;
  const double xi_label = (std::isfinite(xi180) ? std::max(xi180, 0.0) : 0.0) + 0.06 * scale;
  ax->AddText(f.E(xi_label, s * d_lim), f.N(xi_label, s * d_lim), "tactical diameter limit 5 L", Anchor::kStart,
              s > 0 ? -8 : 16, 0, 10.5, palette::kReddishPurple, "imo-limit-label", -90);
}

// Rudder execute, 90 and 180 deg points; their labels point away from (ce, cn).
void AddTurnEvents(const TurnFrame& f, const TurnMarks& k, double ce, double cn, Axes* ax) {
  const Trajectory& ref = f.ref;
  const int s = k.s;
  LineStyle ev{palette::kBlack, 0.0};
  ev.marker = Marker::kTriangle, ev.marker_size = 9;
  ax->AddLine({f.ye}, {f.xe}, ev, "rudder execute", "event execute", {{"data-time", DataValue(k.t_exec)}});
  ax->AddText(f.ye, f.xe, "execute", s > 0 ? Anchor::kEnd : Anchor::kStart, s > 0 ? -9 : 9, 14, 11.5, palette::kText,
              "event-label", 0, true);
  LineStyle pt{palette::kBlack, 0.0};
  pt.marker = Marker::kCircle, pt.marker_size = 7;
  for (const auto& [dt, name] : {std::make_pair(k.t90, "90"), std::make_pair(k.t180, "180")}) {
    if (!std::isfinite(dt)) continue;
    const double te = k.t_exec + dt;
    const double pe = At(ref.t, ref[Channel::kY], te), pn = At(ref.t, ref[Channel::kX], te);
    if (!std::isfinite(pe) || !std::isfinite(pn)) continue;
    ax->AddLine({pe}, {pn}, pt, std::string(name) == "90" ? "90\xC2\xB0 and 180\xC2\xB0 heading change" : "",
                "event heading-" + std::string(name), {{"data-time", DataValue(te)}});
    LabelAway(ax, pe, pn, ce, cn, std::string(name) + "\xC2\xB0", "event-label");
  }
}

// Dimension lines of the advance, transfer and tactical diameter, with extension lines.
void AddTurnDimensions(const TurnFrame& f, const TurnMarks& k, Axes* ax) {
  const int s = k.s;
  const double length = k.length, advance = k.advance, transfer = k.transfer, tactical = k.tactical;
  LineStyle ext{palette::kMuted, 0.8, "3 3"};
  const double off = 0.09 * k.scale;
  auto L_of = [&](double v) { return length > 0 ? " (" + FormatNumber(v / length, 3) + " L)" : std::string(); };
  if (std::isfinite(advance) && std::isfinite(transfer)) {
    ax->AddLine({f.E(0, 0), f.E(0, -s * off * 1.3)}, {f.N(0, 0), f.N(0, -s * off * 1.3)}, ext, "", "extension");
    ax->AddLine({f.E(advance, s * transfer), f.E(advance, -s * off * 1.3)},
                {f.N(advance, s * transfer), f.N(advance, -s * off * 1.3)}, ext, "", "extension");
    ax->AddDimension(f.E(0, -s * off), f.N(0, -s * off), f.E(advance, -s * off), f.N(advance, -s * off),
                     "advance " + FormatNumber(advance, 3) + " m" + L_of(advance), "advance", advance, palette::kText,
                     s < 0);
    ax->AddDimension(f.E(advance, 0), f.N(advance, 0), f.E(advance, s * transfer), f.N(advance, s * transfer),
                     "transfer " + FormatNumber(transfer, 3) + " m" + L_of(transfer), "transfer", transfer);
  }
  if (std::isfinite(tactical) && std::isfinite(k.t180)) {
    const double xi180 = f.XiOf(k.t_exec + k.t180);
    if (std::isfinite(xi180)) {
      ax->AddDimension(f.E(xi180, 0), f.N(xi180, 0), f.E(xi180, s * tactical), f.N(xi180, s * tactical),
                       "tactical diameter " + FormatNumber(tactical, 4) + " m" + L_of(tactical), "tactical_diameter",
                       tactical);
    }
  }
}

// Events and dimension lines of the reference run, from its characteristics c.
void AddTurnAnnotations(const Trajectory& ref, const ManoeuvreCharacteristics* c, const TrajectoryPlotOptions& o, double t_exec,
                        double length, Axes* ax) {
  TurnMarks k;
  k.t_exec = t_exec, k.length = length;
  k.advance = Metric(c, "advance_m"), k.transfer = Metric(c, "transfer_m"), k.tactical = Metric(c, "tactical_diameter_m");
  k.t90 = Metric(c, "t90_s"), k.t180 = Metric(c, "t180_s");
  k.s = Side(c);
  const double psi0 = std::isfinite(Metric(c, "psi0_deg"))
                          ? DegToRad(Metric(c, "psi0_deg"))
                          : (ref.Has(Channel::kPsi) ? At(ref.t, ref[Channel::kPsi], t_exec) : 0.0);
  const double xe = At(ref.t, ref[Channel::kX], t_exec), ye = At(ref.t, ref[Channel::kY], t_exec);
  const TurnFrame f{ref, xe, ye, std::cos(psi0), std::sin(psi0)};
  k.scale = std::max({std::isfinite(k.tactical) ? k.tactical : 0.0, std::isfinite(k.advance) ? k.advance : 0.0,
                      length > 0 ? 3 * length : 0.0, 100.0});
  // Centre for label placement: the middle of the track after the 90 deg point.
  double ce = 0, cn = 0;
  int count = 0;
  for (std::size_t i = 0; i < ref.size(); ++i) {
    if (std::isfinite(k.t90) && ref.t[i] < t_exec + k.t90) continue;
    ce += ref[Channel::kY][i], cn += ref[Channel::kX][i], ++count;
  }
  if (count > 0) ce /= count, cn /= count;
  else ce = f.E(0, k.s * k.scale / 2), cn = f.N(k.scale / 2, 0);

  LineStyle muted{palette::kMuted, 1.0, "6 4"};
  const double xi_start = std::min(0.0, f.XiOf(ref.t.front()));
  const double max_adv = std::isfinite(Metric(c, "max_advance_m")) ? Metric(c, "max_advance_m") : k.advance;
  k.xi_end = 1.08 * std::max({std::isfinite(max_adv) ? max_adv : 0.0, k.scale * 0.5});
  ax->AddLine({f.E(xi_start, 0), f.E(k.xi_end, 0)}, {f.N(xi_start, 0), f.N(k.xi_end, 0)}, muted, "approach course",
              "approach-course");
  if (o.imo_limits && length > 0 && c->has_imo()) AddImoLimits(f, k, ax);
  AddTurnEvents(f, k, ce, cn, ax);
  AddTurnDimensions(f, k, ax);
}

}  // namespace

Figure TrajectoryPlot(const std::vector<TrackSeries>& series, const TrajectoryPlotOptions& o) {
  Figure fig(o.width, o.height, o.title);
  fig.subtitle = o.subtitle;
  Axes& ax = fig.AddAxes();
  ax.equal_aspect = true;
  ax.x_label = "y\xE2\x82\x80, east [m]";
  ax.y_label = "x\xE2\x82\x80, north [m]";
  ax.css_class = "trajectory";
  ax.legend = LegendPosition::kAbove;
  if (series.empty() || series[0].data == nullptr) return fig;
  const Trajectory& ref = *series[0].data;
  const ManoeuvreCharacteristics* c = o.characteristics;
  const double t_exec = std::isfinite(Metric(c, "execute_time_s")) ? Metric(c, "execute_time_s") : ref.t.front();
  const double length = o.ship.length;
  const double beam = o.ship.beam > 0 ? o.ship.beam : length / kAssumedLengthBeamRatio;
  std::vector<std::string> caption = {"Equal scales (1 m east = 1 m north)."};

  if (length > 0 && ref.Has(Channel::kX) && ref.Has(Channel::kY) && ref.Has(Channel::kPsi) && ref.size() >= 2) {
    AddShipOutlines(series, o, t_exec, length, beam, &ax, &caption);
  }

  for (std::size_t i = 0; i < series.size(); ++i) {
    const Trajectory* d = series[i].data;
    if (d == nullptr || !d->Has(Channel::kX) || !d->Has(Channel::kY)) continue;
    ax.AddLine(d->data[static_cast<int>(Channel::kY)], d->data[static_cast<int>(Channel::kX)],
               SeriesLine(series[i], static_cast<int>(i), SampleInterval(*d)), series[i].label,
               series[i].measured ? "track measured" : "track");
  }

  if (c != nullptr && ref.Has(Channel::kX) && ref.Has(Channel::kY)) AddTurnAnnotations(ref, c, o, t_exec, length, &ax);
  fig.caption = Caption(caption);
  return fig;
}

// ---- time histories -----------------------------------------------------------------------------

Figure HistoryPlot(const std::vector<TrackSeries>& series, const HistoryPlotOptions& o) {
  struct PanelSpec {
    const char* title;
    const char* y_label;
    const char* quantity;
  };
  const PanelSpec specs[] = {{"heading", "\xCF\x88 [deg]", "psi"},
                             {"yaw rate", "r [deg/s]", "r"},
                             {"surge speed", "u [m/s]", "u"},
                             {"sway speed", "v [m/s]", "v"},
                             {"rudder angle", "\xCE\xB4 [deg]", "delta"},
                             {"drift angle", "\xCE\xB2 [deg]", "beta"}};
  std::vector<const PanelSpec*> present;
  for (const PanelSpec& p : specs) {
    bool any = false;
    for (const TrackSeries& s : series) any = any || (s.data != nullptr && !PlotQuantity(*s.data, p.quantity).empty());
    if (any) present.push_back(&p);
  }
  const int n = static_cast<int>(present.size());
  const int height = (o.title.empty() ? 10 : 36) + (o.subtitle.empty() ? 0 : 18) + n * o.panel_height + 40;
  Figure fig(o.width, height, o.title);
  fig.subtitle = o.subtitle;
  fig.share_x = true;
  std::vector<double> heights(static_cast<std::size_t>(n), 1.0);
  if (n > 0) heights.back() = 1.0 + 40.0 / o.panel_height;
  fig.SetRowHeights(heights);

  std::vector<double> executes;
  if (o.characteristics != nullptr) {
    const double te = Metric(o.characteristics, "execute_time_s");
    const std::vector<double> rel = MetricList(o.characteristics, "execute_times_s");
    if (!rel.empty()) {
      for (double r : rel) {
        if (std::isfinite(r)) executes.push_back((std::isfinite(te) ? te : 0.0) + r);
      }
    } else if (std::isfinite(te)) {
      executes.push_back(te);
    }
  }

  for (int p = 0; p < n; ++p) {
    const PanelSpec& spec = *present[static_cast<std::size_t>(p)];
    Axes& ax = fig.AddAxes(p, 0);
    ax.title = spec.title;
    ax.y_label = spec.y_label;
    ax.x_label = "time t [s]";
    ax.css_class = std::string("history history-") + spec.quantity;
    ax.legend = LegendPosition::kAbove;
    LineStyle exec{palette::kMuted, 1.0, "2 3"};
    for (std::size_t k = 0; k < executes.size(); ++k) {
      ax.AddVLine(executes[k], exec, p == 0 && k == 0 ? "rudder execute" : "", "execute");
    }
    for (std::size_t i = 0; i < series.size(); ++i) {
      const Trajectory* d = series[i].data;
      if (d == nullptr) continue;
      const char* colour = Colour(series[i], static_cast<int>(i));
      LineStyle st{colour, series[i].measured ? 1.2 : 1.9};
      if (series[i].measured) st.opacity = 0.85;
      const std::string q = spec.quantity;
      if (q == "delta" && i == 0) {
        const std::vector<double> dc = PlotQuantity(*d, "delta_c"), de = PlotQuantity(*d, "delta_eff");
        const std::vector<double> da = PlotQuantity(*d, "delta");
        if (!dc.empty()) ax.AddLine(d->t, dc, LineStyle{colour, 1.3, "7 4"}, "commanded \xCE\xB4" "c", "delta-commanded");
        if (!da.empty()) ax.AddLine(d->t, da, st, "actual \xCE\xB4", "delta-actual");
        if (!de.empty()) {
          double diff = 0;
          for (std::size_t k = 0; k < de.size() && k < da.size(); ++k) diff = std::max(diff, std::abs(de[k] - da[k]));
          ax.AddLine(d->t, de, LineStyle{palette::kOrange, 1.6, "2 2"},
                     diff < 1e-9 ? "effective \xCE\xB4" "e at the rudder (= \xCE\xB4: no drift correction)"
                                 : "effective \xCE\xB4" "e = \xCE\xB4 \xE2\x88\x92 \xCE\xB2R at the rudder",
                     "delta-effective");
        }
        continue;
      }
      if (q == "beta" && i == 0) {
        const std::vector<double> b = PlotQuantity(*d, "beta"), br = PlotQuantity(*d, "beta_rudder");
        if (!b.empty()) ax.AddLine(d->t, b, st, "drift angle \xCE\xB2 at midship", "beta");
        if (!br.empty()) {
          ax.AddLine(d->t, br, LineStyle{palette::kOrange, 1.6, "6 3"}, "drift angle \xCE\xB2R at the rudder",
                     "beta-rudder");
        }
        continue;
      }
      const std::vector<double> v = PlotQuantity(*d, q);
      if (v.empty()) continue;
      ax.AddLine(d->t, v, st, p == 0 ? series[i].label : "", series[i].measured ? "measured" : "simulated");
    }
  }
  return fig;
}

// ---- zigzag -------------------------------------------------------------------------------------

Figure ZigzagPlot(const std::vector<TrackSeries>& series, const ZigzagPlotOptions& o) {
  Figure fig(o.width, o.height, o.title);
  fig.subtitle = o.subtitle;
  Axes& ax = fig.AddAxes();
  ax.x_label = "time t [s]";
  ax.y_label = "heading change \xCF\x88 \xE2\x88\x92 \xCF\x88\xE2\x82\x80 and rudder \xCE\xB4 [deg]";
  ax.css_class = "zigzag";
  ax.y_padding = 0.14;
  ax.legend = LegendPosition::kAbove;
  if (series.empty() || series[0].data == nullptr) return fig;
  const ManoeuvreCharacteristics* c = o.characteristics;
  const Trajectory& ref = *series[0].data;
  const double t_exec = std::isfinite(Metric(c, "execute_time_s")) ? Metric(c, "execute_time_s") : ref.t.front();
  const double check = Metric(c, "check_heading_deg");
  const int side = Side(c);

  ax.AddHLine(0.0, LineStyle{palette::kAxis, 0.8}, "", "zero");

  std::vector<double> ref_change;
  for (std::size_t i = 0; i < series.size(); ++i) {
    const Trajectory* d = series[i].data;
    if (d == nullptr || !d->Has(Channel::kPsi)) continue;
    const char* colour = Colour(series[i], static_cast<int>(i));
    double psi0 = At(d->t, (*d)[Channel::kPsi], t_exec);
    if (i == 0 && std::isfinite(Metric(c, "psi0_deg"))) psi0 = DegToRad(Metric(c, "psi0_deg"));
    if (!std::isfinite(psi0)) psi0 = (*d)[Channel::kPsi].front();
    std::vector<double> change;
    for (double p : (*d)[Channel::kPsi]) change.push_back(RadToDeg(p - psi0));
    if (i == 0) ref_change = change;
    LineStyle hs = SeriesLine(series[i], static_cast<int>(i), SampleInterval(*d));
    if (!series[i].measured) hs.width = 2.0;
    ax.AddLine(d->t, change, hs, series[i].label, series[i].measured ? "heading measured" : "heading");
    if (d->Has(Channel::kDelta)) {
      LineStyle rs{colour, 1.3, "7 3"};
      if (series[i].measured) rs.opacity = 0.8, rs.dash = "2 2";
      ax.AddLine(d->t, PlotQuantity(*d, "delta"), rs, "", "rudder");
    }
  }
  ax.AddLegendEntry("heading change \xCF\x88 \xE2\x88\x92 \xCF\x88\xE2\x82\x80 (solid)", LineStyle{palette::kAxis, 2.0});
  ax.AddLegendEntry("rudder angle \xCE\xB4 (dashed)", LineStyle{palette::kAxis, 1.3, "7 3"});
  if (std::isfinite(check)) {
    LineStyle cl{palette::kMuted, 1.0, "6 4"};
    ax.AddHLine(check, cl, "check heading \xC2\xB1" + FormatNumber(check, 3) + "\xC2\xB0", "check-heading");
    ax.AddHLine(-check, cl, "", "check-heading");
  }

  // Executes and overshoots of the reference.
  const std::vector<double> executes = MetricList(c, "execute_times_s");
  LineStyle ev{palette::kBlack, 0.0};
  ev.marker = Marker::kTriangle, ev.marker_size = 8;
  std::vector<double> ex, ey;
  for (double r : executes) {
    if (!std::isfinite(r)) continue;
    ex.push_back(t_exec + r);
    ey.push_back(At(ref.t, ref_change, t_exec + r));
  }
  if (!ex.empty()) ax.AddLine(ex, ey, ev, "rudder execute", "event execute");
  const std::vector<double> os = MetricList(c, "overshoots_deg"), ot = MetricList(c, "overshoot_times_s");
  for (std::size_t k = 0; k < os.size() && k < ot.size(); ++k) {
    if (!std::isfinite(os[k]) || !std::isfinite(ot[k])) continue;
    const double t = t_exec + ot[k];
    double peak = At(ref.t, ref_change, t);
    // Peak k is on the side of the (k+1)-th rudder order's predecessor: +, -, +, ... times the side.
    const double sign = std::isfinite(peak) && peak != 0 ? (peak > 0 ? 1.0 : -1.0) : side * (k % 2 == 0 ? 1.0 : -1.0);
    if (!std::isfinite(peak)) peak = sign * (check + os[k]);
    const double base = sign * (std::isfinite(check) ? check : 0.0);
    ax.AddArrow(t, base, t, peak, palette::kBlack, 1.1, true, "overshoot",
                {{"data-index", std::to_string(k + 1)}, {"data-value", DataValue(os[k])}, {"data-time", DataValue(t)}});
    ax.AddText(t, peak, Ordinal(static_cast<int>(k + 1)) + " overshoot " + Fmt("%.1f", os[k]) + "\xC2\xB0",
               Anchor::kMiddle, 0, sign > 0 ? -9 : 17, 11.5, palette::kText, "overshoot-label", 0, true);
    ax.Include(t, peak + sign * 0.12 * std::max(1.0, std::abs(peak)));
  }
  if (std::isfinite(check)) {
    const double t_end = ref.t.back();
    ax.AddText(t_end, side * check, (side > 0 ? "+" : "\xE2\x88\x92") + FormatNumber(check, 3) + "\xC2\xB0",
               Anchor::kEnd, -4, side > 0 ? 13 : -4, 10.5, palette::kAxis, "check-label");
    ax.AddText(t_end, -side * check, (side > 0 ? "\xE2\x88\x92" : "+") + FormatNumber(check, 3) + "\xC2\xB0",
               Anchor::kEnd, -4, side > 0 ? -4 : 13, 10.5, palette::kAxis, "check-label");
  }
  fig.caption = "Heading change relative to the approach heading at the first execute; rudder positive to starboard.";
  return fig;
}

// ---- residuals ----------------------------------------------------------------------------------

std::vector<double> ChannelResiduals(const Trajectory& measured, const Trajectory& simulated, Channel channel) {
  if (!measured.Has(channel) || !simulated.Has(channel)) return {};
  const double to_file = 1.0 / ChannelTable()[static_cast<int>(channel)].to_si;
  std::vector<double> out;
  out.reserve(measured.size());
  for (std::size_t i = 0; i < measured.size(); ++i) {
    const double s = At(simulated.t, simulated[channel], measured.t[i]);
    double d = measured[channel][i] - s;
    if (channel == Channel::kPsi && std::isfinite(d)) d = NormalizeAngle(d);
    out.push_back(std::isfinite(d) ? d * to_file : kNaN);
  }
  return out;
}

Figure ResidualPlot(const std::vector<ResidualSeries>& series, const ResidualPlotOptions& o) {
  struct Spec {
    Channel channel;
    const char* title;
    const char* unit;
  };
  const Spec specs[] = {{Channel::kX, "x, north", "m"},        {Channel::kY, "y, east", "m"},
                        {Channel::kPsi, "\xCF\x88, heading", "deg"}, {Channel::kR, "r, yaw rate", "deg/s"},
                        {Channel::kU, "u, surge", "m/s"},      {Channel::kV, "v, sway", "m/s"}};
  std::vector<const Spec*> present;
  for (const Spec& s : specs) {
    bool any = false;
    for (const ResidualSeries& r : series) {
      any = any || (r.measured != nullptr && r.simulated != nullptr && r.measured->Has(s.channel) &&
                    r.simulated->Has(s.channel));
    }
    if (any) present.push_back(&s);
  }
  const int rows = (static_cast<int>(present.size()) + 1) / 2;
  const int height = (o.title.empty() ? 10 : 36) + (o.subtitle.empty() ? 0 : 18) + rows * o.panel_height + 30;
  Figure fig(o.width, height, o.title);
  fig.subtitle = o.subtitle;
  bool any_sigma = false;
  for (std::size_t p = 0; p < present.size(); ++p) {
    const Spec& spec = *present[p];
    Axes& ax = fig.AddAxes(static_cast<int>(p / 2), static_cast<int>(p % 2));
    ax.title = spec.title;
    ax.y_label = std::string("residual [") + spec.unit + "]";
    ax.x_label = "time t [s]";
    ax.css_class = std::string("residuals residuals-") + ChannelTable()[static_cast<int>(spec.channel)].column;
    ax.legend = LegendPosition::kAbove;
    ax.AddHLine(0.0, LineStyle{palette::kAxis, 0.8}, "", "zero");
    const double sigma = o.sigma[static_cast<int>(spec.channel)];
    for (std::size_t i = 0; i < series.size(); ++i) {
      const ResidualSeries& r = series[i];
      if (r.measured == nullptr || r.simulated == nullptr) continue;
      const std::vector<double> res = ChannelResiduals(*r.measured, *r.simulated, spec.channel);
      if (res.empty()) continue;
      double sum = 0;
      int count = 0;
      for (double v : res) {
        if (std::isfinite(v)) sum += v * v, ++count;
      }
      const double rms = count > 0 ? std::sqrt(sum / count) : kNaN;
      const std::string colour = r.colour.empty() ? SeriesColour(static_cast<int>(i)) : r.colour;
      ax.AddLine(r.measured->t, res, LineStyle{colour, 0.9, "", 0.8},
                 r.label + ": RMS " + FormatNumber(rms, 3) + " " + spec.unit, "residual",
                 {{"data-rms", DataValue(rms)}, {"data-channel", ChannelTable()[static_cast<int>(spec.channel)].column}});
    }
    if (sigma > 0) {
      any_sigma = true;
      LineStyle sl{palette::kBlack, 1.0, "5 3"};
      ax.AddHLine(sigma, sl, "", "sigma");
      ax.AddHLine(-sigma, sl, "", "sigma");
    }
  }
  if (any_sigma) fig.AddLegendEntry("\xC2\xB1\xCF\x83 of the measurement", LineStyle{palette::kBlack, 1.0, "5 3"});
  return fig;
}

// ---- tornado ------------------------------------------------------------------------------------

Figure TornadoPlot(const Json& sensitivity, const TornadoPlotOptions& o) {
  const Json& entries = sensitivity["elasticities"];
  if (entries.type() != Json::Type::kArray) {
    throw InputError("sensitivity data: no \"elasticities\" array (expected SENS.json of shipfit sensitivity)");
  }
  std::vector<std::string> metrics = o.metrics;
  if (metrics.empty()) {
    for (std::size_t i = 0; i < entries.size(); ++i) {
      const Json& m = entries[i]["metric"];
      if (m.type() == Json::Type::kString && std::find(metrics.begin(), metrics.end(), m.AsString()) == metrics.end()) {
        metrics.push_back(m.AsString());
      }
    }
  }
  struct Bar {
    std::string coefficient;
    double lo = kNaN, hi = kNaN, elasticity = kNaN;
  };
  std::vector<std::vector<Bar>> bars(metrics.size());
  std::vector<double> values(metrics.size(), kNaN);
  std::size_t max_bars = 1;
  for (std::size_t m = 0; m < metrics.size(); ++m) {
    bool found = false;
    for (std::size_t i = 0; i < entries.size(); ++i) {
      const Json& e = entries[i];
      if (e["metric"].type() != Json::Type::kString || e["metric"].AsString() != metrics[m]) continue;
      found = true;
      const double v = Num(&e, "value"), lo = Num(&e, "minus10"), hi = Num(&e, "plus10");
      values[m] = v;
      if (!std::isfinite(v) || v == 0 || !std::isfinite(lo) || !std::isfinite(hi)) continue;
      Bar b;
      b.coefficient = e["coefficient"].type() == Json::Type::kString ? e["coefficient"].AsString() : "?";
      b.lo = (lo - v) / std::abs(v) * 100.0;
      b.hi = (hi - v) / std::abs(v) * 100.0;
      b.elasticity = Num(&e, "elasticity");
      bars[m].push_back(b);
    }
    if (!found) throw InputError("sensitivity data: no entry for metric '" + metrics[m] + "'");
    std::stable_sort(bars[m].begin(), bars[m].end(), [](const Bar& a, const Bar& b) {
      return std::max(std::abs(a.lo), std::abs(a.hi)) > std::max(std::abs(b.lo), std::abs(b.hi));
    });
    if (o.top > 0 && bars[m].size() > static_cast<std::size_t>(o.top)) bars[m].resize(static_cast<std::size_t>(o.top));
    max_bars = std::max(max_bars, bars[m].size());
  }
  const int columns = std::max(1, std::min(o.columns, static_cast<int>(metrics.size())));
  const int rows = (static_cast<int>(metrics.size()) + columns - 1) / columns;
  const int panel_h = 92 + 24 * static_cast<int>(max_bars);
  const int height = (o.title.empty() ? 10 : 36) + (o.subtitle.empty() ? 0 : 18) + rows * panel_h + 30;
  Figure fig(o.width, height, o.title);
  fig.subtitle = o.subtitle;
  fig.AddLegendEntry("coefficient \xE2\x88\x92" "10 %", FillStyle{palette::kBlue, 0.85});
  fig.AddLegendEntry("coefficient +10 %", FillStyle{palette::kVermillion, 0.85});
  fig.caption = "Bars: change of the characteristic when one coefficient is 10 % lower (blue) or 10 % higher "
                "(vermillion), every other coefficient at its set value; E = elasticity (% change of the "
                "characteristic per % change of the coefficient).";
  for (std::size_t m = 0; m < metrics.size(); ++m) {
    Axes& ax = fig.AddAxes(static_cast<int>(m) / columns, static_cast<int>(m) % columns);
    std::string unit;
    const std::string label = MetricLabel(metrics[m], &unit);
    ax.title = label + (std::isfinite(values[m]) ? " = " + FormatNumber(values[m], 4) + (unit.empty() ? "" : " " + unit) : "");
    ax.x_label = "change of " + label + " [%]";
    ax.css_class = "tornado";
    ax.grid = true;
    ax.x_include_zero = true;
    ax.x_padding = 0.3;
    const double n = static_cast<double>(bars[m].size());
    ax.y_limits = std::make_pair(-0.7, std::max(0.7, n - 0.3));
    ax.legend = LegendPosition::kNone;
    double extent = 0;
    for (std::size_t i = 0; i < bars[m].size(); ++i) {
      const Bar& b = bars[m][i];
      const double y = n - 1 - static_cast<double>(i);
      ax.y_categories.emplace_back(y, b.coefficient);
      ax.AddRect(0, y - 0.34, b.lo, y + 0.34, FillStyle{palette::kBlue, 0.85}, "",
                 "tornado-bar", {{"data-coefficient", b.coefficient}, {"data-side", "minus"}, {"data-value", DataValue(b.lo)}});
      ax.AddRect(0, y - 0.34, b.hi, y + 0.34, FillStyle{palette::kVermillion, 0.85}, "", "tornado-bar",
                 {{"data-coefficient", b.coefficient}, {"data-side", "plus"}, {"data-value", DataValue(b.hi)}});
      const double right = std::max({b.lo, b.hi, 0.0});
      extent = std::max({extent, std::abs(b.lo), std::abs(b.hi)});
      if (std::isfinite(b.elasticity)) {
        ax.AddText(right, y, "E = " + Fmt("%+.2f", b.elasticity), Anchor::kStart, 6, 4, 10.5, palette::kText,
                   "elasticity-label");
      }
    }
    if (extent == 0) ax.x_limits = std::make_pair(-1.0, 1.0);
    ax.AddVLine(0.0, LineStyle{palette::kBlack, 1.0}, "", "zero");
  }
  return fig;
}

// ---- Monte Carlo --------------------------------------------------------------------------------

Figure CrossValidationPlot(const CrossValidationPanel& p, const CrossValidationPlotOptions& o) {
  const double n = static_cast<double>(p.folds.size());
  const int height = (o.title.empty() ? 10 : 36) + (o.subtitle.empty() ? 0 : 18) + 120 + 30 * static_cast<int>(n);
  Figure fig(o.width, height, o.title);
  fig.subtitle = o.subtitle;
  fig.AddLegendEntry("start model", FillStyle{palette::kBlue, 0.85});
  fig.AddLegendEntry("fitted model", FillStyle{palette::kBluishGreen, 0.85});
  fig.caption = "Bars: endpoint mean-square error of the held-out windows of each fold, predicted from each "
                "window's measured first state by the start model and by the model fitted without that fold; "
                "dashed lines: the same pooled over every fold.";
  Axes& ax = fig.AddAxes(0, 0);
  ax.title = "held-out windows of " + FormatNumber(p.horizon_s, 4) + " s";
  ax.x_label = "endpoint MSE [m\xC2\xB2]";
  ax.css_class = "crossval";
  ax.x_include_zero = true;
  ax.x_padding = 0.08;
  ax.y_limits = std::make_pair(-0.7, std::max(0.7, n - 0.3));
  ax.legend = LegendPosition::kNone;
  for (std::size_t i = 0; i < p.folds.size(); ++i) {
    const double y = n - 1 - static_cast<double>(i);
    ax.y_categories.emplace_back(y, p.folds[i]);
    const double start = i < p.start.size() ? p.start[i] : kNaN;
    const double fitted = i < p.fitted.size() ? p.fitted[i] : kNaN;
    if (std::isfinite(start)) {
      ax.AddRect(0, y + 0.02, start, y + 0.36, FillStyle{palette::kBlue, 0.85}, "", "crossval-bar",
                 {{"data-fold", p.folds[i]}, {"data-model", "start"}, {"data-value", DataValue(start)}});
    }
    if (std::isfinite(fitted)) {
      ax.AddRect(0, y - 0.36, fitted, y - 0.02, FillStyle{palette::kBluishGreen, 0.85}, "", "crossval-bar",
                 {{"data-fold", p.folds[i]}, {"data-model", "fitted"}, {"data-value", DataValue(fitted)}});
    }
  }
  if (std::isfinite(p.pooled_start)) ax.AddVLine(p.pooled_start, LineStyle{palette::kBlue, 1.4, "6 3"}, "", "pooled-start");
  if (std::isfinite(p.pooled_fitted)) {
    ax.AddVLine(p.pooled_fitted, LineStyle{palette::kBluishGreen, 1.4, "6 3"}, "", "pooled-fitted");
  }
  return fig;
}

Figure HistogramPlot(const std::vector<HistogramPanel>& panels, const HistogramPlotOptions& o) {
  const int columns = std::max(1, std::min(o.columns, static_cast<int>(panels.size())));
  const int rows = (static_cast<int>(panels.size()) + columns - 1) / columns;
  const int height = (o.title.empty() ? 10 : 36) + (o.subtitle.empty() ? 0 : 18) + rows * o.panel_height + 10;
  Figure fig(o.width, height, o.title);
  fig.subtitle = o.subtitle;
  bool any_limit = false;
  for (std::size_t p = 0; p < panels.size(); ++p) {
    const HistogramPanel& hp = panels[p];
    Axes& ax = fig.AddAxes(static_cast<int>(p) / columns, static_cast<int>(p) % columns);
    std::string unit;
    const std::string label = MetricLabel(hp.metric, &unit);
    ax.title = label;
    ax.x_label = label + (unit.empty() ? "" : " [" + unit + "]");
    ax.y_label = "samples";
    ax.css_class = "histogram";
    ax.legend = LegendPosition::kNone;
    ax.y_include_zero = true;
    ax.y_padding = 0.12;
    std::vector<double> v;
    for (double x : hp.values) {
      if (std::isfinite(x)) v.push_back(x);
    }
    if (v.size() < 2) continue;
    std::sort(v.begin(), v.end());
    const double q025 = Quantile7(v, 0.025), q975 = Quantile7(v, 0.975);
    const double iqr = Quantile7(v, 0.75) - Quantile7(v, 0.25);
    const double span = v.back() - v.front();
    int bins = 10;
    if (span > 0) {
      const double h = iqr > 0 ? 2 * iqr / std::cbrt(static_cast<double>(v.size())) : span / 10;
      bins = std::clamp(static_cast<int>(std::ceil(span / h)), 8, 40);
    }
    const double lo = v.front(), width = span > 0 ? span / bins : 1.0;
    std::vector<int> counts(static_cast<std::size_t>(bins), 0);
    for (double x : v) {
      int b = span > 0 ? static_cast<int>((x - lo) / width) : 0;
      counts[static_cast<std::size_t>(std::clamp(b, 0, bins - 1))]++;
    }
    const int max_count = *std::max_element(counts.begin(), counts.end());
    double sum = 0;
    for (double x : v) sum += x;
    const double mean = sum / static_cast<double>(v.size());
    ax.AddRect(q025, 0, q975, max_count * 1.06, FillStyle{palette::kOrange, 0.16}, "", "interval",
               {{"data-q025", DataValue(q025)}, {"data-q975", DataValue(q975)}});
    for (int b = 0; b < bins; ++b) {
      if (counts[static_cast<std::size_t>(b)] == 0) continue;
      ax.AddRect(lo + b * width, 0, lo + (b + 1) * width, counts[static_cast<std::size_t>(b)],
                 FillStyle{palette::kSkyBlue, 0.9, "#FFFFFF", 0.8}, "", "histogram-bar", {{"data-count", std::to_string(counts[static_cast<std::size_t>(b)])}});
    }
    if (hp.nominal && std::isfinite(*hp.nominal)) {
      ax.AddVLine(*hp.nominal, LineStyle{palette::kBlack, 1.8}, "", "nominal");
    }
    ax.AddVLine(mean, LineStyle{palette::kBlue, 1.6, "6 3"}, "", "mean");
    const bool limit_on_scale = hp.limit && std::isfinite(*hp.limit) &&
                                *hp.limit >= v.front() - 2 * std::max(span, 1e-12) &&
                                *hp.limit <= v.back() + 2 * std::max(span, 1e-12);
    if (hp.limit && std::isfinite(*hp.limit) && !limit_on_scale) {
      ax.title += " (" + (hp.limit_label.empty() ? std::string("limit") : hp.limit_label) + ": off scale)";
    }
    if (limit_on_scale) {
      any_limit = true;
      ax.AddVLine(*hp.limit, LineStyle{palette::kReddishPurple, 1.8, "8 4"}, "", "limit");
      ax.AddText(*hp.limit, max_count * 1.06, hp.limit_label.empty() ? "limit" : hp.limit_label, Anchor::kMiddle, 0, -4,
                 10, palette::kReddishPurple, "limit-label");
    }
  }
  fig.AddLegendEntry("samples", FillStyle{palette::kSkyBlue, 0.9, "#FFFFFF", 0.8});
  fig.AddLegendEntry("95 % interval", FillStyle{palette::kOrange, 0.16});
  fig.AddLegendEntry("nominal", LineStyle{palette::kBlack, 1.8});
  fig.AddLegendEntry("mean", LineStyle{palette::kBlue, 1.6, "6 3"});
  if (any_limit) fig.AddLegendEntry("limit", LineStyle{palette::kReddishPurple, 1.8, "8 4"});
  return fig;
}

Figure IntervalPlot(const Json& uncertainty, const IntervalPlotOptions& o) {
  const Json& metrics = uncertainty["metrics"];
  if (metrics.type() != Json::Type::kObject) {
    throw InputError("uncertainty data: no \"metrics\" object (expected UQ.json of shipfit uncertainty)");
  }
  std::vector<std::string> names = o.metrics;
  if (names.empty()) {
    for (const auto& [name, m] : metrics.members()) {
      const double nominal = Num(&m, "nominal");
      if (std::isfinite(nominal) && nominal != 0 && std::isfinite(Num(&m, "q025"))) names.push_back(name);
    }
  }
  for (const std::string& n : names) {
    if (!metrics.Has(n)) throw InputError("uncertainty data: no metric '" + n + "'");
  }
  const int height = (o.title.empty() ? 10 : 36) + (o.subtitle.empty() ? 0 : 18) + 100 + 26 * static_cast<int>(names.size());
  Figure fig(o.width, height, o.title);
  fig.subtitle = o.subtitle;
  Axes& ax = fig.AddAxes();
  ax.css_class = "intervals";
  ax.x_label = "relative to the nominal value [%]";
  ax.x_include_zero = true;
  ax.x_padding = 0.25;
  ax.legend = LegendPosition::kAbove;
  const double n = static_cast<double>(names.size());
  ax.y_limits = std::make_pair(-0.8, std::max(0.8, n - 0.2));
  ax.AddVLine(0.0, LineStyle{palette::kBlack, 1.0}, "", "zero");
  for (std::size_t i = 0; i < names.size(); ++i) {
    const Json& m = metrics[names[i]];
    const double nominal = Num(&m, "nominal"), mean = Num(&m, "mean"), lo = Num(&m, "q025"), hi = Num(&m, "q975");
    const double y = n - 1 - static_cast<double>(i);
    std::string unit;
    ax.y_categories.emplace_back(y, MetricLabel(names[i], &unit));
    if (!std::isfinite(nominal) || nominal == 0 || !std::isfinite(lo) || !std::isfinite(hi)) continue;
    const double rlo = (lo / nominal - 1) * 100, rhi = (hi / nominal - 1) * 100;
    LineStyle band{palette::kSkyBlue, 9.0};
    ax.AddLine({rlo, rhi}, {y, y}, band, "95 % interval", "interval", {{"data-metric", names[i]}});
    if (std::isfinite(mean)) {
      LineStyle mk{palette::kBlue, 0.0};
      mk.marker = Marker::kDiamond, mk.marker_size = 8;
      ax.AddLine({(mean / nominal - 1) * 100}, {y}, mk, "mean", "mean");
    }
    ax.AddText(std::max(rlo, rhi), y,
               FormatNumber(lo, 4) + " \xE2\x80\xA6 " + FormatNumber(hi, 4) + (unit.empty() ? "" : " " + unit),
               Anchor::kStart, 8, 4, 10.5, palette::kText, "interval-label");
  }
  fig.caption = "Bars: 2.5 % to 97.5 % quantiles of the Monte-Carlo samples, as a percentage change from the value "
                "with the nominal coefficients; diamonds: sample mean.";
  return fig;
}

Figure BandPlot(const std::vector<BandPanel>& panels, const BandPlotOptions& o) {
  const int n = static_cast<int>(panels.size());
  const int height = (o.title.empty() ? 10 : 36) + (o.subtitle.empty() ? 0 : 18) + n * o.panel_height + 40;
  Figure fig(o.width, height, o.title);
  fig.subtitle = o.subtitle;
  fig.share_x = true;
  std::vector<double> heights(static_cast<std::size_t>(n), 1.0);
  if (n > 0) heights.back() = 1.0 + 40.0 / o.panel_height;
  fig.SetRowHeights(heights);
  for (int p = 0; p < n; ++p) {
    const BandPanel& bp = panels[static_cast<std::size_t>(p)];
    Axes& ax = fig.AddAxes(p, 0);
    ax.title = bp.title;
    ax.y_label = bp.y_label;
    ax.x_label = o.x_label;
    ax.css_class = "band-panel";
    ax.legend = LegendPosition::kNone;
    ax.AddBand(bp.t, bp.lo, bp.hi, FillStyle{palette::kSkyBlue, 0.45, palette::kSkyBlue, 1.0}, "", "band");
    for (std::size_t k = 0; k < bp.samples.size(); ++k) {
      ax.AddLine(bp.t, bp.samples[k], LineStyle{palette::kBlue, 0.7, "", 0.25}, "", "sample");
    }
    if (!bp.nominal.empty()) ax.AddLine(bp.t, bp.nominal, LineStyle{palette::kBlack, 1.8}, "", "nominal");
  }
  fig.AddLegendEntry(o.band_label, FillStyle{palette::kSkyBlue, 0.45, palette::kSkyBlue, 1.0});
  fig.AddLegendEntry("samples", LineStyle{palette::kBlue, 0.9, "", 0.5});
  fig.AddLegendEntry("nominal", LineStyle{palette::kBlack, 1.8});
  return fig;
}

Figure TrackCloudPlot(const Trajectory& nominal, const std::vector<Trajectory>& samples, const TrackCloudOptions& o) {
  Figure fig(o.width, o.height, o.title);
  fig.subtitle = o.subtitle;
  Axes& ax = fig.AddAxes();
  ax.equal_aspect = true;
  ax.x_label = "y\xE2\x82\x80, east [m]";
  ax.y_label = "x\xE2\x82\x80, north [m]";
  ax.css_class = "track-cloud";
  ax.legend = LegendPosition::kAbove;
  bool first = true;
  for (const Trajectory& s : samples) {
    if (!s.Has(Channel::kX) || !s.Has(Channel::kY)) continue;
    ax.AddLine(s[Channel::kY], s[Channel::kX], LineStyle{palette::kSkyBlue, 0.9, "", 0.35},
               first ? o.sample_label + " (" + std::to_string(samples.size()) + ")" : "", "sample");
    first = false;
  }
  if (nominal.Has(Channel::kX) && nominal.Has(Channel::kY)) {
    if (o.ship.length > 0 && nominal.Has(Channel::kPsi)) {
      const double beam = o.ship.beam > 0 ? o.ship.beam : o.ship.length / kAssumedLengthBeamRatio;
      std::vector<double> e, n;
      ShipOutlinePolygon(o.ship.length, beam, nominal[Channel::kX].front(), nominal[Channel::kY].front(),
                         nominal[Channel::kPsi].front(), &e, &n);
      ax.AddPolygon(e, n, FillStyle{palette::kBlack, 0.12, palette::kBlack, 1.0}, "ship to scale", "ship-outline");
    }
    ax.AddLine(nominal[Channel::kY], nominal[Channel::kX], LineStyle{palette::kBlack, 2.0}, "nominal coefficients",
               "nominal");
  }
  fig.caption = "Equal scales (1 m east = 1 m north).";
  return fig;
}

}  // namespace shipfit::plot
