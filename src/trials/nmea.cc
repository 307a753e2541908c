#include "shipfit/trials/nmea.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <map>
#include <sstream>

#include "shipfit/core/angles.h"
#include "shipfit/core/error.h"
#include "shipfit/core/text.h"
#include "shipfit/trials/local_frame.h"

namespace shipfit {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kKnot = 1852.0 / 3600.0;  // m/s

int HexDigit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  return -1;
}

unsigned Xor(const std::string& body) {
  unsigned sum = 0;
  for (char c : body) sum ^= static_cast<unsigned char>(c);
  return sum;
}

// One sentence read from the log.
struct Sentence {
  std::string type;                 // "GGA", "HDT", ...
  std::vector<std::string> fields;  // fields[0] is the address ("GPGGA")
  int line = 0;
  int epoch = -1;     // index of the UTC time it belongs to (-1: before the first time)
  double time = kNaN;  // [s] since the log's first time
};

bool Field(const Sentence& s, std::size_t i, double* value) {
  return i < s.fields.size() && ParseDouble(s.fields[i], value);
}
std::string FieldText(const Sentence& s, std::size_t i) { return i < s.fields.size() ? Trim(s.fields[i]) : ""; }

// "hhmmss.ss" -> seconds of the day.
bool ParseUtc(const std::string& text, double* seconds) {
  const std::string t = Trim(text);
  if (t.size() < 6) return false;
  double hh = 0, mm = 0, ss = 0;
  if (!ParseDouble(t.substr(0, 2), &hh) || !ParseDouble(t.substr(2, 2), &mm) || !ParseDouble(t.substr(4), &ss)) {
    return false;
  }
  if (hh < 0 || hh > 23 || mm < 0 || mm > 59 || ss < 0 || ss >= 61) return false;
  *seconds = hh * 3600 + mm * 60 + ss;
  return true;
}

// "ddmm.mmmm" / "dddmm.mmmm" with hemisphere -> degrees.
bool ParseLatLon(const std::string& text, const std::string& hemisphere, bool latitude, double* degrees) {
  const std::string t = Trim(text);
  const auto dot = t.find('.');
  const std::size_t int_len = dot == std::string::npos ? t.size() : dot;
  if (int_len < 3) return false;
  double deg = 0, minutes = 0;
  if (!ParseDouble(t.substr(0, int_len - 2), &deg) || !ParseDouble(t.substr(int_len - 2), &minutes)) return false;
  if (minutes < 0 || minutes >= 60 || deg < 0) return false;
  double v = deg + minutes / 60.0;
  const std::string h = Trim(hemisphere);
  if (latitude) {
    if (h == "S") {
      v = -v;
    } else if (h != "N") {
      return false;
    }
    if (v > 90 || v < -90) return false;
  } else {
    if (h == "W") {
      v = -v;
    } else if (h != "E") {
      return false;
    }
    if (v > 180 || v < -180) return false;
  }
  *degrees = v;
  return true;
}

// A time series of one quantity, sorted by time.
struct Series {
  std::vector<double> t, v;
  bool empty() const { return t.empty(); }
  void Add(double time, double value) {
    if (!std::isfinite(time) || !std::isfinite(value)) return;
    if (!t.empty() && time <= t.back()) {
      if (time == t.back()) {
        v.back() = value;  // the later sentence of the same instant wins
        return;
      }
      // Out of order (cannot happen with the epoch times): insert in place.
      const auto it = std::upper_bound(t.begin(), t.end(), time);
      const auto k = it - t.begin();
      t.insert(it, time);
      v.insert(v.begin() + k, value);
      return;
    }
    t.push_back(time);
    v.push_back(value);
  }
};

double MedianInterval(const std::vector<double>& t) {
  if (t.size() < 2) return kNaN;
  std::vector<double> d;
  for (std::size_t i = 1; i < t.size(); ++i) d.push_back(t[i] - t[i - 1]);
  std::nth_element(d.begin(), d.begin() + static_cast<std::ptrdiff_t>(d.size() / 2), d.end());
  return d[d.size() / 2];
}

// Linear interpolation, NaN outside the series or across a gap longer than max_gap.
double Interpolate(const Series& s, double time, double max_gap) {
  if (s.t.empty()) return kNaN;
  constexpr double kEps = 1e-9;
  if (time < s.t.front() - kEps || time > s.t.back() + kEps) return kNaN;
  if (s.t.size() == 1) return s.v.front();
  auto it = std::upper_bound(s.t.begin(), s.t.end(), time);
  std::size_t i = it == s.t.begin() ? 0 : static_cast<std::size_t>(it - s.t.begin()) - 1;
  if (i + 1 >= s.t.size()) i = s.t.size() - 2;
  if (std::abs(time - s.t[i]) <= kEps) return s.v[i];
  if (std::abs(time - s.t[i + 1]) <= kEps) return s.v[i + 1];
  if (s.t[i + 1] - s.t[i] > max_gap) return kNaN;
  const double w = (time - s.t[i]) / (s.t[i + 1] - s.t[i]);
  return s.v[i] + w * (s.v[i + 1] - s.v[i]);
}

