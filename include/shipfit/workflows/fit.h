// The fit workflow: `shipfit fit`, the study report's <fit>, the GUI's fit and shipfit.fit() in
// Python are this one function and its setup, in the set's own convention.
//
//   FitWorkflowOptions options;
//   options.setup.free = "Yv,Yr,Nv,Nr";          // or a preset: linear | nonlinear | missing
//   options.setup.bounds = {"Nr=-0.1:0"};        // stored convention, as the database writes it
//   options.setup.shooting = "auto";
//   FitWorkflowResult result;
//   RunFitWorkflow(db, "mariner", "", trials, options, &result);
//   result.report;                               // the FIT.json document
//   result.database;                             // the tuned database (written back in memory)
//
// The same fit of given values, not a database's (the GUI's edited, unsaved working set):
//   FitSubject subject{ship, working_set, ModelOptions()};
//   RunFitWorkflow(subject, trials, options, &result);
//   result.set;                                  // the working set with the fitted values written back
//
// Text settings (free, bounds, priors, loss, shooting, sigma) are parsed here and their errors are
// InputErrors that name the option as the command line spells it ("--bound: 'Nr=1' is not
// NAME=LO:HI"), so every front end reports the same message.
#ifndef SHIPFIT_WORKFLOWS_FIT_H_
#define SHIPFIT_WORKFLOWS_FIT_H_

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "shipfit/coefficients/database.h"
#include "shipfit/core/json.h"
#include "shipfit/identification/identify.h"
#include "shipfit/models/model.h"
#include "shipfit/workflows/write_back.h"

