#include "sim_host/cli/view_flags.hpp"

#include <cstdio>

#include "sim_host/cli/app.hpp"

namespace vertebra::sim::cli {

PictureSize parse_picture_size(const std::string& text, const std::string& flag) {
  PictureSize size;
  char x = 0, extra = 0;
  if (std::sscanf(text.c_str(), "%d%c%d%c", &size.width, &x, &size.height, &extra) != 3 || (x != 'x' && x != 'X')) {
    throw CommandError(flag + " " + text + ": expected WIDTHxHEIGHT in pixels, e.g. 960x540");
  }
  if (size.width < 16 || size.height < 16 || size.width > 8192 || size.height > 8192) {
    throw CommandError(flag + " " + text + ": each side must be 16 to 8192 pixels");
  }
  return size;
}

viz::CameraMode parse_camera_flag(const std::string& text, const std::string& flag, bool orbit) {
  const auto mode = viz::parse_camera_mode(text);
  if (!mode || (*mode == viz::CameraMode::kOrbit && !orbit)) {
    throw CommandError(flag + " " + text + ": expected follow, top or side" + (orbit ? " or orbit" : ""));
  }
  return *mode;
}

}  // namespace vertebra::sim::cli
