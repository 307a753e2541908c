// The command-line side of issue 20 ("Standard files and a newcomer's path"): every reader of
// trials, runs and rudder tables reads the dialects `shipfit import` reads; help and the command
// list; the closest coefficient name; the `# command:` line re-runs as written; bad input that used
// to get through.
#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "shipfit/core/file.h"
#include "test_utilities/run_shipfit.h"
#include "test_utilities/test_paths.h"

namespace shipfit {
namespace {

namespace fs = std::filesystem;

using Result = testing::ShipfitResult;
Result Shipfit(const std::string& args, const std::string& dir, const std::string& tag = "run") {
  return testing::RunShipfit(args, dir, tag);
}

void Write(const std::string& path, const std::string& content) { std::ofstream(path) << content; }

// The trial CSV `text` in the European dialect: ';' between cells, a decimal comma; comments kept.
std::string Semicolons(const std::string& text) {
  std::string out, line;
  std::size_t begin = 0;
  while (begin < text.size()) {
    const std::size_t end = std::min(text.find('\n', begin), text.size());
    line = text.substr(begin, end - begin);
    if (line.empty() || line[0] != '#') {
      std::replace(line.begin(), line.end(), ',', ';');
      std::replace(line.begin(), line.end(), '.', ',');
    }
    out += line + "\n";
    begin = end + 1;
  }
  return out;
}

// The text of `file` with every occurrence of `from` replaced by `to`.
std::string Replaced(std::string text, const std::string& from, const std::string& to) {
  for (std::size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size())) {
    text.replace(at, from.size(), to);
  }
  return text;
}

TEST(NewcomerCli, CharacteristicsOfASemicolonDecimalCommaTrialEqualThoseOfTheCommaFile) {
  const std::string dir = testing::TempDir("newcomer_dialect");
  const std::string comma = testing::SourcePath("trials/mariner/turn35.csv");
  const std::string semicolon = dir + "/turn35_semicolon.csv";
  Write(semicolon, Semicolons(ReadFile(comma)));
  ASSERT_NE(ReadFile(semicolon).find("\n0,000000;"), std::string::npos);
  const std::string common = " --manoeuvre turn:35 --ship coefficients/mariner.xml --summary ";
  const Result a = Shipfit("characteristics --trial " + comma + common + dir + "/comma.json", dir, "comma");
  const Result b = Shipfit("characteristics --trial " + semicolon + common + dir + "/semicolon.json", dir, "semicolon");
  ASSERT_EQ(a.code, 0) << a.err;
  ASSERT_EQ(b.code, 0) << b.err;
  EXPECT_EQ(Replaced(ReadFile(dir + "/semicolon.json"), semicolon, comma), ReadFile(dir + "/comma.json"));
  EXPECT_EQ(Replaced(b.out, semicolon, comma), a.out);

  // A rudder table in the dialect drives the same run.
  Write(dir + "/rudder_comma.csv", "t_s,delta_deg\n0,0\n10,15.5\n100,15.5\n");
  Write(dir + "/rudder_tab.csv", "t_s\tdelta_deg\n0\t0\n10\t15,5\n100\t15,5\n");
  for (const char* table : {"comma", "tab"}) {
    const Result r = Shipfit("simulate --ship coefficients/mariner.xml --manoeuvre rudder:" + dir + "/rudder_" + table +
                                 ".csv --out " + dir + "/run_" + table + ".csv",
                             dir, table);
    ASSERT_EQ(r.code, 0) << r.err;
  }
  const auto data = [](const std::string& path) {
    const std::string text = ReadFile(path);
    return text.substr(text.find("\nt_s,"));
  };
  EXPECT_EQ(data(dir + "/run_tab.csv"), data(dir + "/run_comma.csv"));

  // An error in the dialect names the file and line.
  std::string bad = Semicolons(ReadFile(comma));
  bad.insert(bad.find("\n0,000000;") + 1, "0,000000;1,2,3;");
  Write(dir + "/bad.csv", bad);
  const Result r = Shipfit("characteristics --trial " + dir + "/bad.csv" + common + dir + "/never.json", dir, "bad");
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.err.find("bad.csv:"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir + "/never.json"));
}