namespace shipfit {

// The free-set presets of --free besides an explicit list of names.
enum class FreePreset { kList, kLinear, kNonlinear, kMissing };
constexpr EnumEntry<FreePreset> kFreePresetTable[] = {{FreePreset::kLinear, "linear"},
                                                      {FreePreset::kNonlinear, "nonlinear"},
                                                      {FreePreset::kMissing, "missing"}};

// The fit's settings as text, exactly as `shipfit fit` takes them (docs/identification.md).
struct FitSetupOptions {
  std::string free;                  // NAME,NAME,... | linear | nonlinear | missing | auto[:NAME,NAME,...]
  double collinearity = 15.0;        // --free auto: the collinearity-index threshold of the subset
  std::string fixed;                 // NAME,... removed from the free set
  std::vector<std::string> bounds;   // NAME=LO:HI in the set's own convention (narrows a physical range)
  // The family's physical ranges (PhysicalRangeOf) as bounds on the free coefficients (--no-default-bounds: off).
  bool default_bounds = true;
  double prior_sigma = 0.0;          // > 0: Gaussian prior sigma = REL * |start| on every free coefficient
  std::vector<std::string> priors;   // NAME=SIGMA around the start value
  std::string loss = "none";         // none | huber:S | cauchy:S
  std::string shooting = "auto";     // single | multiple:SEGMENT_S | auto
  std::string sigma;                 // measurement sigmas "psi=0.1,x=1,..." ("" = defaults)
  std::string start = "database";    // database | regression (equation-error start)
  // Appended to the --free message "coefficient 'X' is not in set 'S'", e.g. " of ship 'mariner'
  // (coefficients/mariner.xml)".
  std::string where;
};

// The free coefficients that `free` (a preset or a list) and `fixed` select, in the set's order for
// a preset and in the given order for a list. Presets: linear = the hydrodynamic (not acceleration,
// not wind) terms of degree 1, nonlinear = of degree >= 2 (an MMG set: its X/Y/N hull polynomial
// names, degree = the powers of v and r), missing = every coefficient that is not published.
// @throws InputError naming an unknown (`where` appended) or repeated name, or an empty selection.
std::vector<std::string> SelectFreeCoefficients(const CoefficientSet& set, const std::string& free,
                                                const std::string& fixed, const std::string& where = "");

// Free set, bounds and priors for Identify(), converted to the model's internal convention: a bound
// [lo, hi] of a coefficient with ConventionSign -1 becomes [-hi, -lo]; priors are centred on the
// model's (start) parameters. With setup.default_bounds every free coefficient with a physical range
// (schema.h PhysicalRangeOf) is bounded by it, a --bound narrowing it. Under --free missing every
// estimate without a prior gets one: sigma = its std_error, else 30 % of |value|. @throws InputError
// naming the option and the coefficient (also a start outside its physical range).
FitConfig MakeFitConfig(const Model& model, const CoefficientSet& set, const FitSetupOptions& setup);

// Applies the text settings (sigma, loss, shooting) to `options`. @throws InputError "--sigma: ...",
// "--loss: ...", "--shooting: ...".
void ApplyFitSetup(const FitSetupOptions& setup, IdentificationOptions* options);

struct FitWorkflowOptions {
  FitSetupOptions setup;
  IdentificationOptions identification;  // inputs, initial state, solver; setup's text fields override
  std::string command;                   // FIT.json "command": what ran the fit (the command line)
  std::string tool = "shipfit";          // provenance: "<tool> fit to <trial files>"
  WriteBackOptions write_back;           // source "" = FitSource(tool, trial files)
  // Progress lines before the solve ("start: equation-error regression (...)"); null = none.
  std::function<void(const std::string& line)> log;
};

// What a fit adjusts, by value: a ship and the coefficient set whose values start the fit, with the
// options of its model. The set is one of the ship's sets or a working copy of one with edited values
// (it need not be in ship.sets: the GUI fits its unsaved values, or their linear-terms variant).
struct FitSubject {
  Ship ship;
  CoefficientSet set;
  ModelOptions model;  // BuildModel(ship, set, model)
};

struct FitWorkflowResult {
  std::shared_ptr<const Model> model;      // the model that was fitted, built from the subject
  CoefficientSet set;                      // the subject's set with the fitted values written back
  IdentificationSummary summary;
  std::vector<double> parameters;          // fitted, internal convention, the model's order
  std::vector<FittedCoefficient> fitted;   // stored convention
  FitConfig config;                        // free set, bounds and priors as Identify() took them
  std::string start_note;                  // "database values" | "equation-error regression (...)"
  Database database;                       // the input database with the fitted values written back
                                           // (empty when the fit ran on a FitSubject)
  Json report;                             // FIT.json
  bool automatic = false;                  // --free auto: `selection` says how the free set was chosen
  SubsetSelection selection;
};

// The candidates of --free auto[:LIST]: the listed names, else every coefficient of the set with a non-zero
// value. @throws InputError naming an unknown name.
std::vector<std::string> AutoCandidates(const CoefficientSet& set, const std::string& free, const std::string& fixed);
bool IsAutoFree(const std::string& free);

// Runs the whole fit of a subject: setup, optional regression start (setup.start "database": the
// set's own values), Identify(), FIT.json ("start": "set values") and the write-back into result->set
// (also when the fit did not converge: the caller decides whether to keep it). Nothing is written to
// disk. @throws InputError as Identify() and the setup.
void RunFitWorkflow(const FitSubject& subject, const std::vector<Trial>& trials, const FitWorkflowOptions& options,
                    FitWorkflowResult* result);

// The fit of a database's set: RunFitWorkflow of the subject {ship, set, ModelOptions()} (FIT.json
// "start": "database values"), its result->set written back into result->database, a copy of
// `database`. `ship_id` "" = the first ship, `set_name` "" = the ship's first set.
void RunFitWorkflow(const Database& database, const std::string& ship_id, const std::string& set_name,
                    const std::vector<Trial>& trials, const FitWorkflowOptions& options, FitWorkflowResult* result);

// The FIT.json document of a finished fit (fit_report.cc): values, correlations and flagged pairs in
// the stored convention, per-trial RMS, divergence and characteristics measured / re-simulated.
Json FitReport(const Model& model, const Ship& ship, const CoefficientSet& set, const std::vector<Trial>& trials,
               const IdentificationOptions& identification, const std::string& command, const std::string& start_note,
               const IdentificationSummary& summary);

}  // namespace shipfit

#endif  // SHIPFIT_WORKFLOWS_FIT_H_
