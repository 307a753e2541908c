// shipfit: the one command-line tool. Each subcommand lives in tools/commands/<cmd>.{h,cc} and
// exposes Register<Cmd>(CLI::App*, <Cmd>Args*) and Run<Cmd>(const <Cmd>Args&); the table of
// commands (commands/command.h) names them. Run validates its inputs before any heavy work; bad
// input (shipfit::InputError) becomes one line on stderr and a non-zero exit code, with nothing
// written.
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <glog/logging.h>

#include "commands/command.h"
#include "commands/common.h"
#include "shipfit/version.h"

int main(int argc, char** argv) {
  google::InitGoogleLogging(argv[0]);  // Ceres logs through glog
  shipfit::tools::SetCommandLine(argc, argv);
  CLI::App app{"shipfit: ship manoeuvring prediction and hydrodynamic-derivative identification"};
  app.set_version_flag("--version", std::string("shipfit ") + SHIPFIT_VERSION_STRING);
  // At most one command; none prints the command list (exit 0), as --help does.
  app.require_subcommand(0, 1);
  app.footer("Run 'shipfit <command> --help' or 'shipfit help <command>' for the options and an example of each "
             "command.");
  std::map<const CLI::App*, const shipfit::tools::Command*> commands;
  std::vector<std::string> names;
  for (const shipfit::tools::Command& command : shipfit::tools::Commands()) {
    CLI::App* subcommand = app.add_subcommand(command.name, command.summary);
    command.register_options(subcommand);
    commands[subcommand] = &command;
    names.push_back(command.name);
  }
  // `shipfit help CMD` prints exactly what `shipfit CMD --help` prints; `shipfit help`, the list.
  std::string help_topic;
  CLI::App* help = app.add_subcommand("help", "Print the command list, or with COMMAND what 'shipfit COMMAND --help' "
                                              "prints");
  names.push_back("help");
  help->add_option("command", help_topic, "The command")->check(CLI::IsMember(names));

  // Numbers on the command line are decimal, as in the data files: CLI11 alone reads "0x10" as 16.
  shipfit::tools::RequireDecimalNumbers(&app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ValidationError& e) {
    // A value out of range or not a decimal number: the one-line error of any bad input, exit 1.
    const auto parsed = app.get_subcommands();
    const std::string name = parsed.empty() ? std::string() : " " + parsed.front()->get_name();
    std::fprintf(stderr, "shipfit%s: error: %s\n", name.c_str(), e.what());
    return EXIT_FAILURE;
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  if (app.get_subcommands().empty() || app.got_subcommand(help)) {
    if (!help_topic.empty()) {
      std::cout << app.get_subcommand(help_topic)->help(app.get_name());
    } else {
      app.clear();  // forget the parsed `help`, or app.help() would print the help of `help`
      std::cout << app.help();
    }
    return EXIT_SUCCESS;
  }
  const CLI::App* parsed = app.get_subcommands().front();
  const std::string name = parsed->get_name();
  try {
    return commands.at(parsed)->run();
  } catch (const std::exception& e) {  // InputError and every other failure: one line, exit 1
    std::fprintf(stderr, "shipfit %s: error: %s\n", name.c_str(), e.what());
    return EXIT_FAILURE;
  }
}
