#include "scenario.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <thread>

#include "shipfit/core/error.h"
#include "shipfit/core/file.h"
#include "shipfit/core/text.h"
#include "shipfit/identification/identify.h"

namespace shipfit::gui {

namespace {

using Clock = std::chrono::steady_clock;

// The argument of fit-shooting: what `shipfit fit --shooting` reads (ParseShooting: auto, single,
// multiple:SEGMENT_S with 1 <= SEGMENT_S <= 1e4), and two forms scenarios have always accepted and
// keep: "multiple" alone (the segment length stays as it is: *segment is left empty) and
// "multiple:S" with any S > 0. False when the text is none of these.
bool ParseScenarioShooting(const std::string& text, ShootingType* type, std::optional<double>* segment) {
  segment->reset();
  IdentificationOptions options;
  try {
    ParseShooting(text, "fit-shooting", &options);
    *type = options.shooting;
    if (options.shooting == ShootingType::kMultiple) *segment = options.segment_length;
    return true;
  } catch (const InputError&) {
  }
  double seconds = 0.0;
  if (text == "multiple") {
    *type = ShootingType::kMultiple;
    return true;
  }
  if (text.rfind("multiple:", 0) == 0 && ParseDouble(text.substr(9), &seconds) && seconds > 0) {
    *type = ShootingType::kMultiple;
    *segment = seconds;
    return true;
  }
  return false;
}

constexpr int kSettleFrames = 2;               // frames before a capture, for ImGui's layout to settle
constexpr double kDefaultWaitSeconds = 600.0;  // wait / fit-wait without a timeout
constexpr double kScreenshotWaitSeconds = 120.0;
constexpr auto kWaitSleep = std::chrono::milliseconds(20);  // per frame while waiting for a thread

enum class Arg { kText, kNumber, kCount, kOnOff, kPath };

struct CommandSpec {
  const char* name;
  int min_args;
  int max_args;  // -1: any (the rest of the line)
  const char* synopsis;
  std::vector<Arg> kinds;  // per word; missing = kText
};

const std::vector<CommandSpec>& Commands() {
  static const std::vector<CommandSpec> kCommands = {
      {"open", 1, -1, "open FILE                      open a coefficient database (refused with unsaved edits)", {}},
      {"discard-edits", 0, 0, "discard-edits                  drop every unsaved edit", {}},
      {"ship", 1, -1, "ship ID                        select a ship of the database", {}},
      {"set", 1, -1, "set NAME                       select a coefficient set of the ship", {}},
      {"equations", 1, 1, "equations nonlinear|linear     every term of the set, or its linear terms only", {}},
      {"drift-correction", 1, 1, "drift-correction on|off        rudder terms at delta - beta_R", {Arg::kOnOff}},
      {"integrator", 1, 1, "integrator dopri|cashkarp|rk4", {}},
      {"tolerance", 1, 1, "tolerance TOL                  relative tolerance of the adaptive integrators", {Arg::kNumber}},
      {"step", 1, 1, "step SECONDS                   fixed RK4 step", {Arg::kNumber}},
      {"manoeuvre", 1, -1, "manoeuvre SPEC                 turn:35, zigzag:10/10, pullout:-35, spiral:25/600, rudder:F.csv", {}},
      {"speed", 1, 1, "speed MPS                      approach speed (0 = the ship's U0)", {Arg::kNumber}},
      {"duration", 1, 1, "duration SECONDS               0 = until the manoeuvre is complete", {Arg::kNumber}},
      {"revolutions", 1, 1, "revolutions RPS               0 = self-propelled (MMG sets)", {Arg::kNumber}},
      {"wind", 2, 2, "wind MPS FROM_DEG             constant true wind", {Arg::kNumber, Arg::kNumber}},
      {"set-coefficient", 2, 2, "set-coefficient NAME VALUE     value as stored in the file", {Arg::kText, Arg::kNumber}},
      {"scale-coefficient", 2, 2, "scale-coefficient NAME FACTOR  value = FACTOR x file value", {Arg::kText, Arg::kNumber}},
      {"revert", 1, 1, "revert NAME                    back to the file value", {}},
      {"revert-all", 0, 0, "revert-all                     every edit of every set", {}},
      {"drag-coefficient", 4, 4,
       "drag-coefficient NAME F0 F1 N  slider drag from F0 to F1 x file value over N frames; prints frame times",
       {Arg::kText, Arg::kNumber, Arg::kNumber, Arg::kCount}},
      {"save", 0, -1, "save [FILE]                    write the database (atomic, FILE.bak kept)", {}},
      {"trial", 1, -1, "trial FILE|none                overlay a measured trial CSV", {}},
      {"fit-trials", 1, -1, "fit-trials FILE[,FILE...]      the trials of the next fit", {}},
      {"fit-free", 1, 1, "fit-free NAME,NAME|linear|nonlinear|none", {}},
      {"fit-shooting", 1, 1, "fit-shooting auto|single|multiple[:SEGMENT_S]", {}},
      {"fit-iterations", 1, 1, "fit-iterations N", {Arg::kCount}},
      {"fit-start", 0, 0, "fit-start                      start the fit in the background", {}},
      {"fit-wait", 0, 1, "fit-wait [TIMEOUT_S]           let frames pass until the fit ends", {Arg::kNumber}},
      {"fit-cancel", 0, 0, "fit-cancel                     the Cancel button", {}},
      {"fit-accept", 0, 0, "fit-accept                     write the fitted values into the edited set", {}},
      {"fit-discard", 0, 0, "fit-discard                    drop the fit result", {}},
      {"sensitivity-metric", 1, 1, "sensitivity-metric KEY         e.g. advance_m, overshoots_deg_1", {}},
      {"tab", 1, 1, "tab trajectory|histories|characteristics|coefficients|sensitivity|fit", {}},
      {"outlines", 1, 2, "outlines on|off [INTERVAL_S]   ship outlines on the track", {Arg::kOnOff, Arg::kNumber}},
      {"zoom", 1, 1, "zoom FACTOR                    zoom the trajectory plot about its centre", {Arg::kNumber}},
      {"view-reset", 0, 0, "view-reset                     every plot follows its data again", {}},
      {"frames", 1, 1, "frames N                       let N frames pass", {Arg::kCount}},
      {"wait", 0, 1, "wait [TIMEOUT_S]               let frames pass until the fit and sensitivity threads idle", {Arg::kNumber}},
      {"screenshot", 1, -1, "screenshot FILE.png            save the frame (and FILE.png.json)", {}},
      {"echo", 0, -1, "echo TEXT                      print TEXT on stdout", {}},
  };
  return kCommands;
}

const CommandSpec* FindCommand(const std::string& name) {
  for (const CommandSpec& c : Commands()) {
    if (name == c.name) return &c;
  }
  return nullptr;
}

double Number(const std::string& text) {
  double v = 0.0;
  ParseDouble(text, &v);
  return v;
}

std::vector<std::string> Words(const std::string& text) {
  std::vector<std::string> words;
  std::istringstream in(text);
  std::string w;
  while (in >> w) words.push_back(w);
  return words;
}

Json ColourJson(ImU32 c) {
  return Json(std::vector<double>{static_cast<double>((c >> IM_COL32_R_SHIFT) & 0xFF),
                                  static_cast<double>((c >> IM_COL32_G_SHIFT) & 0xFF),
                                  static_cast<double>((c >> IM_COL32_B_SHIFT) & 0xFF),
                                  static_cast<double>((c >> IM_COL32_A_SHIFT) & 0xFF)});
}

double Percentile(std::vector<double> values, double p) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const std::size_t k = std::min(values.size() - 1, static_cast<std::size_t>(std::ceil(p * values.size())) - 1);
  return values[k];
}

}  // namespace

