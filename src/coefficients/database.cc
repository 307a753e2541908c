#include "shipfit/coefficients/database.h"

#include <set>

#include <tinyxml2.h>

#include "shipfit/core/error.h"
#include "shipfit/core/file.h"
#include "shipfit/core/text.h"

namespace shipfit {

Quantity Quantity::FromValue(double value) { return Quantity{FormatDouble(value), value}; }

const Coefficient* CoefficientSet::Find(const std::string& n) const {
  for (const auto& c : coefficients) {
    if (c.name == n) return &c;
  }
  return nullptr;
}

Coefficient* CoefficientSet::Find(const std::string& n) {
  return const_cast<Coefficient*>(static_cast<const CoefficientSet*>(this)->Find(n));
}

std::vector<std::string> CoefficientSet::Names() const {
  std::vector<std::string> names;
  for (const auto& c : coefficients) names.push_back(c.name);
  return names;
}

const std::vector<ParticularInfo>& Ship::KnownParticulars() {
  static const std::vector<ParticularInfo> known = {
      {"L", "m", "length between perpendiculars"},
      {"B", "m", "moulded breadth"},
      {"T", "m", "mean draught"},
      {"displacement", "m^3", "volume displacement"},
      {"CB", "-", "block coefficient"},
      {"m_prime", "-", "mass m' = m / (rho/2 L^3)"},
      {"xG_prime", "-", "centre of gravity xG' = xG / L (negative aft of midship)"},
      {"xG", "m", "centre of gravity forward of midship"},
      {"Iz_prime", "-", "yaw inertia Iz' = Iz / (rho/2 L^5)"},
      {"k_zz", "m", "yaw radius of gyration"},
      {"U0", "m/s", "approach (design) speed"},
      {"rho", "kg/m^3", "water density (default 1025)"},
      {"rudder_max_deg", "deg", "maximum rudder angle"},
      {"rudder_rate_max_degps", "deg/s", "maximum rudder rate"},
      {"rudder_time_constant", "s", "rudder servo time constant T_R (0: pure rate limit)"},
      {"x_rudder", "m", "rudder position forward of midship (default -L/2)"},
      {"rudder_area", "m^2", "rudder area"},
      {"rudder_span", "m", "rudder span (height)"},
      {"gamma_rudder", "-", "flow-straightening factor at the rudder (default 1)"},
  };
  return known;
}

const Particular* Ship::FindParticular(const std::string& n) const {
  for (const auto& p : particulars) {
    if (p.name == n) return &p;
  }
  return nullptr;
}

std::optional<double> Ship::Get(const std::string& n) const {
  const Particular* p = FindParticular(n);
  if (p == nullptr) return std::nullopt;
  return p->quantity.value;
}

void Ship::SetParticular(const std::string& n, double value) {
  for (auto& p : particulars) {
    if (p.name == n) {
      p.quantity = Quantity::FromValue(value);
      return;
    }
  }
  particulars.push_back(Particular{n, Quantity::FromValue(value), 0});
}

const CoefficientSet& Ship::FindSet(const std::string& set_name) const {
  if (sets.empty()) throw InputError("ship '" + id + "' has no coefficient set");
  if (set_name.empty()) return sets.front();
  for (const auto& s : sets) {
    if (s.name == set_name) return s;
  }
  std::vector<std::string> names;
  for (const auto& s : sets) names.push_back("'" + s.name + "'");
  throw InputError("ship '" + id + "' has no coefficient set '" + set_name + "' (it has " +
                   JoinNames(names) + ")");
}

CoefficientSet& Ship::FindSet(const std::string& set_name) {
  return const_cast<CoefficientSet&>(static_cast<const Ship*>(this)->FindSet(set_name));
}

const Ship& Database::FindShip(const std::string& id) const {
  if (ships.empty()) throw InputError(path + ": the database holds no ship");
  if (id.empty()) return ships.front();
  for (const auto& s : ships) {
    if (s.id == id) return s;
  }
  std::vector<std::string> ids;
  for (const auto& s : ships) ids.push_back("'" + s.id + "'");
  throw InputError(path + ": no ship with id '" + id + "' (the file has " + JoinNames(ids) + ")");
}

Ship& Database::FindShip(const std::string& id) {
  return const_cast<Ship&>(static_cast<const Database*>(this)->FindShip(id));
}

namespace {

using tinyxml2::XMLAttribute;
using tinyxml2::XMLDocument;
using tinyxml2::XMLElement;

class Reader {
 public:
  explicit Reader(const std::string& path) : path_(path) {}

