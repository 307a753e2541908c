#include "shipfit/workflows/fit.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "shipfit/coefficients/schema.h"
#include "shipfit/core/error.h"
#include "shipfit/core/text.h"
#include "shipfit/identification/regression.h"

namespace shipfit {

namespace {

// Prior sigma of an estimated coefficient under --free missing, relative to the estimate, when the
// database gives no standard error: Clarke-type regressions scatter by tens of per cent.
constexpr double kMissingPriorRelativeSigma = 0.3;

// Whether `c` belongs to a preset's free set.
bool InPreset(const CoefficientSet& set, const Coefficient& c, FreePreset preset) {
  // The hull monomial's degree: Abkowitz terms, or MMG X/Y/N v r names; 0 for the rest.
  bool hydro = !c.term.IsAcceleration() && !IsWindCoefficient(c.name);
  int degree = c.term.Degree();
  const FamilyTraits& family = set.family();
  if (family.hull_monomials) {
    int eq = 0, pv = 0, pr = 0;
    hydro = ParseMmgHullName(c.name, &eq, &pv, &pr);
    degree = pv + pr;
  } else if (!family.abkowitz_terms) {
    // Named hull terms (the harbour family's Yv, Xvr, CD, ...) by the degree the schema gives them.
    const NamedCoefficientInfo* info = family.FindNamed(c.name);
    degree = info != nullptr ? info->hull_degree : 0;
    hydro = degree > 0;
  }
  switch (preset) {
    case FreePreset::kLinear:
      return hydro && degree == 1;
    case FreePreset::kNonlinear:
      return hydro && degree >= 2;
    case FreePreset::kMissing:
      return c.provenance != Provenance::kPublished;
    case FreePreset::kList:
      break;
  }
  return false;
}

FreePreset PresetOf(const std::string& mode) {
  FreePreset preset = FreePreset::kList;
  EnumFromString(kFreePresetTable, mode, &preset);
  return preset;
}

// "; did you mean Nr? (the set has Xu, ... or Nd)": the end of the message on an unknown coefficient name.
std::string NotInSet(const CoefficientSet& set, const std::string& name) {
  return UnknownNameHint(name, set.Names(), "the set has");
}

void AddBounds(const Model& model, const CoefficientSet& set, const std::vector<std::string>& bounds,
               FitConfig* config) {
  for (const std::string& b : bounds) {
    const auto eq = b.find('=');
    const auto colon = b.find(':', eq == std::string::npos ? 0 : eq);
    double lo = 0, hi = 0;
    if (eq == std::string::npos || colon == std::string::npos || !ParseDouble(b.substr(eq + 1, colon - eq - 1), &lo) ||
        !ParseDouble(b.substr(colon + 1), &hi)) {
      throw InputError("--bound: '" + b + "' is not NAME=LO:HI");
    }
    const std::string name = Trim(b.substr(0, eq));
    const int idx = model.IndexOf(name);
    if (idx < 0) throw InputError("--bound: coefficient '" + name + "' is not in the set" + NotInSet(set, name));
    if (!(lo < hi)) throw InputError("--bound: '" + b + "': contradictory bounds (LO must be below HI)");
    const double sign = model.ConventionSign(idx);
    config->bounds[name] = sign > 0 ? std::make_pair(lo, hi) : std::make_pair(-hi, -lo);
  }
}

// The physical range of each free coefficient as its bound (narrowed by a user's --bound).
void AddPhysicalBounds(const Model& model, const CoefficientSet& set, FitConfig* config) {
  const FamilyTraits& family = set.family();
  for (const std::string& name : config->free) {
    const std::optional<PhysicalRange> range = PhysicalRangeOf(family, name);
    if (!range) continue;
    const int idx = model.IndexOf(name);
    const double sign = model.ConventionSign(idx);
    const std::pair<double, double> physical =
        sign > 0 ? std::make_pair(range->lower, range->upper) : std::make_pair(-range->upper, -range->lower);
    const double start = model.parameters()[static_cast<std::size_t>(idx)];
    auto describe = [&]() {
      return "[" + FormatDouble(range->lower) + ", " + FormatDouble(range->upper) + "] (" + range->reason + ")";
    };
    if (start < physical.first || start > physical.second) {
      throw InputError("--free: '" + name + "' starts at " + FormatDouble(sign * start) +
                       ", outside its physical range " + describe() +
                       "; correct the start value, or fit without the physical ranges (--no-default-bounds)");
    }
    auto user = config->bounds.find(name);
    if (user == config->bounds.end()) {
      config->bounds[name] = physical;
      config->bound_sources[name] = std::string("physical: ") + range->reason;
      continue;
    }
    const double lo = std::max(user->second.first, physical.first), hi = std::min(user->second.second, physical.second);
    if (!(lo < hi)) {
      throw InputError("--bound: the bound of '" + name + "' lies outside its physical range " + describe() +
                       " (--no-default-bounds drops the physical ranges)");
    }
    user->second = {lo, hi};
    config->bound_sources[name] = "user, within physical";
  }
}

void AddPriors(const Model& model, const CoefficientSet& set, const FitSetupOptions& setup, bool missing,
               FitConfig* config) {
  const std::vector<double>& start = model.parameters();
  auto add_prior = [&](const std::string& name, double sigma) {
    const int idx = model.IndexOf(name);
    if (idx < 0) throw InputError("--prior: coefficient '" + name + "' is not in the set" + NotInSet(set, name));
    if (!(sigma > 0)) throw InputError("--prior: the sigma of '" + name + "' must be positive");
    config->priors[name] = Prior{start[static_cast<std::size_t>(idx)], sigma};
  };
  if (setup.prior_sigma < 0) throw InputError("--prior-sigma must be positive");
  if (setup.prior_sigma > 0) {
    for (const std::string& name : config->free) {
      const int idx = model.IndexOf(name);
      if (idx < 0) throw InputError("--prior: coefficient '" + name + "' is not in the set");
      const double p0 = start[static_cast<std::size_t>(idx)];
      if (p0 == 0.0) throw InputError("--prior-sigma: '" + name + "' starts at zero; give --prior " + name + "=SIGMA");
      add_prior(name, setup.prior_sigma * std::abs(p0));
    }
  }
  for (const std::string& pr : setup.priors) {
    const auto eq = pr.find('=');
    double sigma = 0;
    if (eq == std::string::npos || !ParseDouble(pr.substr(eq + 1), &sigma)) {
      throw InputError("--prior: '" + pr + "' is not NAME=SIGMA");
    }
    add_prior(Trim(pr.substr(0, eq)), sigma);
  }
  // Estimated coefficients fitted with --free missing keep their estimate as a prior: sigma = its
  // standard error when the database has one, else --prior-sigma, else 30 % of the estimate.
  if (!missing) return;
  for (const std::string& name : config->free) {
    const Coefficient* c = set.Find(name);
    if (config->priors.count(name) > 0) continue;
    if (c->std_error && c->std_error->value > 0) {
      add_prior(name, c->std_error->value);
    } else if (c->value() != 0.0) {
      add_prior(name, kMissingPriorRelativeSigma * std::abs(c->value()));
    }
  }
}

// What an estimate at its bound means, in the summary's notes.
void NoteBounds(const Model& model, const FitConfig& config, IdentificationSummary* summary) {
  for (const CoefficientEstimate& e : summary->coefficients) {
    if (!e.at_bound) continue;
    const auto source = config.bound_sources.find(e.name);
    const std::string why = source != config.bound_sources.end() ? source->second : "user";
    const double sign = model.ConventionSign(e.index);
    summary->notes.push_back(e.name + " ended at its bound (value " + FormatDouble(sign * e.value) + "; " + why +
                             "): the trials do not determine it within that range, or the model cannot reproduce "
                             "them (model error); do not trust it: fix it (--fixed), choose the identifiable subset "
                             "(--free auto) or add trials that excite it");
  }
}

// FIT.json: the names at a bound, and every bound with its source (stored convention; null = open).
void AddBoundsReport(const Model& model, const FitConfig& config, bool default_bounds,
                     const IdentificationSummary& summary, Json* report) {
  Json at_bound = Json::Array();
  for (const CoefficientEstimate& e : summary.coefficients) {
    if (e.at_bound) at_bound.Push(e.name);
  }
  Json bounds = Json::Array();
  for (const std::string& name : config.free) {
    const auto it = config.bounds.find(name);
    if (it == config.bounds.end()) continue;
    const double sign = model.ConventionSign(model.IndexOf(name));
    const double lo = sign > 0 ? it->second.first : -it->second.second;
    const double hi = sign > 0 ? it->second.second : -it->second.first;
    const auto source = config.bound_sources.find(name);
    bounds.Push(Json::Object()
                    .Set("name", name)
                    .Set("lower", std::isfinite(lo) ? Json(lo) : Json())
                    .Set("upper", std::isfinite(hi) ? Json(hi) : Json())
                    .Set("source", source != config.bound_sources.end() ? source->second : "user"));
  }
  report->Set("default_bounds", default_bounds).Set("bounds", bounds).Set("at_bound", at_bound);
}

}  // namespace

std::vector<std::string> SelectFreeCoefficients(const CoefficientSet& set, const std::string& free_text,
                                                const std::string& fixed, const std::string& where) {
  std::vector<std::string> free;
  const std::string mode = Trim(free_text);
  const FreePreset preset = PresetOf(mode);
  if (preset != FreePreset::kList) {
    for (const Coefficient& c : set.coefficients) {
      if (InPreset(set, c, preset)) free.push_back(c.name);
    }
  } else {
    for (const std::string& name : SplitNames(mode)) {
      if (set.Find(name) == nullptr) {
        throw InputError("--free: coefficient '" + name + "' is not in set '" + set.name + "'" + where +
                         NotInSet(set, name));
      }
      if (std::find(free.begin(), free.end(), name) != free.end()) throw InputError("--free: '" + name + "' twice");
      free.push_back(name);
    }
  }
  for (const std::string& name : SplitNames(fixed)) {
    if (set.Find(name) == nullptr) {
      throw InputError("--fixed: coefficient '" + name + "' is not in the set" + NotInSet(set, name));
    }
    free.erase(std::remove(free.begin(), free.end(), name), free.end());
  }
  if (free.empty()) throw InputError("--free selects no coefficient (" + mode + ")");
  return free;
}

bool IsAutoFree(const std::string& free) {
  const std::string mode = Trim(free);
  return mode == "auto" || mode.rfind("auto:", 0) == 0;
}

std::vector<std::string> AutoCandidates(const CoefficientSet& set, const std::string& free, const std::string& fixed) {
  const std::string mode = Trim(free);
  std::vector<std::string> out;
  if (mode.rfind("auto:", 0) == 0) {
    out = SelectFreeCoefficients(set, mode.substr(5), fixed);
  } else {
    for (const Coefficient& c : set.coefficients) {
      if (c.value() != 0.0) out.push_back(c.name);
    }
    for (const std::string& name : SplitNames(fixed)) {
      if (set.Find(name) == nullptr) throw InputError("--fixed: coefficient '" + name + "' is not in the set");
      out.erase(std::remove(out.begin(), out.end(), name), out.end());
    }
  }
  if (out.empty()) throw InputError("--free auto: no candidate coefficient (every value is zero or fixed)");
  return out;
}

FitConfig MakeFitConfig(const Model& model, const CoefficientSet& set, const FitSetupOptions& setup) {
  FitConfig config;
  config.free = SelectFreeCoefficients(set, setup.free, setup.fixed, setup.where);
  AddBounds(model, set, setup.bounds, &config);
  for (const auto& [name, bound] : config.bounds) config.bound_sources[name] = "user";
  if (setup.default_bounds) AddPhysicalBounds(model, set, &config);
  AddPriors(model, set, setup, PresetOf(Trim(setup.free)) == FreePreset::kMissing, &config);
  return config;
}

void ApplyFitSetup(const FitSetupOptions& setup, IdentificationOptions* options) {
  std::string why;
  if (!options->sigmas.Parse(setup.sigma, &why)) throw InputError("--sigma: " + why);
  ParseLoss(setup.loss, "--loss", options);
  ParseShooting(setup.shooting, "--shooting", options);
}

namespace {

// The fit of RunFitWorkflow(subject), with the FIT.json "start" of the database values named by the caller.
void RunFit(const FitSubject& subject, const std::vector<Trial>& trials, const FitWorkflowOptions& options,
            const std::string& own_values, FitWorkflowResult* result) {
  *result = FitWorkflowResult();
  result->set = subject.set;
  const Ship& ship = subject.ship;
  CoefficientSet& set = result->set;
  result->model = BuildModel(ship, set, subject.model);
  const Model& model = *result->model;

  IdentificationOptions identification = options.identification;
  ApplyFitSetup(options.setup, &identification);
  std::string why;
  if (!identification.IsValid(&why)) throw InputError(why);
  FitSetupOptions setup = options.setup;
  if (IsAutoFree(setup.free)) {
    // The identifiable subset of the candidates at the set's values; the rest stay at them.
    SubsetSelectionOptions selection;
    selection.collinearity_threshold = setup.collinearity;
    const std::vector<std::string> candidates = AutoCandidates(set, setup.free, setup.fixed);
    SelectIdentifiableSubset(model, trials, candidates, model.parameters(), identification, selection,
                             &result->selection);
    result->automatic = true;
    setup.free.clear();
    for (const std::string& name : result->selection.chosen) setup.free += (setup.free.empty() ? "" : ",") + name;
    setup.fixed.clear();
    if (options.log) {
      options.log("free (auto, collinearity index <= " + FormatDouble(setup.collinearity) + "): " + setup.free);
    }
  }
  result->config = MakeFitConfig(model, set, setup);
  if (options.setup.start != "database" && options.setup.start != "regression") {
    throw InputError("--start: '" + options.setup.start + "' is not database or regression");
  }

  result->parameters = model.parameters();
  result->start_note = own_values;
  if (options.setup.start == "regression") {
    RegressionSummary reg;
    EquationErrorStart(model, trials, result->config.free, &result->parameters, &reg, 5, identification.inputs);
    result->start_note = "equation-error regression (" + reg.message + ")";
    if (options.log) options.log("start: " + result->start_note);
  }
  Identify(model, trials, result->config, identification, &result->parameters, &result->summary);

  NoteBounds(model, result->config, &result->summary);
  result->report = FitReport(model, ship, set, trials, identification, options.command, result->start_note,
                             result->summary);
  AddBoundsReport(model, result->config, options.setup.default_bounds, result->summary, &result->report);
  if (result->automatic) result->report.Set("selection", result->selection.ToJson());
  result->fitted = FittedCoefficients(model, result->summary);
  WriteBackOptions write_back = options.write_back;
  if (write_back.source.empty()) {
    std::vector<std::string> files;
    for (const Trial& t : trials) files.push_back(t.file);
    write_back.source = FitSource(options.tool, files);
  }
  WriteBack(result->fitted, write_back, &set);
}

}  // namespace

void RunFitWorkflow(const FitSubject& subject, const std::vector<Trial>& trials, const FitWorkflowOptions& options,
                    FitWorkflowResult* result) {
  RunFit(subject, trials, options, "set values", result);
}

void RunFitWorkflow(const Database& database, const std::string& ship_id, const std::string& set_name,
                    const std::vector<Trial>& trials, const FitWorkflowOptions& options, FitWorkflowResult* result) {
  const Ship& ship = database.FindShip(ship_id);
  const FitSubject subject{ship, ship.FindSet(set_name), ModelOptions()};
  RunFit(subject, trials, options, "database values", result);
  result->database = database;
  result->database.FindShip(ship_id).FindSet(set_name) = result->set;
}

}  // namespace shipfit
