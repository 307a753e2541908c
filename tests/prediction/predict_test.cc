#include "shipfit/prediction/predict.h"

#include <cmath>
#include <memory>

#include <gtest/gtest.h>

#include "shipfit/coefficients/database.h"
#include "shipfit/core/angles.h"
#include "shipfit/core/error.h"
#include "shipfit/core/file.h"
#include "shipfit/manoeuvres/simulate.h"
#include "shipfit/models/linear_analysis.h"
#include "test_utilities/test_paths.h"

namespace shipfit {
namespace {

// The relative error of `metric` in a trial's prediction, or nullptr.
const CharacteristicError* ErrorOf(const TrialPrediction& t, const std::string& metric) {
  if (!t.errors_percent) return nullptr;
  for (const CharacteristicError& e : *t.errors_percent) {
    if (e.metric == metric) return &e;
  }
  return nullptr;
}

std::shared_ptr<const Model> Mariner(double nr = 0.0, double scale_nd = 1.0) {
  Database db = ReadDatabase(testing::SourcePath("coefficients/mariner.xml"));
  Ship& ship = db.ships.front();
  CoefficientSet& set = ship.FindSet("");
  if (nr != 0.0) set.Find("Nr")->quantity.value = nr;
  if (scale_nd != 1.0) set.Find("Nd")->quantity.value *= scale_nd;
  return BuildModel(ship, set, ModelOptions());
}

// A simulated run written as a trial file and read back, as `shipfit predict` would read it.
PredictionTrial AsTrial(Trajectory run, const std::string& name, const std::string& manoeuvre) {
  run.comments.clear();
  if (!manoeuvre.empty()) run.comments.push_back("manoeuvre: " + manoeuvre);
  // A folder per trial name: ctest runs the tests of this file in parallel processes.
  const std::string path = testing::TempDir("prediction_" + name) + "/" + name + ".csv";
  WriteFileAtomically(path, TrajectoryToCsv(run));
  return {path, ReadTrajectoryCsv(path)};
}

TEST(Predict, FromTheMeasuredStateReproducesASimulationStartedThere) {
  const auto model = Mariner();
  SimulationConfig config;
  ModelState<double> x0;
  x0 << 0.8 * model->design_speed(), 0.3, DegToRad(0.2), 120.0, -40.0, DegToRad(30.0), DegToRad(5.0);
  config.initial_state = x0;
  config.start_time = 20.0;
  Trajectory run;
  const SimulationStatus status = Simulate(*model, ManoeuvreSpec::Parse("turn:35"), config, &run);
  ASSERT_TRUE(status.ok()) << status.message;
  EXPECT_DOUBLE_EQ(run.t.front(), 20.0);
  EXPECT_DOUBLE_EQ(run[Channel::kX].front(), 120.0);
  run.execute_time = 20.0;
  PredictionSummary summary;
  Predict(*model, {AsTrial(run, "turn35_offset", "turn:35")}, PredictionOptions(), &summary);
  ASSERT_EQ(summary.trials.size(), 1u);
  const TrialPrediction& p = summary.trials[0];
  EXPECT_FALSE(p.diverged) << p.divergence_reason;
  EXPECT_EQ(p.mode, "replay");
  EXPECT_EQ(p.rudder_source, "delta_c_deg");
  EXPECT_NEAR(p.initial_state[kU], x0[kU], 1e-8);
  EXPECT_NEAR(p.initial_state[kPsi], x0[kPsi], 1e-8);
  EXPECT_EQ(p.samples_compared, static_cast<int>(run.size()));
  EXPECT_LT(p.position_rms_m, 1e-3);
  EXPECT_LT(p.heading_rms_deg, 1e-4);
  ASSERT_TRUE(p.errors_percent.has_value());
  ASSERT_NE(ErrorOf(p, "advance_m"), nullptr);
  EXPECT_LT(std::abs(ErrorOf(p, "advance_m")->percent.at(0).value()), 0.01);
  EXPECT_LT(std::abs(ErrorOf(p, "tactical_diameter_m")->percent.at(0).value()), 0.01);
  RecordProperty("position_rms_m", std::to_string(p.position_rms_m));
  std::printf("turn:35 from an offset state: position RMS %.3g m, heading RMS %.3g deg\n", p.position_rms_m,
              p.heading_rms_deg);
}

TEST(Predict, ReplaysTheActualRudderThroughTheServoWithLead) {
  // No delta_c_deg column: the actual angle is commanded with the servo lag compensated.
  const auto model = Mariner();
  SimulationConfig config;
  config.sample = 0.5;
  config.duration = 300.0;
  Trajectory run;
  ASSERT_TRUE(Simulate(*model, ManoeuvreSpec::Parse("turn:20"), config, &run).ok());
  run.extra.clear();
  PredictionOptions lead, plain;
  lead.initial_window = plain.initial_window = 0.0;
  plain.rudder_lead = false;
  PredictionSummary with_lead, without;
  Predict(*model, {AsTrial(run, "turn20_actual", "turn:20")}, lead, &with_lead);
  Predict(*model, {AsTrial(run, "turn20_actual", "turn:20")}, plain, &without);
  EXPECT_EQ(with_lead.trials[0].rudder_source, "delta_deg");
  std::printf("actual-rudder replay: position RMS %.3g m with lead, %.3g m without\n",
              with_lead.trials[0].position_rms_m, without.trials[0].position_rms_m);
  EXPECT_LT(with_lead.trials[0].position_rms_m, 0.5 * without.trials[0].position_rms_m);
  EXPECT_LT(with_lead.trials[0].position_rms_m, 0.5);
}

// Mean heading error (predicted - measured) over the last quarter of the record [deg]: the course
// drift, insensitive to the phase of the zigzag.
double CourseDrift(const TrialPrediction& p, const Trajectory& trial) {
  double sum = 0.0;
  int n = 0;
  for (std::size_t i = 0; i < p.predicted.size(); ++i) {
    if (p.predicted.t[i] < 0.75 * trial.t.back()) continue;
    sum += RadToDeg(p.predicted[Channel::kPsi][i] - trial[Channel::kPsi][i]);
    ++n;
  }
  return n > 0 ? sum / n : NAN;
}

TEST(Predict, ClosedLoopZigzagOfACourseUnstableShip) {
  // Nr from -166e-5 to -90e-5: C = Yv Nr - Nv Yr < 0, course-unstable.
  const auto unstable = Mariner(-90e-5);
  const LinearAnalysis linear = AnalyseLinear(*unstable, unstable->design_speed());
  ASSERT_TRUE(linear.has_stability_criterion);
  ASSERT_LT(linear.stability_criterion, 0.0);
  ASSERT_FALSE(linear.course_stable);
  SimulationConfig config;
  config.sample = 0.5;
  config.duration = 900.0;  // about seven switches
  Trajectory run;
  const SimulationStatus st = Simulate(*unstable, ManoeuvreSpec::Parse("zigzag:10/10"), config, &run);
  ASSERT_TRUE(st.ok()) << st.message;
  ASSERT_GE(st.execute_times.size(), 6u);
  const PredictionTrial trial = AsTrial(run, "zigzag_unstable", "zigzag:10/10");

  // The record starts with the rudder moving: the first sample is the state (window 0).
  PredictionOptions closed, replay;
  closed.initial_window = replay.initial_window = 0.0;
  replay.closed_loop = ClosedLoop::kOff;
  PredictionSummary c, r;
  Predict(*unstable, {trial}, closed, &c);
  Predict(*unstable, {trial}, replay, &r);
  EXPECT_EQ(c.trials[0].mode, "closed_loop");
  EXPECT_EQ(r.trials[0].mode, "replay");
  EXPECT_FALSE(c.trials[0].diverged);
  EXPECT_FALSE(r.trials[0].diverged);
  EXPECT_LT(c.trials[0].position_rms_m, 0.1);
  const CharacteristicError* os = ErrorOf(c.trials[0], "overshoots_deg");
  ASSERT_TRUE(os != nullptr && os->list);
  EXPECT_GE(os->percent.size(), 4u);
  for (std::size_t k = 0; k < os->percent.size(); ++k) {
    EXPECT_LT(std::abs(os->percent[k].value()), 0.5) << k;
  }
  // Even with the true model, replaying the rudder command sampled at 0.5 s (a switch between two
  // samples becomes a ramp) lets the unstable hull wander: the closed loop does not.
  EXPECT_GT(r.trials[0].position_rms_m, 10.0 * c.trials[0].position_rms_m);
  std::printf("unstable zigzag, true model: closed loop %.3g m, replay %.3g m\n", c.trials[0].position_rms_m,
              r.trials[0].position_rms_m);

  // A slightly different model (rudder yaw moment Nd 5 % lower): the closed loop keeps switching on
  // its own heading and stays a zigzag about the measured course (its phase slips, so its RMS is
  // not small); the replay of the recorded rudder drifts off course.
  const auto other = Mariner(-90e-5, 0.95);
  PredictionSummary c2, r2;
  Predict(*other, {trial}, closed, &c2);
  Predict(*other, {trial}, replay, &r2);
  const double drift_closed = CourseDrift(c2.trials[0], trial.trajectory);
  const double drift_replay = CourseDrift(r2.trials[0], trial.trajectory);
  std::printf("unstable zigzag, Nd x 0.95: closed loop %.3g m, course drift %.3g deg; replay %s%.3g m, drift %.3g deg\n",
              c2.trials[0].position_rms_m, drift_closed, r2.trials[0].diverged ? "DIVERGED " : "",
              r2.trials[0].position_rms_m, drift_replay);
  EXPECT_FALSE(c2.trials[0].diverged) << c2.trials[0].divergence_reason;
  ASSERT_TRUE(c2.trials[0].characteristics_predicted.zigzag.has_value());
  EXPECT_GE(c2.trials[0].characteristics_predicted.zigzag->overshoots.size(), 4u);
  EXPECT_LT(std::abs(drift_closed), 1.0);
  if (!r2.trials[0].diverged) {
    EXPECT_GT(std::abs(drift_replay), 2.0);
    EXPECT_GT(r2.trials[0].position_rms_m, 1.5 * c2.trials[0].position_rms_m);
  }
}

TEST(Predict, ClosedLoopZigzagAfterARecordedApproach) {
  // 40 s of recorded course-keeping rudder (3 deg) before the execute at t = 0, then zigzag 10/10
  // switched on the heading change from the execute: predicted by replaying the approach and
  // switching on the simulated heading from there.
  const auto model = Mariner();
  ManoeuvreSpec approach;
  approach.type = ManoeuvreType::kRudderTable;
  approach.text = "rudder:approach";
  approach.table_t = {-40.0, 0.0};
  approach.table_delta_deg = {3.0, 3.0};
  SimulationConfig config;
  config.sample = 0.5;
  config.initial_state = model->ApproachState(model->design_speed());
  config.start_time = -40.0;
  config.duration = 40.0;
  Trajectory run, zigzag;
  ASSERT_TRUE(Simulate(*model, approach, config, &run).ok());
  const std::size_t n = run.size() - 1;
  ModelState<double> xe;
  xe << run[Channel::kU][n], run[Channel::kV][n], run[Channel::kR][n], run[Channel::kX][n], run[Channel::kY][n],
      run[Channel::kPsi][n], run[Channel::kDelta][n];
  config.initial_state = xe;
  config.start_time = run.t[n];
  config.duration = 300.0;
  ASSERT_TRUE(Simulate(*model, ManoeuvreSpec::Parse("zigzag:10/10"), config, &zigzag).ok());
  for (std::size_t i = 1; i < zigzag.size(); ++i) {
    run.t.push_back(zigzag.t[i]);
    for (int c = 0; c < kNumChannels; ++c) run.data[c].push_back(zigzag.data[c][i]);
    for (std::size_t e = 0; e < run.extra.size(); ++e) run.extra[e].values.push_back(zigzag.extra[e].values[i]);
  }
  run.execute_time = 0.0;
  PredictionOptions options;
  options.initial_window = 0.0;
  PredictionSummary s;
  Predict(*model, {AsTrial(run, "zigzag_after_approach", "zigzag:10/10")}, options, &s);
  const TrialPrediction& p = s.trials[0];
  EXPECT_EQ(p.mode, "closed_loop");
  EXPECT_DOUBLE_EQ(p.start_time, -40.0);
  EXPECT_DOUBLE_EQ(p.execute_time, 0.0);
  EXPECT_FALSE(p.diverged) << p.divergence_reason;
  EXPECT_LT(p.position_rms_m, 0.1);
  ASSERT_TRUE(ErrorOf(p, "overshoots_deg") != nullptr && ErrorOf(p, "overshoots_deg")->list);
  EXPECT_LT(std::abs(ErrorOf(p, "overshoots_deg")->percent.at(0).value()), 0.5);
  std::printf("zigzag after a 40 s recorded approach: position RMS %.3g m\n", p.position_rms_m);
}

TEST(Predict, RecognisesAZigzagFromTheRudder) {
  const auto model = Mariner();
  SimulationConfig config;
  config.sample = 0.5;
  Trajectory run;
  ASSERT_TRUE(Simulate(*model, ManoeuvreSpec::Parse("zigzag:-20/20"), config, &run).ok());
  const PredictionTrial trial = AsTrial(run, "zigzag_nocomment", "");
  double t_exec = 0.0;
  const std::optional<ManoeuvreSpec> spec = RecogniseManoeuvre(trial.trajectory, &t_exec);
  ASSERT_TRUE(spec.has_value());
  EXPECT_EQ(spec->type, ManoeuvreType::kZigzag);
  EXPECT_EQ(spec->side, -1);
  EXPECT_DOUBLE_EQ(spec->rudder_deg, 20.0);
  EXPECT_NEAR(spec->check_deg, 20.0, 0.5);
  PredictionSummary s;
  Predict(*model, {trial}, PredictionOptions(), &s);
  EXPECT_EQ(s.trials[0].manoeuvre_source, "recognised from the rudder");
  Trajectory turn;
  ASSERT_TRUE(Simulate(*model, ManoeuvreSpec::Parse("turn:-35"), config, &turn).ok());
  const std::optional<ManoeuvreSpec> t = RecogniseManoeuvre(AsTrial(turn, "turn_nocomment", "").trajectory, &t_exec);
  ASSERT_TRUE(t.has_value());
  EXPECT_EQ(t->text, "turn:-35");
  EXPECT_EQ(s.trials[0].mode, "closed_loop");
  EXPECT_LT(s.trials[0].position_rms_m, 0.5);
}

TEST(Predict, DivergenceIsReportedWithItsTime) {
  const auto model = Mariner();
  SimulationConfig config;
  config.sample = 1.0;
  Trajectory run;
  ASSERT_TRUE(Simulate(*model, ManoeuvreSpec::Parse("turn:35"), config, &run).ok());
  const PredictionTrial trial = AsTrial(run, "turn35", "turn:35");
  const auto absurd = Mariner(+5000e-5);  // a yaw "damping" that feeds the yaw rate
  PredictionSummary s;
  Predict(*absurd, {trial}, PredictionOptions(), &s);
  const TrialPrediction& p = s.trials[0];
  ASSERT_TRUE(p.diverged);
  EXPECT_GT(p.divergence_time, run.t.front());
  EXPECT_LT(p.divergence_time, run.t.back());
  EXPECT_FALSE(p.divergence_reason.empty());
  EXPECT_TRUE(std::isnan(p.position_rms_m));
  EXPECT_EQ(s.diverged, 1);
  EXPECT_TRUE(std::isnan(s.median_position_rms_m));
  const Json j = Json::Parse(ToJson(s).Dump(), "PRED.json");
  EXPECT_TRUE(j["trials"][0]["diverged"].AsBool());
  EXPECT_TRUE(j["trials"][0]["position_rms_m"].IsNull());
  EXPECT_NEAR(j["trials"][0]["divergence_time_s"].AsNumber(), p.divergence_time, 1e-9);
  EXPECT_EQ(j["summary"]["diverged"].AsNumber(), 1.0);
  EXPECT_NE(s.Table().find("DIVERGED"), std::string::npos);
  std::printf("absurd model: diverged at t = %.2f s: %s\n", p.divergence_time, p.divergence_reason.c_str());
}

TEST(Predict, PredJsonKeys) {
  const auto model = Mariner();
  SimulationConfig config;
  Trajectory run;
  ASSERT_TRUE(Simulate(*model, ManoeuvreSpec::Parse("turn:35"), config, &run).ok());
  PredictionSummary s;
  Predict(*model, {AsTrial(run, "a", "turn:35"), AsTrial(run, "b", "turn:35")}, PredictionOptions(), &s);
  const Json j = Json::Parse(ToJson(s).Dump(), "PRED.json");
  ASSERT_EQ(j["trials"].size(), 2u);
  for (const char* key : {"file", "position_rms_m", "position_rms_L", "heading_rms_deg", "diverged",
                          "divergence_time_s", "divergence_reason", "characteristics_measured",
                          "characteristics_predicted", "errors_percent"}) {
    EXPECT_TRUE(j["trials"][0].Has(key)) << key;
  }
  for (const char* key : {"median_position_rms_m", "median_position_rms_L", "median_heading_rms_deg", "diverged"}) {
    EXPECT_TRUE(j["summary"].Has(key)) << key;
  }
  EXPECT_EQ(j["trials"][0]["errors_percent"]["advance_m"].type(), Json::Type::kNumber);
  EXPECT_EQ(j["trials"][0]["errors_percent"]["tactical_diameter_m"].type(), Json::Type::kNumber);
  EXPECT_EQ(j["summary"]["diverged"].AsNumber(), 0.0);
  EXPECT_NEAR(j["summary"]["median_position_rms_L"].AsNumber(), s.trials[0].position_rms_m / model->length(), 1e-12);
}

TEST(Predict, MmgTrialWithRecordedRevolutions) {
  Database db = ReadDatabase(testing::SourcePath("coefficients/kvlcc2.xml"));
  const Ship& ship = db.FindShip("kvlcc2-7m");
  const auto model = BuildModel(ship, ship.FindSet(""), ModelOptions());
  SimulationConfig config;
  config.sample = 0.5;
  config.inputs.SetSelfPropelled();
  Trajectory run;
  const SimulationStatus st = Simulate(*model, ManoeuvreSpec::Parse("turn:35"), config, &run);
  ASSERT_TRUE(st.ok()) << st.message;
  ASSERT_NE(run.FindExtra("n_rps"), nullptr);
  const PredictionTrial trial = AsTrial(run, "kvlcc2_turn35", "turn:35");
  PredictionSummary s;
  PredictionOptions first_sample;  // the record starts at the execute: its first sample is the state
  first_sample.initial_window = 0.0;
  Predict(*model, {trial}, first_sample, &s);
  EXPECT_FALSE(s.trials[0].diverged) << s.trials[0].divergence_reason;
  EXPECT_LT(s.trials[0].position_rms_L, 1e-4);
  std::printf("KVLCC2 7 m turn:35 from itself: position RMS %.3g m\n", s.trials[0].position_rms_m);
  // Without the revolutions the MMG model cannot run: the error names them.
  Trajectory no_n = trial.trajectory;
  no_n.extra.clear();
  try {
    Predict(*model, {{"no_n.csv", no_n}}, PredictionOptions(), &s);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("revolutions"), std::string::npos) << e.what();
  }
}

TEST(Predict, BadInput) {
  const auto model = Mariner();
  PredictionSummary s;
  EXPECT_THROW(Predict(*model, {}, PredictionOptions(), &s), InputError);
  SimulationConfig config;
  config.duration = 50;
  Trajectory run;
  ASSERT_TRUE(Simulate(*model, ManoeuvreSpec::Parse("turn:35"), config, &run).ok());
  run.weight.assign(run.size(), 0.0);
  EXPECT_THROW(Predict(*model, {{"masked.csv", run}}, PredictionOptions(), &s), InputError);
  run.weight.clear();
  run.data[static_cast<int>(Channel::kX)].clear();
  EXPECT_THROW(Predict(*model, {{"nox.csv", run}}, PredictionOptions(), &s), InputError);
}

}  // namespace
}  // namespace shipfit
