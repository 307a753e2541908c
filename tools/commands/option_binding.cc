#include "commands/option_binding.h"

#include <map>

namespace shipfit::tools::internal {

void AddOptionCheck(CLI::App* command, std::function<void()> check) {
  // One final callback per command runs its checks; the table outlives parsing (static).
  static std::map<CLI::App*, std::vector<std::function<void()>>> checks;
  std::vector<std::function<void()>>& list = checks[command];
  if (list.empty()) {
    command->final_callback([&list] {
      for (const std::function<void()>& c : list) c();
    });
  }
  list.push_back(std::move(check));
}

}  // namespace shipfit::tools::internal
