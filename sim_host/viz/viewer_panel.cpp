#include "sim_host/viz/viewer_panel.hpp"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "sim_host/progress.hpp"
#include "sim_host/viz/run_plots.hpp"

namespace vertebra::viz {
namespace {

// The row of `table` at simulated time t (the last one at or before it), or -1.
int row_at(const CsvTable& table, double t) {
  const int tc = table.column("t");
  if (tc < 0 || table.rows.empty()) return -1;
  const auto it = std::upper_bound(table.rows.begin(), table.rows.end(), t, [tc](double value, const std::vector<double>& r) {
    return value < r[static_cast<std::size_t>(tc)];
  });
  return static_cast<int>(it - table.rows.begin()) - 1;
}

double cell(const CsvTable& table, int row, const std::string& column, double fallback = NAN) {
  const int c = table.column(column);
  if (row < 0 || c < 0) return fallback;
  return table.rows[static_cast<std::size_t>(row)][static_cast<std::size_t>(c)];
}

// The values of (t, v) pairs up to time t, for ImGui::PlotLines.
std::vector<float> values_until(const std::vector<double>& ts, const std::vector<double>& vs, double t) {
  std::vector<float> out;
  for (std::size_t i = 0; i < ts.size() && i < vs.size() && ts[i] <= t; ++i) out.push_back(static_cast<float>(vs[i]));
  return out;
}

void plot(const char* label, const std::vector<float>& values, float lo, float hi) {
  char overlay[48];
  std::snprintf(overlay, sizeof overlay, "%.3f m/s", values.empty() ? 0.0 : static_cast<double>(values.back()));
  ImGui::PlotLines(label, values.data(), static_cast<int>(values.size()), 0, overlay, lo, hi, ImVec2(0, 70));
}

void controls(const SceneSource& source, Playback& p, CameraState& camera, const Scene& scene, bool live, bool finished) {
  if (ImGui::Button(p.playing ? "Pause" : "Play")) p.playing = !p.playing;
  ImGui::SameLine();
  if (ImGui::Button("<")) p.step = -1;
  ImGui::SameLine();
  if (ImGui::Button(">")) p.step = 1;
  ImGui::SameLine();
  if (ImGui::Button("Start")) p.restart = true;
  float speed = static_cast<float>(p.speed);
  if (ImGui::SliderFloat("speed", &speed, 0.1f, 20.0f, "%.1fx", ImGuiSliderFlags_Logarithmic)) p.speed = speed;
  float t = static_cast<float>(p.t);
  if (ImGui::SliderFloat("time (s)", &t, static_cast<float>(source.start_time()), static_cast<float>(source.end_time()),
                         "%.2f")) {
    p.t = t;
    p.follow_live = false;
  }
  if (live) {
    ImGui::Checkbox("follow the run", &p.follow_live);
    ImGui::SameLine();
    ImGui::TextUnformatted(finished ? "(run finished)" : "(learning)");
  }
  int mode = static_cast<int>(camera.mode);
  const char* modes[] = {"follow", "top", "side", "orbit"};
  if (ImGui::Combo("camera", &mode, modes, 4)) {
    camera.mode = static_cast<CameraMode>(mode);
    if (camera.mode == CameraMode::kOrbit) camera.orbit_centre = scene.com;
  }
}

// Each module's output at the time shown and the rule that decided it (decisions.csv); without decisions.csv
// (older runs, hil runs) the module's final laws for that output (rules/module_<m>.txt) instead.
void modules(const RunData& run, int row, double t) {
  const int decided = run.decisions.row_at(t);
  for (int m = 1;; ++m) {
    const std::string prefix = "m" + std::to_string(m) + "_";
    if (!run.learning.has(prefix + "output")) break;
    const int y = static_cast<int>(cell(run.learning, row, prefix + "output", -1));
    const bool random = cell(run.learning, row, prefix + "random", 0) > 0.5;
    ImGui::Text("module %d: y=%d%s", m, y, random ? " (random)" : "");
    if (!run.decisions.empty()) {
      const std::vector<std::string>* rules =
          decided >= 0 ? &run.decisions.rules[static_cast<std::size_t>(decided)] : nullptr;
      if (rules != nullptr && static_cast<std::size_t>(m) <= rules->size()) {
        const std::string& rule = (*rules)[static_cast<std::size_t>(m - 1)];
        if (rule == "random") {
          ImGui::TextDisabled("  decided at random (no applicable rule, or exploration)");
        } else if (rule == "none") {
          ImGui::TextDisabled("  no decision in this period");
        } else {
          ImGui::TextDisabled("  decided by %s", rule.c_str());
        }
      }
      continue;
    }
    // The final laws (rules/module_<m>.txt) that emit this output: what the module ended up deciding with.
    if (static_cast<std::size_t>(m) <= run.rules.size()) {
      const std::string wanted = "(y=" + std::to_string(y) + ")";
      int shown = 0;
      for (const std::string& law : run.rules[static_cast<std::size_t>(m - 1)]) {
        if (law.find(wanted) == std::string::npos || shown == 2) continue;
        ImGui::TextDisabled("  %s", law.c_str());
        ++shown;
      }
    }
  }
}

}  // namespace

void PanelSeries::rebuild(const RunData& run) {
  if (run.log.rows.size() == log_rows) return;
  log_rows = run.log.rows.size();
  net = net_progress_series(run);
  heading_t = run.log.values("t");
  const double period = std::max(run.period, 1e-3);
  heading = running_mean(run.log.values("heading_speed_mps"),
                         static_cast<std::size_t>(std::llround(sim::kRunningWindowS / period)));
}

void draw_viewer_panel(const SceneSource& source, const Scene& scene, PanelSeries& series, Playback& playback,
                       CameraState& camera, bool live, bool live_finished) {
  const RunData& run = source.data();
  series.rebuild(run);
  ImGui::SetNextWindowPos(ImVec2(10, 10), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(420, 0), ImGuiCond_FirstUseEver);
  ImGui::Begin("run");
  ImGui::Text("t = %.2f s of %.2f s", playback.t, source.end_time());
  controls(source, playback, camera, scene, live, live_finished);

  if (ImGui::CollapsingHeader("speed", ImGuiTreeNodeFlags_DefaultOpen)) {
    std::vector<double> nt, nv;
    for (const auto& [t, v] : series.net) {
      nt.push_back(t);
      nv.push_back(v);
    }
    const float hi = static_cast<float>(run.reference_net_speed_mps.value_or(0.6) * 1.2);
    plot("net progress (10 s)", values_until(nt, nv, playback.t), -0.1f, hi);
    plot("heading speed (10 s)", values_until(series.heading_t, series.heading, playback.t), -0.1f, hi);
    if (run.reference_net_speed_mps) ImGui::Text("reference gait's net speed: %.3f m/s", *run.reference_net_speed_mps);
  }
  if (!run.learning.rows.empty() && ImGui::CollapsingHeader("rules", ImGuiTreeNodeFlags_DefaultOpen)) {
    const int row = row_at(run.learning, playback.t);
    ImGui::Text("laws per module: common %.1f, specific %.0f in all",
                cell(run.learning, row, "common_rules", 0), cell(run.learning, row, "specific_rules", 0));
    ImGui::Text("random outputs: %.0f%% of modules", 100.0 * cell(run.learning, row, "random_share", 0));
    modules(run, row, playback.t);
  }
  ImGui::End();
}

}  // namespace vertebra::viz
