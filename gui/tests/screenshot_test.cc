// End-to-end: shipfit-gui plays scenarios under Xvfb with software OpenGL; the screenshots and their
// sidecars are checked against the library's own simulation.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>

#include <gtest/gtest.h>

#include "gui_test_util.h"
#include "plot_canvas.h"
#include "shipfit/coefficients/database.h"
#include "shipfit/core/file.h"
#include "shipfit/manoeuvres/simulate.h"
#include "shipfit/models/abkowitz_model.h"
#include "test_utilities/test_paths.h"

namespace shipfit::gui {
namespace {

using testing::FindPlot;
using testing::FindSeries;
using testing::Image;
using testing::NearColour;
using testing::Project;
using testing::ReadSidecar;
using testing::Rgb;
using testing::RunGui;
using testing::WriteText;

// The drawn track is 3 px wide; its core is the exact colour, anti-aliasing softens the edges.
constexpr int kSearchRadius = 1;
constexpr int kColourTolerance = 40;
// At most this time per frame while a slider is dragged (60 Hz).

const Rgb kOrange = {(kColourSimulated >> IM_COL32_R_SHIFT) & 0xFF, (kColourSimulated >> IM_COL32_G_SHIFT) & 0xFF,
                     (kColourSimulated >> IM_COL32_B_SHIFT) & 0xFF};

// The library's own run of the Mariner with the GUI's default settings, optionally with one
// coefficient changed (stored convention).
Trajectory LibraryRun(const std::string& spec, const std::string& coefficient = "", double value = 0.0) {
  Database db = ReadDatabase(shipfit::testing::SourcePath("coefficients/mariner.xml"));
  CoefficientSet& set = db.ships[0].sets[0];
  if (!coefficient.empty()) set.Find(coefficient)->quantity = Quantity::FromValue(value);
  const AbkowitzModel model = AbkowitzModel::Build(db.ships[0], set, ModelOptions());
  Trajectory run;
  const SimulationStatus status = Simulate(model, ManoeuvreSpec::Parse(spec), SimulationConfig(), &run);
  EXPECT_TRUE(status.ok()) << status.message;
  return run;
}

struct Hits {
  int inside = 0;
  int hits = 0;
  double Fraction() const { return inside > 0 ? static_cast<double>(hits) / inside : 0.0; }
};

// Projects every `stride`th sample of (east, north) and counts those drawn in orange.
Hits CountHits(const Image& image, const Json& plot, const Trajectory& run, int stride, bool mirror = false) {
  Hits h;
  for (std::size_t i = 0; i < run.size(); i += static_cast<std::size_t>(stride)) {
    const double east = mirror ? -run[Channel::kY][i] : run[Channel::kY][i];
    const auto p = Project(plot, east, run[Channel::kX][i]);
    if (!testing::Inside(plot, p[0], p[1], 3.0)) continue;
    ++h.inside;
    if (NearColour(image, p[0], p[1], kOrange, kSearchRadius, kColourTolerance)) ++h.hits;
  }
  return h;
}

// Not blank: a good share of pixels differ from the most common (background) colour, in many colours.
void ExpectNotBlank(const Image& image) {
  std::map<int, int> histogram;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const Rgb c = image.At(x, y);
      ++histogram[(c[0] << 16) | (c[1] << 8) | c[2]];
    }
  }
  int background = 0;
  for (const auto& [colour, count] : histogram) background = std::max(background, count);
  const double other = 1.0 - static_cast<double>(background) / (image.width * image.height);
  EXPECT_GT(other, 0.05) << "the screenshot is almost one colour";
  EXPECT_GT(histogram.size(), 30u) << "the screenshot has hardly any colours";
}