  [[noreturn]] void Fail(const XMLElement* e, const std::string& what) const {
    throw InputError(Where(path_, e != nullptr ? e->GetLineNum() : 0,
                           "<" + std::string(e != nullptr ? e->Name() : "?") + ">: " + what));
  }

  // Every attribute must be one of `allowed`.
  void CheckAttributes(const XMLElement* e, const std::set<std::string>& allowed) const {
    for (const XMLAttribute* a = e->FirstAttribute(); a != nullptr; a = a->Next()) {
      if (allowed.count(a->Name()) == 0) {
        std::vector<std::string> names(allowed.begin(), allowed.end());
        Fail(e, "unknown attribute '" + std::string(a->Name()) + "' (expected " + JoinNames(names) + ")");
      }
    }
  }

  std::string Required(const XMLElement* e, const char* attribute) const {
    const char* value = e->Attribute(attribute);
    if (value == nullptr) Fail(e, std::string("missing attribute '") + attribute + "'");
    return value;
  }

  std::string Optional(const XMLElement* e, const char* attribute) const {
    const char* value = e->Attribute(attribute);
    return value != nullptr ? value : "";
  }

  Quantity Number(const XMLElement* e, const char* attribute, const std::string& what) const {
    Quantity q;
    q.text = Trim(Required(e, attribute));
    if (!ParseDouble(q.text, &q.value)) {
      Fail(e, what + ": value '" + q.text + "' is not a finite number");
    }
    return q;
  }

  template <typename E, std::size_t N>
  E Enum(const XMLElement* e, const char* attribute, const EnumEntry<E> (&table)[N]) const {
    const std::string text = Required(e, attribute);
    E value;
    if (!EnumFromString(table, text, &value)) {
      Fail(e, std::string("attribute ") + attribute + "='" + text + "' is not " +
                  JoinNames(EnumNames(table)));
    }
    return value;
  }

  Coefficient ReadCoefficient(const XMLElement* e) const {
    CheckAttributes(e, {"name", "value", "std_error", "provenance", "source", "date"});
    Coefficient c;
    c.name = Required(e, "name");
    c.line = e->GetLineNum();
    std::string why;
    if (!ParseTermName(c.name, &c.term, &why)) Fail(e, "unknown coefficient name: " + why);
    c.quantity = Number(e, "value", "coefficient " + c.name);
    if (e->Attribute("std_error") != nullptr) {
      c.std_error = Number(e, "std_error", "coefficient " + c.name + " std_error");
      if (c.std_error->value < 0) Fail(e, "coefficient " + c.name + ": negative std_error");
    }
    c.provenance = e->Attribute("provenance") != nullptr ? Enum(e, "provenance", kProvenanceTable)
                                                         : Provenance::kPublished;
    c.source = Optional(e, "source");
    c.date = Optional(e, "date");
    return c;
  }

