// The option groups several commands share, registered once: the ship (--ship, --set,
// --drift-correction), the integrator (--integrator, --tolerance, --step), the trials (--trial),
// the outputs (--out, --summary) and the worker threads (--threads); the inputs (--rpm, --wind,
// --current) are RegisterInputOptions in common.h. As COLMAP's option manager: the option name and
// its default meaning live here, its range in the library struct it is bound to; a command only says
// which options it has and, where its meaning differs, what the option means for it.
//
// The ranges are not here: a numeric option is bound to a field of a library options struct
// (commands/option_binding.h), whose IsValid() checks it. A command's Args derives from the groups it
// registers, so its Run reads args.ship, args.tolerance, args.threads:
//
//   struct VerifyArgs : ShipArgs, OutputArgs { ... };
//   RegisterShipOptions(cmd, args);  // --ship (required), --set, --drift-correction
//   RegisterSummaryOption(cmd, args, "JSON to write (steps, and per metric the convergence study)");
#ifndef SHIPFIT_TOOLS_COMMANDS_OPTIONS_H_
#define SHIPFIT_TOOLS_COMMANDS_OPTIONS_H_

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "commands/option_binding.h"
#include "shipfit/integrators/integrator.h"

namespace shipfit::tools {

// --ship FILE[#ID], --set NAME, --drift-correction.
struct ShipArgs {
  std::string ship;  // FILE[#ID]
  std::string set;   // empty: the ship's first set
  bool drift_correction = false;
};
struct ShipOptions {
  bool required = true;
  std::string ship_help = "Database file, optionally #ship-id (default: the file's first ship)";
  std::string set_help = "Coefficient set name (default: the ship's first set)";  // empty: no --set
  bool drift_correction = true;                                                   // register --drift-correction
};
void RegisterShipOptions(CLI::App* command, ShipArgs* args, const ShipOptions& options = ShipOptions());

// --integrator rk4|cashkarp|dopri, --tolerance REL, --step H, bound to the fields of the library's
// IntegratorOptions (commands/option_binding.h): its IsValid() is their range check ("--tolerance:
// tolerance must be in [1e-14, 0.1], got 1"). The defaults are those of the simulation (dopri, 1e-6,
// 0.05 s); a command with another default tolerance sets it in its Args' constructor, and the help
// shows it.
struct IntegratorArgs {
  std::string integrator = "dopri";
  double tolerance = kDefaultTolerance;
  double step = 0.05;
};
struct IntegratorFlags {
  bool integrator = false;  // --integrator and --step (the fixed step of RK4)
  std::string tolerance_help = "Relative tolerance of the Dormand-Prince integrator";
};
void RegisterIntegratorOptions(CLI::App* command, IntegratorArgs* args, const IntegratorFlags& flags = IntegratorFlags());

// --trial FILE: one trial, or repeatable into a list.
struct TrialOptions {
  std::string help = "Measured trial CSV";
  bool required = true;
  bool must_exist = true;  // CLI::ExistingFile
};
void RegisterTrialOption(CLI::App* command, std::string* trial, const TrialOptions& options = TrialOptions());
void RegisterTrialOption(CLI::App* command, std::vector<std::string>* trials,
                         const TrialOptions& options = TrialOptions());

// --out FILE and --summary FILE (what each writes is the command's: its help says).
struct OutputArgs {
  std::string out;
  std::string summary;
};
void RegisterOutOption(CLI::App* command, OutputArgs* args, const std::string& help, bool required);
void RegisterSummaryOption(CLI::App* command, OutputArgs* args, const std::string& help);

// --threads N: worker threads, bound to the `threads` field of the command's library options (its
// IsValid() is the range check: [0, 256] with 0 = all cores for the analyses, [1, 256] for the fit's
// IdentificationOptions). The command table (command.h) replaces 0 by all cores (ThreadCount,
// core/threads.h) before the command runs.
struct ThreadsArgs {
  int threads = 0;
};
struct ThreadsOptions {
  std::string what = "Simulation threads";
  std::string range = "[0, 256]: 0 = all cores (the default), 1 = serial";  // the help's, as the struct's range
  std::string note = "results do not depend on it";  // appended to the help; may be empty
};
template <typename Options>
void RegisterThreadsOption(OptionBinder<Options>* bound, ThreadsArgs* args, const ThreadsOptions& options = ThreadsOptions()) {
  bound->Bind("--threads", &args->threads, "threads",
              options.what + " in " + options.range + (options.note.empty() ? "" : "; " + options.note),
              [](int n, Options* o) { o->threads = n; });
}

// threads 0 -> all cores (core/threads.h).
void ResolveThreads(ThreadsArgs* args);

}  // namespace shipfit::tools

#endif  // SHIPFIT_TOOLS_COMMANDS_OPTIONS_H_
