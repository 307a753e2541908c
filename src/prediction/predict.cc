#include "shipfit/prediction/predict.h"

#include "shipfit/trials/measured_line.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "shipfit/analysis/manoeuvre_characteristics.h"
#include "shipfit/core/angles.h"
#include "shipfit/core/error.h"
#include "shipfit/core/options.h"
#include "shipfit/core/text.h"
#include "shipfit/manoeuvres/simulate.h"
#include "shipfit/prediction/trial_manoeuvre.h"

namespace shipfit {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

bool Valid(const Trajectory& trial, std::size_t i) { return trial.Weight(i) > 0.0; }

bool FiniteAt(const Trajectory& trial, Channel c, std::size_t i) {
  return trial.Has(c) && std::isfinite(trial[c][i]);
}

// A sample a window may start or end at: weight > 0 and finite position and heading.
bool ValidSample(const Trajectory& trial, std::size_t i) {
  return Valid(trial, i) && FiniteAt(trial, Channel::kX, i) && FiniteAt(trial, Channel::kY, i) &&
         FiniteAt(trial, Channel::kPsi, i);
}

double Median(std::vector<double> v) {
  if (v.empty()) return kNaN;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// Straight-line least-squares fit of (t - t0, y): value at t0 and slope.

// The recorded rudder as degrees: the command column when present, else the actual angle.
struct RudderRecord {
  std::string source;
  std::vector<double> t, deg;
};

RudderRecord RecordedRudder(const Trajectory& trial) {
  RudderRecord r;
  const std::vector<double>* dc = trial.FindExtra("delta_c_deg");
  bool dc_usable = false;
  if (dc != nullptr) {
    int finite = 0;
    for (double v : *dc) finite += std::isfinite(v) ? 1 : 0;
    dc_usable = finite >= 2;
  }
  if (dc_usable) {
    r.source = "delta_c_deg";
    for (std::size_t i = 0; i < trial.size(); ++i) {
      if (std::isfinite((*dc)[i])) {
        r.t.push_back(trial.t[i]);
        r.deg.push_back((*dc)[i]);
      }
    }
  } else if (trial.Has(Channel::kDelta)) {
    r.source = "delta_deg";
    for (std::size_t i = 0; i < trial.size(); ++i) {
      if (FiniteAt(trial, Channel::kDelta, i)) {
        r.t.push_back(trial.t[i]);
        r.deg.push_back(RadToDeg(trial[Channel::kDelta][i]));
      }
    }
  }
  return r;
}

double At(const RudderRecord& r, double t) { return InterpolateLinear(r.t, r.deg, t); }

std::string FormatAngle(double deg) { return FormatDouble(std::round(deg * 2.0) / 2.0); }

// The psi of the record at t (linear, finite samples).
double HeadingAt(const Trajectory& trial, double t) {
  std::vector<double> tt, pp;
  for (std::size_t i = 0; i < trial.size(); ++i) {
    if (FiniteAt(trial, Channel::kPsi, i)) {
      tt.push_back(trial.t[i]);
      pp.push_back(trial[Channel::kPsi][i]);
    }
  }
  return tt.empty() ? kNaN : InterpolateLinear(tt, pp, t);
}

// Characteristics of a record measured from `t_exec` (the record is shifted so that the execute is
// t = 0, the characteristics' own convention), or null with a note.
ManoeuvreCharacteristics CharacteristicsFrom(const Trajectory& record, const ManoeuvreSpec& spec, double t_exec,
                                             double length, double speed, const std::string& what,
                                             std::vector<std::string>* notes) {
  Trajectory shifted = record;
  for (double& t : shifted.t) t -= t_exec;
  shifted.execute_time = 0.0;
  for (std::string& c : shifted.comments) {
    if (c.rfind("execute_times_s:", 0) == 0) {
      std::string out = "execute_times_s:";
      for (const std::string& item : Split(Trim(c.substr(16)), ' ')) {
        double v = 0.0;
        if (ParseDouble(item, &v)) out += " " + FormatDouble(v - t_exec);
      }
      c = out;
    }
  }
  try {
    std::string text;
    return ComputeCharacteristics(shifted, spec, length, speed, &text);
  } catch (const InputError& e) {
    notes->push_back(what + " characteristics not available: " + e.what());
    return ManoeuvreCharacteristics();
  }
}

// 100 (predicted - measured) / |measured| for every metric (and list of metrics) both reach.
std::optional<std::vector<CharacteristicError>> ErrorsPercent(const ManoeuvreCharacteristics& measured,
                                                              const ManoeuvreCharacteristics& predicted) {
  if (measured.empty() || predicted.empty() || measured.kind() != predicted.kind()) return std::nullopt;
  auto error = [](double mv, double pv) -> std::optional<double> {
    if (!std::isfinite(mv) || !std::isfinite(pv) || mv == 0.0) return std::nullopt;
    return 100.0 * (pv - mv) / std::abs(mv);
  };
  // Settings of the characteristics rather than results: the same on both sides by construction.
  static const char* const kSettings[] = {"rudder_deg", "check_heading_deg", "length_m", "approach_speed_mps",
                                          "execute_time_s", "psi0_deg", "approach_window_s"};
  std::vector<CharacteristicError> out;
  for (const MetricDefinition& row : MetricTable(measured.kind())) {
    if (std::find_if(std::begin(kSettings), std::end(kSettings), [&](const char* k) {
          return std::string(k) == row.name;
        }) != std::end(kSettings)) {
      continue;
    }
    CharacteristicError e;
    e.metric = row.name;
    if (row.value != nullptr) {
      const std::optional<double> m = row.value(measured), p = row.value(predicted);
      if (!m || !p) continue;
      e.percent.push_back(error(*m, *p));
    } else {
      const std::optional<std::vector<double>> m = row.values(measured), p = row.values(predicted);
      if (!m || !p || m->empty()) continue;
      e.list = true;
      for (std::size_t i = 0; i < std::min(m->size(), p->size()); ++i) e.percent.push_back(error((*m)[i], (*p)[i]));
    }
    out.push_back(std::move(e));
  }
  return out;
}

// The samples of a run (u, v, r, x, y, psi, delta and extra columns) at time t: cubic Hermite for
// x, y (velocities from u, v, psi) and psi (from r), linear for the rest.
void SampleRun(const Trajectory& run, double t, ModelState<double>* x, std::vector<double>* extras) {
  const auto& rt = run.t;
  std::size_t k = static_cast<std::size_t>(std::upper_bound(rt.begin(), rt.end(), t) - rt.begin());
  k = k == 0 ? 0 : k - 1;
  if (k + 1 >= rt.size()) k = rt.size() - 2;
  const double h = rt[k + 1] - rt[k];
  const double s = std::clamp((t - rt[k]) / h, 0.0, 1.0);
  auto lin = [&](const std::vector<double>& v) { return v[k] + s * (v[k + 1] - v[k]); };
  const auto& u = run[Channel::kU];
  const auto& v = run[Channel::kV];
  const auto& r = run[Channel::kR];
  const auto& psi = run[Channel::kPsi];
  auto xdot = [&](std::size_t i) { return u[i] * std::cos(psi[i]) - v[i] * std::sin(psi[i]); };
  auto ydot = [&](std::size_t i) { return u[i] * std::sin(psi[i]) + v[i] * std::cos(psi[i]); };
  const double h00 = (2 * s - 3) * s * s + 1, h10 = ((s - 2) * s + 1) * s, h01 = (3 - 2 * s) * s * s,
               h11 = (s - 1) * s * s;
  auto hermite = [&](const std::vector<double>& p, double m0, double m1) {
    return h00 * p[k] + h10 * h * m0 + h01 * p[k + 1] + h11 * h * m1;
  };
  (*x)[kU] = lin(u);
  (*x)[kV] = lin(v);
  (*x)[kR] = lin(r);
  (*x)[kDelta] = lin(run[Channel::kDelta]);
  (*x)[kX0] = hermite(run[Channel::kX], xdot(k), xdot(k + 1));
  (*x)[kY0] = hermite(run[Channel::kY], ydot(k), ydot(k + 1));
  (*x)[kPsi] = hermite(psi, r[k], r[k + 1]);
  extras->clear();
  for (const auto& e : run.extra) extras->push_back(lin(e.values));
}

ModelState<double> LastState(const Trajectory& run) {
  ModelState<double> x;
  const std::size_t n = run.size() - 1;
  x[kU] = run[Channel::kU][n];
  x[kV] = run[Channel::kV][n];
  x[kR] = run[Channel::kR][n];
  x[kX0] = run[Channel::kX][n];
  x[kY0] = run[Channel::kY][n];
  x[kPsi] = run[Channel::kPsi][n];
  x[kDelta] = run[Channel::kDelta][n];
  return x;
}

// Appends run b (from its second sample: its first is a's last) to a.
void Append(const Trajectory& b, Trajectory* a) {
  if (a->t.empty()) {
    *a = b;
    return;
  }
  for (std::size_t i = 1; i < b.size(); ++i) {
    a->t.push_back(b.t[i]);
    for (int c = 0; c < kNumChannels; ++c) a->data[c].push_back(b.data[c][i]);
    for (std::size_t e = 0; e < a->extra.size() && e < b.extra.size(); ++e) {
      a->extra[e].values.push_back(b.extra[e].values[i]);
    }
  }
}

std::string StripDivergencePrefix(const std::string& message) {
  const std::string key = " s: ";
  if (message.rfind("simulation diverged at t = ", 0) == 0) {
    const auto pos = message.find(key);
    if (pos != std::string::npos) return message.substr(pos + key.size());
  }
  return message;
}

double SampleInterval(const Trajectory& trial) {
  std::vector<double> dt;
  for (std::size_t i = 1; i < trial.size(); ++i) dt.push_back(trial.t[i] - trial.t[i - 1]);
  return std::max(1e-3, Median(dt));
}

// The envelope of a record (samples with weight > 0 and finite values).
SimulationEnvelope RecordEnvelope(const Trajectory& trial, const ModelState<double>& x0, double length,
                                  const PredictionOptions& o) {
  double u_max = 0.0, r_max = 0.0, dpsi_max = 0.0;
  const bool uv = trial.Has(Channel::kU);
  const bool has_r = trial.Has(Channel::kR);
  for (std::size_t i = 0; i < trial.size(); ++i) {
    if (!Valid(trial, i)) continue;
    if (uv && FiniteAt(trial, Channel::kU, i)) {
      const double v = FiniteAt(trial, Channel::kV, i) ? trial[Channel::kV][i] : 0.0;
      u_max = std::max(u_max, std::hypot(trial[Channel::kU][i], v));
    }
    if (has_r && FiniteAt(trial, Channel::kR, i)) r_max = std::max(r_max, std::abs(trial[Channel::kR][i]));
    if (FiniteAt(trial, Channel::kPsi, i)) dpsi_max = std::max(dpsi_max, std::abs(trial[Channel::kPsi][i] - x0[kPsi]));
  }
  if (!uv || !has_r) {
    // Differences over at least 1 s between valid samples.
    std::size_t j = 0;
    for (std::size_t i = 0; i < trial.size(); ++i) {
      if (!Valid(trial, i) || !FiniteAt(trial, Channel::kX, i) || !FiniteAt(trial, Channel::kY, i) ||
          !FiniteAt(trial, Channel::kPsi, i)) {
        continue;
      }
      j = std::max(j, i + 1);
      while (j < trial.size() && (trial.t[j] - trial.t[i] < 1.0 || !Valid(trial, j) ||
                                  !FiniteAt(trial, Channel::kX, j) || !FiniteAt(trial, Channel::kY, j) ||
                                  !FiniteAt(trial, Channel::kPsi, j))) {
        ++j;
      }
      if (j >= trial.size()) break;
      const double dt = trial.t[j] - trial.t[i];
      if (!uv) {
        u_max = std::max(u_max, std::hypot(trial[Channel::kX][j] - trial[Channel::kX][i],
                                           trial[Channel::kY][j] - trial[Channel::kY][i]) / dt);
      }
      if (!has_r) r_max = std::max(r_max, std::abs(trial[Channel::kPsi][j] - trial[Channel::kPsi][i]) / dt);
    }
  }
  u_max = std::max(u_max, std::hypot(x0[kU], x0[kV]));
  SimulationEnvelope e;
  e.max_speed = o.speed_factor * u_max;
  e.max_yaw_rate = o.yaw_rate_factor * std::max(r_max, 0.1 * u_max / length);
  e.max_heading_change = dpsi_max + DegToRad(o.spin_margin_deg);
  e.basis = "envelope of the record";
  return e;
}

}  // namespace

Json ToJson(const std::vector<CharacteristicError>& errors) {
  Json out = Json::Object();
  auto number = [](const std::optional<double>& v) { return v ? Json(*v) : Json(); };
  for (const CharacteristicError& e : errors) {
    if (!e.list) {
      out.Set(e.metric, number(e.percent.front()));
      continue;
    }
    Json list = Json::Array();
    for (const std::optional<double>& v : e.percent) list.Push(number(v));
    out.Set(e.metric, list);
  }
  return out;
}

bool PredictionOptions::IsValid(std::string* why) const {
  if (!CheckRange("initial_window", initial_window, 0.0, 600.0, why, "s")) return false;
  if (!integrator.IsValid(why)) return false;
  if (!CheckRange("reference_speed", reference_speed, 0.0, 100.0, why, "m/s (0 = the model's)")) return false;
  if (!(speed_factor > 1) || !(yaw_rate_factor > 1) || !(spin_margin_deg > 0)) {
    *why = "speed_factor and yaw_rate_factor must exceed 1 and spin_margin_deg 0";
    return false;
  }
  for (double h : horizons) {
    if (!CheckRange("horizons", h, 0.0, 1e5, why, "s", /*open_low=*/true)) return false;
  }
  return true;
}

Json ToJson(const WindowPrediction& w) {
  auto num = [](double v) { return std::isfinite(v) ? Json(v) : Json(); };
  return Json::Object()
      .Set("trial", w.file)
      .Set("start_s", w.start)
      .Set("horizon_s", w.horizon)
      .Set("end_s", w.end)
      .Set("endpoint_error_m", num(w.endpoint_error_m))
      .Set("position_rms_m", num(w.position_rms_m))
      .Set("diverged", w.diverged);
}

Json ToJson(const HorizonSummary& h) {
  auto num = [](double v) { return std::isfinite(v) ? Json(v) : Json(); };
  return Json::Object()
      .Set("horizon_s", h.horizon)
      .Set("windows", h.windows)
      .Set("diverged", h.diverged)
      .Set("endpoint_mse_m2", num(h.endpoint_mse_m2))
      .Set("endpoint_rms_m", num(h.endpoint_rms_m))
      .Set("median_position_rms_m", num(h.median_position_rms_m));
}

ModelState<double> MeasuredState(const Trajectory& trial, double t0, double window, const std::string& file) {
  if (!trial.Has(Channel::kX) || !trial.Has(Channel::kY) || !trial.Has(Channel::kPsi)) {
    throw InputError(file + ": a trial to predict needs x_m, y_m and psi_deg");
  }
  ModelState<double> x = ModelState<double>::Zero();
  double slope_x = 0, slope_y = 0, slope_psi = 0, value = 0, slope = 0;
  if (!MeasuredLine(trial, Channel::kX, t0, window, &x[kX0], &slope_x) ||
      !MeasuredLine(trial, Channel::kY, t0, window, &x[kY0], &slope_y)) {
    throw InputError(file + ": no valid position at the start");
  }
  if (!MeasuredLine(trial, Channel::kPsi, t0, window, &x[kPsi], &slope_psi)) {
    throw InputError(file + ": no valid heading at the start");
  }
  double u = 0.0;
  if (MeasuredLine(trial, Channel::kU, t0, window, &u, &slope) &&
      MeasuredLine(trial, Channel::kV, t0, window, &value, &slope)) {
    x[kU] = u;
    x[kV] = value;
  } else {
    const double c = std::cos(x[kPsi]), s = std::sin(x[kPsi]);
    x[kU] = slope_x * c + slope_y * s;
    x[kV] = -slope_x * s + slope_y * c;
  }
  x[kR] = slope_psi;
  if (MeasuredLine(trial, Channel::kR, t0, window, &value, &slope)) x[kR] = value;
  // The rudder: the first actual-angle sample at or after t0, else the command.
  bool rudder = false;
  for (std::size_t i = 0; i < trial.size() && !rudder; ++i) {
    if (trial.t[i] >= t0 - 1e-9 && FiniteAt(trial, Channel::kDelta, i)) {
      x[kDelta] = trial[Channel::kDelta][i];
      rudder = true;
    }
  }
  if (!rudder) {
    const RudderRecord rec = RecordedRudder(trial);
    if (rec.t.empty()) throw InputError(file + ": no rudder channel (delta_deg or delta_c_deg) to replay");
    x[kDelta] = DegToRad(At(rec, t0));
  }
  return x;
}

std::optional<ManoeuvreSpec> RecogniseManoeuvre(const Trajectory& trial, double* execute_time) {
  const RudderRecord rec = RecordedRudder(trial);
  if (rec.t.size() < 3) return std::nullopt;
  std::vector<double> mag;
  for (double d : rec.deg) mag.push_back(std::abs(d));
  std::sort(mag.begin(), mag.end());
  const double a = mag[static_cast<std::size_t>(0.95 * static_cast<double>(mag.size() - 1))];
  if (a < 3.0) return std::nullopt;
  struct Plateau {
    int sign;
    std::size_t first, last;
  };
  std::vector<Plateau> plateaus;
  for (std::size_t i = 0; i < rec.deg.size(); ++i) {
    const int s = rec.deg[i] >= 0.8 * a ? 1 : rec.deg[i] <= -0.8 * a ? -1 : 0;
    if (s == 0) continue;
    if (!plateaus.empty() && plateaus.back().sign == s) {
      plateaus.back().last = i;
    } else {
      plateaus.push_back({s, i, i});
    }
  }
  if (plateaus.empty()) return std::nullopt;
  const int side = plateaus.front().sign;
  // The execute: where the rudder first passes half the angle towards the first plateau.
  double t_exec = rec.t.front();
  for (std::size_t i = 1; i < rec.deg.size(); ++i) {
    if (side * rec.deg[i] >= 0.5 * a) {
      const double d0 = side * rec.deg[i - 1], d1 = side * rec.deg[i];
      const double w = d1 > d0 ? std::clamp((0.5 * a - d0) / (d1 - d0), 0.0, 1.0) : 1.0;
      t_exec = side * rec.deg[i - 1] >= 0.5 * a ? rec.t[i - 1] : rec.t[i - 1] + w * (rec.t[i] - rec.t[i - 1]);
      break;
    }
  }
  std::vector<double> levels;
  for (const Plateau& p : plateaus) {
    for (std::size_t i = p.first; i <= p.last; ++i) {
      if (p.sign * rec.deg[i] >= 0.8 * a) levels.push_back(std::abs(rec.deg[i]));
    }
  }
  const double level = Median(levels);
  std::string text;
  if (plateaus.size() >= 3) {
    const double psi0 = HeadingAt(trial, t_exec);
    std::vector<double> checks;
    for (std::size_t k = 0; k + 1 < plateaus.size(); ++k) {
      // The switch: the last sample of plateau k still within 5 % of the angle of its end value.
      std::size_t i = plateaus[k].last;
      while (i + 1 < rec.deg.size() && std::abs(rec.deg[i + 1] - rec.deg[plateaus[k].last]) < 0.05 * a) ++i;
      const double dpsi = RadToDeg(HeadingAt(trial, rec.t[i]) - psi0);
      if (std::isfinite(dpsi)) {
        // A zigzag switches when the heading has turned the way the rudder pushed it.
        if (dpsi * plateaus[k].sign <= 0) return std::nullopt;
        checks.push_back(std::abs(dpsi));
      }
    }
    const double check = Median(checks);
    if (!(check >= 0.5)) return std::nullopt;
    // ... and at the same heading change every time (random steering, berthing: not a zigzag).
    for (double c : checks) {
      if (std::abs(c - check) > std::max(2.0, 0.3 * check)) return std::nullopt;
    }
    // Check headings are whole degrees in practice, and the standard zigzags (10/10, 20/20) check
    // at the rudder angle: an estimate within 1.5 deg of it is taken as it (the heading at a
    // switch is read from noisy samples a little late).
    const double angle = std::round(level * 2.0) / 2.0;
    const double c = std::abs(check - angle) <= 1.5 ? angle : std::max(1.0, std::round(check));
    text = "zigzag:" + FormatAngle(side * level) + "/" + FormatDouble(c);
  } else if (plateaus.size() == 1) {
    std::size_t after = 0, held = 0;
    for (std::size_t i = 0; i < rec.t.size(); ++i) {
      if (rec.t[i] < t_exec) continue;
      ++after;
      if (side * rec.deg[i] >= 0.8 * a) ++held;
    }
    if (level < 5.0 || after == 0 || static_cast<double>(held) < 0.9 * static_cast<double>(after)) return std::nullopt;
    text = "turn:" + FormatAngle(side * level);
  } else {
    return std::nullopt;
  }
  *execute_time = t_exec;
  return ManoeuvreSpec::Parse(text);
}

Json ToJson(const TrialPrediction& t) {
  Json j = Json::Object();
  j.Set("file", t.file);
  j.Set("position_rms_m", t.position_rms_m);
  j.Set("position_rms_L", t.position_rms_L);
  j.Set("heading_rms_deg", t.heading_rms_deg);
  j.Set("diverged", t.diverged);
  j.Set("divergence_time_s", t.diverged ? Json(t.divergence_time) : Json());
  j.Set("divergence_reason", t.diverged ? Json(t.divergence_reason) : Json());
  j.Set("characteristics_measured", ToJson(t.characteristics_measured));
  j.Set("characteristics_predicted", ToJson(t.characteristics_predicted));
  j.Set("errors_percent", t.errors_percent ? ToJson(*t.errors_percent) : Json());
  j.Set("position_rms_before_divergence_m", t.diverged ? Json(t.position_rms_before_divergence_m) : Json());
  j.Set("samples_compared", t.samples_compared);
  j.Set("manoeuvre", t.manoeuvre.empty() ? Json() : Json(t.manoeuvre));
  j.Set("manoeuvre_source", t.manoeuvre_source);
  j.Set("mode", t.mode);
  j.Set("rudder_source", t.rudder_source);
  j.Set("start_time_s", t.start_time);
  j.Set("execute_time_s", t.execute_time);
  Json x0 = Json::Object();
  x0.Set("u_mps", t.initial_state[kU]).Set("v_mps", t.initial_state[kV]).Set("r_degps", RadToDeg(t.initial_state[kR]));
  x0.Set("x_m", t.initial_state[kX0]).Set("y_m", t.initial_state[kY0]).Set("psi_deg", RadToDeg(t.initial_state[kPsi]));
  x0.Set("delta_deg", RadToDeg(t.initial_state[kDelta]));
  j.Set("initial_state", x0);
  Json n = Json::Array();
  for (const std::string& s : t.notes) n.Push(s);
  j.Set("notes", n);
  return j;
}

Json ToJson(const PredictionSummary& p) {
  Json list = Json::Array();
  for (const TrialPrediction& t : p.trials) list.Push(ToJson(t));
  Json s = Json::Object();
  s.Set("median_position_rms_m", p.median_position_rms_m);
  s.Set("median_position_rms_L", p.median_position_rms_L);
  s.Set("median_heading_rms_deg", p.median_heading_rms_deg);
  s.Set("diverged", p.diverged);
  s.Set("trials", static_cast<int>(p.trials.size()));
  s.Set("medians_over", "trials that did not diverge");
  Json j = Json::Object();
  j.Set("trials", list);
  j.Set("summary", s);
  if (!p.horizons.empty()) {
    Json w = Json::Array(), h = Json::Array();
    for (const WindowPrediction& x : p.windows) w.Push(ToJson(x));
    for (const HorizonSummary& x : p.horizons) h.Push(ToJson(x));
    j.Set("windows", w);
    j.Set("horizons", h);
  }
  return j;
}

std::string PredictionSummary::Table() const {
  std::string out;
  char buf[512];
  auto num = [](double v, const char* fmt) {
    char b[32];
    if (!std::isfinite(v)) return std::string("-");
    std::snprintf(b, sizeof(b), fmt, v);
    return std::string(b);
  };
  // The first error of a metric (a list's first entry), or nullopt.
  auto first = [](const TrialPrediction& t, const char* metric) -> std::optional<double> {
    if (!t.errors_percent) return std::nullopt;
    for (const CharacteristicError& e : *t.errors_percent) {
      if (e.metric == metric) return e.percent.empty() ? std::nullopt : e.percent.front();
    }
    return std::nullopt;
  };
  auto err = [&](const TrialPrediction& t, const char* metric) {
    const std::optional<double> v = first(t, metric);
    if (!v) return std::string("-");
    char b[32];
    std::snprintf(b, sizeof(b), "%+.1f", *v);
    return std::string(b);
  };
  std::snprintf(buf, sizeof(buf), "%-32s %-14s %-11s %9s %7s %9s %8s %8s %9s  %s\n", "trial", "manoeuvre", "mode",
                "pos RMS m", "RMS L", "psi RMS", "adv %", "TD %", "OS1 %", "status");
  out += buf;
  for (const TrialPrediction& t : trials) {
    const std::optional<double> os = first(t, "overshoots_deg");
    const std::string os1 = os ? num(*os, "%+.1f") : "-";
    std::string name = t.file;
    if (name.size() > 32) name = "..." + name.substr(name.size() - 29);
    const std::string status =
        t.diverged ? "DIVERGED at t = " + num(t.divergence_time, "%.1f") + " s: " + t.divergence_reason : "ok";
    std::snprintf(buf, sizeof(buf), "%-32s %-14s %-11s %9s %7s %9s %8s %8s %9s  %s\n", name.c_str(),
                  t.manoeuvre.empty() ? "-" : t.manoeuvre.c_str(), t.mode.c_str(), num(t.position_rms_m, "%.3f").c_str(),
                  num(t.position_rms_L, "%.3f").c_str(), num(t.heading_rms_deg, "%.2f").c_str(),
                  err(t, "advance_m").c_str(), err(t, "tactical_diameter_m").c_str(),
                  os1.c_str(), status.c_str());
    out += buf;
  }
  std::snprintf(buf, sizeof(buf), "median (%zu trials, %d diverged): position RMS %s m = %s L, heading RMS %s deg\n",
                trials.size(), diverged, num(median_position_rms_m, "%.3f").c_str(),
                num(median_position_rms_L, "%.3f").c_str(), num(median_heading_rms_deg, "%.2f").c_str());
  out += buf;
  for (const HorizonSummary& h : horizons) {
    std::snprintf(buf, sizeof(buf),
                  "horizon %6.1f s: %4d windows (%d diverged), endpoint RMS %s m (MSE %s m^2), median position "
                  "RMS %s m\n",
                  h.horizon, h.windows, h.diverged, num(h.endpoint_rms_m, "%.3f").c_str(),
                  num(h.endpoint_mse_m2, "%.3f").c_str(), num(h.median_position_rms_m, "%.3f").c_str());
    out += buf;
  }
  return out;
}

namespace {

// The sample the prediction starts from: the first with weight > 0 and finite position and heading, and, for a
// record that starts at rest (acceleration from rest), the first such sample with u >= 0.05 U_ref, since the
// model's divergence limits need u > 0.01 U_ref.
std::size_t PredictionStart(const Model& model, const Trajectory& trial, const std::string& file,
                            const PredictionOptions& options, TrialPrediction* result) {
  if (trial.size() < 2) throw InputError(file + ": the trial has fewer than two samples");
  if (!trial.Has(Channel::kX) || !trial.Has(Channel::kY) || !trial.Has(Channel::kPsi)) {
    throw InputError(file + ": a trial to predict needs x_m, y_m and psi_deg");
  }
  std::size_t i0 = trial.size();
  for (std::size_t i = 0; i < trial.size(); ++i) {
    if (Valid(trial, i) && FiniteAt(trial, Channel::kX, i) && FiniteAt(trial, Channel::kY, i) &&
        FiniteAt(trial, Channel::kPsi, i)) {
      i0 = i;
      break;
    }
  }
  if (i0 + 1 >= trial.size()) {
    throw InputError(file + ": no sample with weight > 0 and finite position and heading to predict from");
  }
  // A family that takes any surge speed (the harbour family) starts at the first sample, whatever the speed.
  if (!trial.Has(Channel::kU) || !std::isfinite(model.limits().min_surge_fraction)) return i0;
  InputSchedule in = options.inputs;
  in.AddRecorded(trial, file);
  const std::size_t first = i0;
  for (std::size_t i = first; i < trial.size(); ++i) {
    if (!Valid(trial, i) || !FiniteAt(trial, Channel::kX, i) || !FiniteAt(trial, Channel::kY, i) ||
        !FiniteAt(trial, Channel::kPsi, i) || !FiniteAt(trial, Channel::kU, i)) {
      continue;
    }
    const double n = in.n.given ? in.n.At(trial.t[i]) : 0.0;
    const double u_ref = options.reference_speed > 0 ? options.reference_speed : model.ReferenceSpeed(n);
    if (trial[Channel::kU][i] >= 0.05 * u_ref) {
      i0 = i;
      break;
    }
  }
  if (i0 != first) {
    result->notes.push_back("the record starts below 0.05 U_ref (at rest): the prediction starts at t = " +
                            FormatDouble(trial.t[i0]) + " s");
  }
  if (i0 + 1 >= trial.size()) throw InputError(file + ": the ship never gets under way in the record");
  return i0;
}

// The trial's manoeuvre (ManoeuvreOfTrial: its '# manoeuvre:' comment, else recognised from the rudder) and its
// execute time; both are recorded in *result.
std::optional<ManoeuvreSpec> PredictionManoeuvre(const Trajectory& trial, TrialPrediction* result) {
  const TrialManoeuvre m = ManoeuvreOfTrial(trial, ManoeuvreLookup::kCommentElseRudder);
  if (!m.error.empty()) result->notes.push_back("'# manoeuvre: " + m.comment + "' not used: " + m.error);
  result->manoeuvre_source = m.source;
  result->manoeuvre = m.text;
  result->execute_time = m.execute_time;
  return m.spec;
}

// The recorded rudder as a rudder table to replay.
// Whether a recorded actual angle is replayed as the rudder itself (PredictionOptions::rudder_replay).
bool RudderAsRecorded(const Model& model, const RudderRecord& rudder, const PredictionOptions& options) {
  if (rudder.source != "delta_deg" || options.rudder_replay == RudderReplay::kServo) return false;
  if (options.rudder_replay == RudderReplay::kRecord) return true;
  // Twice the servo's rate and more than a degree in one sample: not the measurement noise of a rudder that
  // the servo moved (0.1 deg at 10 Hz is 1.4 deg/s of apparent rate), but a rudder no servo of this ship moves.
  const double rate_max = 2.0 * RadToDeg(model.rudder_rate_max());
  for (std::size_t i = 1; i < rudder.t.size(); ++i) {
    const double dt = rudder.t[i] - rudder.t[i - 1];
    const double step = std::abs(rudder.deg[i] - rudder.deg[i - 1]);
    if (dt > 0 && step > 1.0 && step > rate_max * dt) return true;
  }
  return false;
}

ManoeuvreSpec RudderTable(const Model& model, const RudderRecord& rudder, const std::string& file,
                          const PredictionOptions& options, bool as_recorded) {
  ManoeuvreSpec table;
  table.type = ManoeuvreType::kRudderTable;
  table.text = "rudder:" + file;
  table.table_file = file;
  table.table_t = rudder.t;
  table.table_delta_deg = rudder.deg;
  if (rudder.source == "delta_deg" && options.rudder_lead && !as_recorded) {
    // Command = delta + T_R d(delta)/dt: the servo's first-order lag then reproduces the record.
    const std::size_t n = rudder.t.size();
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t a = i == 0 ? 0 : i - 1, b = i + 1 < n ? i + 1 : n - 1;
      const double slope = (rudder.deg[b] - rudder.deg[a]) / (rudder.t[b] - rudder.t[a]);
      table.table_delta_deg[i] = rudder.deg[i] + model.rudder_time_constant() * slope;
    }
  }
  return table;
}

// The simulation of one trial, possibly in two parts (the rudder replayed up to the execute, then the manoeuvre
// closed on the simulated heading); the parts are appended to `run`.
struct PredictionRun {
  const Model& model;
  const SimulationConfig& config;
  const std::string& file;
  std::vector<std::string>* notes;
  Trajectory run;
  SimulationStatus status;

