#include "sim_host/viz/chart.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>

#include <cairo-svg.h>
#include <cairo.h>

namespace vertebra::viz {
namespace {

constexpr int kFigureTitle = 28;
constexpr double kLeft = 70, kRight = 18, kTop = 24, kBottom = 38;
constexpr Rgba kInk{40, 40, 40, 255};
constexpr Rgba kGrid{225, 225, 225, 255};
constexpr Rgba kFrame{150, 150, 150, 255};

std::string tick_label(double v, double step) {
  int decimals = 0;
  while (decimals < 6 && std::fabs(step * std::pow(10.0, decimals) - std::round(step * std::pow(10.0, decimals))) > 1e-6) {
    ++decimals;
  }
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, std::fabs(v) < step * 1e-9 ? 0.0 : v);
  return buffer;
}

struct Range {
  double lo = 0.0, hi = 1.0;
};

Range data_range(const Panel& p, bool x_axis) {
  double lo = INFINITY, hi = -INFINITY;
  for (const Series& s : p.series) {
    for (double v : x_axis ? s.x : s.y) {
      if (!std::isfinite(v)) continue;
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  }
  for (const Band& b : p.bands) {
    for (const std::vector<double>* values : x_axis ? std::vector{&b.x} : std::vector{&b.lo, &b.hi}) {
      for (double v : *values) {
        if (!std::isfinite(v)) continue;
        lo = std::min(lo, v);
        hi = std::max(hi, v);
      }
    }
  }
  for (const Marker& m : p.markers) {
    lo = std::min(lo, x_axis ? m.x : m.y);
    hi = std::max(hi, x_axis ? m.x : m.y);
  }
  if (!std::isfinite(lo)) return {0.0, 1.0};
  const std::optional<double>& fixed_lo = x_axis ? p.x_min : p.y_min;
  const std::optional<double>& fixed_hi = x_axis ? p.x_max : p.y_max;
  if (fixed_lo) lo = *fixed_lo;
  if (fixed_hi) hi = *fixed_hi;
  if (hi - lo < 1e-9) {
    lo -= 0.5;
    hi += 0.5;
  } else if (!x_axis || p.equal_aspect) {
    const double margin = (hi - lo) * 0.05;
    if (!fixed_lo) lo -= margin;
    if (!fixed_hi) hi += margin;
  }
  return {lo, hi};
}

void draw_panel(const Panel& p, Canvas& c, double x0, double y0, double w, double h) {
  const double px = x0 + kLeft, py = y0 + kTop;
  const double pw = w - kLeft - kRight, ph = h - kTop - kBottom;
  Range xr = data_range(p, true), yr = data_range(p, false);
  if (p.equal_aspect) {
    // Same metres per pixel on both axes: widen the tighter one about its centre.
    const double sx = (xr.hi - xr.lo) / pw, sy = (yr.hi - yr.lo) / ph;
    if (sx > sy) {
      const double mid = (yr.lo + yr.hi) / 2.0, half = sx * ph / 2.0;
      yr = {mid - half, mid + half};
    } else {
      const double mid = (xr.lo + xr.hi) / 2.0, half = sy * pw / 2.0;
      xr = {mid - half, mid + half};
    }
  }
  const auto X = [&](double v) { return px + (v - xr.lo) / (xr.hi - xr.lo) * pw; };
  const auto Y = [&](double v) { return py + ph - (v - yr.lo) / (yr.hi - yr.lo) * ph; };

  c.text(px, y0 + 16, p.title, kInk, TextAnchor::kStart, false, true);
  const std::vector<double> xt = nice_ticks(xr.lo, xr.hi, std::max(2, static_cast<int>(pw / 90)));
  const std::vector<double> yt = nice_ticks(yr.lo, yr.hi, std::max(2, static_cast<int>(ph / 45)));
  const double xstep = xt.size() > 1 ? xt[1] - xt[0] : 1.0, ystep = yt.size() > 1 ? yt[1] - yt[0] : 1.0;
  for (double v : xt) {
    c.line({X(v), py}, {X(v), py + ph}, 1.0, kGrid);
    c.text(X(v), py + ph + 15, tick_label(v, xstep), kInk, TextAnchor::kMiddle);
  }
  for (double v : yt) {
    c.line({px, Y(v)}, {px + pw, Y(v)}, 1.0, kGrid);
    c.text(px - 6, Y(v) + 4, tick_label(v, ystep), kInk, TextAnchor::kEnd);
  }
  if (yr.lo < 0.0 && yr.hi > 0.0 && !p.equal_aspect) c.line({px, Y(0.0)}, {px + pw, Y(0.0)}, 1.0, kFrame);
  c.polyline({{px, py}, {px + pw, py}, {px + pw, py + ph}, {px, py + ph}, {px, py}}, 1.0, kFrame);
  c.text(px + pw / 2.0, py + ph + 32, p.x_label, kInk, TextAnchor::kMiddle);
  c.text(x0 + 14, py + ph / 2.0, p.y_label, kInk, TextAnchor::kMiddle, true);

  // Bands under the series, their ends clamped into the plot area.
  for (const Band& b : p.bands) {
    std::vector<Point2> outline;
    const auto clamp_x = [&](double v) { return X(std::clamp(v, xr.lo, xr.hi)); };
    const auto clamp_y = [&](double v) { return Y(std::clamp(v, yr.lo, yr.hi)); };
    const std::size_t n = std::min({b.x.size(), b.lo.size(), b.hi.size()});
    for (std::size_t i = 0; i < n; ++i) outline.push_back({clamp_x(b.x[i]), clamp_y(b.hi[i])});
    for (std::size_t i = n; i-- > 0;) outline.push_back({clamp_x(b.x[i]), clamp_y(b.lo[i])});
    c.fill_polygon(outline, b.colour);
  }
  // Series clipped to the plot area by dropping points outside it (a fixed axis end cuts the line there).
  for (const Series& s : p.series) {
    std::vector<Point2> run;
    const auto flush = [&] {
      if (run.size() >= 2) c.polyline(run, s.width, s.colour, s.dashed);
      run.clear();
    };
    for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
      const bool inside = std::isfinite(s.x[i]) && std::isfinite(s.y[i]) && s.y[i] >= yr.lo - 1e-12 &&
                          s.y[i] <= yr.hi + 1e-12 && s.x[i] >= xr.lo - 1e-12 && s.x[i] <= xr.hi + 1e-12;
      if (!inside) {
        flush();
        continue;
      }
      run.push_back({X(s.x[i]), Y(s.y[i])});
    }
    flush();
  }
  for (const Marker& m : p.markers) {
    c.circle({X(m.x), Y(m.y)}, m.radius, m.colour);
    if (!m.label.empty()) c.text(X(m.x) + m.radius + 4, Y(m.y) + 4, m.label, kInk);
  }

  // Legend: inside the plot, in a corner.
  std::vector<const Series*> listed;
  double longest = 0.0;
  for (const Series& s : p.series) {
    if (s.label.empty()) continue;
    listed.push_back(&s);
    longest = std::max(longest, c.text_width(s.label));
  }
  if (!listed.empty()) {
    const double lw = longest + 40, lh = 16.0 * static_cast<double>(listed.size()) + 6;
    // The inside corner that hides the fewest data points: top right, bottom right, top left, bottom left.
    const Point2 corners[] = {{px + pw - lw - 6, py + 6}, {px + pw - lw - 6, py + ph - lh - 6},
                              {px + 6, py + 6}, {px + 6, py + ph - lh - 6}};
    std::size_t best = 0, fewest = SIZE_MAX;
    for (std::size_t k = 0; k < 4; ++k) {
      std::size_t hidden = 0;
      for (const Series& s : p.series) {
        for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
          const double x = X(s.x[i]), y = Y(s.y[i]);
          if (x >= corners[k].x && x <= corners[k].x + lw && y >= corners[k].y && y <= corners[k].y + lh) ++hidden;
        }
      }
      if (hidden < fewest) {
        fewest = hidden;
        best = k;
      }
    }
    const double lx = corners[best].x, ly = corners[best].y;
    c.fill_rect(lx, ly, lw, lh, {255, 255, 255, 220});
    for (std::size_t i = 0; i < listed.size(); ++i) {
      const double yy = ly + 11 + 16.0 * static_cast<double>(i);
      c.line({lx + 6, yy}, {lx + 28, yy}, std::max(2.0, listed[i]->width), listed[i]->colour, listed[i]->dashed);
      c.text(lx + 34, yy + 4, listed[i]->label, kInk);
    }
  }
}

}  // namespace

