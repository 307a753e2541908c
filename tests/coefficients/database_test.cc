#include "shipfit/coefficients/database.h"

#include <cstdio>
#include <fstream>

#include <gtest/gtest.h>

#include "shipfit/core/error.h"
#include "shipfit/core/file.h"
#include "test_utilities/test_paths.h"

namespace shipfit {
namespace {

const std::string kMariner = "coefficients/mariner.xml";

TEST(Database, ShippedMarinerHasBothSetsWithProvenance) {
  const Database db = ReadDatabase(testing::SourcePath(kMariner));
  const Ship& ship = db.FindShip("");
  EXPECT_EQ(ship.id, "mariner");
  ASSERT_EQ(ship.sets.size(), 2u);
  const CoefficientSet& first = ship.FindSet("");
  EXPECT_EQ(first.model, "nonlinear");
  EXPECT_EQ(first.rudder_sign, RudderSign::kPort);
  EXPECT_EQ(first.coefficients.size(), 45u);
  EXPECT_EQ(first.Find("Yv")->quantity.text, "-1160e-5");
  EXPECT_DOUBLE_EQ(first.Find("Yv")->value(), -0.0116);
  EXPECT_EQ(first.Find("Yv")->provenance, Provenance::kPublished);
  EXPECT_FALSE(first.citation.empty());
  EXPECT_EQ(ship.FindSet("chislett1965-linear").model, "linear");
  EXPECT_DOUBLE_EQ(*ship.Get("L"), 160.93);
}

TEST(Database, RoundTripPreservesEveryValueText) {
  const Database db = ReadDatabase(testing::SourcePath(kMariner));
  const std::string xml = DatabaseToXml(db);
  const Database back = ParseDatabase(xml, "roundtrip");
  EXPECT_EQ(DatabaseToXml(back), xml);
  const auto& a = db.ships[0].sets[0].coefficients;
  const auto& b = back.ships[0].sets[0].coefficients;
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i].quantity.text, b[i].quantity.text);
  // Texts are the ones in the file, not a reformatting: "798e-5" stays "798e-5".
  EXPECT_NE(xml.find("value=\"798e-5\""), std::string::npos);
}

TEST(Database, WriteIsAtomicAndKeepsBackup) {
  const std::string dir = testing::TempDir("db_write");
  const std::string path = dir + "/db.xml";
  Database db = ReadDatabase(testing::SourcePath(kMariner));
  WriteDatabase(db, path);
  db.ships[0].sets[0].Find("Yv")->quantity = Quantity::FromValue(-0.012);
  WriteDatabase(db, path, /*keep_backup=*/true);
  EXPECT_EQ(ReadDatabase(path).ships[0].sets[0].Find("Yv")->quantity.text, "-0.012");
  EXPECT_EQ(ReadDatabase(path + ".bak").ships[0].sets[0].Find("Yv")->quantity.text, "-1160e-5");
}

// Replaces the first occurrence of `from` in the Mariner file and expects a load error that
// mentions every string in `expected`.
void ExpectError(const std::string& from, const std::string& to, const std::vector<std::string>& expected,
                 bool last_occurrence = false) {
  std::string text = ReadFile(testing::SourcePath(kMariner));
  const auto pos = last_occurrence ? text.rfind(from) : text.find(from);
  ASSERT_NE(pos, std::string::npos) << from;
  text.replace(pos, from.size(), to);
  try {
    ParseDatabase(text, "bad.xml");
    FAIL() << "no error for " << to;
  } catch (const InputError& e) {
    for (const auto& s : expected) EXPECT_NE(std::string(e.what()).find(s), std::string::npos) << e.what();
  }
}

TEST(Database, ErrorsNameFileLineAndElement) {
  ExpectError("name=\"Yvvr\"", "name=\"Yvqr\"", {"bad.xml:", "Yvqr", "<coefficient>"});
  ExpectError("name=\"Nru\"", "name=\"Nrvv\"", {"duplicate", "Nrvv"});
  ExpectError("value=\"-1160e-5\"", "value=\"-11x60e-5\"", {"-11x60e-5", "not a finite number"});
  ExpectError("value=\"-1160e-5\"", "value=\"nan\"", {"not a finite number"});
  ExpectError("model=\"nonlinear\"", "model=\"quadratic\"", {"quadratic", "linear or nonlinear"});
  ExpectError("rudder_sign=\"port\"", "rudder_sign=\"left\"", {"left", "starboard or port"});
  ExpectError("<particular name=\"L\" value=\"160.93\" unit=\"m\"/>", "", {"missing particular L"});
  ExpectError("<particular name=\"U0\"", "<particular name=\"Uzero\"", {"unknown particular 'Uzero'"});
  ExpectError("unit=\"m/s\"", "unit=\"kn\"", {"m/s", "kn"});
  ExpectError("<coefficient name=\"Nr\" value=\"-166e-5\"", "<coefficient name=\"Nrr\" value=\"-166e-5\"",
              {"not a linear term", "Nrr"}, /*last_occurrence=*/true);
  ExpectError("</shipfit_database>", "", {"malformed XML"});
  ExpectError("provenance=\"published\"", "provenance=\"guessed\"", {"guessed"});
}

TEST(Database, ErrorLineNumberIsTheOffendingElement) {
  std::string text = ReadFile(testing::SourcePath(kMariner));
  const std::string from = "name=\"Yvvr\"";
  const auto pos = text.find(from);
  int line = 1;
  for (std::size_t i = 0; i < pos; ++i) line += text[i] == '\n';
  text.replace(pos, from.size(), "name=\"Yvvz\"");
  try {
    ParseDatabase(text, "bad.xml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.xml:" + std::to_string(line) + ":"), std::string::npos) << e.what();
  }
}

TEST(Database, MissingShipOrSetIsNamed) {
  const Database db = ReadDatabase(testing::SourcePath(kMariner));
  EXPECT_THROW(db.FindShip("esso-osaka"), InputError);
  EXPECT_THROW(db.FindShip("").FindSet("nope"), InputError);
}

}  // namespace
}  // namespace shipfit