// ---- Scenario -----------------------------------------------------------------------------------

Scenario Scenario::Parse(const std::string& text, const std::string& path) {
  Scenario s;
  s.path = path;
  std::istringstream in(text);
  std::string raw;
  int line = 0;
  while (std::getline(in, raw)) {
    ++line;
    const auto hash = raw.find('#');
    const std::string content = Trim(hash == std::string::npos ? raw : raw.substr(0, hash));
    if (content.empty()) continue;
    ScenarioStep step;
    step.line = line;
    const auto space = content.find_first_of(" \t");
    step.command = content.substr(0, space);
    step.rest = space == std::string::npos ? "" : Trim(content.substr(space));
    step.args = Words(step.rest);
    const CommandSpec* spec = FindCommand(step.command);
    auto bad = [&](const std::string& why) {
      throw InputError(Where(path, line, step.command + ": " + why + " (usage: " + (spec ? Trim(spec->synopsis) : "") +
                                             ")"));
    };
    if (spec == nullptr) {
      throw InputError(Where(path, line, "unknown command '" + step.command + "' (see shipfit-gui --help-scenario)"));
    }
    const int n = static_cast<int>(step.args.size());
    if (n < spec->min_args) bad("missing argument");
    if (spec->max_args >= 0 && n > spec->max_args) bad("too many arguments");
    for (int k = 0; k < n && k < static_cast<int>(spec->kinds.size()); ++k) {
      const std::string& a = step.args[static_cast<std::size_t>(k)];
      double v = 0.0;
      switch (spec->kinds[static_cast<std::size_t>(k)]) {
        case Arg::kNumber:
          if (!ParseDouble(a, &v)) bad("'" + a + "' is not a number");
          break;
        case Arg::kCount:
          if (!ParseDouble(a, &v) || v < 1 || v != std::floor(v) || v > 1e6) bad("'" + a + "' is not a count >= 1");
          break;
        case Arg::kOnOff:
          if (a != "on" && a != "off") bad("'" + a + "' is not on or off");
          break;
        case Arg::kText:
        case Arg::kPath:
          break;
      }
    }
    const std::string& a0 = n > 0 ? step.args[0] : step.rest;
    if (step.command == "equations") {
      EquationSet e;
      if (!EnumFromString(kEquationSetTable, a0, &e)) bad("'" + a0 + "' is not nonlinear or linear");
    } else if (step.command == "integrator") {
      IntegratorType t;
      if (!EnumFromString(kIntegratorTypeTable, a0, &t)) bad("'" + a0 + "' is not dopri, cashkarp or rk4");
    } else if (step.command == "tab") {
      Tab t;
      if (!EnumFromString(kTabTable, a0, &t)) bad("unknown tab '" + a0 + "'");
    } else if (step.command == "fit-shooting") {
      ShootingType type = ShootingType::kAuto;
      std::optional<double> segment;
      if (!ParseScenarioShooting(a0, &type, &segment)) bad("'" + a0 + "' is not auto, single or multiple[:SEGMENT_S]");
    } else if (step.command == "zoom" && !(Number(a0) > 0)) {
      bad("the zoom factor must be positive");
    } else if (step.command == "drag-coefficient" && Number(step.args[3]) < 2) {
      bad("a drag needs at least 2 frames");
    }
    s.steps.push_back(step);
  }
  return s;
}

