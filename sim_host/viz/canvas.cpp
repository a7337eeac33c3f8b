#include "sim_host/viz/canvas.hpp"

#include <cairo.h>

#include <numbers>

namespace vertebra::viz {

Canvas::Canvas(cairo_t* cr, int width, int height) : cr_(cr), width_(width), height_(height) {
  cairo_set_line_join(cr_, CAIRO_LINE_JOIN_ROUND);
  cairo_set_line_cap(cr_, CAIRO_LINE_CAP_ROUND);
}

void Canvas::set_colour(Rgba c) { cairo_set_source_rgba(cr_, c.r / 255.0, c.g / 255.0, c.b / 255.0, c.a / 255.0); }

void Canvas::use_font(bool bold) {
  cairo_select_font_face(cr_, kFontFamily, CAIRO_FONT_SLANT_NORMAL, bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr_, kFontSize);
}

void Canvas::fill_rect(double x, double y, double w, double h, Rgba colour) {
  set_colour(colour);
  cairo_rectangle(cr_, x, y, w, h);
  cairo_fill(cr_);
}

void Canvas::polyline(const std::vector<Point2>& points, double width, Rgba colour, bool dashed) {
  if (points.size() < 2) return;
  set_colour(colour);
  cairo_set_line_width(cr_, width);
  const double dashes[] = {6.0, 4.0};
  cairo_set_dash(cr_, dashes, dashed ? 2 : 0, 0.0);
  cairo_move_to(cr_, points[0].x, points[0].y);
  for (std::size_t i = 1; i < points.size(); ++i) cairo_line_to(cr_, points[i].x, points[i].y);
  cairo_stroke(cr_);
  cairo_set_dash(cr_, nullptr, 0, 0.0);
}

void Canvas::fill_polygon(const std::vector<Point2>& points, Rgba fill) {
  if (points.size() < 3) return;
  set_colour(fill);
  cairo_move_to(cr_, points[0].x, points[0].y);
  for (std::size_t i = 1; i < points.size(); ++i) cairo_line_to(cr_, points[i].x, points[i].y);
  cairo_close_path(cr_);
  cairo_fill(cr_);
}

void Canvas::circle(Point2 centre, double radius, Rgba fill) {
  set_colour(fill);
  cairo_new_sub_path(cr_);
  cairo_arc(cr_, centre.x, centre.y, radius, 0.0, 2.0 * std::numbers::pi);
  cairo_fill(cr_);
}

void Canvas::text(double x, double y, const std::string& text, Rgba colour, TextAnchor anchor, bool vertical, bool bold) {
  if (text.empty()) return;
  use_font(bold);
  cairo_text_extents_t extents;
  cairo_text_extents(cr_, text.c_str(), &extents);
  const double shift = anchor == TextAnchor::kStart ? 0.0 : anchor == TextAnchor::kMiddle ? extents.x_advance / 2.0
                                                                                           : extents.x_advance;
  cairo_save(cr_);
  cairo_translate(cr_, x, y);
  if (vertical) cairo_rotate(cr_, -std::numbers::pi / 2.0);
  set_colour(colour);
  cairo_move_to(cr_, -shift, 0.0);
  cairo_show_text(cr_, text.c_str());
  cairo_restore(cr_);
}

double Canvas::text_width(const std::string& text, bool bold) {
  use_font(bold);
  cairo_text_extents_t extents;
  cairo_text_extents(cr_, text.c_str(), &extents);
  return extents.x_advance;
}

}  // namespace vertebra::viz
