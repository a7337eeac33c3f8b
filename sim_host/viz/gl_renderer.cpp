#include "sim_host/viz/gl_renderer.hpp"

#include <GL/glcorearb.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

namespace vertebra::viz {
namespace {

constexpr const char* kLitVertex = R"(#version 330 core
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
uniform mat4 mvp;
uniform mat4 model;
out vec3 world_normal;
out vec3 world_position;
void main() {
  world_normal = mat3(model) * normal;
  world_position = (model * vec4(position, 1.0)).xyz;
  gl_Position = mvp * vec4(position, 1.0);
}
)";

constexpr const char* kLitFragment = R"(#version 330 core
in vec3 world_normal;
in vec3 world_position;
uniform vec4 colour;
uniform int lit;
uniform vec3 sun;
out vec4 fragment;
void main() {
  if (lit == 0) { fragment = colour; return; }
  vec3 n = normalize(world_normal);
  float diffuse = max(dot(n, sun), 0.0);
  float sky = 0.5 + 0.5 * n.z;
  vec3 c = colour.rgb * (0.30 + 0.25 * sky + 0.60 * diffuse);
  fragment = vec4(min(c, vec3(1.0)), colour.a);
}
)";

constexpr const char* kGroundVertex = R"(#version 330 core
layout(location = 0) in vec3 position;
uniform mat4 view_projection;
out vec2 ground;
void main() {
  ground = position.xy;
  gl_Position = view_projection * vec4(position, 1.0);
}
)";

constexpr const char* kGroundFragment = R"(#version 330 core
in vec2 ground;
uniform vec2 centre;
uniform float fade;
out vec4 fragment;
float grid(float spacing, float width) {
  vec2 p = ground / spacing;
  vec2 d = abs(fract(p - 0.5) - 0.5) / fwidth(p);
  return 1.0 - clamp(min(d.x, d.y) - width + 1.0, 0.0, 1.0);
}
void main() {
  vec3 base = vec3(0.93, 0.94, 0.92);
  float minor = grid(0.1, 0.5);
  float major = grid(1.0, 1.0);
  vec3 c = mix(base, vec3(0.80, 0.82, 0.80), minor);
  c = mix(c, vec3(0.60, 0.63, 0.62), major);
  float far = clamp(length(ground - centre) / fade, 0.0, 1.0);
  c = mix(c, vec3(0.86, 0.90, 0.95), far * far);
  fragment = vec4(c, 1.0);
}
)";

GLuint compile(GLenum kind, const char* source, std::string& log) {
  const GLuint shader = glCreateShader(kind);
  glShaderSource(shader, 1, &source, nullptr);
  glCompileShader(shader);
  GLint ok = 0;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (ok == 0) {
    std::array<char, 1024> text{};
    glGetShaderInfoLog(shader, static_cast<GLsizei>(text.size()), nullptr, text.data());
    log = text.data();
    glDeleteShader(shader);
    return 0;
  }
  return shader;
}

sim::Result<GLuint> link(const char* vertex, const char* fragment) {
  std::string log;
  const GLuint vs = compile(GL_VERTEX_SHADER, vertex, log);
  if (vs == 0) return sim::Error{"OpenGL: vertex shader: " + log};
  const GLuint fs = compile(GL_FRAGMENT_SHADER, fragment, log);
  if (fs == 0) {
    glDeleteShader(vs);
    return sim::Error{"OpenGL: fragment shader: " + log};
  }
  const GLuint program = glCreateProgram();
  glAttachShader(program, vs);
  glAttachShader(program, fs);
  glLinkProgram(program);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint ok = 0;
  glGetProgramiv(program, GL_LINK_STATUS, &ok);
  if (ok == 0) {
    std::array<char, 1024> text{};
    glGetProgramInfoLog(program, static_cast<GLsizei>(text.size()), nullptr, text.data());
    glDeleteProgram(program);
    return sim::Error{std::string("OpenGL: shader link: ") + text.data()};
  }
  return program;
}

struct Vertex {
  glm::vec3 position;
  glm::vec3 normal;
};

