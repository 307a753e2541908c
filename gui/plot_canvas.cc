#include "plot_canvas.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace shipfit::gui {

namespace {

constexpr float kMarginLeft = 58.0f;
constexpr float kMarginRight = 10.0f;
constexpr float kMarginTop = 18.0f;
constexpr float kMarginBottom = 34.0f;
constexpr double kAutoMargin = 0.05;        // fraction of the data range added on each side
constexpr float kMinDrawnDistance = 0.5f;   // pixels between drawn polyline points
constexpr int kMaxPolylinePoints = 4000;    // per AddPolyline call (16-bit vertex indices)
constexpr ImU32 kColourBackground = IM_COL32(18, 20, 26, 255);
constexpr ImU32 kColourGrid = IM_COL32(255, 255, 255, 28);
constexpr ImU32 kColourAxisZero = IM_COL32(255, 255, 255, 70);
constexpr ImU32 kColourBorder = IM_COL32(255, 255, 255, 90);
constexpr ImU32 kColourTick = IM_COL32(200, 200, 200, 255);

std::string TickLabel(double v, double step) {
  if (std::abs(v) < step * 1e-9) v = 0.0;
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%g", v);
  return buf;
}

void Expand(double* lo, double* hi, bool has_data) {
  if (!has_data) {
    *lo = 0.0;
    *hi = 1.0;
    return;
  }
  double range = *hi - *lo;
  if (!(range > 0.0)) {
    const double half = std::max(1.0, std::abs(*lo) * 0.1);
    *lo -= half;
    *hi += half;
    return;
  }
  *lo -= kAutoMargin * range;
  *hi += kAutoMargin * range;
}

}  // namespace

PlotCanvas::PlotCanvas(const char* id, PlotOptions options, PlotView* view)
    : id_(id), options_(std::move(options)), view_(view) {
  if (options_.zoom_x_only) view_->auto_y = true;
}

void PlotCanvas::IncludePoint(double x, double y) {
  if (begun_ || !std::isfinite(x) || !std::isfinite(y)) return;
  if (!has_bounds_) {
    bx_min_ = bx_max_ = x;
    by_min_ = by_max_ = y;
    has_bounds_ = true;
    return;
  }
  bx_min_ = std::min(bx_min_, x);
  bx_max_ = std::max(bx_max_, x);
  by_min_ = std::min(by_min_, y);
  by_max_ = std::max(by_max_, y);
}

void PlotCanvas::Include(const std::vector<double>& x, const std::vector<double>& y) {
  const std::size_t n = std::min(x.size(), y.size());
  for (std::size_t i = 0; i < n; ++i) IncludePoint(x[i], y[i]);
}

double PlotCanvas::NiceStep(double range, double count) {
  if (!(range > 0.0) || !(count > 0.0)) return 1.0;
  const double raw = range / count;
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  const double f = raw / magnitude;
  const double nice = f < 1.5 ? 1.0 : (f < 3.5 ? 2.0 : (f < 7.5 ? 5.0 : 10.0));
  return nice * magnitude;
}

void PlotCanvas::ComputeLimits() {
  PlotView& v = *view_;
  if (v.auto_x) {
    v.x_min = bx_min_;
    v.x_max = bx_max_;
    Expand(&v.x_min, &v.x_max, has_bounds_);
  }
  if (v.auto_y) {
    v.y_min = by_min_;
    v.y_max = by_max_;
    Expand(&v.y_min, &v.y_max, has_bounds_);
    // In a history plot with pan/zoom on x, y follows the samples in view only loosely: the
    // whole record's range keeps the scale steady while the user scrolls.
  }
  if (!(v.x_max > v.x_min)) v.x_max = v.x_min + 1.0;
  if (!(v.y_max > v.y_min)) v.y_max = v.y_min + 1.0;
  const double w = std::max(1.0f, inner_max_.x - inner_min_.x);
  const double h = std::max(1.0f, inner_max_.y - inner_min_.y);
  if (options_.equal_axes) {
    // The same pixels per world unit on both axes: widen the axis that has room to spare.
    const double scale = std::min(w / (v.x_max - v.x_min), h / (v.y_max - v.y_min));
    const double cx = 0.5 * (v.x_min + v.x_max), cy = 0.5 * (v.y_min + v.y_max);
    v.x_min = cx - 0.5 * w / scale;
    v.x_max = cx + 0.5 * w / scale;
    v.y_min = cy - 0.5 * h / scale;
    v.y_max = cy + 0.5 * h / scale;
  }
  transform_.scale_x = w / (v.x_max - v.x_min);
  transform_.offset_x = inner_min_.x - v.x_min * transform_.scale_x;
  transform_.scale_y = -h / (v.y_max - v.y_min);
  transform_.offset_y = inner_max_.y - v.y_min * transform_.scale_y;
}

