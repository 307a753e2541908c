// Windowed held-out prediction (PredictionOptions::horizons, `shipfit predict --horizon`): the cutting of a
// record into windows at its edges, gaps and masked samples, and the windows of a model's own run.
#include <cmath>

#include <gtest/gtest.h>

#include "shipfit/coefficients/database.h"
#include "shipfit/core/angles.h"
#include "shipfit/manoeuvres/simulate.h"
#include "shipfit/prediction/predict.h"
#include "test_utilities/test_paths.h"

namespace shipfit {
namespace {

// A record sampled every dt from t0 to t1 (a straight run along north at 1 m/s).
Trajectory Record(double t0, double t1, double dt) {
  Trajectory r;
  for (int i = 0; t0 + i * dt <= t1 + 1e-9; ++i) {
    const double t = t0 + i * dt;
    r.t.push_back(t);
    r[Channel::kX].push_back(t);
    r[Channel::kY].push_back(0.0);
    r[Channel::kPsi].push_back(0.0);
    r[Channel::kDelta].push_back(0.0);
  }
  return r;
}

TEST(PredictionWindows, NonOverlappingWindowsAndTheRemainderIsDropped) {
  const Trajectory r = Record(0.0, 95.0, 0.5);
  const auto w = CutWindows(r, 30.0);
  ASSERT_EQ(w.size(), 3u);  // [0, 30], [30.5, 60.5], [61, 91]; 91.5..95 is shorter than 30 s
  EXPECT_DOUBLE_EQ(r.t[w[0].first], 0.0);
  EXPECT_DOUBLE_EQ(r.t[w[0].second], 30.0);
  EXPECT_DOUBLE_EQ(r.t[w[1].first], 30.5);
  EXPECT_DOUBLE_EQ(r.t[w[1].second], 60.5);
  EXPECT_DOUBLE_EQ(r.t[w[2].first], 61.0);
  EXPECT_DOUBLE_EQ(r.t[w[2].second], 91.0);
  EXPECT_TRUE(CutWindows(r, 100.0).empty());  // longer than the record
  EXPECT_EQ(CutWindows(r, 95.0).size(), 1u);  // exactly the record
}

TEST(PredictionWindows, AWindowNeverCrossesAGapAndStartsAndEndsOnMeasuredSamples) {
  // Samples from 0 to 40 s and from 100 to 140 s (a 60 s gap), a masked stretch from 110 to 112 s, and a
  // missing position at 130 s.
  Trajectory a = Record(0.0, 40.0, 1.0), b = Record(100.0, 140.0, 1.0);
  Trajectory r = a;
  for (std::size_t i = 0; i < b.size(); ++i) {
    r.t.push_back(b.t[i]);
    for (Channel c : {Channel::kX, Channel::kY, Channel::kPsi, Channel::kDelta}) r[c].push_back(b[c][i]);
  }
  r.weight.assign(r.size(), 1.0);
  for (std::size_t i = 0; i < r.size(); ++i) {
    if (r.t[i] >= 110.0 && r.t[i] <= 112.0) r.weight[i] = 0.0;
    if (r.t[i] == 130.0) r[Channel::kX][i] = std::nan("");
  }
  const auto w = CutWindows(r, 20.0);
  for (const auto& [s, e] : w) {
    EXPECT_FALSE(r.t[s] < 40.5 && r.t[e] > 40.5) << r.t[s];  // no window over the gap
    EXPECT_GT(r.Weight(s), 0.0);
    EXPECT_GT(r.Weight(e), 0.0);
    EXPECT_TRUE(std::isfinite(r[Channel::kX][s]) && std::isfinite(r[Channel::kX][e]));
    EXPECT_NEAR(r.t[e] - r.t[s], 20.0, 1e-9);
  }
  // 0-20, 21-41? no (the record ends at 40): one window before the gap; after it 100-120, then 121-141 is
  // too long: one window.
  ASSERT_EQ(w.size(), 2u);
  EXPECT_DOUBLE_EQ(r.t[w[0].first], 0.0);
  EXPECT_DOUBLE_EQ(r.t[w[1].first], 100.0);
}

// A model predicts the windows of its own run to the integrator's accuracy, at every horizon.
TEST(PredictionWindows, TheWindowsOfAModelsOwnRunAreReproduced) {
  Database db = ReadDatabase(testing::SourcePath("coefficients/mariner.xml"));
  const Ship& ship = db.ships.front();
  const auto model = BuildModel(ship, ship.FindSet(""), ModelOptions());
  SimulationConfig config;
  config.duration = 400.0;
  config.sample = 0.1;  // the recorded command is replayed linearly between samples: switches need fine samples
  Trajectory run;
  ASSERT_TRUE(Simulate(*model, ManoeuvreSpec::Parse("zigzag:20/20"), config, &run).ok());
  run.comments.clear();
  PredictionOptions options;
  options.horizons = {30.0, 90.0};
  options.initial_window = 0.0;
  PredictionSummary summary;
  Predict(*model, {{"zz.csv", run}}, options, &summary);
  ASSERT_EQ(summary.horizons.size(), 2u);
  EXPECT_EQ(summary.horizons[0].windows, 13);  // 0-30, 30.1-60.1, ..., 361.2-391.2; the rest is short
  EXPECT_EQ(summary.horizons[1].windows, 4);
  for (const HorizonSummary& h : summary.horizons) {
    EXPECT_EQ(h.diverged, 0);
    // Within 5e-4 of the distance run (the command's switches fall between samples and are replayed linearly).
    EXPECT_LT(h.endpoint_rms_m, 5e-4 * model->design_speed() * h.horizon) << h.horizon << " " << h.endpoint_rms_m;
    EXPECT_NEAR(h.endpoint_mse_m2, h.endpoint_rms_m * h.endpoint_rms_m, 1e-15);
  }
  for (const WindowPrediction& w : summary.windows) EXPECT_NEAR(w.end - w.start, w.horizon, 1e-9);
  const Json j = ToJson(summary);
  EXPECT_EQ(j["windows"].size(), summary.windows.size());
  EXPECT_TRUE(j["horizons"][0].Has("endpoint_mse_m2"));
}

}  // namespace
}  // namespace shipfit
