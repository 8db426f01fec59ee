// Video recording through ffmpeg.
#include "objik/sim/render/video.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "objik/sim/render/render_error.h"

namespace objik::sim {
namespace {

namespace fs = std::filesystem;

fs::path TempPath(const std::string& name) {
  return fs::path(::testing::TempDir()) / name;
}

// A frame whose colour changes with `i`.
std::vector<uint8_t> Frame(int width, int height, int i) {
  std::vector<uint8_t> rgb(3 * width * height);
  for (size_t k = 0; k < rgb.size(); ++k) {
    rgb[k] = static_cast<uint8_t>((k / 3 % width) * 4 + i * 20 + k % 3 * 60);
  }
  return rgb;
}

// Sets an environment variable for one scope.
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const char* value) : name_(name) {
    const char* old = std::getenv(name);
    had_ = old != nullptr;
    if (had_) old_ = old;
    setenv(name, value, 1);
  }
  ~ScopedEnv() {
    if (had_) {
      setenv(name_, old_.c_str(), 1);
    } else {
      unsetenv(name_);
    }
  }

 private:
  const char* name_;
  bool had_ = false;
  std::string old_;
};

TEST(VideoRecorder, WritesANonEmptyMp4) {
  if (!FfmpegAvailable()) GTEST_SKIP() << "ffmpeg is not on $PATH";
  const fs::path path = TempPath("objik_video_test.mp4");
  fs::remove(path);
  VideoRecorder video(path.string(), 64, 48, 60);
  for (int i = 0; i < 6; ++i) video.AddFrame(Frame(64, 48, i));
  EXPECT_EQ(video.frames(), 6);
  video.Close();
  ASSERT_TRUE(fs::exists(path));
  EXPECT_GT(fs::file_size(path), 500u);
  // no temporary file is left next to it
  for (const auto& entry : fs::directory_iterator(path.parent_path())) {
    EXPECT_EQ(entry.path().string().find(path.string() + ".tmp"),
              std::string::npos)
        << entry.path();
  }
  fs::remove(path);
}

TEST(VideoRecorder, RejectsOddSizesAndBadFrames) {
  EXPECT_THROW(VideoRecorder(TempPath("odd.mp4").string(), 63, 48, 60),
               RenderError);
  EXPECT_THROW(VideoRecorder(TempPath("fps.mp4").string(), 64, 48, 0),
               RenderError);
  if (!FfmpegAvailable()) GTEST_SKIP() << "ffmpeg is not on $PATH";
  VideoRecorder video(TempPath("bad_frame.mp4").string(), 64, 48, 60);
  EXPECT_THROW(video.AddFrame(std::vector<uint8_t>(10)), RenderError);
}

TEST(VideoRecorder, ReportsFfmpegFailuresWithThePath) {
  if (!FfmpegAvailable()) GTEST_SKIP() << "ffmpeg is not on $PATH";
  const std::string path = TempPath("no_such_dir/clip.mp4").string();
  VideoRecorder video(path, 64, 48, 60);
  try {
    // ffmpeg exits once it fails to open the output; writes may fail first
    for (int i = 0; i < 3; ++i) video.AddFrame(Frame(64, 48, i));
    video.Close();
    FAIL() << "expected RenderError";
  } catch (const RenderError& e) {
    EXPECT_NE(std::string(e.what()).find("'" + path + "'"), std::string::npos)
        << e.what();
  }
}

TEST(VideoRecorder, SaysWhenFfmpegIsMissing) {
  const fs::path empty = TempPath("objik_empty_path");
  fs::create_directories(empty);
  ScopedEnv path("PATH", empty.c_str());
  EXPECT_FALSE(FfmpegAvailable());
  try {
    VideoRecorder video(TempPath("missing.mp4").string(), 64, 48, 60);
    FAIL() << "expected RenderError";
  } catch (const RenderError& e) {
    EXPECT_NE(std::string(e.what()).find("ffmpeg not found"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace objik::sim
