// `shipfit plot` and `shipfit report` end to end through the built tool: outputs, and bad input
// (missing files, unknown manoeuvres, coefficients, metrics) rejected with a clear message before
// any long computation, with nothing written.
#include <sys/wait.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <tinyxml2.h>

#include "shipfit/core/file.h"
#include "test_utilities/run_shipfit.h"
#include "test_utilities/test_paths.h"

namespace shipfit {
namespace {

namespace fs = std::filesystem;

using Result = testing::ShipfitResult;
// The built tool from the source folder (so coefficients/ and trials/ resolve).
Result Shipfit(const std::string& args, const std::string& dir) { return testing::RunShipfit(args, dir); }

void Write(const std::string& path, const std::string& text) {
  std::ofstream f(path);
  f << text;
}

bool WellFormedSvg(const std::string& path) {
  tinyxml2::XMLDocument doc;
  return doc.LoadFile(path.c_str()) == tinyxml2::XML_SUCCESS && doc.RootElement() != nullptr &&
         std::string(doc.RootElement()->Name()) == "svg" && doc.RootElement()->Attribute("data-plot") != nullptr;
}

TEST(PlotCommand, DrawsEveryKindFromFiles) {
  const std::string dir = testing::TempDir("plot_kinds");
  ASSERT_EQ(Shipfit("simulate --ship coefficients/mariner.xml --manoeuvre turn:35 --out " + dir + "/turn.csv", dir).code, 0);
  ASSERT_EQ(Shipfit("simulate --ship coefficients/mariner.xml --manoeuvre zigzag:10/10 --out " + dir + "/zz.csv", dir).code,
            0);
  Result r = Shipfit("plot --run " + dir + "/turn.csv --trial trials/mariner/turn35.csv --out " + dir + "/t.svg", dir);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(WellFormedSvg(dir + "/t.svg"));
  EXPECT_NE(ReadFile(dir + "/t.svg").find("data-dimension=\"tactical_diameter\""), std::string::npos);
  EXPECT_NE(r.out.find("L/7"), std::string::npos);  // the assumed beam is said
  r = Shipfit("plot --run " + dir + "/zz.csv --out " + dir + "/z.svg", dir);  // default kind: zigzag
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(ReadFile(dir + "/z.svg").find("class=\"arrow overshoot\""), std::string::npos);
  r = Shipfit("plot --run " + dir + "/zz.csv --kind history --out " + dir + "/h.svg", dir);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(WellFormedSvg(dir + "/h.svg"));
  r = Shipfit("plot --run " + dir + "/turn.csv --trial trials/mariner/turn35.csv --kind residuals --out " + dir +
                  "/r.svg",
              dir);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(WellFormedSvg(dir + "/r.svg"));
  ASSERT_EQ(Shipfit("sensitivity --ship coefficients/mariner.xml --manoeuvre turn:35 --coefficients Nd,Nr,Yv "
                    "--metrics tactical_diameter_m --summary " + dir + "/sens.json",
                    dir)
                .code,
            0);
  r = Shipfit("plot --kind tornado --sensitivity " + dir + "/sens.json --out " + dir + "/s.svg", dir);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(ReadFile(dir + "/s.svg").find("data-coefficient=\"Nd\""), std::string::npos);
}

TEST(PlotCommand, BadInputWritesNothing) {
  const std::string dir = testing::TempDir("plot_bad");
  ASSERT_EQ(Shipfit("simulate --ship coefficients/mariner.xml --manoeuvre turn:35 --out " + dir + "/turn.csv", dir).code, 0);
  Result r = Shipfit("plot --run " + dir + "/missing.csv --out " + dir + "/x.svg", dir);
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.err.find("missing.csv: no such file"), std::string::npos) << r.err;
  r = Shipfit("plot --run " + dir + "/turn.csv --kind zigzag --out " + dir + "/x.svg", dir);
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.err.find("zigzag"), std::string::npos) << r.err;
  r = Shipfit("plot --kind tornado --out " + dir + "/x.svg", dir);
  EXPECT_NE(r.code, 0);
  EXPECT_NE(r.err.find("--sensitivity"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir + "/x.svg"));
}

// A study in `dir` with the body given; paths relative to the repository (the working directory).
std::string Study(const std::string& dir, const std::string& body) {
  const std::string path = dir + "/study.xml";
  Write(path, "<?xml version=\"1.0\"?>\n<study ship=\"coefficients/mariner.xml\">\n" + body + "</study>\n");
  return path;
}