Scenario Scenario::Read(const std::string& path) { return Parse(ReadFile(path), path); }

std::string Scenario::Synopsis() {
  std::string out;
  for (const CommandSpec& c : Commands()) out += std::string("  ") + c.synopsis + "\n";
  return out;
}

// ---- DragReport ---------------------------------------------------------------------------------

std::string DragReport::Describe() const {
  char buf[384];
  std::snprintf(buf, sizeof(buf),
                "drag-coefficient %s: %d frames, frame time mean %.2f ms, p95 %.2f ms, max %.2f ms "
                "(widgets+simulation %.2f, draw calls %.2f, present %.2f); simulation mean %.3f ms, max %.3f ms",
                coefficient.c_str(), frames, mean_ms, p95_ms, max_ms, build_mean_ms, render_mean_ms, present_mean_ms,
                simulation_mean_ms, simulation_max_ms);
  return buf;
}

Json ToJson(const DragReport& d) {
  return Json::Object()
      .Set("coefficient", d.coefficient)
      .Set("frames", d.frames)
      .Set("frame_mean_ms", d.mean_ms)
      .Set("frame_p95_ms", d.p95_ms)
      .Set("frame_max_ms", d.max_ms)
      .Set("simulation_mean_ms", d.simulation_mean_ms)
      .Set("simulation_max_ms", d.simulation_max_ms)
      .Set("build_mean_ms", d.build_mean_ms)
      .Set("render_mean_ms", d.render_mean_ms)
      .Set("present_mean_ms", d.present_mean_ms);
}

