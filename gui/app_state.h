// The designer's session in shipfit-gui, independent of any window: the open coefficient
// database with its unsaved edits, the model and manoeuvre settings, the current simulation and
// its characteristics, and an overlaid measured trial. Widgets and the scenario runner change the
// session only through these methods, so a scripted run exercises exactly the code a click does.
//
//   AppState state;
//   state.OpenDatabase("coefficients/mariner.xml", false);   // false: refuse to drop unsaved edits
//   state.SetManoeuvreSpec("turn:35");
//   state.SetCoefficient("Nd", -0.002);                       // stored convention, as in the file
//   const SimulationRun& run = state.Current();               // re-simulates when something changed
//   double advance = *run.characteristics.turning->advance;   // typed (characteristics/characteristics.h)
//   state.Save("coefficients/mariner.xml");                   // atomic, keeps mariner.xml.bak
//
// Nothing here throws on bad input: every failure is a message in log() and a false return, and
// the session is left as it was (a database that fails to load does not replace the open one).
//
// Edits. The working copy (database()) is compared with the reference copy (reference()), which is
// the database as last read or written. A coefficient is edited when its value, standard error,
// provenance, source or date differ from the reference. Save() writes the working copy; a
// hand-edited value keeps its provenance, its text becomes the shortest round-tripping form of the
// new value, and its source gets the marker "; edited in shipfit-gui YYYY-MM-DD (file value TEXT)"
// (replacing an earlier marker). Fitted values accepted from a fit are written as `shipfit fit`
// writes them (provenance fitted, date, source naming the trials).
//
// Common mistakes: giving SetCoefficient() a value in shipfit's internal rudder convention (it takes
// the stored one; parameters() converts); holding a reference to Current() across a change (it is
// rebuilt on the next call).
#ifndef SHIPFIT_GUI_APP_STATE_H_
#define SHIPFIT_GUI_APP_STATE_H_

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "shipfit/characteristics/characteristics.h"
#include "shipfit/coefficients/database.h"
#include "shipfit/core/enum_table.h"
#include "shipfit/core/json.h"
#include "shipfit/manoeuvres/manoeuvre.h"
#include "shipfit/manoeuvres/simulate.h"
#include "shipfit/models/model.h"
#include "shipfit/prediction/trial_manoeuvre.h"
#include "shipfit/trials/trajectory.h"
#include "shipfit/workflows/fit.h"
#include "shipfit/workflows/write_back.h"

namespace shipfit::gui {

// Which terms of the selected set the model uses.
enum class EquationSet {
  kSet,          // every coefficient of the set (a non-linear set: the non-linear model)
  kLinearTerms,  // only acceleration derivatives and degree-1 terms (Term::IsLinear): the linear model
};
constexpr EnumEntry<EquationSet> kEquationSetTable[] = {{EquationSet::kSet, "nonlinear"},
                                                        {EquationSet::kLinearTerms, "linear"}};

// The manoeuvre as the widgets edit it (a row-driven form: ManoeuvreTypes() gives each type's controls);
// Spec() is the text ManoeuvreSpec::Parse reads.
using ManoeuvreInput = ManoeuvreForm;

// Everything besides the coefficients that decides a simulation.
struct SimulationSettings {
  EquationSet equations = EquationSet::kSet;
  bool drift_correction = false;   // rudder terms at delta - beta_R (ModelOptions::drift_correction)
  IntegratorOptions integrator;    // Dormand-Prince, tolerance 1e-6 by default
  double approach_speed = 0.0;     // [m/s]; 0 = the ship's U0
  double duration = 0.0;           // [s]; 0 = until the manoeuvre is complete
  double sample = 1.0;             // [s] output interval
  double rpm = 0.0;                // propeller revolutions [1/s]; 0 = self-propelled (propelled models)
  double wind_speed = 0.0;         // true wind [m/s]; 0 = calm
  double wind_from_deg = 0.0;      // direction the wind comes from, clockwise from north [deg]
};

enum class MessageLevel { kInfo, kWarning, kError };

struct Message {
  MessageLevel level = MessageLevel::kInfo;
  std::string text;
};

// What the window shows under "Messages" (newest last). A sink, when set, sees every message as
// it is added (scenario mode prints errors on stderr).
class MessageLog {
 public:
  void Info(const std::string& text) { Add(MessageLevel::kInfo, text); }
  void Warning(const std::string& text) { Add(MessageLevel::kWarning, text); }
  void Error(const std::string& text) { Add(MessageLevel::kError, text); }
  void Add(MessageLevel level, const std::string& text);
  void Clear() { messages_.clear(); }
  const std::vector<Message>& messages() const { return messages_; }
  int NumErrors() const { return errors_; }  // since the start, not reset by Clear()
  void SetSink(std::function<void(const Message&)> sink) { sink_ = std::move(sink); }

