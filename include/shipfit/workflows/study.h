// The study file of `shipfit report` (docs/report.md; RunStudy in study_runner.h runs it): which ship, manoeuvres, trials, fit,
// sensitivity and uncertainty analyses one report gathers.
//
//   <study title="..." ship="../coefficients/mariner.xml" set="">
//     <description>free text</description>
//     <manoeuvre spec="turn:35"/>
//     <trial file="mariner/turn35.csv" manoeuvre="turn:35"/>
//     <fit free="Yv,Yr,Nv,Nr,Yd,Nd" trials="turn35,zigzag20"/>
//     <sensitivity manoeuvre="turn:35" coefficients="Yv,Yr,Nv,Nr,Yd,Nd" metrics="tactical_diameter_m"/>
//     <uncertainty manoeuvre="turn:35" sigma="0.05" samples="300" seed="1"/>
//     <crossval free="auto" folds="loto" horizon="10,30,60" sigma="x=0.05,y=0.05"/>
//     <reference ship="mariner/truth.xml"/>
//   </study>
//
// ReadStudy parses and checks everything that can be checked without a long computation: the XML,
// element and attribute names, that every file exists and reads (database, trials, rudder tables,
// reused JSON), manoeuvre specs, coefficient names, numbers. Relative paths are looked up in the
// study file's folder first, then in the working directory. Every error is an InputError
// "STUDY.xml:LINE: <element>: what is wrong".
#ifndef SHIPFIT_WORKFLOWS_STUDY_H_
#define SHIPFIT_WORKFLOWS_STUDY_H_

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "shipfit/coefficients/database.h"
#include "shipfit/core/json.h"
#include "shipfit/identification/identify.h"
#include "shipfit/analysis/uncertainty.h"
#include "shipfit/manoeuvres/manoeuvre.h"
#include "shipfit/models/model.h"
#include "shipfit/prediction/predict.h"
#include "shipfit/trials/trajectory.h"
#include "shipfit/workflows/fit.h"
#include "shipfit/workflows/validation.h"