  CoefficientSet ReadSet(const XMLElement* e) const {
    CheckAttributes(e, {"name", "model", "normalisation", "rigid_body", "rudder_sign"});
    CoefficientSet set;
    set.line = e->GetLineNum();
    set.name = Required(e, "name");
    set.model = Enum(e, "model", kModelKindTable);
    set.normalisation = Enum(e, "normalisation", kSpeedNormalisationTable);
    set.rigid_body = Enum(e, "rigid_body", kRigidBodyTermsTable);
    set.rudder_sign = Enum(e, "rudder_sign", kRudderSignTable);
    std::set<std::string> canonical;
    for (const XMLElement* c = e->FirstChildElement(); c != nullptr; c = c->NextSiblingElement()) {
      const std::string tag = c->Name();
      if (tag == "citation") {
        set.citation = c->GetText() != nullptr ? Trim(c->GetText()) : "";
      } else if (tag == "coefficient") {
        Coefficient coefficient = ReadCoefficient(c);
        const std::string key = CanonicalTermName(coefficient.term);
        if (!canonical.insert(key).second) {
          Fail(c, "duplicate coefficient " + coefficient.name + " in set '" + set.name +
                      "' (same term as an earlier coefficient)");
        }
        if (set.model == ModelKind::kLinear && !coefficient.term.IsLinear()) {
          Fail(c, "coefficient " + coefficient.name + " is not a linear term, but set '" + set.name +
                      "' declares model=\"linear\"");
        }
        set.coefficients.push_back(std::move(coefficient));
      } else {
        Fail(c, "unknown element in <coefficient_set> (expected <citation> or <coefficient>)");
      }
    }
    if (set.coefficients.empty()) Fail(e, "set '" + set.name + "' has no coefficient");
    return set;
  }

  Ship ReadShip(const XMLElement* e) const {
    CheckAttributes(e, {"id", "name"});
    Ship ship;
    ship.line = e->GetLineNum();
    ship.id = Required(e, "id");
    ship.name = Optional(e, "name");
    std::set<std::string> set_names;
    for (const XMLElement* c = e->FirstChildElement(); c != nullptr; c = c->NextSiblingElement()) {
      const std::string tag = c->Name();
      if (tag == "source") {
        ship.source = c->GetText() != nullptr ? Trim(c->GetText()) : "";
      } else if (tag == "particulars") {
        for (const XMLElement* p = c->FirstChildElement(); p != nullptr; p = p->NextSiblingElement()) {
          if (std::string(p->Name()) != "particular") Fail(p, "unknown element in <particulars>");
          CheckAttributes(p, {"name", "value", "unit"});
          Particular particular;
          particular.name = Required(p, "name");
          particular.line = p->GetLineNum();
          const ParticularInfo* info = nullptr;
          for (const auto& k : Ship::KnownParticulars()) {
            if (particular.name == k.name) info = &k;
          }
          if (info == nullptr) Fail(p, "unknown particular '" + particular.name + "'");
          const char* unit = p->Attribute("unit");
          if (unit != nullptr && std::string(unit) != info->unit) {
            Fail(p, "particular " + particular.name + " must be given in " + info->unit + ", not " + unit);
          }
          if (ship.FindParticular(particular.name) != nullptr) {
            Fail(p, "duplicate particular " + particular.name);
          }
          particular.quantity = Number(p, "value", "particular " + particular.name);
          ship.particulars.push_back(particular);
        }
      } else if (tag == "coefficient_set") {
        CoefficientSet set = ReadSet(c);
        if (!set_names.insert(set.name).second) Fail(c, "duplicate coefficient set '" + set.name + "'");
        ship.sets.push_back(std::move(set));
      } else {
        Fail(c, "unknown element in <ship> (expected <source>, <particulars> or <coefficient_set>)");
      }
    }
    for (const char* required : {"L", "U0"}) {
      if (ship.FindParticular(required) == nullptr) {
        Fail(e, "ship '" + ship.id + "': missing particular " + required);
      }
    }
    if (!(*ship.Get("L") > 0)) Fail(e, "ship '" + ship.id + "': particular L must be positive");
    if (!(*ship.Get("U0") > 0)) Fail(e, "ship '" + ship.id + "': particular U0 must be positive");
    return ship;
  }

