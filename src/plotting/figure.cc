#include "shipfit/plotting/figure.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>

namespace shipfit::plot {

namespace {

constexpr const char* kFontFamily = "DejaVu Sans, Helvetica, Arial, sans-serif";
constexpr double kCharWidth = 0.58;  // average glyph advance / font size (DejaVu Sans, Helvetica)

bool Finite(double v) { return std::isfinite(v); }

// Pixel coordinates with two decimals, trailing zeros dropped ("12.5", "300").
std::string Px(double v) {
  if (!Finite(v)) v = 0;
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.2f", v);
  std::string s = buf;
  if (s.find('.') != std::string::npos) {
    while (!s.empty() && s.back() == '0') s.pop_back();
    if (!s.empty() && s.back() == '.') s.pop_back();
  }
  if (s == "-0") s = "0";
  return s;
}

// A value for a data-* attribute: round-trips to ~1e-12.
std::string DataValue(double v) {
  char buf[40];
  std::snprintf(buf, sizeof(buf), "%.12g", v);
  return buf;
}

// Number of code points of a UTF-8 string.
std::size_t CodePoints(const std::string& s) {
  std::size_t n = 0;
  for (unsigned char c : s) n += (c & 0xC0) != 0x80;
  return n;
}

double TextWidth(const std::string& text, double size) { return static_cast<double>(CodePoints(text)) * kCharWidth * size; }

const char* AnchorName(Anchor a) {
  switch (a) {
    case Anchor::kStart: return "start";
    case Anchor::kMiddle: return "middle";
    case Anchor::kEnd: return "end";
  }
  return "start";
}

std::string Attr(const std::string& name, const std::string& value) { return " " + name + "=\"" + EscapeXml(value) + "\""; }

std::string AttrList(const Attributes& attributes) {
  std::string s;
  for (const auto& [k, v] : attributes) s += Attr(k, v);
  return s;
}

std::string ClassAttr(const std::string& base, const std::string& extra) {
  std::string c = base;
  if (!extra.empty()) c += (c.empty() ? "" : " ") + extra;
  return c.empty() ? "" : Attr("class", c);
}

std::string Opacity(const char* name, double value) {
  return value < 1.0 ? std::string(" ") + name + "=\"" + Px(value) + "\"" : "";
}

std::string StrokeAttrs(const LineStyle& s) {
  std::string a = Attr("stroke", s.colour) + " stroke-width=\"" + Px(s.width) + "\"";
  if (!s.dash.empty()) a += Attr("stroke-dasharray", s.dash);
  a += Opacity("stroke-opacity", s.opacity);
  return a;
}

std::string FillAttrs(const FillStyle& s) {
  std::string a = Attr("fill", s.fill.empty() ? "none" : s.fill) + Opacity("fill-opacity", s.fill_opacity);
  if (!s.stroke.empty()) {
    a += Attr("stroke", s.stroke) + " stroke-width=\"" + Px(s.stroke_width) + "\"" +
         Opacity("stroke-opacity", s.stroke_opacity);
  }
  return a;
}

struct Rect {
  double x = 0, y = 0, w = 0, h = 0;
};

struct Range {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  void Add(double v) {
    if (!Finite(v)) return;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  bool valid() const { return lo <= hi; }
};

// The data extent of a panel's items.
void DataRanges(const Axes& axes, Range* xr, Range* yr) {
  for (const AxesItem& it : axes.items()) {
    switch (it.kind) {
      case ItemKind::kLine:
      case ItemKind::kPolygon:
      case ItemKind::kRect:
      case ItemKind::kDimension:
      case ItemKind::kArrow:
      case ItemKind::kInclude:
        for (std::size_t i = 0; i < it.x.size() && i < it.y.size(); ++i) {
          if (Finite(it.x[i]) && Finite(it.y[i])) xr->Add(it.x[i]), yr->Add(it.y[i]);
        }
        break;
      case ItemKind::kBand:
        for (std::size_t i = 0; i < it.x.size(); ++i) {
          if (!Finite(it.x[i])) continue;
          xr->Add(it.x[i]);
          if (i < it.y.size()) yr->Add(it.y[i]);
          if (i < it.y2.size()) yr->Add(it.y2[i]);
        }
        break;
      case ItemKind::kHLine:
        yr->Add(it.y[0]);
        break;
      case ItemKind::kVLine:
        xr->Add(it.x[0]);
        break;
      default:
        break;
    }
  }
}

void Pad(Range* r, double fraction, bool include_zero) {
  if (!r->valid()) {
    r->lo = 0, r->hi = 1;
    return;
  }
  if (include_zero) r->Add(0.0);
  double span = r->hi - r->lo;
  if (span <= 0) {
    const double half = r->lo != 0 ? 0.1 * std::abs(r->lo) : 1.0;
    r->lo -= half, r->hi += half;
    return;
  }
  const bool lo_zero = include_zero && r->lo == 0.0;
  const bool hi_zero = include_zero && r->hi == 0.0;
  if (!lo_zero) r->lo -= fraction * span;
  if (!hi_zero) r->hi += fraction * span;
}

// The panel being rendered: data -> pixel mapping.
struct Mapping {
  double x0, x1, y0, y1;  // data limits
  Rect area;              // plot area in px
  double X(double x) const { return area.x + (x - x0) / (x1 - x0) * area.w; }
  double Y(double y) const { return area.y + area.h - (y - y0) / (y1 - y0) * area.h; }
  double sx() const { return area.w / (x1 - x0); }
  double sy() const { return area.h / (y1 - y0); }
};

class Writer {
 public:
  std::string out;
  void Text(double x, double y, const std::string& text, double size, const std::string& colour, Anchor anchor,
            const std::string& cls = "", double rotate = 0, bool bold = false, bool halo = false) {
    out += "<text x=\"" + Px(x) + "\" y=\"" + Px(y) + "\" font-size=\"" + Px(size) + "\"" + Attr("fill", colour);
    if (anchor != Anchor::kStart) out += std::string(" text-anchor=\"") + AnchorName(anchor) + "\"";
    if (bold) out += " font-weight=\"bold\"";
    if (rotate != 0) out += " transform=\"rotate(" + Px(rotate) + " " + Px(x) + " " + Px(y) + ")\"";
    if (halo) out += " stroke=\"#FFFFFF\" stroke-width=\"3\" stroke-linejoin=\"round\" paint-order=\"stroke\"";
    out += ClassAttr("", cls) + ">" + EscapeXml(text) + "</text>\n";
  }
  void Line(double x1, double y1, double x2, double y2, const std::string& colour, double width,
            const std::string& cls = "", const std::string& dash = "", const std::string& extra = "") {
    out += "<line x1=\"" + Px(x1) + "\" y1=\"" + Px(y1) + "\" x2=\"" + Px(x2) + "\" y2=\"" + Px(y2) + "\"" +
           Attr("stroke", colour) + " stroke-width=\"" + Px(width) + "\"";
    if (!dash.empty()) out += Attr("stroke-dasharray", dash);
    out += ClassAttr("", cls) + extra + "/>\n";
  }
  void Polygon(const std::vector<std::pair<double, double>>& pts, const std::string& attrs) {
    out += "<polygon points=\"";
    for (std::size_t i = 0; i < pts.size(); ++i) out += (i ? " " : "") + Px(pts[i].first) + "," + Px(pts[i].second);
    out += "\"" + attrs + "/>\n";
  }
  // Arrowhead with its tip at (x, y), pointing along (ux, uy) (unit vector).
  void Head(double x, double y, double ux, double uy, const std::string& colour, double length = 8, double half = 3) {
    const double bx = x - ux * length, by = y - uy * length;
    Polygon({{x, y}, {bx - uy * half, by + ux * half}, {bx + uy * half, by - ux * half}}, Attr("fill", colour));
  }
  void Marker(Marker m, double x, double y, double size, const std::string& colour, bool filled) {
    const double r = size / 2;
    const std::string fill = filled ? Attr("fill", colour) : std::string(" fill=\"#FFFFFF\"");
    const std::string stroke = Attr("stroke", colour) + " stroke-width=\"1.2\"";
    switch (m) {
      case Marker::kNone: return;
      case Marker::kCircle:
        out += "<circle cx=\"" + Px(x) + "\" cy=\"" + Px(y) + "\" r=\"" + Px(r) + "\"" + fill + stroke + "/>\n";
        return;
      case Marker::kSquare:
        out += "<rect x=\"" + Px(x - r) + "\" y=\"" + Px(y - r) + "\" width=\"" + Px(size) + "\" height=\"" +
               Px(size) + "\"" + fill + stroke + "/>\n";
        return;
      case Marker::kTriangle:
        Polygon({{x, y - 1.15 * r}, {x - r, y + 0.75 * r}, {x + r, y + 0.75 * r}}, fill + stroke);
        return;
      case Marker::kDiamond:
        Polygon({{x, y - 1.2 * r}, {x + r, y}, {x, y + 1.2 * r}, {x - r, y}}, fill + stroke);
        return;
      case Marker::kCross:
        Line(x - r, y - r, x + r, y + r, colour, 1.5);
        Line(x - r, y + r, x + r, y - r, colour, 1.5);
        return;
    }
  }
};

struct LegendEntry {
  std::string label;
  bool is_fill = false;
  LineStyle line;
  FillStyle fill;
};

std::vector<LegendEntry> LegendEntries(const Axes& axes) {
  std::vector<LegendEntry> entries;
  for (const AxesItem& it : axes.items()) {
    if (it.label.empty()) continue;
    LegendEntry e;
    e.label = it.label;
    switch (it.kind) {
      case ItemKind::kLine:
      case ItemKind::kHLine:
      case ItemKind::kVLine:
      case ItemKind::kLegendLine:
        e.line = it.line;
        break;
      case ItemKind::kPolygon:
      case ItemKind::kBand:
      case ItemKind::kRect:
      case ItemKind::kLegendFill:
        e.is_fill = true;
        e.fill = it.fill;
        break;
      default:
        continue;
    }
    bool duplicate = false;
    for (const LegendEntry& other : entries) duplicate = duplicate || other.label == e.label;
    if (!duplicate) entries.push_back(e);
  }
  return entries;
}

// Points (px) the legend should not cover.
std::vector<std::pair<double, double>> Obstacles(const Axes& axes, const Mapping& m) {
  std::vector<std::pair<double, double>> pts;
  for (const AxesItem& it : axes.items()) {
    if (it.kind == ItemKind::kHLine || it.kind == ItemKind::kVLine || it.kind == ItemKind::kInclude ||
        it.kind == ItemKind::kLegendLine || it.kind == ItemKind::kLegendFill) {
      continue;
    }
    const std::size_t n = std::min(it.x.size(), it.y.size());
    const std::size_t stride = std::max<std::size_t>(1, n / 400);
    for (std::size_t i = 0; i < n; i += stride) {
      if (Finite(it.x[i]) && Finite(it.y[i])) pts.emplace_back(m.X(it.x[i]), m.Y(it.y[i]));
      if (it.kind == ItemKind::kBand && i < it.y2.size() && Finite(it.y2[i])) pts.emplace_back(m.X(it.x[i]), m.Y(it.y2[i]));
    }
    // Line segments longer than the stride: add midpoints so a legend does not sit on a long edge.
    if (it.kind == ItemKind::kLine || it.kind == ItemKind::kDimension || it.kind == ItemKind::kPolygon) {
      for (std::size_t i = 1; i < n; ++i) {
        if (!Finite(it.x[i]) || !Finite(it.y[i]) || !Finite(it.x[i - 1]) || !Finite(it.y[i - 1])) continue;
        const double x0 = m.X(it.x[i - 1]), y0 = m.Y(it.y[i - 1]), x1 = m.X(it.x[i]), y1 = m.Y(it.y[i]);
        const int k = static_cast<int>(std::hypot(x1 - x0, y1 - y0) / 12.0);
        for (int j = 1; j < k; ++j) pts.emplace_back(x0 + (x1 - x0) * j / k, y0 + (y1 - y0) * j / k);
      }
    }
  }
  return pts;
}

constexpr double kSwatch = 28, kLegendGap = 18, kLegendRow = 16, kLegendSize = 11;

double EntryWidth(const LegendEntry& e) { return kSwatch + 6 + TextWidth(e.label, kLegendSize) + kLegendGap; }

void DrawSwatch(const LegendEntry& e, double sx, double y, Writer* w) {
  if (e.is_fill) {
    w->out += "<rect x=\"" + Px(sx + 2) + "\" y=\"" + Px(y - 5) + "\" width=\"" + Px(kSwatch - 4) +
              "\" height=\"10\"" + FillAttrs(e.fill) + "/>\n";
    return;
  }
  if (e.line.width > 0) {
    LineStyle s = e.line;
    s.width = std::min(s.width, 6.0);
    w->out += "<line x1=\"" + Px(sx) + "\" y1=\"" + Px(y) + "\" x2=\"" + Px(sx + kSwatch) + "\" y2=\"" + Px(y) +
              "\"" + StrokeAttrs(s) + "/>\n";
  }
  if (e.line.marker != Marker::kNone) {
    w->Marker(e.line.marker, sx + kSwatch / 2, y, e.line.marker_size, e.line.colour, e.line.marker_filled);
  }
}

// Rows of an above-the-panel legend for a given width; the first row may share the title line.
struct AboveLayout {
  std::vector<std::vector<std::size_t>> rows;
  bool beside_title = false;
  double height = 0;  // extra top margin
};

AboveLayout LayoutAbove(const std::vector<LegendEntry>& entries, double width, double title_width) {
  AboveLayout l;
  if (entries.empty()) return l;
  double total = 0;
  for (const LegendEntry& e : entries) total += EntryWidth(e);
  if (title_width > 0 && title_width + 24 + total <= width) {
    l.beside_title = true;
    l.rows.emplace_back();
    for (std::size_t i = 0; i < entries.size(); ++i) l.rows.back().push_back(i);
    return l;
  }
  double x = 0;
  l.rows.emplace_back();
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const double ew = EntryWidth(entries[i]);
    if (x > 0 && x + ew > width) l.rows.emplace_back(), x = 0;
    l.rows.back().push_back(i);
    x += ew;
  }
  l.height = kLegendRow * static_cast<double>(l.rows.size()) + 4;
  return l;
}

void DrawLegendAbove(const std::vector<LegendEntry>& entries, const AboveLayout& l, const Mapping& m, double title_y,
                     Writer* w) {
  w->out += "<g class=\"legend legend-above\">\n";
  double y = l.beside_title ? title_y - 4 : m.area.y - 6 - kLegendRow * (static_cast<double>(l.rows.size()) - 1) - 4;
  for (const auto& row : l.rows) {
    double row_w = 0;
    for (std::size_t i : row) row_w += EntryWidth(entries[i]);
    row_w -= kLegendGap;
    double x = l.beside_title ? m.area.x + m.area.w - row_w : m.area.x;
    for (std::size_t i : row) {
      DrawSwatch(entries[i], x, y, w);
      w->Text(x + kSwatch + 6, y + 4, entries[i].label, kLegendSize, palette::kText, Anchor::kStart, "legend-label");
      x += EntryWidth(entries[i]);
    }
    y += kLegendRow;
  }
  w->out += "</g>\n";
}

void DrawLegend(const Axes& axes, const Mapping& m, Writer* w) {
  if (axes.legend == LegendPosition::kNone || axes.legend == LegendPosition::kAbove) return;
  const std::vector<LegendEntry> entries = LegendEntries(axes);
  if (entries.empty()) return;
  const double size = 11, row = 16, pad = 7, swatch = 28;
  double text_w = 0;
  for (const LegendEntry& e : entries) text_w = std::max(text_w, TextWidth(e.label, size));
  const double bw = pad * 2 + swatch + 6 + text_w, bh = pad * 2 + row * static_cast<double>(entries.size()) - 2;
  const double inset = 8;
  const Rect& a = m.area;
  auto corner = [&](LegendPosition p) {
    Rect r{0, 0, bw, bh};
    r.x = (p == LegendPosition::kTopLeft || p == LegendPosition::kBottomLeft) ? a.x + inset : a.x + a.w - inset - bw;
    r.y = (p == LegendPosition::kTopLeft || p == LegendPosition::kTopRight) ? a.y + inset : a.y + a.h - inset - bh;
    return r;
  };
  LegendPosition pos = axes.legend;
  if (pos == LegendPosition::kBest) {
    const auto pts = Obstacles(axes, m);
    std::size_t best = std::numeric_limits<std::size_t>::max();
    for (LegendPosition p : {LegendPosition::kTopRight, LegendPosition::kTopLeft, LegendPosition::kBottomRight,
                             LegendPosition::kBottomLeft}) {
      const Rect r = corner(p);
      std::size_t count = 0;
      for (const auto& [x, y] : pts) count += x >= r.x - 3 && x <= r.x + r.w + 3 && y >= r.y - 3 && y <= r.y + r.h + 3;
      if (count < best) best = count, pos = p;
    }
  }
  const Rect r = corner(pos);
  w->out += "<g class=\"legend\">\n";
  w->out += "<rect x=\"" + Px(r.x) + "\" y=\"" + Px(r.y) + "\" width=\"" + Px(r.w) + "\" height=\"" + Px(r.h) +
            "\" fill=\"#FFFFFF\" fill-opacity=\"0.9\" stroke=\"#CCCCCC\" stroke-width=\"1\" rx=\"3\"/>\n";
  double y = r.y + pad + row / 2 - 1;
  for (const LegendEntry& e : entries) {
    const double sx = r.x + pad;
    DrawSwatch(e, sx, y, w);
    w->Text(sx + swatch + 6, y + 4, e.label, size, palette::kText, Anchor::kStart, "legend-label");
    y += row;
  }
  w->out += "</g>\n";
}

// Douglas-Peucker: drops the points of a polyline that lie within `tolerance` px of the line
// through the points kept, so a 1 s record of a 20-minute run does not write thousands of
// invisible vertices. The end points are always kept.
std::vector<std::pair<double, double>> Simplify(const std::vector<std::pair<double, double>>& p, double tolerance) {
  if (p.size() < 3) return p;
  std::vector<char> keep(p.size(), 0);
  keep.front() = keep.back() = 1;
  std::vector<std::pair<std::size_t, std::size_t>> stack = {{0, p.size() - 1}};
  while (!stack.empty()) {
    const auto [a, b] = stack.back();
    stack.pop_back();
    const double dx = p[b].first - p[a].first, dy = p[b].second - p[a].second;
    const double len = std::hypot(dx, dy);
    double worst = -1.0;
    std::size_t index = a;
    for (std::size_t i = a + 1; i < b; ++i) {
      const double ex = p[i].first - p[a].first, ey = p[i].second - p[a].second;
      const double d = len > 0 ? std::abs(dx * ey - dy * ex) / len : std::hypot(ex, ey);
      if (d > worst) {
        worst = d;
        index = i;
      }
    }
    if (worst > tolerance) {
      keep[index] = 1;
      stack.emplace_back(a, index);
      stack.emplace_back(index, b);
    }
  }
  std::vector<std::pair<double, double>> out;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (keep[i]) out.push_back(p[i]);
  }
  return out;
}

// The polyline pieces of a line (split at non-finite points), in px.
std::vector<std::vector<std::pair<double, double>>> Pieces(const AxesItem& it, const Mapping& m) {
  std::vector<std::vector<std::pair<double, double>>> pieces(1);
  const std::size_t n = std::min(it.x.size(), it.y.size());
  for (std::size_t i = 0; i < n; ++i) {
    if (!Finite(it.x[i]) || !Finite(it.y[i])) {
      if (!pieces.back().empty()) pieces.emplace_back();
      continue;
    }
    pieces.back().emplace_back(m.X(it.x[i]), m.Y(it.y[i]));
  }
  if (pieces.back().empty()) pieces.pop_back();
  return pieces;
}

// A line series: the polyline pieces between non-finite points, simplified, then the markers.
void DrawLineItem(const AxesItem& it, const Mapping& m, Writer* w) {
  std::string& out = w->out;
  out += "<g" + ClassAttr("series", it.css_class) + AttrList(it.attributes) +
         (it.label.empty() ? "" : Attr("data-label", it.label)) + ">\n";
  if (it.line.width > 0) {
    for (const auto& full : Pieces(it, m)) {
      if (full.size() < 2) continue;
      const std::vector<std::pair<double, double>> piece = Simplify(full, 0.1);
      out += "<polyline fill=\"none\"" + StrokeAttrs(it.line) + " stroke-linejoin=\"round\" points=\"";
      for (std::size_t i = 0; i < piece.size(); ++i) out += (i ? " " : "") + Px(piece[i].first) + "," + Px(piece[i].second);
      out += "\"/>\n";
    }
  }
  if (it.line.marker != Marker::kNone) {
    const std::size_t n = std::min(it.x.size(), it.y.size());
    const std::size_t every = static_cast<std::size_t>(std::max(1, it.line.marker_every));
    for (std::size_t i = 0; i < n; i += every) {
      if (Finite(it.x[i]) && Finite(it.y[i])) {
        w->Marker(it.line.marker, m.X(it.x[i]), m.Y(it.y[i]), it.line.marker_size, it.line.colour,
                  it.line.marker_filled);
      }
    }
  }
  out += "</g>\n";
}

// A text annotation; horizontal text is shifted to stay inside the plot area.
void DrawTextItem(const AxesItem& it, const Mapping& m, Writer* w) {
  double x = m.X(it.x[0]) + it.dx;
  const double y = m.Y(it.y[0]) + it.dy;
  if (it.rotate == 0) {
    // Keep horizontal text inside the plot area.
    const double tw = TextWidth(it.text, it.size) * (it.bold ? 1.08 : 1.0);
    const double start = it.anchor == Anchor::kStart ? x : (it.anchor == Anchor::kMiddle ? x - tw / 2 : x - tw);
    const double lo = m.area.x + 3, hi = m.area.x + m.area.w - 3;
    if (start + tw > hi) x -= start + tw - hi;
    else if (start < lo) x += lo - start;
  }
  w->Text(x, y, it.text, it.size, it.colour, it.anchor, it.css_class.empty() ? "annotation" : it.css_class, it.rotate,
          it.bold, true);
}

// A dimension line with heads at both ends and its label above the line, upright.
void DrawDimensionItem(const AxesItem& it, const Mapping& m, Writer* w) {
  std::string& out = w->out;
  const double x1 = m.X(it.x[0]), y1 = m.Y(it.y[0]), x2 = m.X(it.x[1]), y2 = m.Y(it.y[1]);
  const double len = std::hypot(x2 - x1, y2 - y1);
  out += "<g class=\"dimension\"" + Attr("data-dimension", it.name) + Attr("data-value", DataValue(it.value)) + ">\n";
  w->Line(x1, y1, x2, y2, it.colour, 1.1, "dimension-line");
  if (len > 1e-9) {
    const double ux = (x2 - x1) / len, uy = (y2 - y1) / len;
    w->Head(x2, y2, ux, uy, it.colour);
    w->Head(x1, y1, -ux, -uy, it.colour);
    double angle = std::atan2(y2 - y1, x2 - x1) * 180.0 / M_PI;
    // Upright, vertical text reading bottom to top.
    if (angle > 90.0 - 1e-6) angle -= 180.0;
    if (angle < -90.0 - 1e-6) angle += 180.0;
    const double mx = (x1 + x2) / 2, my = (y1 + y2) / 2;
    // Label above the (upright) line: offset along the rotated -y axis.
    const double a = angle * M_PI / 180.0;
    const double off = it.double_headed ? -13.0 : 5.0;  // double_headed: label on the other side
    const double ox = std::sin(a) * off, oy = -std::cos(a) * off;
    w->Text(mx + ox, my + oy, it.text, 11, it.colour, Anchor::kMiddle, "dimension-label", angle, false, true);
  }
  out += "</g>\n";
}

void DrawItem(const AxesItem& it, const Mapping& m, Writer* w) {
  std::string& out = w->out;
  switch (it.kind) {
    case ItemKind::kLine:
      DrawLineItem(it, m, w);
      return;
    case ItemKind::kPolygon: {
      std::vector<std::pair<double, double>> pts;
      for (std::size_t i = 0; i < it.x.size() && i < it.y.size(); ++i) pts.emplace_back(m.X(it.x[i]), m.Y(it.y[i]));
      w->Polygon(pts, FillAttrs(it.fill) + " stroke-linejoin=\"round\"" + ClassAttr("", it.css_class) +
                          AttrList(it.attributes));
      return;
    }
    case ItemKind::kBand: {
      std::vector<std::pair<double, double>> pts;
      for (std::size_t i = 0; i < it.x.size(); ++i) {
        if (Finite(it.x[i]) && Finite(it.y2[i])) pts.emplace_back(m.X(it.x[i]), m.Y(it.y2[i]));
      }
      for (std::size_t i = it.x.size(); i-- > 0;) {
        if (Finite(it.x[i]) && Finite(it.y[i])) pts.emplace_back(m.X(it.x[i]), m.Y(it.y[i]));
      }
      w->Polygon(pts, FillAttrs(it.fill) + ClassAttr("band", it.css_class));
      return;
    }
    case ItemKind::kRect: {
      const double xa = m.X(std::min(it.x[0], it.x[1])), xb = m.X(std::max(it.x[0], it.x[1]));
      const double ya = m.Y(std::max(it.y[0], it.y[1])), yb = m.Y(std::min(it.y[0], it.y[1]));
      out += "<rect x=\"" + Px(xa) + "\" y=\"" + Px(ya) + "\" width=\"" + Px(std::max(0.0, xb - xa)) +
             "\" height=\"" + Px(std::max(0.0, yb - ya)) + "\"" + FillAttrs(it.fill) + ClassAttr("", it.css_class) +
             AttrList(it.attributes) + "/>\n";
      return;
    }
    case ItemKind::kText:
      DrawTextItem(it, m, w);
      return;
    case ItemKind::kDimension:
      DrawDimensionItem(it, m, w);
      return;
    case ItemKind::kArrow: {
      const double x1 = m.X(it.x[0]), y1 = m.Y(it.y[0]), x2 = m.X(it.x[1]), y2 = m.Y(it.y[1]);
      const double len = std::hypot(x2 - x1, y2 - y1);
      out += "<g" + ClassAttr("arrow", it.css_class) + AttrList(it.attributes) + ">\n";
      w->Line(x1, y1, x2, y2, it.line.colour, it.line.width);
      if (len > 1e-9) {
        const double ux = (x2 - x1) / len, uy = (y2 - y1) / len;
        w->Head(x2, y2, ux, uy, it.line.colour, 7, 2.8);
        if (it.double_headed) w->Head(x1, y1, -ux, -uy, it.line.colour, 7, 2.8);
      }
      out += "</g>\n";
      return;
    }
    case ItemKind::kHLine: {
      const double y = m.Y(it.y[0]);
      out += "<line x1=\"" + Px(m.area.x) + "\" y1=\"" + Px(y) + "\" x2=\"" + Px(m.area.x + m.area.w) + "\" y2=\"" +
             Px(y) + "\"" + StrokeAttrs(it.line) + ClassAttr("reference", it.css_class) + "/>\n";
      return;
    }
    case ItemKind::kVLine: {
      const double x = m.X(it.x[0]);
      out += "<line x1=\"" + Px(x) + "\" y1=\"" + Px(m.area.y) + "\" x2=\"" + Px(x) + "\" y2=\"" +
             Px(m.area.y + m.area.h) + "\"" + StrokeAttrs(it.line) + ClassAttr("reference", it.css_class) + "/>\n";
      return;
    }
    default:
      return;
  }
}

// Layout numbers of one panel.
struct PanelLayout {
  Rect cell;
  Range xr, yr;  // limits (after padding, before equal-aspect adjustment)
  bool show_x_labels = true;
  bool show_x_title = true;
};

struct TickSet {
  std::vector<double> values;
  double step = 1;
};

double YTickLabelWidth(const Axes& axes, const Range& yr, double plot_h) {
  if (!axes.y_categories.empty()) {
    double w = 0;
    for (const auto& [y, label] : axes.y_categories) w = std::max(w, TextWidth(label, 11));
    return w;
  }
  double step = 1;
  const std::vector<double> ticks = NiceTicks(yr.lo, yr.hi, std::max(3, static_cast<int>(plot_h / 50)), &step);
  double w = 0;
  for (double t : ticks) w = std::max(w, TextWidth(FormatTick(t, step), 11));
  return w;
}

void RenderPanel(const Axes& axes, const PanelLayout& layout, double left_margin, const std::string& id, Writer* w) {
  std::vector<LegendEntry> above_entries;
  AboveLayout above;
  const double right_margin = 14;
  if (axes.legend == LegendPosition::kAbove) {
    above_entries = LegendEntries(axes);
    const double title_w = axes.title.empty() ? 0 : TextWidth(axes.title, 12.5) * 1.08;
    above = LayoutAbove(above_entries, layout.cell.w - left_margin - right_margin, title_w);
  }
  const double top = (axes.title.empty() ? 10 : 26) + (above.beside_title ? 0 : above.height) +
                     (axes.title.empty() && !above.rows.empty() ? 4 : 0);
  const double bottom = (layout.show_x_labels ? 20 : 6) + (layout.show_x_title && !axes.x_label.empty() ? 18 : 0) + 6;
  const double right = right_margin;
  Mapping m;
  m.area = Rect{layout.cell.x + left_margin, layout.cell.y + top, layout.cell.w - left_margin - right,
                layout.cell.h - top - bottom};
  m.area.w = std::max(m.area.w, 20.0);
  m.area.h = std::max(m.area.h, 20.0);
  m.x0 = layout.xr.lo, m.x1 = layout.xr.hi, m.y0 = layout.yr.lo, m.y1 = layout.yr.hi;

  TickSet xt, yt;
  xt.values = NiceTicks(m.x0, m.x1, std::max(3, static_cast<int>(m.area.w / 85)), &xt.step);
  yt.values = NiceTicks(m.y0, m.y1, std::max(3, static_cast<int>(m.area.h / 50)), &yt.step);
  if (axes.equal_aspect) {
    // Same scale on both axes: widen the range of the axis that would be drawn larger.
    const double s = std::min(m.sx(), m.sy());
    const double cx = (m.x0 + m.x1) / 2, cy = (m.y0 + m.y1) / 2;
    const double hx = m.area.w / s / 2, hy = m.area.h / s / 2;
    m.x0 = cx - hx, m.x1 = cx + hx, m.y0 = cy - hy, m.y1 = cy + hy;
    // One tick step for both axes.
    double sx_step = 1, sy_step = 1;
    NiceTicks(m.x0, m.x1, std::max(3, static_cast<int>(m.area.w / 85)), &sx_step);
    NiceTicks(m.y0, m.y1, std::max(3, static_cast<int>(m.area.h / 50)), &sy_step);
    const double step = std::max(sx_step, sy_step);
    auto ticks = [&](double lo, double hi) {
      std::vector<double> v;
      for (double t = std::ceil(lo / step - 1e-9) * step; t <= hi + 1e-9 * step; t += step) v.push_back(t == 0 ? 0.0 : t);
      return v;
    };
    xt.values = ticks(m.x0, m.x1), xt.step = step;
    yt.values = ticks(m.y0, m.y1), yt.step = step;
  }

  std::string& out = w->out;
  out += "<g" + ClassAttr("axes", axes.css_class) + Attr("data-x-min", DataValue(m.x0)) +
         Attr("data-x-max", DataValue(m.x1)) + Attr("data-y-min", DataValue(m.y0)) + Attr("data-y-max", DataValue(m.y1)) +
         Attr("data-px-per-x", DataValue(m.sx())) + Attr("data-px-per-y", DataValue(m.sy())) + ">\n";
  out += "<rect class=\"plot-area\" x=\"" + Px(m.area.x) + "\" y=\"" + Px(m.area.y) + "\" width=\"" + Px(m.area.w) +
         "\" height=\"" + Px(m.area.h) + "\" fill=\"#FFFFFF\"/>\n";
  // Grid.
  if (axes.grid) {
    out += "<g class=\"grid\">\n";
    for (double t : xt.values) w->Line(m.X(t), m.area.y, m.X(t), m.area.y + m.area.h, palette::kGrid, 1);
    if (axes.y_categories.empty()) {
      for (double t : yt.values) w->Line(m.area.x, m.Y(t), m.area.x + m.area.w, m.Y(t), palette::kGrid, 1);
    }
    out += "</g>\n";
  }
  // Data, clipped to the plot area; annotations on top, not clipped.
  out += "<clipPath id=\"" + id + "\"><rect x=\"" + Px(m.area.x) + "\" y=\"" + Px(m.area.y) + "\" width=\"" +
         Px(m.area.w) + "\" height=\"" + Px(m.area.h) + "\"/></clipPath>\n";
  out += "<g clip-path=\"url(#" + id + ")\">\n";
  for (const AxesItem& it : axes.items()) {
    if (it.kind == ItemKind::kText || it.kind == ItemKind::kDimension || it.kind == ItemKind::kArrow) continue;
    DrawItem(it, m, w);
  }
  out += "</g>\n";
  for (const AxesItem& it : axes.items()) {
    if (it.kind == ItemKind::kDimension || it.kind == ItemKind::kArrow) DrawItem(it, m, w);
  }
  for (const AxesItem& it : axes.items()) {
    if (it.kind == ItemKind::kText) DrawItem(it, m, w);
  }
  // Frame, ticks, labels.
  out += "<rect class=\"frame\" x=\"" + Px(m.area.x) + "\" y=\"" + Px(m.area.y) + "\" width=\"" + Px(m.area.w) +
         "\" height=\"" + Px(m.area.h) + "\" fill=\"none\" stroke=\"" + palette::kAxis + "\" stroke-width=\"1\"/>\n";
  const double yb = m.area.y + m.area.h;
  for (double t : xt.values) {
    const double x = m.X(t);
    w->Line(x, yb, x, yb + 5, palette::kAxis, 1, "tick tick-x", "", Attr("data-value", DataValue(t)));
    if (layout.show_x_labels) w->Text(x, yb + 17, FormatTick(t, xt.step), 11, palette::kText, Anchor::kMiddle, "tick-label");
  }
  if (axes.y_categories.empty()) {
    for (double t : yt.values) {
      const double y = m.Y(t);
      w->Line(m.area.x - 5, y, m.area.x, y, palette::kAxis, 1, "tick tick-y", "", Attr("data-value", DataValue(t)));
      w->Text(m.area.x - 8, y + 4, FormatTick(t, yt.step), 11, palette::kText, Anchor::kEnd, "tick-label");
    }
  } else {
    for (const auto& [v, label] : axes.y_categories) {
      const double y = m.Y(v);
      w->Line(m.area.x - 5, y, m.area.x, y, palette::kAxis, 1, "tick tick-y category");
      w->Text(m.area.x - 8, y + 4, label, 11, palette::kText, Anchor::kEnd, "tick-label");
    }
  }
  if (layout.show_x_title && !axes.x_label.empty()) {
    w->Text(m.area.x + m.area.w / 2, yb + (layout.show_x_labels ? 36 : 18), axes.x_label, 12, palette::kText,
            Anchor::kMiddle, "axis-label x-label");
  }
  if (!axes.y_label.empty()) {
    const double x = layout.cell.x + 14;
    const double y = m.area.y + m.area.h / 2;
    w->Text(x, y, axes.y_label, 12, palette::kText, Anchor::kMiddle, "axis-label y-label", -90);
  }
  const double title_y = layout.cell.y + 17;
  if (!axes.title.empty()) {
    w->Text(m.area.x, title_y, axes.title, 12.5, palette::kText, Anchor::kStart, "panel-title", 0, true);
  }
  if (!above_entries.empty()) DrawLegendAbove(above_entries, above, m, title_y, w);
  DrawLegend(axes, m, w);
  out += "</g>\n";
}

std::vector<std::string> WrapText(const std::string& text, double size, double width) {
  std::vector<std::string> lines;
  std::string line;
  std::size_t start = 0;
  while (start <= text.size()) {
    std::size_t end = text.find(' ', start);
    if (end == std::string::npos) end = text.size();
    const std::string word = text.substr(start, end - start);
    const std::string candidate = line.empty() ? word : line + " " + word;
    if (!line.empty() && TextWidth(candidate, size) > width) {
      lines.push_back(line);
      line = word;
    } else {
      line = candidate;
    }
    start = end + 1;
  }
  if (!line.empty()) lines.push_back(line);
  return lines;
}

}  // namespace