namespace shipfit {

struct StudyManoeuvre {
  int line = 0;
  ManoeuvreSpec spec;
  double speed = 0.0;      // approach speed [m/s]; 0 = the ship's U0
  std::string run_file;    // resolved run CSV to reuse instead of simulating ("" = simulate)
};

struct StudyTrial {
  int line = 0;
  std::string file;        // as written in the study
  std::string path;        // resolved
  std::string label;       // default: the file name without extension
  ManoeuvreSpec spec;      // attribute manoeuvre=, else the trial's "# manoeuvre:" comment
  Trajectory data;
  double data_uncertainty_percent = 0.0;  // U_D of the validation comparison, % of |D|
};

struct StudyFit {
  int line = 0;
  std::vector<std::string> free;
  std::vector<std::size_t> trials;  // indices into Study::trials
  ShootingType shooting = ShootingType::kAuto;  // shooting= as ParseShooting reads it
  double segment_length = 60.0;
  std::string shooting_text = "auto";          // as written (the fit's setup text)
  ChannelSigmas sigmas;
  std::string sigma_text;
  double prior_sigma = 0.0;         // > 0: Gaussian prior sigma = REL |start| on every free coefficient
  int max_iterations = 100;
};

struct StudySensitivity {
  int line = 0;
  std::string file;                 // resolved SENS.json to reuse ("" = compute)
  Json reused;
  ManoeuvreSpec spec;
  std::vector<std::string> coefficients;  // empty: every coefficient of the set
  std::vector<std::string> metrics;       // empty: every characteristic
  bool fitted = false;              // model="fitted": around the fitted coefficients
};

struct StudyUncertainty {
  int line = 0;
  std::string file;                 // resolved UQ.json to reuse ("" = compute)
  Json reused;
  ManoeuvreSpec spec;
  bool from_fit = false;            // from="fit": the fit's covariance; else sigma
  double sigma = 0.0;               // relative sigma
  std::vector<std::string> coefficients;
  std::vector<std::string> metrics;       // empty: every characteristic
  std::vector<std::string> plot_metrics;  // histograms; empty: the manoeuvre's main characteristics
  int samples = 300;
  std::uint64_t seed = 1;
  int band_samples = 60;            // re-simulated samples for the time-history bands (0: none)
  bool fitted = false;              // around the fitted coefficients (always with from="fit")
};

// <crossval>: `shipfit crossval` over the study's trials (docs/identification.md "Cross-validation"): the
// fit's settings (free, including auto[:LIST], bounds, shooting, sigmas, initial state) plus the folds and
// the held-out horizons; or file= a CV.json to reuse.
struct StudyCrossval {
  int line = 0;
  std::string file;                 // resolved CV.json to reuse ("" = compute)
  Json reused;
  std::vector<std::size_t> trials;  // indices into Study::trials (default: every trial)
  FitSetupOptions setup;            // free, collinearity, default_bounds, shooting, sigma, prior_sigma
  std::string folds = "loto";
  std::vector<double> horizons = {10.0, 30.0, 60.0};
  InitialStateMode initial_state = InitialStateMode::kEstimated;
  int max_iterations = 100;
};

struct StudyReference {
  int line = 0;
  std::string file, path, id, set, label;
  Database db;
};

struct Study {
  std::string path;         // the study file as given
  std::string folder;       // its folder
  std::string text;         // its content
  std::string title;
  std::string description;
  std::string ship_text;    // as written: FILE[#ID]
  std::string ship_path;    // resolved database file
  std::string ship_id;
  std::string set_name;
  Database db;
  int threads = 1;
  std::vector<StudyManoeuvre> manoeuvres;
  std::vector<StudyTrial> trials;
  std::optional<StudyFit> fit;
  std::vector<StudySensitivity> sensitivities;
  std::vector<StudyUncertainty> uncertainties;
  std::optional<StudyReference> reference;
  std::optional<StudyCrossval> crossval;
  std::vector<std::string> input_files;  // every file read, resolved, in order

