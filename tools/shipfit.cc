// shipfit: the one command-line tool. Each subcommand lives in tools/commands/<cmd>.{h,cc} and
// exposes Register<Cmd>(CLI::App*, <Cmd>Args*) and Run<Cmd>(const <Cmd>Args&).
#include <cstdio>
#include <cstdlib>
#include <exception>

#include <CLI/CLI.hpp>

#include "commands/common.h"
#include "shipfit/core/error.h"
#include "shipfit/version.h"

int main(int argc, char** argv) {
  shipfit::tools::SetCommandLine(argc, argv);
  CLI::App app{"shipfit: ship manoeuvring prediction and hydrodynamic-derivative identification"};
  app.set_version_flag("--version", std::string("shipfit ") + SHIPFIT_VERSION_STRING);
  app.require_subcommand(1);

  CLI11_PARSE(app, argc, argv);
  return EXIT_FAILURE;
}
