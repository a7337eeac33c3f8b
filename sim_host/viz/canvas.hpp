// A 2-D drawing surface for the plots. The chart code (chart.hpp) draws once through this interface; SvgCanvas
// writes the drawing as SVG, RasterCanvas rasterises it into an Image for a PNG. Coordinates are pixels, x to
// the right, y down, origin at the top left.
#pragma once

#include <string>
#include <vector>

#include "sim_host/viz/image.hpp"

namespace vertebra::viz {

struct Point2 {
  double x = 0.0;
  double y = 0.0;
};

enum class TextAnchor { kStart, kMiddle, kEnd };

class Canvas {
 public:
  virtual ~Canvas() = default;
  virtual int width() const = 0;
  virtual int height() const = 0;
  virtual void fill_rect(double x, double y, double w, double h, Rgba colour) = 0;
  // An open polyline `width` pixels wide; `dashed` draws it in dashes.
  virtual void polyline(const std::vector<Point2>& points, double width, Rgba colour, bool dashed = false) = 0;
  virtual void circle(Point2 centre, double radius, Rgba fill) = 0;
  // Text whose baseline starts, centres or ends at (x, y); `vertical` turns it 90 degrees counterclockwise.
  virtual void text(double x, double y, const std::string& text, Rgba colour, TextAnchor anchor = TextAnchor::kStart,
                    bool vertical = false, bool bold = false) = 0;
  // The width in pixels `text` takes (both canvases measure with the raster font's metrics).
  static double text_width(const std::string& text);
  static constexpr double kTextHeight = 13.0;
  static constexpr double kTextAscent = 10.0;

  void line(Point2 a, Point2 b, double width, Rgba colour, bool dashed = false) { polyline({a, b}, width, colour, dashed); }
};

}  // namespace vertebra::viz