  const Ship& ship() const { return db.FindShip(ship_id); }
  const CoefficientSet& set() const { return ship().FindSet(set_name); }
  // "STUDY.xml:LINE: message".
  std::string Where(int line, const std::string& message) const;
};

// @throws InputError (see above).
Study ReadStudy(const std::string& path);

// ---- running a study ----------------------------------------------------------------------------
//
//   const Study study = ReadStudy("trials/mariner-study.xml");
//   StudyOptions options;
//   options.threads = study.threads;
//   options.progress = [](const std::string& line) { std::fprintf(stderr, "%s\n", line.c_str()); };
//   StudyResult result;
//   RunStudy(study, options, &result);   // result.fit, result.manoeuvres[0].db_c, ...
//
// RunStudy checks first what a short run can check (every trial's characteristics, the manoeuvres
// with the database coefficients, the analyses' metric names) and only then runs the long parts:
// the fit (RunFitWorkflow with the <fit> settings), the predictions with the database and the
// fitted coefficients, the sensitivity and the uncertainty analyses. Manoeuvres are simulated as
// `shipfit simulate` does (Dormand-Prince, relative tolerance 1e-8, 1 s samples), a propelled
// (MMG) model at its self-propulsion revolutions. Every error is an InputError "STUDY.xml:LINE:
// <element>: ..." naming the study element.

struct StudyOptions {
  int threads = 1;  // simulation and fit threads, 0 = all cores (the report passes the study's threads=)
  // One line per finished stage ("fit converged in 12 iterations"); may be empty.
  std::function<void(const std::string& line)> progress;
};

struct StudyManoeuvreResult {
  const StudyManoeuvre* m = nullptr;  // into the Study given to RunStudy
  double u0 = 0.0;
  Trajectory db_run;                  // database coefficients (or the reused run= file)
  ManoeuvreCharacteristics db_c;      // its characteristics
  bool has_fit = false;
  Trajectory fit_run;                 // fitted coefficients
  ManoeuvreCharacteristics fit_c;     // empty without a fitted run
  std::string fit_error;              // why the fitted run failed ("" = it did not)
  std::vector<std::size_t> trials;    // trials of the same manoeuvre
};

struct StudyTrialResult {
  double u0 = 0.0;
  std::string u0_source;              // TrialApproachSpeed()
  ManoeuvreCharacteristics measured_c;  // characteristics of the record
  Trajectory db_run;                  // the trial's manoeuvre simulated with the database coefficients
  ManoeuvreCharacteristics db_c;
  bool has_fit = false;
  Trajectory fit_run;
  ManoeuvreCharacteristics fit_c;
  std::string fit_error;
  bool shown = false;                 // a <manoeuvre> of the same spec draws it
  // Prediction from the trial's measured initial state with its recorded inputs (shipfit predict).
  std::optional<TrialPrediction> db_prediction, fit_prediction;
  std::string prediction_error;
  // The ITTC comparison (Validate(), as `shipfit validate`) of the database and the fitted
  // prediction with the record, over ValidationMetrics(). U_V where an uncertainty analysis of the
  // same manoeuvre exists, on the prediction of the coefficients it was made around
  // (`validation_uncertainty` is its index in StudyResult::uncertainties, -1 = none).
  ValidationSummary db_validation, fit_validation;
  int validation_uncertainty = -1;
};

struct StudySensitivityResult {
  const StudySensitivity* a = nullptr;
  Json data;                          // SensitivityStudyJson() or the reused SENS.json
  bool computed = false;
  int simulations = 0, failed = 0;
  double seconds = 0;
  std::vector<std::string> notes;
};

struct StudyUncertaintyResult {
  const StudyUncertainty* a = nullptr;
  Json data;                          // UncertaintyStudyJson() or the reused UQ.json
  bool computed = false;
  UncertaintySummary summary;
  CoefficientDistribution distribution;
  Trajectory nominal_run;             // at the distribution's mean, the model's U0
  ManoeuvreCharacteristics nominal_c;
  std::vector<Trajectory> band_runs;  // the first band_samples draws, re-simulated with every channel
  std::string error;                  // from="fit" without a covariance
};

struct StudyCrossvalResult {
  const StudyCrossval* a = nullptr;
  Json data;                          // CV.json (CrossValidationResult::ToJson()) or the reused file
  bool computed = false;
  double seconds = 0;
};

struct StudyResult {
  std::shared_ptr<const Model> db_model;
  double length = 0, beam = 0, u0 = 0;   // L, B (particular, else 0), the model's design speed
  bool beam_assumed = true;               // the ship has no particular B
  bool has_fit = false;
  IdentificationSummary fit;
  Json fit_report;                        // FIT.json of the fit
  std::vector<Trial> fit_trials;          // the fitted trials, prepared
  std::vector<double> fitted_parameters;  // internal convention
  CoefficientSet fitted_set;              // the study's set with the fitted values (stored convention)
  std::shared_ptr<const Model> fit_model;
  std::vector<StudyManoeuvreResult> manoeuvres;
  std::vector<StudyTrialResult> trials;   // one per Study::trials
  std::vector<StudySensitivityResult> sensitivities;
  std::vector<StudyUncertaintyResult> uncertainties;
  std::optional<StudyCrossvalResult> crossval;

  const Model& model(bool fitted) const { return fitted && fit_model ? *fit_model : *db_model; }
};

// Runs every computation of `study` (see above). `study` must outlive `result` (results point to
// its elements). @throws InputError naming the study file, line and element.
void RunStudy(const Study& study, const StudyOptions& options, StudyResult* result);

}  // namespace shipfit

#endif  // SHIPFIT_WORKFLOWS_STUDY_H_
