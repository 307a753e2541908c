// The manoeuvres section: IMO tables, track/zigzag and time-history figures, characteristics.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "commands/metric_names.h"
#include "commands/report_context.h"
#include "shipfit/analysis/manoeuvre_characteristics.h"
#include "shipfit/analysis/sensitivity.h"
#include "shipfit/core/enum_table.h"
#include "shipfit/core/text.h"

namespace shipfit::tools::report {

namespace {

std::vector<plot::TrackSeries> ManoeuvreSeries(const Context& c, const ManoeuvreResult& r) {
  std::vector<plot::TrackSeries> s;
  s.push_back({"prediction, database coefficients", &r.db_run, false, kDatabaseColour});
  if (r.has_fit) s.push_back({"prediction, fitted coefficients", &r.fit_run, false, kFittedColour});
  int k = 0;
  for (std::size_t t : r.trials) {
    s.push_back({"trial " + c.study.trials[t].label, &c.study.trials[t].data, true,
                 k++ == 0 ? kTrialColour : plot::SeriesColour(3 + k)});
  }
  return s;
}

std::string CharacteristicsTable(const ManoeuvreCharacteristics& db, const ManoeuvreCharacteristics* fitted,
                                 const std::vector<std::pair<std::string, const ManoeuvreCharacteristics*>>& trials) {
  std::vector<Cell> header = {"characteristic", "unit", N("database")};
  if (fitted != nullptr) header.insert(header.end(), {N("fitted"), N("change")});
  for (const auto& [label, j] : trials) header.push_back(N("trial " + Esc(label)));
  html::Table t(header);
  const std::map<std::string, double> a = NumericMetrics(db);
  const std::map<std::string, double> b = fitted != nullptr ? NumericMetrics(*fitted) : std::map<std::string, double>();
  std::vector<std::map<std::string, double>> tm;
  for (const auto& [label, j] : trials) tm.push_back(NumericMetrics(*j));
  for (const std::string& name : CharacteristicMetricNames(db)) {
    std::string unit;
    const std::string label = plot::MetricLabel(name, &unit);
    const double* va = FindMetric(a, name);
    std::vector<Cell> row = {Esc(label), Esc(unit), N(va ? Num(*va, 5) : "\xE2\x80\x93")};
    if (fitted != nullptr) {
      const double* vb = FindMetric(b, name);
      row.push_back(N(vb ? Num(*vb, 5) : "\xE2\x80\x93"));
      row.push_back(N(va && vb && *va != 0 ? html::Percent(100 * (*vb - *va) / std::abs(*va)) : "\xE2\x80\x93"));
    }
    for (const auto& m : tm) {
      const double* v = FindMetric(m, name);
      row.push_back(N(v ? Num(*v, 5) : "\xE2\x80\x93"));
    }
    t.Row(row);
  }
  return t.Html();
}

// A criterion's value, limit or margin, NaN when not evaluated (the limit always has one).
double Value(const CriterionCheck* c) { return c != nullptr && c->evaluated ? c->value : kNaN; }
double Margin(const CriterionCheck* c) { return c != nullptr && c->evaluated ? c->margin : kNaN; }

std::string ImoTable(const ManoeuvreCharacteristics& db, const ManoeuvreCharacteristics* fitted) {
  if (db.imo().empty()) return "";
  std::vector<Cell> header = {"IMO MSC.137(76) criterion", N("database"), N("limit"), N("margin"), "result"};
  if (fitted != nullptr) header.insert(header.end(), {N("fitted"), "result"});
  html::Table t(header);
  auto badge = [](const CriterionCheck* c) {
    return c != nullptr && c->evaluated ? html::Badge(c->pass ? "pass" : "fail", c->pass ? "pass" : "fail")
                                        : html::Badge("warn", "not assessable");
  };
  for (const CriterionCheck& crit : db.imo()) {
    const std::string& unit = crit.unit;
    std::vector<Cell> row = {Esc(crit.rule), N(WithUnit(Value(&crit), unit)), N(WithUnit(crit.limit, unit)),
                             N(WithUnit(Margin(&crit), unit)), badge(&crit)};
    if (fitted != nullptr) {
      const CriterionCheck* f = fitted->FindCriterion(crit.key);
      row.push_back(N(WithUnit(Value(f), unit)));
      row.push_back(badge(f));
    }
    t.Row(row);
  }
  return t.Html();
}


}  // namespace

std::string ManoeuvreFigures(Context* c, const std::vector<plot::TrackSeries>& series, const ManoeuvreSpec& spec,
                             const ManoeuvreCharacteristics& characteristics, const std::string& id,
                             const std::string& what) {
  std::string h;
  const std::string ship = c->ship().name.empty() ? c->ship().id : c->ship().name;
  std::string legend = "blue: database coefficients";
  for (const plot::TrackSeries& s : series) {
    if (s.colour == kFittedColour) legend += "; green: fitted coefficients";
    if (s.measured) {
      legend += "; vermillion: measured trial";
      break;
    }
  }
  const ManoeuvreFigure figure = TraitsOf(spec.type).figure;
  if (figure == ManoeuvreFigure::kTrack && series[0].data->Has(Channel::kX)) {
    plot::TrajectoryPlotOptions o;
    o.title = what;
    o.subtitle = ship;
    o.ship = plot::ShipOutline{c->length, c->beam};
    o.characteristics = &characteristics;
    h += c->figures.Add(plot::TrajectoryPlot(series, o), "trajectory-" + id,
                        "Track of the " + Esc(spec.Describe()) + " (" + legend +
                            "), ship outlines to scale, rudder execute, 90\xC2\xB0 and 180\xC2\xB0 points, advance, "
                            "transfer and tactical diameter of the database prediction, IMO limits.");
  } else if (figure == ManoeuvreFigure::kZigzag) {
    plot::ZigzagPlotOptions o;
    o.title = what;
    o.subtitle = ship;
    o.characteristics = &characteristics;
    h += c->figures.Add(plot::ZigzagPlot(series, o), "zigzag-" + id,
                        "Heading change and rudder angle of the " + Esc(spec.Describe()) + " (" + legend +
                            "), overshoots of the database prediction annotated.");
  }
  plot::HistoryPlotOptions o;
  o.title = what + ": time histories";
  o.subtitle = ship;
  o.characteristics = &characteristics;
  h += c->figures.Add(plot::HistoryPlot(series, o), "history-" + id,
                      "Time histories of the " + Esc(spec.Describe()) + " (" + legend +
                          "): heading, yaw rate, surge and sway speed, rudder angle (commanded, actual, effective at "
                          "the rudder) and drift angle at midship and at the rudder.");
  return h;
}

std::string ManoeuvreSection(Context* c) {
  if (c->manoeuvres.empty()) return "";
  std::string h = "<h2 id=\"manoeuvres\">Manoeuvres and IMO compliance</h2>\n";
  h += "<p>Each manoeuvre is simulated from a steady approach at U0 with the database coefficients" +
       std::string(c->has_fit ? " and with the fitted coefficients" : "") +
       " (Dormand-Prince, relative tolerance 10<sup>\xE2\x88\x92" "8</sup>, 1 s samples); measured trials of the same "
       "manoeuvre are drawn with them. Characteristics and IMO criteria as <code>shipfit simulate</code> reports "
       "them (docs/characteristics.md).</p>\n";
  for (ManoeuvreResult& r : c->manoeuvres) {
    const std::string id = Slug(r.m->spec.text);
    const std::string what = r.m->spec.Describe();
    h += "<h3 id=\"m-" + id + "\">" + Esc(what) + " <code>" + Esc(r.m->spec.text) + "</code></h3>\n";
    h += "<p>Approach speed " + WithUnit(r.u0, "m/s") + (r.m->run_file.empty() ? "" : "; run reused from <code>" +
                                                                                      Esc(r.m->run_file) + "</code>") +
         ".</p>\n";
    if (!r.fit_error.empty()) h += "<p class=\"note\">Fitted coefficients: " + Esc(r.fit_error) + "</p>\n";
    std::vector<std::pair<std::string, const ManoeuvreCharacteristics*>> trials;
    for (std::size_t k : r.trials) trials.emplace_back(c->study.trials[k].label, &c->trials[k].measured_c);
    h += ImoTable(r.db_c, r.has_fit ? &r.fit_c : nullptr);
    h += ManoeuvreFigures(c, ManoeuvreSeries(*c, r), r.m->spec, r.db_c, id, what);
    h += "<h4>Characteristics</h4>\n" + CharacteristicsTable(r.db_c, r.has_fit ? &r.fit_c : nullptr, trials);
    ImoFindings(c, what + " (database)", r.db_c, "m-" + id);
    if (r.has_fit) ImoFindings(c, what + " (fitted)", r.fit_c, "m-" + id);
  }
  return h;
}

}  // namespace shipfit::tools::report
