// The options structs check every range once, in IsValid(), with a message that begins with the
// name of the field (shipfit/core/options.h): one bad value per field, the defaults valid.
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "shipfit/analysis/sensitivity.h"
#include "shipfit/analysis/uncertainty.h"
#include "shipfit/core/options.h"
#include "shipfit/identification/identify.h"
#include "shipfit/integrators/integrator.h"
#include "shipfit/manoeuvres/simulate.h"
#include "shipfit/prediction/predict.h"
#include "shipfit/workflows/crossval.h"

namespace shipfit {
namespace {

template <typename Options>
struct BadValue {
  std::string field;  // the message begins with it
  std::function<void(Options*)> set;
};

template <typename Options>
void ExpectEachFieldNamed(const Options& defaults, const std::vector<BadValue<Options>>& cases) {
  std::string why;
  EXPECT_TRUE(defaults.IsValid(&why)) << why;
  for (const BadValue<Options>& c : cases) {
    Options o = defaults;
    c.set(&o);
    why.clear();
    EXPECT_FALSE(o.IsValid(&why)) << c.field;
    EXPECT_EQ(why.rfind(c.field + " ", 0), 0u) << c.field << ": " << why;
  }
}

TEST(OptionsIsValid, IntegratorOptions) {
  using O = IntegratorOptions;
  ExpectEachFieldNamed<O>(O(), {{"tolerance", [](O* o) { o->tolerance = 1.0; }},
                                {"tolerance", [](O* o) { o->tolerance = 1e-20; }},
                                {"step", [](O* o) { o->step = 1e-9; }},
                                {"step", [](O* o) { o->step = 11.0; }},
                                {"max_step", [](O* o) { o->max_step = -1.0; }},
                                {"initial_step", [](O* o) { o->initial_step = -1.0; }},
                                {"max_steps", [](O* o) { o->max_steps = 0; }},
                                {"step_control.safety", [](O* o) { o->step_control.safety = 1.5; }},
                                {"step_control.min_factor", [](O* o) { o->step_control.min_factor = 0.0; }},
                                {"step_control.max_factor", [](O* o) { o->step_control.max_factor = 0.5; }},
                                {"step_control.exponent", [](O* o) { o->step_control.exponent = 0.0; }},
                                {"step_control.min_relative_step", [](O* o) { o->step_control.min_relative_step = 1.0; }}});
  std::string why;
  O o;
  o.tolerance = 1.0;
  o.IsValid(&why);
  EXPECT_EQ(why, "tolerance must be in [1e-14, 0.1], got 1");
}

TEST(OptionsIsValid, SimulationConfig) {
  using O = SimulationConfig;
  ExpectEachFieldNamed<O>(O(), {{"tolerance", [](O* o) { o->integrator.tolerance = 0.5; }},
                                {"approach_speed", [](O* o) { o->approach_speed = -1.0; }},
                                {"approach_speed", [](O* o) { o->approach_speed = 1000.0; }},
                                {"duration", [](O* o) { o->duration = -1.0; }},
                                {"duration", [](O* o) { o->duration = 1e12; }},
                                {"sample", [](O* o) { o->sample = 1e-9; }},
                                {"sample", [](O* o) { o->sample = 100.0; }},
                                {"duration", [](O* o) { o->duration = 1e5, o->sample = 1e-3; }},
                                {"max_duration", [](O* o) { o->max_duration = 0.0; }},
                                {"start_time", [](O* o) { o->start_time = std::numeric_limits<double>::infinity(); }},
                                {"initial_state", [](O* o) {
                                   o->initial_state = ModelState<double>::Zero();
                                   o->neutral_rudder = true;
                                 }}});
}

TEST(OptionsIsValid, IdentificationOptions) {
  using O = IdentificationOptions;
  ExpectEachFieldNamed<O>(O(), {{"initial_window", [](O* o) { o->initial_window = 0.0; }},
                                {"envelope_speed", [](O* o) { o->envelope_speed = -1.0; }},
                                {"envelope_yaw", [](O* o) { o->envelope_yaw = -1.0; }},
                                {"cluster_length", [](O* o) { o->cluster_length = -1.0; }},
                                {"sigmas:", [](O* o) { o->sigmas.u = 0.0; }},
                                {"segment_length", [](O* o) { o->segment_length = 0.0; }},
                                {"max_step", [](O* o) { o->max_step = 61.0; }},
                                {"reference_speed", [](O* o) { o->reference_speed = -1.0; }},
                                {"reference_speed", [](O* o) { SetReferenceSpeed(1000.0, o); }},
                                {"loss_scale", [](O* o) { o->loss = LossType::kHuber, o->loss_scale = 0.0; }},
                                {"max_iterations", [](O* o) { o->max_iterations = 0; }},
                                {"max_iterations", [](O* o) { o->max_iterations = 100000; }},
                                {"threads", [](O* o) { o->threads = 0; }},
                                {"threads", [](O* o) { o->threads = 257; }},
                                {"continuity_factor", [](O* o) { o->continuity_factor = -1.0; }}});
}

TEST(OptionsIsValid, SensitivityOptions) {
  using O = SensitivityOptions;
  ExpectEachFieldNamed<O>(O(), {{"relative_step", [](O* o) { o->relative_step = 0.5; }},
                                {"zero_coefficient_step", [](O* o) { o->zero_coefficient_step = 0.0; }},
                                {"tornado_fraction", [](O* o) { o->tornado_fraction = 1.0; }},
                                {"threads", [](O* o) { o->threads = -1; }},
                                {"threads", [](O* o) { o->threads = 1000; }},
                                {"tolerance", [](O* o) { o->simulation.integrator.tolerance = 1.0; }},
                                {"store:", [](O* o) { o->simulation.store = false; }}});
}

TEST(OptionsIsValid, UncertaintyOptions) {
  using O = UncertaintyOptions;
  ExpectEachFieldNamed<O>(O(), {{"samples", [](O* o) { o->samples = 1; }},
                                {"samples", [](O* o) { o->samples = 2000000; }},
                                {"threads", [](O* o) { o->threads = 257; }},
                                {"sample", [](O* o) { o->simulation.sample = 0.0; }}});
}

TEST(OptionsIsValid, PredictionOptions) {
  using O = PredictionOptions;
  ExpectEachFieldNamed<O>(O(), {{"initial_window", [](O* o) { o->initial_window = -1.0; }},
                                {"tolerance", [](O* o) { o->integrator.tolerance = 0.5; }},
                                {"reference_speed", [](O* o) { o->reference_speed = -1.0; }},
                                {"speed_factor", [](O* o) { o->speed_factor = 1.0; }},
                                {"horizons", [](O* o) { o->horizons = {10.0, 0.0}; }}});
}

TEST(OptionsIsValid, CrossValidationOptions) {
  using O = CrossValidationOptions;
  O defaults;
  defaults.prediction.horizons = {10.0, 30.0};
  ExpectEachFieldNamed<O>(defaults, {{"folds", [](O* o) { o->folds = "1"; }},
                                     {"folds", [](O* o) { o->folds = "two"; }},
                                     {"threads", [](O* o) { o->threads = -1; }},
                                     {"horizons:", [](O* o) { o->prediction.horizons.clear(); }},
                                     {"initial_window", [](O* o) { o->prediction.initial_window = 700.0; }}});
}

TEST(OptionsIsValid, WithOptionNamePrefixesTheFieldItNames) {
  const std::vector<OptionName> names = {{"step", "--step"}, {"max_step", "--max-step"}, {"tolerance", "--tolerance"}};
  EXPECT_EQ(WithOptionName("tolerance must be in [1e-14, 0.1]", names), "--tolerance: tolerance must be in [1e-14, 0.1]");
  EXPECT_EQ(WithOptionName("max_step must be in (0, 60] s", names), "--max-step: max_step must be in (0, 60] s");
  EXPECT_EQ(WithOptionName("step must be in [0.0001, 10] s", names), "--step: step must be in [0.0001, 10] s");
  EXPECT_EQ(WithOptionName("threads must be in [1, 256]", names), "threads must be in [1, 256]");  // not bound
  EXPECT_EQ(WithOptionName("stepping is off", names), "stepping is off");                        // a word, not the field
}

}  // namespace
}  // namespace shipfit
