#include "panels.h"

#include <cmath>
#include <cstdio>

#include "shipfit/core/angles.h"

namespace shipfit::gui {

namespace {

constexpr float kSidebarWidth = 330.0f;

struct UnitSuffix {
  const char* suffix;
  const char* unit;
};
// Longest first: "_degps" before "_deg", "_mps" before "_m"...
constexpr UnitSuffix kUnitSuffixes[] = {{"_degps", "deg/s"}, {"_percent", "%"}, {"_mps", "m/s"}, {"_deg", "deg"},
                                        {"_m", "m"},         {"_s", "s"},       {"_L", "L"}};

void SplitKey(const std::string& key, std::string* label, std::string* unit) {
  *label = key;
  unit->clear();
  for (const UnitSuffix& u : kUnitSuffixes) {
    const std::string suffix = u.suffix;
    if (key.size() > suffix.size() && key.compare(key.size() - suffix.size(), suffix.size(), suffix) == 0) {
      *label = key.substr(0, key.size() - suffix.size());
      *unit = u.unit;
      break;
    }
  }
  for (char& c : *label) {
    if (c == '_') c = ' ';
  }
}

void DrawConfirmations(Session* s) {
  AppState& state = s->state;
  UiState& ui = s->ui;
  if (ui.confirm_open) {
    ImGui::OpenPopup("Unsaved edits##open");
    ui.confirm_open = false;
  }
  if (ImGui::BeginPopupModal("Unsaved edits##open", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::Text("%d unsaved edit(s) in %s would be lost.", state.NumEdits(), state.database().path.c_str());
    if (ImGui::Button("Save, then open")) {
      if (state.Save(ui.save_path)) state.OpenDatabase(ui.database_path, false);
      ImGui::CloseCurrentPopup();
    }
    ImGui::SameLine();
    if (ImGui::Button("Discard edits and open")) {
      state.OpenDatabase(ui.database_path, true);
      ImGui::CloseCurrentPopup();
    }
    ImGui::SameLine();
    if (ImGui::Button("Cancel")) ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
  }
  if (ui.confirm_quit) {
    ImGui::OpenPopup("Unsaved edits##quit");
    ui.confirm_quit = false;
  }
  if (ImGui::BeginPopupModal("Unsaved edits##quit", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::Text("%d unsaved edit(s) in %s.", state.NumEdits(), state.database().path.c_str());
    if (ImGui::Button("Save and quit")) {
      if (state.Save(ui.save_path)) ui.quit = true;
      ImGui::CloseCurrentPopup();
    }
    ImGui::SameLine();
    if (ImGui::Button("Quit without saving")) {
      ui.quit = true;
      ImGui::CloseCurrentPopup();
    }
    ImGui::SameLine();
    if (ImGui::Button("Cancel")) ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
  }
}

void DrawTabs(Session* s) {
  UiState& ui = s->ui;
  if (!ImGui::BeginTabBar("tabs")) return;
  struct TabEntry {
    Tab tab;
    const char* label;
    void (*draw)(Session*);
  };
  static const TabEntry kTabs[] = {{Tab::kTrajectory, "Trajectory", DrawTrajectoryTab},
                                   {Tab::kHistories, "Time histories", DrawHistoriesTab},
                                   {Tab::kCharacteristics, "Characteristics", DrawCharacteristicsTab},
                                   {Tab::kCoefficients, "Coefficients", DrawCoefficientsTab},
                                   {Tab::kSensitivity, "Sensitivity", DrawSensitivityTab},
                                   {Tab::kFit, "Fit", DrawFitTab}};
  const bool select = ui.select_tab;
  ui.select_tab = false;
  for (const TabEntry& t : kTabs) {
    const ImGuiTabItemFlags flags = select && ui.tab == t.tab ? ImGuiTabItemFlags_SetSelected : 0;
    if (ImGui::BeginTabItem(t.label, nullptr, flags)) {
      if (!select) ui.tab = t.tab;
      t.draw(s);
      ImGui::EndTabItem();
    }
  }
  ImGui::EndTabBar();
}

}  // namespace

void DrawFrame(Session* s) {
  const ImGuiViewport* viewport = ImGui::GetMainViewport();
  ImGui::SetNextWindowPos(viewport->Pos);
  ImGui::SetNextWindowSize(viewport->Size);
  // No background: the window covers the framebuffer, which glClear paints in the same colour.
  // With software OpenGL a full-window blended quad is the most expensive thing in a frame.
  const ImGuiWindowFlags flags = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove |
                                 ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoBringToFrontOnFocus |
                                 ImGuiWindowFlags_NoBackground;
  ImGui::PushStyleVar(ImGuiStyleVar_WindowRounding, 0.0f);
  ImGui::Begin("shipfit-gui", nullptr, flags);
  ImGui::PopStyleVar();
  ImGui::BeginChild("sidebar", ImVec2(kSidebarWidth, 0), true);
  DrawSidebar(s);
  ImGui::EndChild();
  ImGui::SameLine();
  ImGui::BeginChild("main", ImVec2(0, 0), false);
  DrawTabs(s);
  ImGui::EndChild();
  DrawConfirmations(s);
  ImGui::End();
}

// ---- shared helpers -----------------------------------------------------------------------------

std::vector<MetricRow> MetricRows(const ManoeuvreCharacteristics& characteristics) {
  std::vector<MetricRow> rows;
  if (characteristics.empty()) return rows;
  for (const MetricDefinition& metric : MetricTable(characteristics.kind())) {
    MetricRow row;
    row.key = metric.name;
    SplitKey(row.key, &row.label, &row.unit);
    const std::optional<std::vector<double>> values =
        metric.values != nullptr ? metric.values(characteristics) : std::nullopt;
    if (metric.value != nullptr || !values) {  // a scalar, or a list not reached at all
      if (metric.value != nullptr) row.value = metric.value(characteristics);
      rows.push_back(row);
      continue;
    }
    for (std::size_t i = 0; i < values->size(); ++i) {
      MetricRow entry = row;
      entry.key = row.key + "_" + std::to_string(i + 1);
      entry.label += " " + std::to_string(i + 1);
      entry.value = (*values)[i];
      rows.push_back(entry);
    }
  }
  return rows;
}

std::string FormatMetric(double value, const std::string& unit) {
  char buf[64];
  if (unit.empty() || unit == "L") std::snprintf(buf, sizeof(buf), "%.3f%s%s", value, unit.empty() ? "" : " ", unit.c_str());
  else std::snprintf(buf, sizeof(buf), "%.1f %s", value, unit.c_str());
  return buf;
}

void DrawImoTable(const char* id, const ManoeuvreCharacteristics& simulated, const ManoeuvreCharacteristics* measured,
                  bool compact) {
  const std::vector<CriterionCheck>& imo = simulated.imo();
  if (imo.empty()) {
    ImGui::TextDisabled("No IMO criterion applies to this manoeuvre.");
    return;
  }
  const bool two = measured != nullptr && measured->has_imo();
  const int columns = (two ? 6 : 5) - (compact ? 1 : 0);
  if (!ImGui::BeginTable(id, columns, ImGuiTableFlags_Borders | ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingFixedFit))
    return;
  ImGui::TableSetupColumn("IMO criterion");
  ImGui::TableSetupColumn("value");
  ImGui::TableSetupColumn("limit");
  if (!compact) ImGui::TableSetupColumn("margin");
  ImGui::TableSetupColumn("result");
  if (two) ImGui::TableSetupColumn("measured");
  ImGui::TableHeadersRow();
  auto result_cell = [](const CriterionCheck& c) {
    if (!c.evaluated) {
      ImGui::TextDisabled("not reached");
    } else if (c.pass) {
      ImGui::TextColored(ImGui::ColorConvertU32ToFloat4(kColourPass), "PASS");
    } else {
      ImGui::TextColored(ImGui::ColorConvertU32ToFloat4(kColourFail), "FAIL");
    }
  };
  for (const CriterionCheck& c : imo) {
    ImGui::TableNextRow();
    ImGui::TableSetColumnIndex(0);
    std::string label = c.key;
    for (char& ch : label) {
      if (ch == '_') ch = ' ';
    }
    ImGui::TextUnformatted(label.c_str());
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", c.rule.c_str());
    int column = 1;
    ImGui::TableSetColumnIndex(column++);
    if (c.evaluated) ImGui::TextUnformatted(FormatMetric(c.value, c.unit).c_str());
    else ImGui::TextDisabled("-");
    ImGui::TableSetColumnIndex(column++);
    ImGui::TextUnformatted(FormatMetric(c.limit, c.unit).c_str());
    if (!compact) {
      ImGui::TableSetColumnIndex(column++);
      if (c.evaluated) ImGui::Text("%+.1f", c.margin);
    }
    ImGui::TableSetColumnIndex(column++);
    result_cell(c);
    if (two) {
      ImGui::TableSetColumnIndex(column);
      const CriterionCheck* m = measured->FindCriterion(c.key);
      if (m == nullptr) {
        ImGui::TextDisabled("-");
      } else {
        if (m->evaluated) {
          ImGui::Text("%.1f", m->value);
          ImGui::SameLine();
        }
        result_cell(*m);
      }
    }
  }
  ImGui::EndTable();
}

std::optional<double> HeadingChangeTime(const Trajectory& run, double degrees) {
  if (!run.Has(Channel::kPsi) || run.size() < 2) return std::nullopt;
  const std::vector<double>& psi = run[Channel::kPsi];
  const double threshold = DegToRad(degrees);
  double previous = 0.0;
  for (std::size_t i = 1; i < psi.size(); ++i) {
    const double change = std::abs(psi[i] - psi[0]);
    if (change >= threshold) {
      const double f = change > previous ? (threshold - previous) / (change - previous) : 0.0;
      return run.t[i - 1] + f * (run.t[i] - run.t[i - 1]);
    }
    previous = change;
  }
  return std::nullopt;
}

const std::vector<double>* ExtraColumn(const Trajectory& run, const std::string& name) {
  for (const auto& column : run.extra) {
    if (column.name == name) return &column.values;
  }
  return nullptr;
}

std::vector<double> Degrees(const std::vector<double>& radians) {
  std::vector<double> out(radians.size());
  for (std::size_t i = 0; i < radians.size(); ++i) out[i] = RadToDeg(radians[i]);
  return out;
}

void HelpMarker(const char* text) {
  ImGui::SameLine();
  ImGui::TextDisabled("(?)");
  if (ImGui::IsItemHovered()) {
    ImGui::BeginTooltip();
    ImGui::PushTextWrapPos(ImGui::GetFontSize() * 32.0f);
    ImGui::TextUnformatted(text);
    ImGui::PopTextWrapPos();
    ImGui::EndTooltip();
  }
}

ImVec4 ProvenanceColour(Provenance provenance) {
  switch (provenance) {
    case Provenance::kPublished:
      return ImVec4(0.85f, 0.85f, 0.85f, 1.0f);
    case Provenance::kEstimated:
      return ImVec4(1.0f, 0.8f, 0.35f, 1.0f);
    case Provenance::kFitted:
      return ImVec4(0.5f, 0.9f, 0.45f, 1.0f);
  }
  return ImVec4(1, 1, 1, 1);
}

}  // namespace shipfit::gui
