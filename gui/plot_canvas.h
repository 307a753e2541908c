// Plots drawn with Dear ImGui's draw lists (ImPlot is not packaged for Debian 12): a rectangle
// with a world-to-pixel transform, grid and tick labels, optional equal axes (tracks), pan by
// dragging, zoom with the mouse wheel about the cursor, and a double click to follow the data again.
//
//   PlotCanvas plot("track", options, &view);     // view: persistent limits, one per plot
//   plot.Include(east, north);                    // data bounds first (for auto-fit)
//   plot.Begin(ImVec2(600, 400));                 // transform fixed from here on
//   plot.Line("simulated", east, north, kColour, 3.0f);
//   plot.End();                                   // legend, border; records the plot when asked
//
// The transform is affine per axis, pixel_x = scale_x * x + offset_x and
// pixel_y = scale_y * y + offset_y (scale_y < 0: y grows upwards), in ImGui screen pixels,
// which are the framebuffer's pixels (top-left origin) at a framebuffer scale of 1. With
// record = true, Begin..End also fill a PlotRecord (rectangle, transform, every projected sample
// of every line) that scenario mode writes beside its screenshots so tests can check what was drawn.
//
// Common mistakes: calling Include after Begin (ignored: the limits are already fixed); passing
// series of different lengths (the shorter one is used).
#ifndef SHIPFIT_GUI_PLOT_CANVAS_H_
#define SHIPFIT_GUI_PLOT_CANVAS_H_

#include <array>
#include <string>
#include <vector>

#include <imgui.h>

namespace shipfit::gui {

// Persistent limits of one plot: following the data (auto) until the user pans or zooms.
struct PlotView {
  bool auto_x = true, auto_y = true;
  double x_min = 0.0, x_max = 1.0, y_min = 0.0, y_max = 1.0;
  void Reset() { auto_x = auto_y = true; }
};

struct PlotTransform {
  double scale_x = 1.0, offset_x = 0.0, scale_y = -1.0, offset_y = 0.0;
  ImVec2 ToPixel(double x, double y) const {
    return ImVec2(static_cast<float>(scale_x * x + offset_x), static_cast<float>(scale_y * y + offset_y));
  }
  double ToWorldX(double px) const { return (px - offset_x) / scale_x; }
  double ToWorldY(double py) const { return (py - offset_y) / scale_y; }
};

struct PlotSeriesRecord {
  std::string name;
  ImU32 colour = 0;
  std::vector<std::array<float, 2>> points;  // pixel positions, one per sample
};

struct PlotRecord {
  std::string name;
  std::string x_label, y_label;
  std::array<float, 4> rect{};  // inner (data) area: x0, y0, x1, y1 pixels
  PlotTransform transform;
  bool equal_axes = false;
  std::vector<PlotSeriesRecord> series;
};

struct PlotOptions {
  bool equal_axes = false;   // one world unit = the same pixels on both axes (tracks)
  bool zoom_x_only = false;  // wheel and drag act on x only; y follows the data (time histories)
  std::string x_label;
  std::string y_label;
  std::vector<PlotRecord>* record = nullptr;  // when set, End() appends this plot's PlotRecord
};

class PlotCanvas {
 public:
  PlotCanvas(const char* id, PlotOptions options, PlotView* view);

  // Data bounds for auto-fit (before Begin). Non-finite values are skipped.
  void Include(const std::vector<double>& x, const std::vector<double>& y);
  void IncludePoint(double x, double y);
  // Lays out the plot at the cursor (size.x or size.y <= 0: the available width / height) and
  // handles pan and zoom. Returns false when the plot has no area.
  bool Begin(ImVec2 size);
  void End();

  const PlotTransform& transform() const { return transform_; }
  bool interacted() const { return interacted_; }  // panned or zoomed in this frame
  ImDrawList* draw_list() const { return draw_; }
  ImVec2 ToPixel(double x, double y) const { return transform_.ToPixel(x, y); }
  ImVec2 inner_min() const { return inner_min_; }
  ImVec2 inner_max() const { return inner_max_; }

  // A polyline through (x[i], y[i]); points closer than half a pixel to the last drawn one are
  // skipped (the line stays within half a pixel of every sample). dash > 0: dashes of that many
  // pixels. An empty name keeps it out of the legend.
  void Line(const std::string& name, const std::vector<double>& x, const std::vector<double>& y, ImU32 colour,
            float thickness, float dash = 0.0f);
  // A closed polygon in world coordinates, filled and outlined.
  void Polygon(const std::vector<std::array<double, 2>>& points, ImU32 fill, ImU32 outline, float thickness);
  void Marker(double x, double y, float radius, ImU32 colour, bool filled);
  void Text(double x, double y, const std::string& text, ImU32 colour, ImVec2 pixel_offset = ImVec2(0, 0));
  // Horizontal and vertical lines across the plot.
  void HorizontalLine(double y, ImU32 colour, float thickness = 1.0f);
  void VerticalLine(double x, ImU32 colour, float thickness = 1.0f);
  void LegendEntry(const std::string& name, ImU32 colour);

  // A "nice" tick spacing (1, 2 or 5 x 10^k) for `range` split into about `count` intervals.
  static double NiceStep(double range, double count);

 private:
  void ComputeLimits();
  void HandleInput();
  void DrawGrid();

  std::string id_;
  PlotOptions options_;
  PlotView* view_;
  bool has_bounds_ = false;
  double bx_min_ = 0, bx_max_ = 0, by_min_ = 0, by_max_ = 0;
  ImVec2 outer_min_, outer_max_, inner_min_, inner_max_;
  PlotTransform transform_;
  ImDrawList* draw_ = nullptr;
  bool begun_ = false;
  bool interacted_ = false;
  std::vector<std::pair<std::string, ImU32>> legend_;
  PlotRecord record_;
  std::vector<ImVec2> scratch_;
};

// The colours the plots use, chosen to be distinct from each other and from the dark theme (tests
// look for kColourSimulated in screenshots).
constexpr ImU32 kColourSimulated = IM_COL32(255, 140, 0, 255);   // orange
constexpr ImU32 kColourMeasured = IM_COL32(40, 200, 255, 255);   // cyan
constexpr ImU32 kColourBefore = IM_COL32(190, 190, 190, 255);    // grey
constexpr ImU32 kColourAfter = IM_COL32(120, 230, 80, 255);      // green
constexpr ImU32 kColourThird = IM_COL32(230, 90, 200, 255);      // magenta
constexpr ImU32 kColourOutline = IM_COL32(200, 210, 230, 170);
constexpr ImU32 kColourOutlineFill = IM_COL32(200, 210, 230, 40);
constexpr ImU32 kColourMark = IM_COL32(255, 255, 120, 255);
constexpr ImU32 kColourPass = IM_COL32(90, 220, 110, 255);
constexpr ImU32 kColourFail = IM_COL32(255, 80, 80, 255);

}  // namespace shipfit::gui

#endif  // SHIPFIT_GUI_PLOT_CANVAS_H_