double GapFor(const Series& s, const ImportOptions& options) {
  if (options.max_gap_s > 0) return options.max_gap_s;
  const double m = MedianInterval(s.t);
  return std::isfinite(m) ? 3.0 * m + 1e-9 : std::numeric_limits<double>::infinity();
}

// Angles in degrees: unwrapped for interpolation.
Series UnwrappedDegrees(const Series& s) {
  Series out = s;
  std::vector<double> rad(s.v.size());
  for (std::size_t i = 0; i < rad.size(); ++i) rad[i] = DegToRad(s.v[i]);
  rad = UnwrapAngles(rad);
  for (std::size_t i = 0; i < rad.size(); ++i) out.v[i] = RadToDeg(rad[i]);
  return out;
}

double Wrap360(double deg) {
  if (!std::isfinite(deg)) return deg;
  double w = std::fmod(deg, 360.0);
  if (w < 0) w += 360.0;
  return w;
}

// The velocity over ground (north, east) at `time` from the fixes not frozen: the derivative of a
// least-squares quadratic in time over the fixes within +-half_width. NaN with fewer than 3 fixes
// or a span shorter than half_width.
bool TrackVelocity(const std::vector<double>& t, const std::vector<double>& x, const std::vector<double>& y,
                   const std::vector<bool>& frozen, double time, double half_width, double* vn, double* ve) {
  const auto begin = std::lower_bound(t.begin(), t.end(), time - half_width - 1e-9) - t.begin();
  const auto end = std::upper_bound(t.begin(), t.end(), time + half_width + 1e-9) - t.begin();
  double s[5] = {0, 0, 0, 0, 0};  // sums of tau^k
  double bx[3] = {0, 0, 0}, by[3] = {0, 0, 0};
  int count = 0;
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (auto i = begin; i < end; ++i) {
    const auto k = static_cast<std::size_t>(i);
    if (frozen[k]) continue;
    const double tau = t[k] - time;
    double p = 1.0;
    for (int m = 0; m < 5; ++m) {
      s[m] += p;
      if (m < 3) {
        bx[m] += p * x[k];
        by[m] += p * y[k];
      }
      p *= tau;
    }
    lo = std::min(lo, tau);
    hi = std::max(hi, tau);
    ++count;
  }
  if (count < 3 || hi - lo < half_width) return false;
  // Normal equations A c = b with A_ij = s[i + j]; the derivative at tau = 0 is c[1].
  const double a[3][3] = {{s[0], s[1], s[2]}, {s[1], s[2], s[3]}, {s[2], s[3], s[4]}};
  const double det = a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) -
                     a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0]) +
                     a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]);
  if (!(std::abs(det) > 0)) return false;
  auto c1 = [&](const double b[3]) {  // Cramer's rule for the second unknown
    const double d1 = a[0][0] * (b[1] * a[2][2] - a[1][2] * b[2]) - b[0] * (a[1][0] * a[2][2] - a[1][2] * a[2][0]) +
                      a[0][2] * (a[1][0] * b[2] - b[1] * a[2][0]);
    return d1 / det;
  };
  *vn = c1(bx);
  *ve = c1(by);
  return true;
}

std::string TwoDigits(int v) {
  char buf[8];
  std::snprintf(buf, sizeof(buf), "%02d", v);
  return buf;
}

}  // namespace

NmeaChecksum CheckNmeaChecksum(const std::string& line) {
  const auto start = line.find_first_of("$!");
  if (start == std::string::npos) return NmeaChecksum::kBad;
  const auto star = line.find('*', start);
  if (star == std::string::npos) return NmeaChecksum::kMissing;
  const std::string tail = Trim(line.substr(star + 1));
  if (tail.size() != 2 || HexDigit(tail[0]) < 0 || HexDigit(tail[1]) < 0) return NmeaChecksum::kBad;
  const unsigned expected = static_cast<unsigned>(HexDigit(tail[0]) * 16 + HexDigit(tail[1]));
  return Xor(line.substr(start + 1, star - start - 1)) == expected ? NmeaChecksum::kValid : NmeaChecksum::kBad;
}

std::string NmeaSentence(const std::string& body) {
  char buf[8];
  std::snprintf(buf, sizeof(buf), "*%02X", Xor(body));
  return "$" + body + buf;
}

bool LooksLikeNmea(const std::string& text) {
  std::istringstream in(text);
  std::string line;
  int seen = 0;
  while (std::getline(in, line) && seen < 50) {
    const std::string t = Trim(line);
    if (t.empty()) continue;
    ++seen;
    if (t[0] == '$') return true;
  }
  return false;
}

