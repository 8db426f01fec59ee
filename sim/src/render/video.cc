#include "objik/sim/render/video.h"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "objik/sim/render/render_error.h"
#include "objik/sim/shell_quote.h"

namespace objik::sim {
namespace {


// Blocks SIGPIPE on this thread while writing to the pipe, so a dead ffmpeg
// turns into EPIPE instead of killing the process; consumes the signal.
class ScopedSigpipeBlock {
 public:
  ScopedSigpipeBlock() {
    sigemptyset(&pipe_set_);
    sigaddset(&pipe_set_, SIGPIPE);
    sigset_t pending;
    sigpending(&pending);
    was_pending_ = sigismember(&pending, SIGPIPE) == 1;
    pthread_sigmask(SIG_BLOCK, &pipe_set_, &old_mask_);
  }
  ~ScopedSigpipeBlock() {
    sigset_t pending;
    sigpending(&pending);
    if (!was_pending_ && sigismember(&pending, SIGPIPE) == 1) {
      const timespec zero = {0, 0};
      sigtimedwait(&pipe_set_, nullptr, &zero);
    }
    pthread_sigmask(SIG_SETMASK, &old_mask_, nullptr);
  }
  ScopedSigpipeBlock(const ScopedSigpipeBlock&) = delete;
  ScopedSigpipeBlock& operator=(const ScopedSigpipeBlock&) = delete;

 private:
  sigset_t pipe_set_;
  sigset_t old_mask_;
  bool was_pending_ = false;
};

// The last non-empty line of a log file, "" if none.
std::string LastLine(const std::string& path) {
  std::ifstream in(path);
  std::string line, last;
  while (std::getline(in, line)) {
    if (!line.empty()) last = line;
  }
  return last;
}

}  // namespace

bool FfmpegAvailable() {
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path ? path : "");
  std::string dir;
  while (std::getline(dirs, dir, ':')) {
    const std::string candidate = (dir.empty() ? "." : dir) + "/ffmpeg";
    if (access(candidate.c_str(), X_OK) == 0) return true;
  }
  return false;
}

VideoRecorder::VideoRecorder(const std::string& path, int width, int height,
                             int fps)
    : path_(path), width_(width), height_(height) {
  const std::string prefix = "cannot record video '" + path + "': ";
  if (width <= 0 || height <= 0 || width % 2 || height % 2) {
    throw RenderError(prefix + "size " + std::to_string(width) + "x" +
                      std::to_string(height) +
                      "; expected positive even width and height (yuv420p)");
  }
  if (fps <= 0) {
    throw RenderError(prefix + "fps " + std::to_string(fps) + "; expected > 0");
  }
  if (!FfmpegAvailable()) {
    throw RenderError(prefix + "ffmpeg not found on $PATH (install ffmpeg)");
  }
  const std::string pid = std::to_string(getpid());
  tmp_path_ =
      path + ".tmp." + pid + std::filesystem::path(path).extension().string();
  log_path_ = (std::filesystem::temp_directory_path() /
               ("objik_ffmpeg_" + pid + "_" +
                std::to_string(reinterpret_cast<uintptr_t>(this)) + ".log"))
                  .string();
  const std::string size = std::to_string(width) + "x" + std::to_string(height);
  const std::string command =
      "ffmpeg -hide_banner -loglevel error -f rawvideo -pix_fmt rgb24 -s " +
      size + " -r " + std::to_string(fps) + " -i - -pix_fmt yuv420p -y " +
      ShellQuote(tmp_path_) + " 2>" + ShellQuote(log_path_);
  pipe_ = popen(command.c_str(), "w");
  if (!pipe_) throw RenderError(prefix + "popen: " + std::strerror(errno));
}

VideoRecorder::~VideoRecorder() {
  try {
    Close();
  } catch (const RenderError&) {
    // destructors must not throw; Close() reports errors to callers who ask
  }
}

std::string VideoRecorder::Fail(const std::string& what) const {
  std::string message = "cannot record video '" + path_ + "': " + what;
  const std::string last = LastLine(log_path_);
  if (!last.empty()) message += "; ffmpeg: " + last;
  return message;
}

void VideoRecorder::AddFrame(const std::vector<uint8_t>& rgb) {
  if (!pipe_) throw RenderError(Fail("recorder is closed"));
  const size_t size = 3 * static_cast<size_t>(width_) * height_;
  if (rgb.size() != size) {
    throw RenderError(Fail("frame has " + std::to_string(rgb.size()) +
                           " bytes; expected " + std::to_string(size)));
  }
  ScopedSigpipeBlock block;
  const int fd = fileno(pipe_);
  size_t written = 0;
  while (written < size) {
    const ssize_t n = write(fd, rgb.data() + written, size - written);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const std::string reason = std::strerror(errno);
      throw RenderError(Fail("ffmpeg stopped reading frames (" + reason + ")"));
    }
    written += static_cast<size_t>(n);
  }
  ++frames_;
}

void VideoRecorder::Close() {
  if (!pipe_) return;
  int status;
  {
    ScopedSigpipeBlock block;
    status = pclose(pipe_);
  }
  pipe_ = nullptr;
  std::string error;
  if (status == -1) {
    error = std::string("waiting for ffmpeg: ") + std::strerror(errno);
  } else if (WIFEXITED(status) && WEXITSTATUS(status) == 127) {
    error = "ffmpeg could not be started (exit 127)";
  } else if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    error =
        WIFEXITED(status)
            ? "ffmpeg failed (exit " + std::to_string(WEXITSTATUS(status)) + ")"
            : "ffmpeg was killed by signal " + std::to_string(WTERMSIG(status));
  } else if (frames_ == 0) {
    error = "no frames were recorded";
  } else if (std::rename(tmp_path_.c_str(), path_.c_str()) != 0) {
    error = "rename from '" + tmp_path_ + "': " + std::strerror(errno);
  }
  if (!error.empty()) error = Fail(error);
  std::remove(tmp_path_.c_str());
  std::remove(log_path_.c_str());
  if (!error.empty()) throw RenderError(error);
}

}  // namespace objik::sim
