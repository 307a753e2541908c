// `shipfit fill`: completes an incomplete derivative set from the ship's particulars
// (docs/filling.md).
//
//   shipfit fill --ship PARTIAL.xml[#ID] [--method clarke1983|mmg] [--only NAMES] [--set NAME]
//                [--lift-slope helmbold|prandtl] [--mmg-nonlinear kijima1990|yoshimura2012] --out FILLED.xml
//
// Reads the database, fills the absent values of one ship (shipfit::FillShip), prints what was
// filled, what was kept and what is still missing (and a "warning:" line per regression applied
// outside its range), and writes the whole database to --out atomically. Without --method the
// family of the set chooses (an MMG set: mmg). Bad input (a particular the method needs is
// missing, an unknown name in --only, a method of the other family) prints
// "shipfit fill: error: <message>", writes nothing and returns EXIT_FAILURE.
#ifndef SHIPFIT_TOOLS_COMMANDS_FILL_H_
#define SHIPFIT_TOOLS_COMMANDS_FILL_H_

#include <string>

#include <CLI/CLI.hpp>

#include "commands/options.h"

namespace shipfit::tools {

// ship: FILE[#ID] (the file's first ship without #ID); set: the set to fill (empty = the first set,
// or a new one); out: FILLED.xml.
struct FillArgs : ShipArgs, OutputArgs {
  std::string method;                 // kFillMethodTable; empty: the set's family chooses
  std::string only;                   // comma-separated names; empty = everything the method fills
  std::string lift_slope = "helmbold";
  std::string mmg_nonlinear = "kijima1990";  // kMmgNonlinearHullTable
};

// Adds the options of the subcommand the command table created (commands/command.h) to `cmd`,
// bound to *args (which must outlive parsing).
void RegisterFill(CLI::App* cmd, FillArgs* args);

// EXIT_SUCCESS, or throws InputError (reported by main as one line, exit code EXIT_FAILURE).
int RunFill(const FillArgs& args);

}  // namespace shipfit::tools

#endif  // SHIPFIT_TOOLS_COMMANDS_FILL_H_