// ---- ScenarioRunner -----------------------------------------------------------------------------

ScenarioRunner::ScenarioRunner(Scenario scenario, Session* session, std::string final_screenshot)
    : scenario_(std::move(scenario)), session_(session), final_screenshot_(std::move(final_screenshot)) {
  session_->record_plots = true;
}

void ScenarioRunner::Fail(const ScenarioStep& step, const std::string& message) {
  ++failures_;
  session_->state.log().Error(Where(scenario_.path, step.line, message));
}

void ScenarioRunner::Check(const ScenarioStep& step, bool ok) {
  if (ok) return;
  ++failures_;
  const std::string what = "step '" + Trim(step.command + " " + step.rest) + "' failed (see the message above)";
  std::fprintf(stderr, "shipfit-gui: %s\n", Where(scenario_.path, step.line, what).c_str());
}

bool ScenarioRunner::BackgroundIdle() {
  if (session_->fit.running() || session_->elasticity.busy()) return false;
  return session_->ui.tab != Tab::kSensitivity || session_->ElasticitiesCurrent();
}

bool ScenarioRunner::Execute(const ScenarioStep& step) {
  AppState& state = session_->state;
  UiState& ui = session_->ui;
  const std::string& c = step.command;
  const std::vector<std::string>& a = step.args;
  if (c == "open") {
    ui.database_path = step.rest;
    Check(step, state.OpenDatabase(step.rest, false));
  } else if (c == "discard-edits") {
    state.DiscardEdits();
  } else if (c == "ship") {
    Check(step, state.SelectShip(step.rest));
  } else if (c == "set") {
    Check(step, state.SelectSet(step.rest));
  } else if (c == "equations") {
    EquationSet e = EquationSet::kSet;
    EnumFromString(kEquationSetTable, a[0], &e);
    state.SetEquations(e);
  } else if (c == "drift-correction") {
    state.SetDriftCorrection(a[0] == "on");
  } else if (c == "integrator") {
    IntegratorType t = IntegratorType::kDormandPrince;
    EnumFromString(kIntegratorTypeTable, a[0], &t);
    state.SetIntegrator(t);
  } else if (c == "tolerance") {
    Check(step, state.SetTolerance(Number(a[0])));
  } else if (c == "step") {
    Check(step, state.SetStep(Number(a[0])));
  } else if (c == "manoeuvre") {
    const bool ok = state.SetManoeuvreSpec(step.rest);
    if (ok) ui.spec_text = state.spec().text;
    Check(step, ok);
  } else if (c == "speed") {
    Check(step, state.SetApproachSpeed(Number(a[0])));
  } else if (c == "revolutions") {
    Check(step, state.SetRevolutions(Number(a[0])));
  } else if (c == "wind") {
    Check(step, state.SetWind(Number(a[0]), Number(a[1])));
  } else if (c == "duration") {
    Check(step, state.SetDuration(Number(a[0])));
  } else if (c == "set-coefficient") {
    Check(step, state.SetCoefficient(a[0], Number(a[1])));
  } else if (c == "scale-coefficient") {
    Check(step, state.ScaleCoefficient(a[0], Number(a[1])));
  } else if (c == "revert") {
    Check(step, state.RevertCoefficient(a[0]));
  } else if (c == "revert-all") {
    state.RevertAll();
  } else if (c == "drag-coefficient") {
    if (state.ReferenceCoefficient(a[0]) == nullptr) {
      Fail(step, "drag-coefficient: coefficient '" + a[0] + "' is not in the selected set");
      return true;
    }
    drag_name_ = a[0];
    drag_from_ = Number(a[1]);
    drag_to_ = Number(a[2]);
    drag_frames_ = static_cast<int>(Number(a[3]));
    drag_index_ = 0;
    drag_frame_ms_.clear();
    drag_sim_ms_.clear();
    drag_timings_.clear();
    waiting_ = Waiting::kDrag;
    return false;
  } else if (c == "save") {
    Check(step, state.Save(step.rest));
  } else if (c == "trial") {
    if (step.rest == "none") {
      state.ClearTrial();
    } else {
      ui.trial_path = step.rest;
      Check(step, state.LoadTrial(step.rest));
    }
  } else if (c.rfind("fit-", 0) == 0) {
    return ExecuteFit(step);
  } else if (c == "sensitivity-metric") {
    ui.sensitivity_metric = a[0];
  } else if (c == "tab") {
    EnumFromString(kTabTable, a[0], &ui.tab);
    ui.select_tab = true;
  } else if (c == "outlines") {
    ui.show_outlines = a[0] == "on";
    if (a.size() > 1) ui.outline_interval_s = std::max(1.0, Number(a[1]));
  } else if (c == "zoom" || c == "view-reset") {
    ExecuteView(step);
  } else if (c == "frames") {
    frames_left_ = static_cast<int>(Number(a[0]));
    waiting_ = Waiting::kFrames;
    return false;
  } else if (c == "wait") {
    if (ui.tab == Tab::kSensitivity) session_->RequestElasticities();
    waiting_ = Waiting::kIdle;
    const double timeout = a.empty() ? kDefaultWaitSeconds : Number(a[0]);
    wait_deadline_ = Clock::now() + std::chrono::milliseconds(static_cast<long>(timeout * 1e3));
    return false;
  } else if (c == "screenshot") {
    pending_capture_ = step.rest;
    frames_left_ = kSettleFrames;
    waiting_ = Waiting::kScreenshot;
    wait_deadline_ = Clock::now() + std::chrono::milliseconds(static_cast<long>(kScreenshotWaitSeconds * 1e3));
    return false;
  } else if (c == "echo") {
    std::printf("%s\n", step.rest.c_str());
    std::fflush(stdout);
  }
  return true;
}

