#include "commands/options.h"

#include "shipfit/core/threads.h"

#include <algorithm>
#include <thread>

#include "commands/common.h"
#include "shipfit/core/enum_table.h"
#include "shipfit/integrators/tableau.h"

namespace shipfit::tools {

namespace {
constexpr int kMaxThreads = 256;
}  // namespace

void RegisterShipOptions(CLI::App* command, ShipArgs* args, const ShipOptions& options) {
  CLI::Option* ship = command->add_option("--ship", args->ship, options.ship_help);
  if (options.required) ship->required();
  if (!options.set_help.empty()) command->add_option("--set", args->set, options.set_help);
  if (options.drift_correction) {
    command->add_flag("--drift-correction", args->drift_correction,
                      "Evaluate the rudder terms at the effective angle delta - beta_R (drift angle at the rudder)");
  }
}

void RegisterIntegratorOptions(CLI::App* command, IntegratorArgs* args, const IntegratorOptions& options) {
  if (options.integrator) {
    command->add_option("--integrator", args->integrator, "rk4 | cashkarp | dopri")
        ->check(CLI::IsMember(EnumNames(kIntegratorTypeTable)))
        ->capture_default_str();
  }
  CLI::Option* tolerance =
      command->add_option("--tolerance", args->tolerance,
                          options.tolerance_help + (options.check_tolerance ? ", in [1e-14, 0.1]" : ""));
  tolerance->capture_default_str();
  if (options.check_tolerance) tolerance->check(NumberRange(1e-14, 0.1));
  if (options.integrator) {
    command->add_option("--step", args->step, "Fixed step of RK4 in s, in [1e-4, 10]")
        ->check(NumberRange(1e-4, 10.0, false, "s"))
        ->capture_default_str();
  }
}

namespace {

template <typename T>
void AddTrialOption(CLI::App* command, T* bound, const TrialOptions& options) {
  CLI::Option* trial = command->add_option("--trial", *bound, options.help);
  if (options.required) trial->required();
  if (options.must_exist) trial->check(CLI::ExistingFile);
}

}  // namespace

void RegisterTrialOption(CLI::App* command, std::string* trial, const TrialOptions& options) {
  AddTrialOption(command, trial, options);
}

void RegisterTrialOption(CLI::App* command, std::vector<std::string>* trials, const TrialOptions& options) {
  AddTrialOption(command, trials, options);
}

void RegisterOutOption(CLI::App* command, OutputArgs* args, const std::string& help, bool required) {
  CLI::Option* out = command->add_option("--out", args->out, help);
  if (required) out->required();
}

void RegisterSummaryOption(CLI::App* command, OutputArgs* args, const std::string& help) {
  command->add_option("--summary", args->summary, help);
}

void RegisterThreadsOption(CLI::App* command, ThreadsArgs* args, const ThreadsOptions& options) {
  const std::string range = "[" + std::to_string(options.min) + ", " + std::to_string(kMaxThreads) + "]";
  const std::string zero = options.min <= 0 ? ": 0 = all cores (the default), 1 = serial" : " (default: all cores)";
  command->add_option("--threads", args->threads,
                      options.what + " in " + range + zero + (options.note.empty() ? "" : "; " + options.note))
      ->check(NumberRange(options.min, kMaxThreads));
}

void ResolveThreads(ThreadsArgs* args) { args->threads = ThreadCount(args->threads); }

}  // namespace shipfit::tools