namespace {

constexpr const char* kReadSentences[] = {"GGA", "RMC", "VTG", "HDT", "THS", "ROT", "RSA",
                                          "MWV", "MWD", "VBW", "RPM", "VDR"};

// Pass 1 of the import: the sentences read, each with its epoch (the last UTC time of GGA/RMC before it), and
// the counts of what was left out.
struct NmeaLog {
  std::vector<Sentence> sentences;
  std::vector<double> epochs;  // [s] since the first time, strictly increasing
  double first_time = kNaN;    // seconds of the first day
  double day_offset = 0.0;
  std::string first_date;  // ddmmyy of RMC
  int not_nmea_lines = 0, before_first_time = 0, time_backwards = 0;
};

// One line as a sentence of a type the import reads; false (counted in the report) for anything else.
bool ParseSentenceLine(const std::string& trimmed, int line_no, NmeaLog* log, ImportReport* report, Sentence* out) {
  const auto start = trimmed.find('$');
  if (start == std::string::npos) {
    ++log->not_nmea_lines;
    return false;
  }
  const NmeaChecksum check = CheckNmeaChecksum(trimmed);
  if (check == NmeaChecksum::kBad) {
    ++report->bad_checksums;
    return false;
  }
  if (check == NmeaChecksum::kMissing) ++report->missing_checksums;
  const auto star = trimmed.find('*', start);
  const std::string body = trimmed.substr(start + 1, star == std::string::npos ? std::string::npos : star - start - 1);
  Sentence& s = *out;
  s.fields = Split(body, ',');
  s.line = line_no;
  ++report->rows_read;
  const std::string address = Trim(s.fields[0]);
  if (address.size() != 5 || address[0] == 'P') {
    ++report->unused_sentences;
    return false;
  }
  s.type = address.substr(2);
  if (std::find(std::begin(kReadSentences), std::end(kReadSentences), s.type) == std::end(kReadSentences)) {
    ++report->unused_sentences;
    return false;
  }
  return true;
}

// A GGA/RMC time starts a new epoch; the day rolls over when the time falls back by more than 12 h. False for a
// time going backwards (the sentence is skipped).
bool AdvanceEpoch(const Sentence& s, NmeaLog* log, ImportReport* report) {
  double utc = 0;
  if (!ParseUtc(FieldText(s, 1), &utc)) return true;
  if (!std::isfinite(log->first_time)) {
    log->first_time = utc;
    if (s.type == "RMC") log->first_date = FieldText(s, 9);
  }
  if (log->first_date.empty() && s.type == "RMC" && log->epochs.size() <= 1) log->first_date = FieldText(s, 9);
  double time = utc + log->day_offset - log->first_time;
  if (!log->epochs.empty() && time < log->epochs.back() - 43200.0) {  // past midnight
    log->day_offset += 86400.0;
    time += 86400.0;
  }
  if (log->epochs.empty() || time > log->epochs.back() + 1e-9) {
    log->epochs.push_back(time);
  } else if (time < log->epochs.back() - 1e-9) {
    ++log->time_backwards;
    ++report->invalid_sentences;
    return false;
  }
  return true;
}

NmeaLog ReadSentences(const std::string& text, ImportReport* report) {
  NmeaLog log;
  std::istringstream in(text);
  std::string line;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    const std::string trimmed = Trim(line);
    if (trimmed.empty()) {
      ++report->empty_rows_skipped;
      continue;
    }
    Sentence s;
    if (!ParseSentenceLine(trimmed, line_no, &log, report, &s)) continue;
    if ((s.type == "GGA" || s.type == "RMC") && !AdvanceEpoch(s, &log, report)) continue;
    s.epoch = static_cast<int>(log.epochs.size()) - 1;
    if (s.epoch < 0) {
      ++log.before_first_time;
      continue;
    }
    log.sentences.push_back(std::move(s));
  }
  return log;
}

// Times: the sentences of a type that occur M > 1 times in one epoch are spread evenly over it (the last epoch
// taken as long as the median one).
void SpreadTimes(NmeaLog* log) {
  const std::vector<double>& epochs = log->epochs;
  std::vector<double> durations;
  for (std::size_t k = 1; k < epochs.size(); ++k) durations.push_back(epochs[k] - epochs[k - 1]);
  std::nth_element(durations.begin(), durations.begin() + static_cast<std::ptrdiff_t>(durations.size() / 2),
                   durations.end());
  const double typical = durations[durations.size() / 2];
  std::map<std::pair<int, std::string>, int> count, seen;
  for (const Sentence& s : log->sentences) ++count[{s.epoch, s.type}];
  for (Sentence& s : log->sentences) {
    const auto key = std::make_pair(s.epoch, s.type);
    const int m = seen[key]++;
    const int total = count[key];
    const std::size_t e = static_cast<std::size_t>(s.epoch);
    const double duration = e + 1 < epochs.size() ? epochs[e + 1] - epochs[e] : typical;
    s.time = epochs[e] + (total > 1 ? duration * m / total : 0.0);
  }
}

