#include "test_utilities/test_paths.h"

#include <cstdlib>
#include <filesystem>

namespace shipfit::testing {

std::string SourcePath(const std::string& relative) {
  const char* env = std::getenv("SHIPFIT_SOURCE_DIR");
  const std::string root = env != nullptr ? env : SHIPFIT_SOURCE_DIR_DEFAULT;
  return root + "/" + relative;
}

std::string TempDir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("shipfit_test_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

std::string ShipfitExecutable() { return std::string(SHIPFIT_BINARY_DIR_DEFAULT) + "/tools/shipfit"; }

}  // namespace shipfit::testing
