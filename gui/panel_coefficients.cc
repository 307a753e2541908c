// The Coefficients tab: every coefficient of the selected set with its provenance and standard
// error, a typed value and a slider around the file value, revert, the free set of a fit; and a
// live track beside it, re-simulated on every change.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>

#include <imgui.h>
#include <imgui_stdlib.h>

#include "panels.h"

namespace shipfit::gui {

namespace {

constexpr float kMiniTrackWidth = 300.0f;
// Slider span of a coefficient that is zero in the file (prime units), at a 50 % range.
constexpr double kZeroCoefficientSliderSpan = 1e-4;

bool Matches(const std::string& name, const std::string& filter) {
  if (filter.empty()) return true;
  std::string a = name, b = filter;
  for (char& c : a) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  for (char& c : b) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return a.find(b) != std::string::npos;
}

std::string TermDescription(const Coefficient& c) {
  static const char* const kEquation[] = {"X'", "Y'", "N'"};
  std::string text = kEquation[static_cast<int>(c.term.equation)];
  if (c.term.IsAcceleration()) return text + " acceleration derivative";
  if (c.term.Degree() == 0) return text + " constant term";
  text += " term";
  const char* letters[] = {"u'", "v'", "r'", "delta"};
  const int powers[] = {c.term.pu, c.term.pv, c.term.pr, c.term.pd};
  for (int k = 0; k < 4; ++k) {
    if (powers[k] == 0) continue;
    text += std::string(" ") + letters[k];
    if (powers[k] > 1) text += "^" + std::to_string(powers[k]);
  }
  return text;
}

void DrawTable(Session* s) {
  AppState& state = s->state;
  UiState& ui = s->ui;
  const CoefficientSet* set = state.set();
  if (set == nullptr) {
    ImGui::TextDisabled("Open a database and pick a set.");
    return;
  }
  const Model* model = state.model();
  ImGui::SetNextItemWidth(140);
  ImGui::InputTextWithHint("##filter", "filter names", &ui.coefficient_filter);
  ImGui::SameLine();
  float range = static_cast<float>(ui.slider_range_percent);
  ImGui::SetNextItemWidth(120);
  if (ImGui::SliderFloat("slider +-", &range, 5.0f, 100.0f, "%.0f %%")) ui.slider_range_percent = range;
  ImGui::SameLine();
  const int edits = static_cast<int>(state.EditedNames().size());
  ImGui::BeginDisabled(edits == 0);
  if (ImGui::Button("Revert set")) {
    for (const std::string& name : state.EditedNames()) state.RevertCoefficient(name);
  }
  ImGui::EndDisabled();
  ImGui::SameLine();
  ImGui::BeginDisabled(state.NumEdits() == 0);
  if (ImGui::Button("Save")) state.Save(ui.save_path);
  ImGui::EndDisabled();
  ImGui::SameLine();
  ImGui::TextDisabled("%s: %zu coefficients, %d edited", set->name.c_str(), set->coefficients.size(), edits);

  const ImGuiTableFlags flags = ImGuiTableFlags_Borders | ImGuiTableFlags_RowBg | ImGuiTableFlags_ScrollY |
                                ImGuiTableFlags_SizingFixedFit | ImGuiTableFlags_Resizable;
  if (!ImGui::BeginTable("coefficients", 8, flags, ImVec2(0, 0))) return;
  ImGui::TableSetupScrollFreeze(0, 1);
  ImGui::TableSetupColumn("fit", ImGuiTableColumnFlags_WidthFixed, 20.0f);
  ImGui::TableSetupColumn("name", ImGuiTableColumnFlags_WidthFixed, 48.0f);
  ImGui::TableSetupColumn("value", ImGuiTableColumnFlags_WidthFixed, 86.0f);
  ImGui::TableSetupColumn("change from file", ImGuiTableColumnFlags_WidthStretch);
  ImGui::TableSetupColumn("file value", ImGuiTableColumnFlags_WidthFixed, 70.0f);
  ImGui::TableSetupColumn("std error", ImGuiTableColumnFlags_WidthFixed, 62.0f);
  ImGui::TableSetupColumn("provenance", ImGuiTableColumnFlags_WidthFixed, 70.0f);
  ImGui::TableSetupColumn("", ImGuiTableColumnFlags_WidthFixed, 18.0f);
  ImGui::TableHeadersRow();
  for (const Coefficient& c : set->coefficients) {
    if (!Matches(c.name, ui.coefficient_filter)) continue;
    const Coefficient* ref = state.ReferenceCoefficient(c.name);
    const bool edited = state.IsEdited(c.name);
    const bool in_model = model == nullptr || model->IndexOf(c.name) >= 0;
    ImGui::PushID(c.name.c_str());
    ImGui::TableNextRow();
    ImGui::BeginDisabled(!in_model);
    // Free in a fit.
    ImGui::TableSetColumnIndex(0);
    bool free = s->fit_setup.free.count(c.name) > 0;
    if (ImGui::Checkbox("##free", &free)) {
      if (free) s->fit_setup.free.insert(c.name);
      else s->fit_setup.free.erase(c.name);
    }
    // Name with the term and source as a tooltip.
    ImGui::TableSetColumnIndex(1);
    if (edited) ImGui::TextColored(ImVec4(1.0f, 0.85f, 0.3f, 1.0f), "%s*", c.name.c_str());
    else ImGui::TextUnformatted(c.name.c_str());
    if (ImGui::IsItemHovered()) {
      ImGui::BeginTooltip();
      ImGui::Text("%s: %s", c.name.c_str(), TermDescription(c).c_str());
      if (!in_model) ImGui::TextDisabled("not in the linear equations");
      ImGui::PushTextWrapPos(ImGui::GetFontSize() * 30.0f);
      if (!c.source.empty()) ImGui::Text("source: %s", c.source.c_str());
      if (!c.date.empty()) ImGui::Text("date: %s", c.date.c_str());
      if (ref != nullptr && ref->line > 0) ImGui::TextDisabled("%s:%d", state.database().path.c_str(), ref->line);
      ImGui::PopTextWrapPos();
      ImGui::EndTooltip();
    }
    // Typed value (applied on Enter).
    ImGui::TableSetColumnIndex(2);
    double value = c.value();
    ImGui::SetNextItemWidth(-1);
    if (ImGui::InputDouble("##value", &value, 0.0, 0.0, "%.6g",
                           ImGuiInputTextFlags_EnterReturnsTrue | ImGuiInputTextFlags_CharsScientific |
                               ImGuiInputTextFlags_AutoSelectAll)) {
      state.SetCoefficient(c.name, value);
    }
    // Slider around the file value.
    ImGui::TableSetColumnIndex(3);
    ImGui::SetNextItemWidth(-1);
    const double file_value = ref != nullptr ? ref->value() : c.value();
    if (file_value != 0.0) {
      float percent = static_cast<float>((c.value() / file_value - 1.0) * 100.0);
      const float r = static_cast<float>(ui.slider_range_percent);
      if (ImGui::SliderFloat("##slider", &percent, -r, r, "%+.1f %%")) {
        state.SetCoefficient(c.name, file_value * (1.0 + static_cast<double>(percent) / 100.0));
      }
    } else {
      const double span = kZeroCoefficientSliderSpan * ui.slider_range_percent / 50.0;
      const double lo = -span, hi = span;
      double v = c.value();
      if (ImGui::SliderScalar("##slider", ImGuiDataType_Double, &v, &lo, &hi, "%.2e")) state.SetCoefficient(c.name, v);
    }
    ImGui::TableSetColumnIndex(4);
    ImGui::TextUnformatted(ref != nullptr ? ref->quantity.text.c_str() : "(new)");
    ImGui::TableSetColumnIndex(5);
    if (c.std_error) ImGui::TextUnformatted(c.std_error->text.c_str());
    else ImGui::TextDisabled("-");
    ImGui::TableSetColumnIndex(6);
    ImGui::TextColored(ProvenanceColour(c.provenance), "%s", EnumToString(kProvenanceTable, c.provenance).c_str());
    ImGui::EndDisabled();
    ImGui::TableSetColumnIndex(7);
    ImGui::BeginDisabled(!edited);
    if (ImGui::SmallButton("x")) state.RevertCoefficient(c.name);
    if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled)) ImGui::SetTooltip("revert %s to the file value", c.name.c_str());
    ImGui::EndDisabled();
    ImGui::PopID();
  }
  ImGui::EndTable();
}

}  // namespace

