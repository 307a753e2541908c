// WriteBack: fitted values into a set with their provenance, as `shipfit fit` writes them.
#include "shipfit/workflows/write_back.h"

#include <gtest/gtest.h>

#include "shipfit/coefficients/database.h"
#include "shipfit/core/error.h"
#include "test_utilities/test_paths.h"

namespace shipfit {
namespace {

TEST(WriteBack, SevenDigitTextProvenanceSourceAndDate) {
  Database db = ReadDatabase(testing::SourcePath("coefficients/mariner.xml"));
  CoefficientSet& set = db.ships[0].sets[0];
  WriteBackOptions options;
  options.source = FitSource("shipfit", {"a.csv", "b.csv"});
  options.date = "2026-01-02";
  WriteBack({{"Nr", -0.00166, -0.0017123456789, 1.23456e-5, false}, {"Yd", 0.00278, 0.003, -1.0, true}}, options,
            &set);
  const Coefficient* nr = set.Find("Nr");
  EXPECT_EQ(nr->quantity.text, "-0.001712346");
  EXPECT_DOUBLE_EQ(nr->quantity.value, -0.001712346);
  ASSERT_TRUE(nr->std_error.has_value());
  EXPECT_EQ(nr->std_error->text, "1.23e-05");
  EXPECT_DOUBLE_EQ(nr->std_error->value, 1.23e-5);
  EXPECT_EQ(nr->provenance, Provenance::kFitted);
  EXPECT_EQ(nr->source, "shipfit fit to a.csv b.csv");
  EXPECT_EQ(nr->date, "2026-01-02");
  const Coefficient* yd = set.Find("Yd");
  EXPECT_EQ(yd->quantity.text, "0.003");
  EXPECT_FALSE(yd->std_error.has_value());  // none given: the set had none and keeps none
  EXPECT_EQ(set.Find("Nv")->provenance, Provenance::kPublished);

  options.date.clear();
  WriteBack({{"Nv", 0.0, -0.00264, -1.0, false}}, options, &set);
  EXPECT_EQ(set.Find("Nv")->date, TodayUtc());
  EXPECT_EQ(TodayUtc().size(), 10u);
}

TEST(WriteBack, UnknownNameThrowsAndChangesNothing) {
  Database db = ReadDatabase(testing::SourcePath("coefficients/mariner.xml"));
  CoefficientSet& set = db.ships[0].sets[0];
  const Coefficient before = *set.Find("Nr");
  WriteBackOptions options;
  options.source = "x";
  try {
    WriteBack({{"Nr", 0.0, -0.002, -1.0, false}, {"Nope", 0.0, 1.0, -1.0, false}}, options, &set);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("'Nope'"), std::string::npos) << e.what();
  }
  EXPECT_EQ(set.Find("Nr")->quantity.text, before.quantity.text);
  EXPECT_EQ(set.Find("Nr")->provenance, before.provenance);
}

}  // namespace
}  // namespace shipfit
