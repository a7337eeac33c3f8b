// Text on a rendered frame (the simulated time on each picture of a strip), in the plots' font.
#pragma once

#include <string>

#include "sim_host/viz/image.hpp"

namespace vertebra::viz {

// Writes `text` in dark ink on a translucent white box in the image's top left corner.
void draw_label(Image& image, const std::string& text);

}  // namespace vertebra::viz
