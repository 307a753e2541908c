// A model family defined only here, registered through the public API (RegisterModelFamily), and
// driven through the same entry points as the built-in ones: the database reads and writes its
// sets (model="toy"), RunManoeuvre simulates it, RunFitWorkflow fits it and Predict predicts with
// it. Nothing in the library names it (docs/simulation.md, "Adding a model family").
#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "shipfit/coefficients/database.h"
#include "shipfit/coefficients/schema.h"
#include "shipfit/core/angles.h"
#include "shipfit/core/error.h"
#include "shipfit/manoeuvres/simulate.h"
#include "shipfit/models/model.h"
#include "shipfit/prediction/predict.h"
#include "shipfit/workflows/fit.h"
#include "shipfit/workflows/simulation.h"

namespace shipfit {
namespace {

// A linear 3-DOF model with seven dimensional coefficients (L, U0 from the particulars):
//   du/dt = Xu (u - U0),  dv/dt = Yv v + Yr r + Yd U0 delta,  dr/dt = (Nv v + Nr r + Nd U0 delta) / L.
constexpr const char* kNames[] = {"Xu", "Yv", "Yr", "Yd", "Nv", "Nr", "Nd"};

class ToyModel : public ModelFamily<ToyModel> {
 public:
  static ToyModel Build(const Ship& ship, const CoefficientSet& set, const ModelOptions& options) {
    ToyModel model;
    model.BuildCommon(ship, set, "toy", options);
    for (int k = 0; k < 7; ++k) {
      model.index_[k] = model.IndexOf(kNames[k]);
      if (model.index_[k] < 0) {
        throw InputError(Context(ship, set) + ": missing toy coefficient " + std::string(kNames[k]));
      }
    }
    return model;
  }

  template <typename T>
  void AccelerationsT(const Coefficients<T>& c, const T& u, const T& v, const T& r, const T& /*psi*/,
                      const T& delta, const InputSample& /*in*/, const T& /*approach_speed*/, T accel[3],
                      ModelOutputs<T>* out) const {
    using std::atan2;
    using std::sqrt;
    const double u0 = design_speed();
    accel[0] = c[index_[0]] * (u - u0);
    accel[1] = c[index_[1]] * v + c[index_[2]] * r + c[index_[3]] * u0 * delta;
    accel[2] = (c[index_[4]] * v + c[index_[5]] * r + c[index_[6]] * u0 * delta) / length();
    if (out != nullptr) {
      out->speed = sqrt(u * u + v * v);
      out->drift = atan2(-v, u);
      out->drift_rudder = out->drift;
      out->effective_rudder = delta;
    }
  }

 private:
  int index_[7] = {-1, -1, -1, -1, -1, -1, -1};
};

FamilyTraits ToyTraits() {
  FamilyTraits f;
  f.name = "toy";
  f.models = {{"toy", false}};
  f.noun = "toy";
  f.description = "toy (a linear 3-DOF test model)";
  f.docs = "tests/models/toy_family_test.cc";
  f.named = {{"Xu", "1/s", "surge damping"},         {"Yv", "1/s", "sway damping", 1},
             {"Yr", "m/s", "sway force of the yaw rate", 1}, {"Yd", "1/s", "sway force of the rudder"},
             {"Nv", "1/s", "yaw moment of the sway", 1},     {"Nr", "m/s", "yaw damping", 1},
             {"Nd", "1/s", "yaw moment of the rudder"}};
  f.ranges = {{"Nr", {-std::numeric_limits<double>::infinity(), 0.0, "yaw damping (negative)"}}};
  return f;
}

// Registered once for the whole test program (the registry is global).
const FamilyTraits& Toy() {
  static const FamilyTraits& row = RegisterModelFamily(
      ToyTraits(), [](const Ship& ship, const CoefficientSet& set, const ModelOptions& options) {
        return std::shared_ptr<const Model>(std::make_shared<const ToyModel>(ToyModel::Build(ship, set, options)));
      });
  return row;
}

// The toy ship; `nr` is the value of Nr in the set (truth -20).
std::string ToyXml(const std::string& nr) {
  return R"(<?xml version="1.0" encoding="UTF-8"?>
<shipfit_database version="1">
  <ship id="toyship" name="A toy ship">
    <particulars>
      <particular name="L" value="100" unit="m"/>
      <particular name="U0" value="5" unit="m/s"/>
      <particular name="rudder_max_deg" value="35" unit="deg"/>
      <particular name="rudder_rate_max_degps" value="5" unit="deg/s"/>
    </particulars>
    <coefficient_set name="toy-set" model="toy">
      <coefficient name="Xu" value="-0.05"/>
      <coefficient name="Yv" value="-0.1"/>
      <coefficient name="Yr" value="-1"/>
      <coefficient name="Yd" value="0.02"/>
      <coefficient name="Nv" value="-0.5"/>
      <coefficient name="Nr" value=")" +
         nr + R"("/>
      <coefficient name="Nd" value="0.2"/>
    </coefficient_set>
  </ship>
</shipfit_database>
)";
}

TEST(ToyFamily, TheDatabaseReadsChecksAndWritesItsSets) {
  Toy();
  const Database db = ParseDatabase(ToyXml("-20"), "toy.xml");
  const CoefficientSet& set = db.FindShip("").FindSet("");
  EXPECT_EQ(&set.family(), &Toy());
  EXPECT_EQ(FindFamilyOfModel("toy"), &Toy());
  EXPECT_FALSE(set.LinearTermsOnly());
  EXPECT_NE(DatabaseToXml(db).find("<coefficient_set name=\"toy-set\" model=\"toy\">"), std::string::npos);
  EXPECT_NE(ModelAttributeChoices().find("or toy (the toy family)"), std::string::npos);
  // Its schema is checked on load, like a built-in family's.
  std::string xml = ToyXml("-20");
  xml.replace(xml.find("\"Nd\""), 4, "\"Ndd\"");
  try {
    ParseDatabase(xml, "toy.xml");
    FAIL() << "Ndd accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("'Ndd' is an Abkowitz term, not a coefficient of model=\"toy\""),
              std::string::npos)
        << e.what();
  }
  // A second registration of the name or the attribute is refused.
  EXPECT_THROW(RegisterFamily(ToyTraits()), InputError);
}

