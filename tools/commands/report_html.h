// HTML building blocks of `shipfit report`: one self-contained page (inline CSS, inline SVG, a tiny
// inline script that records errors and checks that every plot rendered; a Content-Security-Policy
// that forbids every network request). docs/report.md describes the page.
#ifndef SHIPFIT_TOOLS_COMMANDS_REPORT_HTML_H_
#define SHIPFIT_TOOLS_COMMANDS_REPORT_HTML_H_

#include <string>
#include <vector>

#include "shipfit/plotting/figure.h"

namespace shipfit::tools::html {

// Escapes text for HTML content and attribute values.
std::string Esc(const std::string& text);

// A number for a table: %.*g with `significant` digits, U+2212 for the minus sign; "–" for NaN.
std::string Num(double value, int significant = 4);
// A fixed-decimals number, e.g. Fixed(3.14159, 2) = "3.14"; "–" for NaN.
std::string Fixed(double value, int decimals);
// A percentage with sign, e.g. "+12.3 %".
std::string Percent(double value, int decimals = 1);

// "pass" / "fail" / "warn" / "info" badge.
std::string Badge(const std::string& kind, const std::string& text);

// A table cell: text (already HTML) and whether it is numeric (right-aligned).
struct Cell {
  std::string html;
  bool numeric = false;
  std::string css_class;
  std::string style;  // inline CSS of the cell
  Cell(std::string h) : html(std::move(h)) {}  // NOLINT
  Cell(const char* h) : html(h) {}              // NOLINT
  Cell(std::string h, bool num, std::string cls = "") : html(std::move(h)), numeric(num), css_class(std::move(cls)) {}
};
inline Cell N(const std::string& h) { return Cell(h, true); }

class Table {
 public:
  explicit Table(std::vector<Cell> header, std::string css_class = "");
  void Row(std::vector<Cell> cells, const std::string& css_class = "");
  std::string Html() const;
  bool empty() const { return rows_.empty(); }

 private:
  std::vector<Cell> header_;
  std::string css_class_;
  std::vector<std::pair<std::vector<Cell>, std::string>> rows_;
};

// The figures of the page, numbered in order.
class Figures {
 public:
  // <figure id="fig-ID"> with the inline SVG (data-plot="ID") and "Figure N. caption".
  std::string Add(const plot::Figure& figure, const std::string& id, const std::string& caption_html);
  // "Figure N" of an id added before (or "" when unknown).
  std::string Ref(const std::string& id) const;
  const std::vector<std::string>& ids() const { return ids_; }

 private:
  std::vector<std::string> ids_;
};

// The whole page: head with style and script, body with `body_html`.
std::string Page(const std::string& title, const std::string& body_html);

}  // namespace shipfit::tools::html

#endif  // SHIPFIT_TOOLS_COMMANDS_REPORT_HTML_H_
