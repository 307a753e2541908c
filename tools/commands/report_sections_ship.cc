// The page's header, contents, "at a glance" and the ship and coefficients section.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "commands/metric_names.h"
#include "commands/report_context.h"
#include "shipfit/workflows/write_back.h"
#include "shipfit/analysis/manoeuvre_characteristics.h"
#include "shipfit/analysis/sensitivity.h"
#include "shipfit/core/enum_table.h"
#include "shipfit/core/text.h"
#include "shipfit/version.h"

namespace shipfit::tools::report {

std::string Header(const Context& c) {
  const Ship& ship = c.ship();
  std::string h = "<header class=\"report\">\n<div class=\"kicker\">shipfit report</div>\n<h1>" + Esc(c.study.title) +
                  "</h1>\n";
  h += "<div class=\"meta\">" + Esc(ship.name.empty() ? ship.id : ship.name) + " &middot; set <code>" +
       Esc(c.set().name) + "</code> &middot; study <code>" + Esc(c.study.path) + "</code> &middot; generated " +
       Esc(c.generated_utc) + " by shipfit " + SHIPFIT_VERSION_STRING + "</div>\n";
  if (!c.study.description.empty()) h += "<p>" + Esc(c.study.description) + "</p>\n";
  h += "</header>\n";
  return h;
}

std::string Toc(const Context& c) {
  std::string t = "<nav class=\"toc\"><b>Contents</b><ol>";
  t += "<li><a href=\"#glance\">At a glance</a></li><li><a href=\"#ship\">Ship and coefficients</a></li>";
  if (!c.manoeuvres.empty()) t += "<li><a href=\"#manoeuvres\">Manoeuvres and IMO compliance</a></li>";
  if (!c.trials.empty()) t += "<li><a href=\"#validation\">Validation against trials</a></li>";
  if (c.has_fit) t += "<li><a href=\"#fit\">Fit of the coefficients</a></li>";
  if (!c.sensitivities.empty()) t += "<li><a href=\"#sensitivity\">Sensitivity</a></li>";
  if (!c.uncertainties.empty()) t += "<li><a href=\"#uncertainty\">Uncertainty</a></li>";
  if (c.crossval) t += "<li><a href=\"#crossval\">Cross-validation</a></li>";
  t += "<li><a href=\"#reproduce\">How this report was made</a></li></ol></nav>\n";
  return t;
}

std::string ShipSection(const Context& c) {
  const Ship& ship = c.ship();
  const CoefficientSet& set = c.set();
  std::string h = "<h2 id=\"ship\">Ship and coefficients</h2>\n";
  h += "<p><b>" + Esc(ship.name.empty() ? ship.id : ship.name) + "</b> (id <code>" + Esc(ship.id) + "</code>, database <code>" +
       Esc(c.study.ship_path) + "</code>).";
  if (!ship.source.empty()) h += " Particulars: " + Esc(ship.source) + ".";
  h += "</p>\n";
  html::Table parts({"particular", N("value"), "unit", "meaning"});
  for (const Particular& p : ship.particulars) {
    std::string unit, meaning;
    for (const ParticularInfo& info : Ship::KnownParticulars()) {
      if (p.name == info.name) unit = info.unit, meaning = info.meaning;
    }
    parts.Row({"<code>" + Esc(p.name) + "</code>", N(Esc(p.quantity.text)), Esc(unit), Esc(meaning)});
  }
  if (c.beam_assumed) {
    parts.Row({"<code>B</code> (assumed)", N(Num(c.length / plot::kAssumedLengthBeamRatio, 4)), "m",
               "not a particular of the ship: L/7 is assumed for the ship outlines in the figures only"});
  }
  h += parts.Html();

  // Coefficients with provenance; sources as numbered notes.
  std::vector<std::string> sources;
  auto source_ref = [&](const std::string& s) {
    if (s.empty()) return std::string();
    auto it = std::find(sources.begin(), sources.end(), s);
    if (it == sources.end()) sources.push_back(s), it = sources.end() - 1;
    return "[" + std::to_string(it - sources.begin() + 1) + "]";
  };
  // The Abkowitz family states its normalisation and conventions; the MMG families have fixed ones.
  const FamilyTraits& family = set.family();
  const std::string kind =
      family.abkowitz_terms
          ? Esc(set.model) + " model, " +
                Esc(EnumToString(kSpeedNormalisationTable, set.normalisation)) + " speed normalisation, " +
                Esc(EnumToString(kRigidBodyTermsTable, set.rigid_body)) + " rigid-body terms, rudder data positive to " +
                Esc(EnumToString(kRudderSignTable, set.rudder_sign))
          : "family " + Esc(family.description) + ", rudder positive to starboard";
  h += "<h3>Coefficient set <code>" + Esc(set.name) + "</code></h3>\n<p>" + kind +
       "; prime (non-dimensional) values as stored in the database" +
       (c.has_fit ? ", with the fitted values of this study" : "") + ".</p>\n";
  // The fitted values in the set's own convention, as FIT.json writes them.
  const std::vector<FittedCoefficient> stored = FittedCoefficients(*c.db_model, c.fit);
  std::map<std::string, const FittedCoefficient*> fitted;
  for (const FittedCoefficient& f : stored) fitted[f.name] = &f;
  std::vector<Cell> header = {"coefficient", N("value"), N("std error"), "provenance", "source"};
  if (c.has_fit) header.insert(header.end(), {N("fitted"), N("\xC2\xB1 std error"), N("change")});
  html::Table coefs(header, "wide");
  for (const Coefficient& k : set.coefficients) {
    std::vector<Cell> row = {"<code>" + Esc(k.name) + "</code>", N(Esc(k.quantity.text)),
                             N(k.std_error ? Esc(k.std_error->text) : "\xE2\x80\x93"),
                             Esc(EnumToString(kProvenanceTable, k.provenance)) + (k.date.empty() ? "" : " " + Esc(k.date)),
                             Cell(source_ref(k.source), false, "small")};
    if (c.has_fit) {
      const auto it = fitted.find(k.name);
      if (it != fitted.end()) {
        const FittedCoefficient& e = *it->second;
        row.push_back(N("<b>" + Num(e.value, 5) + "</b>"));
        row.push_back(N(e.std_error >= 0 ? Num(e.std_error, 3) : "n/a"));
        row.push_back(N(e.start != 0 ? html::Percent(100 * (e.value - e.start) / e.start) : "\xE2\x80\x93"));
      } else {
        row.insert(row.end(), {N(""), N(""), N("")});
      }
    }
    coefs.Row(row, fitted.count(k.name) ? "fitted" : "");
  }
  h += coefs.Html();
  if (!sources.empty()) {
    h += "<p class=\"small\">Sources: ";
    for (std::size_t i = 0; i < sources.size(); ++i) h += "[" + std::to_string(i + 1) + "] " + Esc(sources[i]) + ". ";
    h += "</p>\n";
  }
  return h;
}

std::string Glance(const Context& c) {
  std::string h = "<h2 id=\"glance\" class=\"first\">At a glance</h2>\n";
  int fails = 0, warns = 0, passes = 0;
  for (const Finding& f : c.findings) {
    fails += f.kind == "fail";
    warns += f.kind == "warn";
    passes += f.kind == "pass";
  }
  h += "<div class=\"cards\">\n";
  h += "<div class=\"card " + std::string(fails ? "fail" : "pass") + "\"><h4>Problems</h4><p><b>" + std::to_string(fails) +
       "</b> failed criteria, <b>" + std::to_string(warns) + "</b> warnings, " + std::to_string(passes) +
       " passed checks.</p></div>\n";
  // Key numbers of the first turning circle and zigzag.
  for (const ManoeuvreResult& m : c.manoeuvres) {
    const ManoeuvreCharacteristics& j = m.db_c;
    std::string body;
    if (m.m->spec.type == ManoeuvreType::kTurn) {
      body = "advance " + WithUnit(Metric(j, "advance_m"), "m") + ", tactical diameter " +
             WithUnit(Metric(j, "tactical_diameter_m"), "m") + " (" + Num(Metric(j, "tactical_diameter_L"), 3) + " L)";
    } else if (m.m->spec.type == ManoeuvreType::kStop) {
      body = "head reach " + WithUnit(Metric(j, "head_reach_m"), "m") + ", track reach " +
             WithUnit(Metric(j, "track_reach_m"), "m") + " (" + Num(Metric(j, "track_reach_L"), 3) + " L), stopped in " +
             WithUnit(Metric(j, "time_to_stop_s"), "s");
    } else if (m.m->spec.type == ManoeuvreType::kZigzag) {
      body = "overshoots ";
      for (int k = 1; k <= 2; ++k) {
        const std::optional<double> os = FindMetric(j, "overshoots_deg_" + std::to_string(k));
        if (!os) break;
        body += (k > 1 ? ", " : "") + WithUnit(*os, "\xC2\xB0", 3);
      }
    } else {
      continue;
    }
    bool pass = true;
    for (const CriterionCheck& crit : j.imo()) pass = pass && (!crit.evaluated || crit.pass);
    h += "<div class=\"card " + std::string(pass ? "pass" : "fail") + "\"><h4><a href=\"#m-" + Slug(m.m->spec.text) + "\">" +
         Esc(m.m->spec.Describe()) + "</a></h4><p>" + body + "</p><p>" +
         html::Badge(pass ? "pass" : "fail", pass ? "IMO pass" : "IMO fail") + " database coefficients</p></div>\n";
  }
  if (c.has_fit) {
    h += "<div class=\"card " + std::string(c.fit.converged ? "pass" : "fail") + "\"><h4><a href=\"#fit\">Fit</a></h4><p>" +
         std::to_string(c.fit.coefficients.size()) + " coefficients, cost " + Num(c.fit.initial_cost, 3) + " \xE2\x86\x92 " +
         Num(c.fit.final_cost, 3) + ", condition number " + Num(c.fit.condition_number, 3) + "</p></div>\n";
  }
  h += "</div>\n";
  // Findings: failures first, then warnings, information, passes.
  h += "<ul class=\"findings\">\n";
  for (const char* kind : {"fail", "warn", "info"}) {
    for (const Finding& f : c.findings) {
      if (f.kind == kind) h += "<li>" + f.html + "</li>\n";
    }
  }
  h += "</ul>\n";
  if (passes > 0) {
    h += "<details><summary>" + std::to_string(passes) + " passed checks</summary>\n<ul class=\"findings\">\n";
    for (const Finding& f : c.findings) {
      if (f.kind == "pass") h += "<li>" + f.html + "</li>\n";
    }
    h += "</ul></details>\n";
  }
  return h;
}

}  // namespace shipfit::tools::report
