// The model families: one builder per family, by the name of its row (coefficients/schema.h).
// Adding a built-in family is a folder under src/models/ with its model class (a
// ModelFamily<Derived> with a static Build), its row in src/coefficients/families/ and one line
// here; a family defined elsewhere (a test, a plug-in) calls RegisterModelFamily with its row and
// builder (docs/simulation.md, "Adding a model family").
#include <deque>
#include <mutex>
#include <string>

#include "shipfit/coefficients/schema.h"
#include "shipfit/core/error.h"
#include "shipfit/models/abkowitz_model.h"
#include "shipfit/models/harbour_model.h"
#include "shipfit/models/mmg_model.h"
#include "shipfit/models/model.h"

namespace shipfit {

namespace {

template <typename FamilyModel>
std::shared_ptr<const Model> Make(const Ship& ship, const CoefficientSet& set, const ModelOptions& options) {
  return std::make_shared<const FamilyModel>(FamilyModel::Build(ship, set, options));
}

struct Builder {
  std::string family;  // the row's name
  ModelBuilder build;
};

struct Builders {
  std::mutex mutex;
  std::deque<Builder> rows;
};

Builders& TheBuilders() {
  static Builders* builders = new Builders{{},
                                           {
                                               {"abkowitz", &Make<AbkowitzModel>},
                                               {"mmg", &Make<MmgModel>},
                                               {"mmg-harbour", &Make<HarbourModel>},
                                           }};
  return *builders;
}

}  // namespace

const FamilyTraits& RegisterModelFamily(FamilyTraits traits, ModelBuilder build) {
  if (!build) throw InputError(std::string("RegisterModelFamily: family '") + traits.name + "' has no builder");
  Builders& builders = TheBuilders();
  std::lock_guard<std::mutex> lock(builders.mutex);
  const FamilyTraits& row = RegisterFamily(std::move(traits));
  builders.rows.push_back(Builder{row.name, std::move(build)});
  return row;
}

std::shared_ptr<const Model> BuildModel(const Ship& ship, const CoefficientSet& set, const ModelOptions& options) {
  const FamilyTraits& family = set.family();
  ModelBuilder build;
  {
    Builders& builders = TheBuilders();
    std::lock_guard<std::mutex> lock(builders.mutex);
    for (const Builder& b : builders.rows) {
      if (b.family == family.name) build = b.build;
    }
  }
  if (!build) {
    throw InputError("ship '" + ship.id + "', set '" + set.name + "': the " + family.name +
                     " family has no model (RegisterModelFamily)");
  }
  return build(ship, set, options);
}

}  // namespace shipfit
