#include "shipfit/coefficients/database.h"

#include <cstdio>
#include <set>

#include <tinyxml2.h>

#include "shipfit/coefficients/schema.h"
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

const FamilyTraits& CoefficientSet::family() const {
  const FamilyTraits* traits = FindFamilyOfModel(model);
  if (traits == nullptr) {
    throw InputError("set '" + name + "': attribute model='" + model + "' is not " + ModelAttributeChoices());
  }
  return *traits;
}

bool CoefficientSet::LinearTermsOnly() const {
  const ModelAttribute* attribute = family().FindModel(model);
  return attribute != nullptr && attribute->linear_terms_only;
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
      // MMG family (docs/mmg.md) and filling (docs/filling.md).
      {"D_P", "m", "propeller diameter"},
      {"P_D", "-", "propeller pitch ratio P/D"},
      {"AE_A0", "-", "propeller expanded blade area ratio A_E/A_0"},
      {"blades", "-", "number of propeller blades"},
      {"H_R", "m", "rudder span"},
      {"A_R", "m^2", "movable rudder area"},
      {"rudder_aspect_ratio", "-", "rudder aspect ratio (Fujii's f_alpha when falpha is not given)"},
      {"trim", "m", "trim (stern down positive)"},
      {"n0", "1/s", "propeller revolutions that belong to U0 (Abkowitz: U_ref = U0 n / n0)"},
      // Wind (docs/environment.md), any family.
      {"A_T", "m^2", "frontal projected windage area"},
      {"A_L", "m^2", "lateral projected windage area"},
      {"rho_air", "kg/m^3", "air density (default 1.225)"},
      // Windage geometry of Fujiwara's regression (docs/harbour.md, the harbour family's wind).
      {"A_OD", "m^2", "lateral projected area of the superstructure and deck items"},
      {"LCW", "m", "midship to the centroid of A_L (forward positive)"},
      {"LCBR", "m", "midship to the centroid of A_OD (forward positive)"},
      {"HBR", "m", "height of the top of the superstructure above the waterline"},
      {"HC", "m", "height of the centroid of A_L above the waterline"},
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
  particulars.push_back(Particular{n, Quantity::FromValue(value), 0, {}});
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
using tinyxml2::XMLNode;

// ---- characters --------------------------------------------------------------------------------

// Decodes the UTF-8 sequence at text[*i] and advances *i. False for a malformed sequence
// (overlong, truncated, above U+10FFFF); surrogates are returned as such, for the caller to refuse.
bool NextCodePoint(const std::string& text, std::size_t* i, unsigned* code) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
  const unsigned char b0 = byte(*i);
  int extra = 0;
  unsigned min = 0;
  if (b0 < 0x80) {
    *code = b0;
    ++*i;
    return true;
  } else if ((b0 & 0xE0) == 0xC0) {
    extra = 1, min = 0x80, *code = b0 & 0x1F;
  } else if ((b0 & 0xF0) == 0xE0) {
    extra = 2, min = 0x800, *code = b0 & 0x0F;
  } else if ((b0 & 0xF8) == 0xF0) {
    extra = 3, min = 0x10000, *code = b0 & 0x07;
  } else {
    return false;
  }
  if (*i + static_cast<std::size_t>(extra) >= text.size()) return false;  // truncated
  for (int k = 1; k <= extra; ++k) {
    const unsigned char b = byte(*i + static_cast<std::size_t>(k));
    if ((b & 0xC0) != 0x80) return false;
    *code = (*code << 6) | (b & 0x3F);
  }
  if (*code < min || *code > 0x10FFFF) return false;
  *i += static_cast<std::size_t>(extra) + 1;
  return true;
}