// Distance [px] from p to the polyline through `track`.
double DistanceToTrack(const std::vector<std::array<double, 2>>& track, const std::array<double, 2>& p) {
  double nearest = 1e9;
  for (std::size_t k = 0; k + 1 < track.size(); ++k) {
    const double ax = track[k][0], ay = track[k][1], bx = track[k + 1][0], by = track[k + 1][1];
    const double l2 = (bx - ax) * (bx - ax) + (by - ay) * (by - ay);
    const double f = l2 > 0 ? std::clamp(((p[0] - ax) * (bx - ax) + (p[1] - ay) * (by - ay)) / l2, 0.0, 1.0) : 0.0;
    nearest = std::min(nearest, std::hypot(p[0] - ax - f * (bx - ax), p[1] - ay - f * (by - ay)));
  }
  return nearest;
}

std::vector<std::array<double, 2>> Projected(const Json& plot, const Trajectory& run) {
  std::vector<std::array<double, 2>> points;
  for (std::size_t i = 0; i < run.size(); ++i) points.push_back(Project(plot, run[Channel::kY][i], run[Channel::kX][i]));
  return points;
}

// Samples of `run` (every `stride`th) that lie clear of `drawn` by more than 6 px, and how many of
// them are orange in `image`.
Hits CountClearHits(const Image& image, const Json& plot, const Trajectory& run, int stride,
                    const std::vector<std::array<double, 2>>& drawn, bool mirror) {
  Hits h;
  for (std::size_t i = 0; i < run.size(); i += static_cast<std::size_t>(stride)) {
    const double east = mirror ? -run[Channel::kY][i] : run[Channel::kY][i];
    const auto p = Project(plot, east, run[Channel::kX][i]);
    if (!testing::Inside(plot, p[0], p[1], 3.0) || DistanceToTrack(drawn, p) < 6.0) continue;
    ++h.inside;
    if (NearColour(image, p[0], p[1], kOrange, kSearchRadius, kColourTolerance)) ++h.hits;
  }
  return h;
}

std::string MarinerScenario(const std::string& extra) {
  return "open coefficients/mariner.xml\nship mariner\nset chislett1965-nonlinear\nmanoeuvre turn:35\n" + extra +
         "tab trajectory\nframes 3\n";
}

TEST(Screenshot, ShippedScenarioDrawsTheTrajectoryWhereTheLibrarySays) {
  const std::string dir = shipfit::testing::TempDir("gui_shipped");
  const std::string png = dir + "/mariner.png";
  const testing::GuiResult r = RunGui("--scenario trials/mariner.scenario --screenshot " + png, dir);
  ASSERT_EQ(r.code, 0) << r.err;
  Image image;
  ASSERT_TRUE(image.Load(png));
  EXPECT_EQ(image.width, 1280);
  EXPECT_EQ(image.height, 800);
  ExpectNotBlank(image);
  const Json sidecar = ReadSidecar(png);
  EXPECT_EQ(sidecar["tab"].AsString(), "trajectory");
  EXPECT_EQ(sidecar["state"]["manoeuvre"].AsString(), "turn:35");
  EXPECT_TRUE(sidecar["characteristics"]["imo"]["advance"]["pass"].AsBool());
  const Json* plot = FindPlot(sidecar, "trajectory");
  ASSERT_NE(plot, nullptr);
  EXPECT_TRUE((*plot)["equal_axes"].AsBool());
  const Json& t = (*plot)["transform"];
  EXPECT_NEAR(t["scale_x"].AsNumber(), -t["scale_y"].AsNumber(), 1e-9) << "axes are not equal";
  const Json* series = FindSeries(*plot, "simulated");
  ASSERT_NE(series, nullptr);

  // The sidecar's samples are the library's run through the sidecar's transform...
  const Trajectory run = LibraryRun("turn:35");
  const Json& points = (*series)["points"];
  ASSERT_EQ(points.size(), run.size());
  for (std::size_t i = 0; i < run.size(); ++i) {
    const auto p = Project(*plot, run[Channel::kY][i], run[Channel::kX][i]);
    ASSERT_NEAR(points[i][0].AsNumber(), p[0], 0.01) << i;
    ASSERT_NEAR(points[i][1].AsNumber(), p[1], 0.01) << i;
  }
  // ... and the pixels there are the trajectory colour; mirrored to the other side they are not.
  const Hits on = CountHits(image, *plot, run, 5);
  EXPECT_GT(on.inside, 100);
  EXPECT_GE(on.Fraction(), 0.95) << on.hits << " of " << on.inside;
  const Hits mirrored = CountClearHits(image, *plot, run, 5, Projected(*plot, run), true);
  EXPECT_GT(mirrored.inside, 30);
  EXPECT_LE(mirrored.Fraction(), 0.05) << mirrored.hits << " of " << mirrored.inside;
}