std::vector<Vertex> unit_cube() {
  std::vector<Vertex> v;
  const glm::vec3 normals[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  for (const glm::vec3& n : normals) {
    // Two axes spanning the face, so that (u, w, n) is right-handed and the face winds counterclockwise.
    const glm::vec3 u = std::fabs(n.z) > 0.5f ? glm::vec3(1, 0, 0) : glm::vec3(0, 0, 1);
    const glm::vec3 w = glm::cross(n, u);
    const glm::vec3 c = 0.5f * n;
    const glm::vec3 p[4] = {c - 0.5f * u - 0.5f * w, c + 0.5f * u - 0.5f * w, c + 0.5f * u + 0.5f * w,
                            c - 0.5f * u + 0.5f * w};
    for (int k : {0, 1, 2, 0, 2, 3}) v.push_back({p[k], n});
  }
  return v;
}

// A flat ribbon on the ground along `points`, `width` wide, as triangles.
void ribbon(const std::vector<glm::vec3>& points, float width, float z, std::vector<Vertex>& out) {
  const glm::vec3 up(0, 0, 1);
  for (std::size_t i = 1; i < points.size(); ++i) {
    glm::vec3 a = points[i - 1], b = points[i];
    a.z = b.z = z;
    glm::vec3 d = b - a;
    if (glm::length(d) < 1e-6f) continue;
    const glm::vec3 side = glm::normalize(glm::cross(up, d)) * (width / 2.0f);
    const Vertex q[4] = {{a - side, up}, {a + side, up}, {b + side, up}, {b - side, up}};
    for (int k : {0, 1, 2, 0, 2, 3}) out.push_back(q[k]);
  }
}

void disc(glm::vec3 centre, float radius, float z, std::vector<Vertex>& out) {
  const glm::vec3 up(0, 0, 1);
  constexpr int kSteps = 24;
  for (int i = 0; i < kSteps; ++i) {
    const float a0 = 6.2831853f * static_cast<float>(i) / kSteps, a1 = 6.2831853f * static_cast<float>(i + 1) / kSteps;
    out.push_back({{centre.x, centre.y, z}, up});
    out.push_back({{centre.x + radius * std::cos(a0), centre.y + radius * std::sin(a0), z}, up});
    out.push_back({{centre.x + radius * std::cos(a1), centre.y + radius * std::sin(a1), z}, up});
  }
}

}  // namespace

struct GlRenderer::State {
  GLuint lit = 0, ground = 0;
  GLuint cube_vao = 0, cube_vbo = 0;
  GLuint dyn_vao = 0, dyn_vbo = 0;
  GLsizei cube_vertices = 0;
  GLint lit_mvp = -1, lit_model = -1, lit_colour = -1, lit_flag = -1, lit_sun = -1;
  GLint ground_vp = -1, ground_centre = -1, ground_fade = -1;

  ~State() {
    if (lit != 0) glDeleteProgram(lit);
    if (ground != 0) glDeleteProgram(ground);
    const GLuint vaos[2] = {cube_vao, dyn_vao}, vbos[2] = {cube_vbo, dyn_vbo};
    glDeleteVertexArrays(2, vaos);
    glDeleteBuffers(2, vbos);
  }

  void draw_flat(const std::vector<Vertex>& vertices, const glm::mat4& view_projection, glm::vec4 colour) {
    if (vertices.empty()) return;
    glBindVertexArray(dyn_vao);
    glBindBuffer(GL_ARRAY_BUFFER, dyn_vbo);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices.size() * sizeof(Vertex)), vertices.data(),
                 GL_STREAM_DRAW);
    const glm::mat4 identity(1.0f);
    glUniformMatrix4fv(lit_mvp, 1, GL_FALSE, glm::value_ptr(view_projection));
    glUniformMatrix4fv(lit_model, 1, GL_FALSE, glm::value_ptr(identity));
    glUniform4fv(lit_colour, 1, glm::value_ptr(colour));
    glUniform1i(lit_flag, 0);
    glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(vertices.size()));
  }
};

Image read_pixels(int width, int height) {
  Image image(width, height);
  std::vector<std::uint8_t> rows(image.rgba.size());
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, rows.data());
  // OpenGL's first row is the bottom one.
  const std::size_t stride = static_cast<std::size_t>(width) * 4;
  for (int y = 0; y < height; ++y) {
    std::memcpy(image.rgba.data() + static_cast<std::size_t>(y) * stride,
                rows.data() + static_cast<std::size_t>(height - 1 - y) * stride, stride);
  }
  for (std::size_t i = 3; i < image.rgba.size(); i += 4) image.rgba[i] = 255;
  return image;
}