void PlotCanvas::HandleInput() {
  ImGui::SetCursorScreenPos(outer_min_);
  ImGui::InvisibleButton(id_.c_str(), ImVec2(outer_max_.x - outer_min_.x, outer_max_.y - outer_min_.y),
                         ImGuiButtonFlags_MouseButtonLeft);
  const bool hovered = ImGui::IsItemHovered();
  const ImGuiIO& io = ImGui::GetIO();
  PlotView& v = *view_;
  if (hovered && ImGui::IsMouseDoubleClicked(ImGuiMouseButton_Left)) {
    v.Reset();
    interacted_ = true;
    ComputeLimits();
    return;
  }
  if (hovered && io.MouseWheel != 0.0f) {
    const double factor = std::pow(0.85, static_cast<double>(io.MouseWheel));
    const double mx = transform_.ToWorldX(io.MousePos.x), my = transform_.ToWorldY(io.MousePos.y);
    v.x_min = mx + (v.x_min - mx) * factor;
    v.x_max = mx + (v.x_max - mx) * factor;
    v.auto_x = false;
    if (!options_.zoom_x_only) {
      v.y_min = my + (v.y_min - my) * factor;
      v.y_max = my + (v.y_max - my) * factor;
      v.auto_y = false;
    }
    interacted_ = true;
  }
  if (ImGui::IsItemActive() && ImGui::IsMouseDragging(ImGuiMouseButton_Left)) {
    const double dx = io.MouseDelta.x / transform_.scale_x;
    v.x_min -= dx;
    v.x_max -= dx;
    v.auto_x = false;
    if (!options_.zoom_x_only) {
      const double dy = io.MouseDelta.y / transform_.scale_y;
      v.y_min -= dy;
      v.y_max -= dy;
      v.auto_y = false;
    }
    interacted_ = true;
  }
  if (interacted_) ComputeLimits();
}

bool PlotCanvas::Begin(ImVec2 size) {
  begun_ = true;
  const ImVec2 avail = ImGui::GetContentRegionAvail();
  if (size.x <= 0) size.x = avail.x;
  if (size.y <= 0) size.y = avail.y;
  if (size.x < kMarginLeft + kMarginRight + 20 || size.y < kMarginTop + kMarginBottom + 20) {
    ImGui::Dummy(ImVec2(std::max(size.x, 1.0f), std::max(size.y, 1.0f)));
    return false;
  }
  outer_min_ = ImGui::GetCursorScreenPos();
  outer_max_ = ImVec2(outer_min_.x + size.x, outer_min_.y + size.y);
  inner_min_ = ImVec2(std::floor(outer_min_.x + kMarginLeft), std::floor(outer_min_.y + kMarginTop));
  inner_max_ = ImVec2(std::floor(outer_max_.x - kMarginRight), std::floor(outer_max_.y - kMarginBottom));
  ComputeLimits();
  HandleInput();
  draw_ = ImGui::GetWindowDrawList();
  DrawGrid();
  draw_->PushClipRect(inner_min_, inner_max_, true);
  if (options_.record != nullptr) {
    record_ = PlotRecord();
    record_.name = id_;
    record_.x_label = options_.x_label;
    record_.y_label = options_.y_label;
    record_.rect = {inner_min_.x, inner_min_.y, inner_max_.x, inner_max_.y};
    record_.transform = transform_;
    record_.equal_axes = options_.equal_axes;
  }
  return true;
}

