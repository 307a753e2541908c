// The validation section: every trial against its simulated manoeuvre, U_V where known.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "commands/report_context.h"
#include "shipfit/analysis/manoeuvre_characteristics.h"
#include "shipfit/analysis/sensitivity.h"
#include "shipfit/core/enum_table.h"
#include "shipfit/core/text.h"

namespace shipfit::tools::report {

namespace {

// "0.67 m (0.096 L), heading 0.81 deg" or "diverged at 12.3 s: reason".
std::string PredictionText(const TrialPrediction& p) {
  if (p.diverged) {
    return html::Badge("fail", "diverged") + " at " + Num(p.divergence_time, 4) + " s: " + Esc(p.divergence_reason);
  }
  return "position RMS " + Num(p.position_rms_m, 3) + " m (" + Num(p.position_rms_L, 3) + " L), heading RMS " +
         Num(p.heading_rms_deg, 3) + " deg (" + Esc(p.mode) + ")";
}

// "-" for an absent value.
Cell Value(const std::optional<double>& v, int digits) { return N(v ? Num(*v, digits) : "\xE2\x80\x93"); }

}  // namespace

std::string ValidationSection(Context* c) {
  if (c->trials.empty()) return "";
  std::string h = "<h2 id=\"validation\">Validation against trials</h2>\n";
  h += "<p>Every trial is compared with a simulation of its manoeuvre at the trial's approach speed, characteristics "
       "computed by the same code for both (as <code>shipfit validate</code>): error % = (S \xE2\x88\x92 D)/D "
       "\xC3\x97 100 with S the prediction and D the measurement. Where an uncertainty analysis of the same manoeuvre "
       "exists, U<sub>SN</sub> = 2 std of its samples, U<sub>D</sub> = the trial's data uncertainty, U<sub>V</sub> = "
       "\xE2\x88\x9A(U<sub>D</sub>\xC2\xB2 + U<sub>SN</sub>\xC2\xB2) and the characteristic is validated at the level "
       "U<sub>V</sub> when |E| = |D \xE2\x88\x92 S| \xE2\x89\xA4 U<sub>V</sub> (ITTC 7.5-03-01-01).</p>\n";
  for (std::size_t k = 0; k < c->trials.size(); ++k) {
    TrialResult& r = c->trials[k];
    const StudyTrial& t = c->study.trials[k];
    const std::string id = "t-" + Slug(t.label);
    bool in_fit = false;
    if (c->study.fit) {
      for (std::size_t f : c->study.fit->trials) in_fit = in_fit || f == k;
    }
    h += "<h3 id=\"" + id + "\">Trial " + Esc(t.label) + " <code>" + Esc(t.spec.text) + "</code></h3>\n";
    h += "<p>File <code>" + Esc(t.path) + "</code>, " + std::to_string(t.data.size()) + " samples over " +
         Num(t.data.t.back() - t.data.t.front(), 4) + " s; approach speed " + WithUnit(r.u0, "m/s") + " (" +
         Esc(r.u0_source) + ")" + (in_fit ? "; <b>used in the fit</b>" : c->has_fit ? "; held out of the fit" : "") +
         ".";
    for (const std::string& comment : t.data.comments) {
      if (comment.find("SYNTHETIC") != std::string::npos) h += " " + html::Badge("info", "synthetic") + " " + Esc(comment) + ".";
    }
    h += "</p>\n";
    // The numbers are the study runner's ITTC comparison (workflows/validation.h), one per prediction.
    const UncertaintyResult* uq =
        r.validation_uncertainty >= 0 ? &c->uncertainties[static_cast<std::size_t>(r.validation_uncertainty)] : nullptr;
    const bool uq_fitted = uq != nullptr && uq->a->fitted;
    std::vector<Cell> header = {"characteristic", N("measured D"), N("database S"), N("error")};
    if (r.has_fit) header.insert(header.end(), {N("fitted S"), N("error")});
    if (uq != nullptr) header.insert(header.end(), {N("U<sub>V</sub>"), "validated"});
    html::Table table(header);
    double worst = 0;
    std::string worst_name;
    for (std::size_t i = 0; i < r.db_validation.rows.size(); ++i) {
      const ValidationRow& db = r.db_validation.rows[i];
      const ValidationRow* fit = r.has_fit ? &r.fit_validation.rows[i] : nullptr;
      std::string unit;
      const std::string label = plot::MetricLabel(db.metric, &unit);
      const double db_error = db.error_percent.value_or(kNaN);
      std::vector<Cell> row = {Esc(label) + (unit.empty() ? "" : " [" + Esc(unit) + "]"), Value(db.measured, 5),
                               Value(db.predicted, 5), N(html::Percent(db_error))};
      if (std::isfinite(db_error) && std::abs(db_error) > worst) worst = std::abs(db_error), worst_name = label;
      if (fit != nullptr) row.insert(row.end(), {Value(fit->predicted, 5), N(html::Percent(fit->error_percent.value_or(kNaN)))});
      if (uq != nullptr) {
        const ValidationRow* compared = uq_fitted ? fit : &db;
        if (compared != nullptr && compared->u_v) {
          row.push_back(N(Num(*compared->u_v, 3)));
          row.push_back(html::Badge(*compared->validated ? "pass" : "fail", *compared->validated ? "yes" : "no"));
        } else {
          row.insert(row.end(), {N("\xE2\x80\x93"), "\xE2\x80\x93"});
        }
      }
      table.Row(row);
    }
    h += table.Html();
    if (uq != nullptr) {
      h += "<p class=\"small\">U<sub>SN</sub> from the uncertainty analysis of <code>" + Esc(uq->a->spec.text) +
           "</code> (" + (uq_fitted ? "fitted" : "database") + " coefficients; compared with the " +
           (uq_fitted ? "fitted" : "database") + " prediction); U<sub>D</sub> = " +
           Num(t.data_uncertainty_percent, 3) + " % of |D|" +
           (t.data_uncertainty_percent == 0 ? " (not given: set data_uncertainty_percent on the trial)" : "") + ".</p>\n";
    }
    if (worst > kLargeErrorPercent) {
      c->findings.push_back({"warn", html::Badge("warn", "validation") + " <a href=\"#" + id + "\">trial " +
                                         Esc(t.label) + "</a>: database prediction off by up to " +
                                         html::Percent(worst).substr(1) + " (" + Esc(worst_name) + ")"});
    }
    if (!r.fit_error.empty()) h += "<p class=\"note\">Fitted coefficients: " + Esc(r.fit_error) + "</p>\n";
    if (r.db_prediction || !r.prediction_error.empty()) {
      h += "<p>Prediction from the trial's measured initial state with its recorded inputs (as <code>shipfit "
           "predict</code>; zigzags switch on the simulated heading)" +
           std::string(c->has_fit && !in_fit ? ", a <b>held-out</b> trial" : "") + ": ";
      if (!r.prediction_error.empty()) {
        h += Esc(r.prediction_error);
      } else {
        h += "database coefficients " + PredictionText(*r.db_prediction);
        if (r.fit_prediction) h += "; fitted coefficients " + PredictionText(*r.fit_prediction);
      }
      h += ".</p>\n";
      if ((r.db_prediction && r.db_prediction->diverged) || (r.fit_prediction && r.fit_prediction->diverged)) {
        c->findings.push_back({"warn", html::Badge("warn", "prediction") + " <a href=\"#" + id + "\">trial " +
                                           Esc(t.label) + "</a>: the prediction from its measured state diverged"});
      }
    }
    if (!r.shown) {
      std::vector<plot::TrackSeries> series = {{"prediction, database coefficients", &r.db_run, false, kDatabaseColour}};
      if (r.has_fit) series.push_back({"prediction, fitted coefficients", &r.fit_run, false, kFittedColour});
      series.push_back({"trial " + t.label, &t.data, true, kTrialColour});
      h += ManoeuvreFigures(c, series, t.spec, r.db_c, id, "Trial " + t.label + ": " + t.spec.Describe());
    }
  }
  return h;
}

}  // namespace shipfit::tools::report
