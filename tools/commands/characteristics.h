// `shipfit characteristics`, and the glue shared by every command that reports manoeuvre
// characteristics: a manoeuvre spec + a trajectory (simulated or measured) -> the JSON of
// docs/characteristics.md and a readable text block. One code path for runs and trials.
#ifndef SHIPFIT_TOOLS_COMMANDS_CHARACTERISTICS_H_
#define SHIPFIT_TOOLS_COMMANDS_CHARACTERISTICS_H_

#include <string>

#include <CLI/CLI.hpp>

#include "shipfit/core/json.h"
#include "shipfit/manoeuvres/manoeuvre.h"
#include "shipfit/trials/trajectory.h"

namespace shipfit::tools {

// @throws InputError when the trajectory does not fit the manoeuvre (missing heading, wrong side).
Json CharacteristicsFor(const Trajectory& run, const ManoeuvreSpec& spec, double length, double approach_speed,
                        std::string* text);

struct CharacteristicsArgs {
  std::string trial;
  std::string manoeuvre;
  double length = 0.0;
  double speed = 0.0;
  std::string ship;
  std::string summary;
};

void RegisterCharacteristics(CLI::App* app, CharacteristicsArgs* args);
int RunCharacteristics(const CharacteristicsArgs& args);

}  // namespace shipfit::tools

#endif  // SHIPFIT_TOOLS_COMMANDS_CHARACTERISTICS_H_
