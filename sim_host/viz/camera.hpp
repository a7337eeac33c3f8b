// Where the picture is taken from. Every mode looks at the scene's centre of mass except orbit, which circles a
// fixed point (the middle of the path so far) under the mouse's control:
//   follow  behind and above the robot at a fixed world bearing (yaw, pitch and distance adjustable)
//   top     straight down onto the robot
//   side    level from the robot's right (-y), tracking it
//   orbit   around a fixed centre; drag to turn, scroll to zoom
#pragma once

#include <optional>
#include <string>

#include <glm/glm.hpp>

#include "sim_host/viz/scene.hpp"

namespace vertebra::viz {

enum class CameraMode { kFollow, kTop, kSide, kOrbit };

std::optional<CameraMode> parse_camera_mode(const std::string& text);
const char* to_string(CameraMode mode);

struct CameraState {
  CameraMode mode = CameraMode::kFollow;
  float yaw = -1.1f;          // rad, the camera's bearing from the target, counterclockwise from +x
  float pitch = 0.55f;        // rad above the horizon
  float zoom = 1.0f;          // distance multiplier
  glm::vec3 orbit_centre{0.0f};
};

struct CameraMatrices {
  glm::mat4 view{1.0f};
  glm::mat4 projection{1.0f};
  glm::vec3 eye{0.0f};
};

CameraMatrices camera_matrices(const CameraState& camera, const Scene& scene, float aspect);

}  // namespace vertebra::viz
