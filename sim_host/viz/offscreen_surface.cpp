#include "sim_host/viz/offscreen_surface.hpp"

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/glcorearb.h>

#include <cstdio>
#include <cstring>
#include <string>

#include "sim_host/viz/gl_renderer.hpp"

namespace vertebra::viz {
namespace {

constexpr GLsizei kSamples = 4;  // multisampling smooths the boxes' edges

std::string egl_error() {
  char text[16];
  std::snprintf(text, sizeof text, "0x%04x", static_cast<unsigned>(eglGetError()));
  return text;
}

}  // namespace

struct OffscreenSurface::Egl {
  EGLDisplay display = EGL_NO_DISPLAY;
  EGLContext context = EGL_NO_CONTEXT;
  ~Egl() {
    if (display == EGL_NO_DISPLAY) return;
    eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    if (context != EGL_NO_CONTEXT) eglDestroyContext(display, context);
    eglTerminate(display);
  }
};

OffscreenSurface::OffscreenSurface(int width, int height) : width_(width), height_(height) {}

sim::Result<std::unique_ptr<OffscreenSurface>> OffscreenSurface::create(int width, int height) {
  std::unique_ptr<OffscreenSurface> s(new OffscreenSurface(width, height));
  s->egl_ = std::make_unique<Egl>();
  Egl& egl = *s->egl_;
  const char* client_extensions = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  const auto get_platform_display =
      reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
  if (client_extensions == nullptr || std::strstr(client_extensions, "EGL_MESA_platform_surfaceless") == nullptr ||
      get_platform_display == nullptr) {
    return sim::Error{"offscreen rendering: EGL has no surfaceless platform (Mesa's EGL is needed: Debian packages "
                      "libegl1 and libegl-mesa0)"};
  }
  egl.display = get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  EGLint major = 0, minor = 0;
  if (egl.display == EGL_NO_DISPLAY || eglInitialize(egl.display, &major, &minor) == EGL_FALSE) {
    const std::string error = egl_error();
    egl.display = EGL_NO_DISPLAY;
    return sim::Error{"offscreen rendering: cannot open EGL's surfaceless display (EGL error " + error + ")"};
  }
  if (eglBindAPI(EGL_OPENGL_API) == EGL_FALSE) {
    return sim::Error{"offscreen rendering: EGL cannot bind desktop OpenGL (EGL error " + egl_error() + ")"};
  }
  const EGLint config_attributes[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
  EGLConfig config = nullptr;
  EGLint configs = 0;
  eglChooseConfig(egl.display, config_attributes, &config, 1, &configs);
  const EGLint context_attributes[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 3,
                                       EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
  egl.context = eglCreateContext(egl.display, configs > 0 ? config : EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, context_attributes);
  if (egl.context == EGL_NO_CONTEXT) {
    return sim::Error{"offscreen rendering: no OpenGL 3.3 core context (EGL error " + egl_error() + ")"};
  }
  if (eglMakeCurrent(egl.display, EGL_NO_SURFACE, EGL_NO_SURFACE, egl.context) == EGL_FALSE) {
    return sim::Error{"offscreen rendering: cannot make the OpenGL context current (EGL error " + egl_error() + ")"};
  }

  GLint max_size = 0;
  glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &max_size);
  if (width > max_size || height > max_size) {
    return sim::Error{"offscreen rendering: " + std::to_string(width) + " x " + std::to_string(height) +
                      " is larger than this OpenGL's largest picture, " + std::to_string(max_size) + " pixels a side"};
  }
  glGenRenderbuffers(1, &s->colour_ms_);
  glBindRenderbuffer(GL_RENDERBUFFER, s->colour_ms_);
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, kSamples, GL_RGBA8, width, height);
  glGenRenderbuffers(1, &s->depth_ms_);
  glBindRenderbuffer(GL_RENDERBUFFER, s->depth_ms_);
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, kSamples, GL_DEPTH_COMPONENT24, width, height);
  glGenFramebuffers(1, &s->draw_fbo_);
  glBindFramebuffer(GL_FRAMEBUFFER, s->draw_fbo_);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, s->colour_ms_);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, s->depth_ms_);
  const GLenum draw_status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  glGenRenderbuffers(1, &s->colour_);
  glBindRenderbuffer(GL_RENDERBUFFER, s->colour_);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
  glGenFramebuffers(1, &s->resolve_fbo_);
  glBindFramebuffer(GL_FRAMEBUFFER, s->resolve_fbo_);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, s->colour_);
  const GLenum resolve_status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  if (draw_status != GL_FRAMEBUFFER_COMPLETE || resolve_status != GL_FRAMEBUFFER_COMPLETE) {
    return sim::Error{"offscreen rendering: the OpenGL driver refused a " + std::to_string(width) + " x " +
                      std::to_string(height) + " framebuffer"};
  }
  return s;
}

OffscreenSurface::~OffscreenSurface() {
  if (egl_ && egl_->context != EGL_NO_CONTEXT) {
    const GLuint fbos[2] = {draw_fbo_, resolve_fbo_}, rbs[3] = {colour_ms_, depth_ms_, colour_};
    glDeleteFramebuffers(2, fbos);
    glDeleteRenderbuffers(3, rbs);
  }
}

void OffscreenSurface::bind() { glBindFramebuffer(GL_FRAMEBUFFER, draw_fbo_); }

Image OffscreenSurface::read() {
  glBindFramebuffer(GL_READ_FRAMEBUFFER, draw_fbo_);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, resolve_fbo_);
  glBlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, resolve_fbo_);
  Image image = read_pixels(width_, height_);
  bind();
  return image;
}

}  // namespace vertebra::viz
