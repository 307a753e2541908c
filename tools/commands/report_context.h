// The pieces of `shipfit report` (tools/commands/report.h) shared by its files: the page's context
// (the study, its results from RunStudy, the figures and findings) and the sections. The
// computations are the library's (shipfit/workflows/study.h); these files only render HTML.
#ifndef SHIPFIT_TOOLS_COMMANDS_REPORT_CONTEXT_H_
#define SHIPFIT_TOOLS_COMMANDS_REPORT_CONTEXT_H_

#include <chrono>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "commands/report.h"
#include "commands/report_html.h"
#include "shipfit/core/json.h"
#include "shipfit/plotting/plots.h"
#include "shipfit/workflows/study.h"

namespace shipfit::tools::report {

using html::Cell;
using html::Esc;
using html::N;
using html::Num;

using ManoeuvreResult = StudyManoeuvreResult;
using TrialResult = StudyTrialResult;
using SensitivityResult = StudySensitivityResult;
using UncertaintyResult = StudyUncertaintyResult;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// Identifiability thresholds of the report (docs/report.md): |correlation| above kCorrelationLimit
// (as shipfit fit flags), a scaled-Jacobian condition number above kConditionLimit, a relative
// standard error above kRelativeErrorLimit.
constexpr double kCorrelationLimit = 0.95;
constexpr double kConditionLimit = 1e4;
constexpr double kRelativeErrorLimit = 0.2;
// U_SN = kCoverage * std, as shipfit validate.
constexpr double kCoverage = 2.0;
// Validation errors above this size (|S - D| / |D|) are listed among the findings.
constexpr double kLargeErrorPercent = 10.0;

// Colours of the series in every figure of the report.
inline const char* const kDatabaseColour = plot::palette::kBlue;
inline const char* const kFittedColour = plot::palette::kBluishGreen;
inline const char* const kTrialColour = plot::palette::kVermillion;

struct Finding {
  std::string kind;  // fail, warn, pass, info
  std::string html;
};

// The study, its results (the StudyResult base, filled by RunStudy) and what the page collects.
// Results point into `study`, so a Context is never copied or moved.
struct Context : StudyResult {
  Context() = default;
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;

  const ReportArgs* args = nullptr;
  Study study;
  html::Figures figures;
  std::vector<Finding> findings;
  std::chrono::steady_clock::time_point start;
  std::string generated_utc;

  const Ship& ship() const { return study.ship(); }
  const CoefficientSet& set() const { return study.set(); }
};

// ---- helpers (report_common.cc) -------------------------------------------------------------

// A number of a JSON object, NaN when absent.
double JNum(const Json& j, const std::string& key);
// "turn:35" -> "turn-35", "turn:-35" -> "turn-m35", "zigzag:10/10" -> "zigzag-10-10"; for ids.
std::string Slug(const std::string& text);
// A value with its unit for prose, e.g. "1029 m".
std::string WithUnit(double v, const std::string& unit, int significant = 4);
// A metric of the characteristics (the metric table's name, e.g. advance_m), NaN when not reached.
double Metric(const ManoeuvreCharacteristics& characteristics, const std::string& name);
// The IMO criterion of a metric, if any: its limit from the characteristics' criteria.
std::optional<double> ImoLimit(const ManoeuvreCharacteristics& characteristics, const std::string& metric,
                               std::string* rule);
// "tactical_diameter" -> "tactical diameter".
std::string CriterionLabel(const std::string& key);
// One finding per assessed IMO criterion of `characteristics`.
void ImoFindings(Context* c, const std::string& what, const ManoeuvreCharacteristics& characteristics,
                 const std::string& anchor);

// ---- sections --------------------------------------------------------------------------------

std::string Header(const Context& c);                // report_sections_ship.cc
std::string Toc(const Context& c);
std::string ShipSection(const Context& c);
std::string Glance(const Context& c);
std::string ManoeuvreSection(Context* c);             // report_sections_manoeuvres.cc
// Track or zigzag figure and the time histories of `series` (the first is the database run).
std::string ManoeuvreFigures(Context* c, const std::vector<plot::TrackSeries>& series, const ManoeuvreSpec& spec,
                             const ManoeuvreCharacteristics& characteristics, const std::string& id,
                             const std::string& what);
std::string ValidationSection(Context* c);            // report_sections_validation.cc
std::string FitSection(Context* c);                   // report_sections_fit.cc
std::string SensitivitySection(Context* c);           // report_sections_sensitivity.cc
std::string UncertaintySection(Context* c);           // report_sections_uncertainty.cc
std::string CrossvalSection(Context* c);               // report_sections_crossval.cc
std::string ReproduceSection(const Context& c);       // report_sections_reproduce.cc

}  // namespace shipfit::tools::report

#endif  // SHIPFIT_TOOLS_COMMANDS_REPORT_CONTEXT_H_