// A wind reading: the angle it comes from (relative to the bow, or true) and its speed.
struct Wind {
  double time, angle_deg, speed_mps;
};

// Pass 2 of the import: the raw series of every quantity, one method per sentence type. A method returns false
// for a sentence whose fields are not valid (counted as invalid).
class SentenceParser {
 public:
  SentenceParser(bool have_gga, ImportReport* report) : have_gga_(have_gga), report_(report) {}

  void Parse(const Sentence& s) {
    ++report_->sentences[s.type];
    bool valid = true;
    if (s.type == "GGA" || (s.type == "RMC" && !have_gga_)) {
      valid = Fix(s);
    } else if (s.type == "HDT" || s.type == "THS") {
      valid = Heading(s);
    } else if (s.type == "ROT") {
      valid = RateOfTurn(s);
    } else if (s.type == "RSA") {
      valid = Rudder(s);
    } else if (s.type == "VTG") {
      valid = CourseOverGround(s);
    } else if (s.type == "VBW") {
      valid = GroundSpeeds(s);
    } else if (s.type == "RPM") {
      valid = Revolutions(s);
    } else if (s.type == "VDR") {
      valid = Current(s);
    } else if (s.type == "MWD") {
      valid = WindDirection(s);
    } else if (s.type == "MWV") {
      valid = WindSpeedAngle(s);
    }
    if (!valid) ++report_->invalid_sentences;
  }

  std::vector<double> fix_t, fix_lat, fix_lon;
  Series heading_deg, rot_degps, rudder_deg, vtg_n, vtg_e, vbw_u, vbw_v, rpm_rps, current_speed, current_dir;
  Series mwd_speed, mwd_dir;
  std::vector<Wind> wind_relative, wind_theoretical;
  std::string rpm_shaft;
  bool several_shafts = false;

 private:
  // GGA (quality > 0), or RMC (status A) when the log has no GGA.
  bool Fix(const Sentence& s) {
    double a = 0, b = 0;
    const bool gga = s.type == "GGA";
    double quality = 0;
    const bool valid = gga ? (Field(s, 6, &quality) && quality > 0) : FieldText(s, 2) == "A";
    const std::size_t f = gga ? 2 : 3;
    if (!valid || !ParseLatLon(FieldText(s, f), FieldText(s, f + 1), true, &a) ||
        !ParseLatLon(FieldText(s, f + 2), FieldText(s, f + 3), false, &b)) {
      return false;
    }
    if (!fix_t.empty() && s.time <= fix_t.back()) return true;  // a second fix of the same instant
    fix_t.push_back(s.time);
    fix_lat.push_back(a);
    fix_lon.push_back(b);
    return true;
  }

  bool Heading(const Sentence& s) {
    double a = 0;
    if (!Field(s, 1, &a) || (s.type == "THS" && FieldText(s, 2) == "V")) return false;
    heading_deg.Add(s.time, a);
    return true;
  }

  bool RateOfTurn(const Sentence& s) {
    double a = 0;
    if (!Field(s, 1, &a) || FieldText(s, 2) != "A") return false;
    rot_degps.Add(s.time, a / 60.0);  // deg/min, "-" = bow turns to port
    return true;
  }

  bool Rudder(const Sentence& s) {
    double a = 0, b = 0;
    const bool starboard = Field(s, 1, &a) && FieldText(s, 2) == "A";
    const bool port = Field(s, 3, &b) && FieldText(s, 4) == "A";
    if (!starboard && !port) return false;
    // "-" = turn to port, so + = starboard as shipfit's delta; twin rudders averaged.
    rudder_deg.Add(s.time, starboard && port ? 0.5 * (a + b) : (starboard ? a : b));
    return true;
  }

  // Speed over ground in knots (else km/h); the course may be empty when the ship is at rest.
  bool CourseOverGround(const Sentence& s) {
    double sog = 0;
    const std::string mode = FieldText(s, 9);
    if (mode == "N") return false;
    if (Field(s, 5, &sog)) {
      sog *= kKnot;
    } else if (Field(s, 7, &sog)) {
      sog /= 3.6;
    } else {
      return false;
    }
    double cog = 0;
    if (!Field(s, 1, &cog)) {
      if (sog != 0.0) return false;
    }
    vtg_n.Add(s.time, sog * std::cos(DegToRad(cog)));
    vtg_e.Add(s.time, sog * std::sin(DegToRad(cog)));
    return true;
  }

  bool GroundSpeeds(const Sentence& s) {
    double a = 0, b = 0;
    if (!Field(s, 4, &a) || !Field(s, 5, &b) || FieldText(s, 6) != "A") return false;
    vbw_u.Add(s.time, a * kKnot);
    vbw_v.Add(s.time, b * kKnot);  // transverse ground speed, "-" = port
    return true;
  }