TEST(Screenshot, EditingACoefficientChangesTheDrawnTrajectory) {
  const std::string dir = shipfit::testing::TempDir("gui_edit");
  const std::string script = WriteText(dir, "edit.scenario", MarinerScenario("set-coefficient Nd -0.002\n"));
  const std::string png = dir + "/edited.png";
  const testing::GuiResult r = RunGui("--scenario " + script + " --screenshot " + png, dir);
  ASSERT_EQ(r.code, 0) << r.err;
  Image image;
  ASSERT_TRUE(image.Load(png));
  const Json sidecar = ReadSidecar(png);
  EXPECT_EQ(sidecar["state"]["edited"]["Nd"].AsNumber(), -0.002);
  const Json* plot = FindPlot(sidecar, "trajectory");
  ASSERT_NE(plot, nullptr);

  const Trajectory edited = LibraryRun("turn:35", "Nd", -0.002);
  const Trajectory original = LibraryRun("turn:35");
  const Json& points = (*FindSeries(*plot, "simulated"))["points"];
  ASSERT_EQ(points.size(), edited.size());
  const auto last = Project(*plot, edited[Channel::kY].back(), edited[Channel::kX].back());
  EXPECT_NEAR(points[edited.size() - 1][0].AsNumber(), last[0], 0.01);
  const Hits on = CountHits(image, *plot, edited, 5);
  EXPECT_GE(on.Fraction(), 0.95) << on.hits << " of " << on.inside;

  // Where the original track runs clear of the edited one, nothing orange is drawn any more.
  const Hits stale = CountClearHits(image, *plot, original, 5, Projected(*plot, edited), false);
  EXPECT_GT(stale.inside, 30) << "the edit hardly moves the track; the test would prove nothing";
  EXPECT_LE(stale.Fraction(), 0.05) << stale.hits << " of " << stale.inside << " original-track points are orange";
}

TEST(Screenshot, EveryTabRendersAndRecordsItsPlots) {
  const std::string dir = shipfit::testing::TempDir("gui_tabs");
  std::string script = MarinerScenario("trial trials/mariner/turn35.csv\n");
  for (const char* tab : {"histories", "characteristics", "coefficients", "sensitivity", "fit"}) {
    script += std::string("tab ") + tab + "\nscreenshot " + dir + "/" + tab + ".png\n";
  }
  const testing::GuiResult r = RunGui("--scenario " + WriteText(dir, "tabs.scenario", script), dir);
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* tab : {"histories", "characteristics", "coefficients", "sensitivity", "fit"}) {
    const std::string png = dir + "/" + tab + ".png";
    Image image;
    ASSERT_TRUE(image.Load(png)) << tab;
    ExpectNotBlank(image);
    EXPECT_EQ(ReadSidecar(png)["tab"].AsString(), tab);
  }
  const Json histories = ReadSidecar(dir + "/histories.png");
  for (const char* plot : {"history_psi", "history_r", "history_u", "history_v", "history_rudder", "history_drift"}) {
    const Json* p = FindPlot(histories, plot);
    ASSERT_NE(p, nullptr) << plot;
    // A trial records no drift angle; every other plot overlays it.
    if (std::string(plot) != "history_drift") {
      EXPECT_NE(FindSeries(*p, "measured"), nullptr) << plot << ": the overlaid trial is not drawn";
    }
  }
  EXPECT_NE(FindSeries(*FindPlot(histories, "history_rudder"), "commanded"), nullptr);
  EXPECT_NE(FindSeries(*FindPlot(histories, "history_drift"), "at the rudder"), nullptr);
  EXPECT_NE(FindPlot(ReadSidecar(dir + "/coefficients.png"), "coefficients_track"), nullptr);
  const Json sensitivity = ReadSidecar(dir + "/sensitivity.png")["sensitivity"];
  ASSERT_EQ(sensitivity["advance_m"].type(), Json::Type::kArray);
  EXPECT_GE(sensitivity["advance_m"].size(), 10u);
}

