#include "shipfit/coefficients/term.h"

#include <gtest/gtest.h>

namespace shipfit {
namespace {

TEST(Term, NamesSpellTheirMonomials) {
  Term t;
  std::string why;
  ASSERT_TRUE(ParseTermName("Yvvr", &t, &why));
  EXPECT_EQ(t.equation, Equation::kY);
  EXPECT_EQ(t.pv, 2);
  EXPECT_EQ(t.pr, 1);
  EXPECT_FALSE(t.OddInRudder());
  ASSERT_TRUE(ParseTermName("Xuvd", &t, &why));
  EXPECT_EQ(t.pu + t.pv + t.pd, 3);
  EXPECT_TRUE(t.OddInRudder());
  ASSERT_TRUE(ParseTermName("N0uu", &t, &why));
  EXPECT_EQ(t.pu, 2);
  EXPECT_EQ(t.Degree(), 2);
  ASSERT_TRUE(ParseTermName("Y0", &t, &why));
  EXPECT_EQ(t.Degree(), 0);
  EXPECT_FALSE(t.IsLinear());
  ASSERT_TRUE(ParseTermName("Nrdot", &t, &why));
  EXPECT_EQ(t.acceleration, AccelerationTerm::kNrdot);
  EXPECT_TRUE(t.IsLinear());
  ASSERT_TRUE(ParseTermName("Yd", &t, &why));
  EXPECT_TRUE(t.IsLinear());
  EXPECT_TRUE(t.OddInRudder());
}

TEST(Term, BadNamesAreRejectedWithAReason) {
  Term t;
  std::string why;
  for (const char* bad : {"", "Y", "Zv", "Yvq", "Xvdot", "Kp"}) {
    EXPECT_FALSE(ParseTermName(bad, &t, &why)) << bad;
    EXPECT_FALSE(why.empty());
  }
}

TEST(Term, CanonicalNamesIdentifyTheSameTerm) {
  Term a, b;
  std::string why;
  ASSERT_TRUE(ParseTermName("Nvr", &a, &why));
  ASSERT_TRUE(ParseTermName("Nrv", &b, &why));
  EXPECT_EQ(CanonicalTermName(a), CanonicalTermName(b));
}

}  // namespace
}  // namespace shipfit