  // Simulates m from `start` over [t_start, t_end]; the heading change already used counts against the envelope.
  void Part(const ManoeuvreSpec& m, const ModelState<double>& start, double t_start, double t_end,
            double heading_used) {
    SimulationConfig c = config;
    c.initial_state = start;
    c.start_time = t_start;
    c.duration = t_end - t_start;
    c.envelope->max_heading_change = std::max(1e-3, c.envelope->max_heading_change - heading_used);
    Trajectory part;
    try {
      status = Simulate(model, m, c, &part);
    } catch (const InputError& e) {
      throw InputError(file + ": " + e.what());
    }
    for (const std::string& n : status.notes) {
      if (std::find(notes->begin(), notes->end(), n) == notes->end()) notes->push_back(n);
    }
    Append(part, &run);
  }
};

// The predicted record at the trial's times from i0 on, up to the end of the run, with comments that say how it
// was made.
void SamplePrediction(const Model& model, const Trajectory& trial, const std::string& file, std::size_t i0,
                      const Trajectory& run, bool closed, const std::string& rudder_source,
                      const std::optional<ManoeuvreSpec>& spec, double t0, double t_exec, TrialPrediction* result) {
  Trajectory& pred = result->predicted;
  const std::string rudder_how =
      closed ? "switched on the simulated heading after the execute" : "replayed from " + rudder_source;
  pred.comments = {"prediction of " + file + " by shipfit predict (" + result->mode + ", rudder " + rudder_how + ")",
                   "model: " + model.description()};
  if (spec) pred.comments.push_back("manoeuvre: " + spec->text);
  for (const std::string& c : trial.comments) {
    if (c.rfind("execute_times_s:", 0) == 0 && !closed) pred.comments.push_back(c);
  }
  if (result->diverged) {
    pred.comments.push_back("DIVERGED at t = " + FormatDouble(result->divergence_time) + " s: " +
                            result->divergence_reason);
  }
  for (const auto& e : run.extra) pred.extra.push_back({e.name, {}});
  const double t_run_end = run.t.empty() ? t0 : run.t.back();
  std::vector<double> extras;
  ModelState<double> x;
  for (std::size_t i = i0; i < trial.size(); ++i) {
    const double t = trial.t[i];
    if (t > t_run_end + 1e-9 || run.size() < 2) break;
    SampleRun(run, t, &x, &extras);
    pred.t.push_back(t);
    pred[Channel::kX].push_back(x[kX0]);
    pred[Channel::kY].push_back(x[kY0]);
    pred[Channel::kPsi].push_back(x[kPsi]);
    pred[Channel::kU].push_back(x[kU]);
    pred[Channel::kV].push_back(x[kV]);
    pred[Channel::kR].push_back(x[kR]);
    pred[Channel::kDelta].push_back(x[kDelta]);
    for (std::size_t e = 0; e < extras.size(); ++e) pred.extra[e].values.push_back(extras[e]);
  }
  if (!pred.t.empty() && t_exec >= pred.t.front() && t_exec <= pred.t.back()) pred.execute_time = t_exec;
}

// Position and heading RMS errors over the samples with weight > 0 and finite values (sample k of the prediction
// is sample i0 + k of the trial); a diverged prediction keeps only the position RMS before the divergence.
void ComparePrediction(const Trajectory& trial, std::size_t i0, double length, TrialPrediction* result) {
  const Trajectory& pred = result->predicted;
  double sum_p = 0.0, sum_h = 0.0;
  int n_p = 0, n_h = 0;
  for (std::size_t k = 0; k < pred.size(); ++k) {
    const std::size_t i = i0 + k;
    if (!Valid(trial, i)) continue;
    if (FiniteAt(trial, Channel::kX, i) && FiniteAt(trial, Channel::kY, i)) {
      const double dx = pred[Channel::kX][k] - trial[Channel::kX][i];
      const double dy = pred[Channel::kY][k] - trial[Channel::kY][i];
      sum_p += dx * dx + dy * dy;
      ++n_p;
    }
    if (FiniteAt(trial, Channel::kPsi, i)) {
      const double dh = RadToDeg(pred[Channel::kPsi][k] - trial[Channel::kPsi][i]);
      sum_h += dh * dh;
      ++n_h;
    }
  }
  result->samples_compared = n_p;
  const double rms_p = n_p > 0 ? std::sqrt(sum_p / n_p) : kNaN;
  const double rms_h = n_h > 0 ? std::sqrt(sum_h / n_h) : kNaN;
  if (result->diverged) {
    result->position_rms_m = result->position_rms_L = result->heading_rms_deg = kNaN;
    result->position_rms_before_divergence_m = rms_p;
  } else {
    result->position_rms_m = rms_p;
    result->position_rms_L = rms_p / length;
    result->heading_rms_deg = rms_h;
  }
}

// Characteristics of both, measured from the trial's execute with the measured speed there (at t0 when the
// state at the execute cannot be measured).
void CompareCharacteristics(const Trajectory& trial, const ManoeuvreSpec& spec, double t0, double t_exec,
                            const ModelState<double>& x0, double length, const PredictionOptions& options,
                            const std::string& file, TrialPrediction* result) {
  double speed = std::hypot(x0[kU], x0[kV]);
  if (t_exec > t0) {
    try {
      const ModelState<double> xe = MeasuredState(trial, t_exec, options.initial_window, file);
      speed = std::hypot(xe[kU], xe[kV]);
    } catch (const InputError&) {
    }
  }
  result->characteristics_measured =
      CharacteristicsFrom(trial, spec, t_exec, length, speed, "measured", &result->notes);
  if (!result->diverged) {
    result->characteristics_predicted =
        CharacteristicsFrom(result->predicted, spec, t_exec, length, speed, "predicted", &result->notes);
    result->errors_percent = ErrorsPercent(result->characteristics_measured, result->characteristics_predicted);
  }
}

TrialPrediction PredictOne(const Model& model, const PredictionTrial& input, const PredictionOptions& options,
                           bool characteristics = true) {
  const Trajectory& trial = input.trajectory;
  const std::string& file = input.file;
  TrialPrediction result;
  result.file = file;
  const std::size_t i0 = PredictionStart(model, trial, file, options, &result);
  const RudderRecord rudder = RecordedRudder(trial);
  if (rudder.t.size() < 2) throw InputError(file + ": no rudder channel (delta_deg or delta_c_deg) to replay");
  const double t0 = trial.t[i0];
  const double t_last = trial.t.back();
  result.start_time = t0;
  result.rudder_source = rudder.source;
  const ModelState<double> x0 = MeasuredState(trial, t0, options.initial_window, file);
  result.initial_state = x0;
  const double length = model.length();
  const std::optional<ManoeuvreSpec> spec = PredictionManoeuvre(trial, &result);
  const double t_exec = result.execute_time;

  // Inputs, envelope and simulation settings.
  SimulationConfig config;
  config.integrator = options.integrator;
  config.approach_speed = options.reference_speed;
  config.inputs = options.inputs;
  config.inputs.AddRecorded(trial, file);
  config.sample = SampleInterval(trial);
  config.extra_channels = true;
  config.envelope = RecordEnvelope(trial, x0, length, options);
  config.rudder_as_recorded = RudderAsRecorded(model, rudder, options);
  const ManoeuvreSpec table = RudderTable(model, rudder, file, options, config.rudder_as_recorded);

  const bool closed = options.closed_loop == ClosedLoop::kAuto && spec && TraitsOf(spec->type).closed_loop;
  result.mode = closed ? "closed_loop" : "replay";
  PredictionRun sim{model, config, file, &result.notes, {}, {}};
  if (closed && t_exec > t0 + 1e-9) {
    sim.Part(table, x0, t0, std::min(t_exec, t_last), 0.0);
    if (sim.status.ok() && t_exec < t_last && sim.run.size() >= 1) {
      const ModelState<double> xe = LastState(sim.run);
      sim.Part(*spec, xe, sim.run.t.back(), t_last, std::abs(xe[kPsi] - x0[kPsi]));
    }
  } else if (closed) {
    sim.Part(*spec, x0, t0, t_last, 0.0);
  } else {
    sim.Part(table, x0, t0, t_last, 0.0);
  }
  if (!sim.status.ok()) {
    result.diverged = true;
    result.divergence_time = sim.status.time;
    result.divergence_reason = StripDivergencePrefix(sim.status.message);
  } else {
    result.divergence_time = kNaN;
  }

  SamplePrediction(model, trial, file, i0, sim.run, closed, rudder.source, spec, t0, t_exec, &result);
  ComparePrediction(trial, i0, length, &result);
  if (spec && characteristics) CompareCharacteristics(trial, *spec, t0, t_exec, x0, length, options, file, &result);
  return result;
}

}  // namespace

