#include "commands/check.h"

#include <cstdio>
#include <cstdlib>

#include "commands/common.h"
#include "shipfit/coefficients/database.h"
#include "shipfit/coefficients/schema.h"
#include "shipfit/core/error.h"
#include "shipfit/models/linear_analysis.h"

namespace shipfit::tools {

void RegisterCheck(CLI::App* cmd, CheckArgs* args) {
  ShipOptions ship;
  ship.ship_help = "Database file (optionally #ship-id to show one ship)";
  ship.set_help = "";
  ship.drift_correction = false;
  RegisterShipOptions(cmd, args, ship);
  cmd->footer("Example:\n  shipfit check --ship coefficients/mariner.xml");
}

int RunCheck(const CheckArgs& args) {
  const ShipReference ref = ParseShipReference(args.ship);
  const Database db = ReadDatabase(ref.file);
  if (!ref.id.empty()) db.FindShip(ref.id);  // "FILE#nope" is an error, not "valid"
  std::printf("%s: valid shipfit database (schema %d), %zu ship(s)\n", ref.file.c_str(), db.schema_version,
              db.ships.size());
  for (const Ship& ship : db.ships) {
    if (!ref.id.empty() && ship.id != ref.id) continue;
    std::printf("\nship '%s'  %s\n", ship.id.c_str(), ship.name.c_str());
    if (!ship.source.empty()) std::printf("  source: %s\n", ship.source.c_str());
    std::printf("  particulars:\n");
    for (const Particular& p : ship.particulars) {
      const char* unit = "";
      for (const auto& k : Ship::KnownParticulars()) {
        if (p.name == k.name) unit = k.unit;
      }
      std::printf("    %-22s %14s %s\n", p.name.c_str(), p.quantity.text.c_str(), unit);
    }
    for (const CoefficientSet& set : ship.sets) {
      int counts[3] = {0, 0, 0};
      for (const Coefficient& c : set.coefficients) ++counts[static_cast<int>(c.provenance)];
      const FamilyTraits& family = set.family();
      if (family.abkowitz_terms) {
        std::printf("  set '%s': family %s, %s, %s speed, %s rigid-body terms, %s-positive rudder; %zu "
                    "coefficients (%d published, %d estimated, %d fitted)\n",
                    set.name.c_str(), family.name, set.model.c_str(),
                    EnumToString(kSpeedNormalisationTable, set.normalisation).c_str(),
                    EnumToString(kRigidBodyTermsTable, set.rigid_body).c_str(),
                    EnumToString(kRudderSignTable, set.rudder_sign).c_str(), set.coefficients.size(), counts[0],
                    counts[1], counts[2]);
      } else {
        std::printf("  set '%s': family %s, starboard-positive rudder; %zu coefficients "
                    "(%d published, %d estimated, %d fitted)\n",
                    set.name.c_str(), family.description, set.coefficients.size(), counts[0], counts[1],
                    counts[2]);
      }
      for (const Coefficient& c : set.coefficients) {
        std::printf("    %-8s %14s", c.name.c_str(), c.quantity.text.c_str());
        if (c.std_error) std::printf(" +- %-12s", c.std_error->text.c_str());
        std::printf("  %s", EnumToString(kProvenanceTable, c.provenance).c_str());
        if (!c.source.empty()) std::printf(" (%s)", c.source.c_str());
        std::printf("\n");
      }
      try {
        const std::shared_ptr<const Model> built = BuildModel(ship, set, ModelOptions());
        const Model& model = *built;
        InputSample in;
        if (model.NeedsRevolutions()) {
          const auto n = model.SelfPropulsionRevolutions(model.design_speed());
          if (!n) {
            std::printf("    no self-propulsion point at U0 = %.4g m/s (no n in (0, 1000] rps gives X = 0)\n",
                        model.design_speed());
            continue;
          }
          in.n = *n;
          std::printf("    self-propulsion at U0 = %.4g m/s: n = %.4f rps (%.1f rpm)\n", model.design_speed(), *n,
                      60.0 * *n);
        }
        const LinearAnalysis a = AnalyseLinear(model, model.design_speed(), in);
        if (a.real_poles) {
          std::printf("    linear analysis at U0 = %.4g m/s: T1 = %.2f s, T2 = %.3f s, T3 = %.3f s, K = %.4f 1/s",
                      model.design_speed(), a.t1, a.t2, a.t3, a.gain);
        } else {
          std::printf("    linear analysis: complex poles (oscillatory yaw), K = %.4f 1/s", a.gain);
        }
        if (a.has_stability_criterion) std::printf(", C = %.4g", a.stability_criterion);
        std::printf(" -> %s\n", a.course_stable ? "course-stable" : "course-UNSTABLE");
      } catch (const InputError& e) {
        std::printf("    not simulable: %s\n", e.what());
      }
    }
  }
  return EXIT_SUCCESS;
}

}  // namespace shipfit::tools
