// SVG figures without a plotting library (docs/plots.md): Debian 12 has no maintained C++ library
// that writes self-contained SVG with equal-aspect axes, dimension lines and inline-embeddable
// markup, so shipfit draws its few chart types itself with this one small module.
//
//   Figure fig(820, 600, "Turning circle, 35 deg to starboard");
//   Axes& ax = fig.AddAxes();                   // one panel filling the figure
//   ax.x_label = "y0 (east) [m]"; ax.y_label = "x0 (north) [m]"; ax.equal_aspect = true;
//   ax.AddLine(east, north, LineStyle{palette::kBlue, 2.0}, "prediction");
//   ax.AddDimension(x1, y1, x2, y2, "advance 570 m", "advance", 570.2);
//   std::string svg = fig.ToSvg("trajectory-turn35");   // <svg ... data-plot="trajectory-turn35">
//
// Colours are the Okabe-Ito colour-blind-safe palette (Okabe & Ito 2008) plus neutral greys; no
// other colour is ever written. Every element that carries meaning has a class (and data-*
// attributes: tick values, dimension values, overshoot values) so tests and scripts can read the
// picture back. Element ids are prefixed with the plot id, so several figures can be inlined in one
// HTML page. Text uses the generic font stack "DejaVu Sans, Helvetica, Arial, sans-serif": no web
// fonts, nothing is loaded from the network.
#ifndef SHIPFIT_PLOTTING_FIGURE_H_
#define SHIPFIT_PLOTTING_FIGURE_H_

#include <array>
#include <deque>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace shipfit::plot {

// ---- the Okabe-Ito palette ------------------------------------------------------------------
namespace palette {
inline constexpr const char* kBlack = "#000000";
inline constexpr const char* kOrange = "#E69F00";
inline constexpr const char* kSkyBlue = "#56B4E9";
inline constexpr const char* kBluishGreen = "#009E73";
inline constexpr const char* kYellow = "#F0E442";
inline constexpr const char* kBlue = "#0072B2";
inline constexpr const char* kVermillion = "#D55E00";
inline constexpr const char* kReddishPurple = "#CC79A7";
// Neutral greys for axes, grid and text (not part of the palette; r = g = b).
inline constexpr const char* kText = "#222222";
inline constexpr const char* kAxis = "#555555";
inline constexpr const char* kGrid = "#E3E3E3";
inline constexpr const char* kMuted = "#888888";
}  // namespace palette

// The eight Okabe-Ito colours in their published order (black, orange, sky blue, bluish green,
// yellow, blue, vermillion, reddish purple).
const std::array<const char*, 8>& OkabeIto();
// Colours for data series in order of use: blue, vermillion, bluish green, orange, reddish purple,
// sky blue, black, yellow (yellow last: it is faint on white). Wraps around.
const char* SeriesColour(int index);
// True when `colour` ("#RRGGBB", any case) is an Okabe-Ito colour or a neutral grey (r = g = b).
bool IsPaletteOrGrey(const std::string& colour);

// ---- ticks ------------------------------------------------------------------------------------
// "Nice" tick positions (1, 2, 2.5, 5 x 10^k steps) covering [lo, hi] with about `target` ticks;
// *step gets the spacing. Returns the ticks inside [lo, hi] (with a small tolerance).
std::vector<double> NiceTicks(double lo, double hi, int target, double* step);
// A tick label with as many decimals as the step needs; "−" (U+2212) for negatives.
std::string FormatTick(double value, double step);
// A number with `significant` digits for labels ("570", "3.54", "0.0123", "1.2e+04").
std::string FormatNumber(double value, int significant = 3);

// ---- styles -----------------------------------------------------------------------------------
enum class Marker { kNone, kCircle, kSquare, kTriangle, kDiamond, kCross };