std::vector<std::pair<std::size_t, std::size_t>> CutWindows(const Trajectory& trial, double horizon) {
  std::vector<std::pair<std::size_t, std::size_t>> out;
  const std::size_t n = trial.size();
  if (n < 2 || !(horizon > 0)) return out;
  std::vector<double> dt;
  for (std::size_t i = 1; i < n; ++i) dt.push_back(trial.t[i] - trial.t[i - 1]);
  const double step = Median(dt), gap = 3.0 * step;
  const double tol = 1e-9 * std::max(1.0, horizon);
  std::size_t start = 0;
  while (start + 1 < n) {
    // A window starts at a valid sample (its state is measured there).
    if (!ValidSample(trial, start)) {
      ++start;
      continue;
    }
    std::size_t end = start;
    bool broken = false;
    while (end + 1 < n) {
      if (trial.t[end + 1] - trial.t[end] > gap) {
        broken = true;  // a gap in the record ends the stretch: no window crosses it
        break;
      }
      if (trial.t[end + 1] - trial.t[start] > horizon + tol) break;
      ++end;
    }
    // The window's last sample within half a sample of the horizon, and valid (the endpoint is measured).
    const bool full = trial.t[end] - trial.t[start] >= horizon - 0.5 * step - tol;
    if (full && ValidSample(trial, end)) {
      out.push_back({start, end});
      start = end + 1;
    } else if (!full && broken) {
      start = end + 1;  // the rest of this stretch is shorter than the horizon: the next stretch
    } else if (!full) {
      break;  // the rest of the record is shorter than the horizon
    } else {
      ++start;  // the endpoint is not measured: start at the next valid sample
    }
  }
  return out;
}

