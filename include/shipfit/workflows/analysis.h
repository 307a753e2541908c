// The analyses' documents: SENS.json of `shipfit sensitivity`, UQ.json of `shipfit uncertainty`
// and the shorter SENS.json-like / UQ.json-like objects the study report keeps, built in one place
// so that the CLI, the report and the Python package write the same keys and numbers.
//
//   SensitivitySummary summary;
//   ComputeSensitivity(model, spec, options, &summary);
//   const Json sens = SensitivityDocument(ship, set, spec, options, summary, command_line);
//   WriteFileAtomically("sens.json", sens.Dump());
//
//   UncertaintyDocumentOptions doc;
//   doc.command = command_line;
//   doc.sigma = 0.05;                 // or doc.from_fit = "fit.json"
//   const Json uq = UncertaintyDocument(model, ship, set, spec, distribution, options, summary, doc);
//
// The documents describe their inputs (ship, set, manoeuvre, method) besides the results; every
// value of a coefficient is in the set's stored convention (docs/sensitivity_uncertainty.md).
#ifndef SHIPFIT_WORKFLOWS_ANALYSIS_H_
#define SHIPFIT_WORKFLOWS_ANALYSIS_H_

#include <cstdint>
#include <string>

#include "shipfit/analysis/sensitivity.h"
#include "shipfit/analysis/uncertainty.h"
#include "shipfit/coefficients/database.h"
#include "shipfit/core/json.h"
#include "shipfit/identification/identify.h"
#include "shipfit/manoeuvres/manoeuvre.h"
#include "shipfit/models/model.h"

namespace shipfit {

// ---- sensitivity ------------------------------------------------------------------------------

// SENS.json: shipfit_version, command, ship, set, manoeuvre, method, simulations, failed_simulations,
// time_s, base, coefficients, elasticities (coefficient, metric, value, elasticity, minus10, plus10,
// rank, coefficient_value, step, derivative, secant_elasticity, note), base_characteristics, notes.
// `options` are the ones ComputeSensitivity() ran with; `command` is the "command" value.
Json SensitivityDocument(const Ship& ship, const CoefficientSet& set, const ManoeuvreSpec& manoeuvre,
                         const SensitivityOptions& options, const SensitivitySummary& summary,
                         const std::string& command);

// SENS.csv: "coefficient,metric,value,elasticity,minus10,plus10,rank" and one row per entry (an
// empty field is a value that is not available).
std::string SensitivityCsv(const SensitivitySummary& summary);

// The study report's SENS.json-like object: manoeuvre, tornado_fraction and elasticities
// (coefficient, metric, value, elasticity, minus10, plus10, rank, coefficient_value, note). A
// reused SENS.json has the same keys, so the report reads both alike.
Json SensitivityStudyJson(const ManoeuvreSpec& manoeuvre, const SensitivitySummary& summary);

// ---- uncertainty ------------------------------------------------------------------------------

struct UncertaintyDocumentOptions {
  std::string command;   // "command" value (the command line; "" = empty)
  std::string from_fit;  // the FIT.json the distribution came from: "from_fit" key ("" = sigma)
  double sigma = 0.0;    // the relative sigma: "sigma" key when from_fit is empty
};

// UQ.json: shipfit_version, command, ship, set, manoeuvre, source, from_fit | sigma, samples, failed,
// seed, threads, integrator, tolerance, duration, quantiles, convention, coefficients (name, mean in
// the stored convention, std), metrics (see UncertaintyMetricsJson), failures, notes, time_s.
// `model` gives the convention signs of the distribution's (internal) means.
Json UncertaintyDocument(const Model& model, const Ship& ship, const CoefficientSet& set,
                         const ManoeuvreSpec& manoeuvre, const CoefficientDistribution& distribution,
                         const UncertaintyOptions& options, const UncertaintySummary& summary,
                         const UncertaintyDocumentOptions& document);

// UQ.json "metrics": per characteristic {nominal, mean, std, q025, q975, min, max}, in the
// summary's order.
Json UncertaintyMetricsJson(const UncertaintySummary& summary);

// The study report's UQ.json-like object: manoeuvre, samples, failed, metrics. A reused UQ.json has
// the same keys.
Json UncertaintyStudyJson(const ManoeuvreSpec& manoeuvre, const UncertaintySummary& summary);

// The fit's covariance (scaled by the residual variance) as a coefficient distribution around the
// fitted values, in the internal convention and ordered by model index as PropagateUncertainty()
// wants: the study's <uncertainty from="fit">. Needs summary.covariance_ok (else the covariance is
// that of a failed computation).
CoefficientDistribution FitCovarianceDistribution(const IdentificationSummary& summary);

// The seed as UQ.json writes it: a number below 10^12 (JSON numbers carry 12 significant digits),
// else text, so that the run can be repeated exactly.
Json SeedJson(std::uint64_t seed);

}  // namespace shipfit

#endif  // SHIPFIT_WORKFLOWS_ANALYSIS_H_
