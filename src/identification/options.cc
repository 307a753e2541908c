// The options of Identify(): channel and initial-state sigmas, validity, and the texts of the
// shooting and loss choices shared by the command line, the GUI and Python.
#include "shipfit/identification/identify.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "shipfit/core/angles.h"
#include "shipfit/core/error.h"
#include "shipfit/core/options.h"
#include "shipfit/core/text.h"

namespace shipfit {

double ChannelSigmas::Si(Channel c) const {
  switch (c) {
    case Channel::kX: return x;
    case Channel::kY: return y;
    case Channel::kPsi: return DegToRad(psi_deg);
    case Channel::kU: return u;
    case Channel::kV: return v;
    case Channel::kR: return DegToRad(r_degps);
    case Channel::kDelta: return 1.0;
  }
  return 1.0;
}

namespace {

// "NAME=POSITIVE,NAME=POSITIVE" into the named fields (any subset; the rest keep their values).
struct NamedField {
  const char* name;
  double* value;
};
bool ParsePositiveFields(const std::string& text, const std::vector<NamedField>& fields, const char* what,
                         std::string* why) {
  for (const std::string& item : SplitNames(text)) {
    const auto eq = item.find('=');
    double value = 0;
    if (eq == std::string::npos || !ParseDouble(item.substr(eq + 1), &value) || !(value > 0) || !std::isfinite(value)) {
      *why = "'" + item + "' is not " + what + "=POSITIVE_NUMBER";
      return false;
    }
    const std::string key = Trim(item.substr(0, eq));
    auto field = std::find_if(fields.begin(), fields.end(), [&](const NamedField& f) { return key == f.name; });
    if (field == fields.end()) {
      std::string names;
      for (const NamedField& f : fields) names += (names.empty() ? "" : ", ") + std::string(f.name);
      *why = "unknown " + std::string(what) + " '" + key + "' (" + names + ")";
      return false;
    }
    *field->value = value;
  }
  return true;
}

}  // namespace

bool ChannelSigmas::Parse(const std::string& text, std::string* why) {
  return ParsePositiveFields(text, {{"psi", &psi_deg}, {"x", &x}, {"y", &y}, {"u", &u}, {"v", &v}, {"r", &r_degps}},
                             "channel", why);
}

bool InitialStateSigmas::Parse(const std::string& text, std::string* why) {
  return ParsePositiveFields(text, {{"u", &u}, {"v", &v}, {"r", &r_degps}, {"psi", &psi_deg}, {"x", &x}, {"y", &y}},
                             "state", why);
}

double IdentificationOptions::ContinuityFactor() const {
  if (continuity_factor > 0) return continuity_factor;
  return shooting == ShootingType::kMultiple ? kContinuityMultiple : kContinuityBeforePolish;
}

// Each field's range, named as the field (the one check of `shipfit fit`'s and Python's options).
bool IdentificationOptions::IsValid(std::string* why) const {
  if (!CheckRange("initial_window", initial_window, 0.0, 600.0, why, "s", /*open_low=*/true)) return false;
  if (!CheckRange("envelope_speed", envelope_speed, 0.0, 1e3, why, "(0 = off)")) return false;
  if (!CheckRange("envelope_yaw", envelope_yaw, 0.0, 1e3, why, "(0 = off)")) return false;
  if (!CheckRange("cluster_length", cluster_length, 0.0, 1e5, why, "s (0 = the classic covariance only)")) {
    return false;
  }
  for (double s : {sigmas.x, sigmas.y, sigmas.psi_deg, sigmas.u, sigmas.v, sigmas.r_degps}) {
    if (!(s > 0) || !std::isfinite(s)) {
      *why = "sigmas: every channel sigma must be positive";
      return false;
    }
  }
  if (shooting != ShootingType::kSingle &&
      !CheckRange("segment_length", segment_length, 1e-3, 1e5, why, "s (multiple shooting)")) {
    return false;
  }
  if (!CheckRange("max_step", max_step, 0.0, 60.0, why, "s", /*open_low=*/true)) return false;
  if (reference == ReferenceSpeedSource::kGiven &&
      !CheckRange("reference_speed", reference_speed, 0.0, 100.0, why, "m/s", /*open_low=*/true)) {
    return false;
  }
  if (!CheckRange("reference_speed", reference_speed, 0.0, 100.0, why, "m/s (0 = the set's)")) return false;
  if (loss != LossType::kNone && !(loss_scale > 0)) {
    *why = "loss_scale must be positive";
    return false;
  }
  if (!CheckRange("max_iterations", max_iterations, 1, 10000, why)) return false;
  if (!CheckRange("threads", threads, 1, 256, why)) return false;
  return CheckRange("continuity_factor", continuity_factor, 0.0, 1e3, why, "(0 = the shooting's default)");
}

void SetReferenceSpeed(double speed, IdentificationOptions* options) {
  options->reference_speed = speed;
  if (speed > 0) options->reference = ReferenceSpeedSource::kGiven;
}

void ParseShooting(const std::string& text, const std::string& what, IdentificationOptions* options) {
  if (text == "single") {
    options->shooting = ShootingType::kSingle;
  } else if (text == "auto") {
    options->shooting = ShootingType::kAuto;
  } else if (text.rfind("multiple:", 0) == 0 && ParseDecimal(text.substr(9), &options->segment_length)) {
    if (!(options->segment_length >= 1.0 && options->segment_length <= 1e4)) {
      throw InputError(what + ": '" + text + "': the segment length must be in [1, 1e4] s");
    }
    options->shooting = ShootingType::kMultiple;
  } else {
    throw InputError(what + ": '" + text + "' is not single, multiple:SEGMENT_S or auto");
  }
}

std::string ShootingToString(const IdentificationOptions& options) {
  if (options.shooting == ShootingType::kMultiple) return "multiple:" + FormatDouble(options.segment_length);
  return EnumToString(kShootingTypeTable, options.shooting);
}

void ParseLoss(const std::string& text, const std::string& what, IdentificationOptions* options) {
  if (text == "none") {
    options->loss = LossType::kNone;
    return;
  }
  const auto colon = text.find(':');
  const std::string kind = text.substr(0, colon);
  if ((kind != "huber" && kind != "cauchy") || colon == std::string::npos ||
      !ParseDouble(text.substr(colon + 1), &options->loss_scale) || !(options->loss_scale > 0)) {
    throw InputError(what + ": '" + text + "' is not none, huber:S or cauchy:S");
  }
  options->loss = kind == "huber" ? LossType::kHuber : LossType::kCauchy;
}

}  // namespace shipfit
