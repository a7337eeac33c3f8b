#include "sim_host/viz/scene.hpp"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

namespace vertebra::viz {
namespace {

glm::quat to_quat(const sim::Quat& q) {
  return glm::quat(static_cast<float>(q.w), static_cast<float>(q.x), static_cast<float>(q.y), static_cast<float>(q.z));
}

struct BodyPose {
  glm::vec3 position;
  glm::quat orientation;
};

BodyPose pose_between(const sim::Pose& a, const sim::Pose& b, float f) {
  glm::quat qa = to_quat(a.orientation), qb = to_quat(b.orientation);
  if (glm::dot(qa, qb) < 0.0f) qb = -qb;
  return {glm::mix(to_glm(a.position), to_glm(b.position), f), glm::normalize(glm::slerp(qa, qb, f))};
}

bool is_leg(const std::string& name) { return name.rfind("leg", 0) == 0; }

// Modules alternate two warm tones; the head module is marked; legs are slate.
glm::vec3 module_colour(int module) {
  if (module == 0) return {0.86f, 0.26f, 0.18f};
  return module % 2 == 1 ? glm::vec3{0.95f, 0.66f, 0.22f} : glm::vec3{0.85f, 0.52f, 0.16f};
}

}  // namespace

SceneSource::SceneSource(RunData run) : run_(std::move(run)) { refresh(); }

void SceneSource::refresh() {
  if (empty()) return;
  const sim::Trajectory& tr = *run_.trajectory;
  for (std::size_t i = coms_.size(); i < tr.frames.size(); ++i) {
    glm::dvec3 sum(0.0);
    double mass = 0.0;
    for (std::size_t b = 0; b < tr.bodies.size() && b < tr.frames[i].poses.size(); ++b) {
      const sim::Vec3& p = tr.frames[i].poses[b].position;
      sum += tr.bodies[b].mass * glm::dvec3(p.x, p.y, p.z);
      mass += tr.bodies[b].mass;
    }
    coms_.push_back(mass > 0.0 ? glm::vec3(sum / mass) : glm::vec3(0.0f));
  }
  if (!measured_ && !tr.frames.empty()) {
    measured_ = true;
    const Scene first = at(frame_time(0));
    const glm::vec3 extent = first.bounds_max - first.bounds_min;
    body_length_ = std::max({extent.x, extent.y, 0.1f});
  }
}

std::size_t SceneSource::frame_at(double t) const {
  if (empty()) return 0;
  const auto& frames = run_.trajectory->frames;
  const auto it = std::upper_bound(frames.begin(), frames.end(), t,
                                   [](double value, const sim::TrajectoryFrame& f) { return value < f.t; });
  if (it == frames.begin()) return 0;
  return static_cast<std::size_t>(it - frames.begin()) - 1;
}

Scene SceneSource::at(double t) const {
  Scene s;
  s.t = t;
  s.goal = run_.goal;
  s.body_length = body_length_;
  if (empty()) return s;
  const sim::Trajectory& tr = *run_.trajectory;
  const std::size_t i = frame_at(t);
  const std::size_t j = std::min(i + 1, tr.frames.size() - 1);
  const double span = tr.frames[j].t - tr.frames[i].t;
  const float f = span > 0.0 ? static_cast<float>(std::clamp((t - tr.frames[i].t) / span, 0.0, 1.0)) : 0.0f;

  std::vector<BodyPose> poses;
  for (std::size_t b = 0; b < tr.bodies.size(); ++b) poses.push_back(pose_between(tr.frames[i].poses[b], tr.frames[j].poses[b], f));

  // Module index of each shape: snake segments by body, the multiped trunk's boxes in order; legs apart.
  int module_count = 0;
  s.bounds_min = glm::vec3(1e9f);
  s.bounds_max = glm::vec3(-1e9f);
  for (const sim::TrajectoryShape& shape : tr.shapes) {
    const BodyPose& p = poses[shape.body];
    const glm::quat local(shape.rotation[0], shape.rotation[1], shape.rotation[2], shape.rotation[3]);
    const glm::vec3 offset(shape.offset[0], shape.offset[1], shape.offset[2]);
    const glm::vec3 size(shape.size[0], shape.size[1], shape.size[2]);
    const glm::vec3 centre = p.position + p.orientation * offset;
    const glm::quat q = p.orientation * local;
    SceneBox box;
    box.model = glm::translate(glm::mat4(1.0f), centre) * glm::mat4_cast(q) * glm::scale(glm::mat4(1.0f), size);
    const std::string& name = tr.bodies[shape.body].name;
    if (is_leg(name)) {
      box.colour = {0.36f, 0.42f, 0.52f};
    } else {
      box.colour = module_colour(module_count++);
    }
    for (int k = 0; k < 8; ++k) {
      const glm::vec3 corner((k & 1) ? 0.5f : -0.5f, (k & 2) ? 0.5f : -0.5f, (k & 4) ? 0.5f : -0.5f);
      const glm::vec3 w = glm::vec3(box.model * glm::vec4(corner, 1.0f));
      s.bounds_min = glm::min(s.bounds_min, w);
      s.bounds_max = glm::max(s.bounds_max, w);
    }
    s.boxes.push_back(box);
  }
  s.start = coms_.empty() ? glm::vec3(0.0f) : coms_.front();
  s.com = coms_.empty() ? glm::vec3(0.0f) : glm::mix(coms_[i], coms_[std::min(j, coms_.size() - 1)], f);
  for (std::size_t k = 0; k <= i && k < coms_.size(); ++k) s.trail.push_back(coms_[k]);
  s.trail.push_back(s.com);
  return s;
}

}  // namespace vertebra::viz
