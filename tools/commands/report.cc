// `shipfit report`: the arguments, the study run by the library (RunStudy) and the page's
// assembly; the sections are rendered in report_sections_*.cc.
#include "commands/report.h"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>

#include "commands/options.h"
#include "commands/output_guard.h"
#include "commands/report_context.h"
#include "shipfit/core/error.h"
#include "shipfit/core/file.h"
#include "shipfit/version.h"

namespace shipfit::tools {

namespace fs = std::filesystem;

namespace {

void Progress(const report::Context& c, const std::string& what) {
  if (c.args->quiet) return;
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - c.start).count();
  std::fprintf(stderr, "report [%6.2f s] %s\n", s, what.c_str());
}

std::string UtcNow() {
  const std::time_t now = std::time(nullptr);
  char buf[40];
  std::strftime(buf, sizeof(buf), "%Y-%m-%d %H:%M:%S UTC", std::gmtime(&now));
  return buf;
}

// The whole page: every section, then the footer.
std::string PageHtml(report::Context* c) {
  using namespace report;  // NOLINT: the sections
  std::string body;
  const std::string ship = ShipSection(*c);
  const std::string manoeuvres = ManoeuvreSection(c);
  const std::string validation = ValidationSection(c);
  const std::string fit = FitSection(c);
  const std::string sensitivity = SensitivitySection(c);
  const std::string uncertainty = UncertaintySection(c);
  const std::string crossval = CrossvalSection(c);
  const std::string reproduce = ReproduceSection(*c);
  // The glance comes first but sums up the findings the sections collected.
  body += Header(*c) + Toc(*c) + Glance(*c) + ship + manoeuvres + validation + fit + sensitivity + uncertainty +
          crossval + reproduce;
  body += "<footer>shipfit " + std::string(SHIPFIT_VERSION_STRING) + " &middot; " +
          std::to_string(c->figures.ids().size()) +
          " figures &middot; self-contained: nothing is loaded from the network or from other files.</footer>\n";
  return html::Page(c->study.title, body);
}

}  // namespace

void RegisterReport(CLI::App* cmd, ReportArgs* args) {
  cmd->add_option("--study", args->study, "Study XML (docs/report.md)")->required();
  RegisterOutOption(cmd, args, "HTML report to write (default: the study's name with .html, here)", false);
  cmd->add_flag("--quiet", args->quiet, "No progress on stderr");
  cmd->footer(
      "Example:\n  shipfit report --study trials/mariner-study.xml --out report.html\n"
      "The study format and the report's sections: docs/report.md.");
}

int RunReport(const ReportArgs& args) {
  report::Context c;
  c.args = &args;
  c.start = std::chrono::steady_clock::now();
  c.generated_utc = UtcNow();
  const std::string out = !args.out.empty() ? args.out : fs::path(args.study).stem().string() + ".html";
  {
    const fs::path parent = fs::path(out).parent_path();
    if (!parent.empty() && !fs::is_directory(parent)) throw InputError("--out " + out + ": no such folder " + parent.string());
  }

  // ---- everything is read and checked before the long computations -----------------------------
  c.study = ReadStudy(args.study);
  {
    std::vector<std::string> inputs = c.study.input_files;
    inputs.push_back(args.study);
    CheckOutputs(inputs, {{"--out", out}});  // never over the study or a file it reads
  }
  Progress(c, "read " + args.study + ": " + std::to_string(c.study.manoeuvres.size()) + " manoeuvres, " +
                  std::to_string(c.study.trials.size()) + " trials" + (c.study.fit ? ", a fit" : "") + ", " +
                  std::to_string(c.study.sensitivities.size()) + " sensitivity and " +
                  std::to_string(c.study.uncertainties.size()) + " uncertainty analyses");

  // ---- computations (checks first, then the long runs) ------------------------------------------
  StudyOptions options;
  options.threads = c.study.threads;
  options.progress = [&c](const std::string& line) { Progress(c, line); };
  RunStudy(c.study, options, &c);

  // ---- the page -------------------------------------------------------------------------------
  const std::string page = PageHtml(&c);
  WriteFileAtomically(out, page);
  Progress(c, "wrote " + out);
  int fails = 0, warns = 0;
  for (const report::Finding& f : c.findings) fails += f.kind == "fail", warns += f.kind == "warn";
  std::printf("%s: %zu figures, %d failed criteria, %d warnings -> %s (%.1f kB)\n", c.study.title.c_str(),
              c.figures.ids().size(), fails, warns, out.c_str(), page.size() / 1024.0);
  return EXIT_SUCCESS;
}

}  // namespace shipfit::tools