struct LineStyle {
  LineStyle() = default;
  LineStyle(std::string colour_, double width_, std::string dash_ = "", double opacity_ = 1.0)
      : colour(std::move(colour_)), width(width_), dash(std::move(dash_)), opacity(opacity_) {}
  std::string colour = palette::kBlue;
  double width = 1.8;
  std::string dash;            // SVG stroke-dasharray, "" = solid, e.g. "6 4"
  double opacity = 1.0;
  Marker marker = Marker::kNone;
  double marker_size = 5.0;    // px
  int marker_every = 1;        // a marker every n-th point
  bool marker_filled = true;
};

struct FillStyle {
  FillStyle() = default;
  FillStyle(std::string fill_, double fill_opacity_, std::string stroke_ = "", double stroke_width_ = 1.0,
            double stroke_opacity_ = 1.0)
      : fill(std::move(fill_)), fill_opacity(fill_opacity_), stroke(std::move(stroke_)), stroke_width(stroke_width_),
        stroke_opacity(stroke_opacity_) {}
  std::string fill = palette::kSkyBlue;
  double fill_opacity = 0.3;
  std::string stroke;          // "" = no outline
  double stroke_width = 1.0;
  double stroke_opacity = 1.0;
};

enum class Anchor { kStart, kMiddle, kEnd };
// kAbove: outside the plot area, in a row (or rows) above it, right-aligned beside the panel title
// when there is room.
enum class LegendPosition { kBest, kTopLeft, kTopRight, kBottomLeft, kBottomRight, kAbove, kNone };

// Extra attributes of an element, e.g. {{"data-value", "570.2"}}.
using Attributes = std::vector<std::pair<std::string, std::string>>;

// ---- axes -------------------------------------------------------------------------------------
enum class ItemKind { kLine, kPolygon, kBand, kRect, kText, kDimension, kArrow, kHLine, kVLine, kLegendLine,
                      kLegendFill, kInclude };

// One thing drawn in a panel, in data coordinates (filled in by the Axes::Add* functions).
struct AxesItem {
  ItemKind kind = ItemKind::kLine;
  std::vector<double> x, y, y2;  // points; a band's lo in y and hi in y2
  LineStyle line;
  FillStyle fill;
  std::string label;             // legend text ("" = not in the legend)
  std::string css_class;
  Attributes attributes;
  std::string text;              // text items and dimension labels
  Anchor anchor = Anchor::kStart;
  double dx = 0, dy = 0, size = 11, rotate = 0;
  bool bold = false;
  std::string colour;
  std::string name;              // dimension name
  double value = 0;              // dimension value
  bool double_headed = false;    // arrows; for a dimension: the label on the other side
};

// One panel: data items in data coordinates, drawn into its rectangle of the figure.
class Axes {
 public:
  std::string title;
  std::string x_label;          // with the unit, e.g. "time t [s]"
  std::string y_label;
  bool equal_aspect = false;    // same metres per pixel on both axes
  bool grid = true;
  bool show_x_tick_labels = true;
  LegendPosition legend = LegendPosition::kBest;
  std::optional<std::pair<double, double>> x_limits;  // default: the data, padded
  std::optional<std::pair<double, double>> y_limits;
  double x_padding = 0.03;      // fraction of the range added on each side (auto limits)
  double y_padding = 0.06;
  bool x_include_zero = false;
  bool y_include_zero = false;
  // Categorical y axis (tornado charts): labels at these y values instead of numeric ticks.
  std::vector<std::pair<double, std::string>> y_categories;
  std::string css_class;        // class of the panel's <g>