// ---- palette, ticks, numbers --------------------------------------------------------------------

const std::array<const char*, 8>& OkabeIto() {
  static const std::array<const char*, 8> colours = {palette::kBlack,       palette::kOrange, palette::kSkyBlue,
                                                     palette::kBluishGreen, palette::kYellow, palette::kBlue,
                                                     palette::kVermillion,  palette::kReddishPurple};
  return colours;
}

const char* SeriesColour(int index) {
  static const char* const order[] = {palette::kBlue,          palette::kVermillion, palette::kBluishGreen,
                                      palette::kOrange,        palette::kReddishPurple, palette::kSkyBlue,
                                      palette::kBlack,         palette::kYellow};
  const int n = static_cast<int>(sizeof(order) / sizeof(order[0]));
  return order[((index % n) + n) % n];
}

bool IsPaletteOrGrey(const std::string& colour) {
  if (colour.size() != 7 || colour[0] != '#') return false;
  std::string upper = colour;
  for (char& c : upper) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  for (const char* c : OkabeIto()) {
    if (upper == c) return true;
  }
  return upper.substr(1, 2) == upper.substr(3, 2) && upper.substr(3, 2) == upper.substr(5, 2);
}

std::vector<double> NiceTicks(double lo, double hi, int target, double* step) {
  std::vector<double> ticks;
  if (!Finite(lo) || !Finite(hi)) {
    *step = 1;
    return ticks;
  }
  if (hi < lo) std::swap(lo, hi);
  if (hi == lo) {
    *step = lo != 0 ? std::pow(10.0, std::floor(std::log10(std::abs(lo)))) : 1.0;
    ticks.push_back(lo);
    return ticks;
  }
  target = std::max(2, target);
  // At least three ticks when the target asks for that many: halve the step until there are.
  for (int attempt = 0; attempt < 4; ++attempt) {
    ticks.clear();
    const double raw = (hi - lo) / target;
    const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
    double best = magnitude;
    for (double f : {1.0, 2.0, 2.5, 5.0, 10.0}) {
      best = f * magnitude;
      if (best >= raw * 0.999) break;
    }
    *step = best;
    const double eps = 1e-9 * best;
    for (double t = std::ceil((lo - eps) / best) * best; t <= hi + eps; t += best) {
      const double rounded = std::round(t / best) * best;
      ticks.push_back(std::abs(rounded) < eps ? 0.0 : rounded);
      if (ticks.size() > 200) break;
    }
    if (ticks.size() >= static_cast<std::size_t>(std::min(target, 3))) break;
    target *= 2;
  }
  return ticks;
}

