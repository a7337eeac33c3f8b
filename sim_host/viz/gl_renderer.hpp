// Draws a Scene with OpenGL 3.3 core into the framebuffer that is bound, in a viewport of the given size: the
// ground with a 0.1 m / 1 m grid, the boxes lit by a sun with their shadows flattened on the ground, the centre
// of mass's trail, the goal and the start. Needs a current context (WindowSurface or OffscreenSurface); one
// renderer per context.
#pragma once

#include <memory>
#include <string>

#include "sim_host/result.hpp"
#include "sim_host/viz/camera.hpp"
#include "sim_host/viz/image.hpp"
#include "sim_host/viz/scene.hpp"

namespace vertebra::viz {

class GlRenderer {
 public:
  // Compiles the shaders and makes the buffers; an Error says what the driver refused.
  static sim::Result<std::unique_ptr<GlRenderer>> create();
  ~GlRenderer();
  GlRenderer(const GlRenderer&) = delete;
  GlRenderer& operator=(const GlRenderer&) = delete;

  void draw(const Scene& scene, const CameraMatrices& camera, int width, int height);

 private:
  GlRenderer() = default;
  struct State;
  std::unique_ptr<State> s_;
};

// The bound read framebuffer's colour, `width` x `height` from the bottom left, as an opaque Image, top row first.
// (Translucent marks blended onto the opaque ground leave alpha below 1 there: the picture itself is opaque.)
Image read_pixels(int width, int height);

}  // namespace vertebra::viz
