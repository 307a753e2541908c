#include "shipfit/trials/import.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

#include "shipfit/core/angles.h"
#include "shipfit/core/error.h"
#include "shipfit/core/file.h"
#include "shipfit/core/text.h"
#include "shipfit/trials/local_frame.h"
#include "shipfit/trials/nmea.h"

namespace shipfit {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// A hint for a number strtod would read but the decimal reader refuses (hexadecimal: "0x10").
std::string HexHint(const std::string& text) {
  double ignored = 0.0;
  return ParseDouble(text, &ignored) ? " (hexadecimal is not accepted: write it in decimal)" : "";
}

std::string Lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

std::string Join(const std::vector<std::string>& items, const std::string& separator = ", ") {
  std::string out;
  for (std::size_t i = 0; i < items.size(); ++i) out += (i ? separator : "") + items[i];
  return out;
}

std::string Quoted(const std::vector<std::string>& items) {
  std::vector<std::string> q;
  for (const auto& s : items) q.push_back("'" + s + "'");
  return Join(q);
}

// Units by kind, with the factor to the kind's SI unit.
struct UnitDef {
  const char* name;
  const char* kind;
  double to_si;
};

const std::vector<UnitDef>& Units() {
  static const std::vector<UnitDef> units = {
      {"s", "time", 1.0},          {"sec", "time", 1.0},          {"ms", "time", 1e-3},
      {"min", "time", 60.0},       {"h", "time", 3600.0},         {"m", "length", 1.0},
      {"km", "length", 1e3},       {"cm", "length", 1e-2},        {"mm", "length", 1e-3},
      {"nmi", "length", 1852.0},   {"rad", "angle", 1.0},         {"deg", "angle", kDegToRad},
      {"°", "angle", kDegToRad},   {"m/s", "speed", 1.0},         {"mps", "speed", 1.0},
      {"kn", "speed", 1852.0 / 3600.0}, {"kt", "speed", 1852.0 / 3600.0}, {"knots", "speed", 1852.0 / 3600.0},
      {"km/h", "speed", 1.0 / 3.6}, {"rad/s", "rate", 1.0},       {"deg/s", "rate", kDegToRad},
      {"°/s", "rate", kDegToRad},  {"deg/min", "rate", kDegToRad / 60.0}, {"rad/min", "rate", 1.0 / 60.0},
      {"1/s", "frequency", 1.0},   {"rps", "frequency", 1.0},     {"Hz", "frequency", 1.0},
      {"rpm", "frequency", 1.0 / 60.0}, {"1/min", "frequency", 1.0 / 60.0}, {"1", "none", 1.0},
      {"-", "none", 1.0},
  };
  return units;
}

const UnitDef* FindUnit(const std::string& name) {
  const std::string key = Lower(Trim(name));
  for (const UnitDef& u : Units()) {
    if (key == Lower(u.name)) return &u;
  }
  return nullptr;
}

std::string KnownUnits() {
  std::vector<std::string> names;
  for (const UnitDef& u : Units()) names.push_back(u.name);
  return Join(names, " ");
}

// The trial columns an import can fill, with their unit.
const std::vector<std::pair<std::string, std::string>>& TrialColumns() {
  static const std::vector<std::pair<std::string, std::string>> columns = {
      {"t_s", "s"},           {"x_m", "m"},          {"y_m", "m"},
      {"psi_deg", "deg"},     {"u_mps", "m/s"},      {"v_mps", "m/s"},
      {"r_degps", "deg/s"},   {"delta_deg", "deg"},  {"weight", "1"},
      {"delta_c_deg", "deg"}, {"n_rps", "1/s"},      {"wind_true_mps", "m/s"},
      {"wind_true_dir_deg", "deg"}, {"current_mps", "m/s"}, {"current_dir_deg", "deg"},
      {"lat_deg", "deg"},     {"lon_deg", "deg"},
  };
  return columns;
}

std::vector<std::string> TrialColumnNames() {
  std::vector<std::string> names;
  for (const auto& c : TrialColumns()) names.push_back(c.first);
  return names;
}

bool IsTrialColumn(const std::string& name) {
  for (const auto& c : TrialColumns()) {
    if (c.first == name) return true;
  }
  return false;
}

// Splits a delimited line; double quotes protect delimiters and are removed. Whitespace as the
// delimiter: runs of blanks separate, and a "[unit]" token joins the name before it (header).
std::vector<std::string> SplitDelimited(const std::string& line, char delimiter, bool header) {
  std::vector<std::string> out;
  if (delimiter == ' ') {
    std::istringstream in(line);
    std::string token;
    while (in >> token) {
      if (header && !out.empty() && (token[0] == '[' || token[0] == '(')) {
        out.back() += " " + token;
      } else {
        out.push_back(token);
      }
    }
    for (auto& f : out) {
      if (f.size() >= 2 && f.front() == '"' && f.back() == '"') f = f.substr(1, f.size() - 2);
    }
    return out;
  }
  std::string current;
  bool quoted = false;
  for (char c : line) {
    if (c == '"') {
      quoted = !quoted;
    } else if (c == delimiter && !quoted) {
      out.push_back(Trim(current));
      current.clear();
    } else {
      current += c;
    }
  }
  out.push_back(Trim(current));
  return out;
}

std::string DelimiterName(char d) {
  switch (d) {
    case '\t': return "tab";
    case ';': return "';'";
    case ',': return "','";
    default: return "whitespace";
  }
}

bool AllNaN(const std::vector<double>& v) {
  return std::none_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); });
}