TEST(Screenshot, FitWorkflowEndsInTheSavedDatabase) {
  const std::string dir = shipfit::testing::TempDir("gui_fit");
  const std::string out = dir + "/tuned.xml";
  const std::string script = WriteText(dir, "fit.scenario",
                                       MarinerScenario("trial trials/mariner/turn35.csv\n") +
                                           "fit-free Nd,Nr\nfit-start\nfit-wait 600\ntab fit\nscreenshot " + dir +
                                           "/fit.png\nfit-accept\nsave " + out + "\n");
  const testing::GuiResult r = RunGui("--scenario " + script, dir);
  ASSERT_EQ(r.code, 0) << r.err;
  const Json sidecar = ReadSidecar(dir + "/fit.png");
  EXPECT_TRUE(sidecar["fit"]["converged"].AsBool());
  EXPECT_LT(sidecar["fit"]["final_cost"].AsNumber(), sidecar["fit"]["initial_cost"].AsNumber());
  EXPECT_NE(FindPlot(sidecar, "fit_track"), nullptr);
  const Database db = ReadDatabase(out);
  const Coefficient* nd = db.ships[0].sets[0].Find("Nd");
  EXPECT_EQ(nd->provenance, Provenance::kFitted);
  EXPECT_NEAR(nd->value(), sidecar["fit"]["values"]["Nd"].AsNumber(), 1e-6 * std::abs(nd->value()));
  EXPECT_NE(nd->source.find("shipfit-gui fit to trials/mariner/turn35.csv"), std::string::npos) << nd->source;
  EXPECT_EQ(db.ships[0].sets[0].Find("Yv")->provenance, Provenance::kPublished);
}

// Dragging re-simulates on every frame and reports the frame and simulation times. The times are
// measured and printed here but not asserted: speed is a benchmark figure (docs/gui.md gives the
// command and the measured numbers), never a timed unit test.
TEST(Latency, DraggingACoefficientReSimulatesEveryFrameAndReportsTimes) {
  const std::string dir = shipfit::testing::TempDir("gui_latency");
  for (const char* tab : {"coefficients", "trajectory"}) {
    const std::string script = WriteText(
        dir, std::string(tab) + ".scenario",
        "open coefficients/mariner.xml\nmanoeuvre turn:35\ntab " + std::string(tab) +
            "\nframes 5\ndrag-coefficient Nd 0.8 1.2 60\n");
    const testing::GuiResult r = RunGui("--scenario " + script + " --screenshot " + dir + "/" + tab + ".png", dir);
    ASSERT_EQ(r.code, 0) << r.err;
    std::printf("[%s tab] %s", tab, r.out.substr(0, r.out.find('\n') + 1).c_str());
    const Json drag = ReadSidecar(dir + "/" + tab + ".png")["drags"][0];
    EXPECT_EQ(drag["frames"].AsNumber(), 60);
    EXPECT_GT(drag["frame_mean_ms"].AsNumber(), 0.0) << tab;
    EXPECT_GT(drag["simulation_mean_ms"].AsNumber(), 0.0) << tab;
    EXPECT_NEAR(ReadSidecar(dir + "/" + tab + ".png")["state"]["edited"]["Nd"].AsNumber(), 1.2 * -139e-5, 1e-15);
  }
}

}  // namespace
}  // namespace shipfit::gui
