// Manoeuvre characteristics of a trajectory for a manoeuvre spec: the one code path that serves
// simulated runs and measured trials alike (standards.md). Turning circles, zigzags and pull-outs
// go through the characteristics module; a spiral reports the steady yaw rate of each step.
//
//   std::string text;
//   Json j = ComputeCharacteristics(run, ManoeuvreSpec::Parse("turn:35"), 160.93, 7.7175, &text);
//   double advance = j["advance_m"].AsNumber();
//   std::map<std::string, double> m = NumericMetrics(j);   // {"advance_m": ..., "overshoots_deg_1": ...}
#ifndef SHIPFIT_ANALYSIS_MANOEUVRE_CHARACTERISTICS_H_
#define SHIPFIT_ANALYSIS_MANOEUVRE_CHARACTERISTICS_H_

#include <map>
#include <string>

#include "shipfit/core/json.h"
#include "shipfit/manoeuvres/manoeuvre.h"
#include "shipfit/manoeuvres/simulate.h"
#include "shipfit/trials/trajectory.h"

namespace shipfit {

// The characteristics JSON (docs/characteristics.md keys) and a readable text block.
// @throws InputError when the trajectory does not fit the manoeuvre (missing heading, wrong side).
Json ComputeCharacteristics(const Trajectory& run, const ManoeuvreSpec& spec, double length, double approach_speed,
                            std::string* text);

// Every numeric top-level value of a characteristics JSON; numeric arrays become key_1, key_2, ...
// (e.g. overshoots_deg_1). Values not reached (null) are absent.
std::map<std::string, double> NumericMetrics(const Json& characteristics);

// Settings of the simulations whose characteristics an analysis computes: valid, and storing its
// samples (the characteristics are computed from them). False with *why set otherwise.
bool IsValidForCharacteristics(const SimulationConfig& simulation, std::string* why);

}  // namespace shipfit

#endif  // SHIPFIT_ANALYSIS_MANOEUVRE_CHARACTERISTICS_H_
