// The cross-validation section: the verdict, the folds (start vs fitted held-out errors, the chosen
// subsets) and a figure per horizon, from the CV.json of the study's <crossval>.
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "commands/report_context.h"

namespace shipfit::tools::report {

namespace {

// "turn35" for "trials/x/turn35.csv".
std::string TrialLabel(const std::string& file) { return std::filesystem::path(file).stem().string(); }

std::string Labels(const Json& files) {
  std::string out;
  for (std::size_t i = 0; i < files.size(); ++i) {
    if (files[i].type() == Json::Type::kString) out += (out.empty() ? "" : ", ") + TrialLabel(files[i].AsString());
  }
  return out;
}

std::string Codes(const Json& names) {
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (names[i].type() == Json::Type::kString) out += (out.empty() ? "" : " ") + ("<code>" + Esc(names[i].AsString()) + "</code>");
  }
  return out.empty() ? "\xE2\x80\x93" : out;
}

// The summary of `horizon` in an array of per-horizon summaries (nullptr when absent).
const Json* AtHorizon(const Json& summaries, double horizon) {
  for (std::size_t i = 0; i < summaries.size(); ++i) {
    if (JNum(summaries[i], "horizon_s") == horizon) return &summaries[i];
  }
  return nullptr;
}

double Mse(const Json& summaries, double horizon) {
  const Json* s = AtHorizon(summaries, horizon);
  return s != nullptr ? JNum(*s, "endpoint_mse_m2") : kNaN;
}

std::vector<double> Horizons(const Json& cv) {
  std::vector<double> out;
  for (std::size_t i = 0; i < cv["start"].size(); ++i) out.push_back(JNum(cv["start"][i], "horizon_s"));
  return out;
}

std::string FoldTable(const Json& cv, const std::vector<double>& horizons) {
  std::vector<Cell> header = {N("fold"), "held out", "converged", "fitted coefficients", "at a bound", "out of range"};
  for (double h : horizons) header.push_back(N(Num(h, 4) + " s: start \xE2\x86\x92 fitted [m\xC2\xB2]"));
  html::Table table(header);
  const Json& folds = cv["folds"];
  for (std::size_t i = 0; i < folds.size(); ++i) {
    const Json& f = folds[i];
    const bool converged = f["converged"].type() == Json::Type::kBool && f["converged"].AsBool();
    std::vector<Cell> row = {N(std::to_string(static_cast<long>(JNum(f, "fold")))), Esc(Labels(f["held_out"])),
                             html::Badge(converged ? "pass" : "warn", converged ? "yes" : "no"), Codes(f["free"]),
                             Codes(f["at_bound"]), Codes(f["out_of_range"])};
    for (double h : horizons) {
      const double s = Mse(f["start"], h), a = Mse(f["fitted"], h);
      row.push_back(N(Num(s, 3) + " \xE2\x86\x92 " + (std::isfinite(a) && std::isfinite(s) && a < s ? "<b>" + Num(a, 3) + "</b>" : Num(a, 3))));
    }
    table.Row(row);
  }
  std::vector<Cell> pooled = {N(""), "<b>all folds</b>", "", "", "", ""};
  for (double h : horizons) pooled.push_back(N(Num(Mse(cv["start"], h), 3) + " \xE2\x86\x92 " + Num(Mse(cv["fitted"], h), 3)));
  table.Row(pooled, "total");
  return table.Html();
}

std::string Figure(Context* c, const Json& cv, double horizon) {
  plot::CrossValidationPanel panel;
  panel.horizon_s = horizon;
  const Json& folds = cv["folds"];
  for (std::size_t i = 0; i < folds.size(); ++i) {
    panel.folds.push_back(std::to_string(static_cast<long>(JNum(folds[i], "fold"))) + ": " + Labels(folds[i]["held_out"]));
    panel.start.push_back(Mse(folds[i]["start"], horizon));
    panel.fitted.push_back(Mse(folds[i]["fitted"], horizon));
  }
  panel.pooled_start = Mse(cv["start"], horizon);
  panel.pooled_fitted = Mse(cv["fitted"], horizon);
  plot::CrossValidationPlotOptions o;
  o.title = "Cross-validation, held-out windows of " + Num(horizon, 4) + " s";
  o.subtitle = "endpoint MSE per fold: start model and the model fitted without the fold";
  const std::string id = "crossval-" + Slug(Num(horizon, 4) + "s");
  return c->figures.Add(plot::CrossValidationPlot(panel, o), id,
                        "Held-out endpoint mean-square error after " + Num(horizon, 4) +
                            " s, per fold: the start model (blue) and the model fitted to the other folds (green); "
                            "dashed: pooled over every fold.");
}

}  // namespace

std::string CrossvalSection(Context* c) {
  if (!c->crossval) return "";
  const StudyCrossvalResult& r = *c->crossval;
  const Json& cv = r.data;
  std::string h = "<h2 id=\"crossval\">Cross-validation</h2>\n";
  h += "<p>Each fold is fitted without its held-out trials and then predicts them in windows, each window from its "
       "measured first state with the recorded inputs (as <code>shipfit crossval</code>, docs/identification.md). A "
       "fit is worth handing over only if it predicts what it has not seen better than its start, with no window "
       "diverging more often and no coefficient outside its physical range.</p>\n";
  if (r.computed) {
    const StudyCrossval& a = *r.a;
    h += "<p>Free coefficients <code>" + Esc(a.setup.free) + "</code>, folds <code>" + Esc(a.folds) + "</code>, " +
         std::to_string(a.trials.size()) + " trials, shooting <code>" + Esc(a.setup.shooting) + "</code>" +
         (a.setup.default_bounds ? ", physical ranges as bounds" : ", <b>no default bounds</b>") + "; " +
         Num(r.seconds, 3) + " s.</p>\n";
  } else {
    h += "<p>Reused from <code>" + Esc(r.a->file) + "</code>.</p>\n";
  }
  const bool improves = cv["improves"].type() == Json::Type::kBool && cv["improves"].AsBool();
  const std::string verdict = cv["verdict"].type() == Json::Type::kString ? cv["verdict"].AsString() : "";
  h += "<p>" + html::Badge(improves ? "pass" : "fail", improves ? "hand over" : "do not hand over") + " " +
       Esc(verdict) + ".</p>\n";
  c->findings.push_back({improves ? "pass" : "fail", html::Badge(improves ? "pass" : "fail", "cross-validation") +
                                                         " <a href=\"#crossval\">" + Esc(verdict) + "</a>"});
  const std::vector<double> horizons = Horizons(cv);
  h += FoldTable(cv, horizons);
  const Json& subsets = cv["subsets"];
  if (subsets["in_every_fold"].type() == Json::Type::kArray) {
    h += "<p>Fitted in every fold: " + Codes(subsets["in_every_fold"]) + ".</p>\n";
  }
  for (double horizon : horizons) h += Figure(c, cv, horizon);
  return h;
}

}  // namespace shipfit::tools::report
