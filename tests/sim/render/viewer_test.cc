// The headless viewer (screenshots, videos, hooks) and the window's errors.
#include "objik/sim/render/viewer.h"

#include <gtest/gtest.h>
#include <png.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "objik/sim/render/image_io.h"
#include "objik/sim/render/render_error.h"
#include "objik/sim/render/video.h"
#include "objik/sim/render/viewer_support.h"
#include "sim/mujoco_fixture.h"

namespace objik::sim {
namespace {

namespace fs = std::filesystem;

// A box falling onto a floor, with a grip site; timestep 1/600 s.
constexpr const char* kFallScene = R"(
<mujoco model="fall">
  <option timestep="0.0016666666666666668"/>
  <visual><quality shadowsize="256"/></visual>  <!-- fast contexts -->
  <worldbody>
    <light pos="0 0 3" dir="0 0 -1"/>
    <geom name="floor" type="plane" size="3 3 0.1" rgba="0.3 0.4 0.5 1"/>
    <body name="box" pos="0.3 0 1">
      <freejoint/>
      <geom type="box" size="0.1 0.1 0.1" rgba="1 0.2 0.1 1"/>
      <site name="grip_box" type="box" size="0.11 0.11 0.11"/>
    </body>
  </worldbody>
</mujoco>)";

// Unsets an environment variable for one scope.
class ScopedUnsetEnv {
 public:
  explicit ScopedUnsetEnv(const char* name) : name_(name) {
    if (const char* old = std::getenv(name)) {
      had_ = true;
      old_ = old;
    }
    unsetenv(name);
  }
  ~ScopedUnsetEnv() {
    if (had_) setenv(name_, old_.c_str(), 1);
  }

 private:
  const char* name_;
  bool had_ = false;
  std::string old_;
};

// Reads a PNG into RGB; false on failure.
bool ReadPng(const std::string& path, int* width, int* height,
             std::vector<uint8_t>* rgb) {
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&image, path.c_str())) return false;
  image.format = PNG_FORMAT_RGB;
  rgb->resize(PNG_IMAGE_SIZE(image));
  *width = static_cast<int>(image.width);
  *height = static_cast<int>(image.height);
  return png_image_finish_read(&image, nullptr, rgb->data(), 0, nullptr) != 0;
}

std::string TempFile(const std::string& name) {
  return (fs::path(::testing::TempDir()) / name).string();
}

class ViewerTest : public testing::MujocoTest {};

TEST_F(ViewerTest, HeadlessScreenshotOfTheTableSceneIsNotBlank) {
  if (!fs::exists(testing::SourcePath("scenes/table.xml"))) {
    GTEST_SKIP() << "scenes/table.xml does not exist yet";
  }
  Scene& scene = LoadFile("scenes/table.xml");
  // a 4096^2 shadow map costs ~0.3 s to allocate and render in software
  scene.model()->vis.quality.shadowsize = 1024;
  ScopedUnsetEnv no_display("DISPLAY");
  ViewerOptions options;
  options.headless = true;
  options.frames = 3;
  options.width = 320;
  options.height = 180;
  options.screenshot = TempFile("objik_viewer_table.png");
  fs::remove(options.screenshot);
  EXPECT_EQ(RunViewer(scene, options, {}), 0);
  int width = 0, height = 0;
  std::vector<uint8_t> rgb;
  ASSERT_TRUE(ReadPng(options.screenshot, &width, &height, &rgb));
  EXPECT_EQ(width, 320);
  EXPECT_EQ(height, 180);
  const ImageStats stats = ComputeImageStats(width, height, rgb);
  EXPECT_GT(stats.differ_fraction, 0.3);
  EXPECT_GT(stats.distinct_colors, 100);
  fs::remove(options.screenshot);
}

TEST_F(ViewerTest, HeadlessFramesAdvanceBySixtiethsOfASecondThroughTheHooks) {
  Scene& scene = Load(kFallScene);
  ScopedUnsetEnv no_display("DISPLAY");
  int steps = 0, decorations = 0;
  ViewerHooks hooks;
  hooks.step = [&] {
    ++steps;
    mj_step(scene.model(), scene.data());
  };
  hooks.decorate = [&](Decorations* decor) {
    ++decorations;
    EXPECT_EQ(decor->GeomCount(), 0);  // cleared before each frame
    DecorSphere target;
    target.p_W = {0.3, 0.3, 1.0};
    decor->spheres.push_back(target);
  };
  ViewerOptions options;
  options.headless = true;
  options.frames = 3;
  options.width = 96;
  options.height = 64;
  options.screenshot = TempFile("objik_viewer_fall.png");
  EXPECT_EQ(RunViewer(scene, options, hooks), 0);
  EXPECT_EQ(StepsPerFrame(scene.model()), 10);
  EXPECT_EQ(steps, 30);  // 600 Hz physics, 60 Hz frames
  EXPECT_EQ(decorations, 3);
  EXPECT_NEAR(scene.data()->time, 3.0 / kViewerFps, 1e-9);
  EXPECT_TRUE(fs::exists(options.screenshot));
  fs::remove(options.screenshot);
}