void PlotCanvas::DrawGrid() {
  draw_->AddRectFilled(inner_min_, inner_max_, kColourBackground);
  const PlotView& v = *view_;
  const float w = inner_max_.x - inner_min_.x, h = inner_max_.y - inner_min_.y;
  const double step_x = NiceStep(v.x_max - v.x_min, w / 90.0);
  const double step_y = options_.equal_axes ? step_x : NiceStep(v.y_max - v.y_min, h / 45.0);
  const float text_h = ImGui::GetTextLineHeight();
  for (double x = std::ceil(v.x_min / step_x) * step_x; x <= v.x_max; x += step_x) {
    const float px = ToPixel(x, 0).x;
    const bool zero = std::abs(x) < step_x * 1e-9;
    draw_->AddLine(ImVec2(px, inner_min_.y), ImVec2(px, inner_max_.y), zero ? kColourAxisZero : kColourGrid);
    const std::string label = TickLabel(x, step_x);
    const float tw = ImGui::CalcTextSize(label.c_str()).x;
    draw_->AddText(ImVec2(px - 0.5f * tw, inner_max_.y + 3.0f), kColourTick, label.c_str());
  }
  for (double y = std::ceil(v.y_min / step_y) * step_y; y <= v.y_max; y += step_y) {
    const float py = ToPixel(0, y).y;
    const bool zero = std::abs(y) < step_y * 1e-9;
    draw_->AddLine(ImVec2(inner_min_.x, py), ImVec2(inner_max_.x, py), zero ? kColourAxisZero : kColourGrid);
    const std::string label = TickLabel(y, step_y);
    const float tw = ImGui::CalcTextSize(label.c_str()).x;
    draw_->AddText(ImVec2(inner_min_.x - tw - 4.0f, py - 0.5f * text_h), kColourTick, label.c_str());
  }
  if (!options_.y_label.empty()) {
    draw_->AddText(ImVec2(inner_min_.x, outer_min_.y + 1.0f), kColourTick, options_.y_label.c_str());
  }
  if (!options_.x_label.empty()) {
    const float tw = ImGui::CalcTextSize(options_.x_label.c_str()).x;
    draw_->AddText(ImVec2(inner_max_.x - tw, inner_max_.y + 4.0f + text_h), kColourTick, options_.x_label.c_str());
  }
}

void PlotCanvas::Line(const std::string& name, const std::vector<double>& x, const std::vector<double>& y,
                      ImU32 colour, float thickness, float dash) {
  if (draw_ == nullptr) return;
  const std::size_t n = std::min(x.size(), y.size());
  PlotSeriesRecord* rec = nullptr;
  if (options_.record != nullptr) {
    record_.series.push_back({name, colour, {}});
    rec = &record_.series.back();
    rec->points.reserve(n);
  }
  if (!name.empty()) LegendEntry(name, colour);
  scratch_.clear();
  auto flush = [&] {
    if (scratch_.size() >= 2) draw_->AddPolyline(scratch_.data(), static_cast<int>(scratch_.size()), colour, 0, thickness);
    scratch_.clear();
  };
  float dash_left = dash;
  bool dash_on = true;
  bool have_last = false;
  ImVec2 last;
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(x[i]) || !std::isfinite(y[i])) {
      flush();
      have_last = false;
      continue;
    }
    const ImVec2 p = ToPixel(x[i], y[i]);
    if (rec != nullptr) rec->points.push_back({p.x, p.y});
    if (!have_last) {
      have_last = true;
      last = p;
      if (dash_on) scratch_.push_back(p);
      continue;
    }
    const float dx = p.x - last.x, dy = p.y - last.y;
    const float d = std::sqrt(dx * dx + dy * dy);
    if (d < kMinDrawnDistance && i + 1 < n) continue;
    if (dash > 0.0f) {
      // Walk the segment in dash-sized pieces: an "on" piece ends with a flush, an "off" piece
      // leaves nothing behind.
      float t0 = 0.0f;
      while (d - t0 > dash_left) {
        t0 += dash_left;
        const ImVec2 q(last.x + dx * t0 / d, last.y + dy * t0 / d);
        scratch_.push_back(q);
        if (dash_on) flush();
        dash_on = !dash_on;
        dash_left = dash;
      }
      dash_left -= d - t0;
      if (dash_on) scratch_.push_back(p);
    } else {
      scratch_.push_back(p);
      if (static_cast<int>(scratch_.size()) >= kMaxPolylinePoints) {
        flush();
        scratch_.push_back(p);
      }
    }
    last = p;
  }
  flush();
}

