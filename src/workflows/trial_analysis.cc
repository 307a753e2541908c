#include "shipfit/workflows/trial_analysis.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "shipfit/analysis/manoeuvre_characteristics.h"
#include "shipfit/core/angles.h"
#include "shipfit/core/error.h"
#include "shipfit/core/text.h"
#include "shipfit/trials/import.h"

namespace shipfit {

TrialScale TrialCharacteristicsScale(const Trajectory& trial, const Ship* ship, double length, double speed) {
  TrialScale scale{length > 0 ? length : 0.0, speed > 0 ? speed : 0.0};
  if (ship != nullptr) {
    if (scale.length <= 0) scale.length = ship->Get("L").value_or(0.0);
    if (scale.speed <= 0) scale.speed = ship->Get("U0").value_or(0.0);
  }
  double parsed = 0.0;
  if (scale.length <= 0 && ParseDouble(trial.Comment("L_m"), &parsed) && parsed > 0) scale.length = parsed;
  if (scale.speed <= 0 && ParseDouble(trial.Comment("U0_mps"), &parsed) && parsed > 0) scale.speed = parsed;
  if (scale.speed <= 0 && trial.Has(Channel::kU) && trial[Channel::kU].front() > 0) {
    scale.speed = trial[Channel::kU].front();
  }
  if (scale.speed <= 0 && trial.Has(Channel::kX) && trial.Has(Channel::kY) && trial.size() > 2) {
    const double over_ground =
        std::hypot(trial[Channel::kX][2] - trial[Channel::kX][0], trial[Channel::kY][2] - trial[Channel::kY][0]) /
        (trial.t[2] - trial.t[0]);
    if (over_ground > 0) scale.speed = over_ground;
  }
  return scale;
}

void CheckZigzagRudder(const std::string& file, const Trajectory& trial, const ManoeuvreSpec& spec) {
  if (spec.type != ManoeuvreType::kZigzag || !trial.Has(Channel::kDelta) || trial.size() == 0) return;
  double lo = 0.0, hi = 0.0;  // [deg]; masked (NaN) samples are skipped
  for (double d : trial[Channel::kDelta]) {
    if (!std::isfinite(d)) continue;
    lo = std::min(lo, RadToDeg(d));
    hi = std::max(hi, RadToDeg(d));
  }
  const double half = 0.5 * spec.rudder_deg;
  if (hi < half || lo > -half) {
    char range[96];
    std::snprintf(range, sizeof(range), "%.3g to %.3g deg", lo, hi);
    throw InputError(file + ": the rudder never reverses (delta_deg from " + range + "), so the record is not a " +
                     spec.text + " zigzag: the zigzag criteria are not applicable (give the trial's own manoeuvre, "
                     "e.g. turn:35)");
  }
}

std::string ExecuteTimeWarning(const std::string& file, const Trajectory& trial) {
  if (trial.execute_time || !trial.Has(Channel::kDelta) || trial.size() == 0) return "";
  std::string how;
  const double t_default = (trial.t.front() <= 0.0 && 0.0 < trial.t.back()) ? 0.0 : trial.t.front();
  const auto step = DetectExecute(trial.t, trial[Channel::kDelta], 5.0, 2.0, 2.0, &how);
  if (!step || std::abs(*step - t_default) <= 2.0) return "";
  char buf[512];
  std::snprintf(buf, sizeof(buf),
                "%s: the rudder steps at t = %.2f s, but the characteristics are measured from t = %.2f s (the file "
                "has no '# execute_time_s:'); give --execute-time %.2f if that is the execute",
                file.c_str(), *step, t_default, *step);
  return buf;
}

void AnalyseTrial(Trajectory trial, const ManoeuvreSpec& spec, const TrialAnalysisOptions& options,
                  TrialAnalysis* analysis) {
  *analysis = TrialAnalysis();
  if (options.execute_time) trial.execute_time = *options.execute_time;
  CheckZigzagRudder(options.file, trial, spec);
  const TrialScale scale = TrialCharacteristicsScale(trial, options.ship, options.length, options.speed);
  // Without L the characteristics are still computed; the quantities relative to L and the IMO
  // criteria are then left out (they need L), and the summary says so.
  analysis->length_known = scale.length > 0;
  analysis->length = analysis->length_known ? scale.length : 1.0;
  analysis->speed = scale.speed;
  if (!(analysis->speed > 0)) {
    throw InputError(options.file + ": give --speed or --ship (the approach speed U0 is unknown)");
  }
  analysis->characteristics = ComputeCharacteristics(trial, spec, analysis->length, analysis->speed, &analysis->text);
  Json summary = ToJson(analysis->characteristics);
  if (!analysis->length_known) {
    Json reduced = Json::Object();
    for (const auto& [key, value] : summary.members()) {
      const bool relative = key.size() > 2 && key.compare(key.size() - 2, 2, "_L") == 0;
      if (!relative && key != "imo" && key != "length_m") reduced.Set(key, value);
    }
    reduced.Set("imo", Json::Object());
    reduced.Set("note", "L unknown (no --ship, --length or '# L_m:' comment): lengths relative to L and the IMO "
                        "criteria are not reported");
    summary = reduced;
    analysis->text = "  (L unknown: no IMO criteria)\n" + analysis->text;
  }
  summary.Set("trial", options.file).Set("manoeuvre", spec.text).Set("U0_mps", analysis->speed);
  if (analysis->length_known) summary.Set("L_m", analysis->length);
  analysis->summary = std::move(summary);
}

}  // namespace shipfit
