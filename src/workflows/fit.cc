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
  const FamilyTraits& family = TraitsOf(set.model);
  if (family.hull_monomials) {
    int eq = 0, pv = 0, pr = 0;
    hydro = ParseMmgHullName(c.name, &eq, &pv, &pr);
    degree = pv + pr;
  } else if (!family.abkowitz_terms) {
    // Named hull terms (the harbour family's Yv, Xvr, CD, ...) by the degree the schema gives them.
    const NamedCoefficientInfo* info = FindNamedCoefficient(family.family, c.name);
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

FitConfig MakeFitConfig(const Model& model, const CoefficientSet& set, const FitSetupOptions& setup) {
  FitConfig config;
  config.free = SelectFreeCoefficients(set, setup.free, setup.fixed, setup.where);
  AddBounds(model, set, setup.bounds, &config);
  AddPriors(model, set, setup, PresetOf(Trim(setup.free)) == FreePreset::kMissing, &config);
  return config;
}

void ApplyFitSetup(const FitSetupOptions& setup, IdentificationOptions* options) {
  std::string why;
  if (!options->sigmas.Parse(setup.sigma, &why)) throw InputError("--sigma: " + why);
  ParseLoss(setup.loss, "--loss", options);
  ParseShooting(setup.shooting, "--shooting", options);
}

void RunFitWorkflow(const Database& database, const std::string& ship_id, const std::string& set_name,
                    const std::vector<Trial>& trials, const FitWorkflowOptions& options, FitWorkflowResult* result) {
  *result = FitWorkflowResult();
  result->database = database;
  Ship& ship = result->database.FindShip(ship_id);
  CoefficientSet& set = ship.FindSet(set_name);
  const std::shared_ptr<const Model> model_ptr = BuildModel(ship, set, ModelOptions());
  const Model& model = *model_ptr;

  result->config = MakeFitConfig(model, set, options.setup);
  IdentificationOptions identification = options.identification;
  ApplyFitSetup(options.setup, &identification);
  std::string why;
  if (!identification.IsValid(&why)) throw InputError(why);
  if (options.setup.start != "database" && options.setup.start != "regression") {
    throw InputError("--start: '" + options.setup.start + "' is not database or regression");
  }

  result->parameters = model.parameters();
  result->start_note = "database values";
  if (options.setup.start == "regression") {
    RegressionSummary reg;
    EquationErrorStart(model, trials, result->config.free, &result->parameters, &reg, 5, identification.inputs);
    result->start_note = "equation-error regression (" + reg.message + ")";
    if (options.log) options.log("start: " + result->start_note);
  }
  Identify(model, trials, result->config, identification, &result->parameters, &result->summary);

  result->report = FitReport(model, ship, set, trials, identification, options.command, result->start_note,
                             result->summary);
  result->fitted = FittedCoefficients(model, result->summary);
  WriteBackOptions write_back = options.write_back;
  if (write_back.source.empty()) {
    std::vector<std::string> files;
    for (const Trial& t : trials) files.push_back(t.file);
    write_back.source = FitSource(options.tool, files);
  }
  WriteBack(result->fitted, write_back, &set);
}

}  // namespace shipfit
