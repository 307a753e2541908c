#include "shipfit/trials/trajectory.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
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

const std::array<const char*, 6>& InputChannelColumns() {
  static const std::array<const char*, 6> names = {
      {"delta_c_deg", "n_rps", "wind_true_mps", "wind_true_dir_deg", "current_mps", "current_dir_deg"}};
  return names;
}

namespace {

constexpr char kExecuteKey[] = "execute_time_s";

// The key of a "key: value" comment ("" when the line has no colon).
std::string CommentKey(const std::string& line) {
  const auto colon = line.find(':');
  return colon == std::string::npos ? std::string() : Trim(line.substr(0, colon));
}

// A hint for a number strtod would read but the decimal reader refuses (hexadecimal: "0x10").
std::string HexHint(const std::string& text) {
  double ignored = 0.0;
  return ParseDouble(text, &ignored) ? " (hexadecimal is not accepted: write it in decimal)" : "";
}

}  // namespace

std::string Trajectory::Comment(const std::string& key) const {
  for (const auto& line : comments) {
    const auto colon = line.find(':');
    if (colon != std::string::npos && Trim(line.substr(0, colon)) == key) {
      return Trim(line.substr(colon + 1));
    }
  }
  return "";
}

const std::vector<double>* Trajectory::FindExtra(const std::string& name) const {
  for (const ExtraColumn& e : extra) {
    if (e.name == name) return &e.values;
  }
  return nullptr;
}

char DetectDelimiter(const std::string& header_line) {
  if (header_line.find('\t') != std::string::npos) return '\t';
  if (header_line.find(';') != std::string::npos) return ';';
  if (header_line.find(',') != std::string::npos) return ',';
  return ' ';
}

bool ParseDelimitedNumber(const std::string& cell, char delimiter, double* value) {
  if (ParseDecimal(cell, value)) return true;  // decimal only: "0x10" means the same in every reader
  if (delimiter == ',' || cell.find(',') == std::string::npos) return false;
  std::string point = cell;
  std::replace(point.begin(), point.end(), ',', '.');
  return ParseDecimal(point, value);
}

namespace {

// What each column of a trial CSV holds: a channel index (0..6), the time, the weight, or
// kExtra + k for extra column k.
constexpr int kTime = -1, kWeight = -3, kExtra = 100;

// The columns of the header row `fields` (the line `header` at line_no); extra columns are added to
// traj->extra, *have_weight tells whether there is a weight column.
std::vector<int> ReadHeaderRow(const std::string& path, int line_no, const std::string& header,
                               const std::vector<std::string>& fields, Trajectory* traj, bool* have_weight) {
  std::vector<int> column_kind;
  bool have_time = false;
  for (const std::string& raw : fields) {
    const std::string name = Trim(raw);
    if (std::count_if(fields.begin(), fields.end(), [&](const std::string& f) { return Trim(f) == name; }) > 1) {
      throw InputError(Where(path, line_no, "duplicate column '" + name + "'"));
    }
    if (name == "t_s") {
      column_kind.push_back(kTime);
      have_time = true;
      continue;
    }
    if (name == "weight") {
      column_kind.push_back(kWeight);
      *have_weight = true;
      continue;
    }
    int kind = -2;
    for (const auto& info : ChannelTable()) {
      if (name == info.column) kind = static_cast<int>(info.channel);
    }
    if (kind == -2) {
      if (name.empty()) throw InputError(Where(path, line_no, "empty column name in the header"));
      kind = kExtra + static_cast<int>(traj->extra.size());
      traj->extra.push_back({name, {}});
    }
    column_kind.push_back(kind);
  }
  if (!have_time) throw InputError(Where(path, line_no, "the header has no 't_s' column (got '" + header + "')"));
  return column_kind;
}

// A position or speed beyond the plausible magnitudes (a corrupt cell such as 1e300) is refused.
void CheckPlausible(const std::string& path, int line_no, int kind, const std::string& cell, double value) {
  const Channel channel = static_cast<Channel>(kind);
  const bool position = channel == Channel::kX || channel == Channel::kY;
  const bool speed = channel == Channel::kU || channel == Channel::kV;
  if (!position && !speed) return;
  const double limit = position ? kMaxPlausiblePosition : kMaxPlausibleSpeed;
  if (!(std::abs(value) > limit)) return;
  const std::string column = ChannelTable()[kind].column;
  throw InputError(Where(path, line_no, column + " " + cell + " is not a plausible " +
                                            (position ? "position" : "speed") + " (|" + column + "| must be at most " +
                                            FormatDouble(limit) + (position ? " m)" : " m/s)")));
}

// One data row into traj.
void ReadDataRow(const std::string& path, int line_no, char delimiter, const std::vector<std::string>& fields,
                 const std::vector<int>& column_kind, Trajectory* traj) {
  if (fields.size() != column_kind.size()) {
    throw InputError(Where(path, line_no,
                           "expected " + std::to_string(column_kind.size()) + " fields, found " +
                               std::to_string(fields.size())));
  }
  for (std::size_t k = 0; k < fields.size(); ++k) {
    const int kind = column_kind[k];
    const std::string cell = Trim(fields[k]);
    double value = std::numeric_limits<double>::quiet_NaN();
    if (cell.empty()) {
      if (kind == kTime) throw InputError(Where(path, line_no, "the time t_s is empty"));
      if (kind == kWeight) throw InputError(Where(path, line_no, "the weight is empty"));
    } else if (!ParseDelimitedNumber(cell, delimiter, &value)) {
      throw InputError(Where(path, line_no, "field " + std::to_string(k + 1) + " ('" + cell +
                                                "') is not a finite number" + HexHint(cell)));
    }
    if (kind == kTime) {
      if (!traj->t.empty() && !(value > traj->t.back())) {
        throw InputError(Where(path, line_no, "time " + cell + " s does not increase (previous " +
                                                  FormatDouble(traj->t.back()) + " s)"));
      }
      traj->t.push_back(value);
    } else if (kind == kWeight) {
      if (!(value >= 0.0 && value <= 1.0)) {
        throw InputError(Where(path, line_no, "weight " + cell + " is outside [0, 1]"));
      }
      traj->weight.push_back(value);
    } else if (kind >= kExtra) {
      traj->extra[kind - kExtra].values.push_back(value);
    } else {
      CheckPlausible(path, line_no, kind, cell, value);
      traj->data[kind].push_back(value * ChannelTable()[kind].to_si);
    }
  }
}

}  // namespace

