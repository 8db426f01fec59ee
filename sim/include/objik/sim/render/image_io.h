// PNG output and simple image statistics for packed RGB images.
#ifndef OBJIK_SIM_RENDER_IMAGE_IO_H_
#define OBJIK_SIM_RENDER_IMAGE_IO_H_

#include <cstdint>
#include <string>
#include <vector>

namespace objik::sim {

// Writes a width x height 8-bit RGB image (rows top-down, 3*w*h bytes) as a
// PNG. Atomic: writes "<path>.tmp.<pid>" in the same directory, then renames
// it over `path`, so readers never see a partial file. Throws RenderError
// naming the path when the size does not match or the file cannot be
// written; no temporary file is left behind.
void WritePng(const std::string& path, int width, int height,
              const std::vector<uint8_t>& rgb);

// Reverses the row order of a packed RGB image (3*width*height bytes), e.g.
// OpenGL's bottom-up rows into top-down ones.
void FlipRowsInPlace(int width, int height, std::vector<uint8_t>* rgb);

// Statistics that tell a rendered picture from a blank one.
struct ImageStats {
  int pixels = 0;              // width * height
  double differ_fraction = 0;  // pixels whose RGB differs from pixel 0
  double stddev = 0;           // of all channel values, in [0, 127.5]
  int distinct_colors = 0;     // distinct RGB triples
};

// Computes ImageStats of a packed RGB image (3*width*height bytes). Throws
// RenderError when the size does not match.
ImageStats ComputeImageStats(int width, int height,
                             const std::vector<uint8_t>& rgb);

}  // namespace objik::sim

#endif  // OBJIK_SIM_RENDER_IMAGE_IO_H_
