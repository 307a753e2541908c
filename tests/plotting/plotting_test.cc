// The SVG figures read back with tinyxml2: well-formed, equal axes of the trajectory plot, ship
// outlines to scale, dimension lines with the values of ComputeCharacteristics, zigzag overshoots,
// the Okabe-Ito palette.
#include <algorithm>
#include <cmath>
#include <functional>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <tinyxml2.h>

#include "shipfit/models/abkowitz_model.h"
#include "shipfit/analysis/manoeuvre_characteristics.h"
#include "shipfit/coefficients/database.h"
#include "shipfit/core/error.h"
#include "shipfit/manoeuvres/simulate.h"
#include "shipfit/plotting/figure.h"
#include "shipfit/plotting/plots.h"
#include "shipfit/trials/trajectory.h"
#include "test_utilities/test_paths.h"

namespace shipfit {
namespace {

using tinyxml2::XMLDocument;
using tinyxml2::XMLElement;

bool HasClass(const XMLElement* e, const std::string& cls) {
  const char* c = e->Attribute("class");
  if (c == nullptr) return false;
  std::istringstream in(c);
  std::string token;
  while (in >> token) {
    if (token == cls) return true;
  }
  return false;
}

void Walk(const XMLElement* e, const std::function<void(const XMLElement*)>& f) {
  f(e);
  for (const XMLElement* c = e->FirstChildElement(); c != nullptr; c = c->NextSiblingElement()) Walk(c, f);
}

std::vector<const XMLElement*> ByClass(const XMLElement* root, const std::string& cls) {
  std::vector<const XMLElement*> out;
  Walk(root, [&](const XMLElement* e) {
    if (HasClass(e, cls)) out.push_back(e);
  });
  return out;
}

std::vector<std::pair<double, double>> Points(const XMLElement* polygon) {
  std::vector<std::pair<double, double>> pts;
  std::istringstream in(polygon->Attribute("points"));
  std::string pair;
  while (in >> pair) {
    const auto comma = pair.find(',');
    pts.emplace_back(std::stod(pair.substr(0, comma)), std::stod(pair.substr(comma + 1)));
  }
  return pts;
}

struct Parsed {
  XMLDocument doc;
  const XMLElement* root = nullptr;
};

void Parse(const std::string& svg, Parsed* p) {
  ASSERT_EQ(p->doc.Parse(svg.c_str(), svg.size()), tinyxml2::XML_SUCCESS) << p->doc.ErrorStr();
  p->root = p->doc.RootElement();
  ASSERT_NE(p->root, nullptr);
  EXPECT_STREQ(p->root->Name(), "svg");
}

// Pixels per data unit along one axis, from the first and last tick marks of a panel.
double TickScale(const XMLElement* axes, const char* tick_class, bool x) {
  const std::vector<const XMLElement*> ticks = ByClass(axes, tick_class);
  EXPECT_GE(ticks.size(), 3u) << tick_class;
  if (ticks.size() < 2) return 0.0;
  const XMLElement* a = ticks.front();
  const XMLElement* b = ticks.back();
  const double pa = a->DoubleAttribute(x ? "x1" : "y1"), pb = b->DoubleAttribute(x ? "x1" : "y1");
  const double va = a->DoubleAttribute("data-value"), vb = b->DoubleAttribute("data-value");
  return std::abs(pb - pa) / std::abs(vb - va);
}

class PlotTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    db_ = new Database(ReadDatabase(testing::SourcePath("coefficients/mariner.xml")));
    const Ship& ship = db_->FindShip("");
    model_ = new AbkowitzModel(AbkowitzModel::Build(ship, ship.FindSet(""), ModelOptions()));
  }
  static void TearDownTestSuite() {
    delete model_;
    delete db_;
  }
  static Trajectory Run(const std::string& spec) {
    SimulationConfig config;
    config.integrator.tolerance = 1e-8;
    Trajectory run;
    EXPECT_TRUE(Simulate(*model_, ManoeuvreSpec::Parse(spec), config, &run).ok());
    return run;
  }
  static ManoeuvreCharacteristics Characteristics(const Trajectory& run, const std::string& spec) {
    std::string text;
    return ComputeCharacteristics(run, ManoeuvreSpec::Parse(spec), model_->length(), model_->design_speed(), &text);
  }
  static Database* db_;
  static AbkowitzModel* model_;
};
Database* PlotTest::db_ = nullptr;
AbkowitzModel* PlotTest::model_ = nullptr;

