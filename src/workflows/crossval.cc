#include "shipfit/workflows/crossval.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <map>
#include <thread>

#include "shipfit/coefficients/schema.h"
#include "shipfit/core/error.h"
#include "shipfit/core/options.h"
#include "shipfit/core/text.h"
#include "shipfit/core/threads.h"

namespace shipfit {

namespace {

Json Strings(const std::vector<std::string>& v) {
  Json j = Json::Array();
  for (const std::string& s : v) j.Push(s);
  return j;
}

Json Horizons(const std::vector<HorizonSummary>& v) {
  Json j = Json::Array();
  for (const HorizonSummary& h : v) j.Push(ToJson(h));
  return j;
}

// Pools windows per horizon into summaries (as PredictWindows does for one model).
std::vector<HorizonSummary> Pool(const std::vector<double>& horizons, const std::vector<WindowPrediction>& windows) {
  std::vector<HorizonSummary> out;
  for (double h : horizons) {
    HorizonSummary s;
    s.horizon = h;
    std::vector<double> rms;
    double sum = 0.0;
    int n = 0;
    for (const WindowPrediction& w : windows) {
      if (w.horizon != h) continue;
      ++s.windows;
      if (w.diverged) {
        ++s.diverged;
        continue;
      }
      sum += w.endpoint_error_m * w.endpoint_error_m;
      ++n;
      rms.push_back(w.position_rms_m);
    }
    const double nan = std::nan("");
    s.endpoint_mse_m2 = n > 0 ? sum / n : nan;
    s.endpoint_rms_m = std::sqrt(s.endpoint_mse_m2);
    std::sort(rms.begin(), rms.end());
    const std::size_t m = rms.size();
    s.median_position_rms_m = m == 0 ? nan : (m % 2 == 1 ? rms[m / 2] : 0.5 * (rms[m / 2 - 1] + rms[m / 2]));
    out.push_back(s);
  }
  return out;
}

// The horizon closest to 60 s (the verdict's).
std::size_t VerdictIndex(const std::vector<double>& horizons) {
  std::size_t best = 0;
  for (std::size_t i = 1; i < horizons.size(); ++i) {
    if (std::abs(horizons[i] - 60.0) < std::abs(horizons[best] - 60.0)) best = i;
  }
  return best;
}

// One fold: fit to the training trials, predict the held-out ones with the start and the fitted model.
void RunFold(const Database& database, const std::string& ship_id, const std::string& set_name,
             const std::vector<PredictionTrial>& train, const std::vector<PredictionTrial>& test,
             const CrossValidationOptions& options, FoldResult* fold, std::vector<WindowPrediction>* start_windows,
             std::vector<WindowPrediction>* fitted_windows) {
  for (const PredictionTrial& t : train) fold->trained.push_back(t.file);
  for (const PredictionTrial& t : test) fold->held_out.push_back(t.file);
  try {
    std::vector<Trial> trials;
    for (const PredictionTrial& t : train) trials.push_back(PrepareTrial(t.file, t.trajectory));
    FitWorkflowOptions fit = options.fit;
    fit.identification.verbose = false;
    fit.identification.threads = 1;
    fit.identification.progress = nullptr;
    fit.log = nullptr;
    FitWorkflowResult result;
    RunFitWorkflow(database, ship_id, set_name, trials, fit, &result);
    fold->converged = result.summary.converged;
    fold->message = result.summary.message;
    fold->fitted = result.fitted;
    const FamilyTraits& family = database.FindShip(ship_id).FindSet(set_name).family();
    for (const FittedCoefficient& f : result.fitted) {
      fold->free.push_back(f.name);
      if (f.at_bound) fold->at_bound.push_back(f.name);
      const std::optional<PhysicalRange> range = PhysicalRangeOf(family, f.name);
      const double tol = 1e-9 * std::max(1.0, std::abs(f.value));
      if (range && (f.value < range->lower - tol || f.value > range->upper + tol)) fold->out_of_range.push_back(f.name);
    }
    const Ship& ship = database.FindShip(ship_id);
    const auto start_model = BuildModel(ship, ship.FindSet(set_name), ModelOptions());
    const Ship& tuned = result.database.FindShip(ship_id);
    const auto fitted_model = BuildModel(tuned, tuned.FindSet(set_name), ModelOptions());
    PredictWindows(*start_model, test, options.prediction, start_windows, &fold->start);
    PredictWindows(*fitted_model, test, options.prediction, fitted_windows, &fold->after);
  } catch (const InputError& e) {
    fold->converged = false;
    fold->message = e.what();
  }
}

std::string Verdict(const CrossValidationResult& r, std::size_t k, int folds_run) {
  const HorizonSummary& s = r.start[k];
  const HorizonSummary& f = r.after[k];
  char buf[400];
  if (!std::isfinite(s.endpoint_mse_m2) || !std::isfinite(f.endpoint_mse_m2)) {
    std::snprintf(buf, sizeof(buf), "no verdict: no held-out %g s window was predicted by both models",
                  r.verdict_horizon);
    return buf;
  }
  const char* how = f.endpoint_mse_m2 < s.endpoint_mse_m2 ? "improves" : "does NOT improve";
  std::snprintf(buf, sizeof(buf),
                "the fit %s the held-out %g s endpoint MSE: %.3g m^2 (start) -> %.3g m^2 (fitted), better in %d of %d "
                "folds",
                how, r.verdict_horizon, s.endpoint_mse_m2, f.endpoint_mse_m2, r.folds_improved, folds_run);
  return buf;
}

}  // namespace

bool CrossValidationOptions::IsValid(std::string* why) const {
  if (folds != "loto") {
    double k = 0;
    if (!ParseDecimal(folds, &k) || k != std::floor(k) || k < 2 || k > 1000) {
      *why = "folds '" + folds + "' is not loto or a whole number of folds K in [2, 1000]";
      return false;
    }
  }
  if (!CheckRange("threads", threads, 0, 256, why, "(0 = all cores)")) return false;
  if (prediction.horizons.empty()) {
    *why = "horizons: cross-validation needs at least one prediction horizon (e.g. 10,30,60 s)";
    return false;
  }
  return prediction.IsValid(why);
}

Json ToJson(const FoldResult& fold) {
  Json coefficients = Json::Array();
  for (const FittedCoefficient& f : fold.fitted) {
    coefficients.Push(Json::Object()
                          .Set("name", f.name)
                          .Set("start", f.start)
                          .Set("value", f.value)
                          .Set("std_error", f.std_error >= 0 ? Json(f.std_error) : Json())
                          .Set("at_bound", f.at_bound));
  }
  return Json::Object()
      .Set("fold", fold.fold)
      .Set("held_out", Strings(fold.held_out))
      .Set("trained", Strings(fold.trained))
      .Set("converged", fold.converged)
      .Set("message", fold.message)
      .Set("free", Strings(fold.free))
      .Set("at_bound", Strings(fold.at_bound))
      .Set("out_of_range", Strings(fold.out_of_range))
      .Set("coefficients", coefficients)
      .Set("start", Horizons(fold.start))
      .Set("fitted", Horizons(fold.after));
}

Json ToJson(const CrossValidationResult& r) {
  Json folds_json = Json::Array();
  std::map<std::string, int> selected;
  for (const FoldResult& f : r.folds) {
    folds_json.Push(ToJson(f));
    for (const std::string& n : f.free) ++selected[n];
  }
  // How often each coefficient was fitted, and those fitted in every fold.
  Json frequency = Json::Object();
  Json in_all = Json::Array();
  for (const auto& [name, count] : selected) {
    frequency.Set(name, count);
    if (count == static_cast<int>(r.folds.size())) in_all.Push(name);
  }
  return Json::Object()
      .Set("folds", folds_json)
      .Set("start", Horizons(r.start))
      .Set("fitted", Horizons(r.after))
      .Set("verdict_horizon_s", r.verdict_horizon)
      .Set("folds_improved", r.folds_improved)
      .Set("improves", r.improves)
      .Set("subsets", Json::Object().Set("frequency", frequency).Set("in_every_fold", in_all))
      .Set("verdict", r.verdict);
}

std::string CrossValidationResult::Table() const {
  std::string out;
  char buf[300];
  auto num = [](double v) {
    char b[32];
    if (!std::isfinite(v)) return std::string("-");
    std::snprintf(b, sizeof(b), "%.3g", v);
    return std::string(b);
  };
  std::snprintf(buf, sizeof(buf), "%-5s %-36s %9s %12s %12s  %s\n", "fold", "held out", "horizon", "start MSE",
                "fitted MSE", "free (at bound)");
  out += buf;
  for (const FoldResult& f : folds) {
    for (std::size_t k = 0; k < f.start.size() && k < f.after.size(); ++k) {
      std::string free;
      for (const std::string& n : f.free) {
        const bool b = std::find(f.at_bound.begin(), f.at_bound.end(), n) != f.at_bound.end();
        free += (free.empty() ? "" : ",") + n + (b ? "*" : "");
      }
      std::string held = f.held_out.empty() ? "-" : f.held_out.front();
      if (held.size() > 36) held = "..." + held.substr(held.size() - 33);
      std::snprintf(buf, sizeof(buf), "%-5d %-36s %8gs %12s %12s  %s\n", f.fold, held.c_str(), f.start[k].horizon,
                    num(f.start[k].endpoint_mse_m2).c_str(), num(f.after[k].endpoint_mse_m2).c_str(),
                    k == 0 ? free.c_str() : "");
      out += buf;
    }
    if (f.start.empty()) {
      std::snprintf(buf, sizeof(buf), "%-5d failed: %s\n", f.fold, f.message.c_str());
      out += buf;
    }
  }
  for (std::size_t k = 0; k < start.size() && k < after.size(); ++k) {
    std::snprintf(buf, sizeof(buf), "all   %-36s %8gs %12s %12s\n", "", start[k].horizon,
                  num(start[k].endpoint_mse_m2).c_str(), num(after[k].endpoint_mse_m2).c_str());
    out += buf;
  }
  return out + verdict + "\n";
}

void RunCrossValidation(const Database& database, const std::string& ship_id, const std::string& set_name,
                        const std::vector<PredictionTrial>& trials, const CrossValidationOptions& options,
                        CrossValidationResult* result) {
  std::string why;
  if (!options.IsValid(&why)) throw InputError(why);
  if (trials.size() < 2) throw InputError("cross-validation needs at least two trials");
  const std::size_t nfolds =
      options.folds == "loto" ? trials.size() : static_cast<std::size_t>(std::stoi(options.folds));
  if (nfolds > trials.size()) {
    throw InputError("--folds " + options.folds + ": more folds than trials (" + std::to_string(trials.size()) + ")");
  }
  *result = CrossValidationResult();
  result->folds.resize(nfolds);
  std::vector<std::vector<WindowPrediction>> start_w(nfolds), fitted_w(nfolds);
  PredictionOptions prediction = options.prediction;
  prediction.closed_loop = ClosedLoop::kOff;
  CrossValidationOptions fold_options = options;
  fold_options.prediction = prediction;
  std::atomic<std::size_t> next{0};
  auto worker = [&]() {
    for (std::size_t f = next++; f < nfolds; f = next++) {
      std::vector<PredictionTrial> train, test;
      for (std::size_t i = 0; i < trials.size(); ++i) (i % nfolds == f ? test : train).push_back(trials[i]);
      result->folds[f].fold = static_cast<int>(f) + 1;
      RunFold(database, ship_id, set_name, train, test, fold_options, &result->folds[f], &start_w[f], &fitted_w[f]);
    }
  };
  const int threads = std::min<int>(ThreadCount(options.threads), static_cast<int>(nfolds));
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool) t.join();

