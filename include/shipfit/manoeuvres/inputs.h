// The input schedule of a simulation beyond the rudder programme (docs/environment.md): propeller
// revolutions, true wind and current, each a constant or a recorded channel (trial or rudder-table
// columns n_rps, wind_true_mps, wind_true_dir_deg, current_mps, current_dir_deg), linearly
// interpolated in time (directions unwrapped first), or, for the revolutions, "self-propelled".
//
//   InputSchedule inputs;
//   inputs.SetSelfPropelled();                       // --rpm self-propelled
//   inputs.wind_speed = InputChannel::Constant(5.0);  // --wind 5@90: 5 m/s from the east
//   inputs.wind_from = InputChannel::Constant(DegToRad(90.0));
//   std::vector<std::string> notes;
//   inputs.Prepare(model, model.design_speed(), &notes);   // throws when the model needs what nobody gives
//   InputSample now = inputs.At(12.5);
#ifndef SHIPFIT_MANOEUVRES_INPUTS_H_
#define SHIPFIT_MANOEUVRES_INPUTS_H_

#include <string>
#include <vector>

#include "shipfit/models/model.h"
#include "shipfit/trials/trajectory.h"

namespace shipfit {

// One input: absent, a constant, or samples (t, value) interpolated linearly, clamped at the ends.
struct InputChannel {
  bool given = false;
  double constant = 0.0;
  std::vector<double> t, values;  // recorded, SI; empty for a constant
  std::string source;             // for messages: "--rpm", "n_rps of trial.csv"

  static InputChannel Constant(double value, const std::string& source = "");
  bool recorded() const { return !t.empty(); }
  double At(double time) const;
};

// The environment channels of docs/environment.md: column name, factor to SI, is a direction.
struct InputColumnInfo {
  const char* column;
  double to_si;
  bool direction;
};
const std::vector<InputColumnInfo>& InputColumns();

struct InputSchedule {
  InputChannel n;                          // [1/s]
  bool self_propelled = false;             // n: X = 0 in straight motion at the approach speed
  InputChannel wind_speed, wind_from;      // [m/s], [rad] from, clockwise from north
  InputChannel current_speed, current_to;  // [m/s], [rad] towards

  void SetSelfPropelled() { self_propelled = true; }
  // The constants of the command-line options and the Python keywords, with their checks; `option`
  // names the option in errors. @throws InputError out of range: n in [-1000, 1000] rps (the model
  // says in Prepare() which signs it takes), speeds in
  // [0, 200] m/s, directions within +-3600 deg.
  void SetRevolutions(const std::string& text, const std::string& option);  // "N" [rps] or "self-propelled"
  void SetRevolutions(double n, const std::string& option);
  void SetWind(double speed, double from_deg, const std::string& option);
  void SetCurrent(double speed, double towards_deg, const std::string& option);
  // "n = 11.85 rps (self-propelled)", "n = 12 rps at t = 0 (n_rps of T.csv)" or "none".
  std::string DescribeRevolutions(double n_used) const;
  // Takes the recorded channels of a trial or rudder table (columns of InputColumns(), read as
  // extra columns); a channel already given as a constant keeps its constant. Empty cells (NaN)
  // are dropped from the channel. `file` names the source in messages.
  void AddRecorded(const Trajectory& record, const std::string& file);
  bool AnyGiven() const;

  // Checks the schedule against the model and fixes the self-propulsion revolutions at
  // `approach_speed`: @throws InputError naming the input a model needs and nobody gives
  // (revolutions of a propelled model), revolutions the model cannot take (Model::RevolutionsProblem),
  // or no self-propulsion point. Channels the model
  // does not use are reported once in *notes.
  void Prepare(const Model& model, double approach_speed, std::vector<std::string>* notes);

  InputSample At(double time) const;
};

}  // namespace shipfit

#endif  // SHIPFIT_MANOEUVRES_INPUTS_H_
