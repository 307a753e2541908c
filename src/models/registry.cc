// The model families: one entry per family. Adding a family is a folder under src/models/ with
// its model class (a ModelFamily<Derived>), its schema in coefficients/schema.cc, and one line
// here (docs/simulation.md, "Adding a model family").
#include "shipfit/coefficients/schema.h"
#include "shipfit/models/abkowitz_model.h"
#include "shipfit/models/harbour_model.h"
#include "shipfit/models/mmg_model.h"
#include "shipfit/models/model.h"

namespace shipfit {

std::shared_ptr<const Model> BuildModel(const Ship& ship, const CoefficientSet& set, const ModelOptions& options) {
  switch (FamilyOf(set.model)) {
    case Family::kAbkowitz: return std::make_shared<const AbkowitzModel>(AbkowitzModel::Build(ship, set, options));
    case Family::kMmg: return std::make_shared<const MmgModel>(MmgModel::Build(ship, set, options));
    case Family::kMmgHarbour: return std::make_shared<const HarbourModel>(HarbourModel::Build(ship, set, options));
  }
  return nullptr;
}

}  // namespace shipfit
