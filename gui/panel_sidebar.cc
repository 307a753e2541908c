// The sidebar: database, model, manoeuvre, measured trial, run status and messages.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include <imgui.h>
#include <imgui_stdlib.h>

#include "panels.h"
#include "shipfit/version.h"

namespace shipfit::gui {

namespace {

constexpr double kKnot = 1852.0 / 3600.0;  // [m/s]

// A section title over a rule (ImGui 1.86 has no SeparatorText).
void SectionHeader(const char* title) {
  ImGui::Spacing();
  ImGui::TextColored(ImVec4(0.55f, 0.75f, 1.0f, 1.0f), "%s", title);
  ImGui::Separator();
}

void DrawDatabase(Session* s) {
  AppState& state = s->state;
  UiState& ui = s->ui;
  ImGui::SetNextItemWidth(-60);
  const bool enter = ImGui::InputText("##database", &ui.database_path, ImGuiInputTextFlags_EnterReturnsTrue);
  ImGui::SameLine();
  if (ImGui::Button("Open") || enter) {
    if (state.HasDatabase() && state.NumEdits() > 0) ui.confirm_open = true;
    else state.OpenDatabase(ui.database_path, false);
  }
  if (!state.HasDatabase()) {
    ImGui::TextDisabled("No database open.");
    return;
  }
  const Ship* ship = state.ship();
  if (ImGui::BeginCombo("ship", ship != nullptr ? ship->id.c_str() : "")) {
    for (const Ship& candidate : state.database().ships) {
      if (ImGui::Selectable(candidate.id.c_str(), ship != nullptr && candidate.id == ship->id)) {
        state.SelectShip(candidate.id);
      }
      if (ImGui::IsItemHovered() && !candidate.name.empty()) ImGui::SetTooltip("%s", candidate.name.c_str());
    }
    ImGui::EndCombo();
  }
  ship = state.ship();
  const CoefficientSet* set = state.set();
  if (ship != nullptr && ImGui::BeginCombo("set", set != nullptr ? set->name.c_str() : "")) {
    for (const CoefficientSet& candidate : ship->sets) {
      const std::string label = candidate.name + "  (" + candidate.model + ", " +
                                std::to_string(candidate.coefficients.size()) + ")";
      if (ImGui::Selectable(label.c_str(), set != nullptr && candidate.name == set->name)) {
        state.SelectSet(candidate.name);
      }
    }
    ImGui::EndCombo();
  }
  if (ship != nullptr && ImGui::TreeNode("Particulars")) {
    if (!ship->name.empty()) ImGui::TextWrapped("%s", ship->name.c_str());
    if (ImGui::BeginTable("particulars", 3, ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingFixedFit)) {
      for (const Particular& p : ship->particulars) {
        ImGui::TableNextRow();
        ImGui::TableSetColumnIndex(0);
        ImGui::TextUnformatted(p.name.c_str());
        ImGui::TableSetColumnIndex(1);
        ImGui::TextUnformatted(p.quantity.text.c_str());
        ImGui::TableSetColumnIndex(2);
        for (const ParticularInfo& info : Ship::KnownParticulars()) {
          if (p.name == info.name) {
            ImGui::TextDisabled("%s", info.unit);
            if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", info.meaning);
          }
        }
      }
      ImGui::EndTable();
    }
    if (!ship->source.empty()) {
      ImGui::TextDisabled("source");
      if (ImGui::IsItemHovered()) {
        ImGui::BeginTooltip();
        ImGui::PushTextWrapPos(ImGui::GetFontSize() * 30.0f);
        ImGui::TextUnformatted(ship->source.c_str());
        ImGui::PopTextWrapPos();
        ImGui::EndTooltip();
      }
    }
    ImGui::TreePop();
  }
  const int edits = state.NumEdits();
  if (edits > 0) {
    ImGui::TextColored(ImVec4(1.0f, 0.85f, 0.3f, 1.0f), "%d unsaved edit(s)", edits);
  } else {
    ImGui::TextDisabled("no unsaved edits");
  }
  ImGui::SameLine();
  ImGui::BeginDisabled(edits == 0);
  if (ImGui::SmallButton("Save")) state.Save(ui.save_path);
  ImGui::SameLine();
  if (ImGui::SmallButton("Revert all")) state.RevertAll();
  ImGui::EndDisabled();
  ImGui::SetNextItemWidth(-1);
  ImGui::InputTextWithHint("##saveas", ("save to: " + state.database().path).c_str(), &ui.save_path);
}

void DrawModel(Session* s) {
  AppState& state = s->state;
  const SimulationSettings& settings = state.settings();
  const CoefficientSet* set = state.set();
  const bool linear_set = set != nullptr && set->LinearTermsOnly();
  int equations = settings.equations == EquationSet::kSet ? 0 : 1;
  if (ImGui::RadioButton(linear_set ? "whole set (linear)" : "non-linear set", &equations, 0)) {
    state.SetEquations(EquationSet::kSet);
  }
  ImGui::SameLine();
  if (ImGui::RadioButton("linear terms only", &equations, 1)) state.SetEquations(EquationSet::kLinearTerms);
  HelpMarker("Non-linear: every coefficient of the set. Linear terms: only the acceleration derivatives and the "
             "degree-1 terms (Xu, Yv, Yr, Yd, Nv, Nr, Nd, ...), the linear Abkowitz model.");
  bool drift = settings.drift_correction;
  if (ImGui::Checkbox("drift-angle correction", &drift)) state.SetDriftCorrection(drift);
  HelpMarker("Evaluate the rudder terms at the effective angle delta - beta_R, beta_R the drift angle at the rudder "
             "(docs/simulation.md).");
  const char* names[] = {"RK4 (fixed step)", "Cash-Karp 4(5)", "Dormand-Prince 5(4)"};
  int type = static_cast<int>(settings.integrator.type);
  ImGui::SetNextItemWidth(170);
  if (ImGui::Combo("integrator", &type, names, 3)) state.SetIntegrator(static_cast<IntegratorType>(type));
  if (settings.integrator.type == IntegratorType::kRk4) {
    double step = settings.integrator.step;
    ImGui::SetNextItemWidth(120);
    if (ImGui::InputDouble("step [s]", &step, 0.0, 0.0, "%.4g", ImGuiInputTextFlags_EnterReturnsTrue)) {
      state.SetStep(step);
    }
  } else {
    double tolerance = settings.integrator.tolerance;
    ImGui::SetNextItemWidth(120);
    if (ImGui::InputDouble("tolerance", &tolerance, 0.0, 0.0, "%.1e", ImGuiInputTextFlags_EnterReturnsTrue)) {
      state.SetTolerance(tolerance);
    }
  }
}

// The controls of the manoeuvre type chosen, from its row (ManoeuvreTypes()): a slider per number of
// its spec, the side of its first order, its file; true when one changed.
bool DrawManoeuvreParameters(ManoeuvreInput* in) {
  bool changed = false;
  const ManoeuvreTraits& row = TraitsOf(in->type);
  for (const ManoeuvreParameter& p : row.parameters) {
    float value = static_cast<float>(in->*p.value);
    ImGui::SetNextItemWidth(170);
    if (ImGui::SliderFloat(p.label, &value, p.min, p.max, p.format)) {
      in->*p.value = std::round(value * p.per_unit) / static_cast<double>(p.per_unit);
      changed = true;
    }
  }
  if (row.sided) {
    int side = in->side;
    ImGui::RadioButton("starboard", &side, 1);
    ImGui::SameLine();
    ImGui::RadioButton("port", &side, -1);
    if (side != in->side) {
      in->side = side;
      changed = true;
    }
  }
  if (row.file_hint != nullptr) {
    ImGui::SetNextItemWidth(-1);
    std::string file = in->table_file;
    if (ImGui::InputTextWithHint("##table", row.file_hint, &file, ImGuiInputTextFlags_EnterReturnsTrue)) {
      in->table_file = file;
      changed = true;
    }
  }
  return changed;
}

void DrawManoeuvre(Session* s) {
  AppState& state = s->state;
  UiState& ui = s->ui;
  ManoeuvreInput in = state.manoeuvre();
  bool changed = false;
  ImGui::SetNextItemWidth(170);
  if (ImGui::BeginCombo("manoeuvre", TraitsOf(in.type).display_name)) {
    for (const ManoeuvreTraits& row : ManoeuvreTypes()) {
      if (ImGui::Selectable(row.display_name, row.type == in.type)) {
        in.Choose(row.type);
        changed = true;
      }
    }
    ImGui::EndCombo();
  }
  if (DrawManoeuvreParameters(&in)) changed = true;
  if (changed && state.SetManoeuvre(in)) ui.spec_text = state.spec().text;

  double speed = state.settings().approach_speed;
  const Model* model = state.model();
  const double u0 = model != nullptr ? model->design_speed() : 0.0;
  ImGui::SetNextItemWidth(110);
  if (ImGui::InputDouble("speed [m/s]", &speed, 0.0, 0.0, "%.4g", ImGuiInputTextFlags_EnterReturnsTrue)) {
    state.SetApproachSpeed(speed);
  }
  ImGui::SameLine();
  const double used = state.settings().approach_speed > 0 ? state.settings().approach_speed : u0;
  ImGui::TextDisabled("%.2f kn", used / kKnot);
  HelpMarker("Approach speed; 0 = the ship's U0.");
  // Propeller revolutions and wind (docs/environment.md).
  double rpm = state.settings().rpm;
  ImGui::SetNextItemWidth(110);
  if (ImGui::InputDouble("revolutions [rps]", &rpm, 0.0, 0.0, "%.4g", ImGuiInputTextFlags_EnterReturnsTrue)) {
    state.SetRevolutions(rpm);
  }
  if (model != nullptr && model->NeedsRevolutions() && state.settings().rpm == 0.0) {
    ImGui::SameLine();
    const auto n = model->SelfPropulsionRevolutions(used);
    if (n) ImGui::TextDisabled("self-propelled %.3f", *n);
  }
  HelpMarker("Propeller revolutions per second; 0 = self-propelled at the approach speed (MMG sets). "
             "An Abkowitz set uses them only with the particular n0 (U_ref = U0 n / n0).");
  double wind[2] = {state.settings().wind_speed, state.settings().wind_from_deg};
  ImGui::SetNextItemWidth(160);
  if (ImGui::InputScalarN("wind [m/s, from deg]", ImGuiDataType_Double, wind, 2, nullptr, nullptr, "%.3g",
                          ImGuiInputTextFlags_EnterReturnsTrue)) {
    state.SetWind(wind[0], wind[1]);
  }
  HelpMarker("True wind speed and the direction it comes from, clockwise from north; used by sets with "
             "wind coefficients (wind_cx, wind_cy, wind_cn).");
  double duration = state.settings().duration;
  ImGui::SetNextItemWidth(110);
  if (ImGui::InputDouble("duration [s]", &duration, 0.0, 0.0, "%.0f", ImGuiInputTextFlags_EnterReturnsTrue)) {
    state.SetDuration(duration);
  }
  HelpMarker("0 = until the manoeuvre is complete (540 deg for a turn, the 4th execute for a zigzag, ...).");
  ImGui::SetNextItemWidth(-60);
  const bool enter = ImGui::InputText("##spec", &ui.spec_text, ImGuiInputTextFlags_EnterReturnsTrue);
  ImGui::SameLine();
  if (ImGui::Button("Apply") || enter) state.SetManoeuvreSpec(ui.spec_text);
  if (ImGui::IsItemHovered()) {
    ImGui::SetTooltip("turn:35, turn:-35, zigzag:10/10, zigzag:-20/20, pullout:35, spiral:25/600, rudder:FILE.csv");
  }
}

void DrawTrial(Session* s) {
  AppState& state = s->state;
  UiState& ui = s->ui;
  ImGui::SetNextItemWidth(-110);
  const bool enter = ImGui::InputText("##trial", &ui.trial_path, ImGuiInputTextFlags_EnterReturnsTrue);
  ImGui::SameLine();
  if (ImGui::Button("Overlay") || enter) state.LoadTrial(ui.trial_path);
  ImGui::SameLine();
  ImGui::BeginDisabled(state.trial() == nullptr);
  if (ImGui::Button("Clear")) state.ClearTrial();
  ImGui::EndDisabled();
  if (const TrialOverlay* t = state.trial()) {
    ImGui::TextColored(ImGui::ColorConvertU32ToFloat4(kColourMeasured), "%s", t->path.c_str());
    ImGui::TextDisabled("%zu samples, %.0f s%s%s", t->data.size(), t->data.t.back() - t->data.t.front(),
                        t->manoeuvre.empty() ? "" : ", ", t->manoeuvre.c_str());
    if (!t->manoeuvre.empty() && t->manoeuvre != state.spec().text) {
      if (ImGui::SmallButton("Simulate the trial's manoeuvre")) {
        if (state.SetManoeuvreSpec(t->manoeuvre)) ui.spec_text = state.spec().text;
      }
    }
  }
}

void DrawRunStatus(Session* s) {
  AppState& state = s->state;
  const SimulationRun& run = state.Current();
  if (!run.valid) {
    ImGui::PushTextWrapPos(0.0f);
    ImGui::TextColored(ImGui::ColorConvertU32ToFloat4(kColourFail), "No run: %s", run.error.c_str());
    ImGui::PopTextWrapPos();
    return;
  }
  ImGui::TextDisabled("%s", run.spec.Describe().c_str());
  ImGui::Text("%zu samples, %ld steps, %.2f ms", run.trajectory.size(), run.status.statistics.steps,
              run.seconds * 1e3);
  if (!run.error.empty()) {
    ImGui::PushTextWrapPos(0.0f);
    ImGui::TextColored(ImGui::ColorConvertU32ToFloat4(kColourFail), "%s", run.error.c_str());
    ImGui::PopTextWrapPos();
  }
  ImGui::PushTextWrapPos(0.0f);
  for (const CriterionCheck& c : run.characteristics.imo()) {
    std::string label = c.key;
    for (char& ch : label) {
      if (ch == '_') ch = ' ';
    }
    if (!c.evaluated) {
      ImGui::TextDisabled("IMO %s: not reached", label.c_str());
      continue;
    }
    ImGui::TextColored(ImGui::ColorConvertU32ToFloat4(c.pass ? kColourPass : kColourFail), "IMO %s %.1f <= %.1f %s: %s",
                       label.c_str(), c.value, c.limit, c.unit.c_str(), c.pass ? "pass" : "FAIL");
  }
  ImGui::PopTextWrapPos();
}

void DrawMessages(Session* s) {
  MessageLog& log = s->state.log();
  if (ImGui::SmallButton("Clear##messages")) log.Clear();
  const float height = std::max(ImGui::GetContentRegionAvail().y, 8.0f * ImGui::GetTextLineHeightWithSpacing());
  ImGui::BeginChild("messages", ImVec2(0, height), true);
  ImGui::PushTextWrapPos(0.0f);
  for (const Message& m : log.messages()) {
    switch (m.level) {
      case MessageLevel::kError:
        ImGui::TextColored(ImGui::ColorConvertU32ToFloat4(kColourFail), "%s", m.text.c_str());
        break;
      case MessageLevel::kWarning:
        ImGui::TextColored(ImVec4(1.0f, 0.8f, 0.3f, 1.0f), "%s", m.text.c_str());
        break;
      case MessageLevel::kInfo:
        ImGui::TextDisabled("%s", m.text.c_str());
        break;
    }
  }
  ImGui::PopTextWrapPos();
  if (ImGui::GetScrollY() >= ImGui::GetScrollMaxY() - 1.0f) ImGui::SetScrollHereY(1.0f);
  ImGui::EndChild();
}

}  // namespace

void DrawSidebar(Session* s) {
  ImGui::Text("shipfit-gui %s", SHIPFIT_VERSION_STRING);
  ImGui::SameLine();
  ImGui::TextDisabled("ship manoeuvring prediction");
  SectionHeader("Coefficient database");
  DrawDatabase(s);
  SectionHeader("Model");
  DrawModel(s);
  SectionHeader("Manoeuvre");
  DrawManoeuvre(s);
  SectionHeader("Measured trial");
  DrawTrial(s);
  SectionHeader("Run");
  DrawRunStatus(s);
  SectionHeader("Messages");
  DrawMessages(s);
}

}  // namespace shipfit::gui
