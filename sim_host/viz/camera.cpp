#include "sim_host/viz/camera.hpp"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

namespace vertebra::viz {

std::optional<CameraMode> parse_camera_mode(const std::string& text) {
  if (text == "follow") return CameraMode::kFollow;
  if (text == "top") return CameraMode::kTop;
  if (text == "side") return CameraMode::kSide;
  if (text == "orbit") return CameraMode::kOrbit;
  return std::nullopt;
}

const char* to_string(CameraMode mode) {
  switch (mode) {
    case CameraMode::kFollow: return "follow";
    case CameraMode::kTop: return "top";
    case CameraMode::kSide: return "side";
    case CameraMode::kOrbit: return "orbit";
  }
  return "follow";
}

CameraMatrices camera_matrices(const CameraState& camera, const Scene& scene, float aspect) {
  constexpr float kFov = glm::radians(40.0f);
  const float base = std::max(scene.body_length, 0.2f) * 2.0f * camera.zoom;
  glm::vec3 target = scene.com;
  target.z = std::max(0.0f, scene.com.z * 0.5f);
  glm::vec3 eye;
  glm::vec3 up(0.0f, 0.0f, 1.0f);
  switch (camera.mode) {
    case CameraMode::kTop:
      eye = target + glm::vec3(0.0f, 0.0f, base * 1.3f);
      up = glm::vec3(0.0f, 1.0f, 0.0f);
      break;
    case CameraMode::kSide:
      eye = target + glm::vec3(0.0f, -base * 1.2f, base * 0.12f);
      break;
    case CameraMode::kOrbit:
      target = camera.orbit_centre;
      [[fallthrough]];
    case CameraMode::kFollow: {
      const float pitch = std::clamp(camera.pitch, 0.05f, 1.55f);
      eye = target + base * glm::vec3(std::cos(pitch) * std::cos(camera.yaw), std::cos(pitch) * std::sin(camera.yaw),
                                      std::sin(pitch));
      break;
    }
  }
  CameraMatrices m;
  m.eye = eye;
  m.view = glm::lookAt(eye, target, up);
  const float distance = glm::length(eye - target);
  m.projection = glm::perspective(kFov, std::max(aspect, 0.01f), std::max(0.005f, distance * 0.02f), distance * 40.0f);
  return m;
}

}  // namespace vertebra::viz
