#include "commands/common.h"

namespace shipfit::tools {

namespace {
std::string g_command_line;
}

ShipReference ParseShipReference(const std::string& text) {
  ShipReference ref;
  const auto hash = text.rfind('#');
  if (hash == std::string::npos) {
    ref.file = text;
  } else {
    ref.file = text.substr(0, hash);
    ref.id = text.substr(hash + 1);
  }
  return ref;
}

std::string CommandLine() { return g_command_line; }

void SetCommandLine(int argc, char** argv) {
  g_command_line.clear();
  for (int i = 0; i < argc; ++i) {
    if (i > 0) g_command_line += ' ';
    g_command_line += argv[i];
  }
}

}  // namespace shipfit::tools
