// The fill workflow: what `shipfit fill` computes beyond its argument handling (docs/filling.md),
// shared with the Python package.
//
//   FillWorkflowResult filled;
//   RunFillWorkflow(database, "example-bare", ParseFillOptions(fill_text), &filled);
//   filled.database;  // the input database with the ship filled (nothing written to disk)
//   filled.document;  // what was filled, kept and is still missing, as JSON
#ifndef SHIPFIT_WORKFLOWS_FILL_H_
#define SHIPFIT_WORKFLOWS_FILL_H_

#include <string>

#include "shipfit/coefficients/database.h"
#include "shipfit/core/json.h"
#include "shipfit/estimation/fill.h"

namespace shipfit {

// The settings as text, exactly as `shipfit fill` takes them.
struct FillTextOptions {
  std::string method;                        // clarke1983 | mmg; "" = the set's family chooses
  std::string only;                          // NAME,NAME,...; "" = everything the method fills
  std::string set;                           // "" = the first set, or a new one
  std::string lift_slope = "helmbold";       // helmbold | prandtl
  std::string mmg_nonlinear = "kijima1990";  // kijima1990 | yoshimura2012
};

// @throws InputError naming the option ("--method 'x'", "--only 'a,,b': empty name", "--only: ...").
FillOptions ParseFillOptions(const FillTextOptions& text);

struct FillWorkflowResult {
  FillSummary summary;
  Database database;   // the input database with the ship filled
  std::string report;  // summary.FullReport(), what `shipfit fill` prints
  Json document;       // ToJson(summary)
};

// Fills ship `ship_id` ("" = the first ship) of a copy of `database`. Nothing is written to disk.
// @throws InputError as FindShip() and FillShip().
void RunFillWorkflow(const Database& database, const std::string& ship_id, const FillOptions& options,
                     FillWorkflowResult* result);

// {"method", "ship", "set", "created_set", "filled": [{"name", "particular", "value", "text",
// "source", "note"}], "kept", "not_requested", "still_missing", "warnings", "notes"}.
Json ToJson(const FillSummary& summary);

}  // namespace shipfit

#endif  // SHIPFIT_WORKFLOWS_FILL_H_