// Constant: at least one finite value, every finite value equal.
bool IsConstant(const std::vector<double>& v, double* value) {
  bool have = false;
  double first = 0.0;
  for (double x : v) {
    if (!std::isfinite(x)) continue;
    if (!have) {
      first = x;
      have = true;
    } else if (x != first) {
      return false;
    }
  }
  if (have) *value = first;
  return have;
}

double Median(std::vector<double> v) {
  if (v.empty()) return kNaN;
  const std::size_t mid = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(mid), v.end());
  return v[mid];
}

std::string Fmt(double v, const char* format = "%.4g") {
  char buf[64];
  std::snprintf(buf, sizeof(buf), format, v);
  return buf;
}

}  // namespace

// ---- units and small pieces ---------------------------------------------------------------------

std::vector<std::pair<std::string, std::string>> ParseNamePairs(const std::string& text, const std::string& what) {
  std::vector<std::pair<std::string, std::string>> pairs;
  std::vector<std::string> items;
  std::string current;
  bool quoted = false;
  for (char c : text) {
    if (c == '"') {
      quoted = !quoted;
      continue;
    }
    if (c == ',' && !quoted) {
      items.push_back(current);
      current.clear();
    } else {
      current += c;
    }
  }
  items.push_back(current);
  for (const std::string& raw : items) {
    const std::string item = Trim(raw);
    if (item.empty()) continue;
    const auto eq = item.find('=');
    if (eq == std::string::npos || eq == 0) {
      throw InputError(what + ": '" + item + "' is not NAME=VALUE");
    }
    std::string value = Trim(item.substr(eq + 1));
    if (value.size() >= 2 && value.front() == '\'' && value.back() == '\'') value = value.substr(1, value.size() - 2);
    pairs.emplace_back(Trim(item.substr(0, eq)), value);
  }
  return pairs;
}


double UnitFactor(const std::string& from_unit, const std::string& to_unit) {
  const UnitDef* from = FindUnit(from_unit);
  if (from == nullptr) throw InputError("unknown unit '" + from_unit + "' (known: " + KnownUnits() + ")");
  const UnitDef* to = FindUnit(to_unit);
  if (to == nullptr) throw InputError("unknown unit '" + to_unit + "' (known: " + KnownUnits() + ")");
  if (std::string(from->kind) != to->kind) {
    throw InputError("unit '" + from_unit + "' (" + from->kind + ") cannot be converted to '" + to_unit + "' (" +
                     to->kind + ")");
  }
  return from->to_si / to->to_si;
}

std::string UnitInName(const std::string& column_name) {
  const std::string name = Trim(column_name);
  if (name.empty()) return "";
  const char close = name.back();
  if (close != ']' && close != ')') return "";
  const char open = close == ']' ? '[' : '(';
  const auto pos = name.rfind(open);
  if (pos == std::string::npos) return "";
  return Trim(name.substr(pos + 1, name.size() - pos - 2));
}

std::string TrialColumnUnit(const std::string& trial_column) {
  for (const auto& c : TrialColumns()) {
    if (c.first == trial_column) return c.second;
  }
  return "";
}

std::vector<double> UnwrapAngles(const std::vector<double>& radians) {
  std::vector<double> out = radians;
  double offset = 0.0;
  double previous = kNaN;  // last finite input value
  for (std::size_t i = 0; i < out.size(); ++i) {
    const double a = radians[i];
    if (!std::isfinite(a)) continue;
    if (std::isfinite(previous)) {
      const double d = a - previous;
      offset -= 2.0 * kPi * std::round(d / (2.0 * kPi));
    }
    previous = a;
    out[i] = a + offset;
  }
  return out;
}

