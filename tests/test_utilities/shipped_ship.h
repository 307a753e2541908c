// A ship of a shipped database with its set and model, for tests: the lines every model-level test
// would otherwise repeat. Header-only; the test links the library modules it uses.
//
//   const testing::ShippedShip mariner("coefficients/mariner.xml");
//   Simulate(*mariner.model, spec, config, &run);
#ifndef SHIPFIT_TESTS_TEST_UTILITIES_SHIPPED_SHIP_H_
#define SHIPFIT_TESTS_TEST_UTILITIES_SHIPPED_SHIP_H_

#include <memory>
#include <string>

#include "shipfit/coefficients/database.h"
#include "shipfit/models/model.h"
#include "test_utilities/test_paths.h"

namespace shipfit::testing {

struct ShippedShip {
  // `relative`: a database below the source folder; `ship_id`, `set_name`: "" = the first.
  explicit ShippedShip(const std::string& relative, const std::string& ship_id = "", const std::string& set_name = "")
      : db(ReadDatabase(SourcePath(relative))),
        ship(db.FindShip(ship_id)),
        set(ship.FindSet(set_name)),
        model(BuildModel(ship, set, ModelOptions())) {}
  ShippedShip(const ShippedShip&) = delete;
  ShippedShip& operator=(const ShippedShip&) = delete;

  Database db;  // a test may edit it (ship and set refer into it; model was built before)
  const Ship& ship;
  const CoefficientSet& set;
  const std::shared_ptr<const Model> model;
};

}  // namespace shipfit::testing

#endif  // SHIPFIT_TESTS_TEST_UTILITIES_SHIPPED_SHIP_H_
