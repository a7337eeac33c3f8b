// A window with an OpenGL 3.3 core context (GLFW, on the X display in $DISPLAY or Wayland), and Dear ImGui
// attached to it. The viewer draws the scene with the same GlRenderer as the offscreen renderer, then ImGui's
// panel on top.
#pragma once

#include <memory>
#include <string>

#include "sim_host/result.hpp"
#include "sim_host/viz/image.hpp"

struct GLFWwindow;

namespace vertebra::viz {

class WindowSurface {
 public:
  // Opens the window and makes its context current; an Error says why (no display, no GL 3.3).
  static sim::Result<std::unique_ptr<WindowSurface>> open(const std::string& title, int width, int height);
  ~WindowSurface();
  WindowSurface(const WindowSurface&) = delete;
  WindowSurface& operator=(const WindowSurface&) = delete;

  GLFWwindow* handle() const { return window_; }
  bool closing() const;
  // Framebuffer size in pixels (can differ from the window's size on scaled displays).
  int width() const;
  int height() const;
  // Handles input, and starts ImGui's frame.
  void begin_frame();
  // Draws ImGui's frame into the back buffer.
  void draw_panel();
  // The back buffer as it is now (call before present), top row first.
  Image read() const;
  void present();

 private:
  WindowSurface() = default;
  GLFWwindow* window_ = nullptr;
  bool imgui_ = false;
};

}  // namespace vertebra::viz
