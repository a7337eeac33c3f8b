// An OpenGL 3.3 core context with no window and no X server: EGL on Mesa's surfaceless platform (software
// rendering with llvmpipe where there is no GPU), drawing into a multisampled framebuffer object that is read
// back as an Image. `vertebra render` and the tests draw through it.
#pragma once

#include <memory>

#include "sim_host/result.hpp"
#include "sim_host/viz/image.hpp"

namespace vertebra::viz {

class OffscreenSurface {
 public:
  // Makes the context current on this thread; an Error says which EGL or GL step failed and what to install.
  static sim::Result<std::unique_ptr<OffscreenSurface>> create(int width, int height);
  ~OffscreenSurface();
  OffscreenSurface(const OffscreenSurface&) = delete;
  OffscreenSurface& operator=(const OffscreenSurface&) = delete;

  int width() const { return width_; }
  int height() const { return height_; }
  // Binds the framebuffer to draw into.
  void bind();
  // The picture drawn since bind(), top row first.
  Image read();

 private:
  OffscreenSurface(int width, int height);
  struct Egl;
  std::unique_ptr<Egl> egl_;
  int width_;
  int height_;
  unsigned draw_fbo_ = 0, resolve_fbo_ = 0;
  unsigned colour_ms_ = 0, depth_ms_ = 0, colour_ = 0;
};

}  // namespace vertebra::viz