std::string FormatTick(double value, double step) {
  char buf[48];
  const double a = std::abs(value);
  if ((a >= 1e6 || (a > 0 && a < 1e-4) || step < 1e-6) && a != 0) {
    std::snprintf(buf, sizeof(buf), "%.3g", value);
  } else {
    int decimals = 0;
    if (step < 1) {
      decimals = static_cast<int>(std::ceil(-std::log10(step) - 1e-9));
      // Steps like 0.25 or 2.5e-k need one more digit.
      const double scaled = step * std::pow(10.0, decimals);
      if (std::abs(scaled - std::round(scaled)) > 1e-6) ++decimals;
    } else if (std::abs(step - std::round(step)) > 1e-9) {
      decimals = 1;
    }
    std::snprintf(buf, sizeof(buf), "%.*f", std::min(decimals, 10), value);
  }
  std::string s = buf;
  if (!s.empty() && s[0] == '-') {
    bool all_zero = true;
    for (char c : s.substr(1)) all_zero = all_zero && (c == '0' || c == '.');
    s = all_zero ? s.substr(1) : "\xE2\x88\x92" + s.substr(1);
  }
  return s;
}

std::string FormatNumber(double value, int significant) {
  if (!Finite(value)) return "n/a";
  char buf[48];
  const double a = std::abs(value);
  if (a < 1e5 && value == std::round(value)) {
    std::snprintf(buf, sizeof(buf), "%.0f", value);
  } else if (a != 0 && (a >= 1e5 || a < 1e-3)) {
    std::snprintf(buf, sizeof(buf), "%.*g", significant, value);
  } else if (a >= std::pow(10.0, significant - 1)) {
    std::snprintf(buf, sizeof(buf), "%.0f", value);
  } else {
    const int digits = a == 0 ? 0 : static_cast<int>(std::floor(std::log10(a))) + 1;
    std::snprintf(buf, sizeof(buf), "%.*f", std::max(0, significant - digits), value);
  }
  std::string s = buf;
  if (!s.empty() && s[0] == '-') s = "\xE2\x88\x92" + s.substr(1);
  return s;
}

