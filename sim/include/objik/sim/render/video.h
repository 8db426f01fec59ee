// Records RGB frames into a video file by piping them to ffmpeg.
#ifndef OBJIK_SIM_RENDER_VIDEO_H_
#define OBJIK_SIM_RENDER_VIDEO_H_

#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

namespace objik::sim {

// True when an executable `ffmpeg` is on $PATH.
bool FfmpegAvailable();

// Pipes raw frames to `ffmpeg -f rawvideo -pix_fmt rgb24 -s WxH -r FPS -i -
// -pix_fmt yuv420p -y FILE` (popen). ffmpeg writes a temporary file next to
// `path` (same extension, which picks the container) that Close() renames
// over `path` once ffmpeg succeeded; ffmpeg's messages go to a log file that
// error messages quote. Not copyable or movable.
class VideoRecorder {
 public:
  // Starts ffmpeg. Throws RenderError when ffmpeg is not on $PATH, width or
  // height is not positive and even (yuv420p), or fps <= 0.
  VideoRecorder(const std::string& path, int width, int height, int fps);
  // Calls Close() if needed, swallowing its errors; call Close() to see them.
  ~VideoRecorder();
  VideoRecorder(const VideoRecorder&) = delete;
  VideoRecorder& operator=(const VideoRecorder&) = delete;

  // Appends one frame: 3*width*height bytes, rows top-down. Throws
  // RenderError when the size is wrong or ffmpeg stopped reading.
  void AddFrame(const std::vector<uint8_t>& rgb);
  // Ends the stream and waits for ffmpeg. Throws RenderError (path, exit
  // status, ffmpeg's last message) when no frame was added or ffmpeg failed.
  // Idempotent.
  void Close();

  // Frames written so far.
  int frames() const { return frames_; }
  // The output file.
  const std::string& path() const { return path_; }

 private:
  std::string Fail(const std::string& what) const;

  std::string path_;
  std::string tmp_path_;
  std::string log_path_;
  int width_;
  int height_;
  int frames_ = 0;
  FILE* pipe_ = nullptr;
};

}  // namespace objik::sim

#endif  // OBJIK_SIM_RENDER_VIDEO_H_
