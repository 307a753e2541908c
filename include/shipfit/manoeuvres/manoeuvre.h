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

enum class CharacteristicsKind;  // shipfit/characteristics/characteristics.h

enum class ManoeuvreType { kTurn, kZigzag, kPullout, kSpiral, kRudderTable, kStop };
constexpr EnumEntry<ManoeuvreType> kManoeuvreTypeTable[] = {{ManoeuvreType::kTurn, "turn"},
                                                            {ManoeuvreType::kZigzag, "zigzag"},
                                                            {ManoeuvreType::kPullout, "pullout"},
                                                            {ManoeuvreType::kSpiral, "spiral"},
                                                            {ManoeuvreType::kRudderTable, "rudder"},
                                                            {ManoeuvreType::kStop, "stop"}};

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

// The manoeuvre as a form edits it (the GUI's controls): every type's numbers at once, so that a value
// survives a change of type; Spec() writes the text of the chosen type from its row's parameters.
struct ManoeuvreForm {
  ManoeuvreType type = ManoeuvreType::kTurn;
  double rudder_deg = 35.0;      // magnitude of the rudder order (turn, zigzag, pull-out)
  int side = 1;                  // +1 first order to starboard, -1 to port
  double check_deg = 10.0;       // zigzag check heading change
  double spiral_max_deg = 25.0;  // spiral: largest rudder angle
  double spiral_hold_s = 600.0;  // spiral: hold time of each step
  std::string table_file;        // rudder table CSV (t_s,delta_deg)
  double stop_rps = -8.0;        // stopping: ordered revolutions [1/s]
  double stop_ramp_s = 5.0;      // stopping: time to reach them [s]

  std::string Spec() const;  // "turn:35", "zigzag:-10/10", "spiral:25/600", "rudder:FILE"
  // The form of a parsed spec: its type's numbers and side; the others take the form's defaults.
  static ManoeuvreForm FromSpec(const ManoeuvreSpec& spec);
  // Chooses `type`: when its first number exceeds the row's reset_above, its numbers take their defaults.
  void Choose(ManoeuvreType type);
};

// One number of a manoeuvre type's spec text, as a form edits it.
struct ManoeuvreParameter {
  const char* label;              // the control's label, "rudder [deg]"
  float min, max;                 // the control's range
  float per_unit;                 // an edited value is rounded to 1/per_unit (10: to 0.1)
  const char* format;             // the control's printf format, "%.1f"
  double default_value;           // when the type is chosen (ManoeuvreForm::Choose)
  double ManoeuvreForm::*value;   // where the form keeps it
  double ManoeuvreSpec::*parsed;  // where Parse puts it (a sided angle: its magnitude)
};

// The figure the study report draws of a run beside its time histories; `shipfit plot` draws a
// zigzag's by default, else the trajectory.
enum class ManoeuvreFigure { kNone, kTrack, kZigzag };

// One row per manoeuvre type: everything the code outside src/manoeuvres asks of a kind.
struct ManoeuvreTraits {
  ManoeuvreType type;
  const char* display_name;  // as the GUI lists it: "turning circle"
  const char* grammar;       // "zigzag:ANGLE/CHECK"
  // Whether it has standard characteristics (and so IMO checks, plots' dimension lines, validation),
  // which analysis computes its characteristics (analysis/manoeuvre_characteristics.cc), and the
  // metrics validation compares by default.
  bool has_characteristics;
  CharacteristicsKind characteristics;
  std::vector<std::string> default_metrics;
  // The spec text is NAME[:ARGUMENT] (NAME from kManoeuvreTypeTable): the parameters' values
  // '/'-separated, the first signed by the side when `sided`; or a file when file_hint is set.
  std::vector<ManoeuvreParameter> parameters;
  bool sided;             // the first parameter is the rudder angle of a first order to a side, held
  const char* file_hint;  // the argument is a file (the GUI's hint), or nullptr
  double reset_above;     // ManoeuvreForm::Choose: the first parameter's largest kept value
  bool closed_loop;       // its orders switch on the heading (checks): prediction runs it closed on it
  // Whether a trial's '# manoeuvre: NAME:...' comment of this type names what the trial did (a rudder
  // table names only a file of orders: prediction recognises the manoeuvre from the record's rudder).
  bool names_trial;
  ManoeuvreFigure figure;
};
const std::vector<ManoeuvreTraits>& ManoeuvreTypes();
const ManoeuvreTraits& TraitsOf(ManoeuvreType type);

}  // namespace shipfit

#endif  // SHIPFIT_MANOEUVRES_MANOEUVRE_H_