  // Only the first shaft seen is imported.
  bool Revolutions(const Sentence& s) {
    double a = 0;
    const std::string shaft = FieldText(s, 1) + FieldText(s, 2);
    if (!Field(s, 3, &a) || FieldText(s, 5) != "A") return false;
    if (rpm_shaft.empty()) rpm_shaft = shaft;
    if (shaft != rpm_shaft) {
      several_shafts = true;
      return true;
    }
    rpm_rps.Add(s.time, a / 60.0);
    return true;
  }

  bool Current(const Sentence& s) {
    double a = 0, b = 0;
    if (!Field(s, 1, &a) || !Field(s, 5, &b)) return false;
    current_dir.Add(s.time, a);
    current_speed.Add(s.time, b * kKnot);
    return true;
  }

  // MWD: true direction, speed in m/s (else knots).
  bool WindDirection(const Sentence& s) {
    double a = 0, speed = 0;
    if (!Field(s, 1, &a)) return false;
    if (Field(s, 7, &speed)) {
    } else if (Field(s, 5, &speed)) {
      speed *= kKnot;
    } else {
      return false;
    }
    mwd_dir.Add(s.time, a);
    mwd_speed.Add(s.time, speed);
    return true;
  }

  // MWV: relative (R) or theoretical (T) angle from the bow, speed in km/h, knots, statute mph or m/s.
  bool WindSpeedAngle(const Sentence& s) {
    double a = 0, speed = 0;
    const std::string reference = FieldText(s, 2), unit = FieldText(s, 4);
    if (!Field(s, 1, &a) || !Field(s, 3, &speed) || FieldText(s, 5) != "A" || (reference != "R" && reference != "T")) {
      return false;
    }
    if (unit == "K") {
      speed /= 3.6;
    } else if (unit == "N") {
      speed *= kKnot;
    } else if (unit == "S") {
      speed *= 0.44704;
    } else if (unit != "M") {
      return false;
    }
    (reference == "R" ? wind_relative : wind_theoretical).push_back({s.time, a, speed});
    return true;
  }

  bool have_gga_;
  ImportReport* report_;
};

// The fixes in the local frame (at --origin, else at the first fix), with the GNSS freezes on the raw fixes.
struct LocalFixes {
  double lat0 = kNaN, lon0 = kNaN;
  std::vector<double> fx, fy;  // north, east
  std::vector<bool> frozen;
};

LocalFixes ProjectFixes(const SentenceParser& raw, const ImportOptions& options, ImportReport* report) {
  LocalFixes out;
  out.lat0 = raw.fix_lat.front(), out.lon0 = raw.fix_lon.front();
  if (options.origin) {
    out.lat0 = options.origin->first;
    out.lon0 = options.origin->second;
  }
  const LocalFrame frame(out.lat0, out.lon0);
  const std::vector<double>& fix_t = raw.fix_t;
  out.fx.resize(fix_t.size());
  out.fy.resize(fix_t.size());
  for (std::size_t i = 0; i < fix_t.size(); ++i) {
    frame.ToNorthEast(raw.fix_lat[i], raw.fix_lon[i], &out.fx[i], &out.fy[i]);
  }
  out.frozen = DetectGnssFreezes(out.fx, out.fy, options.freeze_jump_factor, options.freeze_min_jump_m,
                                 &report->freezes);
  return out;
}

// The output grid from the first to the last fix at --rate, else at the fixes' median interval (to the ms).
std::vector<double> NmeaGrid(const std::string& path, const std::vector<double>& fix_t, const ImportOptions& options,
                             double* dt_out) {
  double dt = 0.0;
  if (options.rate_hz > 0) {
    dt = 1.0 / options.rate_hz;
  } else {
    dt = std::round(MedianInterval(fix_t) * 1e3) / 1e3;
    if (!(dt > 0)) dt = MedianInterval(fix_t);
  }
  std::vector<double> grid;
  for (long k = 0;; ++k) {
    // Rounded to the nanosecond, so that 600 x 0.1 s is 60 s and grid points hit their fixes.
    const double time = std::round((fix_t.front() + static_cast<double>(k) * dt) * 1e9) / 1e9;
    if (time > fix_t.back() + 1e-9) break;
    grid.push_back(time);
  }
  if (grid.size() < 2) throw InputError(path + ": the fixes span less than one sample at the rate asked");
  *dt_out = dt;
  return grid;
}

