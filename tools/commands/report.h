// `shipfit report`: runs a study (shipfit/workflows/study.h, docs/report.md) and writes one
// self-contained HTML report: ship and coefficients with provenance, manoeuvre characteristics
// and IMO compliance, validation against trials, the fit before/after, identifiability warnings,
// sensitivity ranking, Monte-Carlo uncertainty, and the command line and versions that made it.
//
//   shipfit report --study trials/mariner-study.xml --out report.html
//
// The study is read and checked completely (files, manoeuvres, coefficient and metric names)
// before any long computation starts; bad input prints "shipfit report: error: STUDY.xml:LINE:
// <element>: ...", writes nothing and returns EXIT_FAILURE. The report calls the library directly
// (simulation, identification, sensitivity, uncertainty) and embeds inline SVG figures; it loads
// nothing from the network (a Content-Security-Policy forbids it) and prints on A4.
#ifndef SHIPFIT_TOOLS_COMMANDS_REPORT_H_
#define SHIPFIT_TOOLS_COMMANDS_REPORT_H_

#include <string>

#include <CLI/CLI.hpp>

#include "commands/options.h"

namespace shipfit::tools {

// out: REPORT.html; default: the study's file name with .html, in the working directory.
struct ReportArgs : OutputArgs {
  std::string study;   // STUDY.xml
  bool quiet = false;  // no progress on stderr
};

// Adds the options of the subcommand the command table created (commands/command.h) to `cmd`,
// bound to *args (which must outlive parsing).
void RegisterReport(CLI::App* cmd, ReportArgs* args);
int RunReport(const ReportArgs& args);

}  // namespace shipfit::tools

#endif  // SHIPFIT_TOOLS_COMMANDS_REPORT_H_