sim::Result<std::unique_ptr<GlRenderer>> GlRenderer::create() {
  std::unique_ptr<GlRenderer> r(new GlRenderer());
  r->s_ = std::make_unique<State>();
  State& s = *r->s_;
  auto lit = link(kLitVertex, kLitFragment);
  if (!lit) return lit.error();
  s.lit = *lit;
  auto ground = link(kGroundVertex, kGroundFragment);
  if (!ground) return ground.error();
  s.ground = *ground;
  s.lit_mvp = glGetUniformLocation(s.lit, "mvp");
  s.lit_model = glGetUniformLocation(s.lit, "model");
  s.lit_colour = glGetUniformLocation(s.lit, "colour");
  s.lit_flag = glGetUniformLocation(s.lit, "lit");
  s.lit_sun = glGetUniformLocation(s.lit, "sun");
  s.ground_vp = glGetUniformLocation(s.ground, "view_projection");
  s.ground_centre = glGetUniformLocation(s.ground, "centre");
  s.ground_fade = glGetUniformLocation(s.ground, "fade");

  const std::vector<Vertex> cube = unit_cube();
  s.cube_vertices = static_cast<GLsizei>(cube.size());
  for (auto [vao, vbo] : {std::pair{&s.cube_vao, &s.cube_vbo}, std::pair{&s.dyn_vao, &s.dyn_vbo}}) {
    glGenVertexArrays(1, vao);
    glGenBuffers(1, vbo);
    glBindVertexArray(*vao);
    glBindBuffer(GL_ARRAY_BUFFER, *vbo);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(Vertex), nullptr);
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, sizeof(Vertex),
                          reinterpret_cast<const void*>(offsetof(Vertex, normal)));  // NOLINT(performance-no-int-to-ptr)
  }
  glBindVertexArray(s.cube_vao);
  glBindBuffer(GL_ARRAY_BUFFER, s.cube_vbo);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(cube.size() * sizeof(Vertex)), cube.data(), GL_STATIC_DRAW);
  glBindVertexArray(0);
  if (const GLenum e = glGetError(); e != GL_NO_ERROR) {
    return sim::Error{"OpenGL error " + std::to_string(e) + " while making the renderer's buffers"};
  }
  return r;
}

GlRenderer::~GlRenderer() = default;