void PlotCanvas::Polygon(const std::vector<std::array<double, 2>>& points, ImU32 fill, ImU32 outline,
                         float thickness) {
  if (draw_ == nullptr || points.size() < 3) return;
  scratch_.clear();
  for (const auto& p : points) scratch_.push_back(ToPixel(p[0], p[1]));
  // Without anti-aliased filling the winding order does not matter; the outline is anti-aliased.
  const ImDrawListFlags flags = draw_->Flags;
  draw_->Flags &= ~ImDrawListFlags_AntiAliasedFill;
  draw_->AddConvexPolyFilled(scratch_.data(), static_cast<int>(scratch_.size()), fill);
  draw_->Flags = flags;
  draw_->AddPolyline(scratch_.data(), static_cast<int>(scratch_.size()), outline, ImDrawFlags_Closed, thickness);
  scratch_.clear();
}

void PlotCanvas::Marker(double x, double y, float radius, ImU32 colour, bool filled) {
  if (draw_ == nullptr) return;
  const ImVec2 p = ToPixel(x, y);
  if (filled) draw_->AddCircleFilled(p, radius, colour, 12);
  else draw_->AddCircle(p, radius, colour, 12, 1.5f);
}

void PlotCanvas::Text(double x, double y, const std::string& text, ImU32 colour, ImVec2 pixel_offset) {
  if (draw_ == nullptr) return;
  const ImVec2 p = ToPixel(x, y);
  draw_->AddText(ImVec2(p.x + pixel_offset.x, p.y + pixel_offset.y), colour, text.c_str());
}

void PlotCanvas::HorizontalLine(double y, ImU32 colour, float thickness) {
  if (draw_ == nullptr) return;
  const float py = ToPixel(0, y).y;
  draw_->AddLine(ImVec2(inner_min_.x, py), ImVec2(inner_max_.x, py), colour, thickness);
}

void PlotCanvas::VerticalLine(double x, ImU32 colour, float thickness) {
  if (draw_ == nullptr) return;
  const float px = ToPixel(x, 0).x;
  draw_->AddLine(ImVec2(px, inner_min_.y), ImVec2(px, inner_max_.y), colour, thickness);
}

void PlotCanvas::LegendEntry(const std::string& name, ImU32 colour) {
  for (const auto& entry : legend_) {
    if (entry.first == name) return;
  }
  legend_.emplace_back(name, colour);
}

void PlotCanvas::End() {
  if (draw_ == nullptr) return;
  draw_->PopClipRect();
  if (!legend_.empty()) {
    float width = 0.0f;
    for (const auto& entry : legend_) width = std::max(width, ImGui::CalcTextSize(entry.first.c_str()).x);
    const float line_h = ImGui::GetTextLineHeight() + 2.0f;
    const ImVec2 box_max(inner_max_.x - 6.0f, inner_min_.y + 6.0f + line_h * static_cast<float>(legend_.size()) + 6.0f);
    const ImVec2 box_min(box_max.x - width - 36.0f, inner_min_.y + 6.0f);
    draw_->AddRectFilled(box_min, box_max, IM_COL32(10, 10, 14, 200), 3.0f);
    float y = box_min.y + 4.0f;
    for (const auto& entry : legend_) {
      const float mid = y + 0.5f * ImGui::GetTextLineHeight();
      draw_->AddLine(ImVec2(box_min.x + 6.0f, mid), ImVec2(box_min.x + 24.0f, mid), entry.second, 3.0f);
      draw_->AddText(ImVec2(box_min.x + 30.0f, y), IM_COL32(230, 230, 230, 255), entry.first.c_str());
      y += line_h;
    }
  }
  draw_->AddRect(inner_min_, inner_max_, kColourBorder);
  if (options_.record != nullptr) options_.record->push_back(std::move(record_));
  draw_ = nullptr;
}

}  // namespace shipfit::gui
