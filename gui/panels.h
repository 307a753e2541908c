// The panels of the shipfit-gui window, drawn with Dear ImGui from a Session each frame:
//
//   +-----------+------------------------------------------------------------------------+
//   | sidebar   | [Trajectory] [Histories] [Characteristics] [Coefficients] [Sensitivity] |
//   | database  | [Fit]                                                                   |
//   | model     |                                                                         |
//   | manoeuvre |   the selected tab                                                      |
//   | trial     |                                                                         |
//   | run       |                                                                         |
//   | messages  |                                                                         |
//   +-----------+------------------------------------------------------------------------+
//
// Widgets only read the session and call its methods (AppState, Session); they hold no state of
// their own beyond ImGui's. DrawFrame() draws one whole frame between ImGui::NewFrame() and
// ImGui::Render().
#ifndef SHIPFIT_GUI_PANELS_H_
#define SHIPFIT_GUI_PANELS_H_

#include <optional>
#include <string>
#include <vector>

#include <imgui.h>

#include "session.h"

namespace shipfit::gui {

void DrawFrame(Session* session);

void DrawSidebar(Session* session);
void DrawTrajectoryTab(Session* session);
void DrawHistoriesTab(Session* session);
void DrawCharacteristicsTab(Session* session);
void DrawCoefficientsTab(Session* session);
void DrawSensitivityTab(Session* session);
void DrawFitTab(Session* session);

// ---- shared by the panels ---------------------------------------------------------------------

// One track on a trajectory plot.
struct TrackSeries {
  std::string name;
  const Trajectory* run = nullptr;
  ImU32 colour = kColourSimulated;
  float thickness = 3.0f;
  float dash = 0.0f;
  bool outlines = false;  // ship outlines to scale every UiState::outline_interval_s
  bool marks = false;     // 90 and 180 deg heading-change marks
};

// A north-up track plot (x = east y0, y = north x0, equal axes) of `series`; `length` and `beam`
// [m] size the outlines. The plot is recorded as `id` in scenario mode.
void DrawTrack(const char* id, Session* session, PlotView* view, ImVec2 size, const std::vector<TrackSeries>& series,
               double length, double beam);

// A characteristics row: "advance_m" -> label "advance", unit "m".
struct MetricRow {
  std::string key;     // the metric table's name (lists: key_1, key_2, ...)
  std::string label;
  std::string unit;
  std::optional<double> value;  // nullopt: not reached (null)
};
// Every metric of the characteristics' metric table (Metrics()), in its order.
std::vector<MetricRow> MetricRows(const ManoeuvreCharacteristics& characteristics);
// The IMO criteria table of one or two characteristics; compact: without the margin column, for
// narrow panels.
void DrawImoTable(const char* id, const ManoeuvreCharacteristics& simulated, const ManoeuvreCharacteristics* measured,
                  bool compact = false);
// A value as the tables show it: lengths, times and angles to 0.1, dimensionless to 3 digits.
std::string FormatMetric(double value, const std::string& unit);
// Time of the first heading change of `degrees` from the first sample, linearly interpolated.
std::optional<double> HeadingChangeTime(const Trajectory& run, double degrees);
// The extra column `name` (e.g. "delta_c_deg"), or null.
const std::vector<double>* ExtraColumn(const Trajectory& run, const std::string& name);
// Values in degrees of an SI angle channel.
std::vector<double> Degrees(const std::vector<double>& radians);

void HelpMarker(const char* text);
ImVec4 ProvenanceColour(Provenance provenance);

}  // namespace shipfit::gui

#endif  // SHIPFIT_GUI_PANELS_H_