std::vector<bool> DetectGnssFreezes(const std::vector<double>& x, const std::vector<double>& y, double jump_factor,
                                    double min_jump_m, int* events) {
  const std::size_t n = std::min(x.size(), y.size());
  std::vector<bool> held(n, false), frozen(n, false);
  auto finite = [&](std::size_t i) { return std::isfinite(x[i]) && std::isfinite(y[i]); };
  for (std::size_t j = 1; j < n; ++j) held[j] = finite(j) && finite(j - 1) && x[j] == x[j - 1] && y[j] == y[j - 1];
  auto step = [&](std::size_t j) { return std::hypot(x[j] - x[j - 1], y[j] - y[j - 1]); };
  int count = 0;
  constexpr int kHalf = 25;  // unheld steps taken on each side for the reference step
  std::size_t a = 1;
  while (a < n) {
    if (!held[a]) {
      ++a;
      continue;
    }
    std::size_t b = a;
    while (b + 1 < n && held[b + 1]) ++b;
    std::vector<double> steps;
    int taken = 0;
    for (std::size_t j = a; j-- > 1 && taken < kHalf;) {
      if (!held[j] && finite(j) && finite(j - 1)) {
        steps.push_back(step(j));
        ++taken;
      }
    }
    taken = 0;
    for (std::size_t j = b + 2; j < n && taken < kHalf; ++j) {  // b + 1 is the jump itself
      if (!held[j] && finite(j) && finite(j - 1)) {
        steps.push_back(step(j));
        ++taken;
      }
    }
    const double reference = Median(steps);
    bool freeze = false;
    if (b + 1 < n) {
      if (finite(b + 1)) {
        const double jump = step(b + 1);
        freeze = jump > min_jump_m && (!(reference >= 0) || jump > jump_factor * reference);
      }
    } else {
      freeze = reference > min_jump_m;  // a hold at the end: no jump to see; moving means frozen
    }
    if (freeze) {
      ++count;
      for (std::size_t j = a; j <= b; ++j) frozen[j] = true;
    }
    a = b + 1;
  }
  if (events != nullptr) *events = count;
  return frozen;
}

std::optional<double> DetectExecute(const std::vector<double>& t, const std::vector<double>& delta_rad,
                                    double step_deg, double window_s, double hold_s, std::string* description) {
  const std::size_t n = std::min(t.size(), delta_rad.size());
  std::vector<double> a(n);
  for (std::size_t i = 0; i < n; ++i) a[i] = std::abs(RadToDeg(delta_rad[i]));
  std::size_t lo = 0;  // first sample of the window before j
  for (std::size_t j = 1; j < n; ++j) {
    while (lo < j && t[lo] < t[j] - window_s) ++lo;
    if (!std::isfinite(a[j])) continue;
    double base = kNaN;
    std::size_t base_index = j;
    for (std::size_t i = lo; i < j; ++i) {
      if (std::isfinite(a[i]) && !(a[i] >= base)) {
        base = a[i];
        base_index = i;
      }
    }
    if (!std::isfinite(base) || !(a[j] - base > step_deg)) continue;
    const double sign = delta_rad[j] > 0 ? 1.0 : -1.0;
    bool holds = true;
    bool reached_end = true;
    for (std::size_t k = j; k < n && t[k] <= t[j] + hold_s; ++k) {
      if (!std::isfinite(a[k])) continue;
      if (!(a[k] - base > step_deg) || delta_rad[k] * sign <= 0) {
        holds = false;
        break;
      }
      if (k + 1 == n) reached_end = t[k] >= t[j] + hold_s;
    }
    if (!holds || !reached_end) continue;
    // The last sample before j still in the pre-execute band: the rudder had not moved yet. The
    // band: up to the largest |delta| of the window_s before the lowest point (its noise), clamped
    // to 0.2..0.5 step_deg above the lowest |delta|.
    double band = base;
    for (std::size_t i = base_index; i-- > 0 && t[i] >= t[base_index] - window_s;) {
      if (std::isfinite(a[i])) band = std::max(band, a[i]);
    }
    band = std::clamp(band, base + 0.2 * step_deg, base + 0.5 * step_deg);
    std::size_t e = base_index;
    for (std::size_t i = base_index; i < j; ++i) {
      if (std::isfinite(a[i]) && a[i] <= band) e = i;
    }
    if (description != nullptr) {
      *description = "first sustained rudder step: |delta| " + Fmt(a[e], "%.2f") + " deg at " +
                     Fmt(t[e], "%.3f") + " s -> " + Fmt(a[j], "%.2f") + " deg at " + Fmt(t[j], "%.3f") +
                     " s (> " + Fmt(step_deg, "%g") + " deg within " + Fmt(window_s, "%g") + " s, held " +
                     Fmt(hold_s, "%g") + " s)";
    }
    return t[e];
  }
  return std::nullopt;
}