TEST(Palette, IsOkabeIto) {
  const std::vector<std::string> published = {"#000000", "#E69F00", "#56B4E9", "#009E73",
                                              "#F0E442", "#0072B2", "#D55E00", "#CC79A7"};
  const auto& colours = plot::OkabeIto();
  ASSERT_EQ(colours.size(), published.size());
  for (std::size_t i = 0; i < published.size(); ++i) EXPECT_EQ(colours[i], published[i]);
  for (int i = 0; i < 16; ++i) {
    EXPECT_NE(std::find(published.begin(), published.end(), plot::SeriesColour(i)), published.end());
  }
  EXPECT_TRUE(plot::IsPaletteOrGrey("#d55e00"));
  EXPECT_TRUE(plot::IsPaletteOrGrey("#E3E3E3"));
  EXPECT_FALSE(plot::IsPaletteOrGrey("#FF0000"));
  EXPECT_FALSE(plot::IsPaletteOrGrey("red"));
}

TEST(Ticks, NiceStepsAndLabels) {
  double step = 0;
  const std::vector<double> t = plot::NiceTicks(-3.2, 17.9, 5, &step);
  EXPECT_DOUBLE_EQ(step, 5.0);
  EXPECT_EQ(t, (std::vector<double>{0, 5, 10, 15}));
  plot::NiceTicks(0, 1, 4, &step);
  EXPECT_DOUBLE_EQ(step, 0.25);
  EXPECT_EQ(plot::FormatTick(0.25, 0.25), "0.25");
  EXPECT_EQ(plot::FormatTick(-500, 250), "\xE2\x88\x92" "500");
  EXPECT_EQ(plot::FormatTick(-0.0, 1), "0");
  EXPECT_EQ(plot::FormatNumber(1029.2159, 4), "1029");
  EXPECT_EQ(plot::FormatNumber(3.54302, 3), "3.54");
  EXPECT_EQ(plot::FormatNumber(90.0, 3), "90");
}

TEST(Figure, EscapesTextAndPrefixesIds) {
  plot::Figure fig(400, 300, "a <b> & \"c\"");
  plot::Axes& ax = fig.AddAxes();
  ax.AddLine({0, 1, 2}, {0, 1, 4}, plot::LineStyle(plot::palette::kBlue, 2.0), "x < y");
  ax.AddText(1, 1, "T90 & <T180>");
  Parsed p;
  Parse(fig.ToSvg("first"), &p);
  EXPECT_STREQ(p.root->Attribute("data-plot"), "first");
  std::set<std::string> ids;
  Walk(p.root, [&](const XMLElement* e) {
    if (const char* id = e->Attribute("id")) {
      EXPECT_EQ(std::string(id).rfind("first-", 0), 0u) << id;
      ids.insert(id);
    }
  });
  EXPECT_FALSE(ids.empty());
}

