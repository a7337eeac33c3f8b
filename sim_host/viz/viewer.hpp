// `vertebra view`: a run replayed in a window. The scene (scene.hpp) drawn by GlRenderer, as in `vertebra
// render`, with Dear ImGui's panel over it (viewer_panel.hpp):
//   play, pause, single step, speed, scrubbing through time; the camera (follow, top, side, orbit);
//   the net progress and heading speed curves, the rule counts, each module's output and its laws.
// Mouse: drag to turn the camera (follow and orbit), scroll to zoom. Keys: space play/pause, left/right one
// frame, home to the start, C the next camera.
// A LiveSource feeds the viewer while a run is still going (learn --view): new frames arrive every control
// period and the view follows the newest unless it is scrubbed back.
#pragma once

#include <optional>
#include <string>

#include "sim_host/result.hpp"
#include "sim_host/viz/camera.hpp"
#include "sim_host/viz/scene.hpp"

namespace vertebra::viz {

class LiveSource {
 public:
  virtual ~LiveSource() = default;
  // Moves what arrived since the last call into `run` (trajectory frames, log and learning rows); true if any.
  virtual bool update(RunData& run) = 0;
  // The speed the viewer plays at (x real time), for a source that paces the run to it.
  virtual void set_speed(double speed) = 0;
  // The run has ended: nothing more will arrive.
  virtual bool finished() const = 0;
};

struct ViewerOptions {
  int width = 1280;
  int height = 800;
  CameraMode camera = CameraMode::kFollow;
  double speed = 1.0;          // x real time
  std::optional<double> from;  // the simulated time to start at
  long frames = 0;             // stop after this many frames (0: when the window is closed); steps 1/30 s each
  std::string screenshot;      // PNG of the last frame drawn ("" for none)
  std::string title = "vertebra view";
};

// Opens the window and runs until it is closed (or `frames` are drawn). An Error says why no window could be
// opened, or names the screenshot that could not be written.
sim::Result<void> run_viewer(SceneSource& source, const ViewerOptions& options, LiveSource* live = nullptr);

}  // namespace vertebra::viz
