// PNG files of Images (rendered frames, strips) through cairo's PNG reader and writer, which the plots use too.
#pragma once

#include <string>

#include "sim_host/result.hpp"
#include "sim_host/viz/image.hpp"

namespace vertebra::viz {

// Writes `image` as an 8-bit RGBA PNG; an Error names the file.
sim::Result<void> write_png(const std::string& path, const Image& image);

// Reads a PNG into RGBA (straight, not premultiplied alpha); an Error names the file and says what is wrong.
sim::Result<Image> read_png(const std::string& path);

}  // namespace vertebra::viz