 private:
  static constexpr std::size_t kMaxMessages = 200;
  std::vector<Message> messages_;
  int errors_ = 0;
  std::function<void(const Message&)> sink_;
};

// One simulation of the current manoeuvre and its characteristics.
struct SimulationRun {
  bool valid = false;          // a model was built and Simulate() ran (the trajectory may be partial)
  std::string error;           // why there is no run, or why it is incomplete (diverged, ...)
  ManoeuvreSpec spec;
  Trajectory trajectory;       // with the extra columns delta_c_deg, delta_eff_deg, beta_deg, ...
  SimulationStatus status;
  double length = 0.0;         // L [m]
  double approach_speed = 0.0; // U0 used [m/s]
  double beam = 0.0;           // B [m] for the ship outline: particular B, else L / 7
  bool beam_assumed = false;
  ManoeuvreCharacteristics characteristics;  // ComputeCharacteristics(); empty when not computable
  std::string characteristics_text;
  std::string characteristics_error;
  double seconds = 0.0;        // wall-clock time of Simulate() + ComputeCharacteristics()
  std::uint64_t generation = 0;
};

// An overlaid measured trial and, when its "# manoeuvre:" comment names one, its characteristics.
struct TrialOverlay {
  std::string path;
  Trajectory data;
  std::string manoeuvre;       // from the file's comment, "" when absent
  ManoeuvreCharacteristics characteristics;  // empty when the manoeuvre is unknown or not computable
  std::string characteristics_error;
};

// Fitted values to write into a set (from a finished fit), in the stored convention: the library's
// FittedCoefficient (workflows/write_back.h).
using FittedValue = FittedCoefficient;

class AppState {
 public:
  AppState();

  // ---- database ----------------------------------------------------------------------------
  // Reads `path` and selects its first ship and set. With unsaved edits and !discard_edits it
  // refuses (message, false). A file that does not load leaves the open database untouched.
  bool OpenDatabase(const std::string& path, bool discard_edits);
  bool HasDatabase() const { return database_ != nullptr; }
  const Database& database() const { return *database_; }    // @pre HasDatabase()
  const Database& reference() const { return *reference_; }  // as last read or written
  // The selected ship and set; null before a database is open.
  const Ship* ship() const;
  const CoefficientSet* set() const;
  bool SelectShip(const std::string& id);   // "" = the first ship; selects its first set
  bool SelectSet(const std::string& name);  // of the selected ship

  // ---- edits of the selected set (values in the set's stored convention) ---------------------
  bool SetCoefficient(const std::string& name, double value);
  // value = factor x the reference (file) value.
  bool ScaleCoefficient(const std::string& name, double factor);
  bool RevertCoefficient(const std::string& name);
  void RevertAll();          // every edit of every set
  void DiscardEdits() { RevertAll(); }
  const Coefficient* ReferenceCoefficient(const std::string& name) const;  // selected set, reference copy
  bool IsEdited(const std::string& name) const;  // selected set
  int NumEdits() const;                          // whole database
  std::vector<std::string> EditedNames() const;  // selected set, set order
  // Writes the whole working copy atomically to `path` (WriteDatabase with keep_backup), then
  // makes it the reference. "" = the file it was read from.
  bool Save(const std::string& path);
  // Writes fitted values into ship/set (which must still exist in the open database, generation
  // `database_generation`) as `shipfit fit` does. `trials` names the files for the source.
  bool ApplyFittedValues(std::uint64_t database_generation, const std::string& ship_id, const std::string& set_name,
                         const std::vector<FittedValue>& values, const std::vector<std::string>& trials);
  std::uint64_t database_generation() const { return database_generation_; }