// The commands `shipfit --help` lists (the lines under "Subcommands:").
std::vector<std::string> ListedCommands(const std::string& help) {
  std::vector<std::string> names;
  std::istringstream in(help.substr(help.find("Subcommands:")));
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line) && line.size() > 2 && line[0] == ' ') {
    std::istringstream words(line);
    std::string name;
    words >> name;
    names.push_back(name);
  }
  return names;
}

TEST(NewcomerCli, HelpCommandEqualsCommandHelpAndNoCommandListsThem) {
  const std::string dir = testing::TempDir("newcomer_help");
  const Result help = Shipfit("--help", dir, "help");
  ASSERT_EQ(help.code, 0) << help.err;
  const Result none = Shipfit("", dir, "none");
  EXPECT_EQ(none.code, 0) << none.err;
  EXPECT_EQ(none.out, help.out);
  EXPECT_EQ(none.err, "");
  const Result list = Shipfit("help", dir, "list");
  EXPECT_EQ(list.code, 0) << list.err;
  EXPECT_EQ(list.out, help.out);
  const std::vector<std::string> commands = ListedCommands(help.out);
  ASSERT_GE(commands.size(), 15u) << help.out;
  for (const char* expected : {"simulate", "fit", "characteristics", "import", "report", "help"}) {
    EXPECT_NE(std::find(commands.begin(), commands.end(), expected), commands.end()) << expected;
  }
  for (const std::string& command : commands) {
    const Result a = Shipfit("help " + command, dir, "a");
    const Result b = Shipfit(command + " --help", dir, "b");
    EXPECT_EQ(a.code, 0) << command << ": " << a.err;
    EXPECT_EQ(b.code, 0) << command << ": " << b.err;
    EXPECT_EQ(a.out, b.out) << command;
    EXPECT_NE(a.out.find("Usage:"), std::string::npos) << command;
  }
  const Result unknown = Shipfit("help fitt", dir, "unknown");
  EXPECT_NE(unknown.code, 0);
  EXPECT_NE(unknown.err.find("fitt not in {simulate,"), std::string::npos) << unknown.err;
}

TEST(NewcomerCli, AnUnknownCoefficientNameGetsTheClosestAndTheSetsNames) {
  const std::string dir = testing::TempDir("newcomer_names");
  const Result r = Shipfit("fit --ship coefficients/mariner.xml --trial trials/mariner/turn35.csv --free Yv,Nrr --out " +
                               dir + "/never.xml",
                           dir);
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("--free: coefficient 'Nrr' is not in set 'chislett1965-nonlinear' of ship 'mariner' "
                       "(coefficients/mariner.xml); did you mean Nr? (the set has Xudot, Yvdot, "),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find(", Y0uu or N0uu)\n"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir + "/never.xml"));
  // No close name: the list alone.
  const Result far = Shipfit("sensitivity --ship coefficients/mariner.xml --manoeuvre turn:35 --coefficients Qqqq "
                             "--out " + dir + "/never.json",
                             dir, "far");
  EXPECT_NE(far.code, 0);
  EXPECT_NE(far.err.find("'Qqqq' is not in set 'chislett1965-nonlinear' of ship 'mariner' (coefficients/mariner.xml) "
                         "(the set has Xudot, "),
            std::string::npos)
      << far.err;
}

// The line "# KEY: ..." of a CSV's comments, without "# KEY: " ("" when there is none).
std::string CommentLine(const std::string& text, const std::string& key) {
  const std::string prefix = "# " + key + ": ";
  const std::size_t at = text.find("\n" + prefix);
  if (at == std::string::npos) return "";
  const std::size_t begin = at + 1 + prefix.size();
  return text.substr(begin, text.find('\n', begin) - begin);
}

