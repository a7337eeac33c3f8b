#include "sim_host/viz/viewer.hpp"

#include <GL/glcorearb.h>
#include <GLFW/glfw3.h>
#include <imgui.h>

#include <algorithm>
#include <cmath>

#include "sim_host/viz/gl_renderer.hpp"
#include "sim_host/viz/png_file.hpp"
#include "sim_host/viz/viewer_panel.hpp"
#include "sim_host/viz/window_surface.hpp"

namespace vertebra::viz {
namespace {

constexpr double kFixedFrame = 1.0 / 30.0;  // wall seconds a frame stands for with --frames (repeatable)

// Mouse and keys that ImGui's panel does not claim.
void handle_input(GLFWwindow* window, const Scene& scene, Playback& p, CameraState& camera) {
  ImGuiIO& io = ImGui::GetIO();
  if (!io.WantCaptureMouse) {
    if (ImGui::IsMouseDragging(ImGuiMouseButton_Left)) {
      if (camera.mode == CameraMode::kTop || camera.mode == CameraMode::kSide) camera.mode = CameraMode::kFollow;
      camera.yaw -= io.MouseDelta.x * 0.008f;
      camera.pitch = std::clamp(camera.pitch + io.MouseDelta.y * 0.006f, 0.05f, 1.55f);
    }
    if (io.MouseWheel != 0.0f) camera.zoom = std::clamp(camera.zoom * std::pow(0.9f, io.MouseWheel), 0.1f, 20.0f);
  }
  if (io.WantCaptureKeyboard) return;
  if (ImGui::IsKeyPressed(GLFW_KEY_SPACE)) p.playing = !p.playing;
  if (ImGui::IsKeyPressed(GLFW_KEY_RIGHT)) p.step = 1;
  if (ImGui::IsKeyPressed(GLFW_KEY_LEFT)) p.step = -1;
  if (ImGui::IsKeyPressed(GLFW_KEY_HOME)) p.restart = true;
  if (ImGui::IsKeyPressed(GLFW_KEY_C)) {
    camera.mode = static_cast<CameraMode>((static_cast<int>(camera.mode) + 1) % 4);
    if (camera.mode == CameraMode::kOrbit) camera.orbit_centre = scene.com;
  }
  if (ImGui::IsKeyPressed(GLFW_KEY_ESCAPE)) glfwSetWindowShouldClose(window, GLFW_TRUE);
}

// Moves the playback time on by a frame of `dt` wall seconds, or by the step asked for.
void advance(const SceneSource& source, Playback& p, double dt, bool live) {
  const double frame = source.data().trajectory && source.data().trajectory->frame_rate > 0.0
                           ? 1.0 / source.data().trajectory->frame_rate
                           : kFixedFrame;
  if (p.restart) {
    p.t = source.start_time();
    p.restart = false;
    p.follow_live = false;
  }
  if (p.step != 0) {
    p.playing = false;
    p.follow_live = false;
    p.t += p.step * frame;
    p.step = 0;
  } else if (live && p.follow_live) {
    p.t = source.end_time();
  } else if (p.playing) {
    p.t += dt * p.speed;
  }
  if (p.t >= source.end_time()) {
    p.t = source.end_time();
    if (!live) p.playing = false;
  }
  p.t = std::max(p.t, source.start_time());
}

}  // namespace

sim::Result<void> run_viewer(SceneSource& source, const ViewerOptions& options, LiveSource* live) {
  auto window = WindowSurface::open(options.title, options.width, options.height);
  if (!window) return window.error();
  auto renderer = GlRenderer::create();
  if (!renderer) return renderer.error();
  Playback playback;
  playback.speed = options.speed;
  playback.t = options.from.value_or(source.start_time());
  playback.follow_live = !options.from.has_value();
  CameraState camera;
  camera.mode = options.camera;
  PanelSeries series;
  double last = glfwGetTime();
  for (long frame = 0; !(*window)->closing() && (options.frames == 0 || frame < options.frames); ++frame) {
    if (live != nullptr) {
      live->set_speed(playback.speed);
      if (live->update(source.data())) source.refresh();
    }
    (*window)->begin_frame();
    const double now = glfwGetTime();
    const double dt = options.frames > 0 ? kFixedFrame : std::min(now - last, 0.25);
    last = now;
    const Scene before = source.at(playback.t);
    handle_input((*window)->handle(), before, playback, camera);
    advance(source, playback, dt, live != nullptr);
    const Scene scene = source.at(playback.t);
    draw_viewer_panel(source, scene, series, playback, camera, live != nullptr, live != nullptr && live->finished());

    const int w = (*window)->width(), h = (*window)->height();
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    if (w > 0 && h > 0) {
      (*renderer)->draw(scene, camera_matrices(camera, scene, static_cast<float>(w) / static_cast<float>(h)), w, h);
    }
    (*window)->draw_panel();
    const bool last_frame = options.frames > 0 && frame + 1 == options.frames;
    if (last_frame && !options.screenshot.empty()) {
      if (auto ok = write_png(options.screenshot, (*window)->read()); !ok) return ok.error();
    }
    (*window)->present();
  }
  return {};
}

}  // namespace vertebra::viz
