// Canvas as SVG 1.1 text (numbers with 2 decimals, so the same drawing gives the same file).
#pragma once

#include <string>

#include "sim_host/result.hpp"
#include "sim_host/viz/canvas.hpp"

namespace vertebra::viz {

class SvgCanvas final : public Canvas {
 public:
  SvgCanvas(int width, int height);
  int width() const override { return width_; }
  int height() const override { return height_; }
  void fill_rect(double x, double y, double w, double h, Rgba colour) override;
  void polyline(const std::vector<Point2>& points, double width, Rgba colour, bool dashed) override;
  void circle(Point2 centre, double radius, Rgba fill) override;
  void text(double x, double y, const std::string& text, Rgba colour, TextAnchor anchor, bool vertical,
            bool bold) override;
  // The whole document.
  std::string document() const;
  sim::Result<void> save(const std::string& path) const;

 private:
  int width_;
  int height_;
  std::string body_;
};

}  // namespace vertebra::viz
