#include "sim_host/viz/image_text.hpp"

#include "sim_host/viz/cairo_image.hpp"
#include "sim_host/viz/canvas.hpp"

namespace vertebra::viz {

void draw_label(Image& image, const std::string& text) {
  if (image.empty() || text.empty()) return;
  CairoSurface surface = to_cairo_surface(image);
  if (cairo_surface_status(surface.get()) != CAIRO_STATUS_SUCCESS) return;
  cairo_t* cr = cairo_create(surface.get());
  Canvas canvas(cr, image.width, image.height);
  const double w = canvas.text_width(text, true);
  canvas.fill_rect(6, 6, w + 12, Canvas::kFontSize + 10, {255, 255, 255, 200});
  canvas.text(12, 6 + Canvas::kFontSize + 2, text, {30, 30, 30, 255}, TextAnchor::kStart, false, true);
  cairo_destroy(cr);
  image = from_cairo_surface(surface.get());
}

}  // namespace vertebra::viz
