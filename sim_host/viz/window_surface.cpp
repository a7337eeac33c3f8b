#include "sim_host/viz/window_surface.hpp"

#include <GL/glcorearb.h>
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>

#include "sim_host/viz/gl_renderer.hpp"

namespace vertebra::viz {
namespace {

std::string glfw_message;  // GLFW reports errors through a callback; the last one is kept for the Error

void on_glfw_error(int, const char* description) { glfw_message = description != nullptr ? description : "?"; }

}  // namespace

sim::Result<std::unique_ptr<WindowSurface>> WindowSurface::open(const std::string& title, int width, int height) {
  glfwSetErrorCallback(on_glfw_error);
  if (glfwInit() == GLFW_FALSE) {
    return sim::Error{"vertebra view: cannot open a window: " + glfw_message +
                      " (is there a display? DISPLAY or WAYLAND_DISPLAY must name one; without a display, "
                      "`vertebra render` makes a video offscreen)"};
  }
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  glfwWindowHint(GLFW_SAMPLES, 4);
  std::unique_ptr<WindowSurface> s(new WindowSurface());
  s->window_ = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
  if (s->window_ == nullptr) {
    return sim::Error{"vertebra view: cannot open an OpenGL 3.3 window: " + glfw_message};
  }
  glfwMakeContextCurrent(s->window_);
  glfwSwapInterval(1);
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini left in the working directory
  ImGui::StyleColorsLight();
  ImGui_ImplGlfw_InitForOpenGL(s->window_, true);
  ImGui_ImplOpenGL3_Init("#version 330 core");
  s->imgui_ = true;
  return s;
}

WindowSurface::~WindowSurface() {
  if (imgui_) {
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
  }
  if (window_ != nullptr) glfwDestroyWindow(window_);
  glfwTerminate();
}

bool WindowSurface::closing() const { return glfwWindowShouldClose(window_) != 0; }

int WindowSurface::width() const {
  int w = 0, h = 0;
  glfwGetFramebufferSize(window_, &w, &h);
  return w;
}

int WindowSurface::height() const {
  int w = 0, h = 0;
  glfwGetFramebufferSize(window_, &w, &h);
  return h;
}

void WindowSurface::begin_frame() {
  glfwPollEvents();
  ImGui_ImplOpenGL3_NewFrame();
  ImGui_ImplGlfw_NewFrame();
  ImGui::NewFrame();
}

void WindowSurface::draw_panel() {
  ImGui::Render();
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}

Image WindowSurface::read() const {
  glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
  glReadBuffer(GL_BACK);
  return read_pixels(width(), height());
}

void WindowSurface::present() { glfwSwapBuffers(window_); }

}  // namespace vertebra::viz