TEST(NewcomerCli, TheCommandLineOfAnOutputRunsAgainAsWritten) {
  const std::string dir = testing::TempDir("newcomer_command");
  // Source columns with blanks, quotes, $ and ; in their names (a tab-separated record).
  std::string record = "time [s]\theading (deg)\tx's pos [m]\ty $pos; [m]\trudder [deg]\n";
  for (int i = 0; i < 20; ++i) {
    record += std::to_string(i) + "\t" + std::to_string(0.5 * i) + "\t" + std::to_string(3.0 * i) + "\t" +
              std::to_string(0.1 * i) + "\t" + (i < 5 ? "0" : "20") + "\n";
  }
  Write(dir + "/record.tsv", record);
  const Result r = Shipfit("import --in " + dir + "/record.tsv --map \"t_s=time [s],psi_deg=heading (deg),"
                           "x_m=x's pos [m],y_m=y \\$pos; [m],delta_deg=rudder [deg]\" --from 2 --out " +
                               dir + "/first.csv",
                           dir);
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string first = ReadFile(dir + "/first.csv");
  const std::string command = CommentLine(first, "command");
  EXPECT_NE(command.find(" --map 't_s=time [s],psi_deg=heading (deg),x_m=x'\\''s pos [m],y_m=y $pos; [m],"
                         "delta_deg=rudder [deg]' --from 2 --out "),
            std::string::npos)
      << command;
  // Pasted into bash (with another output), the command line writes the same file.
  const std::string rerun = Replaced(command, dir + "/first.csv", dir + "/second.csv");
  ASSERT_NE(rerun, command);
  Write(dir + "/rerun.txt", rerun);
  const std::string shell = "cd \"" + testing::SourcePath("") + "\" && bash -c \"$(cat '" + dir + "/rerun.txt')\" > '" +
                            dir + "/rerun.stdout' 2> '" + dir + "/rerun.stderr'";
  ASSERT_EQ(std::system(shell.c_str()), 0) << ReadFile(dir + "/rerun.stderr");
  const std::string second = ReadFile(dir + "/second.csv");
  EXPECT_EQ(CommentLine(second, "command"), rerun);
  EXPECT_EQ(Replaced(second, dir + "/second.csv", dir + "/first.csv"), first);
}

// A copy of trials/mariner/turn35.csv with the cell of `column` in data row `row` (from 1) set to `value`;
// the line number of that row in the file.
int WriteWithCell(const std::string& path, const std::string& column, int row, const std::string& value) {
  std::istringstream in(ReadFile(testing::SourcePath("trials/mariner/turn35.csv")));
  std::string out, line;
  int line_no = 0, data_row = -1, target_line = 0;
  std::size_t column_index = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (line[0] != '#' && data_row < 0) {
      const std::string header = "," + line + ",";
      const std::size_t at = header.find("," + column + ",");
      column_index = static_cast<std::size_t>(std::count(header.begin(), header.begin() + static_cast<long>(at), ','));
      data_row = 0;
    } else if (line[0] != '#' && ++data_row == row) {
      std::vector<std::string> cells;
      std::istringstream fields(line);
      std::string cell;
      while (std::getline(fields, cell, ',')) cells.push_back(cell);
      cells[column_index] = value;
      line.clear();
      for (std::size_t k = 0; k < cells.size(); ++k) line += (k ? "," : "") + cells[k];
      target_line = line_no;
    }
    out += line + "\n";
  }
  Write(path, out);
  return target_line;
}

