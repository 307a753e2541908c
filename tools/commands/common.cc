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

LoadedShip LoadShip(const std::string& ship_reference, const std::string& set_name, bool drift_correction) {
  const ShipReference ref = ParseShipReference(ship_reference);
  LoadedShip loaded;
  loaded.file = ref.file;
  loaded.db = ReadDatabase(ref.file);
  loaded.ship = &loaded.db.FindShip(ref.id);
  loaded.set = &loaded.ship->FindSet(set_name);
  ModelOptions options;
  options.drift_correction = drift_correction;
  loaded.model = AbkowitzModel::Build(*loaded.ship, *loaded.set, options);
  return loaded;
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