Trajectory CutTrajectory(const Trajectory& trajectory, double from, double to) {
  Trajectory out;
  out.comments = trajectory.comments;
  out.execute_time = trajectory.execute_time;
  out.extra = trajectory.extra;
  for (auto& e : out.extra) e.values.clear();
  for (std::size_t i = 0; i < trajectory.size(); ++i) {
    if (trajectory.t[i] < from || trajectory.t[i] > to) continue;
    out.t.push_back(trajectory.t[i]);
    for (int c = 0; c < kNumChannels; ++c) {
      if (!trajectory.data[c].empty()) out.data[c].push_back(trajectory.data[c][i]);
    }
    if (!trajectory.weight.empty()) out.weight.push_back(trajectory.weight[i]);
    for (std::size_t k = 0; k < out.extra.size(); ++k) out.extra[k].values.push_back(trajectory.extra[k].values[i]);
  }
  return out;
}

// ---- delimited text -----------------------------------------------------------------------------

namespace {

// The header row of a delimited file: the first line that is neither blank nor a '#' comment.
struct DelimitedHeader {
  std::vector<std::string> names;
  int line = 0;
  char delimiter = ',';
  bool trailing_delimiter = false;  // every line ends with a delimiter (an empty last field, dropped)
};

DelimitedHeader ReadHeader(const std::string& path, std::istream& in, int* line_no) {
  DelimitedHeader h;
  std::string line;
  while (std::getline(in, line)) {
    ++*line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const std::string trimmed = Trim(line);
    if (trimmed.empty() || trimmed[0] == '#') continue;
    h.delimiter = DetectDelimiter(trimmed);
    h.names = SplitDelimited(trimmed, h.delimiter, true);
    h.line = *line_no;
    break;
  }
  std::vector<std::string>& header = h.names;
  if (header.empty()) throw InputError(path + ": no header row");
  h.trailing_delimiter = header.size() > 1 && header.back().empty();
  if (h.trailing_delimiter) header.pop_back();
  for (std::size_t k = 0; k < header.size(); ++k) {
    if (header[k].empty()) {
      throw InputError(Where(path, h.line, "column " + std::to_string(k + 1) + " has no name"));
    }
    if (std::count(header.begin(), header.end(), header[k]) > 1) {
      throw InputError(Where(path, h.line, "duplicate column '" + header[k] + "'"));
    }
  }
  return h;
}

// A source column that fills a trial column.
struct ImportTarget {
  std::string column;  // trial column
  std::size_t source = 0;
  double factor = 1.0;  // source value * factor = value in the trial column's unit
  bool negate = false;
  std::vector<double> values;
};

// Which source column fills which trial column: the --map pairs first, then every trial column the file has
// under its own name (unless that column is already mapped). --units and --negate must name imported columns.
std::vector<ImportTarget> MapColumns(const std::string& path, const std::vector<std::string>& header,
                                     const ImportOptions& options) {
  std::vector<ImportTarget> targets;
  auto find_source = [&](const std::string& name) -> std::ptrdiff_t {
    const auto it = std::find(header.begin(), header.end(), name);
    return it == header.end() ? -1 : it - header.begin();
  };
  for (const auto& [target, source] : options.map) {
    if (!IsTrialColumn(target)) {
      throw InputError("--map: '" + target + "' is not a trial column (known: " + Join(TrialColumnNames()) + ")");
    }
    for (const ImportTarget& t : targets) {
      if (t.column == target) throw InputError("--map: '" + target + "' is mapped twice");
    }
    const std::ptrdiff_t k = find_source(source);
    if (k < 0) {
      throw InputError(path + ": --map " + target + "=" + source + ": the file has no column '" + source +
                       "' (its columns: " + Quoted(header) + ")");
    }
    targets.push_back({target, static_cast<std::size_t>(k), 1.0, false, {}});
  }
  for (const std::string& name : TrialColumnNames()) {
    const bool mapped =
        std::any_of(targets.begin(), targets.end(), [&](const ImportTarget& t) { return t.column == name; });
    if (mapped) continue;
    const std::ptrdiff_t k = find_source(name);
    const bool used = std::any_of(targets.begin(), targets.end(),
                                  [&](const ImportTarget& t) { return static_cast<std::ptrdiff_t>(t.source) == k; });
    if (k >= 0 && !used) targets.push_back({name, static_cast<std::size_t>(k), 1.0, false, {}});
  }
  if (std::none_of(targets.begin(), targets.end(), [](const ImportTarget& t) { return t.column == "t_s"; })) {
    throw InputError(path + ": no time column: give --map t_s=COLUMN (the file's columns: " + Quoted(header) + ")");
  }
  for (const auto& units_entry : options.units) {
    // A named copy: a lambda may not capture a structured binding in C++17 (clang rejects it).
    const std::string column = units_entry.first;
    const bool known = std::any_of(targets.begin(), targets.end(), [&](const ImportTarget& t) {
      return t.column == column || header[t.source] == column;
    });
    if (!known) throw InputError("--units: '" + column + "' is neither an imported trial column nor its source column");
  }
  for (const std::string& column : options.negate) {
    if (std::none_of(targets.begin(), targets.end(), [&](const ImportTarget& t) { return t.column == column; })) {
      throw InputError("--negate: '" + column + "' is not an imported trial column");
    }
  }
  return targets;
}

// Each target's unit factor and sign (unit from --units, else the source column's name, else the trial column's
// own), described in the report; then the columns nothing imports.
void ResolveUnits(const std::string& path, const std::vector<std::string>& header, const ImportOptions& options,
                  std::vector<ImportTarget>* targets, ImportReport* report) {
  for (ImportTarget& target : *targets) {
    const std::string& source = header[target.source];
    std::string unit;
    for (const auto& [column, u] : options.units) {
      if (column == target.column || column == source) unit = u;
    }
    if (unit.empty()) unit = UnitInName(source);
    if (unit.empty() && IsTrialColumn(source)) unit = TrialColumnUnit(source);
    const std::string to = TrialColumnUnit(target.column);
    std::string description = target.column + " <- '" + source + "'";
    if (unit.empty()) {
      unit = to;
      description += " (no unit given: taken as " + to + ")";
    } else {
      try {
        target.factor = UnitFactor(unit, to);
      } catch (const InputError& e) {
        throw InputError(path + ": column '" + source + "' -> " + target.column + ": " + e.what());
      }
      if (Lower(unit) != Lower(to)) description += " (" + unit + " -> " + to + ")";
    }
    target.negate = std::find(options.negate.begin(), options.negate.end(), target.column) != options.negate.end();
    if (target.negate) description += " (sign reversed)";
    if (target.column == "psi_deg") description += " (unwrapped)";
    report->columns.push_back(description);
  }
  for (std::size_t k = 0; k < header.size(); ++k) {
    if (std::none_of(targets->begin(), targets->end(), [&](const ImportTarget& t) { return t.source == k; })) {
      report->unused_columns.push_back(header[k]);
    }
  }
}

// One cell of a data row into its target's unit and sign; an empty cell is NaN (but not for the time). With a
// delimiter other than ',' a decimal comma is accepted too.
double ReadCell(const std::string& path, int line_no, const std::vector<std::string>& header, char delimiter,
                const std::string& cell, const ImportTarget& target) {
  double value = kNaN;
  if (cell.empty()) {
    if (target.column == "t_s") {
      throw InputError(Where(path, line_no, "the time ('" + header[target.source] + "') is empty"));
    }
  } else if (!ParseDelimitedNumber(cell, delimiter, &value)) {  // as the trial reader (trajectory.h)
    std::string comma = cell;
    std::replace(comma.begin(), comma.end(), ',', '.');
    throw InputError(Where(path, line_no, "column '" + header[target.source] + "': '" + cell +
                                              "' is not a finite number" + HexHint(comma)));
  }
  value *= target.factor;
  if (target.negate) value = -value;
  if (target.column == "weight" && !(value >= 0.0 && value <= 1.0)) {
    throw InputError(Where(path, line_no, "weight ('" + header[target.source] + "') " + cell + " is outside [0, 1]"));
  }
  return value;
}

// The data rows after the header into the targets' values; the time must increase.
void ReadRows(const std::string& path, const DelimitedHeader& h, std::istream& in, int* line_no,
              std::vector<ImportTarget>* targets, ImportReport* report) {
  const std::vector<std::string>& header = h.names;
  std::size_t time_target = 0;
  for (std::size_t i = 0; i < targets->size(); ++i) {
    if ((*targets)[i].column == "t_s") time_target = i;
  }
  double previous_time = kNaN;
  std::string line;
  while (std::getline(in, line)) {
    ++*line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const std::string trimmed = Trim(line);
    if (trimmed.empty()) {
      ++report->empty_rows_skipped;
      continue;
    }
    if (trimmed[0] == '#') continue;
    std::vector<std::string> fields = SplitDelimited(trimmed, h.delimiter, false);
    if (std::all_of(fields.begin(), fields.end(), [](const std::string& f) { return f.empty(); })) {
      ++report->empty_rows_skipped;
      continue;
    }
    if (h.trailing_delimiter && fields.size() == header.size() + 1 && fields.back().empty()) fields.pop_back();
    if (fields.size() != header.size()) {
      throw InputError(Where(path, *line_no, "expected " + std::to_string(header.size()) + " fields, found " +
                                                 std::to_string(fields.size())));
    }
    ++report->rows_read;
    for (ImportTarget& target : *targets) {
      target.values.push_back(ReadCell(path, *line_no, header, h.delimiter, fields[target.source], target));
    }
    const double time = (*targets)[time_target].values.back();
    if (std::isfinite(previous_time) && !(time > previous_time)) {
      throw InputError(Where(path, *line_no, "time " + FormatDouble(time) + " s does not increase (previous " +
                                                 FormatDouble(previous_time) + " s)"));
    }
    previous_time = time;
  }
  if (report->rows_read < 2) throw InputError(path + ": fewer than two data rows");
}

// x_m, y_m from lat_deg, lon_deg in a local frame at the --origin, else at the first position.
void ProjectLatLon(const std::string& path, const std::vector<double>& lat, const std::vector<double>& lon,
                   const ImportOptions& options, Trajectory* traj) {
  if (traj->Has(Channel::kX) || traj->Has(Channel::kY)) {
    throw InputError(path + ": positions given twice (x_m/y_m and lat_deg/lon_deg)");
  }
  double lat0 = kNaN, lon0 = kNaN;
  if (options.origin) {
    lat0 = options.origin->first;
    lon0 = options.origin->second;
  } else {
    for (std::size_t i = 0; i < lat.size(); ++i) {
      if (std::isfinite(lat[i]) && std::isfinite(lon[i])) {
        lat0 = lat[i];
        lon0 = lon[i];
        break;
      }
    }
  }
  if (!std::isfinite(lat0)) throw InputError(path + ": no position (every lat_deg/lon_deg cell is empty)");
  const LocalFrame frame(lat0, lon0);
  std::vector<double> x(lat.size(), kNaN), y(lat.size(), kNaN);
  for (std::size_t i = 0; i < lat.size(); ++i) {
    if (!std::isfinite(lat[i]) || !std::isfinite(lon[i])) continue;
    if (std::abs(lat[i]) > 90.0) throw InputError(path + ": latitude " + FormatDouble(lat[i]) + " is not in -90..90");
    frame.ToNorthEast(lat[i], lon[i], &x[i], &y[i]);
  }
  (*traj)[Channel::kX] = x;
  (*traj)[Channel::kY] = y;
  traj->comments.push_back("origin_lat_lon_deg: " + FormatDouble(lat0) + ", " + FormatDouble(lon0));
}

// The trajectory of the imported columns: channels in SI units (psi unwrapped), other trial columns as extras,
// lat/lon projected.
Trajectory AssembleTrajectory(const std::string& path, const std::vector<ImportTarget>& targets,
                              const ImportOptions& options) {
  Trajectory traj;
  const std::vector<double>* lat = nullptr;
  const std::vector<double>* lon = nullptr;
  for (const ImportTarget& target : targets) {
    const std::string& c = target.column;
    if (c == "t_s") {
      traj.t = target.values;
    } else if (c == "weight") {
      traj.weight = target.values;
    } else if (c == "lat_deg") {
      lat = &target.values;
    } else if (c == "lon_deg") {
      lon = &target.values;
    } else {
      bool channel = false;
      for (const auto& info : ChannelTable()) {
        if (c == info.column) {
          std::vector<double> si = target.values;
          for (double& v : si) v *= info.to_si;
          if (info.channel == Channel::kPsi) si = UnwrapAngles(si);
          traj[info.channel] = si;
          channel = true;
        }
      }
      if (!channel) traj.extra.push_back({c, target.values});
    }
  }
  if ((lat == nullptr) != (lon == nullptr)) throw InputError(path + ": lat_deg and lon_deg go together (map both)");
  if (lat != nullptr) ProjectLatLon(path, *lat, *lon, options, &traj);
  return traj;
}

// Samples where the GNSS position froze (and options.freeze_margin after each) get weight 0.
void MarkGnssFreezes(const ImportOptions& options, Trajectory* traj, ImportReport* report) {
  if (!traj->Has(Channel::kX) || !traj->Has(Channel::kY)) return;
  const std::vector<bool> frozen = DetectGnssFreezes((*traj)[Channel::kX], (*traj)[Channel::kY],
                                                     options.freeze_jump_factor, options.freeze_min_jump_m,
                                                     &report->freezes);
  if (report->freezes == 0) return;
  if (traj->weight.empty()) traj->weight.assign(traj->size(), 1.0);
  for (std::size_t i = 0; i < frozen.size(); ++i) {
    if (!frozen[i]) continue;
    for (std::size_t k = i; k < frozen.size() && k <= i + static_cast<std::size_t>(options.freeze_margin); ++k) {
      traj->weight[k] = 0.0;
    }
  }
}

}  // namespace