std::string EscapeXml(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      default: out += c;
    }
  }
  return out;
}

// ---- Axes -------------------------------------------------------------------------------------

void Axes::AddLine(std::vector<double> x, std::vector<double> y, const LineStyle& style, const std::string& label,
                   const std::string& css_class, Attributes attributes) {
  AxesItem it;
  it.kind = ItemKind::kLine;
  it.x = std::move(x), it.y = std::move(y);
  it.line = style, it.label = label, it.css_class = css_class, it.attributes = std::move(attributes);
  items_.push_back(std::move(it));
}

void Axes::AddPolygon(std::vector<double> x, std::vector<double> y, const FillStyle& style, const std::string& label,
                      const std::string& css_class, Attributes attributes) {
  AxesItem it;
  it.kind = ItemKind::kPolygon;
  it.x = std::move(x), it.y = std::move(y);
  it.fill = style, it.label = label, it.css_class = css_class, it.attributes = std::move(attributes);
  items_.push_back(std::move(it));
}

void Axes::AddBand(std::vector<double> x, std::vector<double> lo, std::vector<double> hi, const FillStyle& style,
                   const std::string& label, const std::string& css_class) {
  AxesItem it;
  it.kind = ItemKind::kBand;
  const std::size_t n = std::min({x.size(), lo.size(), hi.size()});
  x.resize(n), lo.resize(n), hi.resize(n);
  it.x = std::move(x), it.y = std::move(lo), it.y2 = std::move(hi);
  it.fill = style, it.label = label, it.css_class = css_class;
  items_.push_back(std::move(it));
}