bool ScenarioRunner::ExecuteFit(const ScenarioStep& step) {
  AppState& state = session_->state;
  UiState& ui = session_->ui;
  const std::string& c = step.command;
  const std::vector<std::string>& a = step.args;
  if (c == "fit-trials") {
    ui.fit_trials = step.rest;
  } else if (c == "fit-free") {
    const CoefficientSet* set = state.set();
    if (set == nullptr) {
      Fail(step, "fit-free: no coefficient set is selected");
    } else if (a[0] == "linear" || a[0] == "nonlinear") {
      session_->fit_setup.free = FitSetup::Preset(*set, a[0] == "linear");
    } else if (a[0] == "none") {
      session_->fit_setup.free.clear();
    } else {
      std::set<std::string> free;
      for (const std::string& name : Split(a[0], ',')) {
        const std::string n = Trim(name);
        if (n.empty()) continue;
        if (set->Find(n) == nullptr) {
          Fail(step, "fit-free: coefficient '" + n + "' is not in set '" + set->name + "'");
          return true;
        }
        free.insert(n);
      }
      session_->fit_setup.free = free;
    }
  } else if (c == "fit-shooting") {
    FitSetup& f = session_->fit_setup;
    std::optional<double> segment;
    ParseScenarioShooting(a[0], &f.shooting, &segment);  // checked when the scenario was read
    if (segment) f.segment_length = *segment;
  } else if (c == "fit-iterations") {
    session_->fit_setup.max_iterations = static_cast<int>(Number(a[0]));
  } else if (c == "fit-start") {
    Check(step, session_->StartFit());
  } else if (c == "fit-wait") {
    waiting_ = Waiting::kFit;
    const double timeout = a.empty() ? kDefaultWaitSeconds : Number(a[0]);
    wait_deadline_ = Clock::now() + std::chrono::milliseconds(static_cast<long>(timeout * 1e3));
    return false;
  } else if (c == "fit-cancel") {
    session_->fit.Cancel();
  } else if (c == "fit-accept") {
    // A fit that just ended is collected at the start of the next frame; collect it now.
    session_->BeginFrame();
    Check(step, session_->AcceptFit());
  } else if (c == "fit-discard") {
    session_->DiscardFit();
  }
  return true;
}