Trajectory ImportDelimitedText(const std::string& path, const std::string& text, const ImportOptions& options,
                               ImportReport* report) {
  std::istringstream in(text);
  int line_no = 0;
  const DelimitedHeader header = ReadHeader(path, in, &line_no);
  report->format = "delimited (" + DelimiterName(header.delimiter) + ")";
  std::vector<ImportTarget> targets = MapColumns(path, header.names, options);
  ResolveUnits(path, header.names, options, &targets, report);
  ReadRows(path, header, in, &line_no, &targets, report);
  Trajectory traj = AssembleTrajectory(path, targets, options);
  MarkGnssFreezes(options, &traj, report);
  return traj;
}

// ---- the whole import ---------------------------------------------------------------------------

Trajectory ImportTrial(const std::string& path, const ImportOptions& options, ImportReport* report_out) {
  ImportReport local;
  ImportReport* report = report_out != nullptr ? report_out : &local;
  *report = ImportReport();
  report->source = path;
  const std::string text = ReadFile(path);
  report->lines_read = static_cast<int>(std::count(text.begin(), text.end(), '\n')) +
                       (!text.empty() && text.back() != '\n' ? 1 : 0);
  ImportFormat format = options.format;
  if (format == ImportFormat::kAuto) format = LooksLikeNmea(text) ? ImportFormat::kNmea : ImportFormat::kDelimited;
  Trajectory traj = format == ImportFormat::kNmea ? ImportNmeaText(path, text, options, report)
                                                  : ImportDelimitedText(path, text, options, report);
  SHIPFIT_CHECK(traj.size() >= 2);

  // The execute, in the file's time.
  if (options.execute_auto && options.execute_time) throw InputError("give --execute auto or --execute T, not both");
  if (options.execute_auto) {
    if (!traj.Has(Channel::kDelta)) {
      throw InputError(path + ": --execute auto needs the rudder angle (delta_deg), which the record does not have");
    }
    std::string how;
    const auto e = DetectExecute(traj.t, traj[Channel::kDelta], options.execute_step_deg, options.execute_window_s,
                                 options.execute_hold_s, &how);
    if (!e) {
      throw InputError(path + ": --execute auto: no sustained rudder step (|delta| rising by more than " +
                       Fmt(options.execute_step_deg, "%g") + " deg within " + Fmt(options.execute_window_s, "%g") +
                       " s and held " + Fmt(options.execute_hold_s, "%g") + " s); give --execute T");
    }
    traj.execute_time = *e;
    report->execute_method = "auto: " + how;
  } else if (options.execute_time) {
    if (!std::isfinite(*options.execute_time) || *options.execute_time < traj.t.front() ||
        *options.execute_time > traj.t.back()) {
      throw InputError(path + ": execute time " + FormatDouble(*options.execute_time) + " s is outside the record [" +
                       FormatDouble(traj.t.front()) + ", " + FormatDouble(traj.t.back()) + "] s");
    }
    traj.execute_time = *options.execute_time;
    report->execute_method = "given";
  }

  // The cut, relative to the execute (file time without one). Times stay the file's.
  if (options.from || options.to) {
    const double base = traj.execute_time.value_or(0.0);
    const double from = options.from ? base + *options.from : -std::numeric_limits<double>::infinity();
    const double to = options.to ? base + *options.to : std::numeric_limits<double>::infinity();
    if (!(from < to)) throw InputError("--from must be before --to");
    traj = CutTrajectory(traj, from, to);
    if (traj.size() < 2) {
      throw InputError(path + ": the cut [" + FormatDouble(from) + ", " + FormatDouble(to) +
                       "] s (file time) keeps fewer than two samples");
    }
    if (traj.execute_time && (*traj.execute_time < traj.t.front() || *traj.execute_time > traj.t.back())) {
      throw InputError(path + ": the execute " + FormatDouble(*traj.execute_time) + " s is outside the cut [" +
                       FormatDouble(traj.t.front()) + ", " + FormatDouble(traj.t.back()) + "] s");
    }
  }
  report->execute_time = traj.execute_time;

  // Weights: none when all 1; an error when all 0.
  if (!traj.weight.empty()) {
    report->samples_masked = static_cast<int>(std::count(traj.weight.begin(), traj.weight.end(), 0.0));
    if (std::all_of(traj.weight.begin(), traj.weight.end(), [](double w) { return w == 1.0; })) traj.weight.clear();
    if (std::all_of(traj.weight.begin(), traj.weight.end(), [](double w) { return w == 0.0; }) && !traj.weight.empty()) {
      throw InputError(path + ": every sample is masked (weight 0)");
    }
  }

  // Channels: drop the all-missing ones, report the absent and the constant ones.
  for (const auto& info : ChannelTable()) {
    std::vector<double>& v = traj[info.channel];
    if (!v.empty() && AllNaN(v)) v.clear();
    double value = 0;
    if (v.empty()) {
      report->absent_channels.push_back(info.column);
    } else if (IsConstant(v, &value)) {
      report->constant_channels.push_back(std::string(info.column) + " = " + Fmt(value / info.to_si, "%.6g"));
    }
  }
  std::vector<ExtraColumn> kept;
  for (ExtraColumn& e : traj.extra) {
    double value = 0;
    if (AllNaN(e.values)) {
      report->absent_channels.push_back(e.name + " (every value missing)");
      continue;
    }
    if (IsConstant(e.values, &value)) report->constant_channels.push_back(e.name + " = " + Fmt(value, "%.6g"));
    kept.push_back(std::move(e));
  }
  traj.extra = std::move(kept);
  for (const char* name : InputChannelColumns()) {
    if (traj.FindExtra(name) == nullptr &&
        std::find_if(report->absent_channels.begin(), report->absent_channels.end(), [&](const std::string& a) {
          return a.rfind(name, 0) == 0;
        }) == report->absent_channels.end()) {
      report->absent_channels.push_back(name);
    }
  }
  report->rows_kept = static_cast<int>(traj.size());
  report->t_first = traj.t.front();
  report->t_last = traj.t.back();
  traj.comments.insert(traj.comments.begin(), {"source: " + path, "format: " + report->format});
  traj.comments.push_back("rudder: delta_deg positive = starboard");
  if (report->freezes > 0) {
    traj.comments.push_back("gnss_freezes: " + std::to_string(report->freezes) + " (held samples weight 0)");
  }
  return traj;
}

