#include "shipfit/trials/trajectory.h"

#include <algorithm>
#include <cstdio>
#include <sstream>

#include "shipfit/core/angles.h"
#include "shipfit/core/error.h"
#include "shipfit/core/file.h"
#include "shipfit/core/text.h"

namespace shipfit {

const std::array<ChannelInfo, kNumChannels>& ChannelTable() {
  static const std::array<ChannelInfo, kNumChannels> table = {{
      {Channel::kX, "x_m", 1.0},
      {Channel::kY, "y_m", 1.0},
      {Channel::kPsi, "psi_deg", kDegToRad},
      {Channel::kU, "u_mps", 1.0},
      {Channel::kV, "v_mps", 1.0},
      {Channel::kR, "r_degps", kDegToRad},
      {Channel::kDelta, "delta_deg", kDegToRad},
  }};
  return table;
}

std::string Trajectory::Comment(const std::string& key) const {
  for (const auto& line : comments) {
    const auto colon = line.find(':');
    if (colon != std::string::npos && Trim(line.substr(0, colon)) == key) {
      return Trim(line.substr(colon + 1));
    }
  }
  return "";
}

Trajectory ReadTrajectoryCsv(const std::string& path) {
  std::istringstream in(ReadFile(path));
  Trajectory traj;
  std::string line;
  int line_no = 0;
  bool have_header = false;
  // For each column: channel index (0..6), -1 for time, or 100+k for extra column k.
  std::vector<int> column_kind;
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const std::string trimmed = Trim(line);
    if (trimmed.empty()) continue;
    if (trimmed[0] == '#') {
      if (have_header) throw InputError(Where(path, line_no, "comment line after the header"));
      traj.comments.push_back(Trim(trimmed.substr(1)));
      continue;
    }
    const std::vector<std::string> fields = Split(trimmed, ',');
    if (!have_header) {
      have_header = true;
      bool have_time = false;
      for (const std::string& raw : fields) {
        const std::string name = Trim(raw);
        if (std::count_if(fields.begin(), fields.end(),
                          [&](const std::string& f) { return Trim(f) == name; }) > 1) {
          throw InputError(Where(path, line_no, "duplicate column '" + name + "'"));
        }
        if (name == "t_s") {
          column_kind.push_back(-1);
          have_time = true;
          continue;
        }
        int kind = -2;
        for (const auto& info : ChannelTable()) {
          if (name == info.column) kind = static_cast<int>(info.channel);
        }
        if (kind == -2) {
          if (name.empty()) throw InputError(Where(path, line_no, "empty column name in the header"));
          kind = 100 + static_cast<int>(traj.extra.size());
          traj.extra.push_back({name, {}});
        }
        column_kind.push_back(kind);
      }
      if (!have_time) {
        throw InputError(Where(path, line_no, "the header has no 't_s' column (got '" + trimmed + "')"));
      }
      continue;
    }
    if (fields.size() != column_kind.size()) {
      throw InputError(Where(path, line_no,
                             "expected " + std::to_string(column_kind.size()) + " fields, found " +
                                 std::to_string(fields.size())));
    }
    for (std::size_t k = 0; k < fields.size(); ++k) {
      double value = 0.0;
      if (!ParseDouble(fields[k], &value)) {
        throw InputError(Where(path, line_no, "field " + std::to_string(k + 1) + " ('" +
                                                  Trim(fields[k]) + "') is not a finite number"));
      }
      const int kind = column_kind[k];
      if (kind == -1) {
        if (!traj.t.empty() && !(value > traj.t.back())) {
          throw InputError(Where(path, line_no, "time " + Trim(fields[k]) +
                                                    " s does not increase (previous " +
                                                    FormatDouble(traj.t.back()) + " s)"));
        }
        traj.t.push_back(value);
      } else if (kind >= 100) {
        traj.extra[kind - 100].values.push_back(value);
      } else {
        traj.data[kind].push_back(value * ChannelTable()[kind].to_si);
      }
    }
  }
  if (!have_header) throw InputError(path + ": no header line (expected 't_s,...')");
  if (traj.t.size() < 2) throw InputError(path + ": fewer than two data rows");
  return traj;
}

std::string TrajectoryToCsv(const Trajectory& traj) {
  std::string out;
  for (const auto& c : traj.comments) out += "# " + c + "\n";
  out += "t_s";
  for (const auto& info : ChannelTable()) {
    if (traj.Has(info.channel)) out += std::string(",") + info.column;
  }
  for (const auto& e : traj.extra) out += "," + e.name;
  out += "\n";
  char buf[64];
  for (std::size_t i = 0; i < traj.size(); ++i) {
    std::snprintf(buf, sizeof(buf), "%.6f", traj.t[i]);
    out += buf;
    for (const auto& info : ChannelTable()) {
      if (!traj.Has(info.channel)) continue;
      std::snprintf(buf, sizeof(buf), ",%.10g", traj[info.channel][i] / info.to_si);
      out += buf;
    }
    for (const auto& e : traj.extra) {
      std::snprintf(buf, sizeof(buf), ",%.10g", e.values[i]);
      out += buf;
    }
    out += "\n";
  }
  return out;
}

double InterpolateLinear(const std::vector<double>& t, const std::vector<double>& values, double time) {
  if (time <= t.front()) return values.front();
  if (time >= t.back()) return values.back();
  const auto it = std::upper_bound(t.begin(), t.end(), time);
  const std::size_t i = static_cast<std::size_t>(it - t.begin()) - 1;
  const double w = (time - t[i]) / (t[i + 1] - t[i]);
  return values[i] + w * (values[i + 1] - values[i]);
}

}  // namespace shipfit