TEST(NewcomerCli, ImplausiblePositionsAndSpeedsAreRefusedByEveryCommand) {
  const std::string dir = testing::TempDir("newcomer_implausible");
  const int line = WriteWithCell(dir + "/far.csv", "x_m", 100, "1e300");
  const int fast_line = WriteWithCell(dir + "/fast.csv", "u_mps", 7, "2500");
  const std::string far = dir + "/far.csv:" + std::to_string(line) + ": x_m 1e300 is not a plausible position";
  const struct {
    std::string args, expected;
  } cases[] = {
      {"characteristics --trial " + dir + "/far.csv --manoeuvre turn:35 --ship coefficients/mariner.xml --summary " +
           dir + "/never.json",
       far},
      {"plot --run " + dir + "/far.csv --ship coefficients/mariner.xml --out " + dir + "/never.svg", far},
      {"plot --run trials/mariner/turn35.csv --trial " + dir + "/fast.csv --ship coefficients/mariner.xml --out " + dir +
           "/never.svg",
       "fast.csv:" + std::to_string(fast_line) + ": u_mps 2500 is not a plausible speed (|u_mps| must be at most 1000 m/s)"},
  };
  for (const auto& c : cases) {
    const Result r = Shipfit(c.args, dir);
    EXPECT_EQ(r.code, 1) << c.args;
    EXPECT_NE(r.err.find(c.expected), std::string::npos) << c.args << "\n" << r.err;
  }
  EXPECT_FALSE(fs::exists(dir + "/never.json"));
  EXPECT_FALSE(fs::exists(dir + "/never.svg"));
}

TEST(NewcomerCli, PlotRefusesARecordSpanningMoreThan1e7Seconds) {
  const std::string dir = testing::TempDir("newcomer_span");
  const std::string text = ReadFile(testing::SourcePath("trials/mariner/turn35.csv"));
  const std::size_t last = text.rfind('\n', text.size() - 2) + 1;
  Write(dir + "/long.csv", text.substr(0, last) + "1000000000000" + text.substr(text.find(',', last)));
  const Result r = Shipfit("plot --run " + dir + "/long.csv --ship coefficients/mariner.xml --out " + dir + "/never.svg",
                           dir);
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("long.csv: --run: the record spans 1000000000000 s (t_s 0 to 1000000000000); a plot draws at "
                       "most 1e7 s"),
            std::string::npos)
      << r.err;
  EXPECT_LT(r.seconds, 10.0);
  EXPECT_FALSE(fs::exists(dir + "/never.svg"));
  const Result trial = Shipfit("plot --run trials/mariner/turn35.csv --trial " + dir + "/long.csv --out " + dir +
                                   "/never.svg",
                               dir, "trial");
  EXPECT_NE(trial.err.find("long.csv: --trial: the record spans"), std::string::npos) << trial.err;
  EXPECT_FALSE(fs::exists(dir + "/never.svg"));
}

TEST(NewcomerCli, DurationZeroIsUntilTheManoeuvreIsCompleteAndSaysSo) {
  const std::string dir = testing::TempDir("newcomer_duration");
  const Result help = Shipfit("simulate --help", dir, "help");
  EXPECT_NE(help.out.find("0 = until the manoeuvre is complete"), std::string::npos) << help.out;
  const std::string common = "simulate --ship coefficients/mariner.xml --manoeuvre zigzag:10/10 --out " + dir;
  ASSERT_EQ(Shipfit(common + "/default.csv", dir, "default").code, 0);
  ASSERT_EQ(Shipfit(common + "/zero.csv --duration 0", dir, "zero").code, 0);
  const auto data = [](const std::string& path) {
    const std::string text = ReadFile(path);
    return text.substr(text.find("\nt_s,"));
  };
  EXPECT_EQ(data(dir + "/zero.csv"), data(dir + "/default.csv"));
  const Result negative = Shipfit(common + "/never.csv --duration -1", dir, "negative");
  EXPECT_NE(negative.code, 0);
  EXPECT_NE(negative.err.find("--duration"), std::string::npos) << negative.err;
  EXPECT_FALSE(fs::exists(dir + "/never.csv"));
}

// An ordinary fit prints no note on the time of an iteration (a long one does: identify_test.cc).
TEST(NewcomerCli, AnOrdinaryFitPrintsNoIterationTimeNote) {
  const std::string dir = testing::TempDir("newcomer_fit_note");
  const Result r = Shipfit("fit --ship coefficients/mariner.xml --trial trials/mariner/zigzag20.csv --free Nr,Nd --out " +
                               dir + "/tuned.xml",
                           dir);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("iter   0"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("note: one iteration"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace shipfit
