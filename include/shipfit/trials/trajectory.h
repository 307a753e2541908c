// Trajectory: the samples of a simulated run or a measured trial, in SI inside shipfit.
//
// The CSV form (docs/file_formats.md) is both the output of `shipfit simulate` and the trial
// format read by `shipfit fit` and `shipfit characteristics`:
//
//   # ship: mariner
//   t_s,x_m,y_m,psi_deg,u_mps,v_mps,r_degps,delta_deg[,extra columns...]
//
// x north, y east (earth frame, midship point), psi unwrapped, u, v body velocities of the midship
// point, r yaw rate, delta the actual rudder angle in shipfit's convention (positive = starboard).
// Any channel but t may be absent in a measured trial; Has() tells. A present channel may hold NaN
// at samples where the file's cell is empty: a missing value, which consumers skip. `weight`
// (0..1 per sample, 0 = masked) and the execute time come from the file's `weight` column and
// `# execute_time_s:` comment.
#ifndef SHIPFIT_TRIALS_TRAJECTORY_H_
#define SHIPFIT_TRIALS_TRAJECTORY_H_

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace shipfit {

enum class Channel { kX = 0, kY, kPsi, kU, kV, kR, kDelta };
constexpr int kNumChannels = 7;

// The column name and the factor from the file's unit to SI, per channel.
struct ChannelInfo {
  Channel channel;
  const char* column;  // e.g. "psi_deg"
  double to_si;        // file value * to_si = SI value
};
const std::array<ChannelInfo, kNumChannels>& ChannelTable();

// The input channels of an environment (docs/file_formats.md): kept as extra columns with exactly
// these names, in the units of the name: delta_c_deg, n_rps, wind_true_mps, wind_true_dir_deg,
// current_mps, current_dir_deg.
const std::array<const char*, 6>& InputChannelColumns();

// An extra column kept in the units written in its name (e.g. "beta_deg"). NaN = missing value.
struct ExtraColumn {
  std::string name;
  std::vector<double> values;
};

struct Trajectory {
  std::vector<std::string> comments;                   // '#' lines, without the '# '
  std::vector<double> t;                               // [s], strictly increasing
  std::array<std::vector<double>, kNumChannels> data;  // SI; an empty vector = channel absent
  std::vector<ExtraColumn> extra;
  std::vector<double> weight;         // per sample in [0, 1], 0 = masked; empty = all 1
  std::optional<double> execute_time;  // [s] in the file's time ("# execute_time_s:"), when known

  std::size_t size() const { return t.size(); }
  bool Has(Channel c) const { return !data[static_cast<int>(c)].empty(); }
  const std::vector<double>& operator[](Channel c) const { return data[static_cast<int>(c)]; }
  std::vector<double>& operator[](Channel c) { return data[static_cast<int>(c)]; }
  // The value of `key` in a "# key: value" comment line, or "" when there is none.
  std::string Comment(const std::string& key) const;
  // The values of the extra column `name`, or nullptr when there is none.
  const std::vector<double>* FindExtra(const std::string& name) const;
  // The weight of sample i (1 when the trajectory has no weights).
  double Weight(std::size_t i) const { return weight.empty() ? 1.0 : weight[i]; }
};

// The dialects of delimited text (docs/file_formats.md, "Dialects"), shared by every reader of
// trials, runs and rudder tables (ReadTrajectoryCsv) and by `shipfit import`: the delimiter is
// detected from the header line, a tab if it has one, else ';' if it has one, else ',' if it has
// one, else ' ' (runs of blanks; only import reads those).
char DetectDelimiter(const std::string& header_line);
// A cell as a decimal number (core/text.h ParseDecimal). With a delimiter other than ',' a decimal
// comma is read too: "1,5" is 1.5 in a ';' or tab file (and an error in a ',' file).
bool ParseDelimitedNumber(const std::string& cell, char delimiter, double* value);

// The largest plausible magnitude of a position (x_m, y_m: 1e9 m) and of a speed (u_mps, v_mps:
// 1e3 m/s) in a trial or run; a value beyond is an error of the file, not a manoeuvre.
constexpr double kMaxPlausiblePosition = 1e9;
constexpr double kMaxPlausibleSpeed = 1e3;

// Reads a run/trial CSV in any dialect (DetectDelimiter; ',' for a header with no delimiter). An
// empty cell is a missing value (NaN), except in t_s and weight.
// @throws InputError naming the file and line on: no header, no t_s column, duplicate or unnamed
// column, wrong field count, text that is not a finite number (including "nan", "inf"), an empty
// time, time not strictly increasing, a weight outside [0, 1], a position or speed beyond the
// plausible magnitudes above, fewer than two rows, all weights 0, an execute time that is not a
// number or lies outside [t.front(), t.back()].
Trajectory ReadTrajectoryCsv(const std::string& path);

// The CSV text of a trajectory: the comments (a "execute_time_s" comment replaced by
// `execute_time`), then t_s, all present channels, `weight` when non-empty, the extra columns.
// NaN is written as an empty cell, so ReadTrajectoryCsv(TrajectoryToCsv(t)) gives t back. Always
// ',' and a decimal point, whatever the dialect read.
std::string TrajectoryToCsv(const Trajectory& trajectory);

// Linear interpolation of `values` sampled at `t` (clamped at the ends).
double InterpolateLinear(const std::vector<double>& t, const std::vector<double>& values, double time);

}  // namespace shipfit

#endif  // SHIPFIT_TRIALS_TRAJECTORY_H_
