#include "shipfit/core/json.h"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "shipfit/core/error.h"

namespace shipfit {
namespace {

TEST(Json, RoundTripsNestedValues) {
  Json j = Json::Object();
  j.Set("a", 1.5).Set("b", "text \"quoted\"").Set("c", Json(std::vector<double>{1, 2, 3}));
  Json inner = Json::Object();
  inner.Set("pass", true);
  j.Set("imo", inner);
  const Json back = Json::Parse(j.Dump(), "test");
  EXPECT_DOUBLE_EQ(back["a"].AsNumber(), 1.5);
  EXPECT_EQ(back["b"].AsString(), "text \"quoted\"");
  EXPECT_EQ(back["c"].size(), 3u);
  EXPECT_TRUE(back["imo"]["pass"].AsBool());
  EXPECT_TRUE(back["missing"].IsNull());
}

TEST(Json, NonFiniteNumbersAreWrittenAsNull) {
  Json j = Json::Object();
  j.Set("x", std::numeric_limits<double>::quiet_NaN());
  EXPECT_NE(j.Dump().find("null"), std::string::npos);
}

TEST(Json, MalformedTextNamesTheSourceAndLine) {
  try {
    Json::Parse("{\n\"a\": }", "fit.json");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("fit.json:2"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace shipfit
