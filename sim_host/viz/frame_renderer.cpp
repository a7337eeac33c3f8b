#include "sim_host/viz/frame_renderer.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "sim_host/viz/image_text.hpp"
#include "sim_host/viz/png_file.hpp"
#include "sim_host/viz/progress_bar.hpp"
#include "sim_host/viz/video_encoder.hpp"

namespace vertebra::viz {
namespace {

std::string time_label(double t) {
  char label[32];
  std::snprintf(label, sizeof label, "t = %.2f s", t);
  return label;
}

}  // namespace

sim::Result<std::unique_ptr<FrameRenderer>> FrameRenderer::create(int width, int height) {
  std::unique_ptr<FrameRenderer> r(new FrameRenderer());
  auto surface = OffscreenSurface::create(width, height);
  if (!surface) return surface.error();
  r->surface_ = std::move(surface.value());
  auto renderer = GlRenderer::create();
  if (!renderer) return renderer.error();
  r->renderer_ = std::move(renderer.value());
  return r;
}

Image FrameRenderer::render(const Scene& scene, const CameraState& camera) {
  surface_->bind();
  const float aspect = static_cast<float>(surface_->width()) / static_cast<float>(surface_->height());
  renderer_->draw(scene, camera_matrices(camera, scene, aspect), surface_->width(), surface_->height());
  return surface_->read();
}

sim::Result<std::pair<double, double>> render_span(const SceneSource& source, const RenderOptions& options) {
  if (source.empty()) return sim::Error{source.data().dir + "/trajectory.bin: no frames to render"};
  const double first = source.start_time(), last = source.end_time();
  const double from = std::clamp(options.from.value_or(first), first, last);
  const double to = std::clamp(options.to.value_or(last), first, last);
  if (options.from && *options.from > last) {
    return sim::Error{"--from " + std::to_string(*options.from) + ": after the trajectory's end (" + std::to_string(last) + " s)"};
  }
  if (to < from) return sim::Error{"--to is before --from"};
  return std::pair{from, to};
}

std::vector<double> video_frame_times(double from, double to, int fps) {
  const long n = std::max(1L, static_cast<long>(std::floor((to - from) * fps + 1e-6)));
  std::vector<double> times;
  times.reserve(static_cast<std::size_t>(n));
  for (long k = 0; k < n; ++k) times.push_back(from + static_cast<double>(k) / fps);
  return times;
}

std::vector<double> strip_frame_times(double from, double to, int count) {
  std::vector<double> times;
  for (int k = 0; k < count; ++k) times.push_back(count == 1 ? from : from + (to - from) * k / (count - 1));
  return times;
}

sim::Result<long> render_video(const SceneSource& source, const RenderOptions& options, const std::string& path) {
  auto span = render_span(source, options);
  if (!span) return span.error();
  auto renderer = FrameRenderer::create(options.width, options.height);
  if (!renderer) return renderer.error();
  auto encoder = VideoEncoder::open(path, options.width, options.height, options.fps);
  if (!encoder) return encoder.error();
  const std::vector<double> times = video_frame_times(span->first, span->second, options.fps);
  CameraState camera;
  camera.mode = options.camera;
  std::optional<ProgressBar> bar;
  if (options.progress) bar.emplace("render " + path, static_cast<long>(times.size()));
  for (std::size_t i = 0; i < times.size(); ++i) {
    Image frame = (*renderer)->render(source.at(times[i]), camera);
    draw_label(frame, time_label(times[i]));
    if (auto ok = (*encoder)->add(frame); !ok) return ok.error();
    if (bar) bar->update(static_cast<long>(i + 1));
  }
  if (bar) bar->finish();
  if (auto ok = (*encoder)->finish(); !ok) return ok.error();
  return (*encoder)->frames();
}

sim::Result<void> render_strip(const SceneSource& source, const RenderOptions& options, int count, const std::string& path) {
  auto span = render_span(source, options);
  if (!span) return span.error();
  auto renderer = FrameRenderer::create(options.width, options.height);
  if (!renderer) return renderer.error();
  CameraState camera;
  camera.mode = options.camera;
  std::vector<Image> pictures;
  for (double t : strip_frame_times(span->first, span->second, count)) {
    Image picture = (*renderer)->render(source.at(t), camera);
    draw_label(picture, time_label(t));
    pictures.push_back(std::move(picture));
  }
  return write_png(path, side_by_side(pictures, 4, {255, 255, 255, 255}));
}

}  // namespace vertebra::viz