TEST_F(PlotTest, TrajectoryHasEqualAxesOutlinesDimensionsAndPalette) {
  const Trajectory run = Run("turn:35");
  const ManoeuvreCharacteristics c = Characteristics(run, "turn:35");
  const Trajectory trial = ReadTrajectoryCsv(testing::SourcePath("trials/mariner/turn35.csv"));
  plot::TrajectoryPlotOptions o;
  o.title = "turn";
  o.ship = plot::ShipOutline{model_->length(), 0.0};
  o.characteristics = &c;
  const std::string svg = plot::TrajectoryPlot({{"prediction", &run, false, ""}, {"trial", &trial, true, ""}}, o)
                              .ToSvg("trajectory");
  Parsed p;
  Parse(svg, &p);
  const std::vector<const XMLElement*> axes = ByClass(p.root, "trajectory");
  ASSERT_EQ(axes.size(), 1u);

  // Equal axes: the same pixels per metre from the tick marks of both axes.
  const double sx = TickScale(axes[0], "tick-x", true), sy = TickScale(axes[0], "tick-y", false);
  ASSERT_GT(sx, 0);
  EXPECT_NEAR(sx / sy, 1.0, 1e-4) << "px/m east " << sx << ", north " << sy;
  EXPECT_NEAR(axes[0]->DoubleAttribute("data-px-per-x") / axes[0]->DoubleAttribute("data-px-per-y"), 1.0, 1e-12);

  // Ship outlines to scale: the longest chord of each outline is L (bow tip to the stern corner).
  const std::vector<const XMLElement*> outlines = ByClass(p.root, "ship-outline");
  EXPECT_GE(outlines.size(), 6u);
  for (const XMLElement* e : outlines) {
    const auto pts = Points(e);
    double longest = 0;
    for (const auto& a : pts) {
      for (const auto& b : pts) longest = std::max(longest, std::hypot(a.first - b.first, a.second - b.second));
    }
    EXPECT_NEAR(longest / sx, model_->length(), 0.01 * model_->length());
    EXPECT_NEAR(e->DoubleAttribute("data-beam"), model_->length() / 7.0, 1e-9);  // no B: L/7
  }

  // Dimension lines carry the characteristics and are drawn to scale.
  const std::vector<const XMLElement*> dims = ByClass(p.root, "dimension");
  std::set<std::string> names;
  for (const XMLElement* d : dims) {
    const std::string name = d->Attribute("data-dimension");
    names.insert(name);
    const double value = NumericMetrics(c).at(name + "_m");
    EXPECT_NEAR(d->DoubleAttribute("data-value"), value, 1e-6 * value) << name;
    const std::vector<const XMLElement*> line = ByClass(d, "dimension-line");
    ASSERT_EQ(line.size(), 1u);
    const double length_px = std::hypot(line[0]->DoubleAttribute("x2") - line[0]->DoubleAttribute("x1"),
                                        line[0]->DoubleAttribute("y2") - line[0]->DoubleAttribute("y1"));
    EXPECT_NEAR(length_px / sx, value, 0.05 / sx + 1e-3 * value) << name;
    const std::vector<const XMLElement*> label = ByClass(d, "dimension-label");
    ASSERT_EQ(label.size(), 1u);
    EXPECT_NE(std::string(label[0]->GetText()).find(plot::FormatNumber(value, name == "tactical_diameter" ? 4 : 3)),
              std::string::npos);
  }
  EXPECT_EQ(names, (std::set<std::string>{"advance", "transfer", "tactical_diameter"}));
  EXPECT_EQ(ByClass(p.root, "execute").size(), 1u);
  EXPECT_EQ(ByClass(p.root, "heading-90").size(), 1u);
  EXPECT_EQ(ByClass(p.root, "heading-180").size(), 1u);
  EXPECT_EQ(ByClass(p.root, "imo-limit").size(), 2u);
  EXPECT_EQ(ByClass(p.root, "measured").size(), 1u);  // the trial overlay

  // Only Okabe-Ito colours and greys.
  int coloured = 0;
  Walk(p.root, [&](const XMLElement* e) {
    for (const char* attr : {"fill", "stroke"}) {
      const char* v = e->Attribute(attr);
      if (v == nullptr || std::string(v) == "none") continue;
      EXPECT_TRUE(plot::IsPaletteOrGrey(v)) << e->Name() << " " << attr << "=" << v;
      ++coloured;
    }
  });
  EXPECT_GT(coloured, 50);
}

TEST_F(PlotTest, PortTurnMirrorsTheDimensions) {
  const Trajectory run = Run("turn:-35");
  const ManoeuvreCharacteristics c = Characteristics(run, "turn:-35");
  plot::TrajectoryPlotOptions o;
  o.ship = plot::ShipOutline{model_->length(), 20.0};
  o.characteristics = &c;
  Parsed p;
  Parse(plot::TrajectoryPlot({{"port", &run, false, ""}}, o).ToSvg("port"), &p);
  for (const XMLElement* d : ByClass(p.root, "dimension")) {
    const std::string name = d->Attribute("data-dimension");
    EXPECT_NEAR(d->DoubleAttribute("data-value"), NumericMetrics(c).at(name + "_m"), 1e-6 * NumericMetrics(c).at(name + "_m"));
  }
  EXPECT_EQ(ByClass(p.root, "dimension").size(), 3u);
  for (const XMLElement* e : ByClass(p.root, "ship-outline")) EXPECT_DOUBLE_EQ(e->DoubleAttribute("data-beam"), 20.0);
}