  // A polyline (and/or markers). Non-finite points break the line.
  void AddLine(std::vector<double> x, std::vector<double> y, const LineStyle& style, const std::string& label = "",
               const std::string& css_class = "", Attributes attributes = {});
  // A closed polygon.
  void AddPolygon(std::vector<double> x, std::vector<double> y, const FillStyle& style, const std::string& label = "",
                  const std::string& css_class = "", Attributes attributes = {});
  // A shaded band between lo(x) and hi(x).
  void AddBand(std::vector<double> x, std::vector<double> lo, std::vector<double> hi, const FillStyle& style,
               const std::string& label = "", const std::string& css_class = "");
  // Rectangle [x0, x1] x [y0, y1] (bars).
  void AddRect(double x0, double y0, double x1, double y1, const FillStyle& style, const std::string& label = "",
               const std::string& css_class = "", Attributes attributes = {});
  // Text at a data point, offset by (dx, dy) px (dy positive downwards), rotated by `rotate` deg.
  void AddText(double x, double y, const std::string& text, Anchor anchor = Anchor::kStart, double dx = 0,
               double dy = 0, double size = 11, const std::string& colour = palette::kText,
               const std::string& css_class = "", double rotate = 0, bool bold = false);
  // A dimension line between two data points: arrowheads at both ends, the label centred on the
  // line (rotated along it, kept upright) with a white halo. <g class="dimension"
  // data-dimension=NAME data-value=VALUE>.
  // label_other_side: the label below the (upright) line instead of above it.
  void AddDimension(double x1, double y1, double x2, double y2, const std::string& label, const std::string& name,
                    double value, const std::string& colour = palette::kText, bool label_other_side = false);
  // An arrow from (x1, y1) to (x2, y2) (head at the end; both ends when double_headed).
  void AddArrow(double x1, double y1, double x2, double y2, const std::string& colour, double width,
                bool double_headed, const std::string& css_class = "", Attributes attributes = {});
  // Reference lines across the whole panel.
  void AddHLine(double y, const LineStyle& style, const std::string& label = "", const std::string& css_class = "");
  void AddVLine(double x, const LineStyle& style, const std::string& label = "", const std::string& css_class = "");
  // A legend-only entry (explains a line style or a fill without drawing data).
  void AddLegendEntry(const std::string& label, const LineStyle& style);
  void AddLegendEntry(const std::string& label, const FillStyle& style);
  // Extends the auto limits to include this point (nothing is drawn).
  void Include(double x, double y);

  bool empty() const { return items_.empty(); }
  const std::vector<AxesItem>& items() const { return items_; }

 private:
  std::vector<AxesItem> items_;
};

// ---- figure ---------------------------------------------------------------------------------
// A figure: a title and panels laid out in a grid (rows x columns) of equal columns, rows of equal
// height unless row heights are given.
class Figure {
 public:
  Figure(int width, int height, std::string title = "");

  // Adds a panel at (row, column); the grid grows to fit. row = -1: a new row below the others.
  // The reference stays valid while the figure lives.
  Axes& AddAxes(int row = -1, int column = 0);
  // Relative heights of the rows (default all 1).
  void SetRowHeights(std::vector<double> heights);
  // Share the x limits of all panels in a column (time histories); only the bottom panel of the
  // column shows tick labels and the x label.
  bool share_x = false;
  std::string subtitle;         // one smaller line under the title
  std::string caption;          // a note at the bottom (e.g. assumptions)
  // A legend for the whole figure (entries shared by every panel), right-aligned in the title
  // rows, or in a row of its own under them when it does not fit beside the title.
  void AddLegendEntry(const std::string& label, const LineStyle& style);
  void AddLegendEntry(const std::string& label, const FillStyle& style);
  int width() const { return width_; }
  int height() const { return height_; }
  const std::string& title() const { return title_; }
  std::size_t num_axes() const { return axes_.size(); }
  Axes& axes(std::size_t i) { return axes_[i]; }

  // The SVG document: <svg xmlns=... width height viewBox data-plot="plot_id" role="img">.
  // plot_id must be a valid XML id fragment ([A-Za-z0-9_-]).
  std::string ToSvg(const std::string& plot_id) const;

 private:
  int width_;
  int height_;
  std::string title_;
  std::deque<Axes> axes_;                       // deque: references stay valid
  Axes legend_;                                 // holds the figure legend's entries only
  std::vector<std::pair<int, int>> positions_;  // (row, column) of each panel
  std::vector<double> row_heights_;
};

// Escapes &, <, >, " and ' for XML text and attribute values.
std::string EscapeXml(const std::string& text);

}  // namespace shipfit::plot

#endif  // SHIPFIT_PLOTTING_FIGURE_H_
