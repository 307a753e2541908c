// Scenario mode: a line-based script of UI actions played frame by frame on a Session, for tests
// and documentation screenshots without a person at the screen (docs/gui.md lists every command).
//
//   # trials/mariner.scenario
//   open coefficients/mariner.xml
//   ship mariner
//   set chislett1965-nonlinear
//   manoeuvre turn:35
//   tab trajectory
//   frames 3
//
//   shipfit-gui --scenario trials/mariner.scenario --screenshot out.png
//
// One command per line, '#' starts a comment. Commands act through the same AppState/Session
// methods the widgets call. Most take effect before the next frame; `frames N`, `screenshot`,
// `drag-coefficient`, `wait` and `fit-wait` let frames pass. Every screenshot OUT.png gets a sidecar
// OUT.png.json: the plots drawn in that frame (world-to-pixel transform, projected samples), the
// session state and the characteristics, so a test can check what was drawn where.
//
// A step that fails (a missing file, ship, set or coefficient, a failed fit) is reported in the
// window and on stderr as "shipfit-gui: FILE:LINE: ..." and the script goes on; the exit code is
// then 1. A script that does not parse (unknown command, wrong arguments) is rejected before any
// window opens.
#ifndef SHIPFIT_GUI_SCENARIO_H_
#define SHIPFIT_GUI_SCENARIO_H_

#include <chrono>
#include <optional>
#include <string>
#include <vector>

#include "session.h"
#include "shipfit/core/json.h"

namespace shipfit::gui {

struct ScenarioStep {
  int line = 0;
  std::string command;
  std::vector<std::string> args;  // whitespace-separated words after the command
  std::string rest;               // everything after the command, trimmed (paths, specs)
};

struct Scenario {
  std::string path;
  std::vector<ScenarioStep> steps;

  // @throws InputError "FILE:LINE: ..." for an unknown command or arguments that do not parse.
  static Scenario Parse(const std::string& text, const std::string& path);
  static Scenario Read(const std::string& path);
  // The command names with their argument synopsis, for --help and the docs.
  static std::string Synopsis();
};

// Where the time of one frame went [s].
struct FrameTiming {
  double total = 0.0;    // poll events .. glFinish after the swap
  double build = 0.0;    // the widgets and plots, including the re-simulation (CPU)
  double render = 0.0;   // ImGui_ImplOpenGL3_RenderDrawData (the draw calls)
  double present = 0.0;  // glfwSwapBuffers + glFinish (rasterisation by software OpenGL, copy to the screen)
};

// Frame times of a drag-coefficient step.
struct DragReport {
  std::string coefficient;
  int frames = 0;
  double mean_ms = 0.0, p95_ms = 0.0, max_ms = 0.0;
  double simulation_mean_ms = 0.0, simulation_max_ms = 0.0;
  double build_mean_ms = 0.0, render_mean_ms = 0.0, present_mean_ms = 0.0;
  std::string Describe() const;
};
Json ToJson(const DragReport& report);

class ScenarioRunner {
 public:
  // final_screenshot: captured after the last step ("" = none).
  ScenarioRunner(Scenario scenario, Session* session, std::string final_screenshot);

  // Before each frame is built: runs steps until one needs frames to pass. False when the script
  // is done and the window can close.
  bool BeforeFrame();
  // After the frame was rendered, before the buffers are swapped: where to save it ("" = nowhere).
  const std::string& capture_path() const { return capture_path_; }
  // Reports the capture of capture_path() and writes the sidecar OUT.png.json.
  void Captured(bool ok, const std::string& error, int width, int height);
  // After the swap: where the frame's time went.
  void AfterFrame(const FrameTiming& timing);

  int failures() const { return failures_; }
  int exit_code() const { return failures_ > 0 ? 1 : 0; }
  const std::vector<DragReport>& drags() const { return drags_; }

  // The sidecar of a screenshot of `session`'s current frame.
  static Json Sidecar(Session* session, const std::string& image, int width, int height,
                      const std::vector<DragReport>& drags);

 private:
  enum class Waiting { kNone, kFrames, kScreenshot, kDrag, kIdle, kFit };
  // Runs one step; false when it left frames to pass.
  bool Execute(const ScenarioStep& step);
  // The steps of the Fit tab (fit-*) and of the trajectory view (zoom, view-reset), as Execute.
  bool ExecuteFit(const ScenarioStep& step);
  void ExecuteView(const ScenarioStep& step);
  void Fail(const ScenarioStep& step, const std::string& message);
  // Counts a failed AppState/Session call (its message is already in the log).
  void Check(const ScenarioStep& step, bool ok);
  bool BackgroundIdle();

  Scenario scenario_;
  Session* session_;
  std::string final_screenshot_;
  std::size_t next_ = 0;
  bool final_done_ = false;
  int failures_ = 0;
  Waiting waiting_ = Waiting::kNone;
  int frames_left_ = 0;
  std::string capture_path_;
  std::string pending_capture_;
  std::chrono::steady_clock::time_point wait_deadline_;
  const ScenarioStep* current_ = nullptr;
  // drag-coefficient
  std::string drag_name_;
  double drag_from_ = 1.0, drag_to_ = 1.0;
  int drag_frames_ = 0, drag_index_ = 0;
  std::vector<double> drag_frame_ms_, drag_sim_ms_;
  std::vector<FrameTiming> drag_timings_;
  std::vector<DragReport> drags_;
};

}  // namespace shipfit::gui

#endif  // SHIPFIT_GUI_SCENARIO_H_