  Database Read(const std::string& text) const {
    XMLDocument doc;
    if (doc.Parse(text.c_str(), text.size()) != tinyxml2::XML_SUCCESS) {
      throw InputError(Where(path_, doc.ErrorLineNum(), std::string("malformed XML: ") + doc.ErrorStr()));
    }
    const XMLElement* root = doc.RootElement();
    if (root == nullptr || std::string(root->Name()) != "shipfit_database") {
      throw InputError(Where(path_, root != nullptr ? root->GetLineNum() : 0,
                             "the root element must be <shipfit_database>"));
    }
    CheckAttributes(root, {"version"});
    Database db;
    db.path = path_;
    if (root->Attribute("version") != nullptr) {
      const Quantity v = Number(root, "version", "schema version");
      if (v.value != 1.0) Fail(root, "unsupported schema version " + v.text + " (this shipfit reads 1)");
    }
    std::set<std::string> ids;
    for (const XMLElement* e = root->FirstChildElement(); e != nullptr; e = e->NextSiblingElement()) {
      if (std::string(e->Name()) != "ship") Fail(e, "unknown element (expected <ship>)");
      Ship ship = ReadShip(e);
      if (!ids.insert(ship.id).second) Fail(e, "duplicate ship id '" + ship.id + "'");
      db.ships.push_back(std::move(ship));
    }
    if (db.ships.empty()) throw InputError(path_ + ": the database holds no ship");
    return db;
  }

 private:
  std::string path_;
};

void Indent(std::string* out, int level) { out->append(static_cast<std::size_t>(2 * level), ' '); }

std::string Escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

}  // namespace

Database ParseDatabase(const std::string& xml_text, const std::string& path) {
  return Reader(path).Read(xml_text);
}

Database ReadDatabase(const std::string& path) { return ParseDatabase(ReadFile(path), path); }

std::string DatabaseToXml(const Database& db) {
  std::string out = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  out += "<shipfit_database version=\"" + std::to_string(db.schema_version) + "\">\n";
  for (const Ship& ship : db.ships) {
    Indent(&out, 1);
    out += "<ship id=\"" + Escape(ship.id) + "\"";
    if (!ship.name.empty()) out += " name=\"" + Escape(ship.name) + "\"";
    out += ">\n";
    if (!ship.source.empty()) {
      Indent(&out, 2);
      out += "<source>" + Escape(ship.source) + "</source>\n";
    }
    Indent(&out, 2);
    out += "<particulars>\n";
    for (const Particular& p : ship.particulars) {
      std::string unit;
      for (const auto& k : Ship::KnownParticulars()) {
        if (p.name == k.name) unit = k.unit;
      }
      Indent(&out, 3);
      out += "<particular name=\"" + Escape(p.name) + "\" value=\"" + Escape(p.quantity.text) +
             "\" unit=\"" + Escape(unit) + "\"/>\n";
    }
    Indent(&out, 2);
    out += "</particulars>\n";
    for (const CoefficientSet& set : ship.sets) {
      Indent(&out, 2);
      out += "<coefficient_set name=\"" + Escape(set.name) + "\" model=\"" +
             EnumToString(kModelKindTable, set.model) + "\" normalisation=\"" +
             EnumToString(kSpeedNormalisationTable, set.normalisation) + "\" rigid_body=\"" +
             EnumToString(kRigidBodyTermsTable, set.rigid_body) + "\" rudder_sign=\"" +
             EnumToString(kRudderSignTable, set.rudder_sign) + "\">\n";
      if (!set.citation.empty()) {
        Indent(&out, 3);
        out += "<citation>" + Escape(set.citation) + "</citation>\n";
      }
      for (const Coefficient& c : set.coefficients) {
        Indent(&out, 3);
        out += "<coefficient name=\"" + Escape(c.name) + "\" value=\"" + Escape(c.quantity.text) + "\"";
        if (c.std_error) out += " std_error=\"" + Escape(c.std_error->text) + "\"";
        out += " provenance=\"" + EnumToString(kProvenanceTable, c.provenance) + "\"";
        if (!c.source.empty()) out += " source=\"" + Escape(c.source) + "\"";
        if (!c.date.empty()) out += " date=\"" + Escape(c.date) + "\"";
        out += "/>\n";
      }
      Indent(&out, 2);
      out += "</coefficient_set>\n";
    }
    Indent(&out, 1);
    out += "</ship>\n";
  }
  out += "</shipfit_database>\n";
  return out;
}

void WriteDatabase(const Database& db, const std::string& path, bool keep_backup) {
  // Validate what we are about to write by parsing it back: the file on disk is never invalid.
  const std::string xml = DatabaseToXml(db);
  ParseDatabase(xml, path + " (about to be written)");
  WriteFileAtomically(path, xml, keep_backup);
}

}  // namespace shipfit
