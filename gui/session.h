// Everything one shipfit-gui window works on: the designer's AppState, the widgets' own state
// (selected tab, text fields, plot views), the background fit and elasticity workers, and the
// plots drawn in the last frame. The panels draw a Session; the scenario runner drives one.
//
//   Session session;
//   session.state.OpenDatabase("coefficients/mariner.xml", false);
//   for each frame: session.BeginFrame(); DrawFrame(&session); ...
#ifndef SHIPFIT_GUI_SESSION_H_
#define SHIPFIT_GUI_SESSION_H_

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "app_state.h"
#include "elasticity.h"
#include "fit_job.h"
#include "plot_canvas.h"
#include "shipfit/core/enum_table.h"

namespace shipfit::gui {

enum class Tab { kTrajectory, kHistories, kCharacteristics, kCoefficients, kSensitivity, kFit };
constexpr EnumEntry<Tab> kTabTable[] = {{Tab::kTrajectory, "trajectory"},       {Tab::kHistories, "histories"},
                                        {Tab::kCharacteristics, "characteristics"}, {Tab::kCoefficients, "coefficients"},
                                        {Tab::kSensitivity, "sensitivity"},     {Tab::kFit, "fit"}};

constexpr int kNumHistoryPlots = 6;

struct UiState {
  Tab tab = Tab::kTrajectory;
  bool select_tab = true;  // make `tab` the selected tab in the next frame (scenario, start-up)
  std::string database_path = "coefficients/mariner.xml";
  std::string save_path;   // "" = the file it was read from
  std::string trial_path = "trials/mariner/turn35.csv";
  std::string spec_text = "turn:35";
  std::string fit_trials;  // comma-separated CSV paths; "" = the overlaid trial
  double slider_range_percent = 50.0;  // coefficient sliders span the file value +- this
  double outline_interval_s = 60.0;    // ship outlines on the track every this many seconds
  bool show_outlines = true;
  std::string sensitivity_metric;      // "" = the manoeuvre's first characteristic
  int tornado_top = 15;
  std::string coefficient_filter;
  PlotView trajectory_view, mini_view, fit_track_view, fit_psi_view;
  std::array<PlotView, kNumHistoryPlots> history_views;
  bool confirm_open = false;  // a modal asks before unsaved edits are dropped
  bool confirm_quit = false;
  bool quit = false;          // the window may close
};

struct Session {
  AppState state;
  UiState ui;
  FitSetup fit_setup;
  FitJob fit;
  std::optional<FitOutcome> fit_outcome;  // the last finished fit, until accepted or discarded
  ElasticityWorker elasticity;
  bool record_plots = false;              // fill `plots` while drawing (scenario mode)
  std::vector<PlotRecord> plots;          // the plots drawn in the current frame

  // Start of a frame: collects a finished fit, clears the plot records.
  void BeginFrame();
  // Asks the worker for the elasticities of the current run unless they are current or on the way.
  void RequestElasticities();
  bool ElasticitiesCurrent() const;
  // The trials a fit uses: ui.fit_trials split at commas, else the overlaid trial.
  std::vector<std::string> FitTrialFiles() const;
  bool StartFit();
  bool AcceptFit();
  void DiscardFit() { fit_outcome.reset(); }
};

}  // namespace shipfit::gui

#endif  // SHIPFIT_GUI_SESSION_H_
