// The texts of the identification options: shooting, loss, termination, solver defaults.
#include <string>

#include <gtest/gtest.h>

#include "shipfit/core/error.h"
#include "shipfit/identification/identify.h"

namespace shipfit {
namespace {

std::string ShootingError(const std::string& text) {
  IdentificationOptions options;
  try {
    ParseShooting(text, "--shooting", &options);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

std::string LossError(const std::string& text, const std::string& what = "--loss") {
  IdentificationOptions options;
  try {
    ParseLoss(text, what, &options);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(ParseShooting, ReadsSingleMultipleAndAuto) {
  IdentificationOptions options;
  ParseShooting("single", "--shooting", &options);
  EXPECT_EQ(options.shooting, ShootingType::kSingle);
  EXPECT_EQ(ShootingToString(options), "single");
  ParseShooting("multiple:30", "--shooting", &options);
  EXPECT_EQ(options.shooting, ShootingType::kMultiple);
  EXPECT_EQ(options.segment_length, 30.0);
  EXPECT_EQ(ShootingToString(options), "multiple:30");
  ParseShooting("multiple:1", "--shooting", &options);
  EXPECT_EQ(options.segment_length, 1.0);
  ParseShooting("multiple:1e4", "--shooting", &options);
  EXPECT_EQ(options.segment_length, 1e4);
  ParseShooting("multiple:12.5", "--shooting", &options);
  EXPECT_EQ(options.segment_length, 12.5);
  EXPECT_EQ(ShootingToString(options), "multiple:12.5");
  ParseShooting("auto", "--shooting", &options);
  EXPECT_EQ(options.shooting, ShootingType::kAuto);
  EXPECT_EQ(ShootingToString(options), "auto");
  // The defaults read back as themselves.
  EXPECT_EQ(ShootingToString(IdentificationOptions()), "auto");
  IdentificationOptions multiple;
  multiple.shooting = ShootingType::kMultiple;
  EXPECT_EQ(ShootingToString(multiple), "multiple:60");
}

TEST(ParseShooting, ErrorsNameTheOptionAndTheText) {
  EXPECT_EQ(ShootingError("x"), "--shooting: 'x' is not single, multiple:SEGMENT_S or auto");
  EXPECT_EQ(ShootingError(""), "--shooting: '' is not single, multiple:SEGMENT_S or auto");
  EXPECT_EQ(ShootingError("multiple"), "--shooting: 'multiple' is not single, multiple:SEGMENT_S or auto");
  EXPECT_EQ(ShootingError("multiple:"), "--shooting: 'multiple:' is not single, multiple:SEGMENT_S or auto");
  EXPECT_EQ(ShootingError("multiple:0x10"), "--shooting: 'multiple:0x10' is not single, multiple:SEGMENT_S or auto");
  EXPECT_EQ(ShootingError("Single"), "--shooting: 'Single' is not single, multiple:SEGMENT_S or auto");
  EXPECT_EQ(ShootingError("multiple:0.5"), "--shooting: 'multiple:0.5': the segment length must be in [1, 1e4] s");
  EXPECT_EQ(ShootingError("multiple:10001"), "--shooting: 'multiple:10001': the segment length must be in [1, 1e4] s");
  EXPECT_EQ(ShootingError("multiple:-60"), "--shooting: 'multiple:-60': the segment length must be in [1, 1e4] s");
  IdentificationOptions options;
  EXPECT_THROW(ParseShooting("bad", "shooting", &options), InputError);
  try {
    ParseShooting("bad", "shooting", &options);
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "shooting: 'bad' is not single, multiple:SEGMENT_S or auto");
  }
}

TEST(ParseLoss, ReadsNoneHuberAndCauchy) {
  IdentificationOptions options;
  ParseLoss("huber:2.5", "--loss", &options);
  EXPECT_EQ(options.loss, LossType::kHuber);
  EXPECT_EQ(options.loss_scale, 2.5);
  ParseLoss("cauchy:0.1", "--loss", &options);
  EXPECT_EQ(options.loss, LossType::kCauchy);
  EXPECT_EQ(options.loss_scale, 0.1);
  ParseLoss("none", "--loss", &options);
  EXPECT_EQ(options.loss, LossType::kNone);
}

TEST(ParseLoss, ErrorsNameTheOptionAndTheText) {
  for (const std::string bad : {"x", "", "huber", "huber:", "huber:0", "huber:-1", "cauchy:abc", "cauchy:inf",
                                "tukey:1", "Huber:1", "none:1"}) {
    EXPECT_EQ(LossError(bad), "--loss: '" + bad + "' is not none, huber:S or cauchy:S");
  }
  EXPECT_EQ(LossError("x", "loss"), "loss: 'x' is not none, huber:S or cauchy:S");
}

TEST(IdentificationTables, NamesAreTheFitJsonStrings) {
  EXPECT_EQ(EnumToString(kIdentificationTerminationTable, IdentificationTermination::kConvergence), "CONVERGENCE");
  EXPECT_EQ(EnumToString(kIdentificationTerminationTable, IdentificationTermination::kNoConvergence),
            "NO_CONVERGENCE");
  EXPECT_EQ(EnumToString(kIdentificationTerminationTable, IdentificationTermination::kFailure), "FAILURE");
  EXPECT_EQ(EnumToString(kIdentificationTerminationTable, IdentificationTermination::kUserSuccess), "USER_SUCCESS");
  EXPECT_EQ(EnumToString(kIdentificationTerminationTable, IdentificationTermination::kUserFailure), "USER_FAILURE");
  EXPECT_EQ(JoinNames(EnumNames(kShootingTypeTable)), JoinNames({"single", "multiple", "auto"}));
  EXPECT_EQ(JoinNames(EnumNames(kLossTypeTable)), JoinNames({"none", "huber", "cauchy"}));
  LossType loss = LossType::kNone;
  EXPECT_TRUE(EnumFromString(kLossTypeTable, "cauchy", &loss));
  EXPECT_EQ(loss, LossType::kCauchy);
}

TEST(SolverSettings, DefaultsAreTheTunedValues) {
  const SolverSettings s;
  EXPECT_EQ(s.multiple_shooting_linear_solver, ceres::SPARSE_NORMAL_CHOLESKY);
  EXPECT_EQ(s.single_shooting_linear_solver, ceres::DENSE_QR);
  EXPECT_EQ(s.trust_region_strategy, ceres::LEVENBERG_MARQUARDT);
  EXPECT_EQ(s.initial_trust_region_radius, 1e8);
  EXPECT_EQ(s.max_num_consecutive_invalid_steps, 20);
  EXPECT_EQ(s.function_tolerance, 1e-10);
  EXPECT_EQ(s.gradient_tolerance, 1e-12);
  EXPECT_EQ(s.parameter_tolerance, 1e-10);
  EXPECT_EQ(s.gradient_check_relative_precision, 1e-3);
  EXPECT_EQ(s.gradient_check_numeric_derivative_relative_step_size, 1e-7);
}

}  // namespace
}  // namespace shipfit