void ScenarioRunner::ExecuteView(const ScenarioStep& step) {
  UiState& ui = session_->ui;
  const std::string& c = step.command;
  const std::vector<std::string>& a = step.args;
  if (c == "zoom") {
    PlotView& v = ui.trajectory_view;
    const double f = Number(a[0]);
    const double cx = 0.5 * (v.x_min + v.x_max), cy = 0.5 * (v.y_min + v.y_max);
    const double hx = 0.5 * (v.x_max - v.x_min) / f, hy = 0.5 * (v.y_max - v.y_min) / f;
    v.x_min = cx - hx;
    v.x_max = cx + hx;
    v.y_min = cy - hy;
    v.y_max = cy + hy;
    v.auto_x = v.auto_y = false;
  } else if (c == "view-reset") {
    ui.trajectory_view.Reset();
    ui.mini_view.Reset();
    ui.fit_track_view.Reset();
    ui.fit_psi_view.Reset();
    for (PlotView& v : ui.history_views) v.Reset();
  }
}

bool ScenarioRunner::BeforeFrame() {
  capture_path_.clear();
  for (;;) {
    switch (waiting_) {
      case Waiting::kNone:
        break;
      case Waiting::kFrames:
        if (frames_left_ > 0) {
          --frames_left_;
          return true;
        }
        waiting_ = Waiting::kNone;
        break;
      case Waiting::kScreenshot:
        if (frames_left_ > 0) {
          --frames_left_;
          return true;
        }
        if (!pending_capture_.empty()) {
          // On the Sensitivity tab the chart must show the current state.
          if (session_->ui.tab == Tab::kSensitivity && !session_->ElasticitiesCurrent() &&
              Clock::now() < wait_deadline_) {
            session_->RequestElasticities();
            std::this_thread::sleep_for(kWaitSleep);
            return true;
          }
          capture_path_ = pending_capture_;
          pending_capture_.clear();
          return true;
        }
        waiting_ = Waiting::kNone;
        break;
      case Waiting::kDrag:
        if (drag_index_ < drag_frames_) {
          const double f = drag_from_ + (drag_to_ - drag_from_) * drag_index_ / (drag_frames_ - 1);
          session_->state.ScaleCoefficient(drag_name_, f);
          ++drag_index_;
          return true;
        } else {
          DragReport r;
          r.coefficient = drag_name_;
          r.frames = static_cast<int>(drag_frame_ms_.size());
          for (std::size_t k = 0; k < drag_frame_ms_.size(); ++k) {
            r.mean_ms += drag_frame_ms_[k] / r.frames;
            r.max_ms = std::max(r.max_ms, drag_frame_ms_[k]);
            r.simulation_mean_ms += drag_sim_ms_[k] / r.frames;
            r.simulation_max_ms = std::max(r.simulation_max_ms, drag_sim_ms_[k]);
          }
          r.p95_ms = Percentile(drag_frame_ms_, 0.95);
          for (const FrameTiming& t : drag_timings_) {
            r.build_mean_ms += t.build * 1e3 / r.frames;
            r.render_mean_ms += t.render * 1e3 / r.frames;
            r.present_mean_ms += t.present * 1e3 / r.frames;
          }
          std::printf("%s\n", r.Describe().c_str());
          std::fflush(stdout);
          drags_.push_back(r);
          waiting_ = Waiting::kNone;
        }
        break;
      case Waiting::kIdle:
        if (BackgroundIdle()) {
          waiting_ = Waiting::kNone;
          break;
        }
        if (Clock::now() > wait_deadline_) {
          Fail(*current_, "wait: the background work did not finish in time");
          waiting_ = Waiting::kNone;
          break;
        }
        std::this_thread::sleep_for(kWaitSleep);
        return true;
      case Waiting::kFit:
        if (!session_->fit.running()) {
          session_->BeginFrame();  // collect the outcome now, so a failed fit counts here
          if (session_->fit_outcome && !session_->fit_outcome->ok) Fail(*current_, "fit-wait: the fit failed");
          waiting_ = Waiting::kNone;
          break;
        }
        if (Clock::now() > wait_deadline_) {
          Fail(*current_, "fit-wait: the fit did not end in time; cancelling it");
          session_->fit.Cancel();
          session_->fit.Join();
          waiting_ = Waiting::kNone;
          break;
        }
        std::this_thread::sleep_for(kWaitSleep);
        return true;
    }
    if (next_ < scenario_.steps.size()) {
      current_ = &scenario_.steps[next_++];
      Execute(*current_);
      continue;
    }
    if (!final_done_) {
      final_done_ = true;
      if (!final_screenshot_.empty()) {
        pending_capture_ = final_screenshot_;
        frames_left_ = kSettleFrames;
        waiting_ = Waiting::kScreenshot;
        wait_deadline_ = Clock::now() + std::chrono::milliseconds(static_cast<long>(kScreenshotWaitSeconds * 1e3));
        continue;
      }
    }
    return false;
  }
}