namespace {

Trajectory Slice(const Trajectory& t, std::size_t a, std::size_t b) {
  Trajectory s;
  s.t.assign(t.t.begin() + static_cast<long>(a), t.t.begin() + static_cast<long>(b) + 1);
  for (int c = 0; c < kNumChannels; ++c) {
    if (!t.data[static_cast<std::size_t>(c)].empty()) {
      const auto& v = t.data[static_cast<std::size_t>(c)];
      s.data[static_cast<std::size_t>(c)].assign(v.begin() + static_cast<long>(a), v.begin() + static_cast<long>(b) + 1);
    }
  }
  for (const ExtraColumn& e : t.extra) {
    s.extra.push_back({e.name, std::vector<double>(e.values.begin() + static_cast<long>(a),
                                                   e.values.begin() + static_cast<long>(b) + 1)});
  }
  if (!t.weight.empty()) {
    s.weight.assign(t.weight.begin() + static_cast<long>(a), t.weight.begin() + static_cast<long>(b) + 1);
  }
  return s;
}

}  // namespace

void PredictWindows(const Model& model, const std::vector<PredictionTrial>& trials, const PredictionOptions& options,
                    std::vector<WindowPrediction>* windows, std::vector<HorizonSummary>* horizons) {
  windows->clear();
  horizons->clear();
  PredictionOptions window_options = options;
  window_options.closed_loop = ClosedLoop::kOff;  // a window replays its record
  window_options.horizons.clear();
  for (double h : options.horizons) {
    HorizonSummary summary;
    summary.horizon = h;
    std::vector<double> se, rms;
    for (const PredictionTrial& trial : trials) {
      for (const auto& [a, b] : CutWindows(trial.trajectory, h)) {
        const Trajectory slice = Slice(trial.trajectory, a, b);
        WindowPrediction w;
        w.file = trial.file;
        w.start = slice.t.front();
        w.end = slice.t.back();
        w.horizon = h;
        const TrialPrediction p = PredictOne(model, {trial.file, slice}, window_options, false);
        w.diverged = p.diverged;
        if (p.diverged || p.predicted.size() != slice.size()) {
          w.diverged = true;
          w.endpoint_error_m = w.position_rms_m = kNaN;
          ++summary.diverged;
        } else {
          const std::size_t k = slice.size() - 1;
          w.endpoint_error_m = std::hypot(p.predicted[Channel::kX][k] - slice[Channel::kX][k],
                                          p.predicted[Channel::kY][k] - slice[Channel::kY][k]);
          w.position_rms_m = p.position_rms_m;
          se.push_back(w.endpoint_error_m * w.endpoint_error_m);
          rms.push_back(w.position_rms_m);
        }
        ++summary.windows;
        windows->push_back(w);
      }
    }
    double sum = 0.0;
    for (double v : se) sum += v;
    summary.endpoint_mse_m2 = se.empty() ? kNaN : sum / static_cast<double>(se.size());
    summary.endpoint_rms_m = std::sqrt(summary.endpoint_mse_m2);
    summary.median_position_rms_m = rms.empty() ? kNaN : Median(rms);
    horizons->push_back(summary);
  }
}

