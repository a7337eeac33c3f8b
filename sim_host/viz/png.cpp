#include "sim_host/viz/png.hpp"

#include <png.h>

#include <cerrno>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <vector>

namespace vertebra::viz {
namespace {

struct File {
  std::FILE* f = nullptr;
  ~File() {
    if (f != nullptr) std::fclose(f);
  }
};

// libpng reports errors by longjmp; the message is kept here for the Error.
struct PngErrors {
  char message[200] = "";
};

void on_error(png_structp png, png_const_charp message) {
  auto* errors = static_cast<PngErrors*>(png_get_error_ptr(png));
  if (errors != nullptr) std::snprintf(errors->message, sizeof errors->message, "%s", message);
  png_longjmp(png, 1);
}

void on_warning(png_structp, png_const_charp) {}

}  // namespace

sim::Result<void> write_png(const std::string& path, const Image& image) {
  if (image.empty()) return sim::Error{path + ": nothing to write (empty image)"};
  File file{std::fopen(path.c_str(), "wb")};
  if (file.f == nullptr) return sim::Error{path + ": cannot create the file: " + std::strerror(errno)};
  PngErrors errors;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &errors, on_error, on_warning);
  if (png == nullptr) return sim::Error{path + ": libpng could not start"};
  png_infop info = png_create_info_struct(png);
  std::vector<std::uint8_t> row(static_cast<std::size_t>(image.width) * 3);
  if (info == nullptr || setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return sim::Error{path + ": cannot write the PNG: " + errors.message};
  }
  png_init_io(png, file.f);
  png_set_compression_level(png, 9);
  png_set_IHDR(png, info, static_cast<png_uint_32>(image.width), static_cast<png_uint_32>(image.height), 8,
               PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  for (int y = 0; y < image.height; ++y) {
    const std::uint8_t* src = image.rgba.data() + static_cast<std::size_t>(y) * static_cast<std::size_t>(image.width) * 4;
    for (int x = 0; x < image.width; ++x) {
      std::memcpy(row.data() + static_cast<std::size_t>(x) * 3, src + static_cast<std::size_t>(x) * 4, 3);
    }
    png_write_row(png, row.data());
  }
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  if (std::fflush(file.f) != 0 || std::ferror(file.f) != 0) return sim::Error{path + ": write error"};
  return {};
}

sim::Result<Image> read_png(const std::string& path) {
  File file{std::fopen(path.c_str(), "rb")};
  if (file.f == nullptr) return sim::Error{path + ": cannot open the file: " + std::strerror(errno)};
  unsigned char signature[8] = {};
  if (std::fread(signature, 1, sizeof signature, file.f) != sizeof signature || png_sig_cmp(signature, 0, 8) != 0) {
    return sim::Error{path + ": not a PNG file"};
  }
  PngErrors errors;
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &errors, on_error, on_warning);
  if (png == nullptr) return sim::Error{path + ": libpng could not start"};
  png_infop info = png_create_info_struct(png);
  Image image;
  if (info == nullptr || setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    return sim::Error{path + ": corrupt PNG: " + errors.message};
  }
  png_init_io(png, file.f);
  png_set_sig_bytes(png, 8);
  png_read_info(png, info);
  png_set_expand(png);
  png_set_strip_16(png);
  png_set_gray_to_rgb(png);
  png_set_filler(png, 0xFF, PNG_FILLER_AFTER);
  png_read_update_info(png, info);
  image.width = static_cast<int>(png_get_image_width(png, info));
  image.height = static_cast<int>(png_get_image_height(png, info));
  image.rgba.resize(static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height) * 4);
  std::vector<png_bytep> rows(static_cast<std::size_t>(image.height));
  for (int y = 0; y < image.height; ++y) {
    rows[static_cast<std::size_t>(y)] =
        image.rgba.data() + static_cast<std::size_t>(y) * static_cast<std::size_t>(image.width) * 4;
  }
  png_read_image(png, rows.data());
  png_read_end(png, nullptr);
  png_destroy_read_struct(&png, &info, nullptr);
  return image;
}

}  // namespace vertebra::viz
