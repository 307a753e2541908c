// The XML coefficient database (docs/database.md): ships with particulars and one or more
// coefficient sets. Values are kept as the text that was written, so reading and writing an
// untouched file preserves every value exactly; each coefficient carries its provenance.
//
//   Database db = ReadDatabase("coefficients/mariner.xml");
//   const Ship& ship = db.FindShip("");            // "" = the file's first ship
//   const CoefficientSet& set = ship.FindSet("");  // "" = the ship's first set
//   double yv = set.Find("Yv")->value;             // as published, in the set's own convention
//   WriteDatabase(db, "out.xml");                  // atomic
#ifndef SHIPFIT_COEFFICIENTS_DATABASE_H_
#define SHIPFIT_COEFFICIENTS_DATABASE_H_

#include <optional>
#include <string>
#include <vector>

#include "shipfit/coefficients/term.h"
#include "shipfit/core/enum_table.h"

namespace shipfit {

enum class ModelKind { kLinear, kNonlinear };
enum class SpeedNormalisation { kInstantaneous, kApproach };
enum class RigidBodyTerms { kFolded, kExplicit };
enum class RudderSign { kStarboard, kPort };  // which rudder deflection the published data calls positive
enum class Provenance { kPublished, kEstimated, kFitted };

constexpr EnumEntry<ModelKind> kModelKindTable[] = {{ModelKind::kLinear, "linear"},
                                                    {ModelKind::kNonlinear, "nonlinear"}};
constexpr EnumEntry<SpeedNormalisation> kSpeedNormalisationTable[] = {
    {SpeedNormalisation::kInstantaneous, "instantaneous"}, {SpeedNormalisation::kApproach, "approach"}};
constexpr EnumEntry<RigidBodyTerms> kRigidBodyTermsTable[] = {{RigidBodyTerms::kFolded, "folded"},
                                                              {RigidBodyTerms::kExplicit, "explicit"}};
constexpr EnumEntry<RudderSign> kRudderSignTable[] = {{RudderSign::kStarboard, "starboard"},
                                                      {RudderSign::kPort, "port"}};
constexpr EnumEntry<Provenance> kProvenanceTable[] = {{Provenance::kPublished, "published"},
                                                      {Provenance::kEstimated, "estimated"},
                                                      {Provenance::kFitted, "fitted"}};

// A number as written in the file: `text` is what is written back, `value` its parse.
struct Quantity {
  std::string text;
  double value = 0.0;
  static Quantity FromValue(double value);  // text = shortest round-tripping form
};

struct Coefficient {
  std::string name;  // as written, e.g. "Yvvr"
  Term term;         // parsed from the name
  Quantity quantity;
  std::optional<Quantity> std_error;
  Provenance provenance = Provenance::kPublished;
  std::string source;  // published: citation; estimated: method; fitted: trial files
  std::string date;    // fitted: ISO date
  int line = 0;        // line in the file it was read from (0 = not read from a file)

  double value() const { return quantity.value; }
};

struct CoefficientSet {
  std::string name;
  ModelKind model = ModelKind::kNonlinear;
  SpeedNormalisation normalisation = SpeedNormalisation::kInstantaneous;
  RigidBodyTerms rigid_body = RigidBodyTerms::kFolded;
  RudderSign rudder_sign = RudderSign::kStarboard;
  std::string citation;
  std::vector<Coefficient> coefficients;
  int line = 0;

  const Coefficient* Find(const std::string& name) const;
  Coefficient* Find(const std::string& name);
  std::vector<std::string> Names() const;
};

// A particular (L, U0, m_prime, ...) with its unit. Known names and units: Particulars::Known().
struct Particular {
  std::string name;
  Quantity quantity;
  int line = 0;
};

struct ParticularInfo {
  const char* name;
  const char* unit;
  const char* meaning;
};

struct Ship {
  std::string id;
  std::string name;
  std::string source;  // free text: where the particulars come from
  std::vector<Particular> particulars;
  std::vector<CoefficientSet> sets;
  int line = 0;

  static const std::vector<ParticularInfo>& KnownParticulars();
  const Particular* FindParticular(const std::string& name) const;
  std::optional<double> Get(const std::string& name) const;
  void SetParticular(const std::string& name, double value);
  // The set named `name`, or the first set when `name` is empty. @throws InputError.
  const CoefficientSet& FindSet(const std::string& name) const;
  CoefficientSet& FindSet(const std::string& name);
};

struct Database {
  std::string path;  // the file it was read from
  int schema_version = 1;
  std::vector<Ship> ships;

  // The ship with this id, or the first ship when `id` is empty. @throws InputError naming the file.
  const Ship& FindShip(const std::string& id) const;
  Ship& FindShip(const std::string& id);
};

// Reads and validates a database. @throws InputError "file:line: <element>: what is wrong" for
// malformed XML, unknown elements or attribute values, a coefficient name that does not parse,
// duplicate coefficients, values that do not parse or are not finite, missing required
// particulars (L, U0, mass and inertia), non-linear terms in a `linear` set.
Database ReadDatabase(const std::string& path);
Database ParseDatabase(const std::string& xml_text, const std::string& path);

// The XML text of a database. Values are written as their `text`.
std::string DatabaseToXml(const Database& db);

// Writes atomically (temporary file, flush, rename); keep_backup leaves `path.bak`.
void WriteDatabase(const Database& db, const std::string& path, bool keep_backup = false);

}  // namespace shipfit

#endif  // SHIPFIT_COEFFICIENTS_DATABASE_H_
