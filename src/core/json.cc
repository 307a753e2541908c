#include "shipfit/core/json.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "shipfit/core/error.h"

namespace shipfit {

Json::Json(const std::vector<double>& values) : type_(Type::kArray) {
  for (double v : values) items_.emplace_back(v);
}

Json Json::Object() {
  Json j;
  j.type_ = Type::kObject;
  return j;
}

Json Json::Array() {
  Json j;
  j.type_ = Type::kArray;
  return j;
}

Json& Json::Set(const std::string& key, Json value) {
  SHIPFIT_CHECK(type_ == Type::kObject);
  for (auto& m : members_) {
    if (m.first == key) {
      m.second = std::move(value);
      return *this;
    }
  }
  members_.emplace_back(key, std::move(value));
  return *this;
}

Json& Json::Push(Json value) {
  SHIPFIT_CHECK(type_ == Type::kArray);
  items_.push_back(std::move(value));
  return *this;
}

bool Json::Has(const std::string& key) const {
  for (const auto& m : members_) {
    if (m.first == key) return true;
  }
  return false;
}

const Json& Json::operator[](const std::string& key) const {
  static const Json null_value;
  for (const auto& m : members_) {
    if (m.first == key) return m.second;
  }
  return null_value;
}

const Json& Json::operator[](std::size_t index) const {
  static const Json null_value;
  return index < items_.size() ? items_[index] : null_value;
}

std::size_t Json::size() const {
  return type_ == Type::kArray ? items_.size() : (type_ == Type::kObject ? members_.size() : 0);
}

namespace {

void DumpString(const std::string& s, std::string* out) {
  *out += '"';
  for (char c : s) {
    switch (c) {
      case '"': *out += "\\\""; break;
      case '\\': *out += "\\\\"; break;
      case '\n': *out += "\\n"; break;
      case '\t': *out += "\\t"; break;
      case '\r': *out += "\\r"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char buf[8];
          std::snprintf(buf, sizeof(buf), "\\u%04x", c);
          *out += buf;
        } else {
          *out += c;
        }
    }
  }
  *out += '"';
}

}  // namespace

void Json::DumpTo(std::string* out, int indent, int depth) const {
  const std::string pad = indent > 0 ? "\n" + std::string(static_cast<std::size_t>(indent * (depth + 1)), ' ') : "";
  const std::string end_pad = indent > 0 ? "\n" + std::string(static_cast<std::size_t>(indent * depth), ' ') : "";
  switch (type_) {
    case Type::kNull: *out += "null"; break;
    case Type::kBool: *out += bool_ ? "true" : "false"; break;
    case Type::kNumber: {
      if (!std::isfinite(number_)) {
        *out += "null";
      } else {
        char buf[40];
        std::snprintf(buf, sizeof(buf), "%.12g", number_);
        *out += buf;
      }
      break;
    }
    case Type::kString: DumpString(string_, out); break;
    case Type::kArray: {
      // Arrays of numbers stay on one line.
      bool flat = true;
      for (const auto& item : items_) flat = flat && item.type_ != Type::kArray && item.type_ != Type::kObject;
      *out += '[';
      for (std::size_t i = 0; i < items_.size(); ++i) {
        if (i > 0) *out += flat ? ", " : ",";
        if (!flat) *out += pad;
        items_[i].DumpTo(out, indent, depth + 1);
      }
      if (!flat && !items_.empty()) *out += end_pad;
      *out += ']';
      break;
    }
    case Type::kObject: {
      *out += '{';
      for (std::size_t i = 0; i < members_.size(); ++i) {
        if (i > 0) *out += ',';
        *out += pad;
        DumpString(members_[i].first, out);
        *out += indent > 0 ? ": " : ":";
        members_[i].second.DumpTo(out, indent, depth + 1);
      }
      if (!members_.empty()) *out += end_pad;
      *out += '}';
      break;
    }
  }
}

std::string Json::Dump(int indent) const {
  std::string out;
  DumpTo(&out, indent, 0);
  out += '\n';
  return out;
}

namespace {

class Parser {
 public:
  Parser(const std::string& text, const std::string& source) : text_(text), source_(source) {}

