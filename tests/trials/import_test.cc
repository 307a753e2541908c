// Delimited import: units from the column names, heading unwrap, empty rows, the execute and the
// cut, errors, and GNSS freeze detection on a synthetic record with freezes at known samples.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <random>
#include <set>
#include <string>

#include <gtest/gtest.h>

#include "shipfit/core/angles.h"
#include "shipfit/core/error.h"
#include "shipfit/core/file.h"
#include "shipfit/trials/import.h"
#include "shipfit/trials/trajectory.h"
#include "test_utilities/test_paths.h"

namespace shipfit {
namespace {

std::string Write(const std::string& dir, const std::string& name, const std::string& content) {
  const std::string path = dir + "/" + name;
  std::ofstream(path) << content;
  return path;
}

std::string ImportError(const std::string& path, const ImportOptions& options) {
  try {
    ImportReport report;
    ImportTrial(path, options, &report);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Units, FactorsAndNames) {
  EXPECT_DOUBLE_EQ(UnitFactor("ms", "s"), 1e-3);
  EXPECT_DOUBLE_EQ(UnitFactor("km", "m"), 1e3);
  EXPECT_DOUBLE_EQ(UnitFactor("rad", "deg"), 180.0 / kPi);
  EXPECT_DOUBLE_EQ(UnitFactor("kn", "m/s"), 1852.0 / 3600.0);
  EXPECT_DOUBLE_EQ(UnitFactor("rad/s", "deg/s"), 180.0 / kPi);
  EXPECT_DOUBLE_EQ(UnitFactor("rpm", "1/s"), 1.0 / 60.0);
  EXPECT_DOUBLE_EQ(UnitFactor("Hz", "1/s"), 1.0);
  EXPECT_DOUBLE_EQ(UnitFactor("rps", "1/s"), 1.0);
  EXPECT_DOUBLE_EQ(UnitFactor("deg/s", "deg/s"), 1.0);
  EXPECT_THROW(UnitFactor("furlong", "m"), InputError);
  EXPECT_THROW(UnitFactor("m", "deg"), InputError);
  EXPECT_EQ(UnitInName("x_position_mid [m]"), "m");
  EXPECT_EQ(UnitInName("t(s)"), "s");
  EXPECT_EQ(UnitInName("psi"), "");
  EXPECT_EQ(TrialColumnUnit("u_mps"), "m/s");
  const auto pairs = ParseNamePairs("t_s=t [s],psi_deg=\"psi, hat [rad]\"", "--map");
  ASSERT_EQ(pairs.size(), 2u);
  EXPECT_EQ(pairs[1].second, "psi, hat [rad]");
  EXPECT_THROW(ParseNamePairs("t_s", "--map"), InputError);
}

TEST(Unwrap, KeepsSuccessiveValuesWithinPiAndSkipsNaN) {
  const double nan = std::nan("");
  const std::vector<double> out = UnwrapAngles({3.0, -3.0, nan, -2.5, 3.1});
  EXPECT_NEAR(out[1], -3.0 + 2 * kPi, 1e-12);
  EXPECT_TRUE(std::isnan(out[2]));
  EXPECT_NEAR(out[3], -2.5 + 2 * kPi, 1e-12);
  EXPECT_NEAR(out[4], 3.1, 1e-12);
}

// A 10 Hz record with semicolons, other names and units: a turn of 870 deg with heading wrapped
// in (-pi, pi], time in ms, y in km, u in knots, r in rad/s, revolutions in rpm, trailing empty rows.
struct Record {
  std::string path;
  std::vector<double> t, psi_true_deg;
  double execute = 0.0;
};

Record WriteSemicolonRecord(const std::string& dir) {
  Record r;
  std::string text = "time [ms];x_position_mid [m];y_position_mid [km];psi_hat [rad];r [rad/s];u [kn];rudder [deg];"
                     "n [rpm];mode\n";
  const double dt = 0.1;
  const int n = 3000;
  r.execute = 100.0;
  double psi = 0.0, x = 0.0, y = 0.0;
  for (int i = 0; i < n; ++i) {
    const double t = i * dt;
    const double rate = t > r.execute ? 870.0 / (300.0 - r.execute) : 0.0;  // deg/s
    const double u = 0.3;
    const double delta = t > r.execute ? 35.0 : 2.0 * std::sin(0.3 * t);
    r.t.push_back(t);
    r.psi_true_deg.push_back(psi);
    char line[256];
    std::snprintf(line, sizeof(line), "%.0f;%.4f;%.7f;%.9f;%.9f;%.6f;%.3f;%s;run\n", t * 1000, x, y / 1000.0,
                  NormalizeAngle(DegToRad(psi)), DegToRad(rate), u / (1852.0 / 3600.0), delta,
                  i == 5 ? "" : "600");
    text += line;
    x += u * dt * std::cos(DegToRad(psi));
    y += u * dt * std::sin(DegToRad(psi));
    psi += rate * dt;
  }
  text += ";;;;;;;;\n\n;;;;;;;;\n";
  r.path = Write(dir, "record.txt", text);
  return r;
}

ImportOptions SemicolonMap() {
  ImportOptions o;
  o.map = {{"t_s", "time [ms]"},   {"x_m", "x_position_mid [m]"}, {"y_m", "y_position_mid [km]"},
           {"psi_deg", "psi_hat [rad]"}, {"r_degps", "r [rad/s]"}, {"u_mps", "u [kn]"},
           {"delta_deg", "rudder [deg]"}, {"n_rps", "n [rpm]"}};
  return o;
}

TEST(ImportDelimited, ConvertsUnitsUnwrapsHeadingAndSkipsEmptyRows) {
  const std::string dir = testing::TempDir("import_delimited");
  const Record rec = WriteSemicolonRecord(dir);
  ImportReport report;
  const Trajectory t = ImportTrial(rec.path, SemicolonMap(), &report);
  EXPECT_EQ(report.format, "delimited (';')");
  ASSERT_EQ(t.size(), rec.t.size());
  EXPECT_EQ(report.rows_read, static_cast<int>(rec.t.size()));
  EXPECT_EQ(report.empty_rows_skipped, 3);
  EXPECT_EQ(report.rows_kept, static_cast<int>(rec.t.size()));
  EXPECT_NEAR(t.t[123], 12.3, 1e-12);
  EXPECT_NEAR(t[Channel::kU][10], 0.3, 1e-6);
  EXPECT_NEAR(t[Channel::kR].back(), DegToRad(870.0 / 200.0), 1e-8);
  // The heading continuous over the whole 870 deg turn.
  double worst = 0.0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    worst = std::max(worst, std::abs(RadToDeg(t[Channel::kPsi][i]) - rec.psi_true_deg[i]));
  }
  EXPECT_LT(worst, 1e-6);
  EXPECT_GT(RadToDeg(t[Channel::kPsi].back()), 860.0);
  // y in km -> m; the empty rpm cell is a missing value; the revolutions constant, reported.
  EXPECT_GT(*std::max_element(t[Channel::kY].begin(), t[Channel::kY].end()), 5.0);
  const std::vector<double>* n = t.FindExtra("n_rps");
  ASSERT_NE(n, nullptr);
  EXPECT_DOUBLE_EQ((*n)[0], 10.0);
  EXPECT_TRUE(std::isnan((*n)[5]));
  ASSERT_EQ(report.constant_channels.size(), 2u);  // u and n
  EXPECT_NE(report.constant_channels[1].find("n_rps = 10"), std::string::npos);
  EXPECT_EQ(report.unused_columns, std::vector<std::string>{"mode"});
  EXPECT_NE(std::find(report.absent_channels.begin(), report.absent_channels.end(), "v_mps"), report.absent_channels.end());
  EXPECT_TRUE(t.weight.empty());  // no freeze in this record
  // --units overrides the name's unit.
  ImportOptions o = SemicolonMap();
  o.units = {{"u_mps", "m/s"}};
  EXPECT_NEAR(ImportTrial(rec.path, o, nullptr)[Channel::kU][10], 0.3 / (1852.0 / 3600.0), 1e-6);
  o.units = {{"u_mps", "parsecs"}};
  EXPECT_NE(ImportError(rec.path, o).find("unknown unit 'parsecs'"), std::string::npos);
}

TEST(ImportDelimited, ExecuteAutoAndCutKeepTheFileTime) {
  const std::string dir = testing::TempDir("import_execute");
  const Record rec = WriteSemicolonRecord(dir);
  ImportOptions o = SemicolonMap();
  o.execute_auto = true;
  o.from = -10.0;
  o.to = 150.0;
  ImportReport report;
  const Trajectory t = ImportTrial(rec.path, o, &report);
  ASSERT_TRUE(t.execute_time.has_value());
  EXPECT_NEAR(*t.execute_time, 100.0, 1e-9);  // the last sample before the step to 35 deg
  EXPECT_NEAR(t.t.front(), 90.0, 1e-9);
  EXPECT_NEAR(t.t.back(), 250.0, 1e-9);
  EXPECT_NE(report.execute_method.find("auto"), std::string::npos);
  // Written and read back through the trial CSV.
  const std::string out = dir + "/trial.csv";
  WriteFileAtomically(out, TrajectoryToCsv(t));
  const Trajectory back = ReadTrajectoryCsv(out);
  EXPECT_NEAR(*back.execute_time, 100.0, 1e-6);
  EXPECT_EQ(back.size(), t.size());
  EXPECT_EQ(back.Comment("format"), "delimited (';')");
}

TEST(ImportDelimited, ExecuteDetectionOnARampAndNoise) {
  std::vector<double> t, d;
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0.0, 0.3);
  for (int i = 0; i < 2000; ++i) {
    t.push_back(0.1 * i);
    const double deg = t.back() < 112.35 ? 3.0 + noise(rng) : (t.back() < 130 ? -29.5 : 0.0);
    d.push_back(DegToRad(deg));
  }
  const auto e = DetectExecute(t, d, 5.0, 2.0, 2.0, nullptr);
  ASSERT_TRUE(e.has_value());
  EXPECT_NEAR(*e, 112.3, 1e-9);
  // A short kick that does not hold is no execute.
  std::vector<double> kick(2000, 0.0);
  for (int i = 500; i < 505; ++i) kick[i] = DegToRad(20.0);
  EXPECT_FALSE(DetectExecute(t, kick, 5.0, 2.0, 2.0, nullptr).has_value());
}

TEST(ImportDelimited, ErrorsNameTheColumnOrTime) {
  const std::string dir = testing::TempDir("import_errors");
  const Record rec = WriteSemicolonRecord(dir);
  ImportOptions o = SemicolonMap();
  o.map.push_back({"v_mps", "v [m/s]"});
  const std::string absent = ImportError(rec.path, o);
  EXPECT_NE(absent.find("no column 'v [m/s]'"), std::string::npos) << absent;
  EXPECT_NE(absent.find("'psi_hat [rad]'"), std::string::npos) << absent;  // lists the file's columns
  o = SemicolonMap();
  o.execute_time = 1000.0;
  const std::string outside = ImportError(rec.path, o);
  EXPECT_NE(outside.find("execute time 1000 s is outside the record [0, 299.9"), std::string::npos) << outside;
  o = SemicolonMap();
  o.map.push_back({"yaw", "r [rad/s]"});
  EXPECT_NE(ImportError(rec.path, o).find("'yaw' is not a trial column"), std::string::npos);
  o = SemicolonMap();
  o.execute_time = 100.0;
  o.from = 10.0;
  o.to = 20.0;
  EXPECT_NE(ImportError(rec.path, o).find("outside the cut"), std::string::npos);
  const std::string bad = Write(dir, "bad.csv", "t [s],x [m]\n0,1\n0.1,abc\n");
  ImportOptions plain;
  plain.map = {{"t_s", "t [s]"}, {"x_m", "x [m]"}};
  EXPECT_NE(ImportError(bad, plain).find("bad.csv:3: column 'x [m]': 'abc' is not a finite number"), std::string::npos);
  EXPECT_NE(ImportError(bad, ImportOptions()).find("no time column"), std::string::npos);
}

// Import and the trial reader read one dialect (trajectory.h DetectDelimiter, ParseDelimitedNumber):
// a tab or ';' record with decimal commas under trial names gives the same samples either way.
TEST(ImportDelimited, ReadsTheDialectsOfTheTrialReader) {
  const std::string dir = testing::TempDir("import_dialects");
  for (const char delimiter : {'\t', ';'}) {
    std::string text = "t_s;x_m;psi_deg;u_mps\n0;0,25;1,5;7\n0,5;1,75;2;7,125\n1;3;2,5;7,25\n";
    std::replace(text.begin(), text.end(), ';', delimiter);
    const std::string path = Write(dir, delimiter == ';' ? "semicolon.csv" : "tab.tsv", text);
    EXPECT_EQ(DetectDelimiter(text.substr(0, text.find('\n'))), delimiter);
    ImportReport report;
    const Trajectory imported = ImportTrial(path, ImportOptions(), &report);
    const Trajectory read = ReadTrajectoryCsv(path);
    EXPECT_EQ(imported.t, read.t);
    EXPECT_EQ(imported[Channel::kX], read[Channel::kX]);
    EXPECT_EQ(imported[Channel::kU], read[Channel::kU]);
    EXPECT_EQ(read[Channel::kX][1], 1.75);
    EXPECT_NEAR(imported[Channel::kPsi][2], read[Channel::kPsi][2], 1e-15);  // import unwraps, in SI
  }
  double value = 0.0;
  EXPECT_TRUE(ParseDelimitedNumber("1,5", ';', &value));
  EXPECT_EQ(value, 1.5);
  EXPECT_TRUE(ParseDelimitedNumber("-2,5e3", '\t', &value));
  EXPECT_EQ(value, -2500.0);
  EXPECT_FALSE(ParseDelimitedNumber("1,5", ',', &value));
  EXPECT_FALSE(ParseDelimitedNumber("1,5,0", ';', &value));
  EXPECT_FALSE(ParseDelimitedNumber("1.000,5", ';', &value));
  EXPECT_EQ(DetectDelimiter("t_s,x_m"), ',');
  EXPECT_EQ(DetectDelimiter("t [s]   x [m]"), ' ');
}

// GNSS freezes: a 700 s, 10 Hz record of a ship accelerating from rest and turning, positions with
// 1 cm noise rounded to 1 mm; 100 holds of 1..10 repeated samples inserted at known samples.
TEST(GnssFreezes, PrecisionAndRecallOnASyntheticRecord) {
  const std::string dir = testing::TempDir("import_freezes");
  std::mt19937 rng(20240611);
  std::normal_distribution<double> noise(0.0, 0.01);
  const int n = 7000;
  const double dt = 0.1;
  std::vector<double> x(n), y(n);
  double px = 0, py = 0, psi = 0;
  for (int i = 0; i < n; ++i) {
    const double t = i * dt;
    const double speed = t < 100 ? 0.35 * t / 100 : 0.35 - 0.2 * std::min(1.0, (t - 100) / 100);
    const double rate = t > 120 ? DegToRad(3.0) : 0.0;
    x[i] = std::round((px + noise(rng)) * 1000) / 1000;
    y[i] = std::round((py + noise(rng)) * 1000) / 1000;
    px += speed * dt * std::cos(psi);
    py += speed * dt * std::sin(psi);
    psi += rate * dt;
  }
  std::set<int> truth;
  std::uniform_int_distribution<int> length(1, 10);
  int start = 300;  // from 30 s on (0.1 m/s): a hold at rest is invisible and harmless
  for (int k = 0; k < 100; ++k) {
    const int held = length(rng);
    for (int j = 1; j <= held; ++j) {
      x[start + j] = x[start];
      y[start + j] = y[start];
      truth.insert(start + j);
    }
    start += 40 + length(rng) * 2;
    ASSERT_LT(start + 12, n);
  }
  std::string text = "t [s],x [m],y [m]\n";
  char line[128];
  for (int i = 0; i < n; ++i) {
    std::snprintf(line, sizeof(line), "%.1f,%.3f,%.3f\n", i * dt, x[i], y[i]);
    text += line;
  }
  ImportOptions o;
  o.map = {{"t_s", "t [s]"}, {"x_m", "x [m]"}, {"y_m", "y [m]"}};
  ImportReport report;
  const Trajectory t = ImportTrial(Write(dir, "freezes.csv", text), o, &report);
  ASSERT_EQ(t.weight.size(), static_cast<std::size_t>(n));
  int true_positive = 0, flagged = 0;
  for (int i = 0; i < n; ++i) {
    if (t.weight[i] != 0.0) continue;
    ++flagged;
    if (truth.count(i)) ++true_positive;
  }
  const double precision = static_cast<double>(true_positive) / flagged;
  const double recall = static_cast<double>(true_positive) / static_cast<double>(truth.size());
  std::printf("GNSS freezes: %zu held samples in 100 holds; flagged %d, precision %.4f, recall %.4f, events %d\n",
              truth.size(), flagged, precision, recall, report.freezes);
  EXPECT_GE(precision, 0.95);
  EXPECT_GE(recall, 0.95);
  EXPECT_EQ(report.samples_masked, flagged);
  // The mask survives the trial CSV.
  const Trajectory back = ReadTrajectoryCsv(Write(dir, "masked.csv", TrajectoryToCsv(t)));
  EXPECT_EQ(back.weight, t.weight);
}

}  // namespace
}  // namespace shipfit