// XML 1.0 Char: #x9 | #xA | #xD | [#x20-#xD7FF] | [#xE000-#xFFFD] | [#x10000-#x10FFFF].
bool IsXmlChar(unsigned c) {
  return c == 0x9 || c == 0xA || c == 0xD || (c >= 0x20 && c <= 0xD7FF) || (c >= 0xE000 && c <= 0xFFFD) ||
         (c >= 0x10000 && c <= 0x10FFFF);
}

std::string CodePointName(unsigned c) {
  char buf[16];
  std::snprintf(buf, sizeof(buf), "U+%04X", c);
  return buf;
}

// Empty when `text` is valid UTF-8 made of XML 1.0 characters; else what is wrong, and *where is
// the byte offset.
std::string CheckXmlText(const std::string& text, std::size_t* where) {
  std::size_t i = 0;
  while (i < text.size()) {
    const std::size_t start = i;
    unsigned code = 0;
    if (!NextCodePoint(text, &i, &code)) {
      *where = start;
      char buf[8];
      std::snprintf(buf, sizeof(buf), "0x%02X", static_cast<unsigned char>(text[start]));
      return std::string("invalid UTF-8 (byte ") + buf + "); shipfit reads UTF-8 files";
    }
    if (!IsXmlChar(code)) {
      *where = start;
      return "the character " + CodePointName(code) +
             (code < 0x20 ? " (a control character)" : "") + " is not allowed in XML 1.0";
    }
  }
  return "";
}

// The text tinyxml2 parses: the byte-order mark dropped and line ends normalised (XML 1.0 §2.11:
// CRLF and a lone CR are read as LF). @throws InputError for a UTF-16/32 file, invalid UTF-8 or a
// forbidden character (naming the line), or text larger than kMaxDatabaseBytes.
std::string PrepareText(const std::string& raw, const std::string& path) {
  if (raw.size() > kMaxDatabaseBytes) {
    throw InputError(path + ": the database is larger than " + std::to_string(kMaxDatabaseBytes >> 20) +
                     " MiB, the limit; is it the right file?");
  }
  std::size_t begin = 0;
  if (raw.compare(0, 3, "\xEF\xBB\xBF") == 0) {
    begin = 3;
  } else if (raw.compare(0, 2, "\xFE\xFF") == 0 || raw.compare(0, 2, "\xFF\xFE") == 0 ||
             raw.compare(0, 4, std::string("\0\0\xFE\xFF", 4)) == 0) {
    throw InputError(path + ": the file is UTF-16 or UTF-32 encoded; shipfit reads UTF-8 (save it as UTF-8)");
  }
  std::string text;
  text.reserve(raw.size() - begin);
  for (std::size_t i = begin; i < raw.size(); ++i) {
    if (raw[i] == '\r') {
      text += '\n';
      if (i + 1 < raw.size() && raw[i + 1] == '\n') ++i;
    } else {
      text += raw[i];
    }
  }
  std::size_t where = 0;
  const std::string why = CheckXmlText(text, &where);
  if (!why.empty()) {
    int line = 1;
    for (std::size_t i = 0; i < where; ++i) line += text[i] == '\n';
    throw InputError(Where(path, line, why));
  }
  return text;
}

bool LooksHexadecimal(const std::string& text) {
  std::size_t i = text[0] == '+' || text[0] == '-' ? 1 : 0;
  return text.size() > i + 1 && text[i] == '0' && (text[i + 1] == 'x' || text[i + 1] == 'X');
}

// ---- reader ------------------------------------------------------------------------------------

class Reader {
 public:
  explicit Reader(const std::string& path) : path_(path) {}

  [[noreturn]] void Fail(const XMLElement* e, const std::string& what) const {
    throw InputError(Where(path_, e != nullptr ? e->GetLineNum() : 0,
                           "<" + std::string(e != nullptr ? e->Name() : "?") + ">: " + what));
  }

  // A string read from an attribute or element text: character references (&#1;) can bring in
  // characters XML 1.0 forbids, which the raw-text check cannot see.
  std::string Checked(const XMLElement* e, const std::string& what, const std::string& value) const {
    std::size_t where = 0;
    const std::string why = CheckXmlText(value, &where);
    if (!why.empty()) Fail(e, what + ": " + why + " (written as a character reference)");
    return value;
  }

