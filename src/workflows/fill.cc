#include "shipfit/workflows/fill.h"

#include "shipfit/core/error.h"
#include "shipfit/core/text.h"

namespace shipfit {

FillOptions ParseFillOptions(const FillTextOptions& text) {
  FillOptions options;
  options.method.reset();  // the set's family chooses
  if (!text.method.empty()) {
    FillMethod method = FillMethod::kClarke1983;
    if (!EnumFromString(kFillMethodTable, text.method, &method)) throw InputError("--method '" + text.method + "'");
    options.method = method;
  }
  if (!EnumFromString(kLiftSlopeFormulaTable, text.lift_slope, &options.lift_slope)) {
    throw InputError("--lift-slope '" + text.lift_slope + "': expected " +
                     JoinNames(EnumNames(kLiftSlopeFormulaTable)));
  }
  if (!EnumFromString(kMmgNonlinearHullTable, text.mmg_nonlinear, &options.mmg_nonlinear)) {
    throw InputError("--mmg-nonlinear '" + text.mmg_nonlinear + "': expected " +
                     JoinNames(EnumNames(kMmgNonlinearHullTable)));
  }
  options.set_name = text.set;
  if (!text.only.empty()) {
    for (const std::string& part : Split(text.only, ',')) {
      const std::string name = Trim(part);
      if (name.empty()) throw InputError("--only '" + text.only + "': empty name");
      options.only.push_back(name);
    }
  }
  std::string why;
  if (!options.IsValid(&why)) throw InputError("--only: " + why);
  return options;
}

void RunFillWorkflow(const Database& database, const std::string& ship_id, const FillOptions& options,
                     FillWorkflowResult* result) {
  *result = FillWorkflowResult();
  result->database = database;
  Ship& ship = result->database.FindShip(ship_id);
  FillShip(options, &ship, &result->summary);
  result->report = result->summary.FullReport();
  result->document = ToJson(result->summary);
}

Json ToJson(const FillSummary& summary) {
  const auto names = [](const std::vector<std::string>& list) {
    Json array = Json::Array();
    for (const std::string& name : list) array.Push(name);
    return array;
  };
  Json filled = Json::Array();
  for (const FilledValue& value : summary.filled) {
    Json entry = Json::Object();
    entry.Set("name", value.name).Set("particular", value.particular).Set("value", value.quantity.value);
    entry.Set("text", value.quantity.text).Set("source", value.source).Set("note", value.note);
    filled.Push(entry);
  }
  Json document = Json::Object();
  document.Set("method", EnumToString(kFillMethodTable, summary.method)).Set("ship", summary.ship_id);
  document.Set("set", summary.set_name).Set("created_set", summary.created_set).Set("filled", filled);
  document.Set("kept", names(summary.kept)).Set("not_requested", names(summary.not_requested));
  document.Set("still_missing", names(summary.still_missing)).Set("warnings", names(summary.warnings));
  document.Set("notes", names(summary.notes));
  return document;
}

}  // namespace shipfit
