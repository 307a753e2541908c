// The Characteristics tab (simulated against measured, IMO criteria, the library's report) and the
// Sensitivity tab (ranked elasticities as a tornado chart).
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "panels.h"

namespace shipfit::gui {

namespace {

void ValueCell(const std::optional<double>& value, const std::string& unit) {
  if (value) ImGui::Text("%.4g %s", *value, unit.c_str());
  else ImGui::TextDisabled("not reached");
}

std::optional<double> Lookup(const std::vector<MetricRow>& rows, const std::string& key) {
  for (const MetricRow& r : rows) {
    if (r.key == key) return r.value;
  }
  return std::nullopt;
}

// Horizontal bars of signed elasticities, the largest at the top.
void DrawTornado(const ElasticityResult& result, int metric, int top, ImVec2 size) {
  const std::vector<int> order = result.Ranked(metric);
  const int rows = std::min(static_cast<int>(order.size()), top);
  ImDrawList* draw = ImGui::GetWindowDrawList();
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  ImGui::Dummy(size);
  if (rows == 0) return;
  const float name_w = 70.0f, value_w = 70.0f, axis_h = 34.0f;
  const float row_h = std::min(26.0f, (size.y - axis_h) / static_cast<float>(rows));
  const float x0 = origin.x + name_w + value_w, x1 = origin.x + size.x - value_w;
  const float zero = 0.5f * (x0 + x1);
  double largest = 0.0;
  for (int k = 0; k < rows; ++k) {
    largest = std::max(largest, std::abs(*result.elasticity[static_cast<std::size_t>(order[static_cast<std::size_t>(k)])]
                                                             [static_cast<std::size_t>(metric)]));
  }
  if (!(largest > 0.0)) largest = 1.0;
  const double step = PlotCanvas::NiceStep(2.0 * largest, std::max(2.0, (x1 - x0) / 70.0));
  largest = std::ceil(largest / step) * step;
  const double scale = 0.5 * (x1 - x0) / largest;
  const float bottom = origin.y + row_h * static_cast<float>(rows);
  draw->AddRectFilled(ImVec2(x0, origin.y), ImVec2(x1, bottom), IM_COL32(18, 20, 26, 255));
  for (double v = -largest; v <= largest + 1e-12; v += step) {
    const float px = zero + static_cast<float>(v * scale);
    draw->AddLine(ImVec2(px, origin.y), ImVec2(px, bottom), IM_COL32(255, 255, 255, std::abs(v) < 1e-12 ? 110 : 28));
    char label[32];
    std::snprintf(label, sizeof(label), "%g", std::abs(v) < step * 1e-9 ? 0.0 : v);
    const float tw = ImGui::CalcTextSize(label).x;
    draw->AddText(ImVec2(px - 0.5f * tw, bottom + 3.0f), IM_COL32(200, 200, 200, 255), label);
  }
  const char* axis = "elasticity (% change of the characteristic per %)";
  const float aw = ImGui::CalcTextSize(axis).x;
  draw->AddText(ImVec2(zero - 0.5f * aw, bottom + 4.0f + ImGui::GetTextLineHeight()), IM_COL32(200, 200, 200, 255),
                axis);
  for (int k = 0; k < rows; ++k) {
    const int i = order[static_cast<std::size_t>(k)];
    const double e = *result.elasticity[static_cast<std::size_t>(i)][static_cast<std::size_t>(metric)];
    const float y = origin.y + row_h * static_cast<float>(k);
    const float px = zero + static_cast<float>(e * scale);
    const ImU32 colour = e >= 0 ? kColourSimulated : kColourMeasured;
    draw->AddRectFilled(ImVec2(std::min(zero, px), y + 3.0f), ImVec2(std::max(zero, px), y + row_h - 3.0f), colour);
    const std::string& name = result.coefficients[static_cast<std::size_t>(i)];
    const float text_y = y + 0.5f * (row_h - ImGui::GetTextLineHeight());
    const float nw = ImGui::CalcTextSize(name.c_str()).x;
    draw->AddText(ImVec2(origin.x + name_w - nw, text_y), IM_COL32(230, 230, 230, 255), name.c_str());
    char label[32];
    std::snprintf(label, sizeof(label), "%+.3f", e);
    const float lw = ImGui::CalcTextSize(label).x;
    const float lx = e >= 0 ? std::max(px, zero) + 4.0f : std::min(px, zero) - lw - 4.0f;
    draw->AddText(ImVec2(lx, text_y), IM_COL32(230, 230, 230, 255), label);
  }
}

}  // namespace

void DrawCharacteristicsTab(Session* s) {
  AppState& state = s->state;
  const SimulationRun& run = state.Current();
  if (!run.valid) {
    ImGui::TextColored(ImGui::ColorConvertU32ToFloat4(kColourFail), "No run: %s", run.error.c_str());
    return;
  }
  ImGui::Text("%s", run.spec.Describe().c_str());
  if (const Model* model = state.model()) ImGui::TextDisabled("%s", model->description().c_str());
  ImGui::TextDisabled("%s, %ld steps (%ld rejected), %zu samples, %.2f ms; %s",
                      EnumToString(kIntegratorTypeTable, state.settings().integrator.type).c_str(),
                      run.status.statistics.steps, run.status.statistics.rejected, run.trajectory.size(),
                      run.seconds * 1e3,
                      run.status.reason == SimulationStatus::kManoeuvreComplete ? "manoeuvre complete" : "end time");
  if (run.characteristics.empty()) {
    ImGui::TextColored(ImGui::ColorConvertU32ToFloat4(kColourFail), "No characteristics: %s",
                       run.characteristics_error.c_str());
    return;
  }
  const TrialOverlay* trial = state.trial();
  const bool with_trial = trial != nullptr && !trial->characteristics.empty();
  const std::vector<MetricRow> rows = MetricRows(run.characteristics);
  const std::vector<MetricRow> measured = with_trial ? MetricRows(trial->characteristics) : std::vector<MetricRow>();
  const ImVec2 avail = ImGui::GetContentRegionAvail();
  ImGui::BeginChild("characteristics_left", ImVec2(avail.x * 0.55f, 0));
  const int columns = with_trial ? 4 : 3;
  if (ImGui::BeginTable("characteristics", columns,
                        ImGuiTableFlags_Borders | ImGuiTableFlags_RowBg | ImGuiTableFlags_ScrollY |
                            ImGuiTableFlags_SizingStretchProp)) {
    ImGui::TableSetupScrollFreeze(0, 1);
    ImGui::TableSetupColumn("quantity", ImGuiTableColumnFlags_WidthStretch, 1.5f);
    ImGui::TableSetupColumn("simulated", ImGuiTableColumnFlags_WidthStretch, 1.0f);
    if (with_trial) ImGui::TableSetupColumn("measured", ImGuiTableColumnFlags_WidthStretch, 1.0f);
    ImGui::TableSetupColumn("key", ImGuiTableColumnFlags_WidthStretch, 1.4f);
    ImGui::TableHeadersRow();
    for (const MetricRow& row : rows) {
      const bool behaviour = IsCharacteristicMetric(row.key);
      ImGui::TableNextRow();
      ImGui::TableSetColumnIndex(0);
      if (behaviour) ImGui::TextUnformatted(row.label.c_str());
      else ImGui::TextDisabled("%s", row.label.c_str());
      ImGui::TableSetColumnIndex(1);
      ValueCell(row.value, row.unit);
      int column = 2;
      if (with_trial) {
        ImGui::TableSetColumnIndex(column++);
        ValueCell(Lookup(measured, row.key), row.unit);
      }
      ImGui::TableSetColumnIndex(column);
      ImGui::TextDisabled("%s", row.key.c_str());
    }
    ImGui::EndTable();
  }
  ImGui::EndChild();
  ImGui::SameLine();
  ImGui::BeginChild("characteristics_right", ImVec2(0, 0), false, ImGuiWindowFlags_HorizontalScrollbar);
  ImGui::TextUnformatted("IMO MSC.137(76) criteria");
  if (with_trial) ImGui::TextDisabled("measured: %s (%s)", trial->path.c_str(), trial->manoeuvre.c_str());
  DrawImoTable("imo_full", run.characteristics, with_trial ? &trial->characteristics : nullptr);
  if (trial != nullptr && !with_trial) {
    ImGui::TextDisabled("measured: %s", trial->characteristics_error.c_str());
  }
  const std::vector<std::string>& notes = run.characteristics.notes();
  if (!notes.empty()) {
    ImGui::Spacing();
    ImGui::TextUnformatted("Notes");
    for (const std::string& note : notes) ImGui::BulletText("%s", note.c_str());
  }
  ImGui::Spacing();
  if (ImGui::CollapsingHeader("Report (as `shipfit simulate` prints it)", ImGuiTreeNodeFlags_DefaultOpen)) {
    ImGui::TextUnformatted(run.characteristics_text.c_str());
  }
  ImGui::EndChild();
}

void DrawSensitivityTab(Session* s) {
  AppState& state = s->state;
  UiState& ui = s->ui;
  s->RequestElasticities();
  const ElasticityResult result = s->elasticity.Latest();
  const bool current = s->ElasticitiesCurrent();
  ImGui::TextWrapped("Elasticities of the %s (ComputeSensitivity: central differences, coefficient x (1 +- 1e-3), "
                     "Dormand-Prince at tolerance 1e-9), one coefficient at a time at the working values.",
                     state.spec().Describe().c_str());
  if (s->elasticity.busy()) {
    static const char kSpinner[] = "|/-\\";
    ImGui::TextColored(ImVec4(1.0f, 0.8f, 0.3f, 1.0f), "%c computing%s",
                       kSpinner[static_cast<int>(ImGui::GetTime() * 8.0) % 4],
                       result.generation != 0 ? " (showing an earlier state)" : "");
  } else if (result.generation != 0) {
    ImGui::TextDisabled("%d runs (%d failed) in %.2f s%s", result.simulations, result.failed, result.seconds,
                        current ? "" : " - for an earlier state");
  }
  if (result.generation == 0) return;
  if (!result.ok) {
    ImGui::TextColored(ImGui::ColorConvertU32ToFloat4(kColourFail), "%s", result.error.c_str());
    return;
  }
  int metric = 0;
  for (std::size_t k = 0; k < result.metrics.size(); ++k) {
    if (result.metrics[k] == ui.sensitivity_metric) metric = static_cast<int>(k);
  }
  ImGui::SetNextItemWidth(240);
  if (ImGui::BeginCombo("characteristic", result.metrics[static_cast<std::size_t>(metric)].c_str())) {
    for (std::size_t k = 0; k < result.metrics.size(); ++k) {
      char label[96];
      std::snprintf(label, sizeof(label), "%s  (%.4g)", result.metrics[k].c_str(), result.base[k]);
      if (ImGui::Selectable(label, static_cast<int>(k) == metric)) {
        ui.sensitivity_metric = result.metrics[k];
        metric = static_cast<int>(k);
      }
    }
    ImGui::EndCombo();
  }
  ImGui::SameLine();
  ImGui::SetNextItemWidth(140);
  ImGui::SliderInt("shown", &ui.tornado_top, 3, 45);
  ImGui::SameLine();
  ImGui::TextDisabled("base value %.4g", result.base[static_cast<std::size_t>(metric)]);
  const ImVec2 avail = ImGui::GetContentRegionAvail();
  const float table_w = 400.0f;
  ImGui::BeginChild("tornado", ImVec2(avail.x - table_w - ImGui::GetStyle().ItemSpacing.x, 0), false,
                    ImGuiWindowFlags_NoScrollbar);
  DrawTornado(result, metric, ui.tornado_top, ImGui::GetContentRegionAvail());
  ImGui::EndChild();
  ImGui::SameLine();
  ImGui::BeginChild("ranking", ImVec2(0, 0));
  const std::size_t mk = static_cast<std::size_t>(metric);
  const std::string minus_label = "at -" + FormatValue(100.0 * result.tornado_fraction) + " %";
  const std::string plus_label = "at +" + FormatValue(100.0 * result.tornado_fraction) + " %";
  if (ImGui::BeginTable("ranked", 5, ImGuiTableFlags_Borders | ImGuiTableFlags_RowBg | ImGuiTableFlags_ScrollY)) {
    ImGui::TableSetupScrollFreeze(0, 1);
    ImGui::TableSetupColumn("rank");
    ImGui::TableSetupColumn("coefficient");
    ImGui::TableSetupColumn("elasticity");
    ImGui::TableSetupColumn(minus_label.c_str());
    ImGui::TableSetupColumn(plus_label.c_str());
    ImGui::TableHeadersRow();
    const std::vector<int> order = result.Ranked(metric);
    for (std::size_t k = 0; k < order.size(); ++k) {
      const std::size_t i = static_cast<std::size_t>(order[k]);
      ImGui::TableNextRow();
      ImGui::TableSetColumnIndex(0);
      ImGui::Text("%zu", k + 1);
      ImGui::TableSetColumnIndex(1);
      ImGui::TextUnformatted(result.coefficients[i].c_str());
      ImGui::TableSetColumnIndex(2);
      ImGui::Text("%+.4f", *result.elasticity[i][mk]);
      ImGui::TableSetColumnIndex(3);
      if (result.minus[i][mk]) ImGui::Text("%.4g", *result.minus[i][mk]);
      ImGui::TableSetColumnIndex(4);
      if (result.plus[i][mk]) ImGui::Text("%.4g", *result.plus[i][mk]);
    }
    for (std::size_t i = 0; i < result.coefficients.size(); ++i) {
      if (result.elasticity[i][static_cast<std::size_t>(metric)]) continue;
      ImGui::TableNextRow();
      ImGui::TableSetColumnIndex(1);
      ImGui::TextDisabled("%s", result.coefficients[i].c_str());
      ImGui::TableSetColumnIndex(2);
      ImGui::TextDisabled(result.values[i] == 0.0 ? "zero coefficient" : "n/a");
    }
    ImGui::EndTable();
  }
  ImGui::EndChild();
}

}  // namespace shipfit::gui
