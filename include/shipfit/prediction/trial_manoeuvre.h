// The manoeuvre a measured trial performed: the one place that reads a trial's '# manoeuvre:'
// comment (prediction, the study reader, the fit report, `shipfit plot`, the GUI).
//
//   TrialManoeuvre m = ManoeuvreOfTrial(trial);   // the comment, parsed
//   if (m.spec) ComputeCharacteristics(trial, *m.spec, length, u0, &text);
//   TrialManoeuvre p = ManoeuvreOfTrial(trial, ManoeuvreLookup::kCommentElseRudder);   // as `shipfit predict`
#ifndef SHIPFIT_PREDICTION_TRIAL_MANOEUVRE_H_
#define SHIPFIT_PREDICTION_TRIAL_MANOEUVRE_H_

#include <optional>
#include <string>

#include "shipfit/manoeuvres/manoeuvre.h"
#include "shipfit/trials/trajectory.h"

namespace shipfit {

enum class ManoeuvreLookup {
  kCommentText,  // the comment's text only: the caller parses it (with its own file and line)
  kComment,      // the comment, parsed
  // The comment when it parses and its type names the trial (ManoeuvreTraits::names_trial), else the
  // manoeuvre recognised from the record's rudder (RecogniseManoeuvre); as `shipfit predict`.
  kCommentElseRudder,
};

struct TrialManoeuvre {
  std::string comment;                // the '# manoeuvre:' comment as written (trimmed), "" when none
  std::string text;                   // the manoeuvre's spec text: the comment's, or the recognised one's
  std::optional<ManoeuvreSpec> spec;  // parsed (never with kCommentText)
  std::string source = "none";        // "comment", "recognised from the rudder" or "none"
  std::string error;                  // why the comment did not parse (InputError::what()), else ""
  // [s] the first execute (file time): the record's '# execute_time_s:', else 0 when inside the record,
  // else (kCommentElseRudder) the recognised manoeuvre's, else the first sample's time.
  double execute_time = 0.0;
};

TrialManoeuvre ManoeuvreOfTrial(const Trajectory& trial, ManoeuvreLookup lookup = ManoeuvreLookup::kComment);

}  // namespace shipfit

#endif  // SHIPFIT_PREDICTION_TRIAL_MANOEUVRE_H_
