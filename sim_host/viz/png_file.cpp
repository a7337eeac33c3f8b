#include "sim_host/viz/png_file.hpp"

#include <cairo.h>

#include <cstdint>
#include <cstring>
#include <memory>

namespace vertebra::viz {
namespace {

struct SurfaceDeleter {
  void operator()(cairo_surface_t* s) const { cairo_surface_destroy(s); }
};
using Surface = std::unique_ptr<cairo_surface_t, SurfaceDeleter>;

// cairo's ARGB32 pixel is one native-endian 32-bit word with premultiplied alpha.
std::uint32_t to_cairo(const std::uint8_t* p) {
  const std::uint32_t a = p[3];
  const auto pre = [a](std::uint32_t c) { return (c * a + 127) / 255; };
  return a << 24 | pre(p[0]) << 16 | pre(p[1]) << 8 | pre(p[2]);
}

void from_cairo(std::uint32_t word, std::uint8_t* p) {
  const std::uint32_t a = word >> 24;
  const auto straight = [a](std::uint32_t c) { return a == 0 ? 0u : (c * 255 + a / 2) / a; };
  p[0] = static_cast<std::uint8_t>(straight(word >> 16 & 0xff));
  p[1] = static_cast<std::uint8_t>(straight(word >> 8 & 0xff));
  p[2] = static_cast<std::uint8_t>(straight(word & 0xff));
  p[3] = static_cast<std::uint8_t>(a);
}

}  // namespace

sim::Result<void> write_png(const std::string& path, const Image& image) {
  if (image.empty()) return sim::Error{path + ": nothing to write (an empty image)"};
  Surface surface(cairo_image_surface_create(CAIRO_FORMAT_ARGB32, image.width, image.height));
  if (cairo_surface_status(surface.get()) != CAIRO_STATUS_SUCCESS) {
    return sim::Error{path + ": cannot make a " + std::to_string(image.width) + " x " + std::to_string(image.height) +
                      " image: " + cairo_status_to_string(cairo_surface_status(surface.get()))};
  }
  cairo_surface_flush(surface.get());
  unsigned char* data = cairo_image_surface_get_data(surface.get());
  const int stride = cairo_image_surface_get_stride(surface.get());
  for (int y = 0; y < image.height; ++y) {
    auto* row = reinterpret_cast<std::uint32_t*>(data + static_cast<std::ptrdiff_t>(y) * stride);
    const std::uint8_t* src = image.rgba.data() + static_cast<std::size_t>(y) * static_cast<std::size_t>(image.width) * 4;
    for (int x = 0; x < image.width; ++x) row[x] = to_cairo(src + static_cast<std::size_t>(x) * 4);
  }
  cairo_surface_mark_dirty(surface.get());
  const cairo_status_t status = cairo_surface_write_to_png(surface.get(), path.c_str());
  if (status != CAIRO_STATUS_SUCCESS) return sim::Error{path + ": cannot write the PNG: " + cairo_status_to_string(status)};
  return {};
}

sim::Result<Image> read_png(const std::string& path) {
  Surface surface(cairo_image_surface_create_from_png(path.c_str()));
  const cairo_status_t status = cairo_surface_status(surface.get());
  if (status == CAIRO_STATUS_FILE_NOT_FOUND) return sim::Error{path + ": no such file"};
  if (status != CAIRO_STATUS_SUCCESS) return sim::Error{path + ": not a readable PNG: " + cairo_status_to_string(status)};
  // Whatever the PNG held (grey, RGB, palette), convert it to ARGB32 by painting it onto such a surface.
  const int w = cairo_image_surface_get_width(surface.get()), h = cairo_image_surface_get_height(surface.get());
  Surface argb(cairo_image_surface_create(CAIRO_FORMAT_ARGB32, w, h));
  cairo_t* cr = cairo_create(argb.get());
  cairo_set_source_surface(cr, surface.get(), 0, 0);
  cairo_set_operator(cr, CAIRO_OPERATOR_SOURCE);
  cairo_paint(cr);
  cairo_destroy(cr);
  cairo_surface_flush(argb.get());
  Image image(w, h);
  const unsigned char* data = cairo_image_surface_get_data(argb.get());
  const int stride = cairo_image_surface_get_stride(argb.get());
  for (int y = 0; y < h; ++y) {
    const auto* row = reinterpret_cast<const std::uint32_t*>(data + static_cast<std::ptrdiff_t>(y) * stride);
    for (int x = 0; x < w; ++x) {
      from_cairo(row[x], image.rgba.data() + (static_cast<std::size_t>(y) * static_cast<std::size_t>(w) + static_cast<std::size_t>(x)) * 4);
    }
  }
  return image;
}

}  // namespace vertebra::viz
