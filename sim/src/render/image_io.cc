#include "objik/sim/render/image_io.h"

#include <png.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <unordered_set>

#include "objik/sim/render/render_error.h"

namespace objik::sim {
namespace {

constexpr size_t kPngErrorSize = 256;

void CheckSize(const char* what, int width, int height,
               const std::vector<uint8_t>& rgb) {
  if (width <= 0 || height <= 0 ||
      rgb.size() != 3 * static_cast<size_t>(width) * height) {
    throw RenderError(std::string(what) + ": image " + std::to_string(width) +
                      "x" + std::to_string(height) + " needs " +
                      std::to_string(3LL * width * height) +
                      " RGB bytes, got " + std::to_string(rgb.size()));
  }
}

void OnPngError(png_structp png, png_const_charp message) {
  auto* error = static_cast<char*>(png_get_error_ptr(png));
  std::snprintf(error, kPngErrorSize, "%s", message);
  png_longjmp(png, 1);
}

void OnPngWarning(png_structp, png_const_charp) {}

// Encodes the image into `file`. C-style on purpose: libpng reports errors
// with longjmp, which must not cross C++ objects. Returns false with `error`.
bool EncodePng(FILE* file, int width, int height, const uint8_t* rgb,
               char* error) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, error,
                                            OnPngError, OnPngWarning);
  if (!png) {
    std::snprintf(error, kPngErrorSize, "png_create_write_struct failed");
    return false;
  }
  png_infop info = png_create_info_struct(png);
  if (!info) {
    std::snprintf(error, kPngErrorSize, "out of memory");
    png_destroy_write_struct(&png, nullptr);
    return false;
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return false;
  }
  png_init_io(png, file);
  png_set_IHDR(png, info, width, height, 8, PNG_COLOR_TYPE_RGB,
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  png_set_compression_level(png, 3);  // fast; rendered frames compress well
  png_write_info(png, info);
  for (int y = 0; y < height; ++y) {
    png_write_row(png, rgb + 3 * static_cast<size_t>(width) * y);
  }
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return true;
}

}  // namespace

void WritePng(const std::string& path, int width, int height,
              const std::vector<uint8_t>& rgb) {
  CheckSize(("PNG '" + path + "'").c_str(), width, height, rgb);
  const std::string tmp = path + ".tmp." + std::to_string(getpid());
  FILE* file = std::fopen(tmp.c_str(), "wb");
  if (!file) {
    throw RenderError("cannot write PNG '" + path +
                      "': " + std::strerror(errno));
  }
  char error[kPngErrorSize] = "";
  bool ok = EncodePng(file, width, height, rgb.data(), error);
  if (std::fflush(file) != 0 || std::ferror(file)) {
    if (ok) std::snprintf(error, kPngErrorSize, "%s", std::strerror(errno));
    ok = false;
  }
  if (std::fclose(file) != 0 && ok) {
    std::snprintf(error, kPngErrorSize, "%s", std::strerror(errno));
    ok = false;
  }
  if (ok && std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::snprintf(error, kPngErrorSize, "rename from '%s': %s", tmp.c_str(),
                  std::strerror(errno));
    ok = false;
  }
  if (!ok) {
    std::remove(tmp.c_str());
    throw RenderError("cannot write PNG '" + path + "': " + error);
  }
}

void FlipRowsInPlace(int width, int height, std::vector<uint8_t>* rgb) {
  CheckSize("flip rows", width, height, *rgb);
  const size_t row = 3 * static_cast<size_t>(width);
  std::vector<uint8_t> tmp(row);
  for (int top = 0, bottom = height - 1; top < bottom; ++top, --bottom) {
    uint8_t* a = rgb->data() + top * row;
    uint8_t* b = rgb->data() + bottom * row;
    std::memcpy(tmp.data(), a, row);
    std::memcpy(a, b, row);
    std::memcpy(b, tmp.data(), row);
  }
}

ImageStats ComputeImageStats(int width, int height,
                             const std::vector<uint8_t>& rgb) {
  CheckSize("image stats", width, height, rgb);
  ImageStats stats;
  stats.pixels = width * height;
  std::unordered_set<uint32_t> colors;
  int differ = 0;
  double sum = 0, sum_sq = 0;
  for (int i = 0; i < stats.pixels; ++i) {
    const uint8_t* p = rgb.data() + 3 * static_cast<size_t>(i);
    if (p[0] != rgb[0] || p[1] != rgb[1] || p[2] != rgb[2]) ++differ;
    colors.insert(p[0] << 16 | p[1] << 8 | p[2]);
    for (int c = 0; c < 3; ++c) {
      sum += p[c];
      sum_sq += static_cast<double>(p[c]) * p[c];
    }
  }
  const double n = 3.0 * stats.pixels;
  const double mean = sum / n;
  stats.differ_fraction = static_cast<double>(differ) / stats.pixels;
  stats.stddev = std::sqrt(std::max(0.0, sum_sq / n - mean * mean));
  stats.distinct_colors = static_cast<int>(colors.size());
  return stats;
}

}  // namespace objik::sim
