#include "sim_host/viz/svg_canvas.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>

namespace vertebra::viz {
namespace {

std::string num(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.2f", v);
  std::string s = buffer;
  // 12.50 -> 12.5, 3.00 -> 3
  while (!s.empty() && s.back() == '0') s.pop_back();
  if (!s.empty() && s.back() == '.') s.pop_back();
  return s == "-0" ? "0" : s;
}

std::string colour(Rgba c) {
  char buffer[16];
  std::snprintf(buffer, sizeof buffer, "#%02x%02x%02x", c.r, c.g, c.b);
  return buffer;
}

std::string opacity(const char* attribute, Rgba c) {
  if (c.a == 255) return "";
  return std::string(" ") + attribute + "=\"" + num(c.a / 255.0) + "\"";
}

std::string escape(const std::string& text) {
  std::string out;
  for (char ch : text) {
    switch (ch) {
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '&': out += "&amp;"; break;
      case '"': out += "&quot;"; break;
      default: out += ch;
    }
  }
  return out;
}

}  // namespace

SvgCanvas::SvgCanvas(int width, int height) : width_(width), height_(height) {}

void SvgCanvas::fill_rect(double x, double y, double w, double h, Rgba c) {
  body_ += "<rect x=\"" + num(x) + "\" y=\"" + num(y) + "\" width=\"" + num(w) + "\" height=\"" + num(h) +
           "\" fill=\"" + colour(c) + "\"" + opacity("fill-opacity", c) + "/>\n";
}

void SvgCanvas::polyline(const std::vector<Point2>& points, double width, Rgba c, bool dashed) {
  if (points.size() < 2) return;
  body_ += "<polyline fill=\"none\" stroke=\"" + colour(c) + "\" stroke-width=\"" + num(width) +
           "\" stroke-linejoin=\"round\" stroke-linecap=\"round\"" + opacity("stroke-opacity", c) +
           (dashed ? " stroke-dasharray=\"6 4\"" : "") + " points=\"";
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (i > 0) body_ += ' ';
    body_ += num(points[i].x) + "," + num(points[i].y);
  }
  body_ += "\"/>\n";
}

void SvgCanvas::circle(Point2 centre, double radius, Rgba c) {
  body_ += "<circle cx=\"" + num(centre.x) + "\" cy=\"" + num(centre.y) + "\" r=\"" + num(radius) + "\" fill=\"" +
           colour(c) + "\"" + opacity("fill-opacity", c) + "/>\n";
}

void SvgCanvas::text(double x, double y, const std::string& text, Rgba c, TextAnchor anchor, bool vertical, bool bold) {
  const char* a = anchor == TextAnchor::kStart ? "start" : anchor == TextAnchor::kMiddle ? "middle" : "end";
  body_ += "<text x=\"" + num(x) + "\" y=\"" + num(y) + "\" fill=\"" + colour(c) + "\" text-anchor=\"" + a + "\"" +
           (bold ? " font-weight=\"bold\"" : "") +
           (vertical ? " transform=\"rotate(-90 " + num(x) + " " + num(y) + ")\"" : "") + ">" + escape(text) +
           "</text>\n";
}

std::string SvgCanvas::document() const {
  return "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
         "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"" +
         std::to_string(width_) + "\" height=\"" + std::to_string(height_) + "\" viewBox=\"0 0 " +
         std::to_string(width_) + " " + std::to_string(height_) +
         "\" font-family=\"DejaVu Sans Mono, monospace\" font-size=\"11\">\n" + body_ + "</svg>\n";
}

sim::Result<void> SvgCanvas::save(const std::string& path) const {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (f == nullptr) return sim::Error{path + ": cannot create the file: " + std::strerror(errno)};
  const std::string doc = document();
  const bool ok = std::fwrite(doc.data(), 1, doc.size(), f) == doc.size();
  if (std::fclose(f) != 0 || !ok) return sim::Error{path + ": write error"};
  return {};
}

}  // namespace vertebra::viz
