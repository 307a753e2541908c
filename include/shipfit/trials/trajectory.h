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
// Any channel but t may be absent in a measured trial; Has() tells.
#ifndef SHIPFIT_TRIALS_TRAJECTORY_H_
#define SHIPFIT_TRIALS_TRAJECTORY_H_

#include <array>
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

// An extra column kept in the units written in its name (e.g. "beta_deg").
struct ExtraColumn {
  std::string name;
  std::vector<double> values;
};

struct Trajectory {
  std::vector<std::string> comments;                   // '#' lines, without the '# '
  std::vector<double> t;                               // [s], strictly increasing
  std::array<std::vector<double>, kNumChannels> data;  // SI; an empty vector = channel absent
  std::vector<ExtraColumn> extra;

  std::size_t size() const { return t.size(); }
  bool Has(Channel c) const { return !data[static_cast<int>(c)].empty(); }
  const std::vector<double>& operator[](Channel c) const { return data[static_cast<int>(c)]; }
  std::vector<double>& operator[](Channel c) { return data[static_cast<int>(c)]; }
  // The value of `key` in a "# key: value" comment line, or "" when there is none.
  std::string Comment(const std::string& key) const;
};

// Reads a run/trial CSV. @throws InputError naming the file and line on: no header, no t_s
// column, unknown or duplicate column, wrong field count, text that is not a finite number,
// time not strictly increasing, fewer than two rows.
Trajectory ReadTrajectoryCsv(const std::string& path);

// The CSV text of a trajectory (all present channels, then the extra columns).
std::string TrajectoryToCsv(const Trajectory& trajectory);

// Linear interpolation of `values` sampled at `t` (clamped at the ends).
double InterpolateLinear(const std::vector<double>& t, const std::vector<double>& values, double time);

}  // namespace shipfit

#endif  // SHIPFIT_TRIALS_TRAJECTORY_H_
