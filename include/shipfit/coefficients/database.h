// The XML coefficient database (docs/database.md): ships with particulars and one or more
// coefficient sets. Values are kept as the text that was written, so reading and writing an
// untouched file preserves every value exactly; each coefficient carries its provenance. XML
// comments between elements are kept with the element they precede (or as a container's
// trailing comments) and written back where they stood.
//
//   Database db = ReadDatabase("coefficients/mariner.xml");
//   const Ship& ship = db.FindShip("");            // "" = the file's first ship
//   const CoefficientSet& set = ship.FindSet("");  // "" = the ship's first set
//   double yv = set.Find("Yv")->value;             // as published, in the set's own convention
//   WriteDatabase(db, "out.xml");                  // atomic
//
// Rewriting a file in place: take a FileLock (core/file.h) before ReadDatabase and hold it until
// WriteDatabase has returned, so a concurrent writer never loses an update.
//
// What the reader accepts (docs/reliability.md): UTF-8 with or without a byte-order mark; LF,
// CRLF or CR-only line endings (normalised to LF as XML 1.0 prescribes; the write-back uses LF);
// numbers in decimal notation only (not "0x10", "inf"); at most kMaxDatabaseBytes. It refuses,
// naming the line, UTF-16 files, invalid UTF-8 and characters XML 1.0 forbids, also when they are
// written as character references (e.g. "&#1;").
#ifndef SHIPFIT_COEFFICIENTS_DATABASE_H_
#define SHIPFIT_COEFFICIENTS_DATABASE_H_

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "shipfit/coefficients/term.h"
#include "shipfit/core/enum_table.h"

namespace shipfit {

// The largest database file ReadDatabase reads.
constexpr std::size_t kMaxDatabaseBytes = std::size_t{64} << 20;  // 64 MiB

// Plausible ranges of the particulars every simulation needs; values outside are refused on load.
constexpr double kMaxShipLength = 1000.0;   // [m], L
constexpr double kMaxDesignSpeed = 100.0;   // [m/s], U0

enum class SpeedNormalisation { kInstantaneous, kApproach };
enum class RigidBodyTerms { kFolded, kExplicit };
enum class RudderSign { kStarboard, kPort };  // which rudder deflection the published data calls positive
enum class Provenance { kPublished, kEstimated, kFitted };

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
  Term term;         // parsed from the name (Abkowitz sets; default for the named MMG coefficients)
  Quantity quantity;
  std::optional<Quantity> std_error;
  Provenance provenance = Provenance::kPublished;
  std::string source;  // published: citation; estimated: method; fitted: trial files
  std::string date;    // fitted: ISO date
  int line = 0;        // line in the file it was read from (0 = not read from a file)
  std::vector<std::string> comments = {};  // XML comments just before it (text inside <!-- -->)

  double value() const { return quantity.value; }
};

struct FamilyTraits;  // coefficients/schema.h

struct CoefficientSet {
  std::string name;
  // The model="..." attribute as written: it names the set's family in the registry
  // (coefficients/schema.h): linear or nonlinear (Abkowitz), mmg, mmg-harbour, or a registered one.
  std::string model = "nonlinear";
  SpeedNormalisation normalisation = SpeedNormalisation::kInstantaneous;
  RigidBodyTerms rigid_body = RigidBodyTerms::kFolded;
  RudderSign rudder_sign = RudderSign::kStarboard;
  std::string citation;
  std::vector<Coefficient> coefficients;
  int line = 0;
  std::vector<std::string> comments = {};           // before <coefficient_set>
  std::vector<std::string> citation_comments = {};  // before <citation>
  std::vector<std::string> trailing_comments = {};  // after the last coefficient

  const Coefficient* Find(const std::string& name) const;
  Coefficient* Find(const std::string& name);
  std::vector<std::string> Names() const;
  // The row of the family `model` declares. @throws InputError when no registered family has it.
  const FamilyTraits& family() const;
  // model="linear": the set may hold linear terms only.
  bool LinearTermsOnly() const;
};

// A particular (L, U0, m_prime, ...) with its unit. Known names and units: Particulars::Known().
struct Particular {
  std::string name;
  Quantity quantity;
  int line = 0;
  std::vector<std::string> comments = {};  // XML comments just before it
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
  std::vector<std::string> comments = {};                       // before <ship>
  std::vector<std::string> source_comments = {};                // before <source>
  std::vector<std::string> particulars_comments = {};           // before <particulars>
  std::vector<std::string> particulars_trailing_comments = {};  // after the last <particular>
  std::vector<std::string> trailing_comments = {};              // after the last set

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
  std::vector<std::string> comments = {};           // before <shipfit_database>: the file's header
  std::vector<std::string> trailing_comments = {};  // inside it, after the last ship
  std::vector<std::string> end_comments = {};       // after </shipfit_database>

  // The ship with this id, or the first ship when `id` is empty. @throws InputError naming the file.
  const Ship& FindShip(const std::string& id) const;
  Ship& FindShip(const std::string& id);
};

// Reads and validates a database. @throws InputError "file:line: <element>: what is wrong" for
// malformed XML, unknown elements or attribute values, a coefficient name that does not parse,
// duplicate coefficients, values that do not parse or are not finite, missing required
// particulars (L, U0, mass and inertia), non-linear terms in a `linear` set, a name that is not in
// the schema of the set's family (coefficients/schema.h: an MMG name in an Abkowitz set and the
// reverse), L or U0 outside (0, kMaxShipLength] m or (0, kMaxDesignSpeed] m/s, hexadecimal
// numbers, forbidden characters, a file larger than kMaxDatabaseBytes, a device such as /dev/zero.
Database ReadDatabase(const std::string& path);
Database ParseDatabase(const std::string& xml_text, const std::string& path);

// The XML text of a database, comments included. Values are written as their `text`; tabs, line
// breaks and carriage returns inside attribute values as character references, so they read back
// unchanged.
std::string DatabaseToXml(const Database& db);

// Parses what it is about to write (so an invalid database is never written), then writes it with
// WriteFileAtomically (core/file.h): temporary file, fsync, rename, folder fsync, mode and owner
// kept, a symbolic link written through; keep_backup makes the previous file `path.bak`.
// @throws InputError naming the file; the file on disk is then unchanged.
void WriteDatabase(const Database& db, const std::string& path, bool keep_backup = false);

}  // namespace shipfit

#endif  // SHIPFIT_COEFFICIENTS_DATABASE_H_