  std::vector<WindowPrediction> all_start, all_fitted;
  for (std::size_t f = 0; f < nfolds; ++f) {
    all_start.insert(all_start.end(), start_w[f].begin(), start_w[f].end());
    all_fitted.insert(all_fitted.end(), fitted_w[f].begin(), fitted_w[f].end());
  }
  result->start = Pool(prediction.horizons, all_start);
  result->after = Pool(prediction.horizons, all_fitted);
  const std::size_t k = VerdictIndex(prediction.horizons);
  result->verdict_horizon = prediction.horizons[k];
  int folds_run = 0, folds_at_bound = 0, folds_out = 0;
  std::vector<std::string> out_names;
  for (const FoldResult& f : result->folds) {
    if (f.start.size() <= k || f.after.size() <= k) continue;
    ++folds_run;
    if (f.after[k].endpoint_mse_m2 < f.start[k].endpoint_mse_m2) ++result->folds_improved;
    folds_at_bound += f.at_bound.empty() ? 0 : 1;
    folds_out += f.out_of_range.empty() ? 0 : 1;
    for (const std::string& n : f.out_of_range) {
      if (std::find(out_names.begin(), out_names.end(), n) == out_names.end()) out_names.push_back(n);
    }
  }
  // Diverged windows are left out of the MSE: more of them after the fit is a worse model, whatever the MSE says.
  const bool more_diverged = result->after[k].diverged > result->start[k].diverged;
  result->improves = folds_run > 0 && result->after[k].endpoint_mse_m2 < result->start[k].endpoint_mse_m2 &&
                     !more_diverged && folds_out == 0;
  result->verdict = Verdict(*result, k, folds_run);
  if (more_diverged) {
    result->verdict += "; " + std::to_string(result->after[k].diverged) + " held-out windows diverge with the fitted "
                       "model (" + std::to_string(result->start[k].diverged) + " with the start), left out of its MSE";
  }
  if (folds_out > 0) {
    std::string names;
    for (const std::string& n : out_names) names += (names.empty() ? "" : ", ") + n;
    result->verdict += "; coefficients outside their physical ranges in " + std::to_string(folds_out) + " of " +
                       std::to_string(folds_run) + " folds (" + names + ")";
  }
  if (folds_at_bound > 0) {
    result->verdict += "; " + std::to_string(folds_at_bound) + " folds end at a bound of the physical ranges (see "
                       "at_bound): those coefficients are not determined by the trials";
  }
  if (!result->improves) result->verdict += ": do not hand over the fitted model";
}

}  // namespace shipfit