std::string ImportReport::Text() const {
  std::string out = "import " + source + " (" + format + ")\n";
  out += "  lines read: " + std::to_string(lines_read) + ", rows read: " + std::to_string(rows_read) +
         ", rows kept: " + std::to_string(rows_kept) + " (t " + Fmt(t_first, "%.3f") + " .. " + Fmt(t_last, "%.3f") +
         " s)\n";
  out += "  empty rows skipped: " + std::to_string(empty_rows_skipped) + "\n";
  out += "  GNSS freezes: " + std::to_string(freezes) + ", samples masked (weight 0): " +
         std::to_string(samples_masked) + "\n";
  if (format == "nmea") {
    out += "  bad checksums (skipped): " + std::to_string(bad_checksums) +
           ", without checksum (accepted): " + std::to_string(missing_checksums) +
           ", invalid (skipped): " + std::to_string(invalid_sentences) +
           ", sentences not used: " + std::to_string(unused_sentences) + "\n";
    std::string s;
    for (const auto& [type, count] : sentences) s += (s.empty() ? "" : ", ") + type + " " + std::to_string(count);
    out += "  sentences read: " + (s.empty() ? std::string("none") : s) + "\n";
  }
  for (const auto& c : columns) out += "  column " + c + "\n";
  if (!unused_columns.empty()) out += "  columns not imported: " + Quoted(unused_columns) + "\n";
  out += "  constant channels: " + (constant_channels.empty() ? std::string("none") : Join(constant_channels)) + "\n";
  out += "  absent channels: " + (absent_channels.empty() ? std::string("none") : Join(absent_channels)) + "\n";
  if (execute_time) {
    out += "  execute: " + Fmt(*execute_time, "%.3f") + " s (" + execute_method + ")\n";
  } else {
    out += "  execute: none\n";
  }
  for (const auto& n : notes) out += "  note: " + n + "\n";
  return out;
}

}  // namespace shipfit
