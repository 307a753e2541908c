// The typed characteristics of any manoeuvre (one optional part per kind), the metric name table and
// the JSON edge (docs/characteristics.md §6).
//
// Inside the library characteristics are typed: ComputeCharacteristics() (analysis module) returns a
// ManoeuvreCharacteristics and every consumer reads its fields. The metrics that validation,
// sensitivity, uncertainty, the plots and the --metric(s) options name come from the metric table of
// the kind: one row per numeric value of the characteristics JSON, in the JSON's key order, with its
// unit and its accessor. A list (overshoots_deg) is one row whose entries are named name_1, name_2, ...
// JSON is written only at the edges (RUN.json, PRED.json, Python dicts) with ToJson().
//
//   ManoeuvreCharacteristics c = ComputeCharacteristics(run, spec, L, U0, &text);
//   double advance = *c.turning->advance;                        // a turning circle's part
//   std::map<std::string, double> m = NumericMetrics(c);         // {"advance_m": ..., "t90_s": ...}
//   std::optional<double> os1 = FindMetric(c, "overshoots_deg_1");
//   Json j = ToJson(c);                                          // the RUN.json keys
//
// Common mistakes: reading a part the kind does not have (c.turning of a zigzag is nullopt); expecting
// a metric not reached in NumericMetrics (it is absent there, and present in Metrics() without value).
#ifndef SHIPFIT_CHARACTERISTICS_CHARACTERISTICS_H_
#define SHIPFIT_CHARACTERISTICS_CHARACTERISTICS_H_

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "shipfit/characteristics/imo.h"
#include "shipfit/characteristics/pullout.h"
#include "shipfit/characteristics/stopping.h"
#include "shipfit/characteristics/turning.h"
#include "shipfit/characteristics/zigzag.h"
#include "shipfit/core/json.h"

namespace shipfit {

// One step of a direct spiral: the steady yaw rate at the end of the step.
struct SpiralStep {
  double rudder_deg = 0.0;
  double r_degps = 0.0;  // [deg/s]
  double r_prime = 0.0;  // r L / V
};

// The r-delta curve of a spiral and its hysteresis loop (standards.md §5).
struct SpiralCharacteristics {
  double hold_s = 0.0;             // [s] each step's duration
  std::vector<SpiralStep> steps;   // the steps the record reaches
  bool complete = false;           // every step reached: the loop below is defined
  double loop_width_deg = 0.0;     // rudder range where the two legs' yaw rates differ in sign
  double loop_height_r_prime = 0.0;  // largest difference of r' between the legs
};

// A rudder table has no standard characteristics: its duration and heading change.
struct RudderTableCharacteristics {
  double duration = 0.0;                       // [s]
  std::optional<double> final_heading_change;  // [rad] psi(end) - psi(start); nullopt without psi
};

enum class CharacteristicsKind { kTurning, kZigzag, kPullOut, kSpiral, kStopping, kRudderTable };

// The characteristics of one manoeuvre: exactly one part is set (the kind's), or none (empty: not
// computed; ToJson() gives null, Metrics() nothing).
struct ManoeuvreCharacteristics {
  std::optional<TurningCharacteristics> turning;
  std::optional<ZigzagCharacteristics> zigzag;
  std::optional<PullOutCharacteristics> pull_out;
  std::optional<SpiralCharacteristics> spiral;
  std::optional<StoppingCharacteristics> stopping;
  std::optional<RudderTableCharacteristics> rudder_table;

  bool empty() const;
  // @pre exactly one part is set (checked: aborts otherwise).
  CharacteristicsKind kind() const;
  // Whether the kind has IMO criteria (turning, zigzag, stopping: ToJson() writes "imo"), even when
  // none applies (a 15/15 zigzag).
  bool has_imo() const;
  // The IMO criteria of the kind (turning, zigzag, stopping); empty for the others.
  const std::vector<CriterionCheck>& imo() const;
  // The criterion with this key ("advance", "first_overshoot"), or nullptr.
  const CriterionCheck* FindCriterion(const std::string& key) const;
  // Why a quantity is missing, what was assumed (empty for spirals and rudder tables).
  const std::vector<std::string>& notes() const;
  // psi0 [rad] of turning, zigzag and stopping; nullopt for the others.
  std::optional<double> approach_heading() const;
  // The first execute [s, record clock] of turning circles and zigzags; nullopt for the others.
  std::optional<double> execute_time() const;
};

// ---- the metric table ---------------------------------------------------------------------------

// One row: a numeric value of the kind's characteristics JSON (scalar, or a list of numbers).
struct MetricDefinition {
  const char* name;  // the JSON key; a list's entries are name_1, name_2, ...
  const char* unit;  // "m", "s", "deg", "deg/s", "L", "%", "" (dimensionless)
  // Exactly one of the two accessors is set: value (a scalar, nullopt when not reached) or values
  // (a list, nullopt when not reached at all).
  std::optional<double> (*value)(const ManoeuvreCharacteristics&);
  std::optional<std::vector<double>> (*values)(const ManoeuvreCharacteristics&);
};

// The rows of a kind, in the JSON's key order. Every numeric (or null) value of ToJson() has a row.
const std::vector<MetricDefinition>& MetricTable(CharacteristicsKind kind);

// "turning circles", "zigzags", "pull-outs", "spirals", "stopping manoeuvres", "rudder tables".
const char* KindPluralName(CharacteristicsKind kind);

// Every metric the characteristics define, in table order, lists flattened to name_1, name_2, ...
// A value not reached has no value; a list not reached at all is one entry under its own name.
struct MetricValue {
  std::string name;
  std::string unit;
  std::optional<double> value;
};
std::vector<MetricValue> Metrics(const ManoeuvreCharacteristics& characteristics);

// The metrics with a value (name -> value), e.g. advance_m, overshoots_deg_1; values not reached are absent.
std::map<std::string, double> NumericMetrics(const ManoeuvreCharacteristics& characteristics);
// The names of NumericMetrics() in table order.
std::vector<std::string> ReportedMetricNames(const ManoeuvreCharacteristics& characteristics);
// Every name of Metrics(), reached or not, in table order.
std::vector<std::string> DefinedMetricNames(const ManoeuvreCharacteristics& characteristics);
// The value of a metric (name_k for a list entry), nullopt when not defined or not reached.
std::optional<double> FindMetric(const ManoeuvreCharacteristics& characteristics, const std::string& name);
// Whether the kind has the metric `name` (a row's name, or an entry name_k of a list row).
bool KindDefinesMetric(CharacteristicsKind kind, const std::string& name);

// ---- JSON at the edges ---------------------------------------------------------------------------

// The keys of docs/characteristics.md §6 of the part that is set; null when empty.
Json ToJson(const ManoeuvreCharacteristics& characteristics);
// {"hold_s", "steps": [{"rudder_deg", "r_degps", "r_prime"}], "loop_width_deg", "loop_height_r_prime"}
// (or "note" when the record ends before the spiral is complete).
Json ToJson(const SpiralCharacteristics& spiral);
// {"duration_s", "final_heading_change_deg"} (the latter only with a heading).
Json ToJson(const RudderTableCharacteristics& table);

}  // namespace shipfit

#endif  // SHIPFIT_CHARACTERISTICS_CHARACTERISTICS_H_