Trajectory ReadTrajectoryCsv(const std::string& path) {
  std::istringstream in(ReadFile(path));
  Trajectory traj;
  std::string line;
  int line_no = 0;
  int execute_line = 0;
  bool have_header = false;
  bool have_weight = false;
  char delimiter = ',';
  std::vector<int> column_kind;
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const std::string trimmed = Trim(line);
    if (trimmed.empty()) continue;
    if (trimmed[0] == '#') {
      if (have_header) throw InputError(Where(path, line_no, "comment line after the header"));
      const std::string comment = Trim(trimmed.substr(1));
      if (CommentKey(comment) == kExecuteKey) {
        const std::string text = Trim(comment.substr(comment.find(':') + 1));
        double value = 0.0;
        if (!ParseDecimal(text, &value)) {  // decimal only: "0x10" means the same in every reader
          throw InputError(Where(path, line_no, std::string(kExecuteKey) + " '" + text + "' is not a finite number" +
                                                    HexHint(text)));
        }
        traj.execute_time = value;
        execute_line = line_no;
      }
      traj.comments.push_back(comment);
      continue;
    }
    if (!have_header) {
      have_header = true;
      delimiter = DetectDelimiter(trimmed);
      if (delimiter == ' ') delimiter = ',';  // one column, or blanks: no dialect of a trial CSV
      column_kind = ReadHeaderRow(path, line_no, trimmed, Split(line, delimiter), &traj, &have_weight);
      continue;
    }
    // The line itself, not its trimmed copy: a tab file may end in an empty cell.
    ReadDataRow(path, line_no, delimiter, Split(line, delimiter), column_kind, &traj);
  }
  if (!have_header) throw InputError(path + ": no header line (expected 't_s,...')");
  if (traj.t.size() < 2) throw InputError(path + ": fewer than two data rows");
  if (have_weight && std::all_of(traj.weight.begin(), traj.weight.end(), [](double w) { return w == 0.0; })) {
    throw InputError(path + ": every weight is 0 (every sample masked)");
  }
  if (traj.execute_time && (*traj.execute_time < traj.t.front() || *traj.execute_time > traj.t.back())) {
    throw InputError(Where(path, execute_line,
                           std::string(kExecuteKey) + " " + FormatDouble(*traj.execute_time) +
                               " s is outside the record [" + FormatDouble(traj.t.front()) + ", " +
                               FormatDouble(traj.t.back()) + "] s"));
  }
  return traj;
}

namespace {

void AppendValue(double value, std::string* out) {
  if (std::isnan(value)) {
    *out += ",";
    return;
  }
  char buf[64];
  std::snprintf(buf, sizeof(buf), ",%.10g", value);
  *out += buf;
}

}  // namespace

std::string TrajectoryToCsv(const Trajectory& traj) {
  std::string out;
  for (const auto& c : traj.comments) {
    if (CommentKey(c) != kExecuteKey) out += "# " + c + "\n";
  }
  char buf[64];
  if (traj.execute_time) {
    // Rounded as the times are, so that an execute at a sample reads back inside the record.
    std::snprintf(buf, sizeof(buf), "%.6f", *traj.execute_time);
    out += std::string("# ") + kExecuteKey + ": " + buf + "\n";
  }
  out += "t_s";
  for (const auto& info : ChannelTable()) {
    if (traj.Has(info.channel)) out += std::string(",") + info.column;
  }
  const bool weighted = !traj.weight.empty();
  if (weighted) out += ",weight";
  for (const auto& e : traj.extra) out += "," + e.name;
  out += "\n";
  for (std::size_t i = 0; i < traj.size(); ++i) {
    std::snprintf(buf, sizeof(buf), "%.6f", traj.t[i]);
    out += buf;
    for (const auto& info : ChannelTable()) {
      if (traj.Has(info.channel)) AppendValue(traj[info.channel][i] / info.to_si, &out);
    }
    if (weighted) AppendValue(traj.weight[i], &out);
    for (const auto& e : traj.extra) AppendValue(e.values[i], &out);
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