std::vector<double> nice_ticks(double lo, double hi, int target) {
  std::vector<double> ticks;
  if (!(hi > lo) || !std::isfinite(lo) || !std::isfinite(hi)) return ticks;
  const double raw = (hi - lo) / std::max(1, target);
  const double power = std::pow(10.0, std::floor(std::log10(raw)));
  double step = power;
  for (double m : {1.0, 2.0, 5.0, 10.0}) {
    step = m * power;
    if (step >= raw) break;
  }
  for (double v = std::ceil(lo / step - 1e-9) * step; v <= hi + step * 1e-9; v += step) {
    ticks.push_back(std::fabs(v) < step * 1e-9 ? 0.0 : v);
  }
  return ticks;
}

Rgba palette(std::size_t index) {
  static constexpr Rgba kColours[] = {{0, 114, 178, 255},  {213, 94, 0, 255},   {0, 158, 115, 255},
                                      {204, 121, 167, 255}, {230, 159, 0, 255}, {86, 180, 233, 255},
                                      {100, 100, 100, 255}, {240, 228, 66, 255}};
  return kColours[index % (sizeof kColours / sizeof kColours[0])];
}

std::pair<int, int> figure_size(const Figure& figure) {
  int height = figure.title.empty() ? 0 : kFigureTitle;
  for (const Panel& p : figure.panels) height += p.height;
  return {figure.width, std::max(height, 1)};
}

