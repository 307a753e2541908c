#include "commands/command.h"

#include "commands/characteristics.h"
#include "commands/check.h"
#include "commands/crossval.h"
#include "commands/fill.h"
#include "commands/fit.h"
#include "commands/gci.h"
#include "commands/import.h"
#include "commands/plot.h"
#include "commands/predict.h"
#include "commands/report.h"
#include "commands/sensitivity.h"
#include "commands/simulate.h"
#include "commands/uncertainty.h"
#include "commands/validate.h"
#include "commands/verify.h"

namespace shipfit::tools {

const std::vector<Command>& Commands() {
  static const std::vector<Command> commands = {
      MakeCommand<SimulateArgs>("simulate", "Simulate a manoeuvre of a ship from the coefficient database",
                                RegisterSimulate, RunSimulate),
      MakeCommand<CharacteristicsArgs>(
          "characteristics", "Manoeuvre characteristics and IMO criteria of a measured trial (or a run CSV)",
          RegisterCharacteristics, RunCharacteristics),
      MakeCommand<CheckArgs>("check", "Validate a coefficient database and print what is in it", RegisterCheck,
                             RunCheck),
      MakeCommand<FitArgs>("fit", "Fit hydrodynamic derivatives to measured trials and write them back", RegisterFit,
                           RunFit),
      MakeCommand<CrossvalArgs>("crossval",
                                "Cross-validate a fit: fit to all but the held-out trials, predict their windows with "
                                "the start and the fitted model, fold by fold",
                                RegisterCrossval, RunCrossval),
      MakeCommand<GciArgs>("gci",
                           "Numerical uncertainty of three solutions: convergence ratio R, observed order p, "
                           "Richardson extrapolation, GCI (Roache; Celik et al. 2008) and the ITTC 7.5-03-01-01 "
                           "correction-factor and factor-of-safety estimates",
                           RegisterGci, RunGci),
      MakeCommand<FillArgs>("fill",
                            "Complete an incomplete derivative set from the ship's particulars (empirical estimates)",
                            RegisterFill, RunFill),
      MakeCommand<VerifyArgs>("verify",
                              "Time-step convergence of simulated characteristics: RK4 at three steps, R, observed "
                              "order, Richardson extrapolation and GCI per characteristic (ITTC 7.5-03-01-01)",
                              RegisterVerify, RunVerify),
      MakeCommand<ValidateArgs>("validate",
                                "Predicted against measured characteristics of a trial, with the ITTC validation "
                                "comparison E = D - S against U_V",
                                RegisterValidate, RunValidate),
      MakeCommand<SensitivityArgs>(
          "sensitivity",
          "Elasticities of a manoeuvre's characteristics to the coefficients, with +-10 % tornado values",
          RegisterSensitivity, RunSensitivity),
      MakeCommand<UncertaintyArgs>(
          "uncertainty", "Monte-Carlo propagation of coefficient uncertainty to a manoeuvre's characteristics",
          RegisterUncertainty, RunUncertainty),
      MakeCommand<ImportArgs>(
          "import", "Import a measured record (delimited text with any columns, or an NMEA 0183 log) as a trial CSV",
          RegisterImport, RunImport),
      MakeCommand<PredictArgs>(
          "predict", "Held-out prediction: simulate measured trials from their measured initial state and compare",
          RegisterPredict, RunPredict),
      MakeCommand<PlotArgs>("plot",
                            "Draw an SVG figure: trajectory, time histories, zigzag, fit residuals, sensitivity "
                            "tornado or uncertainty intervals",
                            RegisterPlot, RunPlot),
      MakeCommand<ReportArgs>("report",
                              "Run a study (ship, manoeuvres, trials, fit, sensitivity, uncertainty) and write one "
                              "self-contained HTML report",
                              RegisterReport, RunReport),
  };
  return commands;
}

}  // namespace shipfit::tools
