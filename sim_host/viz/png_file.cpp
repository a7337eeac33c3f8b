#include "sim_host/viz/png_file.hpp"

#include "sim_host/viz/cairo_image.hpp"

namespace vertebra::viz {

sim::Result<void> write_png(const std::string& path, const Image& image) {
  if (image.empty()) return sim::Error{path + ": nothing to write (an empty image)"};
  CairoSurface surface = to_cairo_surface(image);
  if (const cairo_status_t made = cairo_surface_status(surface.get()); made != CAIRO_STATUS_SUCCESS) {
    return sim::Error{path + ": cannot make a " + std::to_string(image.width) + " x " + std::to_string(image.height) +
                      " image: " + cairo_status_to_string(made)};
  }
  const cairo_status_t status = cairo_surface_write_to_png(surface.get(), path.c_str());
  if (status != CAIRO_STATUS_SUCCESS) return sim::Error{path + ": cannot write the PNG: " + cairo_status_to_string(status)};
  return {};
}

sim::Result<Image> read_png(const std::string& path) {
  CairoSurface surface(cairo_image_surface_create_from_png(path.c_str()));
  const cairo_status_t status = cairo_surface_status(surface.get());
  if (status == CAIRO_STATUS_FILE_NOT_FOUND) return sim::Error{path + ": no such file"};
  if (status != CAIRO_STATUS_SUCCESS) return sim::Error{path + ": not a readable PNG: " + cairo_status_to_string(status)};
  return from_cairo_surface(surface.get());
}

}  // namespace vertebra::viz
