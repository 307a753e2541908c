// The Fit tab: trials, free coefficients and solver settings; a background fit with progress and
// Cancel; the result compared before/after, accepted into the edited set or discarded.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include <imgui.h>
#include <imgui_stdlib.h>

#include "panels.h"

namespace shipfit::gui {

namespace {

void DrawSetup(Session* s) {
  AppState& state = s->state;
  UiState& ui = s->ui;
  FitSetup& setup = s->fit_setup;
  ImGui::TextUnformatted("Trials");
  ImGui::SetNextItemWidth(-1);
  ImGui::InputTextWithHint("##fit_trials", "CSV files, comma-separated (empty: the overlaid trial)", &ui.fit_trials);
  const std::vector<std::string> files = s->FitTrialFiles();
  if (files.empty()) ImGui::TextDisabled("no trial: overlay one in the sidebar or list files above");
  for (const std::string& f : files) ImGui::BulletText("%s", f.c_str());

  ImGui::Spacing();
  ImGui::Text("Free coefficients (%zu)", setup.free.size());
  HelpMarker("Tick coefficients in the 'fit' column of the Coefficients tab, or use a preset. The fit starts from the "
             "working (possibly edited) values.");
  const CoefficientSet* set = state.set();
  ImGui::BeginDisabled(set == nullptr);
  if (ImGui::SmallButton("linear")) setup.free = FitSetup::Preset(*set, true);
  ImGui::SameLine();
  if (ImGui::SmallButton("non-linear")) setup.free = FitSetup::Preset(*set, false);
  ImGui::SameLine();
  if (ImGui::SmallButton("none")) setup.free.clear();
  ImGui::EndDisabled();
  std::string list;
  for (const std::string& name : setup.free) list += (list.empty() ? "" : ", ") + name;
  ImGui::PushTextWrapPos(0.0f);
  ImGui::TextDisabled("%s", list.empty() ? "(none)" : list.c_str());
  ImGui::PopTextWrapPos();

  ImGui::Spacing();
  const char* shootings[] = {"single shooting", "multiple shooting", "auto (multiple, then single polish)"};
  int shooting = static_cast<int>(setup.shooting);
  ImGui::SetNextItemWidth(-1);
  if (ImGui::Combo("##shooting", &shooting, shootings, 3)) setup.shooting = static_cast<ShootingType>(shooting);
  if (setup.shooting != ShootingType::kSingle) {
    ImGui::SetNextItemWidth(100);
    ImGui::InputDouble("segment [s]", &setup.segment_length, 0.0, 0.0, "%.0f");
    setup.segment_length = std::max(5.0, setup.segment_length);
  }
  ImGui::SetNextItemWidth(140);
  ImGui::SliderInt("max iterations", &setup.max_iterations, 5, 500);

  ImGui::Spacing();
  const bool running = s->fit.running();
  ImGui::BeginDisabled(running);
  if (ImGui::Button("Start fit")) s->StartFit();
  ImGui::EndDisabled();
  ImGui::SameLine();
  ImGui::BeginDisabled(!running);
  if (ImGui::Button("Cancel")) s->fit.Cancel();
  ImGui::EndDisabled();
  if (running) {
    ImGui::SameLine();
    static const char kSpinner[] = "|/-\\";
    ImGui::Text("%c running %.1f s", kSpinner[static_cast<int>(ImGui::GetTime() * 8.0) % 4], s->fit.seconds());
  }
  if (running || s->fit.iteration() >= 0) {
    ImGui::Text("stage %d, iteration %d, cost %.6g", s->fit.stage(), s->fit.iteration(), s->fit.cost());
  }
  const std::vector<double> history = running ? s->fit.CostHistory()
                                              : (s->fit_outcome ? s->fit_outcome->cost_history : std::vector<double>());
  if (!history.empty()) {
    std::vector<double> it(history.size()), log_cost(history.size());
    for (std::size_t i = 0; i < history.size(); ++i) {
      it[i] = static_cast<double>(i);
      log_cost[i] = history[i] > 0 ? std::log10(history[i]) : std::nan("");
    }
    PlotOptions options;
    options.x_label = "iteration (all stages)";
    options.y_label = "log10 cost";
    options.record = s->record_plots ? &s->plots : nullptr;
    PlotView view;  // always follows the data
    PlotCanvas plot("fit_cost", options, &view);
    plot.Include(it, log_cost);
    if (plot.Begin(ImVec2(0, 180))) {
      plot.Line("", it, log_cost, kColourSimulated, 2.0f);
      plot.End();
    }
  }
}

void DrawOutcome(Session* s) {
  UiState& ui = s->ui;
  if (!s->fit_outcome) {
    ImGui::TextDisabled("No fit result yet.");
    return;
  }
  const FitOutcome& o = *s->fit_outcome;
  if (!o.ok) {
    ImGui::TextColored(ImGui::ColorConvertU32ToFloat4(kColourFail), "The fit failed: %s", o.error.c_str());
    if (ImGui::Button("Dismiss")) s->DiscardFit();
    return;
  }
  const IdentificationSummary& sum = o.summary;
  const ImVec4 colour = o.cancelled ? ImVec4(1.0f, 0.8f, 0.3f, 1.0f)
                                    : ImGui::ColorConvertU32ToFloat4(sum.converged ? kColourPass : kColourFail);
  ImGui::TextColored(colour, "%s: %s", o.cancelled ? "cancelled" : (sum.converged ? "converged" : "not converged"),
                     EnumToString(kIdentificationTerminationTable, sum.termination).c_str());
  ImGui::SameLine();
  ImGui::TextDisabled("%s", sum.shooting.c_str());
  ImGui::PushTextWrapPos(0.0f);
  ImGui::Text("cost %.6g -> %.6g, %d iterations, %.1f s; set '%s' of '%s'", sum.initial_cost, sum.final_cost,
              sum.iterations, sum.seconds, o.set_name.c_str(), o.ship_id.c_str());
  ImGui::PopTextWrapPos();
  if (!sum.message.empty()) {
    ImGui::PushTextWrapPos(0.0f);
    ImGui::TextDisabled("%s", sum.message.c_str());
    ImGui::PopTextWrapPos();
  }
  if (sum.condition_number > 0) ImGui::TextDisabled("condition number of the scaled Jacobian %.3g", sum.condition_number);
  if (ImGui::Button("Accept fitted values")) s->AcceptFit();
  if (ImGui::IsItemHovered()) {
    ImGui::SetTooltip("Write the fitted values into the edited set (provenance fitted, date, trials as source); "
                      "save the database to keep them.");
  }
  ImGui::SameLine();
  if (ImGui::Button("Discard")) {
    s->DiscardFit();
    return;
  }
  if (ImGui::BeginTable("fitted", 5, ImGuiTableFlags_Borders | ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingFixedFit)) {
    ImGui::TableSetupColumn("coefficient");
    ImGui::TableSetupColumn("start");
    ImGui::TableSetupColumn("fitted");
    ImGui::TableSetupColumn("std error");
    ImGui::TableSetupColumn("change");
    ImGui::TableHeadersRow();
    for (const FittedValue& v : o.values) {
      ImGui::TableNextRow();
      ImGui::TableSetColumnIndex(0);
      ImGui::TextUnformatted(v.name.c_str());
      ImGui::TableSetColumnIndex(1);
      ImGui::Text("%.6g", v.start);
      ImGui::TableSetColumnIndex(2);
      ImGui::Text("%.6g%s", v.value, v.at_bound ? " (bound)" : "");
      ImGui::TableSetColumnIndex(3);
      if (v.std_error >= 0) ImGui::Text("%.3g", v.std_error);
      else ImGui::TextDisabled("n/a");
      ImGui::TableSetColumnIndex(4);
      if (v.start != 0) ImGui::Text("%+.2f %%", 100.0 * (v.value - v.start) / v.start);
    }
    ImGui::EndTable();
  }
  for (const TrialReport& tr : sum.trials) {
    ImGui::TextDisabled("%s, RMS before -> after:", tr.file.c_str());
    std::string line;
    for (const auto& info : ChannelTable()) {
      const int c = static_cast<int>(info.channel);
      if (tr.rms_after[static_cast<std::size_t>(c)] < 0) continue;
      char buf[96];
      std::snprintf(buf, sizeof(buf), "%s %.3g -> %.3g  ", info.column, tr.rms_before[static_cast<std::size_t>(c)] / info.to_si,
                    tr.rms_after[static_cast<std::size_t>(c)] / info.to_si);
      line += buf;
    }
    ImGui::PushTextWrapPos(0.0f);
    ImGui::TextUnformatted(line.c_str());
    ImGui::PopTextWrapPos();
  }
  // Before/after on the first trial's manoeuvre.
  if (!o.before.valid || !o.after.valid) {
    ImGui::TextDisabled("no comparison: %s", o.before.error.c_str());
    return;
  }
  ImGui::TextDisabled("%s: measured, start values, fitted values", o.comparison_manoeuvre.c_str());
  const ImVec2 avail = ImGui::GetContentRegionAvail();
  const float w = std::floor((avail.x - ImGui::GetStyle().ItemSpacing.x) / 2.0f);
  // The measured record last, thin, so it shows where the fitted run covers it.
  std::vector<TrackSeries> series;
  series.push_back({"start values", &o.before.trajectory, kColourBefore, 2.0f, 6.0f, false, false});
  series.push_back({"fitted", &o.after.trajectory, kColourAfter, 3.0f, 0.0f, false, true});
  if (!o.measured.empty()) series.push_back({"measured", &o.measured.front(), kColourMeasured, 1.5f, 0.0f, false, false});
  DrawTrack("fit_track", s, &ui.fit_track_view, ImVec2(w, std::max(avail.y, 200.0f)), series, o.after.length,
            o.after.beam);
  ImGui::SameLine();
  PlotOptions options;
  options.zoom_x_only = true;
  options.x_label = "t [s]";
  options.y_label = "heading psi [deg]";
  options.record = s->record_plots ? &s->plots : nullptr;
  PlotCanvas plot("fit_psi", options, &ui.fit_psi_view);
  const std::vector<double> before = Degrees(o.before.trajectory[Channel::kPsi]);
  const std::vector<double> after = Degrees(o.after.trajectory[Channel::kPsi]);
  const Trajectory* m = o.measured.empty() ? nullptr : &o.measured.front();
  const std::vector<double> meas = m != nullptr && m->Has(Channel::kPsi) ? Degrees((*m)[Channel::kPsi]) : std::vector<double>();
  plot.Include(o.before.trajectory.t, before);
  plot.Include(o.after.trajectory.t, after);
  if (!meas.empty()) plot.Include(m->t, meas);
  if (plot.Begin(ImVec2(0, std::max(avail.y, 200.0f)))) {
    plot.Line("start values", o.before.trajectory.t, before, kColourBefore, 2.0f, 6.0f);
    plot.Line("fitted", o.after.trajectory.t, after, kColourAfter, 3.0f);
    if (!meas.empty()) plot.Line("measured", m->t, meas, kColourMeasured, 1.5f);
    plot.End();
  }
}

}  // namespace

void DrawFitTab(Session* s) {
  ImGui::BeginChild("fit_setup", ImVec2(360.0f, 0), true);
  DrawSetup(s);
  ImGui::EndChild();
  ImGui::SameLine();
  ImGui::BeginChild("fit_outcome", ImVec2(0, 0), false);
  DrawOutcome(s);
  ImGui::EndChild();
}

}  // namespace shipfit::gui