void ScenarioRunner::Captured(bool ok, const std::string& error, int width, int height) {
  const std::string path = capture_path_;
  capture_path_.clear();
  if (!ok) {
    ++failures_;
    session_->state.log().Error("screenshot " + path + ": " + error);
    return;
  }
  try {
    WriteFileAtomically(path + ".json", Sidecar(session_, path, width, height, drags_).Dump() + "\n");
    std::printf("screenshot %s (%dx%d) and %s.json\n", path.c_str(), width, height, path.c_str());
    std::fflush(stdout);
  } catch (const std::exception& e) {
    ++failures_;
    session_->state.log().Error(std::string("screenshot sidecar: ") + e.what());
  }
}

void ScenarioRunner::AfterFrame(const FrameTiming& timing) {
  if (waiting_ == Waiting::kDrag && static_cast<int>(drag_frame_ms_.size()) < drag_index_) {
    drag_frame_ms_.push_back(timing.total * 1e3);
    drag_sim_ms_.push_back(session_->state.Current().seconds * 1e3);
    drag_timings_.push_back(timing);
  }
}

Json ScenarioRunner::Sidecar(Session* session, const std::string& image, int width, int height,
                             const std::vector<DragReport>& drags) {
  AppState& state = session->state;
  Json j = Json::Object();
  j.Set("image", image).Set("width", width).Set("height", height);
  j.Set("tab", EnumToString(kTabTable, session->ui.tab));

  Json s = Json::Object();
  s.Set("database", state.HasDatabase() ? Json(state.database().path) : Json());
  s.Set("ship", state.ship() != nullptr ? Json(state.ship()->id) : Json());
  s.Set("set", state.set() != nullptr ? Json(state.set()->name) : Json());
  s.Set("manoeuvre", state.spec().text);
  s.Set("equations", EnumToString(kEquationSetTable, state.settings().equations));
  s.Set("drift_correction", state.settings().drift_correction);
  s.Set("integrator", EnumToString(kIntegratorTypeTable, state.settings().integrator.type));
  s.Set("tolerance", state.settings().integrator.tolerance);
  s.Set("unsaved_edits", state.NumEdits());
  Json edited = Json::Object();
  if (const CoefficientSet* set = state.set()) {
    for (const std::string& name : state.EditedNames()) edited.Set(name, set->Find(name)->value());
  }
  s.Set("edited", edited);
  Json errors = Json::Array();
  for (const Message& m : state.log().messages()) {
    if (m.level == MessageLevel::kError) errors.Push(m.text);
  }
  s.Set("errors", errors);
  s.Set("trial", state.trial() != nullptr ? Json(state.trial()->path) : Json());
  j.Set("state", s);

  const SimulationRun& run = state.Current();
  Json sim = Json::Object();
  sim.Set("valid", run.valid).Set("error", run.error).Set("samples", static_cast<unsigned long>(run.trajectory.size()));
  sim.Set("seconds", run.seconds).Set("steps", static_cast<double>(run.status.statistics.steps));
  j.Set("simulation", sim);
  j.Set("characteristics", ToJson(run.characteristics));

  Json plots = Json::Array();
  for (const PlotRecord& p : session->plots) {
    Json plot = Json::Object();
    plot.Set("name", p.name).Set("x_label", p.x_label).Set("y_label", p.y_label);
    plot.Set("rect", Json(std::vector<double>(p.rect.begin(), p.rect.end())));
    plot.Set("equal_axes", p.equal_axes);
    plot.Set("transform", Json::Object()
                              .Set("pixel_x", "scale_x * x + offset_x")
                              .Set("pixel_y", "scale_y * y + offset_y")
                              .Set("scale_x", p.transform.scale_x)
                              .Set("offset_x", p.transform.offset_x)
                              .Set("scale_y", p.transform.scale_y)
                              .Set("offset_y", p.transform.offset_y));
    Json series = Json::Array();
    for (const PlotSeriesRecord& r : p.series) {
      Json points = Json::Array();
      for (const auto& q : r.points) points.Push(Json(std::vector<double>{q[0], q[1]}));
      series.Push(Json::Object().Set("name", r.name).Set("colour", ColourJson(r.colour)).Set("points", points));
    }
    plot.Set("series", series);
    plots.Push(plot);
  }
  j.Set("plots", plots);

  Json drag = Json::Array();
  for (const DragReport& d : drags) drag.Push(ToJson(d));
  j.Set("drags", drag);

  if (session->fit_outcome && session->fit_outcome->ok) {
    const FitOutcome& o = *session->fit_outcome;
    Json values = Json::Object();
    for (const FittedValue& v : o.values) values.Set(v.name, v.value);
    j.Set("fit", Json::Object()
                     .Set("converged", o.summary.converged)
                     .Set("cancelled", o.cancelled)
                     .Set("initial_cost", o.summary.initial_cost)
                     .Set("final_cost", o.summary.final_cost)
                     .Set("iterations", o.summary.iterations)
                     .Set("values", values));
  }
  if (session->ElasticitiesCurrent()) {
    const ElasticityResult e = session->elasticity.Latest();
    if (e.ok) {
      Json metrics = Json::Object();
      for (std::size_t m = 0; m < e.metrics.size(); ++m) {
        Json ranked = Json::Array();
        for (int i : e.Ranked(static_cast<int>(m))) {
          ranked.Push(Json::Object()
                          .Set("coefficient", e.coefficients[static_cast<std::size_t>(i)])
                          .Set("elasticity", *e.elasticity[static_cast<std::size_t>(i)][m]));
        }
        metrics.Set(e.metrics[m], ranked);
      }
      j.Set("sensitivity", metrics);
    }
  }
  return j;
}

}  // namespace shipfit::gui
