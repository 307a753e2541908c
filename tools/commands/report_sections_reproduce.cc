// "How this report was made": command line, versions, input hashes, equivalent commands.
#include <sys/utsname.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>

#include <Eigen/Core>
#include <ceres/version.h>
#include <tinyxml2.h>

#include "commands/common.h"
#include "commands/report_context.h"
#include "shipfit/core/enum_table.h"
#include "shipfit/core/error.h"
#include "shipfit/core/file.h"
#include "shipfit/core/text.h"
#include "shipfit/version.h"

namespace shipfit::tools::report {

namespace fs = std::filesystem;

namespace {

std::string Fnv1a(const std::string& data) {
  std::uint64_t h = 1469598103934665603ULL;
  for (unsigned char ch : data) {
    h ^= ch;
    h *= 1099511628211ULL;
  }
  char buf[24];
  std::snprintf(buf, sizeof(buf), "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

std::string Quote(const std::string& s) {
  if (s.find_first_of(" \t\"'$`\\|&;<>()*?#") == std::string::npos && !s.empty()) return s;
  std::string q = "'";
  for (char ch : s) q += ch == '\'' ? std::string("'\\''") : std::string(1, ch);
  return q + "'";
}


// The `shipfit crossval` line of the study's <crossval>.
std::string CrossvalCommand(const Context& c, const std::string& ship, const std::string& set) {
  const StudyCrossval& a = *c.crossval->a;
  std::string cmd = "shipfit crossval --ship " + ship + set;
  for (std::size_t k : a.trials) cmd += " --trial " + Quote(c.study.trials[k].path);
  cmd += " --free " + Quote(a.setup.free) + " --folds " + a.folds + " --shooting " + a.setup.shooting +
         " --max-iterations " + std::to_string(a.max_iterations) + " --initial-state " +
         EnumToString(kInitialStateModeTable, a.initial_state);
  std::string horizons;
  for (double h : a.horizons) horizons += (horizons.empty() ? "" : ",") + FormatDouble(h);
  cmd += " --horizon " + horizons;
  if (a.setup.collinearity != FitSetupOptions().collinearity) cmd += " --collinearity " + FormatDouble(a.setup.collinearity);
  if (!a.setup.default_bounds) cmd += " --no-default-bounds";
  if (!a.setup.sigma.empty()) cmd += " --sigma " + Quote(a.setup.sigma);
  if (a.setup.prior_sigma > 0) cmd += " --prior-sigma " + FormatDouble(a.setup.prior_sigma);
  return cmd + " --report cv.json\n";
}

}  // namespace

std::string ReproduceSection(const Context& c) {
  std::string h = "<h2 id=\"reproduce\">How this report was made</h2>\n";
  h += "<h3>Command line</h3>\n<pre>" + Esc(CommandLine()) + "</pre>\n";
  std::error_code ec;
  h += "<p class=\"small\">Working directory <code>" + Esc(fs::current_path(ec).string()) + "</code>; generated " +
       Esc(c.generated_utc) + " in " +
       Num(std::chrono::duration<double>(std::chrono::steady_clock::now() - c.start).count(), 3) + " s.</p>\n";
  struct utsname u {};
  std::string os = uname(&u) == 0 ? std::string(u.sysname) + " " + u.release + " " + u.machine : "unknown";
  std::string debian;
  if (fs::is_regular_file("/etc/debian_version")) debian = Trim(ReadFile("/etc/debian_version"));
  html::Table versions({"component", "version"});
  versions.Row({"shipfit", "<b>" + std::string(SHIPFIT_VERSION_STRING) + "</b>"});
  versions.Row({"Ceres Solver", CERES_VERSION_STRING});
  versions.Row({"Eigen", std::to_string(EIGEN_WORLD_VERSION) + "." + std::to_string(EIGEN_MAJOR_VERSION) + "." +
                             std::to_string(EIGEN_MINOR_VERSION)});
  versions.Row({"tinyxml2", std::to_string(TINYXML2_MAJOR_VERSION) + "." + std::to_string(TINYXML2_MINOR_VERSION) + "." +
                                std::to_string(TINYXML2_PATCH_VERSION)});
  versions.Row({"compiler", Esc(__VERSION__)});
  versions.Row({"system", Esc(os) + (debian.empty() ? "" : ", Debian " + Esc(debian))});
  h += "<h3>Versions</h3>\n" + versions.Html();
  html::Table files({"input file", N("bytes"), "FNV-1a 64"});
  for (const std::string& f : c.study.input_files) {
    std::string content;
    try {
      content = ReadFile(f);
    } catch (const InputError&) {
    }
    files.Row({"<code>" + Esc(f) + "</code>", N(std::to_string(content.size())), "<code>" + Fnv1a(content) + "</code>"});
  }
  h += "<h3>Inputs</h3>\n" + files.Html();

  // Equivalent command lines of the library calls the report made.
  const std::string ship = Quote(c.study.ship_path + (c.study.ship_id.empty() ? "" : "#" + c.study.ship_id));
  const std::string set = " --set " + Quote(c.set().name);
  std::string cmds;
  for (const ManoeuvreResult& m : c.manoeuvres) {
    if (!m.m->run_file.empty()) continue;
    cmds += "shipfit simulate --ship " + ship + set + " --manoeuvre " + Quote(m.m->spec.text) + " --speed " +
            FormatDouble(m.u0) + " --tolerance 1e-8 --out " + Slug(m.m->spec.text) + ".csv --summary " +
            Slug(m.m->spec.text) + ".json\n";
  }
  if (c.study.fit) {
    const StudyFit& f = *c.study.fit;
    cmds += "shipfit fit --ship " + ship + set;
    for (std::size_t k : f.trials) cmds += " --trial " + Quote(c.study.trials[k].path);
    std::string free;
    for (const std::string& n : f.free) free += (free.empty() ? "" : ",") + n;
    cmds += " --free " + free + " --shooting " + f.shooting_text + " --max-iterations " + std::to_string(f.max_iterations);
    if (!f.sigma_text.empty()) cmds += " --sigma " + Quote(f.sigma_text);
    if (f.prior_sigma > 0) cmds += " --prior-sigma " + FormatDouble(f.prior_sigma);
    cmds += " --out tuned.xml --report fit.json\n";
  }
  for (std::size_t k = 0; k < c.study.trials.size(); ++k) {
    const StudyTrial& t = c.study.trials[k];
    cmds += "shipfit validate --ship " + ship + set + " --trial " + Quote(t.path) + " --manoeuvre " + Quote(t.spec.text) +
            "\n";
  }
  for (const SensitivityResult& r : c.sensitivities) {
    if (!r.computed) continue;
    std::string coefs, metrics;
    for (const std::string& n : r.a->coefficients) coefs += (coefs.empty() ? "" : ",") + n;
    for (const std::string& n : r.a->metrics) metrics += (metrics.empty() ? "" : ",") + n;
    cmds += "shipfit sensitivity --ship " + (r.a->fitted ? std::string("tuned.xml") : ship) + set + " --manoeuvre " +
            Quote(r.a->spec.text) + (coefs.empty() ? "" : " --coefficients " + coefs) +
            (metrics.empty() ? "" : " --metrics " + metrics) + " --summary sens.json\n";
  }
  for (const UncertaintyResult& r : c.uncertainties) {
    if (!r.computed) continue;
    std::string coefs;
    for (const std::string& n : r.a->coefficients) coefs += (coefs.empty() ? "" : ",") + n;
    cmds += "shipfit uncertainty --ship " + (r.a->fitted && !r.a->from_fit ? std::string("tuned.xml") : ship) + set +
            " --manoeuvre " + Quote(r.a->spec.text) +
            (r.a->from_fit ? " --from-fit fit.json" : " --sigma " + FormatDouble(r.a->sigma)) +
            (coefs.empty() ? "" : " --coefficients " + coefs) + " --samples " + std::to_string(r.a->samples) +
            " --seed " + std::to_string(r.a->seed) + " --summary uq.json\n";
  }
  if (c.crossval && c.crossval->computed) cmds += CrossvalCommand(c, ship, set);
  h += "<h3>Equivalent commands</h3>\n<p>The report calls the library directly; these commands compute the same "
       "results one by one (file names are examples).</p>\n<pre>" + Esc(cmds) + "</pre>\n";
  h += "<h3>Study file</h3>\n<pre>" + Esc(c.study.text) + "</pre>\n";
  return h;
}

}  // namespace shipfit::tools::report