void DrawCoefficientsTab(Session* s) {
  const ImVec2 avail = ImGui::GetContentRegionAvail();
  ImGui::BeginChild("coefficient_table", ImVec2(avail.x - kMiniTrackWidth - ImGui::GetStyle().ItemSpacing.x, 0));
  DrawTable(s);
  ImGui::EndChild();
  ImGui::SameLine();
  ImGui::BeginChild("coefficient_track", ImVec2(0, 0), false, ImGuiWindowFlags_NoScrollbar);
  const SimulationRun& run = s->state.Current();
  if (!run.valid) {
    ImGui::PushTextWrapPos(0.0f);
    ImGui::TextColored(ImGui::ColorConvertU32ToFloat4(kColourFail), "No run: %s", run.error.c_str());
    ImGui::PopTextWrapPos();
  } else {
    ImGui::Text("%s  (%.2f ms)", run.spec.text.c_str(), run.seconds * 1e3);
    std::vector<TrackSeries> series;
    if (const TrialOverlay* t = s->state.trial()) {
      series.push_back({"measured", &t->data, kColourMeasured, 1.5f, 0.0f, false, false});
    }
    series.push_back({"simulated " + run.spec.text, &run.trajectory, kColourSimulated, 2.5f, 0.0f, false, true});
    const float height = std::min(ImGui::GetContentRegionAvail().y * 0.62f, kMiniTrackWidth + 40.0f);
    DrawTrack("coefficients_track", s, &s->ui.mini_view, ImVec2(0, height), series, run.length, run.beam);
    if (!run.characteristics.empty()) {
      for (const MetricRow& row : MetricRows(run.characteristics)) {
        if (!IsCharacteristicMetric(row.key) || !row.value) continue;
        if (row.key != "advance_m" && row.key != "tactical_diameter_m" && row.key != "transfer_m" &&
            row.key != "t90_s" && row.key.rfind("overshoots_deg", 0) != 0 && row.key != "residual_yaw_rate_degps" &&
            row.key != "steady_turning_diameter_m") {
          continue;
        }
        ImGui::Text("%-26s %s", row.label.c_str(), FormatMetric(*row.value, row.unit).c_str());
      }
      DrawImoTable("imo_mini", run.characteristics, nullptr, /*compact=*/true);
    } else if (!run.characteristics_error.empty()) {
      ImGui::TextWrapped("%s", run.characteristics_error.c_str());
    }
  }
  ImGui::EndChild();
}

}  // namespace shipfit::gui
