#include "shipfit/core/file.h"

#include <cstdio>
#include <fstream>
#include <sstream>

#include <unistd.h>

#include "shipfit/core/error.h"

namespace shipfit {

std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open file for reading");
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void WriteFileAtomically(const std::string& path, const std::string& content, bool keep_backup) {
  const std::string tmp = path + ".tmp." + std::to_string(::getpid());
  {
    std::FILE* f = std::fopen(tmp.c_str(), "wb");
    if (f == nullptr) throw InputError(path + ": cannot open file for writing");
    const bool ok = std::fwrite(content.data(), 1, content.size(), f) == content.size() &&
                    std::fflush(f) == 0 && ::fsync(::fileno(f)) == 0;
    if (std::fclose(f) != 0 || !ok) {
      std::remove(tmp.c_str());
      throw InputError(path + ": write failed");
    }
  }
  if (keep_backup) {
    std::ifstream original(path, std::ios::binary);
    if (original) {
      std::ostringstream ss;
      ss << original.rdbuf();
      std::ofstream bak(path + ".bak", std::ios::binary | std::ios::trunc);
      bak << ss.str();
      if (!bak) {
        std::remove(tmp.c_str());
        throw InputError(path + ".bak: cannot write backup");
      }
    }
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::remove(tmp.c_str());
    throw InputError(path + ": cannot rename temporary file into place");
  }
}

}  // namespace shipfit
