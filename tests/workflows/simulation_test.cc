// RunManoeuvre: the run file and RUN.json of `shipfit simulate`, from the library.
#include "shipfit/workflows/simulation.h"

#include <gtest/gtest.h>

#include "shipfit/analysis/manoeuvre_characteristics.h"
#include "shipfit/coefficients/database.h"
#include "shipfit/core/error.h"
#include "test_utilities/shipped_ship.h"
#include "test_utilities/test_paths.h"

namespace shipfit {
namespace {

// The shipped Mariner (test_utilities/shipped_ship.h).
struct Mariner : testing::ShippedShip {
  Mariner() : testing::ShippedShip("coefficients/mariner.xml") {}
};

TEST(RunManoeuvre, MarinerTurnMatchesTheCli) {
  const Mariner m;
  ManoeuvreRunOptions options;
  options.source = "coefficients/mariner.xml";
  options.command = "shipfit simulate --ship coefficients/mariner.xml --manoeuvre turn:35";
  ManoeuvreRunResult result;
  RunManoeuvre(m.ship, m.set, *m.model, ManoeuvreSpec::Parse("turn:35"), options, &result);
  ASSERT_TRUE(result.status.ok()) << result.status.message;
  // The numbers `shipfit simulate --ship coefficients/mariner.xml --manoeuvre turn:35` prints.
  EXPECT_EQ(result.status.statistics.steps, 269);
  EXPECT_EQ(result.run.size(), 841u);
  EXPECT_NEAR(result.status.approach_speed, 7.7175, 1e-12);
  const Json& j = result.summary;
  EXPECT_NEAR(j["advance_m"].AsNumber(), 570.179070037, 1e-6);
  EXPECT_NEAR(j["transfer_m"].AsNumber(), 420.230712398, 1e-6);
  EXPECT_NEAR(j["tactical_diameter_m"].AsNumber(), 1029.21587912, 1e-6);
  EXPECT_NEAR(j["t90_s"].AsNumber(), 116.153538546, 1e-6);
  EXPECT_NEAR(j["steady_turning_diameter_m"].AsNumber(), 1111.44198567, 1e-6);
  EXPECT_EQ(j["ship"].AsString(), "mariner");
  EXPECT_EQ(j["set"].AsString(), "chislett1965-nonlinear");
  EXPECT_EQ(j["integrator"].AsString(), "dopri");
  EXPECT_EQ(j["integrator_steps"].AsNumber(), 269.0);
  EXPECT_EQ(j["status"].AsString(), "complete");
  EXPECT_EQ(j["model_family"].AsString(), "abkowitz");
  EXPECT_TRUE(j["rpm_rps"].IsNull());
  EXPECT_NE(result.characteristics_text.find("tactical diameter"), std::string::npos);
  EXPECT_EQ(result.run.Comment("manoeuvre"), "turn:35");
  EXPECT_EQ(result.run.Comment("integrator"), "dopri tolerance 1e-06");
  EXPECT_EQ(result.run.Comment("revolutions"), "none");
  EXPECT_EQ(result.run.Comment("command"), options.command);
  ASSERT_FALSE(result.run.comments.empty());
  EXPECT_EQ(result.run.comments.front().rfind("shipfit ", 0), 0u);
  EXPECT_FALSE(result.run.extra.empty());

  // The same characteristics as Simulate() + ComputeCharacteristics().
  Trajectory direct;
  Simulate(*m.model, ManoeuvreSpec::Parse("turn:35"), SimulationConfig(), &direct);
  std::string text;
  const ManoeuvreCharacteristics d =
      ComputeCharacteristics(direct, ManoeuvreSpec::Parse("turn:35"), m.model->length(), 7.7175, &text);
  EXPECT_EQ(d.turning->advance.value(), j["advance_m"].AsNumber());
  EXPECT_EQ(text, result.characteristics_text);
}

TEST(RunManoeuvre, NoiseMakesASyntheticTrial) {
  const Mariner m;
  ManoeuvreRunOptions options;
  options.noise = "psi=0.1,x=1";
  options.seed = 7;
  ManoeuvreRunResult noisy, clean;
  RunManoeuvre(m.ship, m.set, *m.model, ManoeuvreSpec::Parse("turn:35"), options, &noisy);
  options.noise.clear();
  RunManoeuvre(m.ship, m.set, *m.model, ManoeuvreSpec::Parse("turn:35"), options, &clean);
  EXPECT_TRUE(noisy.run.extra.empty());
  EXPECT_NE(noisy.run.comments.back().find("SYNTHETIC TRIAL"), std::string::npos);
  EXPECT_NE(noisy.run[Channel::kX][10], clean.run[Channel::kX][10]);
  EXPECT_EQ(noisy.run[Channel::kU][10], clean.run[Channel::kU][10]);
  // The characteristics are those of the clean run.
  EXPECT_EQ(noisy.summary["advance_m"].AsNumber(), clean.summary["advance_m"].AsNumber());
  options.noise = "q=1";
  EXPECT_THROW(RunManoeuvre(m.ship, m.set, *m.model, ManoeuvreSpec::Parse("turn:35"), options, &noisy), InputError);
}

TEST(RunManoeuvre, RudderBeyondTheLimitAndDivergenceAreInputErrors) {
  Mariner m;
  ManoeuvreRunOptions options;
  options.source = "mariner.xml";
  ManoeuvreRunResult result;
  try {
    RunManoeuvre(m.ship, m.set, *m.model, ManoeuvreSpec::Parse("turn:60"), options, &result);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("(mariner.xml, ship 'mariner')"), std::string::npos) << e.what();
  }
  m.db.ships[0].sets[0].Find("Nr")->quantity = Quantity::FromValue(0.05);
  m.db.ships[0].sets[0].Find("Nv")->quantity = Quantity::FromValue(-0.2);
  const auto wild = BuildModel(m.db.ships[0], m.db.ships[0].sets[0], ModelOptions());
  try {
    RunManoeuvre(m.db.ships[0], m.db.ships[0].sets[0], *wild, ManoeuvreSpec::Parse("turn:35"), options, &result);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("mariner.xml: ship 'mariner', set "), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("diverged at t ="), std::string::npos) << e.what();
  }
  options.allow_failure = true;
  RunManoeuvre(m.db.ships[0], m.db.ships[0].sets[0], *wild, ManoeuvreSpec::Parse("turn:35"), options, &result);
  EXPECT_FALSE(result.status.ok());
  EXPECT_EQ(result.summary.type(), Json::Type::kNull);
}

}  // namespace
}  // namespace shipfit
