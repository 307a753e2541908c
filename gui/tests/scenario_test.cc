// The scenario language, and bad input in scenario mode: a message in the window and on stderr,
// a non-zero exit code, never a crash or a lost edit.
#include <filesystem>

#include <gtest/gtest.h>

#include "gui_test_util.h"
#include "scenario.h"
#include "shipfit/core/error.h"
#include "test_utilities/test_paths.h"

namespace shipfit::gui {
namespace {

using testing::ReadSidecar;
using testing::RunGui;
using testing::WriteText;

TEST(Scenario, ParsesCommandsArgumentsAndComments) {
  const Scenario s = Scenario::Parse(
      "# a comment\n"
      "open coefficients/mariner.xml\n"
      "\n"
      "manoeuvre zigzag:10/10   # trailing comment\n"
      "set-coefficient Nd -0.002\n"
      "drag-coefficient Nd 0.8 1.2 60\n"
      "screenshot /tmp/a b.png\n",
      "s.txt");
  ASSERT_EQ(s.steps.size(), 5u);
  EXPECT_EQ(s.steps[0].command, "open");
  EXPECT_EQ(s.steps[0].rest, "coefficients/mariner.xml");
  EXPECT_EQ(s.steps[0].line, 2);
  EXPECT_EQ(s.steps[1].rest, "zigzag:10/10");
  EXPECT_EQ(s.steps[2].args, (std::vector<std::string>{"Nd", "-0.002"}));
  EXPECT_EQ(s.steps[4].rest, "/tmp/a b.png");
}

TEST(Scenario, RejectsWhatDoesNotParseNamingFileAndLine) {
  auto message = [](const std::string& text) {
    try {
      Scenario::Parse(text, "bad.scenario");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(message("frames 2\nfly-to moon\n").find("bad.scenario:2: unknown command 'fly-to'"), std::string::npos);
  EXPECT_NE(message("set-coefficient Nd\n").find("bad.scenario:1: set-coefficient: missing argument"),
            std::string::npos);
  EXPECT_NE(message("set-coefficient Nd abc\n").find("'abc' is not a number"), std::string::npos);
  EXPECT_NE(message("frames 0\n").find("not a count"), std::string::npos);
  EXPECT_NE(message("tab maps\n").find("unknown tab 'maps'"), std::string::npos);
  EXPECT_NE(message("integrator euler\n").find("'euler'"), std::string::npos);
  EXPECT_NE(message("drift-correction maybe\n").find("on or off"), std::string::npos);
  EXPECT_NE(message("drag-coefficient Nd 0.8 1.2 1\n").find("at least 2 frames"), std::string::npos);
  EXPECT_NE(message("fit-shooting triple\n").find("'triple'"), std::string::npos);
  EXPECT_NE(message("revert-all now\n").find("too many arguments"), std::string::npos);
}

TEST(Scenario, SynopsisListsEveryCommand) {
  const std::string synopsis = Scenario::Synopsis();
  for (const char* c : {"open", "ship", "set", "manoeuvre", "set-coefficient", "drag-coefficient", "tab", "frames",
                        "screenshot", "fit-start", "fit-wait", "fit-accept", "trial", "save", "wait"}) {
    EXPECT_NE(synopsis.find(std::string("  ") + c + " "), std::string::npos) << c;
  }
}

TEST(ScenarioMode, AScriptThatDoesNotParseOpensNoWindow) {
  const std::string dir = shipfit::testing::TempDir("gui_scenario_syntax");
  const std::string script = WriteText(dir, "bad.scenario", "open coefficients/mariner.xml\nzoom-in 3\n");
  const testing::GuiResult r = RunGui("--scenario " + script + " --screenshot " + dir + "/out.png", dir);
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("bad.scenario:2: unknown command 'zoom-in'"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir + "/out.png"));
}

TEST(ScenarioMode, BadInputIsReportedAndLosesNoEdit) {
  const std::string dir = shipfit::testing::TempDir("gui_scenario_bad_input");
  WriteText(dir, "broken.xml", "<shipfit_database version=\"1\">\n  <ship id=\"x\">\n");
  const std::string script = WriteText(dir, "bad_input.scenario",
                                       "open " + dir + "/missing.xml\n"  // 1: no such file
                                       "open coefficients/mariner.xml\n"
                                       "set-coefficient Nd -0.002\n"
                                       "ship titanic\n"                  // 4: no such ship
                                       "set-coefficient Yqq 1\n"         // 5: no such coefficient
                                       "open " + dir + "/broken.xml\n"   // 6: refused: unsaved edits
                                       "discard-edits\n"
                                       "set-coefficient Nd -0.0021\n"
                                       "save /nonexistent-directory/out.xml\n"  // 9: cannot write
                                       "trial " + dir + "/no_trial.csv\n"       // 10
                                       "fit-free Nd\n"
                                       "fit-start\n"                     // 12: no trial to fit
                                       "tab coefficients\n");
  const std::string png = dir + "/bad_input.png";
  const testing::GuiResult r = RunGui("--scenario " + script + " --screenshot " + png, dir);
  EXPECT_EQ(r.code, 1) << r.err;
  for (const char* fragment : {"missing.xml", "titanic", "Yqq", "unsaved edit", "out.xml", "no_trial.csv",
                               "give at least one trial"}) {
    EXPECT_NE(r.err.find(fragment), std::string::npos) << fragment << "\n" << r.err;
  }
  EXPECT_NE(r.err.find("bad_input.scenario:4: step 'ship titanic' failed"), std::string::npos) << r.err;
  ASSERT_TRUE(std::filesystem::exists(png));
  const Json sidecar = ReadSidecar(png);
  EXPECT_EQ(sidecar["state"]["database"].AsString(), "coefficients/mariner.xml");
  EXPECT_EQ(sidecar["state"]["ship"].AsString(), "mariner");
  EXPECT_EQ(sidecar["state"]["edited"]["Nd"].AsNumber(), -0.0021);  // the edit survived every failure
  EXPECT_GE(sidecar["state"]["errors"].size(), 6u);
  EXPECT_TRUE(sidecar["simulation"]["valid"].AsBool());
  EXPECT_EQ(sidecar["tab"].AsString(), "coefficients");
}

}  // namespace
}  // namespace shipfit::gui
