// A fit of the selected coefficient set to measured trials, run by the library's fit workflow
// (RunFitWorkflow of the session's FitSubject: the working set with its unsaved values, as the model
// is built; without the physical ranges as bounds) on a background thread so the window stays live:
// progress (iteration, cost) through the
// IdentificationOptions::progress callback into atomics, Cancel() through
// IdentificationOptions::cancel, and a FitOutcome with the fitted values, the summary and a
// before/after comparison when the thread ends. Nothing is written to the database here: the
// designer accepts the outcome (AppState::ApplyFittedValues) or discards it.
//
//   FitJob job;
//   FitSetup setup;
//   setup.trial_files = {"trials/mariner/turn35.csv"};
//   setup.free = {"Nd", "Nr"};
//   if (job.Start(&state, setup)) { ... each frame: job.iteration(), job.cost() ... }
//   FitOutcome outcome;
//   if (job.TakeOutcome(&outcome) && outcome.ok) state.ApplyFittedValues(outcome.database_generation, ...);
//
// Common mistakes: destroying the job while it runs (the destructor cancels and joins, which can
// take one solver iteration); reading outcome.values in the internal convention (they are stored).
#ifndef SHIPFIT_GUI_FIT_JOB_H_
#define SHIPFIT_GUI_FIT_JOB_H_

#include <atomic>
#include <cstdint>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "app_state.h"
#include "shipfit/identification/identify.h"
#include "shipfit/workflows/fit.h"

namespace shipfit::gui {

// What the Fit tab edits.
struct FitSetup {
  std::vector<std::string> trial_files;  // run/trial CSVs (docs/file_formats.md)
  std::set<std::string> free;            // coefficient names of the selected set
  ShootingType shooting = ShootingType::kAuto;
  double segment_length = 60.0;          // [s], multiple shooting
  int max_iterations = 100;

  // The free set of `shipfit fit --free linear|nonlinear` (SelectFreeCoefficients): hydrodynamic
  // (not acceleration, not wind) coefficients of degree 1, or of degree >= 2; empty when none.
  static std::set<std::string> Preset(const CoefficientSet& set, bool linear);
};

struct FitOutcome {
  bool ok = false;         // the fit ran to its end (converged or not)
  bool cancelled = false;  // Cancel() was called
  std::string error;       // why it did not run (InputError text), when !ok
  IdentificationSummary summary;
  std::vector<FittedValue> values;  // the free coefficients, stored convention
  std::vector<double> start;        // model parameters, internal convention
  std::vector<double> fitted;
  std::string ship_id, set_name;
  std::uint64_t database_generation = 0;
  std::vector<std::string> trial_files;
  std::vector<Trajectory> measured;  // the trials as read
  // Closed-loop simulations of the first trial's manoeuvre ("# manoeuvre:" line, else the current
  // one) with the start and with the fitted coefficients.
  std::string comparison_manoeuvre;
  SimulationRun before, after;
  std::vector<double> cost_history;  // one per solver iteration, every stage
  Json report;                       // the fit's FIT.json (workflows/fit.h), when ok
};

class FitJob {
 public:
  FitJob() = default;
  FitJob(const FitJob&) = delete;
  FitJob& operator=(const FitJob&) = delete;
  ~FitJob();

  // Reads the trials and starts the fit of the selected set with the working values as the start.
  // False, with the reason in state->log(), when nothing can be fitted (no set, no free
  // coefficient, a trial that does not read, a fit already running).
  bool Start(AppState* state, const FitSetup& setup);
  bool running() const { return running_.load(); }
  void Cancel() { cancel_.store(true); }
  int iteration() const { return iteration_.load(); }
  int stage() const { return stage_.load(); }  // 1, 2, ...: a new stage restarts the iteration count
  double cost() const { return cost_.load(); }
  double seconds() const;
  std::vector<double> CostHistory() const;
  // After the thread ended: moves its outcome into *outcome (once) and returns true.
  bool TakeOutcome(FitOutcome* outcome);
  // Blocks until the thread ended (scenario mode, tests).
  void Join();

 private:
  struct Request {
    FitSubject subject;
    std::vector<Trial> trials;
    FitWorkflowOptions options;
    SimulationConfig simulation;
    ManoeuvreSpec current_spec;
  };
  void Run(Request request, FitOutcome outcome);

  std::thread thread_;
  std::atomic<bool> running_{false};
  std::atomic<bool> cancel_{false};
  std::atomic<int> iteration_{-1};
  std::atomic<int> stage_{0};
  std::atomic<double> cost_{0.0};
  std::atomic<double> start_time_{0.0};
  std::atomic<double> end_time_{-1.0};
  mutable std::mutex mutex_;
  std::vector<double> history_;      // guarded by mutex_
  std::optional<FitOutcome> outcome_;  // guarded by mutex_
};

}  // namespace shipfit::gui

#endif  // SHIPFIT_GUI_FIT_JOB_H_
