// `shipfit plot`: one SVG figure of a run, trials, a sensitivity or an uncertainty summary
// (docs/plots.md).
//
//   shipfit plot --run RUN.csv [--trial TRIAL.csv ...] [--kind trajectory|history|zigzag|residuals]
//                [--manoeuvre SPEC] [--ship FILE[#ID]] [--length L] [--beam B] --out FIG.svg
//   shipfit plot --kind tornado --sensitivity SENS.json [--metrics M,...] --out FIG.svg
//   shipfit plot --kind uncertainty --uncertainty UQ.json [--metrics M,...] --out FIG.svg
//
// The default kind is zigzag for a zigzag run (its "# manoeuvre:" comment or --manoeuvre) and
// trajectory otherwise. L comes from --length, the run's "# L_m:" comment or --ship; B from --beam,
// the ship's particular B, else L/7 (said in the figure's caption). Bad input prints
// "shipfit plot: error: <message>", writes nothing and returns EXIT_FAILURE.
#ifndef SHIPFIT_TOOLS_COMMANDS_PLOT_H_
#define SHIPFIT_TOOLS_COMMANDS_PLOT_H_

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "commands/options.h"

namespace shipfit::tools {

// ship: FILE[#ID] for L, B and U0; out: the SVG.
struct PlotArgs : ShipArgs, OutputArgs {
  std::string run;                  // RUN.csv (shipfit simulate), or a trial
  std::vector<std::string> trials;  // measured trials to overlay (residuals: measured - run)
  std::string kind;                 // "" = from the manoeuvre
  std::string manoeuvre;            // default: the run's "# manoeuvre:" comment
  double length = 0.0;
  double beam = 0.0;
  double outline_interval = 0.0;    // s; 0 = automatic
  std::string label;                // legend text of the run (default: its file name)
  std::string title;
  std::string sensitivity;          // SENS.json (tornado)
  std::string uncertainty;          // UQ.json (uncertainty)
  std::string metrics;              // tornado / uncertainty: NAME,NAME,...
  int width = 0;                    // px; 0 = the figure's default
};

// Adds the options of the subcommand the command table created (commands/command.h) to `cmd`,
// bound to *args (which must outlive parsing).
void RegisterPlot(CLI::App* cmd, PlotArgs* args);
int RunPlot(const PlotArgs& args);

}  // namespace shipfit::tools

#endif  // SHIPFIT_TOOLS_COMMANDS_PLOT_H_
