#include "sim_host/viz/raster_canvas.hpp"

#include <algorithm>
#include <cmath>

#include "sim_host/viz/font_data.hpp"

namespace vertebra::viz {
namespace {

double segment_distance(Point2 p, Point2 a, Point2 b) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double len2 = dx * dx + dy * dy;
  double t = len2 > 0.0 ? ((p.x - a.x) * dx + (p.y - a.y) * dy) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return std::hypot(p.x - (a.x + t * dx), p.y - (a.y + t * dy));
}

// The dashes of a polyline: runs of kOn pixels every kOn + kOff along its length.
std::vector<std::vector<Point2>> dashes(const std::vector<Point2>& points) {
  constexpr double kOn = 6.0, kOff = 4.0;
  std::vector<std::vector<Point2>> out;
  double phase = 0.0;  // distance into the current on+off period
  std::vector<Point2> current{points.front()};
  for (std::size_t i = 1; i < points.size(); ++i) {
    Point2 a = points[i - 1];
    const Point2 b = points[i];
    double left = std::hypot(b.x - a.x, b.y - a.y);
    while (left > 0.0) {
      const bool on = phase < kOn;
      const double step = std::min(left, on ? kOn - phase : kOn + kOff - phase);
      const double f = step / left;
      const Point2 next{a.x + (b.x - a.x) * f, a.y + (b.y - a.y) * f};
      if (on) current.push_back(next);
      phase += step;
      left -= step;
      a = next;
      if (phase >= kOn && on) {
        if (current.size() >= 2) out.push_back(current);
        current.clear();
      }
      if (phase >= kOn + kOff) {
        phase = 0.0;
        current = {a};
      }
    }
  }
  if (current.size() >= 2) out.push_back(current);
  return out;
}

}  // namespace

double Canvas::text_width(const std::string& text) { return static_cast<double>(text.size()) * font::kCellWidth; }

RasterCanvas::RasterCanvas(int width, int height, Rgba background) : image_(width, height, background) {}

void RasterCanvas::fill_rect(double x, double y, double w, double h, Rgba colour) {
  const int x0 = static_cast<int>(std::lround(x)), y0 = static_cast<int>(std::lround(y));
  const int x1 = static_cast<int>(std::lround(x + w)), y1 = static_cast<int>(std::lround(y + h));
  for (int py = std::max(0, y0); py < std::min(image_.height, y1); ++py) {
    for (int px = std::max(0, x0); px < std::min(image_.width, x1); ++px) image_.blend(px, py, colour, 1.0f);
  }
}

void RasterCanvas::polyline(const std::vector<Point2>& points, double width, Rgba colour, bool dashed) {
  if (points.size() < 2) return;
  if (dashed) {
    for (const auto& dash : dashes(points)) polyline(dash, width, colour, false);
    return;
  }
  // Coverage over the polyline's bounding box, then one blend, so joints are not drawn twice.
  const double pad = width / 2.0 + 1.0;
  double minx = points[0].x, maxx = minx, miny = points[0].y, maxy = miny;
  for (const Point2& p : points) {
    minx = std::min(minx, p.x);
    maxx = std::max(maxx, p.x);
    miny = std::min(miny, p.y);
    maxy = std::max(maxy, p.y);
  }
  const int bx0 = std::max(0, static_cast<int>(std::floor(minx - pad)));
  const int by0 = std::max(0, static_cast<int>(std::floor(miny - pad)));
  const int bx1 = std::min(image_.width - 1, static_cast<int>(std::ceil(maxx + pad)));
  const int by1 = std::min(image_.height - 1, static_cast<int>(std::ceil(maxy + pad)));
  if (bx1 < bx0 || by1 < by0) return;
  const int bw = bx1 - bx0 + 1;
  std::vector<float> cover(static_cast<std::size_t>(bw) * static_cast<std::size_t>(by1 - by0 + 1), 0.0f);
  const double half = std::max(width, 0.5) / 2.0;
  for (std::size_t i = 1; i < points.size(); ++i) {
    const Point2 a = points[i - 1], b = points[i];
    const int sx0 = std::max(bx0, static_cast<int>(std::floor(std::min(a.x, b.x) - pad)));
    const int sx1 = std::min(bx1, static_cast<int>(std::ceil(std::max(a.x, b.x) + pad)));
    const int sy0 = std::max(by0, static_cast<int>(std::floor(std::min(a.y, b.y) - pad)));
    const int sy1 = std::min(by1, static_cast<int>(std::ceil(std::max(a.y, b.y) + pad)));
    for (int y = sy0; y <= sy1; ++y) {
      for (int x = sx0; x <= sx1; ++x) {
        const double d = segment_distance({x + 0.5, y + 0.5}, a, b);
        const auto c = static_cast<float>(std::clamp(half + 0.5 - d, 0.0, 1.0));
        float& slot = cover[static_cast<std::size_t>(y - by0) * static_cast<std::size_t>(bw) +
                            static_cast<std::size_t>(x - bx0)];
        slot = std::max(slot, c);
      }
    }
  }
  for (int y = by0; y <= by1; ++y) {
    for (int x = bx0; x <= bx1; ++x) {
      const float c =
          cover[static_cast<std::size_t>(y - by0) * static_cast<std::size_t>(bw) + static_cast<std::size_t>(x - bx0)];
      if (c > 0.0f) image_.blend(x, y, colour, c);
    }
  }
}

void RasterCanvas::circle(Point2 centre, double radius, Rgba fill) {
  const int x0 = static_cast<int>(std::floor(centre.x - radius - 1)), x1 = static_cast<int>(std::ceil(centre.x + radius + 1));
  const int y0 = static_cast<int>(std::floor(centre.y - radius - 1)), y1 = static_cast<int>(std::ceil(centre.y + radius + 1));
  for (int y = y0; y <= y1; ++y) {
    for (int x = x0; x <= x1; ++x) {
      const double d = std::hypot(x + 0.5 - centre.x, y + 0.5 - centre.y);
      const double c = std::clamp(radius + 0.5 - d, 0.0, 1.0);
      if (c > 0.0) image_.blend(x, y, fill, static_cast<float>(c));
    }
  }
}

void RasterCanvas::text(double x, double y, const std::string& text, Rgba colour, TextAnchor anchor, bool vertical,
                        bool bold) {
  const double w = text_width(text);
  const double shift = anchor == TextAnchor::kStart ? 0.0 : anchor == TextAnchor::kMiddle ? w / 2.0 : w;
  const int ox = static_cast<int>(std::lround(x)), oy = static_cast<int>(std::lround(y));
  const int start = -static_cast<int>(std::lround(shift));
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char ch = text[i] >= font::kFirst && text[i] <= font::kLast ? text[i] : '?';
    const auto& glyph = font::kGlyphs[static_cast<std::size_t>(ch - font::kFirst)];
    for (int row = 0; row < font::kCellHeight; ++row) {
      for (int col = 0; col < font::kCellWidth + 1; ++col) {
        if ((glyph[static_cast<std::size_t>(row)] >> col & 1) == 0) continue;
        // (u, v): along the text from the anchor, and down from the baseline.
        const int u = start + static_cast<int>(i) * font::kCellWidth + col;
        const int v = row - font::kAscent;
        for (int b = 0; b <= (bold ? 1 : 0); ++b) {
          if (vertical) {
            image_.blend(ox + v, oy - u - b, colour, 1.0f);
          } else {
            image_.blend(ox + u + b, oy + v, colour, 1.0f);
          }
        }
      }
    }
  }
}

}  // namespace vertebra::viz
