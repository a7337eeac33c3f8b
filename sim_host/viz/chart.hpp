// Line charts: a figure of panels stacked top to bottom, each with its own axes, series, markers and legend.
// draw() lays a figure out on any Canvas, so the PNG and the SVG of a figure are the same drawing.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "sim_host/result.hpp"
#include "sim_host/viz/canvas.hpp"

namespace vertebra::viz {

struct Series {
  std::string label;  // "" keeps it out of the legend
  std::vector<double> x, y;
  Rgba colour{31, 119, 180, 255};
  double width = 1.5;
  bool dashed = false;
};

// A filled band between two curves over the same x (a spread: quartiles, say), drawn under the series.
struct Band {
  std::vector<double> x, lo, hi;
  Rgba colour{31, 119, 180, 60};
};

struct Marker {
  std::string label;  // drawn beside the marker
  double x = 0.0, y = 0.0;
  Rgba colour{0, 0, 0, 255};
  double radius = 4.0;
};

struct Panel {
  std::string title;
  std::string x_label;
  std::string y_label;
  std::vector<Series> series;
  std::vector<Band> bands;
  std::vector<Marker> markers;
  bool equal_aspect = false;        // one metre is as long across as up (a path seen from above)
  std::optional<double> y_min, y_max, x_min, x_max;  // fixed ends of an axis (otherwise from the data)
  int height = 240;                 // pixels, axes and labels included
};

struct Figure {
  std::string title;
  int width = 900;
  std::vector<Panel> panels;
};

// Pixels the figure needs: {width, height}.
std::pair<int, int> figure_size(const Figure& figure);

void draw(const Figure& figure, Canvas& canvas);

// Writes `stem`.png and `stem`.svg; an Error names the file.
sim::Result<void> save_figure(const Figure& figure, const std::string& stem);

// Tick values for an axis from lo to hi: steps of 1, 2 or 5 times a power of ten, about `target` of them.
std::vector<double> nice_ticks(double lo, double hi, int target = 5);

// The series' colours, in order (a colour-blind-safe palette).
Rgba palette(std::size_t index);

}  // namespace vertebra::viz
