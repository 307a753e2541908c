// The study file of `shipfit report` (docs/report.md): which ship, manoeuvres, trials, fit,
// sensitivity and uncertainty analyses one report gathers.
//
//   <study title="..." ship="../coefficients/mariner.xml" set="">
//     <description>free text</description>
//     <manoeuvre spec="turn:35"/>
//     <trial file="mariner/turn35.csv" manoeuvre="turn:35"/>
//     <fit free="Yv,Yr,Nv,Nr,Yd,Nd" trials="turn35,zigzag20"/>
//     <sensitivity manoeuvre="turn:35" coefficients="Yv,Yr,Nv,Nr,Yd,Nd" metrics="tactical_diameter_m"/>
//     <uncertainty manoeuvre="turn:35" sigma="0.05" samples="300" seed="1"/>
//     <reference ship="mariner/truth.xml"/>
//   </study>
//
// ReadStudy parses and checks everything that can be checked without a long computation: the XML,
// element and attribute names, that every file exists and reads (database, trials, rudder tables,
// reused JSON), manoeuvre specs, coefficient names, numbers. Relative paths are looked up in the
// study file's folder first, then in the working directory. Every error is an InputError
// "STUDY.xml:LINE: <element>: what is wrong".
#ifndef SHIPFIT_TOOLS_COMMANDS_STUDY_H_
#define SHIPFIT_TOOLS_COMMANDS_STUDY_H_

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "shipfit/coefficients/database.h"
#include "shipfit/core/json.h"
#include "shipfit/identification/identify.h"
#include "shipfit/manoeuvres/manoeuvre.h"
#include "shipfit/trials/trajectory.h"

namespace shipfit::tools {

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
  ShootingType shooting = ShootingType::kAuto;
  double segment_length = 60.0;
  std::string shooting_text = "auto";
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
  std::vector<std::string> input_files;  // every file read, resolved, in order

  const Ship& ship() const { return db.FindShip(ship_id); }
  const CoefficientSet& set() const { return ship().FindSet(set_name); }
  // "STUDY.xml:LINE: message".
  std::string Where(int line, const std::string& message) const;
};

// @throws InputError (see above).
Study ReadStudy(const std::string& path);

}  // namespace shipfit::tools

#endif  // SHIPFIT_TOOLS_COMMANDS_STUDY_H_
