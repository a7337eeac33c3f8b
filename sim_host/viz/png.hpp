// PNG files through libpng: RGB (the alpha channel is dropped; every picture here is opaque), 8 bits, maximum
// compression, no time stamp, so the same image always gives the same bytes.
#pragma once

#include <string>

#include "sim_host/result.hpp"
#include "sim_host/viz/image.hpp"

namespace vertebra::viz {

// Writes `image`; an Error names the file.
sim::Result<void> write_png(const std::string& path, const Image& image);

// Reads an 8-bit RGB or RGBA PNG (others are converted); an Error names the file and says what is wrong.
sim::Result<Image> read_png(const std::string& path);

}  // namespace vertebra::viz
