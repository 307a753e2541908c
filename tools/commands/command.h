// The table of shipfit's subcommands: name, one-line summary, the registration of its options and
// its run. main() creates each subcommand from the table and runs the one parsed; a command file
// is argument handling and printing, nothing else:
//
//   MakeCommand<VerifyArgs>("verify", "Time-step convergence ...", RegisterVerify, RunVerify),  // command.cc
//
// Register<Cmd>(CLI::App* cmd, <Cmd>Args* args) adds the options to the subcommand the table
// created (name and summary set); Run<Cmd>(const <Cmd>Args&) returns the exit code or throws
// InputError (main prints it as one line and returns EXIT_FAILURE).
#ifndef SHIPFIT_TOOLS_COMMANDS_COMMAND_H_
#define SHIPFIT_TOOLS_COMMANDS_COMMAND_H_

#include <functional>
#include <memory>
#include <string>
#include <type_traits>
#include <vector>

#include <CLI/CLI.hpp>

#include "commands/options.h"

namespace shipfit::tools {

struct Command {
  std::string name;
  std::string summary;                               // the subcommand's description in `shipfit --help`
  std::function<void(CLI::App*)> register_options;   // adds the options to the subcommand
  std::function<int()> run;                          // runs with the parsed options
};

// A command whose options are bound to one Args object the two functions share. Args with worker
// threads (ThreadsArgs) get --threads 0 resolved to all cores before Run.
template <typename Args>
Command MakeCommand(std::string name, std::string summary, void (*register_options)(CLI::App*, Args*),
                    int (*run)(const Args&)) {
  auto args = std::make_shared<Args>();
  Command command;
  command.name = std::move(name);
  command.summary = std::move(summary);
  command.register_options = [args, register_options](CLI::App* app) { register_options(app, args.get()); };
  command.run = [args, run]() {
    if constexpr (std::is_base_of_v<ThreadsArgs, Args>) ResolveThreads(args.get());
    return run(*args);
  };
  return command;
}

// Every subcommand, in the order `shipfit --help` lists them.
const std::vector<Command>& Commands();

}  // namespace shipfit::tools

#endif  // SHIPFIT_TOOLS_COMMANDS_COMMAND_H_
