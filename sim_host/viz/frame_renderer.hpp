// Pictures of a run without a window: the offscreen surface and the scene renderer together, and what
// `vertebra render` makes with them: an MP4 of a stretch of the run, or a strip of N pictures side by side
// (a movement sequence, like the seed's figures of a snake's gait).
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "sim_host/result.hpp"
#include "sim_host/viz/camera.hpp"
#include "sim_host/viz/gl_renderer.hpp"
#include "sim_host/viz/image.hpp"
#include "sim_host/viz/offscreen_surface.hpp"
#include "sim_host/viz/scene.hpp"

namespace vertebra::viz {

class FrameRenderer {
 public:
  static sim::Result<std::unique_ptr<FrameRenderer>> create(int width, int height);
  Image render(const Scene& scene, const CameraState& camera);

 private:
  FrameRenderer() = default;
  std::unique_ptr<OffscreenSurface> surface_;
  std::unique_ptr<GlRenderer> renderer_;
};

struct RenderOptions {
  int width = 960;
  int height = 540;
  int fps = 30;
  std::optional<double> from, to;  // simulated seconds; the trajectory's first and last frame by default
  CameraMode camera = CameraMode::kFollow;
  bool progress = true;  // a progress bar on stderr
};

// The stretch [from, to] the options ask for, clamped to the trajectory; an Error when it is empty.
sim::Result<std::pair<double, double>> render_span(const SceneSource& source, const RenderOptions& options);

// The times of a video's frames: from + k / fps while within the span (at least one frame).
std::vector<double> video_frame_times(double from, double to, int fps);

// `count` times spread evenly over [from, to], both ends included.
std::vector<double> strip_frame_times(double from, double to, int count);

// Renders the span to an H.264 MP4 at `path`, each frame labelled with its simulated time; returns the number of
// frames.
sim::Result<long> render_video(const SceneSource& source, const RenderOptions& options, const std::string& path);

// Renders `count` pictures of the span, each labelled with its time, side by side, to the PNG at `path`.
sim::Result<void> render_strip(const SceneSource& source, const RenderOptions& options, int count, const std::string& path);

}  // namespace vertebra::viz
