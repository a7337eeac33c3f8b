// Images to and from cairo's image surfaces (one native-endian 32-bit word a pixel, premultiplied alpha), for
// the PNG files and for text drawn onto rendered frames.
#pragma once

#include <memory>

#include <cairo.h>

#include "sim_host/viz/image.hpp"

namespace vertebra::viz {

struct CairoSurfaceDeleter {
  void operator()(cairo_surface_t* s) const { cairo_surface_destroy(s); }
};
using CairoSurface = std::unique_ptr<cairo_surface_t, CairoSurfaceDeleter>;

// A new ARGB32 surface holding `image` (check cairo_surface_status for an allocation failure).
CairoSurface to_cairo_surface(const Image& image);

// Any image surface (ARGB32, RGB24, A8, ...) as an Image.
Image from_cairo_surface(cairo_surface_t* surface);

}  // namespace vertebra::viz
