#include "commands/options.h"

#include "shipfit/core/threads.h"

#include "commands/common.h"
#include "shipfit/core/enum_table.h"
#include "shipfit/integrators/tableau.h"

namespace shipfit::tools {

void RegisterShipOptions(CLI::App* command, ShipArgs* args, const ShipOptions& options) {
  CLI::Option* ship = command->add_option("--ship", args->ship, options.ship_help);
  if (options.required) ship->required();
  if (!options.set_help.empty()) command->add_option("--set", args->set, options.set_help);
  if (options.drift_correction) {
    command->add_flag("--drift-correction", args->drift_correction,
                      "Evaluate the rudder terms at the effective angle delta - beta_R (drift angle at the rudder)");
  }
}

void RegisterIntegratorOptions(CLI::App* command, IntegratorArgs* args, const IntegratorFlags& flags) {
  OptionBinder<IntegratorOptions> bound(command);
  if (flags.integrator) {
    bound.Bind("--integrator", &args->integrator, "type", "rk4 | cashkarp | dopri",
                [](const std::string& name, IntegratorOptions* o) { EnumFromString(kIntegratorTypeTable, name, &o->type); })
        ->check(CLI::IsMember(EnumNames(kIntegratorTypeTable)))
        ->capture_default_str();
  }
  bound.Bind("--tolerance", &args->tolerance, "tolerance", flags.tolerance_help + ", in [1e-14, 0.1]",
              [](double v, IntegratorOptions* o) { o->tolerance = v; })
      ->capture_default_str();
  if (flags.integrator) {
    bound.Bind("--step", &args->step, "step", "Fixed step of RK4 in s, in [1e-4, 10]",
                [](double v, IntegratorOptions* o) { o->step = v; })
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

void ResolveThreads(ThreadsArgs* args) { args->threads = ThreadCount(args->threads); }

}  // namespace shipfit::tools
