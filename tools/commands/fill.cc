#include "commands/fill.h"

#include <cstdio>
#include <cstdlib>

#include "commands/common.h"
#include "commands/output_guard.h"
#include "shipfit/coefficients/database.h"
#include "shipfit/core/error.h"
#include "shipfit/core/text.h"
#include "shipfit/workflows/fill.h"

namespace shipfit::tools {

void RegisterFill(CLI::App* cmd, FillArgs* args) {
  ShipOptions ship;
  ship.set_help = "";  // --set follows --only: see below
  ship.drift_correction = false;
  RegisterShipOptions(cmd, args, ship);
  cmd->add_option("--method", args->method,
                  "Estimation method: clarke1983 (Abkowitz sets; hull: Clarke, Gedling & Hine 1983; rudder: lift "
                  "slope) | mmg (MMG sets: every MMG coefficient from the particulars). Default: the set's family "
                  "(model=\"mmg\": mmg; otherwise, and for a ship without a set, clarke1983)")
      ->check(CLI::IsMember(EnumNames(kFillMethodTable)));
  cmd->add_option("--only", args->only,
                  "Comma-separated names to fill, e.g. Yv,Yr,Nv,Nr,Yd,Nd,m_prime or tP,wP0,k0,k1,k2,wind_cx "
                  "(default: everything the method can estimate that is absent; the wind coefficients when the "
                  "ship has A_T and A_L)");
  cmd->add_option("--set", args->set,
                  "Coefficient set to fill (default: the ship's first set; a name the ship does not have "
                  "creates a new set)");
  cmd->add_option("--lift-slope", args->lift_slope, "Rudder lift-slope formula: helmbold | prandtl")
      ->check(CLI::IsMember(EnumNames(kLiftSlopeFormulaTable)))
      ->capture_default_str();
  cmd->add_option("--mmg-nonlinear", args->mmg_nonlinear,
                  "Method mmg: regression of the non-linear Y and N hull terms: kijima1990 (Kijima et al. 1990, "
                  "converted to the cubic form) | yoshimura2012 (Yoshimura & Masumoto 2012)")
      ->check(CLI::IsMember(EnumNames(kMmgNonlinearHullTable)))
      ->capture_default_str();
  RegisterOutOption(cmd, args, "Database to write (the input database with the ship filled)", /*required=*/true);
  cmd->footer(
      "Example:\n  shipfit fill --ship coefficients/partial-example.xml#example-bare --method clarke1983 "
      "--out filled.xml\n  shipfit fill --ship coefficients/partial-example.xml#example-partial --only Yr,Nr,Yd,Nd "
      "--out filled.xml\n  shipfit fill --ship coefficients/kvlcc2-bare.xml#kvlcc2-7m-bare --out kvlcc2-filled.xml"
      "\nValues already present are never overwritten. Formulas: docs/filling.md.");
}

int RunFill(const FillArgs& args) {
  CheckOutputs({args.ship}, {{"--out", args.out}});  // never over the database it reads
  const FillOptions options = ParseFillOptions({args.method, args.only, args.set, args.lift_slope, args.mmg_nonlinear});
  const ShipReference ref = ParseShipReference(args.ship);
  FillWorkflowResult result;
  RunFillWorkflow(ReadDatabase(ref.file), ref.id, options, &result);
  // WriteDatabase parses what it is about to write and writes atomically: nothing invalid or
  // partial reaches --out.
  WriteDatabase(result.database, args.out);
  std::printf("%s", result.report.c_str());
  std::printf("wrote %s\n", args.out.c_str());
  return EXIT_SUCCESS;
}

}  // namespace shipfit::tools
