// Flags that `vertebra render` and `vertebra view` share: the picture size as WIDTHxHEIGHT and the camera.
#pragma once

#include <string>

#include <CLI/CLI.hpp>

#include "sim_host/viz/camera.hpp"

namespace vertebra::sim::cli {

struct PictureSize {
  int width = 0;
  int height = 0;
};

// "960x540" -> {960, 540}; a CommandError names `flag` for anything else or a side outside [16, 8192].
PictureSize parse_picture_size(const std::string& text, const std::string& flag);

// follow|top|side (and orbit when `orbit` is allowed); a CommandError names `flag` otherwise.
viz::CameraMode parse_camera_flag(const std::string& text, const std::string& flag, bool orbit);

}  // namespace vertebra::sim::cli