void draw(const Figure& figure, Canvas& canvas) {
  canvas.fill_rect(0, 0, canvas.width(), canvas.height(), {255, 255, 255, 255});
  double y = 0.0;
  if (!figure.title.empty()) {
    canvas.text(canvas.width() / 2.0, 19, figure.title, kInk, TextAnchor::kMiddle, false, true);
    y = kFigureTitle;
  }
  for (const Panel& p : figure.panels) {
    draw_panel(p, canvas, 0.0, y, figure.width, p.height);
    y += p.height;
  }
}

namespace {

// Draws `figure` on `surface` and finishes it; an Error names `path`.
sim::Result<void> draw_on(cairo_surface_t* surface, const Figure& figure, const std::string& path) {
  cairo_t* cr = cairo_create(surface);
  Canvas canvas(cr, figure_size(figure).first, figure_size(figure).second);
  draw(figure, canvas);
  const cairo_status_t drawn = cairo_status(cr);
  cairo_destroy(cr);
  if (drawn != CAIRO_STATUS_SUCCESS) return sim::Error{path + ": drawing failed: " + cairo_status_to_string(drawn)};
  return {};
}

}  // namespace

sim::Result<void> save_figure(const Figure& figure, const std::string& stem) {
  const auto [w, h] = figure_size(figure);
  const std::string png = stem + ".png", svg = stem + ".svg";
  cairo_surface_t* image = cairo_image_surface_create(CAIRO_FORMAT_RGB24, w, h);
  auto drawn = draw_on(image, figure, png);
  const cairo_status_t written = drawn ? cairo_surface_write_to_png(image, png.c_str()) : CAIRO_STATUS_SUCCESS;
  cairo_surface_destroy(image);
  if (!drawn) return drawn;
  if (written != CAIRO_STATUS_SUCCESS) return sim::Error{png + ": cannot write the file: " + cairo_status_to_string(written)};

  // The SVG surface writes as it goes and reports a file it could not open only through its status.
  cairo_surface_t* vector = cairo_svg_surface_create(svg.c_str(), w, h);
  if (const cairo_status_t opened = cairo_surface_status(vector); opened != CAIRO_STATUS_SUCCESS) {
    cairo_surface_destroy(vector);
    return sim::Error{svg + ": cannot write the file: " + cairo_status_to_string(opened)};
  }
  drawn = draw_on(vector, figure, svg);
  cairo_surface_finish(vector);
  const cairo_status_t finished = cairo_surface_status(vector);
  cairo_surface_destroy(vector);
  if (!drawn) return drawn;
  if (finished != CAIRO_STATUS_SUCCESS) return sim::Error{svg + ": cannot write the file: " + cairo_status_to_string(finished)};
  return {};
}

}  // namespace vertebra::viz