  Json ParseDocument() {
    Json value = ParseValue();
    SkipBlanks();
    if (pos_ != text_.size()) Fail("trailing characters");
    return value;
  }

 private:
  [[noreturn]] void Fail(const std::string& what) {
    int line = 1;
    for (std::size_t i = 0; i < pos_ && i < text_.size(); ++i) line += text_[i] == '\n';
    throw InputError(Where(source_, line, "malformed JSON: " + what));
  }
  void SkipBlanks() {
    while (pos_ < text_.size() && (text_[pos_] == ' ' || text_[pos_] == '\n' || text_[pos_] == '\t' ||
                                   text_[pos_] == '\r')) {
      ++pos_;
    }
  }
  bool Consume(const char* word) {
    const std::string w(word);
    if (text_.compare(pos_, w.size(), w) == 0) {
      pos_ += w.size();
      return true;
    }
    return false;
  }
  std::string ParseString() {
    if (text_[pos_] != '"') Fail("expected a string");
    ++pos_;
    std::string s;
    while (pos_ < text_.size() && text_[pos_] != '"') {
      char c = text_[pos_++];
      if (c == '\\') {
        if (pos_ >= text_.size()) Fail("unterminated escape");
        const char e = text_[pos_++];
        switch (e) {
          case 'n': s += '\n'; break;
          case 't': s += '\t'; break;
          case 'r': s += '\r'; break;
          case 'b': s += '\b'; break;
          case 'f': s += '\f'; break;
          case 'u': {
            if (pos_ + 4 > text_.size()) Fail("bad \\u escape");
            const int code = std::stoi(text_.substr(pos_, 4), nullptr, 16);
            pos_ += 4;
            if (code < 0x80) s += static_cast<char>(code);
            else s += '?';
            break;
          }
          default: s += e;
        }
      } else {
        s += c;
      }
    }
    if (pos_ >= text_.size()) Fail("unterminated string");
    ++pos_;
    return s;
  }
  Json ParseValue() {
    SkipBlanks();
    if (pos_ >= text_.size()) Fail("unexpected end");
    const char c = text_[pos_];
    if (c == '{') {
      ++pos_;
      Json obj = Json::Object();
      SkipBlanks();
      if (pos_ < text_.size() && text_[pos_] == '}') {
        ++pos_;
        return obj;
      }
      while (true) {
        SkipBlanks();
        std::string key = ParseString();
        SkipBlanks();
        if (pos_ >= text_.size() || text_[pos_] != ':') Fail("expected ':'");
        ++pos_;
        obj.Set(key, ParseValue());
        SkipBlanks();
        if (pos_ < text_.size() && text_[pos_] == ',') { ++pos_; continue; }
        if (pos_ < text_.size() && text_[pos_] == '}') { ++pos_; return obj; }
        Fail("expected ',' or '}'");
      }
    }
    if (c == '[') {
      ++pos_;
      Json arr = Json::Array();
      SkipBlanks();
      if (pos_ < text_.size() && text_[pos_] == ']') {
        ++pos_;
        return arr;
      }
      while (true) {
        arr.Push(ParseValue());
        SkipBlanks();
        if (pos_ < text_.size() && text_[pos_] == ',') { ++pos_; continue; }
        if (pos_ < text_.size() && text_[pos_] == ']') { ++pos_; return arr; }
        Fail("expected ',' or ']'");
      }
    }
    if (c == '"') return Json(ParseString());
    if (Consume("true")) return Json(true);
    if (Consume("false")) return Json(false);
    if (Consume("null")) return Json();
    const char* begin = text_.c_str() + pos_;
    char* end = nullptr;
    const double x = std::strtod(begin, &end);
    if (end == begin) Fail("unexpected character");
    pos_ += static_cast<std::size_t>(end - begin);
    return Json(x);
  }

  const std::string& text_;
  const std::string& source_;
  std::size_t pos_ = 0;
};

}  // namespace

Json Json::Parse(const std::string& text, const std::string& source) {
  return Parser(text, source).ParseDocument();
}

}  // namespace shipfit
