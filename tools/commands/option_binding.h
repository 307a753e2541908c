// Command-line flags bound to the fields of a library options struct, as COLMAP's option manager
// binds its options: the range of a value is checked once, by the struct's IsValid() (the library's
// convention, shipfit/core/options.h), and the command line only adds its own name to the message.
//
// A flag stores its value where the command reads it (its Args) and names the field it sets. Once
// the command line is parsed, before the command runs, the flags given are set on a copy of the
// struct (its defaults elsewhere) and IsValid() decides; its message, which names the field, is
// prefixed with the flag and is the command's one-line error (exit code 1):
//
//   OptionBinder<SimulationConfig> simulation(cmd);
//   simulation.Bind("--duration", &args->duration, "duration", "Duration in s ...",
//                   [](double v, SimulationConfig* c) { c->duration = v; });
//   // shipfit simulate ... --duration -1
//   // shipfit simulate: error: --duration: duration must be in [0, 100000] s (...), got -1
//
// A flag left at its default is not set on the copy, so a command's own default (a tighter
// tolerance) is never the reason of an error.
#ifndef SHIPFIT_TOOLS_COMMANDS_OPTION_BINDING_H_
#define SHIPFIT_TOOLS_COMMANDS_OPTION_BINDING_H_

#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <CLI/CLI.hpp>

#include "shipfit/core/options.h"

namespace shipfit::tools {

namespace internal {
// Runs `check` once `command`'s options are parsed (CLI11's final callback), in the order added. A
// check throws CLI::ValidationError with the message to print.
void AddOptionCheck(CLI::App* command, std::function<void()> check);
}  // namespace internal

template <typename Options>
class OptionBinder {
 public:
  explicit OptionBinder(CLI::App* command, Options defaults = Options())
      : command_(command), state_(std::make_shared<State>()) {
    state_->defaults = std::move(defaults);
    internal::AddOptionCheck(command, [state = state_] { state->Check(); });
  }

  // `flag` stores into *value and sets `field` of the struct by apply(const T& value, Options*).
  template <typename T, typename Apply>
  CLI::Option* Bind(const std::string& flag, T* value, const std::string& field, const std::string& help,
                    Apply apply) {
    CLI::Option* option = command_->add_option(flag, *value, help);
    state_->bindings.push_back({option, flag, field, [value, apply](Options* o) { apply(*value, o); }});
    return option;
  }

 private:
  struct Binding {
    CLI::Option* option;
    std::string flag;
    std::string field;
    std::function<void(Options*)> apply;
  };
  struct State {
    Options defaults;
    std::vector<Binding> bindings;
    void Check() const {
      Options probe = defaults;
      std::vector<OptionName> names;
      bool given = false;
      for (const Binding& b : bindings) {
        names.push_back({b.field, b.flag});
        if (b.option->count() == 0) continue;
        b.apply(&probe);
        given = true;
      }
      std::string why;
      if (given && !probe.IsValid(&why)) throw CLI::ValidationError(WithOptionName(why, names));
    }
  };

  CLI::App* command_;
  std::shared_ptr<State> state_;
};

}  // namespace shipfit::tools

#endif  // SHIPFIT_TOOLS_COMMANDS_OPTION_BINDING_H_