  // Every attribute must be one of `allowed`.
  void CheckAttributes(const XMLElement* e, const std::set<std::string>& allowed) const {
    for (const XMLAttribute* a = e->FirstAttribute(); a != nullptr; a = a->Next()) {
      if (allowed.count(a->Name()) == 0) {
        std::vector<std::string> names(allowed.begin(), allowed.end());
        Fail(e, "unknown attribute '" + std::string(a->Name()) + "' (expected " + JoinNames(names) + ")");
      }
      Checked(e, std::string("attribute ") + a->Name(), a->Value());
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

  std::string Text(const XMLElement* e) const {
    return e->GetText() != nullptr ? Checked(e, "text", Trim(e->GetText())) : "";
  }

  Quantity Number(const XMLElement* e, const char* attribute, const std::string& what) const {
    Quantity q;
    q.text = Trim(Required(e, attribute));
    if (!ParseDecimal(q.text, &q.value)) {
      Fail(e, what + ": value '" + q.text + "' is not a finite number" +
                  (!q.text.empty() && LooksHexadecimal(q.text)
                       ? " (hexadecimal is not accepted: write it in decimal)"
                       : std::string()));
    }
    return q;
  }

  template <typename E, std::size_t N>
  E Enum(const XMLElement* e, const char* attribute, const EnumEntry<E> (&table)[N],
         const std::string& expected = "") const {
    const std::string text = Required(e, attribute);
    E value;
    if (!EnumFromString(table, text, &value)) {
      Fail(e, std::string("attribute ") + attribute + "='" + text + "' is not " +
                  (expected.empty() ? JoinNames(EnumNames(table)) : expected));
    }
    return value;
  }

  Coefficient ReadCoefficient(const XMLElement* e, const FamilyTraits& family) const {
    CheckAttributes(e, {"name", "value", "std_error", "provenance", "source", "date"});
    Coefficient c;
    c.name = Required(e, "name");
    c.line = e->GetLineNum();
    std::string why;
    if (!AcceptsCoefficient(family, c.name, &why)) Fail(e, "unknown coefficient name: " + why);
    if (family.abkowitz_terms && !IsWindCoefficient(c.name)) ParseTermName(c.name, &c.term, &why);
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
    set.model = Required(e, "model");
    const FamilyTraits* found = FindFamilyOfModel(set.model);
    if (found == nullptr) Fail(e, "attribute model='" + set.model + "' is not " + ModelAttributeChoices());
    const FamilyTraits& traits = *found;
    if (traits.abkowitz_terms) {
      set.normalisation = Enum(e, "normalisation", kSpeedNormalisationTable);
      set.rigid_body = Enum(e, "rigid_body", kRigidBodyTermsTable);
      set.rudder_sign = Enum(e, "rudder_sign", kRudderSignTable);
    } else {
      // MMG: the prime system is fixed (docs/mmg.md) and the rudder is starboard positive.
      for (const char* a : {"normalisation", "rigid_body"}) {
        if (e->Attribute(a) != nullptr) {
          Fail(e, std::string("attribute ") + a + " belongs to Abkowitz sets, not to model=\"" + set.model + "\"");
        }
      }
      if (e->Attribute("rudder_sign") != nullptr) set.rudder_sign = Enum(e, "rudder_sign", kRudderSignTable);
      if (set.rudder_sign != RudderSign::kStarboard) {
        Fail(e, "a set of model=\"" + set.model + "\" is starboard positive (rudder_sign=\"starboard\")");
      }
    }
    std::set<std::string> canonical;
    std::vector<std::string> pending;  // comments waiting for the element they precede
    for (const XMLNode* n = e->FirstChild(); n != nullptr; n = n->NextSibling()) {
      if (n->ToComment() != nullptr) {
        pending.push_back(n->Value());
        continue;
      }
      const XMLElement* c = n->ToElement();
      if (c == nullptr) continue;
      const std::string tag = c->Name();
      if (tag == "citation") {
        set.citation = Text(c);
        set.citation_comments = std::move(pending);
      } else if (tag == "coefficient") {
        Coefficient coefficient = ReadCoefficient(c, traits);
        const bool monomial = traits.abkowitz_terms && !IsWindCoefficient(coefficient.name);
        const std::string key = monomial ? CanonicalTermName(coefficient.term) : "#" + coefficient.name;
        if (!canonical.insert(key).second) {
          Fail(c, "duplicate coefficient " + coefficient.name + " in set '" + set.name +
                      "' (same term as an earlier coefficient)");
        }
        if (traits.FindModel(set.model)->linear_terms_only && monomial && !coefficient.term.IsLinear()) {
          Fail(c, "coefficient " + coefficient.name + " is not a linear term, but set '" + set.name +
                      "' declares model=\"linear\"");
        }
        coefficient.comments = std::move(pending);
        set.coefficients.push_back(std::move(coefficient));
      } else {
        Fail(c, "unknown element in <coefficient_set> (expected <citation> or <coefficient>)");
      }
      pending.clear();
    }
    set.trailing_comments = std::move(pending);
    // An MMG set may be declared empty, to be filled from the particulars (shipfit fill).
    if (set.coefficients.empty() && !traits.may_be_empty) Fail(e, "set '" + set.name + "' has no coefficient");
    return set;
  }

  void ReadParticulars(const XMLElement* c, Ship* ship) const {
    std::vector<std::string> pending;
    for (const XMLNode* n = c->FirstChild(); n != nullptr; n = n->NextSibling()) {
      if (n->ToComment() != nullptr) {
        pending.push_back(n->Value());
        continue;
      }
      const XMLElement* p = n->ToElement();
      if (p == nullptr) continue;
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
      if (ship->FindParticular(particular.name) != nullptr) {
        Fail(p, "duplicate particular " + particular.name);
      }
      particular.quantity = Number(p, "value", "particular " + particular.name);
      particular.comments = std::move(pending);
      pending.clear();
      ship->particulars.push_back(particular);
    }
    ship->particulars_trailing_comments.insert(ship->particulars_trailing_comments.end(), pending.begin(),
                                               pending.end());
  }

  Ship ReadShip(const XMLElement* e) const {
    CheckAttributes(e, {"id", "name"});
    Ship ship;
    ship.line = e->GetLineNum();
    ship.id = Required(e, "id");
    ship.name = Optional(e, "name");
    std::set<std::string> set_names;
    std::vector<std::string> pending;
    for (const XMLNode* n = e->FirstChild(); n != nullptr; n = n->NextSibling()) {
      if (n->ToComment() != nullptr) {
        pending.push_back(n->Value());
        continue;
      }
      const XMLElement* c = n->ToElement();
      if (c == nullptr) continue;
      const std::string tag = c->Name();
      if (tag == "source") {
        ship.source = Text(c);
        ship.source_comments.insert(ship.source_comments.end(), pending.begin(), pending.end());
      } else if (tag == "particulars") {
        ReadParticulars(c, &ship);
        ship.particulars_comments.insert(ship.particulars_comments.end(), pending.begin(), pending.end());
      } else if (tag == "coefficient_set") {
        CoefficientSet set = ReadSet(c);
        if (!set_names.insert(set.name).second) Fail(c, "duplicate coefficient set '" + set.name + "'");
        set.comments = pending;
        ship.sets.push_back(std::move(set));
      } else {
        Fail(c, "unknown element in <ship> (expected <source>, <particulars> or <coefficient_set>)");
      }
      pending.clear();
    }
    ship.trailing_comments = std::move(pending);
    for (const char* required : {"L", "U0"}) {
      if (ship.FindParticular(required) == nullptr) {
        Fail(e, "ship '" + ship.id + "': missing particular " + required);
      }
    }
    const auto range = [&](const char* name, double max, const char* unit) {
      const Particular* p = ship.FindParticular(name);
      if (!(p->quantity.value > 0)) Fail(e, "ship '" + ship.id + "': particular " + name + " must be positive");
      if (p->quantity.value > max) {
        char limit[32];
        std::snprintf(limit, sizeof(limit), "%g", max);
        throw InputError(Where(path_, p->line, "<particular>: ship '" + ship.id + "': particular " + name + " = " +
                                                   p->quantity.text + " " + unit + " is out of range (0, " + limit +
                                                   "] " + unit));
      }
    };
    range("L", kMaxShipLength, "m");
    range("U0", kMaxDesignSpeed, "m/s");
    return ship;
  }

  Database Read(const std::string& raw) const {
    const std::string text = PrepareText(raw, path_);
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
    bool after_root = false;
    for (const XMLNode* n = doc.FirstChild(); n != nullptr; n = n->NextSibling()) {
      if (n == root) after_root = true;
      if (n->ToComment() != nullptr) (after_root ? db.end_comments : db.comments).push_back(n->Value());
    }
    if (root->Attribute("version") != nullptr) {
      const Quantity v = Number(root, "version", "schema version");
      if (v.value != 1.0) Fail(root, "unsupported schema version " + v.text + " (this shipfit reads 1)");
    }
    std::set<std::string> ids;
    std::vector<std::string> pending;
    for (const XMLNode* n = root->FirstChild(); n != nullptr; n = n->NextSibling()) {
      if (n->ToComment() != nullptr) {
        pending.push_back(n->Value());
        continue;
      }
      const XMLElement* e = n->ToElement();
      if (e == nullptr) continue;
      if (std::string(e->Name()) != "ship") Fail(e, "unknown element (expected <ship>)");
      Ship ship = ReadShip(e);
      if (!ids.insert(ship.id).second) Fail(e, "duplicate ship id '" + ship.id + "'");
      ship.comments = std::move(pending);
      pending.clear();
      db.ships.push_back(std::move(ship));
    }
    db.trailing_comments = std::move(pending);
    if (db.ships.empty()) throw InputError(path_ + ": the database holds no ship");
    return db;
  }

 private:
  std::string path_;
};

// ---- writer ------------------------------------------------------------------------------------

void Indent(std::string* out, int level) { out->append(static_cast<std::size_t>(2 * level), ' '); }

// Escapes text for an attribute value (in_attribute) or element content. Tabs and line breaks in
// attributes, and carriage returns anywhere, become character references: a reader would
// otherwise normalise them to spaces or line feeds.
std::string Escape(const std::string& s, bool in_attribute = true) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += in_attribute ? "&quot;" : "\""; break;
      case '\r': out += "&#13;"; break;
      case '\n': out += in_attribute ? "&#10;" : "\n"; break;
      case '\t': out += in_attribute ? "&#9;" : "\t"; break;
      default: out += c;
    }
  }
  return out;
}

