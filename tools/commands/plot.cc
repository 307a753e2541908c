#include "commands/plot.h"

#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "commands/common.h"
#include "commands/output_guard.h"
#include "shipfit/analysis/manoeuvre_characteristics.h"
#include "shipfit/coefficients/database.h"
#include "shipfit/core/error.h"
#include "shipfit/core/file.h"
#include "shipfit/core/json.h"
#include "shipfit/core/text.h"
#include "shipfit/manoeuvres/manoeuvre.h"
#include "shipfit/plotting/plots.h"
#include "shipfit/prediction/trial_manoeuvre.h"
#include "shipfit/trials/trajectory.h"

namespace shipfit::tools {

namespace {

const std::vector<std::string> kKinds = {"trajectory", "history", "zigzag", "residuals", "tornado", "uncertainty"};

std::string FileName(const std::string& path) { return std::filesystem::path(path).filename().string(); }

void RequireFile(const std::string& path, const std::string& option) {
  if (path.empty()) throw InputError(option + " is required for this kind of plot");
  if (!std::filesystem::is_regular_file(path)) throw InputError(option + ": " + path + ": no such file");
}

// --kind tornado | uncertainty: the figure of an analysis' JSON (SENS.json, UQ.json).
int PlotAnalysis(const PlotArgs& args, const std::string& kind) {
  const std::string& file = kind == "tornado" ? args.sensitivity : args.uncertainty;
  RequireFile(file, kind == "tornado" ? "--sensitivity" : "--uncertainty");
  const Json data = Json::Read(file);
  plot::Figure fig(10, 10);
  if (kind == "tornado") {
    plot::TornadoPlotOptions o;
    o.metrics = SplitNames(args.metrics);
    const std::string manoeuvre =
        data["manoeuvre"].type() == Json::Type::kString ? data["manoeuvre"].AsString() : std::string("the manoeuvre");
    o.title = args.title.empty() ? "Sensitivity of " + manoeuvre + " to \xC2\xB1" "10 % of each coefficient"
                                 : args.title;
    o.subtitle = FileName(file);
    if (args.width > 0) o.width = args.width;
    fig = plot::TornadoPlot(data, o);
  } else {
    plot::IntervalPlotOptions o;
    o.metrics = SplitNames(args.metrics);
    o.title = args.title.empty() ? "Monte-Carlo uncertainty of the characteristics" : args.title;
    o.subtitle = FileName(file) + (data["samples"].type() == Json::Type::kNumber
                                       ? ", " + FormatDouble(data["samples"].AsNumber()) + " samples"
                                       : std::string());
    if (args.width > 0) o.width = args.width;
    fig = plot::IntervalPlot(data, o);
  }
  WriteFileAtomically(args.out, fig.ToSvg("plot-" + kind));
  std::printf("wrote %s (%s)\n", args.out.c_str(), kind.c_str());
  return EXIT_SUCCESS;
}

// The ship's length, beam, approach speed and name for a run: --length/--beam, else --ship's
// particulars, else the run's comments ("# L_m:", "# U0_mps:") and first u.
struct RunScale {
  double length = 0.0;
  double beam = 0.0;
  double u0 = 0.0;
  std::string ship_name;
};

RunScale ScaleOf(const PlotArgs& args, const Trajectory& run) {
  RunScale scale;
  scale.length = args.length;
  scale.beam = args.beam;
  scale.ship_name = run.Comment("ship");
  if (!args.ship.empty()) {
    const ShipReference ref = ParseShipReference(args.ship);
    const Database db = ReadDatabase(ref.file);
    const Ship& ship = db.FindShip(ref.id);
    if (scale.length <= 0) scale.length = ship.Get("L").value_or(0.0);
    if (scale.beam <= 0) scale.beam = ship.Get("B").value_or(0.0);
    scale.u0 = ship.Get("U0").value_or(0.0);
    if (scale.ship_name.empty()) scale.ship_name = ship.name.empty() ? ship.id : ship.name;
  }
  double parsed = 0.0;
  if (scale.length <= 0 && ParseDouble(run.Comment("L_m"), &parsed) && parsed > 0) scale.length = parsed;
  if (ParseDouble(run.Comment("U0_mps"), &parsed) && parsed > 0) scale.u0 = parsed;
  if (!(scale.u0 > 0) && run.Has(Channel::kU)) scale.u0 = run[Channel::kU].front();
  if (!(scale.u0 > 0)) scale.u0 = 1.0;  // only the speed ratios use it; they are not drawn
  return scale;
}

// The longest record a figure draws: its time axis, outlines and characteristics take time in
// proportion to the span (a last time of 1e12 s took minutes).
constexpr double kMaxPlotSpan = 1e7;

// A run or trial to draw (ReadTrajectoryCsv), its span at most kMaxPlotSpan.
Trajectory ReadDrawn(const std::string& path, const std::string& option) {
  RequireFile(path, option);
  Trajectory record = ReadTrajectoryCsv(path);
  const double span = record.t.back() - record.t.front();
  if (span > kMaxPlotSpan) {
    throw InputError(path + ": " + option + ": the record spans " + FormatDouble(span) + " s (t_s " +
                     FormatDouble(record.t.front()) + " to " + FormatDouble(record.t.back()) +
                     "); a plot draws at most 1e7 s: cut the record (shipfit import --from/--to)");
  }
  return record;
}

}  // namespace

void RegisterPlot(CLI::App* cmd, PlotArgs* args) {
  cmd->add_option("--run", args->run, "Run CSV (shipfit simulate) or any trajectory CSV");
  TrialOptions trial;
  trial.help = "Measured trial CSV to overlay (repeatable); residuals: measured - run";
  trial.required = false;
  trial.must_exist = false;  // the reader's InputError names a missing file
  RegisterTrialOption(cmd, &args->trials, trial);
  cmd->add_option("--kind", args->kind, "trajectory | history | zigzag | residuals | tornado | uncertainty "
                                        "(default: zigzag for a zigzag run, else trajectory)")
      ->check(CLI::IsMember(kKinds));
  cmd->add_option("--manoeuvre", args->manoeuvre, "The run's manoeuvre (default: its '# manoeuvre:' comment)");
  ShipOptions ship;
  ship.required = false;
  ship.ship_help = "Database FILE[#ID] for L, B and U0 when the run does not say";
  ship.set_help = "";
  ship.drift_correction = false;
  RegisterShipOptions(cmd, args, ship);
  cmd->add_option("--length", args->length, "Length L in m for the outline and the characteristics")
      ->check(CLI::Range(0.01, 10000.0));
  cmd->add_option("--beam", args->beam, "Beam B in m for the outline (default: the ship's B, else L/7)")
      ->check(CLI::Range(0.01, 1000.0));
  cmd->add_option("--outline-interval", args->outline_interval, "Seconds between ship outlines (default: automatic)")
      ->check(CLI::Range(0.001, 1e9));
  cmd->add_option("--label", args->label, "Legend label of the run (default: its file name)");
  cmd->add_option("--title", args->title, "Figure title");
  cmd->add_option("--sensitivity", args->sensitivity, "SENS.json of shipfit sensitivity (--kind tornado)");
  cmd->add_option("--uncertainty", args->uncertainty, "UQ.json of shipfit uncertainty (--kind uncertainty)");
  cmd->add_option("--metrics", args->metrics, "Metrics of the tornado or uncertainty plot, NAME,NAME,...");
  cmd->add_option("--width", args->width, "Figure width in px")->check(CLI::Range(100, 20000));
  RegisterOutOption(cmd, args, "SVG file to write", /*required=*/true);
  cmd->footer(
      "Example:\n  shipfit simulate --ship coefficients/mariner.xml --manoeuvre turn:35 --out turn35.csv\n"
      "  shipfit plot --run turn35.csv --trial trials/mariner/turn35.csv --out turn35.svg\n"
      "  shipfit plot --run turn35.csv --kind history --out turn35-history.svg\n"
      "  shipfit plot --kind tornado --sensitivity sens.json --metrics tactical_diameter_m --out tornado.svg\n"
      "Formats and pictures: docs/plots.md.");
}

int RunPlot(const PlotArgs& args) {
  // ---- everything is read and checked before anything is drawn --------------------------------
  std::string kind = args.kind;
  std::vector<std::string> inputs = {args.run, args.sensitivity, args.uncertainty, args.ship};
  inputs.insert(inputs.end(), args.trials.begin(), args.trials.end());
  CheckOutputs(inputs, {{"--out", args.out}});
  if (kind == "tornado" || kind == "uncertainty") return PlotAnalysis(args, kind);

  const Trajectory run = ReadDrawn(args.run, "--run");
  constexpr double kMaxOutlines = 1000;
  if (args.outline_interval > 0 && (run.t.back() - run.t.front()) / args.outline_interval > kMaxOutlines) {
    throw InputError("--outline-interval " + FormatDouble(args.outline_interval) + " s would draw more than 1000 outlines over " +
                     FormatDouble(run.t.back() - run.t.front()) + " s of " + args.run + "; give at least " +
                     FormatDouble((run.t.back() - run.t.front()) / kMaxOutlines) + " s");
  }
  std::vector<Trajectory> trials;
  for (const std::string& f : args.trials) trials.push_back(ReadDrawn(f, "--trial"));
  const std::string spec_text =
      !args.manoeuvre.empty() ? args.manoeuvre : ManoeuvreOfTrial(run, ManoeuvreLookup::kCommentText).text;
  std::optional<ManoeuvreSpec> spec;
  if (!spec_text.empty()) spec = ManoeuvreSpec::Parse(spec_text);
  const ManoeuvreFigure figure = spec ? TraitsOf(spec->type).figure : ManoeuvreFigure::kNone;
  if (kind.empty()) kind = figure == ManoeuvreFigure::kZigzag ? "zigzag" : "trajectory";

  const RunScale scale = ScaleOf(args, run);
  const double length = scale.length, beam = scale.beam, u0 = scale.u0;
  const std::string& ship_name = scale.ship_name;

  if ((kind == "trajectory" || kind == "zigzag") && !(length > 0)) {
    throw InputError(args.run + ": the ship length is unknown (no '# L_m:' comment): give --ship FILE or --length L");
  }
  if (kind == "zigzag" && figure != ManoeuvreFigure::kZigzag) {
    throw InputError(args.run + ": --kind zigzag needs a zigzag run (its manoeuvre is '" + spec_text +
                     "'; give --manoeuvre zigzag:A/B)");
  }
  if (kind == "trajectory" && (!run.Has(Channel::kX) || !run.Has(Channel::kY))) {
    throw InputError(args.run + ": a trajectory plot needs the x_m and y_m columns");
  }
  if (kind == "residuals" && trials.empty()) throw InputError("--kind residuals needs at least one --trial");
  ManoeuvreCharacteristics characteristics;
  std::string text;
  const bool want_characteristics =
      spec && length > 0 && kind != "residuals" && TraitsOf(spec->type).has_characteristics;
  if (want_characteristics) characteristics = ComputeCharacteristics(run, *spec, length, u0, &text);

  const std::string run_label = args.label.empty() ? FileName(args.run) : args.label;
  std::vector<plot::TrackSeries> series;
  series.push_back({run_label, &run, false, ""});
  for (std::size_t i = 0; i < trials.size(); ++i) series.push_back({FileName(args.trials[i]), &trials[i], true, ""});
  std::string title = args.title;
  if (title.empty()) {
    title = (ship_name.empty() ? std::string() : ship_name + ": ") + (spec ? spec->Describe() : FileName(args.run));
  }
  std::string subtitle = "run " + args.run;
  for (const std::string& f : args.trials) subtitle += ", trial " + f;

  plot::Figure fig(10, 10);
  if (kind == "trajectory") {
    plot::TrajectoryPlotOptions o;
    o.title = title, o.subtitle = subtitle;
    o.ship = plot::ShipOutline{length, beam};
    o.outline_interval_s = args.outline_interval;
    o.characteristics = want_characteristics ? &characteristics : nullptr;
    if (args.width > 0) o.width = args.width, o.height = args.width * 9 / 10;
    fig = plot::TrajectoryPlot(series, o);
  } else if (kind == "history") {
    plot::HistoryPlotOptions o;
    o.title = title + ": time histories", o.subtitle = subtitle;
    o.characteristics = want_characteristics ? &characteristics : nullptr;
    if (args.width > 0) o.width = args.width;
    fig = plot::HistoryPlot(series, o);
  } else if (kind == "zigzag") {
    plot::ZigzagPlotOptions o;
    o.title = title, o.subtitle = subtitle;
    o.characteristics = &characteristics;
    if (args.width > 0) o.width = args.width;
    fig = plot::ZigzagPlot(series, o);
  } else {  // residuals
    std::vector<plot::ResidualSeries> rs;
    for (std::size_t i = 0; i < trials.size(); ++i) rs.push_back({FileName(args.trials[i]), &trials[i], &run, ""});
    plot::ResidualPlotOptions o;
    o.title = args.title.empty() ? "Residuals: measured \xE2\x88\x92 " + run_label : args.title;
    o.subtitle = subtitle;
    if (args.width > 0) o.width = args.width;
    fig = plot::ResidualPlot(rs, o);
  }
  WriteFileAtomically(args.out, fig.ToSvg("plot-" + kind));
  std::printf("wrote %s (%s of %s%s)\n", args.out.c_str(), kind.c_str(), args.run.c_str(),
              trials.empty() ? "" : (", " + std::to_string(trials.size()) + " trial(s)").c_str());
  if (kind == "trajectory" && !(beam > 0)) {
    std::printf("note: B = L/7 = %.2f m assumed for the outline (give --beam or a ship with particular B)\n",
                length / plot::kAssumedLengthBeamRatio);
  }
  return EXIT_SUCCESS;
}

}  // namespace shipfit::tools