  // ---- model and manoeuvre ------------------------------------------------------------------
  const SimulationSettings& settings() const { return settings_; }
  void SetEquations(EquationSet equations);
  void SetDriftCorrection(bool on);
  void SetIntegrator(IntegratorType type);
  bool SetTolerance(double tolerance);
  bool SetStep(double step);
  bool SetApproachSpeed(double speed);  // [m/s], 0 = U0
  bool SetRevolutions(double rpm);      // [1/s], 0 = self-propelled (propelled models)
  bool SetWind(double speed, double from_deg);  // true wind [m/s] and where it comes from [deg]
  bool SetDuration(double duration);    // [s], 0 = until complete
  const ManoeuvreInput& manoeuvre() const { return manoeuvre_; }
  bool SetManoeuvre(const ManoeuvreInput& input);  // parses input.Spec()
  bool SetManoeuvreSpec(const std::string& text);  // "turn:35", ...
  const ManoeuvreSpec& spec() const { return spec_; }

  // The model of the selected set (null when it cannot be built: model_error() says why) and its
  // parameters with the working values, in shipfit's internal convention.
  const Model* model();
  std::shared_ptr<const Model> shared_model() { model(); return model_; }
  // What the model is built from, by value: the ship, the working set with its edited values (or its
  // linear-terms variant) and the model options; the subject of the fit (RunFitWorkflow). Null
  // when there is no model.
  const FitSubject* model_subject();
  const std::string& model_error();
  std::vector<double> Parameters();
  SimulationConfig Config() const;
  // The current run; re-simulated here when anything changed since the last call.
  const SimulationRun& Current();
  // Increases with every change that can alter the run (coefficients, settings, manoeuvre).
  std::uint64_t generation() const { return generation_; }

  // ---- measured trial overlay ---------------------------------------------------------------
  bool LoadTrial(const std::string& path);
  void ClearTrial() { trial_.reset(); }
  const TrialOverlay* trial() const { return trial_.get(); }

  MessageLog& log() { return log_; }

  // Simulates `spec` for `model` with `parameters` (internal convention) and computes its
  // characteristics: the one code path of the current run, the fit comparison and the tests.
  static SimulationRun SimulateRun(const Model& model, const std::vector<double>& parameters,
                                   const ManoeuvreSpec& spec, const SimulationConfig& config, const Ship& ship);

 private:
  Ship* MutableShip();
  CoefficientSet* MutableSet();
  const CoefficientSet* ReferenceSet() const;
  void Changed() { ++generation_; }
  void StructureChanged();  // the model must be rebuilt
  void BuildModel();
  void UpdateTrialCharacteristics();

  std::unique_ptr<Database> database_;
  std::unique_ptr<Database> reference_;
  std::uint64_t database_generation_ = 0;
  std::string ship_id_;
  std::string set_name_;
  std::set<std::string> hand_edited_;  // "ship\nset\nname" of values typed or dragged since the last save

  SimulationSettings settings_;
  ManoeuvreInput manoeuvre_;
  ManoeuvreSpec spec_;

  bool model_dirty_ = true;
  std::shared_ptr<const Model> model_;
  std::unique_ptr<FitSubject> model_subject_;  // what model_ was built from
  std::string model_error_;
  std::vector<std::string> model_names_;  // the model's coefficient names (the set, or its linear terms)

  std::uint64_t generation_ = 1;
  SimulationRun run_;
  std::string last_run_problem_;

  std::unique_ptr<TrialOverlay> trial_;
  MessageLog log_;
};

// Formats a value the way the coefficient table shows it (%.6g).
std::string FormatValue(double value);
// Today's date, ISO (UTC).
std::string TodayIso();

}  // namespace shipfit::gui

#endif  // SHIPFIT_GUI_APP_STATE_H_