TEST_F(ViewerTest, HeadlessZeroFramesRendersTheInitialStateOnce) {
  Scene& scene = Load(kFallScene);
  ViewerOptions options;
  options.headless = true;
  options.width = 64;
  options.height = 48;
  options.screenshot = TempFile("objik_viewer_initial.png");
  EXPECT_EQ(RunViewer(scene, options, {}), 0);
  EXPECT_EQ(scene.data()->time, 0);
  EXPECT_TRUE(fs::exists(options.screenshot));
  fs::remove(options.screenshot);
}

TEST_F(ViewerTest, HeadlessRecordsAVideo) {
  if (!FfmpegAvailable()) GTEST_SKIP() << "ffmpeg is not on $PATH";
  Scene& scene = Load(kFallScene);
  ViewerOptions options;
  options.headless = true;
  options.frames = 4;
  options.width = 64;
  options.height = 48;
  options.record = TempFile("objik_viewer_fall.mp4");
  fs::remove(options.record);
  EXPECT_EQ(RunViewer(scene, options, {}), 0);
  ASSERT_TRUE(fs::exists(options.record));
  EXPECT_GT(fs::file_size(options.record), 500u);
  fs::remove(options.record);
}

TEST_F(ViewerTest, InteractiveWithoutADisplaySaysToUseHeadless) {
  Scene& scene = Load(kFallScene);
  ScopedUnsetEnv no_display("DISPLAY");
  ViewerOptions options;
  options.frames = 1;
  try {
    RunViewer(scene, options, {});
    FAIL() << "expected RenderError";
  } catch (const RenderError& e) {
    EXPECT_STREQ(e.what(), "cannot open a window: no DISPLAY; use --headless");
  }
}

TEST_F(ViewerTest, RejectsBadOptionsBeforeRendering) {
  Scene& scene = Load(kFallScene);
  ViewerOptions options;
  options.headless = true;
  options.width = -1;
  EXPECT_THROW(RunViewer(scene, options, {}), RenderError);
  options.width = 64;
  options.frames = -2;
  EXPECT_THROW(RunViewer(scene, options, {}), RenderError);
}

TEST_F(ViewerTest, ScreenshotErrorsNameTheFile) {
  Scene& scene = Load(kFallScene);
  ViewerOptions options;
  options.headless = true;
  options.width = 32;
  options.height = 32;
  options.screenshot = TempFile("objik_missing_dir/shot.png");
  try {
    RunViewer(scene, options, {});
    FAIL() << "expected RenderError";
  } catch (const RenderError& e) {
    EXPECT_NE(std::string(e.what()).find(options.screenshot), std::string::npos)
        << e.what();
  }
}

TEST_F(ViewerTest, FramesTrackRealTimeWhenTheTimestepDoesNotDivideThem) {
  Scene& scene = Load(R"(<mujoco><option timestep="0.002"/></mujoco>)");
  // 1/60 s = 8.33 steps of 2 ms: frames take 8 or 9 steps, 25 per 3 frames
  int total = 0;
  for (int frame = 1; frame <= 60; ++frame) {
    const int steps = StepsForFrame(scene.model(), frame);
    EXPECT_TRUE(steps == 8 || steps == 9) << frame;
    total += steps;
    if (frame % 3 == 0) {
      EXPECT_EQ(total, frame / 3 * 25);
    }
  }
  EXPECT_EQ(total, 500);  // one second
}

TEST_F(ViewerTest, DefaultHooksStepAndReset) {
  Scene& scene = Load(kFallScene);
  const ViewerHooks hooks = WithDefaultHooks(scene, {});
  hooks.step();
  EXPECT_GT(scene.data()->time, 0);
  hooks.reset();
  EXPECT_EQ(scene.data()->time, 0);
}

}  // namespace
}  // namespace objik::sim