TEST(ReportCommand, RejectsBadStudiesBeforeComputing) {
  const std::string dir = testing::TempDir("report_bad");
  // A long Monte Carlo that must never start: every case below fails in the checks first.
  const std::string slow = "<uncertainty manoeuvre=\"turn:35\" sigma=\"0.05\" samples=\"200000\"/>\n";
  struct Case {
    std::string body;
    std::string message;  // part of the error
  };
  const Case cases[] = {
      {slow + "<trial file=\"trials/mariner/nope.csv\" manoeuvre=\"turn:35\"/>\n", "study.xml:4: <trial>: trial 'trials/mariner/nope.csv': no such file"},
      {slow + "<manoeuvre spec=\"circle:35\"/>\n", "study.xml:4: <manoeuvre>: manoeuvre 'circle:35'"},
      {slow + "<trial file=\"trials/mariner/turn35.csv\" manoeuvre=\"zigzag:10\"/>\n", "manoeuvre 'zigzag:10'"},
      {slow + "<fit free=\"Yv,Nx\"/>\n<trial file=\"trials/mariner/turn35.csv\"/>\n", "coefficient 'Nx' is not in set"},
      {slow + "<sensitivity manoeuvre=\"turn:35\" metrics=\"overshoots_deg_1\"/>\n", "overshoots_deg_1"},
      {slow + "<uncertainty manoeuvre=\"turn:35\" from=\"fit\"/>\n", "from=\"fit\" needs a <fit>"},
      {slow + "<trial file=\"trials/mariner/turn35.csv\" manoeuvre=\"turn:-35\"/>\n", "study.xml:4: <trial file="},
      {slow + "<manoeuvre spec=\"turn:35\" colour=\"red\"/>\n", "unknown attribute 'colour'"},
      {slow + "<plot kind=\"x\"/>\n", "study.xml:4: <plot>: unknown element"},
      {slow + "<manoeuvre spec=\"turn:35\">\n", "malformed XML"},
  };
  for (const Case& c : cases) {
    const std::string study = Study(dir, c.body);
    const Result r = Shipfit("report --quiet --study " + study + " --out " + dir + "/report.html", dir);
    EXPECT_EQ(r.code, 1) << c.body;
    EXPECT_EQ(r.err.rfind("shipfit report: error: ", 0), 0u) << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << "expected '" << c.message << "' in: " << r.err;
    EXPECT_LT(r.seconds, 5.0) << "the error must come before the Monte Carlo: " << c.body;
    EXPECT_FALSE(fs::exists(dir + "/report.html"));
  }
  // A ship that does not exist, and a study that does not exist.
  Write(dir + "/noship.xml", "<study ship=\"nowhere.xml\"><manoeuvre spec=\"turn:35\"/></study>");
  Result r = Shipfit("report --study " + dir + "/noship.xml --out " + dir + "/report.html", dir);
  EXPECT_NE(r.err.find("ship database 'nowhere.xml': no such file"), std::string::npos) << r.err;
  r = Shipfit("report --study " + dir + "/absent.xml", dir);
  EXPECT_NE(r.err.find("absent.xml: no such study file"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir + "/report.html"));
}

TEST(ReportCommand, SmallStudyReusesOutputsAndResolvesPathsFromTheStudyFolder) {
  const std::string dir = testing::TempDir("report_small");
  ASSERT_EQ(Shipfit("sensitivity --ship coefficients/mariner.xml --manoeuvre zigzag:10/10 --coefficients Nd,Nr "
                    "--metrics overshoots_deg_1 --summary " + dir + "/sens.json",
                    dir)
                .code,
            0);
  fs::copy_file(testing::SourcePath("trials/mariner/zigzag10.csv"), dir + "/zz10.csv");
  // ship via the working directory, the trial and the SENS.json beside the study.
  Write(dir + "/study.xml",
        "<study ship=\"coefficients/mariner.xml\" title=\"small &amp; quick\">\n"
        "  <manoeuvre spec=\"zigzag:10/10\"/>\n"
        "  <trial file=\"zz10.csv\"/>\n"
        "  <sensitivity file=\"sens.json\"/>\n"
        "</study>\n");
  const Result r = Shipfit("report --study " + dir + "/study.xml --out " + dir + "/small.html --quiet", dir);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;  // --quiet
  const std::string html = ReadFile(dir + "/small.html");
  EXPECT_NE(html.find("<title>small &amp; quick</title>"), std::string::npos);
  EXPECT_NE(html.find("data-plot=\"zigzag-zigzag-10-10\""), std::string::npos);
  EXPECT_NE(html.find("data-plot=\"tornado-1-zigzag-10-10\""), std::string::npos);
  EXPECT_NE(html.find("Reused from"), std::string::npos);
  EXPECT_EQ(html.find("id=\"fit\""), std::string::npos);  // no fit in this study
}

// An MMG ship in the report: trials/kvlcc2-study.xml runs the KVLCC2 self-propelled, with the
// sensitivity to propeller and rudder parameters and the uncertainty bands.
TEST(ReportCommand, ReportsAnMmgStudy) {
  const std::string dir = testing::TempDir("report_mmg");
  const Result r = Shipfit("report --study trials/kvlcc2-study.xml --out " + dir + "/kvlcc2.html --quiet", dir);
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string html = ReadFile(dir + "/kvlcc2.html");
  EXPECT_NE(html.find("data-plot=\"trajectory-turn-35\""), std::string::npos);
  EXPECT_NE(html.find("tP"), std::string::npos);
  EXPECT_NE(html.find("data-plot=\"tornado-1-turn-35\""), std::string::npos);
}

// The harbour family's study (docs/harbour.md): the crash stop's card, its characteristics and IMO check, and the
// analyses of the stopping distances.
TEST(ReportCommand, ReportsAHarbourStudyWithItsCrashStop) {
  const std::string dir = testing::TempDir("report_harbour");
  const Result r = Shipfit("report --study trials/esso-osaka-study.xml --out " + dir + "/esso.html --quiet", dir);
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string html = ReadFile(dir + "/esso.html");
  EXPECT_NE(html.find("stopping: propeller to -8 rps in 5 s, rudder amidships"), std::string::npos);
  EXPECT_NE(html.find("head reach 12.19"), std::string::npos);
  EXPECT_NE(html.find("family mmg-harbour"), std::string::npos);
  EXPECT_NE(html.find("track reach is most sensitive to"), std::string::npos);
  EXPECT_EQ(html.find("instantaneous speed normalisation"), std::string::npos);  // not an Abkowitz set
}

}  // namespace
}  // namespace shipfit