// x, y on the grid, interpolated between fixes not further apart than the gap; samples from frozen fixes (and
// --freeze-margin after them) get weight 0.
void GridPositions(const std::vector<double>& fix_t, const LocalFixes& fixes, const ImportOptions& options,
                   Trajectory* traj) {
  const std::vector<double>& grid = traj->t;
  const std::size_t n = grid.size();
  traj->weight.assign(n, 1.0);
  const double fix_gap = options.max_gap_s > 0 ? options.max_gap_s : 3.0 * MedianInterval(fix_t) + 1e-9;
  const std::vector<double>& fx = fixes.fx;
  const std::vector<double>& fy = fixes.fy;
  const std::vector<bool>& frozen = fixes.frozen;
  std::vector<double> x(n, kNaN), y(n, kNaN);
  for (std::size_t k = 0; k < n; ++k) {
    const double time = grid[k];
    auto it = std::upper_bound(fix_t.begin(), fix_t.end(), time + 1e-9);
    if (it == fix_t.begin()) continue;
    const std::size_t i = static_cast<std::size_t>(it - fix_t.begin()) - 1;
    if (std::abs(time - fix_t[i]) <= 1e-9) {
      x[k] = fx[i];
      y[k] = fy[i];
      if (frozen[i]) traj->weight[k] = 0.0;
      continue;
    }
    if (i + 1 >= fix_t.size() || fix_t[i + 1] - fix_t[i] > fix_gap) continue;
    const double w = (time - fix_t[i]) / (fix_t[i + 1] - fix_t[i]);
    x[k] = fx[i] + w * (fx[i + 1] - fx[i]);
    y[k] = fy[i] + w * (fy[i + 1] - fy[i]);
    if (frozen[i] || frozen[i + 1]) traj->weight[k] = 0.0;
  }
  if (options.freeze_margin > 0) {
    const std::vector<double> w = traj->weight;
    for (std::size_t k = 0; k < n; ++k) {
      if (w[k] != 0.0) continue;
      for (std::size_t j = k; j < n && j <= k + static_cast<std::size_t>(options.freeze_margin); ++j) {
        traj->weight[j] = 0.0;
      }
    }
  }
  (*traj)[Channel::kX] = x;
  (*traj)[Channel::kY] = y;
}

// The heading and the ship's velocity over ground (north, east) at any time, from the source --velocity chose:
// the fixes ("track"), VTG, or VBW rotated by the heading.
class Kinematics {
 public:
  Kinematics(const std::string& path, const SentenceParser& raw, const LocalFixes& fixes, const ImportOptions& options)
      : raw_(raw), fixes_(fixes), options_(options), heading_(UnwrappedDegrees(raw.heading_deg)) {
    heading_gap_ = GapFor(heading_, options);
    velocity_ = options.velocity;
    if (velocity_ != "auto" && velocity_ != "track" && velocity_ != "vtg" && velocity_ != "vbw") {
      throw InputError("--velocity '" + velocity_ + "': expected auto, track, vtg or vbw");
    }
    if (velocity_ == "auto") velocity_ = raw.vbw_u.empty() ? "track" : "vbw";
    if (velocity_ == "vbw" && raw.vbw_u.empty()) {
      throw InputError(path + ": --velocity vbw: the log has no valid VBW sentence");
    }
    if (velocity_ == "vtg" && raw.vtg_n.empty()) {
      throw InputError(path + ": --velocity vtg: the log has no valid VTG sentence");
    }
    vbw_gap_ = GapFor(raw.vbw_u, options), vtg_gap_ = GapFor(raw.vtg_n, options);
  }

  bool has_heading() const { return !heading_.empty(); }
  const std::string& velocity() const { return velocity_; }
  double HeadingAt(double time) const { return Interpolate(heading_, time, heading_gap_); }
  double VbwU(double time) const { return Interpolate(raw_.vbw_u, time, vbw_gap_); }
  double VbwV(double time) const { return Interpolate(raw_.vbw_v, time, vbw_gap_); }

  bool GroundVelocity(double time, double* vn, double* ve) const {
    if (velocity_ == "track") {
      return TrackVelocity(raw_.fix_t, fixes_.fx, fixes_.fy, fixes_.frozen, time, options_.smoothing_s, vn, ve);
    }
    if (velocity_ == "vtg") {
      *vn = Interpolate(raw_.vtg_n, time, vtg_gap_);
      *ve = Interpolate(raw_.vtg_e, time, vtg_gap_);
      return std::isfinite(*vn) && std::isfinite(*ve);
    }
    const double u = VbwU(time), v = VbwV(time);
    const double psi = DegToRad(HeadingAt(time));
    *vn = u * std::cos(psi) - v * std::sin(psi);
    *ve = u * std::sin(psi) + v * std::cos(psi);
    return std::isfinite(*vn) && std::isfinite(*ve);
  }

 private:
  const SentenceParser& raw_;
  const LocalFixes& fixes_;
  const ImportOptions& options_;
  const Series heading_;
  double heading_gap_ = 0.0, vbw_gap_ = 0.0, vtg_gap_ = 0.0;
  std::string velocity_;
};

