# SVG figures read back with tinyxml2.
shipfit_add_test(plotting_test SOURCES plotting_test.cc DEPS shipfit::plotting shipfit::analysis tinyxml2::tinyxml2)

# The example report rendered by headless Chromium (Debian package chromium; the PNG is decoded with
# stb_image from libstb-dev). Both are installed by scripts/setup.sh; a missing Chromium fails the test.
find_path(SHIPFIT_STB_INCLUDE_DIR stb_image.h PATH_SUFFIXES stb)
if(SHIPFIT_STB_INCLUDE_DIR)
  add_executable(report_browser_test report_browser_test.cc)
  target_include_directories(report_browser_test PRIVATE ${SHIPFIT_STB_INCLUDE_DIR})
  target_link_libraries(report_browser_test PRIVATE shipfit::core shipfit_test_utilities GTest::gtest_main)
  add_dependencies(report_browser_test shipfit)
  gtest_discover_tests(report_browser_test DISCOVERY_TIMEOUT 60
                       PROPERTIES ENVIRONMENT "SHIPFIT_SOURCE_DIR=${PROJECT_SOURCE_DIR}" TIMEOUT 300)
else()
  message(WARNING "stb_image.h not found (Debian package libstb-dev): the report browser test will fail")
  add_test(NAME ReportInBrowser.Missing_libstb_dev COMMAND ${CMAKE_COMMAND} -E false)
endif()

# `shipfit plot` and `shipfit report` end to end through the built tool (bad input included).
shipfit_add_test(plotting_commands_test SOURCES commands_test.cc DEPS shipfit::core tinyxml2::tinyxml2)
add_dependencies(plotting_commands_test shipfit)
