// The Trajectory and Time-histories tabs, and the track plot they share with the Coefficients and
// Fit tabs.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <functional>

#include "panels.h"
#include "shipfit/core/angles.h"

namespace shipfit::gui {

namespace {

// Plan view of a hull, x forward (fraction of L), y starboard (fraction of B), clockwise from the
// bow: an illustration to scale, not the ship's lines.
constexpr std::array<std::array<double, 2>, 13> kHullOutline = {{{0.50, 0.00},
                                                                 {0.44, 0.22},
                                                                 {0.32, 0.44},
                                                                 {0.18, 0.50},
                                                                 {-0.36, 0.50},
                                                                 {-0.47, 0.42},
                                                                 {-0.50, 0.30},
                                                                 {-0.50, -0.30},
                                                                 {-0.47, -0.42},
                                                                 {-0.36, -0.50},
                                                                 {0.18, -0.50},
                                                                 {0.32, -0.44},
                                                                 {0.44, -0.22}}};

// The outline at midship (north, east) and heading psi, as plot points (east, north).
std::vector<std::array<double, 2>> OutlineAt(double north, double east, double psi, double length, double beam) {
  std::vector<std::array<double, 2>> points;
  const double c = std::cos(psi), s = std::sin(psi);
  for (const auto& p : kHullOutline) {
    const double xb = p[0] * length, yb = p[1] * beam;
    points.push_back({east + xb * s + yb * c, north + xb * c - yb * s});
  }
  return points;
}

std::string BaseName(const std::string& path) {
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

void DrawCharacteristicsSummary(Session* s, const SimulationRun& run) {
  if (run.characteristics.empty()) {
    ImGui::PushTextWrapPos(0.0f);
    ImGui::TextDisabled("No characteristics%s%s", run.characteristics_error.empty() ? "" : ": ",
                        run.characteristics_error.c_str());
    ImGui::PopTextWrapPos();
    return;
  }
  const ManoeuvreCharacteristics& j = run.characteristics;
  if (ImGui::BeginTable("summary", 3, ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingFixedFit)) {
    ImGui::TableSetupColumn("characteristic");
    ImGui::TableSetupColumn("value");
    ImGui::TableSetupColumn("/ L");
    ImGui::TableHeadersRow();
    for (const MetricRow& row : MetricRows(j)) {
      if (!IsCharacteristicMetric(row.key) || row.key == "steady_turning_diameter_fit_m" ||
          row.key == "steady_speed_mps" || row.key == "steady_yaw_rate_degps") {
        continue;
      }
      ImGui::TableNextRow();
      ImGui::TableSetColumnIndex(0);
      ImGui::TextUnformatted(row.label.c_str());
      ImGui::TableSetColumnIndex(1);
      if (row.value) ImGui::TextUnformatted(FormatMetric(*row.value, row.unit).c_str());
      else ImGui::TextDisabled("not reached");
      ImGui::TableSetColumnIndex(2);
      const std::string base = row.key.size() > 2 && row.key.compare(row.key.size() - 2, 2, "_m") == 0
                                   ? row.key.substr(0, row.key.size() - 2) + "_L"
                                   : "";
      if (const std::optional<double> ratio = base.empty() ? std::nullopt : FindMetric(j, base)) {
        ImGui::Text("%.2f", *ratio);
      }
    }
    ImGui::EndTable();
  }
  ImGui::Spacing();
  const TrialOverlay* trial = s->state.trial();
  const ManoeuvreCharacteristics* measured =
      trial != nullptr && trial->manoeuvre == run.spec.text && !trial->characteristics.empty() ? &trial->characteristics
                                                                                               : nullptr;
  DrawImoTable("imo_summary", j, measured, /*compact=*/true);
}

}  // namespace

void DrawTrack(const char* id, Session* s, PlotView* view, ImVec2 size, const std::vector<TrackSeries>& series,
               double length, double beam) {
  PlotOptions options;
  options.equal_axes = true;
  options.x_label = "y0, east [m]";
  options.y_label = "x0, north [m]";
  options.record = s->record_plots ? &s->plots : nullptr;
  PlotCanvas plot(id, options, view);
  for (const TrackSeries& t : series) {
    if (t.run == nullptr || !t.run->Has(Channel::kX) || !t.run->Has(Channel::kY)) continue;
    const std::vector<double>& north = (*t.run)[Channel::kX];
    const std::vector<double>& east = (*t.run)[Channel::kY];
    plot.Include(east, north);
    if (t.outlines && !north.empty()) {
      // Room for the hull around the track's extremes.
      const auto [n_lo, n_hi] = std::minmax_element(north.begin(), north.end());
      const auto [e_lo, e_hi] = std::minmax_element(east.begin(), east.end());
      plot.IncludePoint(*e_lo - 0.5 * length, *n_lo - 0.5 * length);
      plot.IncludePoint(*e_hi + 0.5 * length, *n_hi + 0.5 * length);
    }
  }
  if (!plot.Begin(size)) return;
  for (const TrackSeries& t : series) {
    if (!t.outlines || t.run == nullptr || !t.run->Has(Channel::kPsi) || !t.run->Has(Channel::kX)) continue;
    const Trajectory& r = *t.run;
    const double interval = std::max(1.0, s->ui.outline_interval_s);
    double next = r.t.front();
    for (std::size_t i = 0; i < r.size(); ++i) {
      if (r.t[i] + 1e-9 < next) continue;
      plot.Polygon(OutlineAt(r[Channel::kX][i], r[Channel::kY][i], r[Channel::kPsi][i], length, beam),
                   kColourOutlineFill, kColourOutline, 1.0f);
      next += interval;
    }
  }
  for (const TrackSeries& t : series) {
    if (t.run == nullptr || !t.run->Has(Channel::kX) || !t.run->Has(Channel::kY)) continue;
    plot.Line(t.name, (*t.run)[Channel::kY], (*t.run)[Channel::kX], t.colour, t.thickness, t.dash);
  }
  for (const TrackSeries& t : series) {
    if (!t.marks || t.run == nullptr || !t.run->Has(Channel::kX) || t.run->size() < 2) continue;
    const Trajectory& r = *t.run;
    plot.Marker(r[Channel::kY].front(), r[Channel::kX].front(), 4.0f, kColourMark, true);
    plot.Text(r[Channel::kY].front(), r[Channel::kX].front(), "execute", kColourMark, ImVec2(8, -6));
    for (const double degrees : {90.0, 180.0}) {
      const std::optional<double> time = HeadingChangeTime(r, degrees);
      if (!time) continue;
      const double north = InterpolateLinear(r.t, r[Channel::kX], *time);
      const double east = InterpolateLinear(r.t, r[Channel::kY], *time);
      plot.Marker(east, north, 6.0f, kColourMark, false);
      char label[48];
      std::snprintf(label, sizeof(label), "%.0f deg, %.0f s", degrees, *time);
      // Right of the mark, or left of it near the plot's right edge.
      const float width = ImGui::CalcTextSize(label).x;
      const bool left = plot.ToPixel(east, north).x + 9.0f + width > plot.inner_max().x;
      plot.Text(east, north, label, kColourMark, ImVec2(left ? -9.0f - width : 9.0f, -16.0f));
    }
  }
  plot.End();
}

void DrawTrajectoryTab(Session* s) {
  AppState& state = s->state;
  UiState& ui = s->ui;
  const SimulationRun& run = state.Current();
  if (!run.valid) {
    ImGui::TextColored(ImGui::ColorConvertU32ToFloat4(kColourFail), "No trajectory: %s", run.error.c_str());
    return;
  }
  const float side = 340.0f;
  const ImVec2 avail = ImGui::GetContentRegionAvail();
  ImGui::BeginChild("track_plot", ImVec2(avail.x - side - ImGui::GetStyle().ItemSpacing.x, 0), false,
                    ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoScrollWithMouse);
  std::vector<TrackSeries> series;
  if (const TrialOverlay* t = state.trial()) {
    series.push_back({"measured " + BaseName(t->path), &t->data, kColourMeasured, 1.5f, 0.0f, false, false});
  }
  series.push_back({"simulated " + run.spec.text, &run.trajectory, kColourSimulated, 3.0f, 0.0f, ui.show_outlines, true});
  DrawTrack("trajectory", s, &ui.trajectory_view, ImVec2(0, 0), series, run.length, run.beam);
  ImGui::EndChild();
  ImGui::SameLine();
  ImGui::BeginChild("track_side", ImVec2(0, 0), false);
  ImGui::TextUnformatted(run.spec.Describe().c_str());
  ImGui::TextDisabled("L = %.2f m, U0 = %.3f m/s", run.length, run.approach_speed);
  ImGui::Spacing();
  DrawCharacteristicsSummary(s, run);
  ImGui::Spacing();
  ImGui::Separator();
  ImGui::Checkbox("ship outlines", &ui.show_outlines);
  ImGui::SameLine();
  float interval = static_cast<float>(ui.outline_interval_s);
  ImGui::SetNextItemWidth(110);
  if (ImGui::SliderFloat("every [s]", &interval, 10.0f, 300.0f, "%.0f")) ui.outline_interval_s = interval;
  if (run.beam_assumed) ImGui::TextDisabled("outline beam L/7 (no particular B)");
  if (ImGui::Button("Fit view")) ui.trajectory_view.Reset();
  ImGui::SameLine();
  ImGui::TextDisabled("drag pans, wheel zooms");
  ImGui::EndChild();
}

void DrawHistoriesTab(Session* s) {
  AppState& state = s->state;
  UiState& ui = s->ui;
  const SimulationRun& run = state.Current();
  if (!run.valid) {
    ImGui::TextColored(ImGui::ColorConvertU32ToFloat4(kColourFail), "No run: %s", run.error.c_str());
    return;
  }
  const Trajectory& r = run.trajectory;
  const Trajectory* m = state.trial() != nullptr ? &state.trial()->data : nullptr;
  using Adder = std::function<void(PlotCanvas*, bool include)>;
  auto channel = [](const Trajectory& t, Channel c, bool degrees) {
    return degrees ? Degrees(t[c]) : t[c];
  };
  // Each plot: title, y label and the series (simulated, then measured when the trial has it).
  auto simple = [&](Channel c, bool degrees) -> Adder {
    return [&, c, degrees](PlotCanvas* p, bool include) {
      const std::vector<double> sim = channel(r, c, degrees);
      const std::vector<double> meas = m != nullptr && m->Has(c) ? channel(*m, c, degrees) : std::vector<double>();
      if (include) {
        p->Include(r.t, sim);
        if (!meas.empty()) p->Include(m->t, meas);
        return;
      }
      if (!meas.empty()) p->Line("measured", m->t, meas, kColourMeasured, 1.5f);
      p->Line("simulated", r.t, sim, kColourSimulated, 2.5f);
    };
  };
  const Adder rudder = [&](PlotCanvas* p, bool include) {
    const std::vector<double> actual = Degrees(r[Channel::kDelta]);
    const std::vector<double>* commanded = ExtraColumn(r, "delta_c_deg");
    const std::vector<double>* effective = ExtraColumn(r, "delta_eff_deg");
    const std::vector<double> meas = m != nullptr && m->Has(Channel::kDelta) ? Degrees((*m)[Channel::kDelta])
                                                                             : std::vector<double>();
    if (include) {
      p->Include(r.t, actual);
      if (commanded != nullptr) p->Include(r.t, *commanded);
      if (effective != nullptr) p->Include(r.t, *effective);
      if (!meas.empty()) p->Include(m->t, meas);
      return;
    }
    if (!meas.empty()) p->Line("measured", m->t, meas, kColourMeasured, 1.5f);
    if (commanded != nullptr) p->Line("commanded", r.t, *commanded, kColourBefore, 1.5f, 6.0f);
    if (effective != nullptr) p->Line("effective", r.t, *effective, kColourAfter, 1.5f);
    p->Line("actual", r.t, actual, kColourSimulated, 2.5f);
  };
  const Adder drift = [&](PlotCanvas* p, bool include) {
    const std::vector<double>* at_rudder = ExtraColumn(r, "beta_rudder_deg");
    const std::vector<double>* midship = ExtraColumn(r, "beta_deg");
    if (include) {
      if (at_rudder != nullptr) p->Include(r.t, *at_rudder);
      if (midship != nullptr) p->Include(r.t, *midship);
      return;
    }
    if (midship != nullptr) p->Line("midship", r.t, *midship, kColourBefore, 1.5f);
    if (at_rudder != nullptr) p->Line("at the rudder", r.t, *at_rudder, kColourSimulated, 2.5f);
  };
  struct History {
    const char* id;
    const char* y_label;
    Adder add;
  };
  const History plots[kNumHistoryPlots] = {{"history_psi", "heading psi [deg]", simple(Channel::kPsi, true)},
                                           {"history_r", "yaw rate r [deg/s]", simple(Channel::kR, true)},
                                           {"history_u", "surge u [m/s]", simple(Channel::kU, false)},
                                           {"history_v", "sway v [m/s]", simple(Channel::kV, false)},
                                           {"history_rudder", "rudder angle [deg]", rudder},
                                           {"history_drift", "drift angle beta [deg]", drift}};
  const ImVec2 avail = ImGui::GetContentRegionAvail();
  const ImVec2 spacing = ImGui::GetStyle().ItemSpacing;
  const ImVec2 size(std::floor((avail.x - spacing.x) / 2.0f), std::floor((avail.y - 2.0f * spacing.y) / 3.0f));
  for (int k = 0; k < kNumHistoryPlots; ++k) {
    if (k % 2 == 1) ImGui::SameLine();
    PlotOptions options;
    options.zoom_x_only = true;
    options.x_label = "t [s]";
    options.y_label = plots[k].y_label;
    options.record = s->record_plots ? &s->plots : nullptr;
    PlotView* view = &ui.history_views[static_cast<std::size_t>(k)];
    PlotCanvas plot(plots[k].id, options, view);
    plots[k].add(&plot, true);
    if (plot.Begin(size)) {
      plots[k].add(&plot, false);
      plot.End();
    }
    if (plot.interacted()) {
      // One time axis for all: pan and zoom move every plot.
      for (PlotView& other : ui.history_views) {
        other.auto_x = view->auto_x;
        other.x_min = view->x_min;
        other.x_max = view->x_max;
      }
    }
  }
}

}  // namespace shipfit::gui
