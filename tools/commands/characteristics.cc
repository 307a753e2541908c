#include "commands/characteristics.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <optional>

#include "commands/common.h"
#include "commands/output_guard.h"
#include "shipfit/analysis/manoeuvre_characteristics.h"
#include "shipfit/coefficients/database.h"
#include "shipfit/core/angles.h"
#include "shipfit/core/error.h"
#include "shipfit/core/file.h"
#include "shipfit/core/text.h"
#include "shipfit/trials/import.h"
#include "shipfit/workflows/validation.h"

namespace shipfit::tools {

namespace {

// A zigzag's criteria (overshoots, IMO limits) only mean something when the rudder was reversed:
// a turn analysed as zigzag:10/10 would otherwise "pass". The recorded rudder must reach half the
// order to both sides.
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

}  // namespace

void RegisterCharacteristics(CLI::App* cmd, CharacteristicsArgs* args) {
  TrialOptions trial;
  trial.help = "Trial or run CSV";
  RegisterTrialOption(cmd, &args->trial, trial);
  cmd->add_option("--manoeuvre", args->manoeuvre, "turn:35 | zigzag:10/10 | pullout:35 | spiral ...")->required();
  ShipOptions ship;
  ship.required = false;
  ship.ship_help = "Database (FILE[#ID]) for L and U0";
  ship.set_help = "";
  ship.drift_correction = false;
  RegisterShipOptions(cmd, args, ship);
  cmd->add_option("--length", args->length, "Length between perpendiculars L in m, in (0, 1000] (instead of --ship)")
      ->check(NumberRange(0.0, 1000.0, /*open_low=*/true, "m"));
  cmd->add_option("--speed", args->speed,
                  "Approach speed U0 in m/s, in (0, 100] (default: the ship's, or the first sample's u)")
      ->check(NumberRange(0.0, 100.0, /*open_low=*/true, "m/s"));
  RegisterSummaryOption(cmd, args, "JSON to write");
  cmd->add_option("--execute-time", args->execute_time,
                  "Time of the execute in the file's time in s (default: the file's '# execute_time_s:', else t = 0 "
                  "when in the record, else the first sample)");
  cmd->footer(
      "Example:\n  shipfit characteristics --trial trials/mariner/turn35.csv --manoeuvre turn:35 "
      "--ship coefficients/mariner.xml --summary turn35_measured.json");
}

int RunCharacteristics(const CharacteristicsArgs& args) {
  CheckOutputs({args.trial, args.ship}, {{"--summary", args.summary}});
  Trajectory trial = ReadTrajectoryCsv(args.trial);
  if (std::isfinite(args.execute_time)) trial.execute_time = args.execute_time;
  if (!trial.execute_time && trial.Has(Channel::kDelta)) {
    // A record whose rudder steps well away from the default execute (t = 0 or the first sample)
    // has probably an approach in it: say so instead of measuring from the wrong time.
    std::string how;
    const double t_default = (trial.t.front() <= 0.0 && 0.0 < trial.t.back()) ? 0.0 : trial.t.front();
    const auto step = DetectExecute(trial.t, trial[Channel::kDelta], 5.0, 2.0, 2.0, &how);
    if (step && std::abs(*step - t_default) > 2.0) {
      std::fprintf(stderr,
                   "warning: %s: the rudder steps at t = %.2f s, but the characteristics are measured from t = %.2f s "
                   "(the file has no '# execute_time_s:'); give --execute-time %.2f if that is the execute\n",
                   args.trial.c_str(), *step, t_default, *step);
    }
  }
  const ManoeuvreSpec spec = ManoeuvreSpec::Parse(args.manoeuvre);
  CheckZigzagRudder(args.trial, trial, spec);
  std::optional<Database> db;
  const Ship* ship = nullptr;
  if (!args.ship.empty()) {
    const ShipReference ref = ParseShipReference(args.ship);
    db = ReadDatabase(ref.file);
    ship = &db->FindShip(ref.id);
  }
  const TrialScale scale = TrialCharacteristicsScale(trial, ship, args.length, args.speed);
  // Without L the characteristics are still computed; the quantities relative to L and the IMO
  // criteria are then left out (they need L), and the summary says so.
  const bool length_known = scale.length > 0;
  const double length = length_known ? scale.length : 1.0;
  const double speed = scale.speed;
  if (!(speed > 0)) throw InputError(args.trial + ": give --speed or --ship (the approach speed U0 is unknown)");
  std::string text;
  Json summary = ComputeCharacteristics(trial, spec, length, speed, &text);
  if (!length_known) {
    Json reduced = Json::Object();
    for (const auto& [key, value] : summary.members()) {
      const bool relative = key.size() > 2 && key.compare(key.size() - 2, 2, "_L") == 0;
      if (!relative && key != "imo" && key != "length_m") reduced.Set(key, value);
    }
    reduced.Set("imo", Json::Object());
    reduced.Set("note", "L unknown (no --ship, --length or '# L_m:' comment): lengths relative to L and the IMO "
                        "criteria are not reported");
    summary = reduced;
    text = "  (L unknown: no IMO criteria)\n" + text;
  }
  summary.Set("trial", args.trial).Set("manoeuvre", spec.text).Set("U0_mps", speed);
  if (length_known) summary.Set("L_m", length);
  if (!args.summary.empty()) WriteFileAtomically(args.summary, summary.Dump());
  std::printf("%s: %s (L = %.2f m, U0 = %.4f m/s)\n%s", args.trial.c_str(), spec.Describe().c_str(), length, speed,
              text.c_str());
  return EXIT_SUCCESS;
}

}  // namespace shipfit::tools
