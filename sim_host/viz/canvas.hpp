// A 2-D drawing surface for the plots, drawn through cairo. The chart code (chart.hpp) draws a figure once
// through a Canvas; the same drawing goes to a PNG (cairo's image surface) and to an SVG (cairo's SVG
// surface), so the two files of a figure always agree. Coordinates are pixels (SVG user units), x to the right,
// y down, origin at the top left.
#pragma once

#include <string>
#include <vector>

#include "sim_host/viz/image.hpp"

using cairo_t = struct _cairo;  // cairo's own spelling of its context type, so this header needs no cairo.h

namespace vertebra::viz {

struct Point2 {
  double x = 0.0;
  double y = 0.0;
};

enum class TextAnchor { kStart, kMiddle, kEnd };

class Canvas {
 public:
  // Draws into `cr` (not owned), a surface `width` x `height` pixels.
  Canvas(cairo_t* cr, int width, int height);
  int width() const { return width_; }
  int height() const { return height_; }
  void fill_rect(double x, double y, double w, double h, Rgba colour);
  // An open polyline `width` pixels wide; `dashed` draws it in dashes.
  void polyline(const std::vector<Point2>& points, double width, Rgba colour, bool dashed = false);
  void line(Point2 a, Point2 b, double width, Rgba colour, bool dashed = false) { polyline({a, b}, width, colour, dashed); }
  void circle(Point2 centre, double radius, Rgba fill);
  // A closed polygon filled with `fill` (no outline).
  void fill_polygon(const std::vector<Point2>& points, Rgba fill);
  // Text whose baseline starts, centres or ends at (x, y); `vertical` turns it 90 degrees counterclockwise.
  void text(double x, double y, const std::string& text, Rgba colour, TextAnchor anchor = TextAnchor::kStart,
            bool vertical = false, bool bold = false);
  // The width in pixels `text` takes in the plots' font.
  double text_width(const std::string& text, bool bold = false);

  static constexpr double kFontSize = 12.0;  // pixels
  static constexpr const char* kFontFamily = "DejaVu Sans";  // fontconfig substitutes a sans font if it is absent

 private:
  void use_font(bool bold);
  void set_colour(Rgba c);
  cairo_t* cr_;
  int width_;
  int height_;
};

}  // namespace vertebra::viz
