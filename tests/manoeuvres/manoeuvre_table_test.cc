#include "shipfit/manoeuvres/manoeuvre.h"

#include <set>
#include <string>

#include <gtest/gtest.h>

#include "shipfit/characteristics/characteristics.h"
#include "shipfit/core/file.h"
#include "test_utilities/test_paths.h"

namespace shipfit {
namespace {

// A form of the row's type with the row's defaults (a rudder table names a file that exists).
ManoeuvreForm FormOf(const ManoeuvreTraits& row, const std::string& table) {
  ManoeuvreForm form;
  for (const ManoeuvreParameter& p : row.parameters) form.*p.value = p.default_value;
  form.Choose(row.type);
  if (row.file_hint != nullptr) form.table_file = table;
  return form;
}

std::string RudderTable() {
  const std::string path = testing::TempDir("manoeuvre_table") + "/rudder.csv";
  WriteFileAtomically(path, "t_s,delta_deg\n0,0\n10,-15\n60,-15\n");
  return path;
}

TEST(ManoeuvreTable, EveryTypeHasOneRowNamedAsItsSpec) {
  std::set<std::string> names;
  for (const auto& entry : kManoeuvreTypeTable) {
    const ManoeuvreTraits& row = TraitsOf(entry.value);
    EXPECT_EQ(row.type, entry.value);
    EXPECT_EQ(std::string(row.grammar).rfind(entry.name, 0), 0u) << row.grammar;
    EXPECT_TRUE(names.insert(row.display_name).second) << row.display_name;
    // The spec's numbers or its file: never both.
    EXPECT_FALSE(row.file_hint != nullptr && !row.parameters.empty()) << entry.name;
    EXPECT_FALSE(row.sided && row.parameters.empty()) << entry.name;
    EXPECT_EQ(row.has_characteristics, !row.default_metrics.empty()) << entry.name;
    for (const std::string& metric : row.default_metrics) {
      EXPECT_TRUE(KindDefinesMetric(row.characteristics, metric)) << entry.name << ": " << metric;
    }
  }
  EXPECT_EQ(ManoeuvreTypes().size(), names.size());
}

TEST(ManoeuvreTable, EveryRowsSpecTextRoundTripsThroughParse) {
  const std::string table = RudderTable();
  for (const ManoeuvreTraits& row : ManoeuvreTypes()) {
    for (int side : {1, -1}) {
      ManoeuvreForm form = FormOf(row, table);
      form.side = side;
      const std::string text = form.Spec();
      SCOPED_TRACE(text);
      const ManoeuvreSpec spec = ManoeuvreSpec::Parse(text);
      EXPECT_EQ(spec.type, row.type);
      EXPECT_EQ(spec.text, text);
      for (const ManoeuvreParameter& p : row.parameters) EXPECT_DOUBLE_EQ(spec.*p.parsed, form.*p.value) << p.label;
      if (row.sided) EXPECT_EQ(spec.side, side);
      const ManoeuvreForm back = ManoeuvreForm::FromSpec(spec);
      EXPECT_EQ(back.type, row.type);
      EXPECT_EQ(back.Spec(), text);
      if (!row.sided) break;
    }
  }
}

TEST(ManoeuvreTable, FormWritesTheSpecTextsTheGuiWrote) {
  ManoeuvreForm form;
  EXPECT_EQ(form.Spec(), "turn:35");
  form.side = -1;
  form.Choose(ManoeuvreType::kZigzag);  // 35 deg is above the zigzag's 20: its defaults 10/10
  EXPECT_EQ(form.Spec(), "zigzag:-10/10");
  form.rudder_deg = 20;
  form.check_deg = 5;
  form.Choose(ManoeuvreType::kPullout);
  EXPECT_EQ(form.Spec(), "pullout:-20");
  form.Choose(ManoeuvreType::kZigzag);  // 20 deg is kept
  EXPECT_EQ(form.Spec(), "zigzag:-20/5");
  form.Choose(ManoeuvreType::kSpiral);
  EXPECT_EQ(form.Spec(), "spiral:25/600");
  form.Choose(ManoeuvreType::kStop);
  EXPECT_EQ(form.Spec(), "stop:-8/5");
  form.Choose(ManoeuvreType::kRudderTable);
  form.table_file = "r.csv";
  EXPECT_EQ(form.Spec(), "rudder:r.csv");
}

}  // namespace
}  // namespace shipfit
