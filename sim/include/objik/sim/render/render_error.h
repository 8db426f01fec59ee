// The exception type of the rendering layer (offscreen GL, images, video).
#ifndef OBJIK_SIM_RENDER_RENDER_ERROR_H_
#define OBJIK_SIM_RENDER_RENDER_ERROR_H_

#include <stdexcept>

namespace objik::sim {

// A rendering set-up or output problem: no OpenGL, no window, a file that
// cannot be written, ffmpeg missing or failing. The message says what failed
// and, where there is one, names the file.
class RenderError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace objik::sim

#endif  // OBJIK_SIM_RENDER_RENDER_ERROR_H_
