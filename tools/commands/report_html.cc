#include "commands/report_html.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>

namespace shipfit::tools::html {

namespace {

const char* const kMinus = "\xE2\x88\x92";
const char* const kDash = "\xE2\x80\x93";

std::string Minus(std::string s) {
  if (!s.empty() && s[0] == '-') s = kMinus + s.substr(1);
  const auto e = s.find("e-");
  if (e != std::string::npos) s.replace(e, 2, std::string("e") + kMinus);
  return s;
}

// The page style: screen and print. Colours: Okabe-Ito (blue, bluish green, vermillion, orange).
const char* const kStyle = R"CSS(
:root { --ink: #222; --muted: #555; --rule: #dcdcdc; --blue: #0072B2; --green: #009E73; --vermillion: #D55E00;
        --orange: #E69F00; --sky: #56B4E9; }
* { box-sizing: border-box; }
html { -webkit-text-size-adjust: 100%; }
body { margin: 0; background: #eceff1; color: var(--ink); font-family: "DejaVu Sans", Helvetica, Arial, sans-serif;
       font-size: 14.5px; line-height: 1.5; }
main { max-width: 1000px; margin: 0 auto; background: #fff; padding: 28px 44px 64px; box-shadow: 0 0 12px #0002; }
header.report { border-bottom: 3px solid var(--blue); padding-bottom: 14px; margin-bottom: 18px; }
header.report .kicker { text-transform: uppercase; letter-spacing: 0.08em; font-size: 12px; color: var(--blue);
                        font-weight: bold; }
h1 { font-size: 27px; line-height: 1.2; margin: 4px 0 6px; }
h2 { font-size: 21px; margin: 44px 0 10px; padding-bottom: 4px; border-bottom: 2px solid var(--rule); }
h3 { font-size: 16.5px; margin: 28px 0 8px; }
h4 { font-size: 14.5px; margin: 18px 0 6px; }
p { margin: 8px 0; }
.meta { color: var(--muted); font-size: 13px; }
a { color: var(--blue); }
nav.toc { background: #f6f8fa; border: 1px solid var(--rule); border-radius: 4px; padding: 10px 18px; margin: 16px 0; }
nav.toc ol { margin: 4px 0; padding-left: 20px; columns: 2; }
nav.toc li { margin: 2px 0; }
table { border-collapse: collapse; margin: 10px 0 18px; font-size: 13px; }
table.wide { width: 100%; }
th, td { padding: 4px 10px; border-bottom: 1px solid var(--rule); text-align: left; vertical-align: top; }
thead th { background: #f1f3f5; border-bottom: 2px solid #b8bec4; white-space: nowrap; }
td.num, th.num { text-align: right; font-variant-numeric: tabular-nums; white-space: nowrap; }
tr.group td { background: #fafafa; font-weight: bold; }
td.small, .small { font-size: 12px; color: var(--muted); }
.badge { display: inline-block; padding: 0 8px; border-radius: 9px; font-size: 12px; font-weight: bold;
         line-height: 18px; white-space: nowrap; }
.badge.pass { background: var(--green); color: #fff; }
.badge.fail { background: var(--vermillion); color: #fff; }
.badge.warn { background: var(--orange); color: #000; }
.badge.info { background: #e3eef6; color: #0b3d5c; }
.cards { display: grid; grid-template-columns: repeat(auto-fill, minmax(290px, 1fr)); gap: 12px; margin: 12px 0; }
.card { border: 1px solid var(--rule); border-left: 5px solid var(--blue); border-radius: 4px; padding: 9px 13px; }
.card.fail { border-left-color: var(--vermillion); }
.card.pass { border-left-color: var(--green); }
.card.warn { border-left-color: var(--orange); }
.card h4 { margin: 0 0 4px; font-size: 13.5px; }
.card p { margin: 2px 0; font-size: 13px; }
ul.findings { padding-left: 0; list-style: none; }
ul.findings li { margin: 5px 0; padding-left: 0; }
figure { margin: 18px 0 28px; break-inside: avoid; page-break-inside: avoid; }
figure svg { display: block; max-width: 100%; height: auto; border: 1px solid #e6e6e6; }
figcaption { font-size: 12.5px; color: var(--muted); margin-top: 6px; }
figcaption b { color: var(--ink); }
pre, code { font-family: "DejaVu Sans Mono", Menlo, Consolas, monospace; font-size: 12px; }
pre { background: #f6f8fa; border: 1px solid var(--rule); border-radius: 4px; padding: 10px 12px;
      white-space: pre-wrap; word-break: break-all; }
td.corr { text-align: center; font-variant-numeric: tabular-nums; min-width: 52px; }
.note { border-left: 4px solid var(--sky); background: #f3f9fd; padding: 6px 12px; margin: 10px 0; font-size: 13px; }
footer { margin-top: 40px; border-top: 1px solid var(--rule); padding-top: 8px; color: var(--muted); font-size: 12px; }
@media print {
  body { background: #fff; font-size: 10.5pt; }
  main { max-width: none; padding: 0; box-shadow: none; }
  nav.toc { display: none; }
  h2 { break-before: page; page-break-before: always; }
  h2.first { break-before: auto; page-break-before: auto; }
  table, .card, pre { break-inside: avoid; page-break-inside: avoid; }
  figure svg { border: none; }
  a { color: inherit; text-decoration: none; }
  @page { size: A4; margin: 14mm; }
}
)CSS";

// Records every error (script errors, failed loads, CSP violations, console.error) in
// #console-errors and, after load, the rendered size of every plot in data-rendered and the count
// in #render-check: a headless browser's DOM dump then tells whether the page rendered cleanly.
const char* const kScript = R"JS(
(function () {
  var errors = [];
  function show() {
    var el = document.getElementById('console-errors');
    if (el) { el.setAttribute('data-count', String(errors.length)); el.textContent = errors.join('\n'); }
  }
  window.addEventListener('error', function (e) {
    var t = e.target;
    errors.push(e.message ? 'error: ' + e.message : 'failed to load: ' + ((t && (t.src || t.href)) || '?'));
    show();
  }, true);
  document.addEventListener('securitypolicyviolation', function (e) {
    errors.push('blocked: ' + e.blockedURI + ' (' + e.violatedDirective + ')');
    show();
  });
  var consoleError = console.error;
  console.error = function () {
    errors.push('console.error: ' + Array.prototype.join.call(arguments, ' '));
    show();
    if (consoleError) consoleError.apply(console, arguments);
  };
  window.addEventListener('load', function () {
    var plots = document.querySelectorAll('svg[data-plot]');
    var rendered = 0;
    for (var i = 0; i < plots.length; i++) {
      var r = plots[i].getBoundingClientRect();
      plots[i].setAttribute('data-rendered', Math.round(r.width) + 'x' + Math.round(r.height));
      if (r.width > 0 && r.height > 0) rendered++;
    }
    var c = document.getElementById('render-check');
    if (c) {
      c.setAttribute('data-plots', String(plots.length));
      c.setAttribute('data-rendered', String(rendered));
      c.setAttribute('data-status', 'done');
    }
    show();
  });
})();
)JS";

}  // namespace

std::string Esc(const std::string& text) { return plot::EscapeXml(text); }

std::string Num(double value, int significant) {
  if (!std::isfinite(value)) return kDash;
  char buf[48];
  std::snprintf(buf, sizeof(buf), "%.*g", significant, value);
  return Minus(buf);
}

std::string Fixed(double value, int decimals) {
  if (!std::isfinite(value)) return kDash;
  char buf[48];
  std::snprintf(buf, sizeof(buf), "%.*f", decimals, value);
  std::string s = buf;
  bool zero = true;
  for (char c : s) zero = zero && (c == '-' || c == '0' || c == '.');
  if (zero && !s.empty() && s[0] == '-') s = s.substr(1);
  return Minus(s);
}

std::string Percent(double value, int decimals) {
  if (!std::isfinite(value)) return kDash;
  char buf[48];
  std::snprintf(buf, sizeof(buf), "%+.*f", decimals, value);
  return Minus(buf) + "\xC2\xA0%";
}

std::string Badge(const std::string& kind, const std::string& text) {
  return "<span class=\"badge " + kind + "\">" + Esc(text) + "</span>";
}

Table::Table(std::vector<Cell> header, std::string css_class) : header_(std::move(header)), css_class_(std::move(css_class)) {}

void Table::Row(std::vector<Cell> cells, const std::string& css_class) { rows_.emplace_back(std::move(cells), css_class); }

std::string Table::Html() const {
  std::string s = "<table" + (css_class_.empty() ? std::string() : " class=\"" + css_class_ + "\"") + ">\n<thead><tr>";
  for (const Cell& c : header_) s += std::string("<th") + (c.numeric ? " class=\"num\"" : "") + ">" + c.html + "</th>";
  s += "</tr></thead>\n<tbody>\n";
  for (const auto& [cells, cls] : rows_) {
    s += "<tr" + (cls.empty() ? std::string() : " class=\"" + cls + "\"") + ">";
    for (const Cell& c : cells) {
      std::string classes = c.numeric ? "num" : "";
      if (!c.css_class.empty()) classes += (classes.empty() ? "" : " ") + c.css_class;
      s += "<td" + (classes.empty() ? std::string() : " class=\"" + classes + "\"") +
           (c.style.empty() ? std::string() : " style=\"" + c.style + "\"") + ">" + c.html + "</td>";
    }
    s += "</tr>\n";
  }
  s += "</tbody></table>\n";
  return s;
}

std::string Figures::Add(const plot::Figure& figure, const std::string& raw_id, const std::string& caption_html) {
  std::string id;
  for (char c : raw_id) id += std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' ? c : '-';
  std::string unique = id;
  for (int k = 2; std::find(ids_.begin(), ids_.end(), unique) != ids_.end(); ++k) unique = id + "-" + std::to_string(k);
  ids_.push_back(unique);
  return "<figure id=\"fig-" + unique + "\">\n" + figure.ToSvg(unique) + "<figcaption><b>Figure " +
         std::to_string(ids_.size()) + ".</b> " + caption_html + "</figcaption>\n</figure>\n";
}

std::string Figures::Ref(const std::string& id) const {
  const auto it = std::find(ids_.begin(), ids_.end(), id);
  if (it == ids_.end()) return "";
  return "<a href=\"#fig-" + id + "\">Figure " + std::to_string(it - ids_.begin() + 1) + "</a>";
}

std::string Page(const std::string& title, const std::string& body_html) {
  std::string s;
  s += "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
  s += "<meta http-equiv=\"Content-Security-Policy\" content=\"default-src 'none'; style-src 'unsafe-inline'; "
       "script-src 'unsafe-inline'; img-src data:; font-src data:\">\n";
  s += "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n";
  s += "<meta name=\"generator\" content=\"shipfit report\">\n";
  s += "<title>" + Esc(title) + "</title>\n<style>" + std::string(kStyle) + "</style>\n<script>" + kScript +
       "</script>\n</head>\n<body>\n<main>\n";
  s += body_html;
  s += "</main>\n<div id=\"render-check\" data-status=\"pending\" hidden></div>\n"
       "<pre id=\"console-errors\" data-count=\"0\" hidden></pre>\n</body>\n</html>\n";
  return s;
}

}  // namespace shipfit::tools::html
