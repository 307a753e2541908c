#include "commands/gci.h"

#include <cstdio>
#include <cstdlib>

#include "commands/output_guard.h"
#include "shipfit/core/error.h"
#include "shipfit/core/file.h"
#include "shipfit/core/json.h"
#include "shipfit/workflows/verification.h"

namespace shipfit::tools {

void RegisterGci(CLI::App* cmd, GciArgs* args) {
  cmd->add_option("--fine", args->fine, "S1, the solution with the smallest step or cell size")
      ->required();
  cmd->add_option("--medium", args->medium, "S2, the medium solution")->required();
  cmd->add_option("--coarse", args->coarse, "S3, the solution with the largest step")->required();
  cmd->add_option("--r21", args->r21, "refinement ratio h2/h1 (> 1)")->required();
  cmd->add_option("--r32", args->r32, "refinement ratio h3/h2 (> 1)")->required();
  cmd->add_option("--fs", args->fs, "GCI safety factor Fs (1.25 for three solutions, >= 1)")
      ->capture_default_str();
  cmd->add_option("--formal-order", args->formal_order,
                  "formal order p_th of the scheme, for the ITTC correction factor and factor of "
                  "safety (4 for RK4, 2 for second-order grids or linearly interpolated crossings)")
      ->capture_default_str();
  RegisterSummaryOption(cmd, args, "write the study as JSON to this file (e.g. GCI.json)");
  cmd->footer(
      "Example (Roache's NPARC example, r = 2):\n"
      "  shipfit gci --fine 0.970500 --medium 0.968540 --coarse 0.961780 --r21 2 --r32 2 "
      "--summary GCI.json\n"
      "gives monotonic convergence, p = 1.78617, GCI_fine21 = 0.1031 %.\n"
      "Formulas and JSON keys: docs/verification.md.");
}

int RunGci(const GciArgs& args) {
  try {
    CheckOutputs({}, {{"--summary", args.summary}});
    ConvergenceOptions options;
    options.safety_factor = args.fs;
    options.formal_order = args.formal_order;
    ThreeSolutionResult result;
    RunThreeSolutionStudy({args.fine, args.medium, args.coarse, args.r21, args.r32}, options, &result);
    if (!args.summary.empty()) WriteFileAtomically(args.summary, result.document.Dump() + "\n");
    std::fputs(result.report.c_str(), stdout);
    if (!args.summary.empty()) std::printf("wrote %s\n", args.summary.c_str());
    return EXIT_SUCCESS;
  } catch (const InputError& e) {
    std::fprintf(stderr, "shipfit gci: error: %s\n", e.what());
    return EXIT_FAILURE;
  }
}

}  // namespace shipfit::tools
