# shipfit-gui: the desktop application (docs/gui.md). Dear ImGui 1.86 with its GLFW and OpenGL 3
# backends (libimgui-dev, found by pkg-config as `imgui`, which also brings libstb for
# stb_image_write), GLFW 3.3 (`glfw3`) and OpenGL 3.3 core. The library and the command-line tool
# never link any of these: only this folder does.
find_package(OpenGL QUIET)
if(NOT TARGET OpenGL::GL)
  message(STATUS "shipfit-gui is not built: no OpenGL library found (apt-get install libgl-dev)")
  return()
endif()
foreach(module manoeuvres analysis identification)
  if(NOT TARGET shipfit_${module})
    message(STATUS "shipfit-gui is not built: it needs the library module '${module}' (SHIPFIT_EXCLUDE_MODULES)")
    return()
  endif()
endforeach()

# Everything but main(): app state, workers, scenario runner, plot canvas, panels, screenshots.
add_library(shipfit_gui STATIC
  app_state.cc
  elasticity.cc
  fit_job.cc
  session.cc
  scenario.cc
  plot_canvas.cc
  panels.cc
  panel_sidebar.cc
  panel_coefficients.cc
  panel_plots.cc
  panel_results.cc
  panel_fit.cc
  screenshot.cc)
target_include_directories(shipfit_gui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(shipfit_gui PUBLIC shipfit::workflows shipfit::analysis shipfit::identification PkgConfig::IMGUI PkgConfig::GLFW
                      OpenGL::GL Threads::Threads ${CMAKE_DL_LIBS})
target_compile_options(shipfit_gui PRIVATE -Wall -Wextra)

add_executable(shipfit-gui main.cc)
target_link_libraries(shipfit-gui PRIVATE shipfit_gui CLI11::CLI11 Ceres::ceres)
target_compile_options(shipfit-gui PRIVATE -Wall -Wextra)
install(TARGETS shipfit-gui RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

if(BUILD_TESTING)
  # This folder is added before the top level enables testing; its tests need their own call.
  enable_testing()
  add_subdirectory(tests)
endif()
