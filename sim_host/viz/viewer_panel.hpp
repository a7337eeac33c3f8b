// The viewer's Dear ImGui panel: the playback controls, the camera, the run's curves up to the time shown, the
// rule counts and each module's output with the rule that decided it (its final laws for that output when the
// run has no decisions.csv).
#pragma once

#include <string>
#include <vector>

#include "sim_host/viz/camera.hpp"
#include "sim_host/viz/scene.hpp"

namespace vertebra::viz {

struct Playback {
  double t = 0.0;
  double speed = 1.0;
  bool playing = true;
  bool follow_live = true;  // live: keep showing the newest frame
  int step = 0;             // frames to step (-1, +1) asked for this frame
  bool restart = false;
};

// Curves of the run for the panel, rebuilt when the run's rows change.
struct PanelSeries {
  std::size_t log_rows = 0;
  std::vector<std::pair<double, double>> net;  // (t, m/s), 10 s running net speed
  std::vector<double> heading_t, heading;       // 10 s running mean of the heading speed
  void rebuild(const RunData& run);
};

// Draws the panel; changes `playback` and `camera` as the user asks.
void draw_viewer_panel(const SceneSource& source, const Scene& scene, PanelSeries& series, Playback& playback,
                       CameraState& camera, bool live, bool live_finished);

}  // namespace vertebra::viz
