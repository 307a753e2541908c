# gui_test: unit tests of the GUI's session logic and end-to-end screenshot tests of shipfit-gui in
# scenario mode. The whole binary runs under xvfb-run (a virtual X screen) with Mesa's software
# OpenGL, so it needs no display.
find_package(GTest REQUIRED)
include(GoogleTest)
find_program(SHIPFIT_XVFB_RUN xvfb-run)
add_executable(gui_test app_state_test.cc scenario_test.cc screenshot_test.cc gui_test_util.cc)
target_link_libraries(gui_test PRIVATE shipfit_gui shipfit_test_utilities GTest::gtest_main)
target_compile_definitions(gui_test PRIVATE SHIPFIT_GUI_EXECUTABLE="$<TARGET_FILE:shipfit-gui>")
target_compile_options(gui_test PRIVATE -Wall -Wextra)
add_dependencies(gui_test shipfit-gui)
set(gui_test_runner "")
if(SHIPFIT_XVFB_RUN)
  set(gui_test_runner ${SHIPFIT_XVFB_RUN} -a -s "-screen 0 1280x800x24")
endif()
add_test(NAME gui_test COMMAND ${gui_test_runner} $<TARGET_FILE:gui_test>)
set(gui_test_environment "LIBGL_ALWAYS_SOFTWARE=1;SHIPFIT_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
if(SHIPFIT_SANITIZE)
  # Mesa's software driver, loaded and unloaded by GLFW, leaves 112 bytes (two callocs) that
  # LeakSanitizer reports at exit without a symbol (the module is gone): leak detection is off for
  # this test alone; AddressSanitizer and UBSan errors still fail it (docs/reliability.md).
  list(APPEND gui_test_environment
       "ASAN_OPTIONS=halt_on_error=1:detect_leaks=0:detect_stack_use_after_return=1:strict_string_checks=1")
endif()
set_tests_properties(gui_test PROPERTIES ENVIRONMENT "${gui_test_environment}" TIMEOUT 1200)