TEST_F(PlotTest, ZigzagAnnotatesEveryOvershoot) {
  const Trajectory run = Run("zigzag:20/20");
  const ManoeuvreCharacteristics c = Characteristics(run, "zigzag:20/20");
  plot::ZigzagPlotOptions o;
  o.characteristics = &c;
  Parsed p;
  Parse(plot::ZigzagPlot({{"prediction", &run, false, ""}}, o).ToSvg("zigzag"), &p);
  const std::vector<const XMLElement*> os = ByClass(p.root, "overshoot");
  ASSERT_EQ(os.size(), c.zigzag->overshoots.size());
  ASSERT_GE(os.size(), 2u);
  const std::vector<const XMLElement*> axes = ByClass(p.root, "zigzag");
  ASSERT_EQ(axes.size(), 1u);
  const double sy = TickScale(axes[0], "tick-y", false);
  for (std::size_t k = 0; k < os.size(); ++k) {
    EXPECT_EQ(os[k]->IntAttribute("data-index"), static_cast<int>(k + 1));
    const double value = NumericMetrics(c).at("overshoots_deg_" + std::to_string(k + 1));
    EXPECT_NEAR(os[k]->DoubleAttribute("data-value"), value, 1e-9);
    // The arrow spans the overshoot: from the check heading to the peak (1 s samples: within 0.05 deg).
    const XMLElement* line = os[k]->FirstChildElement("line");
    ASSERT_NE(line, nullptr);
    const double span_deg = std::abs(line->DoubleAttribute("y2") - line->DoubleAttribute("y1")) / sy;
    EXPECT_NEAR(span_deg, value, 0.05) << "overshoot " << k + 1;
  }
  const std::vector<const XMLElement*> labels = ByClass(p.root, "overshoot-label");
  ASSERT_EQ(labels.size(), os.size());
  EXPECT_NE(std::string(labels[0]->GetText()).find("1st overshoot"), std::string::npos);
  EXPECT_EQ(ByClass(p.root, "check-heading").size(), 2u);
  EXPECT_EQ(ByClass(p.root, "rudder").size(), 1u);
}

TEST_F(PlotTest, HistoriesShowEveryChannelAndTheThreeRudderAngles) {
  const Trajectory run = Run("turn:35");
  const ManoeuvreCharacteristics c = Characteristics(run, "turn:35");
  plot::HistoryPlotOptions o;
  o.characteristics = &c;
  Parsed p;
  Parse(plot::HistoryPlot({{"run", &run, false, ""}}, o).ToSvg("history"), &p);
  for (const char* panel : {"history-psi", "history-r", "history-u", "history-v", "history-delta", "history-beta"}) {
    EXPECT_EQ(ByClass(p.root, panel).size(), 1u) << panel;
  }
  const XMLElement* delta = ByClass(p.root, "history-delta")[0];
  for (const char* s : {"delta-commanded", "delta-actual", "delta-effective"}) EXPECT_EQ(ByClass(delta, s).size(), 1u) << s;
  const XMLElement* beta = ByClass(p.root, "history-beta")[0];
  EXPECT_EQ(ByClass(beta, "beta").size(), 1u);
  EXPECT_EQ(ByClass(beta, "beta-rudder").size(), 1u);
  // Only the bottom panel labels the shared time axis.
  EXPECT_EQ(ByClass(p.root, "x-label").size(), 1u);
}

TEST_F(PlotTest, ResidualsOfARunAgainstItselfAreZero) {
  const Trajectory run = Run("zigzag:10/10");
  Parsed p;
  Parse(plot::ResidualPlot({{"self", &run, &run, ""}}, plot::ResidualPlotOptions()).ToSvg("residuals"), &p);
  const std::vector<const XMLElement*> series = ByClass(p.root, "residual");
  EXPECT_EQ(series.size(), 6u);  // x, y, psi, r, u, v
  for (const XMLElement* s : series) EXPECT_NEAR(s->DoubleAttribute("data-rms"), 0.0, 1e-12);
  std::vector<double> r = plot::ChannelResiduals(run, run, Channel::kPsi);
  EXPECT_EQ(r.size(), run.size());
}