void Predict(const Model& model, const std::vector<PredictionTrial>& trials, const PredictionOptions& options,
             PredictionSummary* summary) {
  std::string why;
  if (!options.IsValid(&why)) throw InputError("prediction settings: " + why);
  if (trials.empty()) throw InputError("no trial to predict (give --trial T.csv)");
  for (const PredictionTrial& t : trials) {
    bool any = false;
    for (std::size_t i = 0; i < t.trajectory.size() && !any; ++i) any = t.trajectory.Weight(i) > 0.0;
    if (!any) throw InputError(t.file + ": every sample has weight 0: nothing to compare the prediction with");
  }
  PredictionSummary out;
  std::vector<double> p_m, p_l, h_deg;
  for (const PredictionTrial& t : trials) {
    out.trials.push_back(PredictOne(model, t, options));
    const TrialPrediction& r = out.trials.back();
    if (r.diverged) {
      ++out.diverged;
    } else {
      if (std::isfinite(r.position_rms_m)) p_m.push_back(r.position_rms_m);
      if (std::isfinite(r.position_rms_L)) p_l.push_back(r.position_rms_L);
      if (std::isfinite(r.heading_rms_deg)) h_deg.push_back(r.heading_rms_deg);
    }
  }
  out.median_position_rms_m = Median(p_m);
  out.median_position_rms_L = Median(p_l);
  out.median_heading_rms_deg = Median(h_deg);
  if (!options.horizons.empty()) PredictWindows(model, trials, options, &out.windows, &out.horizons);
  *summary = std::move(out);
}

std::vector<double> ParseHorizons(const std::string& text, const std::string& option) {
  std::vector<double> out;
  if (Trim(text).empty()) return out;
  for (const std::string& item : Split(text, ',')) {
    double h = 0.0;
    if (!ParseDecimal(Trim(item), &h) || !(h > 0) || h > 1e5) {
      throw InputError(option + " '" + text + "': expected horizons in seconds, e.g. 10,30,60,90 (each in (0, 1e5])");
    }
    out.push_back(h);
  }
  return out;
}

}  // namespace shipfit
