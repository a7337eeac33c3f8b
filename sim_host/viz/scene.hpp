// The scene: what a picture of a run at simulated time t holds, independent of where it is drawn. The viewer's
// window and the renderer's offscreen surface draw the same Scene with the same GlRenderer.
//   boxes   every collision box of the trajectory (trajectory.bin's shapes), posed by its body at t (poses
//           interpolated between frames), coloured per module, the head module marked;
//   trail   the centre of mass's path from the start to t (mass-weighted body positions of each frame);
//   goal    the goal from summary.json: a point with its reached radius, or a direction drawn from the start.
#pragma once

#include <cstddef>
#include <vector>

#include <glm/glm.hpp>

#include "sim_host/viz/run_data.hpp"

namespace vertebra::viz {

inline glm::vec3 to_glm(const sim::Vec3& v) {
  return {static_cast<float>(v.x), static_cast<float>(v.y), static_cast<float>(v.z)};
}

struct SceneBox {
  glm::mat4 model{1.0f};  // unit cube [-0.5, 0.5]^3 to world: pose x size
  glm::vec3 colour{0.8f};
};

struct Scene {
  double t = 0.0;
  std::vector<SceneBox> boxes;
  std::vector<glm::vec3> trail;
  GoalMark goal;
  glm::vec3 start{0.0f};        // the centre of mass at the first frame
  glm::vec3 com{0.0f};          // at t
  glm::vec3 bounds_min{0.0f}, bounds_max{0.0f};  // of the boxes at t
  float body_length = 0.6f;     // the robot's largest extent at the first frame (camera distances scale with it)
};

// Frames of a trajectory, with each frame's centre of mass, for building scenes at any time.
class SceneSource {
 public:
  SceneSource() = default;
  explicit SceneSource(RunData run);
  // After frames were appended to data().trajectory (the live view): extends the cached per-frame values.
  void refresh();
  RunData& data() { return run_; }
  const RunData& data() const { return run_; }
  bool empty() const { return !run_.trajectory || run_.trajectory->frames.empty(); }
  std::size_t frames() const { return empty() ? 0 : run_.trajectory->frames.size(); }
  double frame_time(std::size_t i) const { return run_.trajectory->frames[i].t; }
  double start_time() const { return empty() ? 0.0 : frame_time(0); }
  double end_time() const { return empty() ? 0.0 : frame_time(frames() - 1); }
  // The index of the last frame at or before t.
  std::size_t frame_at(double t) const;
  Scene at(double t) const;

 private:
  RunData run_;
  std::vector<glm::vec3> coms_;
  float body_length_ = 0.6f;
  bool measured_ = false;
};

}  // namespace vertebra::viz
