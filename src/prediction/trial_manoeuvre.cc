#include "shipfit/prediction/trial_manoeuvre.h"

#include <limits>
#include <utility>

#include "shipfit/core/error.h"
#include "shipfit/prediction/predict.h"

namespace shipfit {

TrialManoeuvre ManoeuvreOfTrial(const Trajectory& trial, ManoeuvreLookup lookup) {
  TrialManoeuvre m;
  m.comment = trial.Comment("manoeuvre");
  if (lookup == ManoeuvreLookup::kCommentText) {
    m.text = m.comment;
  } else if (!m.comment.empty()) {
    try {
      ManoeuvreSpec spec = ManoeuvreSpec::Parse(m.comment);
      if (lookup != ManoeuvreLookup::kCommentElseRudder || TraitsOf(spec.type).names_trial) m.spec = std::move(spec);
    } catch (const InputError& e) {
      m.error = e.what();
    }
  }
  if (lookup == ManoeuvreLookup::kComment) m.text = m.comment;
  if (m.spec || (lookup == ManoeuvreLookup::kCommentText && !m.comment.empty())) m.source = "comment";
  double recognised_exec = std::numeric_limits<double>::quiet_NaN();
  std::optional<ManoeuvreSpec> recognised;
  if (lookup == ManoeuvreLookup::kCommentElseRudder) {
    recognised = RecogniseManoeuvre(trial, &recognised_exec);
    if (!m.spec && recognised) {
      m.spec = recognised;
      m.source = "recognised from the rudder";
    }
    if (m.spec) m.text = m.spec->text;
  }
  if (trial.execute_time) {
    m.execute_time = *trial.execute_time;
  } else if (trial.t.empty() || (trial.t.front() <= 0.0 && 0.0 <= trial.t.back())) {
    m.execute_time = 0.0;
  } else if (recognised) {
    m.execute_time = recognised_exec;
  } else {
    m.execute_time = trial.t.front();
  }
  return m;
}

}  // namespace shipfit