void Axes::AddRect(double x0, double y0, double x1, double y1, const FillStyle& style, const std::string& label,
                   const std::string& css_class, Attributes attributes) {
  AxesItem it;
  it.kind = ItemKind::kRect;
  it.x = {x0, x1}, it.y = {y0, y1};
  it.fill = style, it.label = label, it.css_class = css_class, it.attributes = std::move(attributes);
  items_.push_back(std::move(it));
}

void Axes::AddText(double x, double y, const std::string& text, Anchor anchor, double dx, double dy, double size,
                   const std::string& colour, const std::string& css_class, double rotate, bool bold) {
  AxesItem it;
  it.kind = ItemKind::kText;
  it.x = {x}, it.y = {y};
  it.text = text, it.anchor = anchor, it.dx = dx, it.dy = dy, it.size = size, it.colour = colour;
  it.css_class = css_class, it.rotate = rotate, it.bold = bold;
  items_.push_back(std::move(it));
}

void Axes::AddDimension(double x1, double y1, double x2, double y2, const std::string& label, const std::string& name,
                        double value, const std::string& colour, bool label_other_side) {
  AxesItem it;
  it.kind = ItemKind::kDimension;
  it.x = {x1, x2}, it.y = {y1, y2};
  it.text = label, it.name = name, it.value = value, it.colour = colour, it.double_headed = label_other_side;
  items_.push_back(std::move(it));
}

