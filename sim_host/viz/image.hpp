// An RGBA8 image in memory, top row first: what the renderer reads back and the PNG writer and
// the video encoder take.
#pragma once

#include <cstdint>
#include <vector>

namespace vertebra::viz {

struct Rgba {
  std::uint8_t r = 0, g = 0, b = 0, a = 255;
  friend bool operator==(const Rgba&, const Rgba&) = default;
};

struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgba;  // width x height x 4 bytes, row 0 at the top

  Image() = default;
  Image(int w, int h, Rgba fill = {255, 255, 255, 255});
  bool empty() const { return width <= 0 || height <= 0; }
  Rgba at(int x, int y) const;
  void set(int x, int y, Rgba c);
};

// Images side by side, left to right, top-aligned, `gap` pixels of `background` between them.
Image side_by_side(const std::vector<Image>& images, int gap, Rgba background);

// The number of distinct colours in the image (to tell a drawn picture from a blank one).
std::size_t distinct_colours(const Image& image);

}  // namespace vertebra::viz