// psi, u and v on the grid (u, v in body axes), or a note when the log has no heading.
void GridHeadingAndVelocity(const Kinematics& kin, const ImportOptions& options, Trajectory* traj,
                            ImportReport* report) {
  if (!kin.has_heading()) {
    report->notes.push_back("no heading (HDT/THS): psi, u and v are absent");
    return;
  }
  const std::vector<double>& grid = traj->t;
  const std::size_t n = grid.size();
  const std::string& velocity = kin.velocity();
  std::vector<double> psi(n), u(n, kNaN), v(n, kNaN);
  for (std::size_t k = 0; k < n; ++k) {
    psi[k] = DegToRad(kin.HeadingAt(grid[k]));
    if (velocity == "vbw") {
      u[k] = kin.VbwU(grid[k]);
      v[k] = kin.VbwV(grid[k]);
      continue;
    }
    double vn = 0, ve = 0;
    if (kin.GroundVelocity(grid[k], &vn, &ve) && std::isfinite(psi[k])) {
      u[k] = vn * std::cos(psi[k]) + ve * std::sin(psi[k]);
      v[k] = -vn * std::sin(psi[k]) + ve * std::cos(psi[k]);
    }
  }
  (*traj)[Channel::kPsi] = psi;
  (*traj)[Channel::kU] = u;
  (*traj)[Channel::kV] = v;
  std::string source = "VBW ground speeds";
  if (velocity == "track") {
    source = "from the fixes (local quadratic over +-" + FormatDouble(options.smoothing_s) +
             " s, frozen fixes left out), rotated by the heading";
  } else if (velocity == "vtg") {
    source = "VTG speed and course over ground, rotated by the heading";
  }
  traj->comments.push_back("velocity: " + source);
}

// A series interpolated onto the grid (NaN across its gaps) and scaled.
std::vector<double> Resample(const Series& s, const std::vector<double>& grid, const ImportOptions& options,
                             double scale) {
  std::vector<double> out(grid.size(), kNaN);
  const double gap = GapFor(s, options);
  for (std::size_t k = 0; k < grid.size(); ++k) out[k] = Interpolate(s, grid[k], gap) * scale;
  return out;
}

// A direction in degrees onto the grid: interpolated unwrapped, then wrapped to [0, 360).
std::vector<double> ResampleDirection(const Series& s, const std::vector<double>& grid, const ImportOptions& options) {
  const Series unwrapped = UnwrappedDegrees(s);
  std::vector<double> out = Resample(unwrapped, grid, options, 1.0);
  for (double& d : out) d = Wrap360(d);
  return out;
}

// The true wind over ground, from the best source: relative MWV (converted with the heading and the velocity
// over ground), else MWD, else true MWV (angle from the bow plus the heading). Returns the source, empty for none.
std::string TrueWind(const SentenceParser& raw, const Kinematics& kin, Series* wind_speed, Series* wind_dir,
                     ImportReport* report) {
  std::string wind_from;
  if (!raw.wind_relative.empty() && kin.has_heading()) {
    int skipped = 0;
    for (const Wind& w : raw.wind_relative) {
      double vn = 0, ve = 0;
      const double psi = DegToRad(kin.HeadingAt(w.time));
      if (!std::isfinite(psi) || !kin.GroundVelocity(w.time, &vn, &ve)) {
        ++skipped;
        continue;
      }
      // Apparent wind (air relative to the ship) in body axes, from the bow angle it comes from.
      const double ua = -w.speed_mps * std::cos(DegToRad(w.angle_deg));
      const double va = -w.speed_mps * std::sin(DegToRad(w.angle_deg));
      const double wn = std::cos(psi) * ua - std::sin(psi) * va + vn;
      const double we = std::sin(psi) * ua + std::cos(psi) * va + ve;
      wind_speed->Add(w.time, std::hypot(wn, we));
      wind_dir->Add(w.time, Wrap360(RadToDeg(std::atan2(-we, -wn))));
    }
    wind_from = "MWV relative, converted to true over ground with the heading and the velocity over ground";
    if (skipped > 0) {
      report->notes.push_back(std::to_string(skipped) +
                              " relative-wind sentences without heading or velocity at their time left out");
    }
  }
  if (wind_speed->empty() && !raw.mwd_speed.empty()) {
    *wind_speed = raw.mwd_speed;
    *wind_dir = raw.mwd_dir;
    wind_from = "MWD";
  }
  if (wind_speed->empty() && !raw.wind_theoretical.empty()) {
    if (!kin.has_heading()) {
      report->notes.push_back("MWV true wind angles need a heading: wind not imported");
    } else {
      for (const Wind& w : raw.wind_theoretical) {
        const double psi_deg = kin.HeadingAt(w.time);
        if (!std::isfinite(psi_deg)) continue;
        wind_speed->Add(w.time, w.speed_mps);
        wind_dir->Add(w.time, Wrap360(psi_deg + w.angle_deg));
      }
      wind_from = "MWV true (angle from the bow plus heading; speed as the instrument gives it)";
    }
  }
  if (!raw.wind_relative.empty() && !kin.has_heading()) {
    report->notes.push_back("MWV relative wind needs a heading: not converted");
  }
  return wind_from;
}