void Axes::AddArrow(double x1, double y1, double x2, double y2, const std::string& colour, double width,
                    bool double_headed, const std::string& css_class, Attributes attributes) {
  AxesItem it;
  it.kind = ItemKind::kArrow;
  it.x = {x1, x2}, it.y = {y1, y2};
  it.line.colour = colour, it.line.width = width, it.double_headed = double_headed;
  it.css_class = css_class, it.attributes = std::move(attributes);
  items_.push_back(std::move(it));
}

void Axes::AddHLine(double y, const LineStyle& style, const std::string& label, const std::string& css_class) {
  AxesItem it;
  it.kind = ItemKind::kHLine;
  it.y = {y}, it.x = {0};
  it.line = style, it.label = label, it.css_class = css_class;
  items_.push_back(std::move(it));
}

void Axes::AddVLine(double x, const LineStyle& style, const std::string& label, const std::string& css_class) {
  AxesItem it;
  it.kind = ItemKind::kVLine;
  it.x = {x}, it.y = {0};
  it.line = style, it.label = label, it.css_class = css_class;
  items_.push_back(std::move(it));
}

void Axes::AddLegendEntry(const std::string& label, const LineStyle& style) {
  AxesItem it;
  it.kind = ItemKind::kLegendLine;
  it.line = style, it.label = label;
  items_.push_back(std::move(it));
}

