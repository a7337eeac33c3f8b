#include "sim_host/viz/cairo_image.hpp"

#include <cstdint>

namespace vertebra::viz {
namespace {

std::uint32_t to_word(const std::uint8_t* p) {
  const std::uint32_t a = p[3];
  const auto pre = [a](std::uint32_t c) { return (c * a + 127) / 255; };
  return a << 24 | pre(p[0]) << 16 | pre(p[1]) << 8 | pre(p[2]);
}

void from_word(std::uint32_t word, std::uint8_t* p) {
  const std::uint32_t a = word >> 24;
  const auto straight = [a](std::uint32_t c) { return a == 0 ? 0u : (c * 255 + a / 2) / a; };
  p[0] = static_cast<std::uint8_t>(straight(word >> 16 & 0xff));
  p[1] = static_cast<std::uint8_t>(straight(word >> 8 & 0xff));
  p[2] = static_cast<std::uint8_t>(straight(word & 0xff));
  p[3] = static_cast<std::uint8_t>(a);
}

std::size_t offset(int x, int y, int width) {
  return (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)) * 4;
}

}  // namespace

CairoSurface to_cairo_surface(const Image& image) {
  CairoSurface surface(cairo_image_surface_create(CAIRO_FORMAT_ARGB32, image.width, image.height));
  if (cairo_surface_status(surface.get()) != CAIRO_STATUS_SUCCESS) return surface;
  cairo_surface_flush(surface.get());
  unsigned char* data = cairo_image_surface_get_data(surface.get());
  const int stride = cairo_image_surface_get_stride(surface.get());
  for (int y = 0; y < image.height; ++y) {
    auto* row = reinterpret_cast<std::uint32_t*>(data + static_cast<std::ptrdiff_t>(y) * stride);
    for (int x = 0; x < image.width; ++x) row[x] = to_word(image.rgba.data() + offset(x, y, image.width));
  }
  cairo_surface_mark_dirty(surface.get());
  return surface;
}

Image from_cairo_surface(cairo_surface_t* surface) {
  const int w = cairo_image_surface_get_width(surface), h = cairo_image_surface_get_height(surface);
  CairoSurface argb;
  if (cairo_image_surface_get_format(surface) != CAIRO_FORMAT_ARGB32) {
    // Convert by painting it onto an ARGB32 surface.
    argb.reset(cairo_image_surface_create(CAIRO_FORMAT_ARGB32, w, h));
    cairo_t* cr = cairo_create(argb.get());
    cairo_set_source_surface(cr, surface, 0, 0);
    cairo_set_operator(cr, CAIRO_OPERATOR_SOURCE);
    cairo_paint(cr);
    cairo_destroy(cr);
    surface = argb.get();
  }
  cairo_surface_flush(surface);
  Image image(w, h);
  const unsigned char* data = cairo_image_surface_get_data(surface);
  const int stride = cairo_image_surface_get_stride(surface);
  for (int y = 0; y < h; ++y) {
    const auto* row = reinterpret_cast<const std::uint32_t*>(data + static_cast<std::ptrdiff_t>(y) * stride);
    for (int x = 0; x < w; ++x) from_word(row[x], image.rgba.data() + offset(x, y, w));
  }
  return image;
}

}  // namespace vertebra::viz
