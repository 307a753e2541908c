// The fit section: before/after, identifiability warnings, correlations, residuals.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "commands/report_context.h"
#include "shipfit/core/enum_table.h"
#include "shipfit/core/text.h"
#include "shipfit/workflows/write_back.h"

namespace shipfit::tools::report {

namespace {

std::string CorrelationTable(const Context& c) {
  if (!c.fit.covariance_ok) return "";
  const int n = static_cast<int>(c.fit.coefficients.size());
  std::vector<Cell> header = {""};
  for (const auto& e : c.fit.coefficients) header.push_back("<code>" + Esc(e.name) + "</code>");
  html::Table t(header, "correlation");
  const Eigen::MatrixXd stored = StoredCorrelation(*c.db_model, c.fit);  // as FIT.json
  for (int a = 0; a < n; ++a) {
    std::vector<Cell> row = {"<code>" + Esc(c.fit.coefficients[static_cast<std::size_t>(a)].name) + "</code>"};
    for (int b = 0; b < n; ++b) {
      const double rho = stored(a, b);
      const double alpha = std::min(1.0, std::abs(rho));
      // Okabe-Ito blue for positive, vermillion for negative correlations.
      const char* rgb = rho >= 0 ? "0,114,178" : "213,94,0";
      char style[160];
      std::snprintf(style, sizeof(style), "background: rgba(%s,%.2f); color: %s;%s", rgb, 0.85 * alpha,
                    alpha > 0.6 ? "#fff" : "#222", std::abs(rho) > kCorrelationLimit && a != b ? " font-weight: bold;" : "");
      Cell cell(html::Fixed(rho, 2), false, "corr");
      cell.style = style;
      row.push_back(cell);
    }
    t.Row(row);
  }
  return t.Html();
}

// The trials, the solver's end and the cost before and after.
std::string FitSummary(const Context* c) {
  const IdentificationSummary& f = c->fit;
  const StudyFit& sf = *c->study.fit;
  std::string h;
  std::string trial_list;
  for (std::size_t k : sf.trials) {
    trial_list += (trial_list.empty() ? "" : ", ") + std::string("<a href=\"#t-") + Slug(c->study.trials[k].label) + "\">" +
                  Esc(c->study.trials[k].label) + "</a>";
  }
  h += "<p>Output-error fit (Ceres Solver) of <b>" + std::to_string(f.coefficients.size()) +
       "</b> coefficients to the trials " + trial_list + ": " + Esc(f.shooting) + ", " + std::to_string(f.iterations) +
       " iterations, " + Num(f.seconds, 3) + " s. " +
       (f.converged ? html::Badge("pass", "converged") : html::Badge("fail", "not converged")) + " " +
       Esc(EnumToString(kIdentificationTerminationTable, f.termination)) + (f.message.empty() ? "" : ": " + Esc(f.message)) + ".</p>\n";
  html::Table summary({"quantity", N("before (database)"), N("after (fitted)")});
  summary.Row({"cost \xC2\xBD \xCE\xA3 r\xC2\xB2", N(Num(f.initial_cost, 5)), N(Num(f.final_cost, 5))});
  summary.Row({"residuals, parameters", N(""), N(std::to_string(f.num_residuals) + ", " + std::to_string(f.num_parameters))});
  summary.Row({"residual variance 2F/(m \xE2\x88\x92 n)", N(""), N(Num(f.residual_variance, 4))});
  summary.Row({"condition number of the scaled Jacobian", N(""), N(Num(f.condition_number, 3))});
  if (f.rejected_simulations > 0) summary.Row({"rejected (diverged) evaluations", N(""), N(std::to_string(f.rejected_simulations))});
  h += summary.Html();
  return h;
}

// The coefficients before and after, with a reference set if the study names one; the
// coefficients' warnings go to *warnings.
std::string FitCoefficients(const Context* c, std::vector<std::string>* out_warnings) {
  const IdentificationSummary& f = c->fit;
  std::vector<std::string>& warnings = *out_warnings;
  std::string h;
  // Coefficients before and after.
  const bool ref = c->study.reference.has_value();
  const CoefficientSet* ref_set = nullptr;
  if (ref) ref_set = &c->study.reference->db.FindShip(c->study.reference->id).FindSet(c->study.reference->set);
  std::vector<Cell> header = {"coefficient", N("start (database)"), N("fitted"), N("std error"), N("rel. std error"),
                              N("change"), "note"};
  if (ref) header.insert(header.end() - 1, {N(Esc(c->study.reference->label)), N("(fitted \xE2\x88\x92 ref)/\xCF\x83")});
  html::Table coefs(header);
  const std::vector<FittedCoefficient> stored = FittedCoefficients(*c->db_model, f);
  for (std::size_t k = 0; k < f.coefficients.size(); ++k) {
    const CoefficientEstimate& e = f.coefficients[k];
    const double rel = e.std_error >= 0 && e.value != 0 ? e.std_error / std::abs(e.value) : kNaN;
    std::string note;
    if (e.at_bound) note += html::Badge("warn", "at bound") + " ";
    if (std::isfinite(rel) && rel > kRelativeErrorLimit) {
      note += html::Badge("warn", "poorly determined") + " ";
      warnings.push_back("<code>" + Esc(e.name) + "</code> is poorly determined: relative standard error " +
                         html::Fixed(100 * rel, 0) + " % (&gt; " + html::Fixed(100 * kRelativeErrorLimit, 0) + " %)");
    }
    if (e.at_bound) warnings.push_back("<code>" + Esc(e.name) + "</code> ended at a bound");
    if (e.posterior_prior_ratio > 0.9) {
      note += html::Badge("warn", "prior-dominated") + " ";
      warnings.push_back("<code>" + Esc(e.name) + "</code> is prior-dominated (posterior/prior sigma " +
                         Num(e.posterior_prior_ratio, 2) + ")");
    }
    std::vector<Cell> row = {"<code>" + Esc(e.name) + "</code>", N(Num(stored[k].start, 5)), N("<b>" + Num(stored[k].value, 5) + "</b>"),
                             N(e.std_error >= 0 ? Num(e.std_error, 3) : "n/a"),
                             N(std::isfinite(rel) ? html::Fixed(100 * rel, 2) + "\xC2\xA0%" : "\xE2\x80\x93"),
                             N(e.start != 0 ? html::Percent(100 * (e.value - e.start) / e.start) : "\xE2\x80\x93"), note};
    if (ref) {
      const Coefficient* rc = ref_set->Find(e.name);
      const double rv = rc != nullptr ? rc->value() : kNaN;
      const double z = rc != nullptr && e.std_error > 0 ? (stored[k].value - rv) / e.std_error : kNaN;
      row.insert(row.end() - 1, {N(Num(rv, 5)), N(html::Fixed(z, 1))});
    }
    coefs.Row(row);
  }
  h += "<h3>Coefficients before and after</h3>\n" + coefs.Html();
  h += "<p class=\"small\">Values in the set's stored convention; standard errors from the Ceres covariance scaled by "
       "the residual variance.";
  if (ref) {
    h += " Reference: <code>" + Esc(c->study.reference->path) + "</code> (set <code>" + Esc(c->study.reference->set) +
         "</code>), e.g. the truth of synthetic trials.";
  }
  h += "</p>\n";

  return h;
}

// Identifiability warnings (also findings), the weakest combination and the correlation matrix.
std::string FitIdentifiability(Context* c, std::vector<std::string> warnings) {
  const IdentificationSummary& f = c->fit;
  std::string h;
  // Identifiability.
  if (!f.converged) warnings.insert(warnings.begin(), "the fit did not converge (" + Esc(EnumToString(kIdentificationTerminationTable, f.termination)) + ")");
  if (!f.covariance_ok) {
    warnings.push_back("the covariance could not be computed: the free coefficients are not identifiable from these "
                       "trials");
  }
  if (f.condition_number > kConditionLimit) {
    warnings.push_back("the scaled Jacobian is ill-conditioned: condition number " + Num(f.condition_number, 3) +
                       " (&gt; " + Num(kConditionLimit, 2) + ")");
  }
  if (f.covariance_ok) {
    const Eigen::MatrixXd correlation = StoredCorrelation(*c->db_model, f);
    const int n = static_cast<int>(f.coefficients.size());
    for (int a = 0; a < n; ++a) {
      for (int b = a + 1; b < n; ++b) {
        const double rho = correlation(a, b);
        if (std::abs(rho) > kCorrelationLimit) {
          warnings.push_back("<code>" + Esc(f.coefficients[static_cast<std::size_t>(a)].name) + "</code> and <code>" +
                             Esc(f.coefficients[static_cast<std::size_t>(b)].name) + "</code> are correlated: \xCF\x81 = " +
                             html::Fixed(rho, 3) + " (|\xCF\x81| &gt; " + html::Fixed(kCorrelationLimit, 2) +
                             "): the trials hardly separate them");
        }
      }
    }
  }
  h += "<h3 id=\"identifiability\">Identifiability</h3>\n";
  if (warnings.empty()) {
    h += "<p>" + html::Badge("pass", "no warnings") + " Every coefficient has a relative standard error below " +
         html::Fixed(100 * kRelativeErrorLimit, 0) + " %, no correlation exceeds " + html::Fixed(kCorrelationLimit, 2) +
         " and the condition number is " + Num(f.condition_number, 3) + ".</p>\n";
    c->findings.push_back({"pass", html::Badge("pass", "fit") + " <a href=\"#fit\">fit</a> " +
                                       (f.converged ? "converged" : "did not converge") + ", no identifiability warning"});
  } else {
    h += "<ul class=\"findings\">";
    for (const std::string& w : warnings) {
      h += "<li>" + html::Badge("warn", "warning") + " " + w + "</li>";
      c->findings.push_back({"warn", html::Badge("warn", "identifiability") + " <a href=\"#identifiability\">fit</a>: " + w});
    }
    h += "</ul>\n";
  }
  if (f.weakest_combination.size() > 0) {
    h += "<p class=\"small\">Weakest combination (right singular vector of the smallest singular value, scaled "
         "coefficients): ";
    for (int j = 0; j < f.weakest_combination.size(); ++j) {
      h += (j ? ", " : "") + Num(f.weakest_combination[j], 2) + "\xC2\xB7<code>" +
           Esc(f.coefficients[static_cast<std::size_t>(j)].name) + "</code>";
    }
    h += ".</p>\n";
  }
  if (f.covariance_ok) h += "<h4>Correlation matrix</h4>\n" + CorrelationTable(*c);

  return h;
}

// RMS per trial and channel before and after, and the residual figure.
std::string FitResiduals(Context* c) {
  const IdentificationSummary& f = c->fit;
  const StudyFit& sf = *c->study.fit;
  std::string h;
  // RMS before and after.
  const char* keys[] = {"x", "y", "\xCF\x88", "u", "v", "r", "\xCE\xB4"};
  const char* units[] = {"m", "m", "deg", "m/s", "m/s", "deg/s", "deg"};
  const double sigmas[] = {sf.sigmas.x, sf.sigmas.y, sf.sigmas.psi_deg, sf.sigmas.u, sf.sigmas.v, sf.sigmas.r_degps, 0};
  html::Table rms({"trial", "channel", N("RMS before"), N("RMS after"), N("\xCF\x83 (measurement)"), N("after / \xCF\x83")});
  for (std::size_t k = 0; k < f.trials.size(); ++k) {
    const TrialReport& tr = f.trials[k];
    for (const auto& info : ChannelTable()) {
      const int ch = static_cast<int>(info.channel);
      if (tr.rms_after[ch] < 0 && tr.rms_before[ch] < 0) continue;
      const double to = 1.0 / info.to_si;
      const double after = tr.rms_after[ch] >= 0 ? tr.rms_after[ch] * to : kNaN;
      rms.Row({Esc(c->study.trials[sf.trials[k]].label), std::string(keys[ch]) + " [" + units[ch] + "]",
               N(tr.rms_before[ch] >= 0 ? Num(tr.rms_before[ch] * to, 3) : "\xE2\x80\x93"), N(Num(after, 3)),
               N(sigmas[ch] > 0 ? Num(sigmas[ch], 3) : "\xE2\x80\x93"),
               N(sigmas[ch] > 0 ? html::Fixed(after / sigmas[ch], 2) : "\xE2\x80\x93")});
    }
  }
  h += "<h3>Residuals before and after</h3>\n" + rms.Html();
  std::vector<plot::ResidualSeries> rs;
  for (std::size_t k = 0; k < f.trials.size(); ++k) {
    rs.push_back({c->study.trials[sf.trials[k]].label, &c->fit_trials[k].data, &f.trials[k].resimulated,
                  plot::SeriesColour(static_cast<int>(k))});
  }
  plot::ResidualPlotOptions ro;
  ro.title = "Fit residuals per channel: measured \xE2\x88\x92 re-simulated with the fitted coefficients";
  ro.subtitle = "open-loop re-simulation with the recorded rudder, RK4 at the trial times";
  ro.sigma = {sf.sigmas.x, sf.sigmas.y, sf.sigmas.psi_deg, sf.sigmas.u, sf.sigmas.v, sf.sigmas.r_degps, 0.0};
  h += c->figures.Add(plot::ResidualPlot(rs, ro), "fit-residuals",
                      "Residuals after the fit, per channel and trial, with the measurement sigma of the cost "
                      "(dashed). Residuals within about \xC2\xB1\xCF\x83 and without a trend mean the model explains "
                      "the trials to their noise.");
  // Before/after pictures: the manoeuvre figures carry database, fitted and measured tracks.
  std::string refs;
  for (const ManoeuvreResult& m : c->manoeuvres) {
    const std::string id = Slug(m.m->spec.text);
    for (const char* prefix : {"trajectory-", "zigzag-"}) {
      const std::string r = c->figures.Ref(prefix + id);
      if (!r.empty()) refs += (refs.empty() ? "" : ", ") + r;
    }
  }
  if (!refs.empty()) {
    h += "<p>Before and after: " + refs + " show the predictions with the database (blue) and the fitted (green) "
         "coefficients against the trials (vermillion).</p>\n";
  }
  return h;
}

}  // namespace

std::string FitSection(Context* c) {
  if (!c->has_fit) return "";
  std::string h = "<h2 id=\"fit\">Fit of the coefficients</h2>\n";
  h += FitSummary(c);
  std::vector<std::string> warnings;
  h += FitCoefficients(c, &warnings);
  h += FitIdentifiability(c, warnings);
  h += FitResiduals(c);
  return h;
}

}  // namespace shipfit::tools::report
