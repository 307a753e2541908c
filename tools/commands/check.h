#ifndef SHIPFIT_TOOLS_COMMANDS_CHECK_H_
#define SHIPFIT_TOOLS_COMMANDS_CHECK_H_

#include <string>

#include <CLI/CLI.hpp>

namespace shipfit::tools {

struct CheckArgs {
  std::string ship;
};

void RegisterCheck(CLI::App* app, CheckArgs* args);
int RunCheck(const CheckArgs& args);

}  // namespace shipfit::tools

#endif  // SHIPFIT_TOOLS_COMMANDS_CHECK_H_