TEST(Plots, TornadoSortsByEffectAndRejectsBadData) {
  Json e = Json::Array();
  auto entry = [&](const char* coef, double minus, double plus, double el) {
    e.Push(Json::Object().Set("coefficient", coef).Set("metric", "advance_m").Set("value", 100.0).Set("minus10", minus)
               .Set("plus10", plus).Set("elasticity", el));
  };
  entry("Yv", 98, 102, 0.2);
  entry("Nd", 110, 91, -0.95);
  entry("Nr", 95, 104, 0.45);
  Json sens = Json::Object().Set("manoeuvre", "turn:35").Set("elasticities", e);
  Parsed p;
  Parse(plot::TornadoPlot(sens, plot::TornadoPlotOptions()).ToSvg("tornado"), &p);
  const std::vector<const XMLElement*> bars = ByClass(p.root, "tornado-bar");
  ASSERT_EQ(bars.size(), 6u);
  EXPECT_STREQ(bars[0]->Attribute("data-coefficient"), "Nd");
  EXPECT_STREQ(bars[2]->Attribute("data-coefficient"), "Nr");
  EXPECT_STREQ(bars[4]->Attribute("data-coefficient"), "Yv");
  EXPECT_NEAR(bars[0]->DoubleAttribute("data-value"), 10.0, 1e-9);  // minus: +10 %
  EXPECT_NEAR(bars[1]->DoubleAttribute("data-value"), -9.0, 1e-9);  // plus: -9 %
  EXPECT_THROW(plot::TornadoPlot(Json::Object(), plot::TornadoPlotOptions()), InputError);
  plot::TornadoPlotOptions only;
  only.metrics = {"t90_s"};
  EXPECT_THROW(plot::TornadoPlot(sens, only), InputError);
}

TEST(Plots, MonteCarloFiguresAreWellFormed) {
  plot::HistogramPanel h;
  h.metric = "tactical_diameter_m";
  for (int i = 0; i < 300; ++i) h.values.push_back(1000 + 50 * std::sin(0.37 * i) + 0.1 * i);
  h.nominal = 1010;
  h.limit = 805;
  h.limit_label = "IMO limit 805";
  Parsed hp;
  Parse(plot::HistogramPlot({h}, plot::HistogramPlotOptions()).ToSvg("hist"), &hp);
  int total = 0;
  for (const XMLElement* b : ByClass(hp.root, "histogram-bar")) total += b->IntAttribute("data-count");
  EXPECT_EQ(total, 300);
  EXPECT_EQ(ByClass(hp.root, "limit").size(), 1u);
  EXPECT_EQ(ByClass(hp.root, "interval").size(), 1u);

  Json metrics = Json::Object();
  metrics.Set("advance_m", Json::Object().Set("nominal", 570.0).Set("mean", 575.0).Set("std", 30.0).Set("q025", 520.0)
                               .Set("q975", 640.0));
  Parsed ip;
  Parse(plot::IntervalPlot(Json::Object().Set("metrics", metrics), plot::IntervalPlotOptions()).ToSvg("uq"), &ip);
  EXPECT_EQ(ByClass(ip.root, "interval").size(), 1u);
  EXPECT_THROW(plot::IntervalPlot(Json::Object(), plot::IntervalPlotOptions()), InputError);

  plot::BandPanel b;
  b.y_label = "r [deg/s]";
  for (int i = 0; i < 50; ++i) {
    b.t.push_back(i);
    b.lo.push_back(std::sin(0.1 * i) - 0.1);
    b.hi.push_back(std::sin(0.1 * i) + 0.1);
    b.nominal.push_back(std::sin(0.1 * i));
  }
  Parsed bp;
  Parse(plot::BandPlot({b}, plot::BandPlotOptions()).ToSvg("bands"), &bp);
  EXPECT_EQ(ByClass(bp.root, "band").size(), 1u);
  EXPECT_EQ(ByClass(bp.root, "nominal").size(), 1u);
}

TEST(Plots, MetricLabels) {
  std::string unit;
  EXPECT_EQ(plot::MetricLabel("tactical_diameter_m", &unit), "tactical diameter");
  EXPECT_EQ(unit, "m");
  EXPECT_EQ(plot::MetricLabel("t90_s", &unit), "T90");
  EXPECT_EQ(unit, "s");
  EXPECT_EQ(plot::MetricLabel("overshoots_deg_2", &unit), "overshoot 2");
  EXPECT_EQ(unit, "deg");
  EXPECT_EQ(plot::MetricLabel("steady_yaw_rate_degps", &unit), "steady yaw rate");
  EXPECT_EQ(unit, "deg/s");
}

}  // namespace
}  // namespace shipfit
