// The trial CSV reader and writer: weights, empty cells, input channels, the execute time, errors.
#include <algorithm>
#include <cmath>
#include <fstream>
#include <string>

#include <unistd.h>

#include <gtest/gtest.h>

#include "shipfit/core/angles.h"
#include "shipfit/core/error.h"
#include "shipfit/trials/trajectory.h"
#include "test_utilities/test_paths.h"

namespace shipfit {
namespace {

std::string Write(const std::string& dir, const std::string& name, const std::string& content) {
  const std::string path = dir + "/" + name;
  std::ofstream(path) << content;
  return path;
}

// The message of the InputError that reading `content` throws ("" when it reads).
std::string ReadError(const std::string& content) {
  // A folder per process: ctest runs the tests of this file in parallel processes.
  const std::string path =
      Write(testing::TempDir("trials_reader_error_" + std::to_string(::getpid())), "bad.csv", content);
  try {
    ReadTrajectoryCsv(path);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(TrialCsv, WeightsEmptyCellsInputChannelsAndExecuteTime) {
  const std::string dir = testing::TempDir("trials_reader");
  const std::string path = Write(dir, "trial.csv",
                                 "# ship: model\n"
                                 "# execute_time_s: 1.5\n"
                                 "t_s,x_m,psi_deg,delta_deg,weight,n_rps,wind_true_mps,wind_true_dir_deg,delta_c_deg,"
                                 "current_mps,current_dir_deg,beta_deg\n"
                                 "0,0,10,0,1,10,2,270,0,0.1,45,0\n"
                                 "1,,20,5,0,10,,275,5,0.1,45,1\n"
                                 "2,2,,10,0.5,,2.5,280,10,0.1,45,2\n");
  const Trajectory t = ReadTrajectoryCsv(path);
  ASSERT_EQ(t.size(), 3u);
  ASSERT_EQ(t.weight.size(), 3u);
  EXPECT_EQ(t.Weight(1), 0.0);
  EXPECT_EQ(t.Weight(2), 0.5);
  EXPECT_TRUE(std::isnan(t[Channel::kX][1]));
  EXPECT_DOUBLE_EQ(t[Channel::kX][2], 2.0);
  EXPECT_TRUE(std::isnan(t[Channel::kPsi][2]));
  EXPECT_NEAR(t[Channel::kPsi][1], DegToRad(20.0), 1e-15);
  for (const char* name : InputChannelColumns()) ASSERT_NE(t.FindExtra(name), nullptr) << name;
  EXPECT_TRUE(std::isnan((*t.FindExtra("n_rps"))[2]));
  EXPECT_TRUE(std::isnan((*t.FindExtra("wind_true_mps"))[1]));
  EXPECT_DOUBLE_EQ((*t.FindExtra("wind_true_dir_deg"))[2], 280.0);
  EXPECT_NE(t.FindExtra("beta_deg"), nullptr);  // the simulate command's extras are still kept
  EXPECT_EQ(t.FindExtra("nope"), nullptr);
  ASSERT_TRUE(t.execute_time.has_value());
  EXPECT_DOUBLE_EQ(*t.execute_time, 1.5);
  EXPECT_EQ(t.Comment("ship"), "model");

  // Written and read back: the same values, NaN as empty cells, the execute comment once.
  const std::string text = TrajectoryToCsv(t);
  EXPECT_EQ(text.find("execute_time_s"), text.rfind("execute_time_s"));
  EXPECT_NE(text.find("\n1.000000,,20,5,0,10,,275,5,0.1,45,1\n"), std::string::npos) << text;
  const Trajectory back = ReadTrajectoryCsv(Write(dir, "back.csv", text));
  EXPECT_EQ(back.weight, t.weight);
  EXPECT_DOUBLE_EQ(*back.execute_time, 1.5);
  for (int c = 0; c < kNumChannels; ++c) {
    ASSERT_EQ(back.data[c].size(), t.data[c].size());
    for (std::size_t i = 0; i < t.data[c].size(); ++i) {
      if (std::isnan(t.data[c][i])) {
        EXPECT_TRUE(std::isnan(back.data[c][i]));
      } else {
        EXPECT_NEAR(back.data[c][i], t.data[c][i], 1e-12);
      }
    }
  }
  ASSERT_EQ(back.extra.size(), t.extra.size());
  EXPECT_TRUE(std::isnan((*back.FindExtra("n_rps"))[2]));
}

TEST(TrialCsv, NoWeightColumnMeansAllOneAndIsNotWritten) {
  const std::string dir = testing::TempDir("trials_reader_noweight");
  const Trajectory t = ReadTrajectoryCsv(Write(dir, "t.csv", "t_s,delta_deg\n0,0\n1,1\n"));
  EXPECT_TRUE(t.weight.empty());
  EXPECT_EQ(t.Weight(1), 1.0);
  EXPECT_FALSE(t.execute_time.has_value());
  EXPECT_EQ(TrajectoryToCsv(t).find("weight"), std::string::npos);
  EXPECT_EQ(TrajectoryToCsv(t).find("execute_time_s"), std::string::npos);
}

TEST(TrialCsv, ErrorsNameTheFileAndLine) {
  EXPECT_NE(ReadError("t_s,delta_deg,weight\n0,0,1\n1,1,1.5\n").find("bad.csv:3: weight 1.5 is outside [0, 1]"),
            std::string::npos);
  EXPECT_NE(ReadError("t_s,delta_deg,weight\n0,0,-0.1\n1,1,1\n").find("bad.csv:2"), std::string::npos);
  EXPECT_NE(ReadError("t_s,delta_deg,weight\n0,0,nan\n1,1,1\n").find("bad.csv:2"), std::string::npos);
  EXPECT_NE(ReadError("t_s,delta_deg,weight\n0,0,\n1,1,1\n").find("bad.csv:2: the weight is empty"), std::string::npos);
  EXPECT_NE(ReadError("t_s,delta_deg,weight\n0,0,0\n1,1,0\n").find("every weight is 0"), std::string::npos);
  // "nan" / "inf" text stays an error; an empty time is one.
  EXPECT_NE(ReadError("t_s,delta_deg\n0,nan\n1,1\n").find("bad.csv:2"), std::string::npos);
  EXPECT_NE(ReadError("t_s,delta_deg\n0,1\n1,inf\n").find("bad.csv:3"), std::string::npos);
  EXPECT_NE(ReadError("t_s,delta_deg\n0,1\n,2\n").find("bad.csv:3: the time t_s is empty"), std::string::npos);
  // The execute time: a number, inside the record.
  EXPECT_NE(ReadError("# execute_time_s: soon\nt_s,delta_deg\n0,1\n1,2\n").find("bad.csv:1: execute_time_s 'soon'"),
            std::string::npos);
  const std::string outside = ReadError("# a: b\n# execute_time_s: 7\nt_s,delta_deg\n0,1\n1,2\n");
  EXPECT_NE(outside.find("bad.csv:2: execute_time_s 7 s is outside the record [0, 1] s"), std::string::npos) << outside;
  EXPECT_EQ(ReadError("# execute_time_s: 1\nt_s,delta_deg\n0,1\n1,2\n"), "");
  // Existing errors still there.
  EXPECT_NE(ReadError("t_s,delta_deg\n0,1\n0,2\n").find("does not increase"), std::string::npos);
  EXPECT_NE(ReadError("t_s,delta_deg\n0,1,3\n1,2\n").find("expected 2 fields"), std::string::npos);
}

// Every dialect reads the same values: ',' with a decimal point, ';' or tab with a decimal comma
// (or point), detected from the header (DetectDelimiter, shared with shipfit import).
TEST(TrialCsv, DialectsReadTheSameValues) {
  const std::string dir = testing::TempDir("trials_reader_dialects");
  const Trajectory comma = ReadTrajectoryCsv(Write(dir, "comma.csv",
                                                   "# ship: m\n# execute_time_s: 1\n"
                                                   "t_s,x_m,psi_deg,u_mps,weight,n_rps\n"
                                                   "0,0.5,10.25,7.5,1,\n1,1.5,,7.25,0.5,2\n2,2.5,11,7,1,2.5\n"));
  const std::string semicolon_text =
      "# ship: m\n# execute_time_s: 1\n"
      "t_s;x_m;psi_deg;u_mps;weight;n_rps\n"
      "0;0,5;10,25;7,5;1;\n1;1.5;;7,25;0,5;2\n2;2,5;11;7;1;2,5\n";
  std::string tab_text = semicolon_text;
  std::replace(tab_text.begin(), tab_text.end(), ';', '\t');
  for (const std::string& name : {std::string("semicolon.csv"), std::string("tab.tsv")}) {
    const Trajectory t = ReadTrajectoryCsv(Write(dir, name, name == "tab.tsv" ? tab_text : semicolon_text));
    EXPECT_EQ(t.t, comma.t) << name;
    EXPECT_EQ(t.weight, comma.weight) << name;
    EXPECT_EQ(t.comments, comma.comments) << name;
    EXPECT_EQ(*t.execute_time, *comma.execute_time) << name;
    for (int c = 0; c < kNumChannels; ++c) {
      ASSERT_EQ(t.data[c].size(), comma.data[c].size()) << name << " channel " << c;
      for (std::size_t i = 0; i < t.data[c].size(); ++i) {
        if (std::isnan(comma.data[c][i])) {
          EXPECT_TRUE(std::isnan(t.data[c][i])) << name;
        } else {
          EXPECT_EQ(t.data[c][i], comma.data[c][i]) << name << " channel " << c << " sample " << i;
        }
      }
    }
    ASSERT_NE(t.FindExtra("n_rps"), nullptr) << name;
    EXPECT_TRUE(std::isnan((*t.FindExtra("n_rps"))[0])) << name;  // an empty last cell, kept in a tab file
    EXPECT_EQ((*t.FindExtra("n_rps"))[2], 2.5) << name;
    // Written back with ',' and decimal points, as always.
    EXPECT_EQ(TrajectoryToCsv(t), TrajectoryToCsv(comma)) << name;
  }
}

TEST(TrialCsv, DialectErrorsNameTheFileAndLine) {
  // The header of a ';' file is split at ';'.
  EXPECT_NE(ReadError("t_s;x_m\n0;1\n1;2;3\n").find("bad.csv:3: expected 2 fields, found 3"), std::string::npos);
  const std::string no_time = ReadError("time;x_m\n0;1\n1;2\n");
  EXPECT_NE(no_time.find("bad.csv:1: the header has no 't_s' column (got 'time;x_m')"), std::string::npos) << no_time;
  // A decimal comma is no number in a ',' file (there the comma splits the cell) ...
  EXPECT_NE(ReadError("t_s,x_m\n0,1,5\n1,2\n").find("bad.csv:2: expected 2 fields, found 3"), std::string::npos);
  // ... and two decimal separators are no number in any.
  const std::string two = ReadError("t_s;x_m\n0;1,5\n1;2,5,0\n");
  EXPECT_NE(two.find("bad.csv:3: field 2 ('2,5,0') is not a finite number"), std::string::npos) << two;
  EXPECT_NE(ReadError("t_s\tx_m\n0\t1\n0\t2\n").find("bad.csv:3: time 0 s does not increase"), std::string::npos);
  EXPECT_NE(ReadError("t_s;x_m\n0;0x10\n1;2\n").find("hexadecimal is not accepted"), std::string::npos);
}

TEST(TrialCsv, ImplausiblePositionsAndSpeedsAreRefusedWithTheLine) {
  const std::string far = ReadError("t_s,x_m,y_m\n0,0,0\n1,1e300,0\n2,2,0\n");
  EXPECT_NE(far.find("bad.csv:3: x_m 1e300 is not a plausible position (|x_m| must be at most 1000000000 m)"),
            std::string::npos)
      << far;
  EXPECT_NE(ReadError("t_s;y_m\n0;0\n1;-2e9\n").find("bad.csv:3: y_m -2e9 is not a plausible position"),
            std::string::npos);
  const std::string fast = ReadError("t_s,u_mps,v_mps\n0,5,0\n1,5,0\n2,5,1500\n");
  EXPECT_NE(fast.find("bad.csv:4: v_mps 1500 is not a plausible speed (|v_mps| must be at most 1000 m/s)"),
            std::string::npos)
      << fast;
  EXPECT_NE(ReadError("t_s,u_mps\n0,5\n1,-1001\n").find("bad.csv:3: u_mps -1001"), std::string::npos);
  // At the limits, and far in other channels (not positions or speeds), a file still reads.
  EXPECT_EQ(ReadError("t_s,x_m,y_m,u_mps,v_mps,psi_deg\n0,1e9,-1e9,1000,-1000,1e6\n1,0,0,0,0,0\n"), "");
}

TEST(TrialCsv, ShippedTrialsStillRead) {
  for (const char* f : {"trials/mariner/turn35.csv", "trials/mariner/zigzag20.csv"}) {
    const Trajectory t = ReadTrajectoryCsv(testing::SourcePath(f));
    EXPECT_GT(t.size(), 10u) << f;
    EXPECT_TRUE(t.weight.empty());
    EXPECT_FALSE(t.Comment("execute_times_s").empty());
  }
}

}  // namespace
}  // namespace shipfit