void Axes::AddLegendEntry(const std::string& label, const FillStyle& style) {
  AxesItem it;
  it.kind = ItemKind::kLegendFill;
  it.fill = style, it.label = label;
  items_.push_back(std::move(it));
}

void Axes::Include(double x, double y) {
  AxesItem it;
  it.kind = ItemKind::kInclude;
  it.x = {x}, it.y = {y};
  items_.push_back(std::move(it));
}

// ---- Figure -----------------------------------------------------------------------------------

Figure::Figure(int width, int height, std::string title) : width_(width), height_(height), title_(std::move(title)) {}

Axes& Figure::AddAxes(int row, int column) {
  if (row < 0) {
    int max_row = -1;
    for (const auto& p : positions_) max_row = std::max(max_row, p.first);
    row = max_row + 1;
  }
  axes_.emplace_back();
  positions_.emplace_back(row, std::max(0, column));
  return axes_.back();
}

void Figure::SetRowHeights(std::vector<double> heights) { row_heights_ = std::move(heights); }

void Figure::AddLegendEntry(const std::string& label, const LineStyle& style) { legend_.AddLegendEntry(label, style); }

void Figure::AddLegendEntry(const std::string& label, const FillStyle& style) { legend_.AddLegendEntry(label, style); }

namespace {

// The figure legend: beside the title, beside the subtitle, or in a row of its own. Returns the top of the panel
// grid, lowered when the legend takes a row.
double DrawFigureLegend(const Axes& legend, const std::string& title, const std::string& subtitle, double W,
                        double top, Writer* w) {
  const std::vector<LegendEntry> fig_entries = LegendEntries(legend);
  if (fig_entries.empty()) return top;
  double total = -kLegendGap;
  for (const LegendEntry& e : fig_entries) total += EntryWidth(e);
  const double title_w = title.empty() ? 0 : TextWidth(title, 15) * 1.08;
  const double subtitle_w = subtitle.empty() ? 0 : TextWidth(subtitle, 11.5);
  double y;
  if (!title.empty() && 12 + title_w + 30 + total <= W - 14) {
    y = 20;
  } else if (!subtitle.empty() && 12 + subtitle_w + 30 + total <= W - 14) {
    y = top - 14;
  } else {
    y = top + 6;
    top += 20;
  }
  w->out += "<g class=\"legend legend-figure\">\n";
  double x = std::max(12.0, W - 14 - total);
  for (const LegendEntry& e : fig_entries) {
    DrawSwatch(e, x, y, w);
    w->Text(x + kSwatch + 6, y + 4, e.label, kLegendSize, palette::kText, Anchor::kStart, "legend-label");
    x += EntryWidth(e);
  }
  w->out += "</g>\n";
  return top;
}

// Shared x per column: union of the data, the bottom panel labels it.
void ShareColumnX(const std::deque<Axes>& axes, const std::vector<std::pair<int, int>>& positions, int cols,
                  std::vector<PanelLayout>* layouts) {
  for (int c = 0; c < cols; ++c) {
    Range xr;
    int bottom_row = -1;
    for (std::size_t i = 0; i < axes.size(); ++i) {
      if (positions[i].second != c) continue;
      if (axes[i].x_limits) xr.Add(axes[i].x_limits->first), xr.Add(axes[i].x_limits->second);
      else if ((*layouts)[i].xr.valid()) xr.Add((*layouts)[i].xr.lo), xr.Add((*layouts)[i].xr.hi);
      bottom_row = std::max(bottom_row, positions[i].first);
    }
    for (std::size_t i = 0; i < axes.size(); ++i) {
      if (positions[i].second != c) continue;
      (*layouts)[i].xr = xr;
      (*layouts)[i].show_x_labels = (*layouts)[i].show_x_title = positions[i].first == bottom_row;
    }
  }
}

// The final axis ranges of a panel: its explicit limits, else the padded data range (x not padded when shared).
void ApplyLimits(const Axes& a, bool share_x, PanelLayout* l) {
  if (a.x_limits) {
    l->xr.lo = a.x_limits->first, l->xr.hi = a.x_limits->second;
  } else {
    Pad(&l->xr, share_x ? 0.0 : a.x_padding, a.x_include_zero);
  }
  if (a.y_limits) {
    l->yr.lo = a.y_limits->first, l->yr.hi = a.y_limits->second;
  } else {
    Pad(&l->yr, a.y_padding, a.y_include_zero);
  }
  if (!a.show_x_tick_labels) l->show_x_labels = false;
}

}  // namespace