TEST(ToyFamily, RunManoeuvreSimulatesATurnToStarboard) {
  Toy();
  const Database db = ParseDatabase(ToyXml("-20"), "toy.xml");
  const Ship& ship = db.FindShip("");
  const CoefficientSet& set = ship.FindSet("");
  const std::shared_ptr<const Model> model = BuildModel(ship, set, ModelOptions());
  EXPECT_FALSE(model->NeedsRevolutions());
  ManoeuvreRunOptions options;
  options.source = "toy.xml";
  ManoeuvreRunResult result;
  RunManoeuvre(ship, set, *model, ManoeuvreSpec::Parse("turn:35"), options, &result);
  ASSERT_TRUE(result.status.ok()) << result.status.message;
  EXPECT_EQ(result.summary["model_family"].AsString(), "toy");
  ASSERT_GT(result.run.size(), 10u);
  EXPECT_GT(result.run[Channel::kPsi].back(), DegToRad(90.0));  // a starboard rudder turns to starboard
}

// A synthetic trial of the truth (Nr = -20), sampled at 1 s without noise.
Trial TruthTrial(const std::string& spec, double duration) {
  const Database truth = ParseDatabase(ToyXml("-20"), "truth.xml");
  const auto model = BuildModel(truth.FindShip(""), truth.FindShip("").FindSet(""), ModelOptions());
  SimulationConfig config;
  config.integrator.tolerance = 1e-10;
  config.duration = duration;
  config.extra_channels = false;
  Trajectory run;
  const SimulationStatus status = Simulate(*model, ManoeuvreSpec::Parse(spec), config, &run);
  EXPECT_TRUE(status.ok()) << status.message;
  return PrepareTrial(spec, run);
}

TEST(ToyFamily, RunFitWorkflowRecoversNrFromASyntheticTrial) {
  Toy();
  const Database start = ParseDatabase(ToyXml("-26"), "toy.xml");  // 30 % off
  const std::vector<Trial> trials = {TruthTrial("zigzag:10/10", 200)};
  FitWorkflowOptions options;
  options.setup.free = "Nr";
  options.identification.verbose = false;
  FitWorkflowResult result;
  RunFitWorkflow(start, "", "", trials, options, &result);
  ASSERT_TRUE(result.summary.converged) << result.summary.BriefReport();
  ASSERT_EQ(result.fitted.size(), 1u);
  EXPECT_NEAR(result.fitted[0].value, -20.0, 0.02);
  EXPECT_EQ(result.report["model_family"].AsString(), "toy");
  EXPECT_EQ(result.database.FindShip("").FindSet("").model, "toy");
  // The free-set preset asks the row: the named coefficients of degree 1.
  EXPECT_EQ(SelectFreeCoefficients(start.FindShip("").FindSet(""), "linear", ""),
            (std::vector<std::string>{"Yv", "Yr", "Nv", "Nr"}));
}

TEST(ToyFamily, PredictReproducesAHeldOutTrialWithTheTruth) {
  Toy();
  const Database truth = ParseDatabase(ToyXml("-20"), "truth.xml");
  const auto model = BuildModel(truth.FindShip(""), truth.FindShip("").FindSet(""), ModelOptions());
  const Trial trial = TruthTrial("turn:20", 150);
  PredictionSummary summary;
  Predict(*model, {PredictionTrial{"turn20.csv", trial.data}}, PredictionOptions(), &summary);
  ASSERT_EQ(summary.trials.size(), 1u);
  EXPECT_FALSE(summary.trials[0].diverged) << summary.trials[0].divergence_reason;
  EXPECT_LT(summary.trials[0].position_rms_m, 1.0);
}

}  // namespace
}  // namespace shipfit