void GlRenderer::draw(const Scene& scene, const CameraMatrices& camera, int width, int height) {
  State& s = *s_;
  glViewport(0, 0, width, height);
  glClearColor(0.86f, 0.90f, 0.95f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  glDisable(GL_CULL_FACE);
  const glm::mat4 vp = camera.projection * camera.view;

  // The ground: a square around the robot, large enough to reach the far plane's fade.
  const float extent = std::max(20.0f, glm::length(camera.eye - scene.com) * 12.0f);
  const glm::vec3 c = scene.com;
  const std::vector<Vertex> ground = {{{c.x - extent, c.y - extent, 0}, {0, 0, 1}}, {{c.x + extent, c.y - extent, 0}, {0, 0, 1}},
                                      {{c.x + extent, c.y + extent, 0}, {0, 0, 1}}, {{c.x - extent, c.y - extent, 0}, {0, 0, 1}},
                                      {{c.x + extent, c.y + extent, 0}, {0, 0, 1}}, {{c.x - extent, c.y + extent, 0}, {0, 0, 1}}};
  glUseProgram(s.ground);
  glUniformMatrix4fv(s.ground_vp, 1, GL_FALSE, glm::value_ptr(vp));
  glUniform2f(s.ground_centre, c.x, c.y);
  glUniform1f(s.ground_fade, extent * 0.9f);
  glBindVertexArray(s.dyn_vao);
  glBindBuffer(GL_ARRAY_BUFFER, s.dyn_vbo);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(ground.size() * sizeof(Vertex)), ground.data(), GL_STREAM_DRAW);
  glDrawArrays(GL_TRIANGLES, 0, 6);

  glUseProgram(s.lit);
  const glm::vec3 sun = glm::normalize(glm::vec3(0.35f, -0.45f, 0.82f));
  glUniform3fv(s.lit_sun, 1, glm::value_ptr(sun));
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  // Lying on the ground: offset towards the camera so they win the depth test against the ground.
  glEnable(GL_POLYGON_OFFSET_FILL);
  glPolygonOffset(-1.0f, -4.0f);
  const float scale = std::max(scene.body_length, 0.2f);

  std::vector<Vertex> flat;
  if (scene.goal.kind == GoalMark::Kind::kPoint) {
    disc(to_glm(scene.goal.point), static_cast<float>(scene.goal.radius_m), 0.0f, flat);
    s.draw_flat(flat, vp, {0.85f, 0.25f, 0.2f, 0.18f});
    flat.clear();
    disc(to_glm(scene.goal.point), 0.03f * scale, 0.0f, flat);
    s.draw_flat(flat, vp, {0.85f, 0.2f, 0.15f, 0.9f});
    flat.clear();
  } else if (scene.goal.kind == GoalMark::Kind::kDirection) {
    const glm::vec3 d(static_cast<float>(scene.goal.direction.x), static_cast<float>(scene.goal.direction.y), 0.0f);
    const glm::vec3 side(-d.y, d.x, 0.0f);
    // Long enough to pass the robot, so that how far it strays from the goal's direction shows at any time.
    const float len = std::max(3.0f * scale, glm::dot(scene.com - scene.start, d) + 2.0f * scale);
    const glm::vec3 tip = scene.start + d * (len + 0.4f * scale);
    ribbon({scene.start + d * (0.6f * scale), scene.start + d * len}, 0.03f * scale, 0.0f, flat);
    const glm::vec3 up(0, 0, 1);
    const glm::vec3 base = scene.start + d * len;
    flat.push_back({{tip.x, tip.y, 0.0f}, up});
    flat.push_back({{base.x + side.x * 0.12f * scale, base.y + side.y * 0.12f * scale, 0.0f}, up});
    flat.push_back({{base.x - side.x * 0.12f * scale, base.y - side.y * 0.12f * scale, 0.0f}, up});
    s.draw_flat(flat, vp, {0.85f, 0.25f, 0.2f, 0.75f});
    flat.clear();
  }
  // The start, and the trail.
  disc(scene.start, 0.025f * scale, 0.0f, flat);
  s.draw_flat(flat, vp, {0.15f, 0.15f, 0.15f, 0.8f});
  flat.clear();
  ribbon(scene.trail, 0.02f * scale, 0.0f, flat);
  s.draw_flat(flat, vp, {0.0f, 0.40f, 0.75f, 0.85f});

  // Shadows: every box squashed onto the ground along the sun.
  const glm::mat4 shadow = glm::mat4(glm::vec4(1, 0, 0, 0), glm::vec4(0, 1, 0, 0),
                                     glm::vec4(-sun.x / sun.z, -sun.y / sun.z, 0, 0), glm::vec4(0, 0, 0, 1));
  glBindVertexArray(s.cube_vao);
  glUniform1i(s.lit_flag, 0);
  glUniform4f(s.lit_colour, 0.0f, 0.0f, 0.0f, 0.22f);
  // Stencil-free: the shadows of overlapping boxes darken twice where they overlap, which is barely visible.
  glDepthMask(GL_FALSE);
  for (const SceneBox& box : scene.boxes) {
    const glm::mat4 model = shadow * box.model;
    const glm::mat4 mvp = vp * model;
    glUniformMatrix4fv(s.lit_mvp, 1, GL_FALSE, glm::value_ptr(mvp));
    glUniformMatrix4fv(s.lit_model, 1, GL_FALSE, glm::value_ptr(model));
    glDrawArrays(GL_TRIANGLES, 0, s.cube_vertices);
  }
  glDepthMask(GL_TRUE);
  glDisable(GL_POLYGON_OFFSET_FILL);

  glUniform1i(s.lit_flag, 1);
  for (const SceneBox& box : scene.boxes) {
    const glm::mat4 mvp = vp * box.model;
    glUniformMatrix4fv(s.lit_mvp, 1, GL_FALSE, glm::value_ptr(mvp));
    glUniformMatrix4fv(s.lit_model, 1, GL_FALSE, glm::value_ptr(box.model));
    glUniform4f(s.lit_colour, box.colour.r, box.colour.g, box.colour.b, 1.0f);
    glDrawArrays(GL_TRIANGLES, 0, s.cube_vertices);
  }
  glDisable(GL_BLEND);
  glBindVertexArray(0);
  glUseProgram(0);
}

}  // namespace vertebra::viz
