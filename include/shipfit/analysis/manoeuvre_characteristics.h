// Manoeuvre characteristics of a trajectory for a manoeuvre spec: the one code path that serves
// simulated runs and measured trials alike (standards.md). Turning circles, zigzags and pull-outs
// go through the characteristics module; a spiral reports the steady yaw rate of each step. The
// result is typed (shipfit/characteristics/characteristics.h): its metric table names the metrics,
// ToJson() writes the JSON of RUN.json.
//
//   std::string text;
//   ManoeuvreCharacteristics c = ComputeCharacteristics(run, ManoeuvreSpec::Parse("turn:35"), 160.93, 7.7175, &text);
//   double advance = *c.turning->advance;
//   std::map<std::string, double> m = NumericMetrics(c);   // {"advance_m": ..., "t90_s": ...}
#ifndef SHIPFIT_ANALYSIS_MANOEUVRE_CHARACTERISTICS_H_
#define SHIPFIT_ANALYSIS_MANOEUVRE_CHARACTERISTICS_H_

#include <map>
#include <string>

#include "shipfit/characteristics/characteristics.h"
#include "shipfit/manoeuvres/manoeuvre.h"
#include "shipfit/manoeuvres/simulate.h"
#include "shipfit/trials/trajectory.h"

namespace shipfit {

// The characteristics of the manoeuvre's kind (ToJson(): the docs/characteristics.md keys) and a
// readable text block. @throws InputError when the trajectory does not fit the manoeuvre (missing
// heading, wrong side).
ManoeuvreCharacteristics ComputeCharacteristics(const Trajectory& run, const ManoeuvreSpec& spec, double length,
                                                double approach_speed, std::string* text);

// Settings of the simulations whose characteristics an analysis computes: valid, and storing its
// samples (the characteristics are computed from them). False with *why set otherwise.
bool IsValidForCharacteristics(const SimulationConfig& simulation, std::string* why);

}  // namespace shipfit

#endif  // SHIPFIT_ANALYSIS_MANOEUVRE_CHARACTERISTICS_H_
