// Standard manoeuvres as rudder programmes (docs/simulation.md):
//   turn:35        turning circle, rudder 35 deg to starboard (turn:-35 to port)
//   zigzag:10/10   rudder 10 deg, check heading 10 deg, first execute to starboard (zigzag:-20/20 to port)
//   pullout:35     35 deg turn until the turn is steady (360 deg of heading), then rudder to midship
//   spiral         direct (Dieudonne) spiral: rudder steps 25 S ... 25 P ... 25 S, each held
//   spiral:A/S/H   the same with largest angle A, step S near the ends, hold H seconds
//   stop:N/R       stopping (crash stop): from the approach at its revolutions the propeller is ordered
//                  to N rps (e.g. -8: astern), reached linearly in R s; rudder amidships
//   rudder:F.csv   a commanded-rudder table "t_s,delta_deg" (starboard positive), linearly interpolated
// Angles in the spec are in degrees, positive = starboard.
#ifndef SHIPFIT_MANOEUVRES_MANOEUVRE_H_
#define SHIPFIT_MANOEUVRES_MANOEUVRE_H_

#include <string>
#include <vector>

#include "shipfit/core/enum_table.h"
#include "shipfit/trials/trajectory.h"

namespace shipfit {

enum class ManoeuvreType { kTurn, kZigzag, kPullout, kSpiral, kRudderTable, kStop };
constexpr EnumEntry<ManoeuvreType> kManoeuvreTypeTable[] = {{ManoeuvreType::kTurn, "turn"},
                                                            {ManoeuvreType::kZigzag, "zigzag"},
                                                            {ManoeuvreType::kPullout, "pullout"},
                                                            {ManoeuvreType::kSpiral, "spiral"},
                                                            {ManoeuvreType::kRudderTable, "rudder"},
                                                            {ManoeuvreType::kStop, "stop"}};

// One row per manoeuvre type: its spec grammar, whether it has standard characteristics (and so
// IMO checks, plots' dimension lines, validation), and the metrics validation compares by default.
struct ManoeuvreTraits {
  ManoeuvreType type;
  const char* grammar;
  bool has_characteristics;
  std::vector<std::string> default_metrics;
};
const std::vector<ManoeuvreTraits>& ManoeuvreTypes();
const ManoeuvreTraits& TraitsOf(ManoeuvreType type);

struct ManoeuvreSpec {
  std::string text;             // as given
  ManoeuvreType type = ManoeuvreType::kTurn;
  double rudder_deg = 35.0;     // magnitude of the rudder order
  double check_deg = 0.0;       // zigzag: check heading change
  int side = 1;                 // +1 first order to starboard, -1 to port
  // Spiral programme.
  double spiral_max_deg = 25.0;
  double spiral_hold_s = 600.0;
  std::vector<double> spiral_steps_deg;
  // Stopping: the ordered revolutions [1/s] and the time to reach them from the approach's [s].
  double stop_revolutions = -1.0;
  double stop_ramp_s = 0.0;
  // Rudder table (commanded angle), starboard positive.
  std::string table_file;
  std::vector<double> table_t;
  std::vector<double> table_delta_deg;
  Trajectory table_inputs;  // the table's recorded input channels (n_rps, wind, current), if any

  // @throws InputError naming the spec (and the table file, line) when it does not parse.
  static ManoeuvreSpec Parse(const std::string& text);
  std::string Describe() const;
};

}  // namespace shipfit

#endif  // SHIPFIT_MANOEUVRES_MANOEUVRE_H_