std::string Figure::ToSvg(const std::string& plot_id) const {
  Writer w;
  const double W = width_, H = height_;
  std::string& out = w.out;
  out += "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + std::to_string(width_) + "\" height=\"" +
         std::to_string(height_) + "\" viewBox=\"0 0 " + std::to_string(width_) + " " + std::to_string(height_) + "\"" +
         Attr("data-plot", plot_id) + " role=\"img\"" + Attr("aria-label", title_.empty() ? plot_id : title_) +
         Attr("font-family", kFontFamily) + ">\n";
  out += "<title>" + EscapeXml(title_.empty() ? plot_id : title_) + "</title>\n";
  out += "<rect class=\"background\" x=\"0\" y=\"0\" width=\"" + std::to_string(width_) + "\" height=\"" +
         std::to_string(height_) + "\" fill=\"#FFFFFF\"/>\n";
  double top = 8;
  if (!title_.empty()) {
    w.Text(12, 24, title_, 15, palette::kText, Anchor::kStart, "figure-title", 0, true);
    top = 34;
  }
  if (!subtitle.empty()) {
    w.Text(12, top + 8, subtitle, 11.5, palette::kAxis, Anchor::kStart, "figure-subtitle");
    top += 18;
  }
  top = DrawFigureLegend(legend_, title_, subtitle, W, top, &w);
  std::vector<std::string> caption_lines;
  if (!caption.empty()) caption_lines = WrapText(caption, 10.5, W - 24);
  const double bottom = caption_lines.empty() ? 4 : 10 + 14 * static_cast<double>(caption_lines.size());
  for (std::size_t i = 0; i < caption_lines.size(); ++i) {
    w.Text(12, H - bottom + 14 + 14 * static_cast<double>(i), caption_lines[i], 10.5, palette::kAxis, Anchor::kStart,
           "figure-caption");
  }

  // Grid geometry.
  int rows = 0, cols = 0;
  for (const auto& [r, c] : positions_) rows = std::max(rows, r + 1), cols = std::max(cols, c + 1);
  if (rows == 0) {
    out += "</svg>\n";
    return out;
  }
  std::vector<double> rh(static_cast<std::size_t>(rows), 1.0);
  for (std::size_t i = 0; i < rh.size() && i < row_heights_.size(); ++i) rh[i] = row_heights_[i];
  double rh_sum = 0;
  for (double v : rh) rh_sum += v;
  const double grid_h = H - top - bottom, grid_w = W;
  std::vector<double> row_y(static_cast<std::size_t>(rows) + 1, top);
  for (int r = 0; r < rows; ++r) row_y[r + 1] = row_y[r] + grid_h * rh[r] / rh_sum;
  const double col_w = grid_w / cols;

  std::vector<PanelLayout> layouts(axes_.size());
  for (std::size_t i = 0; i < axes_.size(); ++i) {
    const auto [r, c] = positions_[i];
    layouts[i].cell = Rect{c * col_w, row_y[r], col_w, row_y[r + 1] - row_y[r]};
    DataRanges(axes_[i], &layouts[i].xr, &layouts[i].yr);
  }
  if (share_x) ShareColumnX(axes_, positions_, cols, &layouts);
  for (std::size_t i = 0; i < axes_.size(); ++i) ApplyLimits(axes_[i], share_x, &layouts[i]);
  // Left margin per column: the widest y tick label of the column, so the plot areas align.
  std::vector<double> left(static_cast<std::size_t>(cols), 0.0);
  for (std::size_t i = 0; i < axes_.size(); ++i) {
    const double plot_h = layouts[i].cell.h - 60;
    const double need = YTickLabelWidth(axes_[i], layouts[i].yr, plot_h) + 14 + (axes_[i].y_label.empty() ? 0 : 20);
    left[static_cast<std::size_t>(positions_[i].second)] = std::max(left[static_cast<std::size_t>(positions_[i].second)], need + 6);
  }
  for (std::size_t i = 0; i < axes_.size(); ++i) {
    RenderPanel(axes_[i], layouts[i], left[static_cast<std::size_t>(positions_[i].second)],
                plot_id + "-clip-" + std::to_string(i), &w);
  }
  out += "</svg>\n";
  return out;
}

}  // namespace shipfit::plot