// r, delta, n, wind and current on the grid, for those the log has.
void GridOtherChannels(const SentenceParser& raw, const Kinematics& kin, const ImportOptions& options,
                       Trajectory* traj, ImportReport* report) {
  const std::vector<double>& grid = traj->t;
  if (!raw.rot_degps.empty()) (*traj)[Channel::kR] = Resample(raw.rot_degps, grid, options, kDegToRad);
  if (!raw.rudder_deg.empty()) (*traj)[Channel::kDelta] = Resample(raw.rudder_deg, grid, options, kDegToRad);
  if (!raw.rpm_rps.empty()) traj->extra.push_back({"n_rps", Resample(raw.rpm_rps, grid, options, 1.0)});
  if (raw.several_shafts) {
    report->notes.push_back("RPM of several shafts: only shaft " + raw.rpm_shaft + " is imported");
  }
  Series wind_speed, wind_dir;
  const std::string wind_from = TrueWind(raw, kin, &wind_speed, &wind_dir, report);
  if (!wind_speed.empty()) {
    traj->extra.push_back({"wind_true_mps", Resample(wind_speed, grid, options, 1.0)});
    traj->extra.push_back({"wind_true_dir_deg", ResampleDirection(wind_dir, grid, options)});
    traj->comments.push_back("wind: " + wind_from);
  }
  if (!raw.current_speed.empty()) {
    traj->extra.push_back({"current_mps", Resample(raw.current_speed, grid, options, 1.0)});
    traj->extra.push_back({"current_dir_deg", ResampleDirection(raw.current_dir, grid, options)});
  }
}

// The comments that tie the record to the log (UTC of t = 0, origin, rate) and the notes on what was left out.
void AddLogComments(const NmeaLog& log, const LocalFixes& fixes, double dt, Trajectory* traj, ImportReport* report) {
  const double t0 = log.first_time;
  const int hh = static_cast<int>(t0 / 3600), mm = static_cast<int>((t0 - hh * 3600) / 60);
  char sec[16];
  std::snprintf(sec, sizeof(sec), "%06.3f", t0 - hh * 3600 - mm * 60);
  std::string utc = TwoDigits(hh) + ":" + TwoDigits(mm) + ":" + sec;
  const std::string& first_date = log.first_date;
  if (first_date.size() == 6) {
    utc = "20" + first_date.substr(4, 2) + "-" + first_date.substr(2, 2) + "-" + first_date.substr(0, 2) + " " + utc;
  }
  traj->comments.push_back("utc_at_t0: " + utc + " (t_s = seconds since the log's first GGA/RMC time)");
  traj->comments.push_back("origin_lat_lon_deg: " + FormatDouble(fixes.lat0) + ", " + FormatDouble(fixes.lon0));
  traj->comments.push_back("rate_hz: " + FormatDouble(1.0 / dt));
  if (log.not_nmea_lines > 0) {
    report->notes.push_back(std::to_string(log.not_nmea_lines) + " lines without a '$' sentence ignored");
  }
  if (log.before_first_time > 0) {
    report->notes.push_back(std::to_string(log.before_first_time) + " sentences before the first UTC time left out");
  }
  if (log.time_backwards > 0) {
    report->notes.push_back(std::to_string(log.time_backwards) + " GGA/RMC times going backwards skipped");
  }
}

}  // namespace

Trajectory ImportNmeaText(const std::string& path, const std::string& text, const ImportOptions& options,
                          ImportReport* report) {
  report->format = "nmea";
  NmeaLog log = ReadSentences(text, report);
  if (log.epochs.size() < 2) {
    throw InputError(path + ": fewer than two UTC times (GGA or RMC sentences with a time) in the NMEA log");
  }
  SpreadTimes(&log);

  const bool have_gga =
      std::any_of(log.sentences.begin(), log.sentences.end(), [](const Sentence& s) { return s.type == "GGA"; });
  SentenceParser raw(have_gga, report);
  for (const Sentence& s : log.sentences) raw.Parse(s);
  if (raw.fix_t.size() < 2) {
    throw InputError(path + ": fewer than two valid position fixes (GGA or RMC) in the NMEA log");
  }

  const LocalFixes fixes = ProjectFixes(raw, options, report);
  double dt = 0.0;
  Trajectory traj;
  traj.t = NmeaGrid(path, raw.fix_t, options, &dt);
  GridPositions(raw.fix_t, fixes, options, &traj);
  const Kinematics kin(path, raw, fixes, options);
  GridHeadingAndVelocity(kin, options, &traj, report);
  GridOtherChannels(raw, kin, options, &traj, report);
  AddLogComments(log, fixes, dt, &traj, report);
  return traj;
}

}  // namespace shipfit
