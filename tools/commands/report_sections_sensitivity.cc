// The sensitivity section: ranking tables and tornado charts.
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

std::string SensitivitySection(Context* c) {
  if (c->sensitivities.empty()) return "";
  std::string h = "<h2 id=\"sensitivity\">Sensitivity</h2>\n";
  h += "<p>Elasticity E = (\xE2\x88\x82m/\xE2\x88\x82p) p/m of each characteristic m to each coefficient p (central "
       "differences, one coefficient at a time, docs/sensitivity_uncertainty.md): a 1 % change of p changes m by E %. "
       "The tornado charts show the change of m when p is 10 % lower or higher.</p>\n";
  for (std::size_t i = 0; i < c->sensitivities.size(); ++i) {
    SensitivityResult& r = c->sensitivities[i];
    const std::string id = "s-" + std::to_string(i + 1) + "-" + Slug(r.a->spec.text);
    h += "<h3 id=\"" + id + "\">" + Esc(r.a->spec.Describe()) + " <code>" + Esc(r.a->spec.text) + "</code></h3>\n";
    if (r.computed) {
      h += "<p>" + std::string(r.a->fitted ? "Fitted" : "Database") + " coefficients; " + std::to_string(r.simulations) +
           " simulations (" + std::to_string(r.failed) + " failed) in " + Num(r.seconds, 3) + " s.</p>\n";
    } else {
      h += "<p>Reused from <code>" + Esc(r.a->file) + "</code>.</p>\n";
    }
    for (const std::string& n : r.notes) h += "<p class=\"note\">" + Esc(n) + "</p>\n";
    // Ranking table: per metric, the coefficients by |elasticity|.
    const Json& entries = r.data["elasticities"];
    std::vector<std::string> metrics = r.a->metrics;
    if (metrics.empty()) {
      for (std::size_t k = 0; k < entries.size(); ++k) {
        const Json& m = entries[k]["metric"];
        if (m.type() == Json::Type::kString && std::find(metrics.begin(), metrics.end(), m.AsString()) == metrics.end()) {
          metrics.push_back(m.AsString());
        }
      }
    }
    html::Table table({"characteristic", N("value"), "most influential coefficients (elasticity)"});
    for (const std::string& m : metrics) {
      std::vector<std::pair<double, std::string>> ranked;
      double value = kNaN;
      for (std::size_t k = 0; k < entries.size(); ++k) {
        const Json& e = entries[k];
        if (e["metric"].type() != Json::Type::kString || e["metric"].AsString() != m) continue;
        value = JNum(e, "value");
        const double el = JNum(e, "elasticity");
        if (std::isfinite(el) && e["coefficient"].type() == Json::Type::kString) ranked.emplace_back(el, e["coefficient"].AsString());
      }
      std::sort(ranked.begin(), ranked.end(), [](const auto& a, const auto& b) { return std::abs(a.first) > std::abs(b.first); });
      std::string list;
      for (std::size_t k = 0; k < ranked.size() && k < 5; ++k) {
        list += (k ? ", " : "") + std::string("<code>") + Esc(ranked[k].second) + "</code> " + html::Fixed(ranked[k].first, 2);
      }
      std::string unit;
      const std::string label = plot::MetricLabel(m, &unit);
      table.Row({Esc(label), N(WithUnit(value, unit)), list});
      if (!ranked.empty()) {
        c->findings.push_back({"info", html::Badge("info", "sensitivity") + " <a href=\"#" + id + "\">" +
                                           Esc(r.a->spec.text) + "</a>: " + Esc(label) + " is most sensitive to <code>" +
                                           Esc(ranked[0].second) + "</code> (E = " + html::Fixed(ranked[0].first, 2) + ")"});
      }
    }
    h += table.Html();
    plot::TornadoPlotOptions o;
    o.title = "Sensitivity of the " + r.a->spec.Describe();
    o.subtitle = std::string(r.a->fitted ? "fitted" : "database") + " coefficients, each changed by \xC2\xB1" "10 %";
    o.metrics = metrics;
    h += c->figures.Add(plot::TornadoPlot(r.data, o), "tornado-" + std::to_string(i + 1) + "-" + Slug(r.a->spec.text),
                        "Tornado charts of the " + Esc(r.a->spec.Describe()) +
                            ": change of each characteristic when one coefficient is 10 % lower (blue) or higher "
                            "(vermillion), largest effect first.");
  }
  return h;
}

}  // namespace shipfit::tools::report
