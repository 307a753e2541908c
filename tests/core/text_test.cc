#include "shipfit/core/text.h"

#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "shipfit/core/angles.h"
#include "shipfit/core/enum_table.h"

namespace shipfit {
namespace {

TEST(ParseDouble, AcceptsNumbersAndRejectsEverythingElse) {
  double x = 0;
  EXPECT_TRUE(ParseDouble(" -748e-5 ", &x));
  EXPECT_DOUBLE_EQ(x, -748e-5);
  EXPECT_FALSE(ParseDouble("", &x));
  EXPECT_FALSE(ParseDouble("1.0abc", &x));
  EXPECT_FALSE(ParseDouble("nan", &x));
  EXPECT_FALSE(ParseDouble("inf", &x));
  EXPECT_FALSE(ParseDouble("1e999", &x));
}

TEST(ParseDecimal, AcceptsDecimalNotationOnly) {
  double x = 0;
  for (const char* good : {"1", " -748e-5 ", "+2.5", ".5", "5.", "1E+3", "-0"}) {
    EXPECT_TRUE(ParseDecimal(good, &x)) << good;
  }
  EXPECT_TRUE(ParseDecimal("-1160e-5", &x));
  EXPECT_DOUBLE_EQ(x, -0.0116);
  for (const char* bad : {"0x10", "-0x1.8p-7", "0X1P3", "inf", "infinity", "nan", "nan(1)", "", ".", "e5", "1e",
                          "1e+", "1.0abc", "1 2", "--1", "1e999"}) {
    EXPECT_FALSE(ParseDecimal(bad, &x)) << bad;
  }
  EXPECT_TRUE(IsDecimalNumber("1e999"));  // the notation is fine; the value is not finite
}

TEST(EditDistance, CountsEditsAndSwapsWithoutCase) {
  EXPECT_EQ(EditDistance("", ""), 0u);
  EXPECT_EQ(EditDistance("Nr", "Nr"), 0u);
  EXPECT_EQ(EditDistance("nr", "Nr"), 0u);
  EXPECT_EQ(EditDistance("Nrr", "Nr"), 1u);    // deletion
  EXPECT_EQ(EditDistance("Yv", "Yvv"), 1u);    // insertion
  EXPECT_EQ(EditDistance("Yv", "Nv"), 1u);     // substitution
  EXPECT_EQ(EditDistance("Nvr", "Nrv"), 1u);   // adjacent swap
  EXPECT_EQ(EditDistance("kitten", "sitting"), 3u);
  EXPECT_EQ(EditDistance("", "abc"), 3u);
}

TEST(ClosestName, SuggestsOnlyCloseNames) {
  const std::vector<std::string> names = {"Xu", "Yv", "Yr", "Nv", "Nr", "Nru", "Nrrr"};
  EXPECT_EQ(ClosestName("Nrr", names), "Nr");  // Nr, Nru and Nrrr are one edit away: the first
  EXPECT_EQ(ClosestName("nr", names), "Nr");
  EXPECT_EQ(ClosestName("Nxyz", names), "");  // three edits from any: no guess
  EXPECT_EQ(ClosestName("Nr", {}), "");
  EXPECT_EQ(ClosestName("tactical_diamter_m", {"advance_m", "tactical_diameter_m"}), "tactical_diameter_m");
  EXPECT_EQ(ClosestName("Zz", names), "");
  EXPECT_EQ(UnknownNameHint("Nrr", {"Yv", "Nr"}, "the set has"), "; did you mean Nr? (the set has Yv or Nr)");
  EXPECT_EQ(UnknownNameHint("Zz", {"Xu", "Yv", "Nr"}, "the set has"), " (the set has Xu, Yv or Nr)");
}

TEST(FormatDouble, ReadsBackExactly) {
  for (double v : {0.1, 1.0 / 3.0, -798e-5, 123456.789, 1e-300}) {
    double back = 0;
    ASSERT_TRUE(ParseDouble(FormatDouble(v), &back));
    EXPECT_EQ(back, v);
  }
}

TEST(NormalizeAngle, WrapsToMinusPiPi) {
  EXPECT_NEAR(NormalizeAngle(3.0 * kPi / 2.0), -kPi / 2.0, 1e-15);
  EXPECT_NEAR(NormalizeAngle(-3.0 * kPi / 2.0), kPi / 2.0, 1e-15);
  EXPECT_NEAR(NormalizeAngle(kPi), kPi, 1e-15);
}

enum class Colour { kRed, kBlue };
constexpr EnumEntry<Colour> kColourTable[] = {{Colour::kRed, "red"}, {Colour::kBlue, "blue"}};

TEST(EnumTable, RoundTripsEveryEntry) {
  for (const auto& entry : kColourTable) {
    Colour c;
    ASSERT_TRUE(EnumFromString(kColourTable, entry.name, &c));
    EXPECT_EQ(c, entry.value);
    EXPECT_EQ(EnumToString(kColourTable, c), entry.name);
  }
  Colour c;
  EXPECT_FALSE(EnumFromString(kColourTable, "green", &c));
  EXPECT_EQ(JoinNames(EnumNames(kColourTable)), "red or blue");
}

}  // namespace
}  // namespace shipfit
