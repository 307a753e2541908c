// shipfit-gui: the desktop ship manoeuvrability prediction system (docs/gui.md). Opens a GLFW
// window with an OpenGL 3.3 core context, draws the Session with Dear ImGui every frame, and in
// scenario mode plays a script of UI actions and saves screenshots.
//
//   shipfit-gui                                   # opens coefficients/mariner.xml when present
//   shipfit-gui --database my_ship.xml
//   shipfit-gui --scenario trials/mariner.scenario --screenshot out.png
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>

#include <CLI/CLI.hpp>
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <glog/logging.h>
#include <imgui.h>

#include "panels.h"
#include "scenario.h"
#include "screenshot.h"
#include "session.h"
#include "shipfit/core/error.h"
#include "shipfit/version.h"

namespace {

void GlfwError(int code, const char* description) {
  std::fprintf(stderr, "shipfit-gui: GLFW error %d: %s\n", code, description);
}

bool ParseSize(const std::string& text, int* width, int* height) {
  return std::sscanf(text.c_str(), "%dx%d", width, height) == 2 && *width >= 320 && *height >= 240 &&
         *width <= 8192 && *height <= 8192;
}

// GLFW, an OpenGL 3.3 core window of width x height (fixed size and no vsync for a scenario) and
// Dear ImGui on it; nullptr after a one-line error.
GLFWwindow* OpenWindow(int width, int height, bool scripted) {
  glfwSetErrorCallback(GlfwError);
  if (!glfwInit()) {
    std::fprintf(stderr, "shipfit-gui: error: cannot initialise GLFW (no display? try xvfb-run -a)\n");
    return nullptr;
  }
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  if (scripted) glfwWindowHint(GLFW_RESIZABLE, GLFW_FALSE);
  GLFWwindow* window = glfwCreateWindow(width, height, "shipfit-gui", nullptr, nullptr);
  if (window == nullptr) {
    std::fprintf(stderr, "shipfit-gui: error: cannot open an OpenGL 3.3 core window\n");
    glfwTerminate();
    return nullptr;
  }
  glfwMakeContextCurrent(window);
  glfwSwapInterval(scripted ? 0 : 1);

  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini in the working directory
  ImGui::StyleColorsDark();
  ImGui_ImplGlfw_InitForOpenGL(window, true);
  ImGui_ImplOpenGL3_Init("#version 330 core");
  return window;
}

// Builds, renders and presents one frame; a scenario's capture is saved between rendering and
// presenting, and its frame timings are reported after.
void DrawAndPresent(GLFWwindow* window, const ImVec4& background, std::chrono::steady_clock::time_point frame_start,
                    shipfit::gui::Session* session, shipfit::gui::ScenarioRunner* runner) {
  session->BeginFrame();
  ImGui_ImplOpenGL3_NewFrame();
  ImGui_ImplGlfw_NewFrame();
  ImGui::NewFrame();
  shipfit::gui::DrawFrame(session);
  ImGui::Render();
  const auto built = std::chrono::steady_clock::now();
  int fb_width = 0, fb_height = 0;
  glfwGetFramebufferSize(window, &fb_width, &fb_height);
  glViewport(0, 0, fb_width, fb_height);
  glClearColor(background.x, background.y, background.z, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
  const auto rendered = std::chrono::steady_clock::now();
  if (runner != nullptr && !runner->capture_path().empty()) {
    std::string error;
    const bool ok = shipfit::gui::SaveFramebufferPng(fb_width, fb_height, runner->capture_path(), &error);
    runner->Captured(ok, error, fb_width, fb_height);
  }
  const auto captured = std::chrono::steady_clock::now();
  glfwSwapBuffers(window);
  if (runner != nullptr) {
    glFinish();  // count the rendering itself in the frame time
    const auto end = std::chrono::steady_clock::now();
    using Seconds = std::chrono::duration<double>;
    shipfit::gui::FrameTiming timing;
    timing.total = Seconds(end - frame_start).count();
    timing.build = Seconds(built - frame_start).count();
    timing.render = Seconds(rendered - built).count();
    timing.present = Seconds(end - captured).count();
    runner->AfterFrame(timing);
  }
}

}  // namespace

int main(int argc, char** argv) {
  using shipfit::gui::Session;
  CLI::App app{"shipfit-gui " SHIPFIT_VERSION_STRING
               ": edit hydrodynamic coefficients and watch the manoeuvre change (docs/gui.md)"};
  std::string database, scenario_path, screenshot, size = "1280x800";
  bool help_scenario = false;
  app.add_option("--database", database, "Coefficient database to open (default: coefficients/mariner.xml if present)");
  app.add_option("--scenario", scenario_path, "Play a script of UI actions (docs/gui.md), then exit");
  app.add_option("--screenshot", screenshot, "Scenario mode: save the last frame as PNG (and PNG.json)");
  app.add_option("--size", size, "Window size WIDTHxHEIGHT");
  app.add_flag("--help-scenario", help_scenario, "List the scenario commands");
  app.footer("Example:\n  shipfit-gui --database coefficients/mariner.xml\n"
             "  xvfb-run -a -s \"-screen 0 1280x800x24\" shipfit-gui --scenario trials/mariner.scenario "
             "--screenshot mariner.png\n");
  CLI11_PARSE(app, argc, argv);
  if (help_scenario) {
    std::printf("Scenario commands (one per line, # comments):\n%s", shipfit::gui::Scenario::Synopsis().c_str());
    return EXIT_SUCCESS;
  }
  int width = 0, height = 0;
  if (!ParseSize(size, &width, &height)) {
    std::fprintf(stderr, "shipfit-gui: error: --size '%s' is not WIDTHxHEIGHT (320x240 .. 8192x8192)\n", size.c_str());
    return EXIT_FAILURE;
  }
  if (!screenshot.empty() && scenario_path.empty()) {
    std::fprintf(stderr, "shipfit-gui: error: --screenshot needs --scenario\n");
    return EXIT_FAILURE;
  }
  // A script that does not parse is rejected before any window opens.
  std::unique_ptr<shipfit::gui::Scenario> scenario;
  if (!scenario_path.empty()) {
    try {
      scenario = std::make_unique<shipfit::gui::Scenario>(shipfit::gui::Scenario::Read(scenario_path));
    } catch (const shipfit::InputError& e) {
      std::fprintf(stderr, "shipfit-gui: error: %s\n", e.what());
      return EXIT_FAILURE;
    }
  }
  google::InitGoogleLogging(argv[0]);  // Ceres (the fit) logs through glog

  GLFWwindow* window = OpenWindow(width, height, scenario != nullptr);
  if (window == nullptr) return EXIT_FAILURE;
  const ImVec4 kBackground = ImGui::GetStyle().Colors[ImGuiCol_WindowBg];  // the main window's, drawn by glClear

  auto session = std::make_unique<Session>();
  const bool scripted = scenario != nullptr;
  session->state.log().SetSink([scripted](const shipfit::gui::Message& m) {
    if (m.level == shipfit::gui::MessageLevel::kError) {
      std::fprintf(stderr, "shipfit-gui: error: %s\n", m.text.c_str());
    } else if (scripted && m.level == shipfit::gui::MessageLevel::kWarning) {
      std::fprintf(stderr, "shipfit-gui: warning: %s\n", m.text.c_str());
    }
  });
  bool database_failed = false;
  if (!database.empty()) {
    session->ui.database_path = database;
    database_failed = !session->state.OpenDatabase(database, false);
  } else if (!scripted && std::filesystem::exists(session->ui.database_path)) {
    session->state.OpenDatabase(session->ui.database_path, false);
  }
  std::unique_ptr<shipfit::gui::ScenarioRunner> runner;
  if (scenario) runner = std::make_unique<shipfit::gui::ScenarioRunner>(std::move(*scenario), session.get(), screenshot);

  for (;;) {
    const auto frame_start = std::chrono::steady_clock::now();
    if (runner) {
      glfwPollEvents();
    } else if (session->fit.running() || session->elasticity.busy() || ImGui::IsAnyMouseDown()) {
      glfwPollEvents();
    } else {
      glfwWaitEventsTimeout(0.1);  // idle: wake on input, or ten times a second
    }
    if (glfwWindowShouldClose(window)) {
      if (!runner && !session->ui.quit && session->state.NumEdits() > 0) {
        glfwSetWindowShouldClose(window, GLFW_FALSE);
        session->ui.confirm_quit = true;
      } else {
        break;
      }
    }
    if (session->ui.quit) break;
    if (runner && !runner->BeforeFrame()) break;

    DrawAndPresent(window, kBackground, frame_start, session.get(), runner.get());
  }

  // In scenario mode a --database that does not open fails the run like a failed step.
  const int code = runner ? std::max(runner->exit_code(), database_failed ? 1 : 0) : EXIT_SUCCESS;
  runner.reset();
  session.reset();  // joins the fit and elasticity threads
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
  glfwDestroyWindow(window);
  glfwTerminate();
  return code;
}
