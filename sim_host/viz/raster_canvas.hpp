// Canvas rasterised into an Image: anti-aliased lines and discs (coverage from the distance to the shape), text
// in the 7 x 13 pixel font of font_data.hpp. Deterministic: the same drawing gives the same pixels.
#pragma once

#include "sim_host/viz/canvas.hpp"
#include "sim_host/viz/image.hpp"

namespace vertebra::viz {

class RasterCanvas final : public Canvas {
 public:
  RasterCanvas(int width, int height, Rgba background = {255, 255, 255, 255});
  int width() const override { return image_.width; }
  int height() const override { return image_.height; }
  void fill_rect(double x, double y, double w, double h, Rgba colour) override;
  void polyline(const std::vector<Point2>& points, double width, Rgba colour, bool dashed) override;
  void circle(Point2 centre, double radius, Rgba fill) override;
  void text(double x, double y, const std::string& text, Rgba colour, TextAnchor anchor, bool vertical,
            bool bold) override;
  const Image& image() const { return image_; }

 private:
  Image image_;
};

}  // namespace vertebra::viz