void Comments(const std::vector<std::string>& comments, int level, std::string* out) {
  for (const std::string& c : comments) {
    // XML 1.0 forbids "--" inside a comment and a comment ending in "-": a hyphen pair is written
    // "- -" (tinyxml2 reads such comments; xmllint and Python's parsers refuse them).
    std::string text = c;
    for (std::size_t at = text.find("--"); at != std::string::npos; at = text.find("--", at)) {
      text.insert(at + 1, " ");
    }
    if (!text.empty() && text.back() == '-') text += ' ';
    Indent(out, level);
    *out += "<!--" + text + "-->\n";
  }
}

}  // namespace

Database ParseDatabase(const std::string& xml_text, const std::string& path) {
  return Reader(path).Read(xml_text);
}

Database ReadDatabase(const std::string& path) { return ParseDatabase(ReadFile(path, kMaxDatabaseBytes), path); }

std::string DatabaseToXml(const Database& db) {
  std::string out = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  Comments(db.comments, 0, &out);
  out += "<shipfit_database version=\"" + std::to_string(db.schema_version) + "\">\n";
  for (const Ship& ship : db.ships) {
    Comments(ship.comments, 1, &out);
    Indent(&out, 1);
    out += "<ship id=\"" + Escape(ship.id) + "\"";
    if (!ship.name.empty()) out += " name=\"" + Escape(ship.name) + "\"";
    out += ">\n";
    Comments(ship.source_comments, 2, &out);
    if (!ship.source.empty()) {
      Indent(&out, 2);
      out += "<source>" + Escape(ship.source, false) + "</source>\n";
    }
    Comments(ship.particulars_comments, 2, &out);
    Indent(&out, 2);
    out += "<particulars>\n";
    for (const Particular& p : ship.particulars) {
      std::string unit;
      for (const auto& k : Ship::KnownParticulars()) {
        if (p.name == k.name) unit = k.unit;
      }
      Comments(p.comments, 3, &out);
      Indent(&out, 3);
      out += "<particular name=\"" + Escape(p.name) + "\" value=\"" + Escape(p.quantity.text) +
             "\" unit=\"" + Escape(unit) + "\"/>\n";
    }
    Comments(ship.particulars_trailing_comments, 3, &out);
    Indent(&out, 2);
    out += "</particulars>\n";
    for (const CoefficientSet& set : ship.sets) {
      Comments(set.comments, 2, &out);
      Indent(&out, 2);
      out += "<coefficient_set name=\"" + Escape(set.name) + "\" model=\"" + Escape(set.model) +
             "\"";
      if (set.family().abkowitz_terms) {
        out += " normalisation=\"" + EnumToString(kSpeedNormalisationTable, set.normalisation) + "\" rigid_body=\"" +
               EnumToString(kRigidBodyTermsTable, set.rigid_body) + "\" rudder_sign=\"" +
               EnumToString(kRudderSignTable, set.rudder_sign) + "\"";
      }
      out += ">\n";
      Comments(set.citation_comments, 3, &out);
      if (!set.citation.empty()) {
        Indent(&out, 3);
        out += "<citation>" + Escape(set.citation, false) + "</citation>\n";
      }
      for (const Coefficient& c : set.coefficients) {
        Comments(c.comments, 3, &out);
        Indent(&out, 3);
        out += "<coefficient name=\"" + Escape(c.name) + "\" value=\"" + Escape(c.quantity.text) + "\"";
        if (c.std_error) out += " std_error=\"" + Escape(c.std_error->text) + "\"";
        out += " provenance=\"" + EnumToString(kProvenanceTable, c.provenance) + "\"";
        if (!c.source.empty()) out += " source=\"" + Escape(c.source) + "\"";
        if (!c.date.empty()) out += " date=\"" + Escape(c.date) + "\"";
        out += "/>\n";
      }
      Comments(set.trailing_comments, 3, &out);
      Indent(&out, 2);
      out += "</coefficient_set>\n";
    }
    Comments(ship.trailing_comments, 2, &out);
    Indent(&out, 1);
    out += "</ship>\n";
  }
  Comments(db.trailing_comments, 1, &out);
  out += "</shipfit_database>\n";
  Comments(db.end_comments, 0, &out);
  return out;
}

void WriteDatabase(const Database& db, const std::string& path, bool keep_backup) {
  // Validate what we are about to write by parsing it back: the file on disk is never invalid.
  const std::string xml = DatabaseToXml(db);
  ParseDatabase(xml, path + " (about to be written)");
  WriteFileAtomically(path, xml, keep_backup);
}

}  // namespace shipfit
