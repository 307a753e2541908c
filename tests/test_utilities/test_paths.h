// Paths to shipped data for tests, configured by CMake (overridable by SHIPFIT_SOURCE_DIR).
#ifndef SHIPFIT_TESTS_TEST_UTILITIES_TEST_PATHS_H_
#define SHIPFIT_TESTS_TEST_UTILITIES_TEST_PATHS_H_

#include <string>

namespace shipfit::testing {

// <source>/<relative>, e.g. SourcePath("coefficients/mariner.xml").
std::string SourcePath(const std::string& relative);
// A fresh, empty temporary directory for one test.
std::string TempDir(const std::string& name);
// The built command-line tool.
std::string ShipfitExecutable();

}  // namespace shipfit::testing

#endif  // SHIPFIT_TESTS_TEST_UTILITIES_TEST_PATHS_H_
