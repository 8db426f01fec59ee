// Offscreen rendering under EGL (and OSMesa, in a child process).
#include "objik/sim/render/offscreen.h"

#include <dlfcn.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <vector>

#include "objik/sim/render/image_io.h"
#include "objik/sim/render/render_error.h"
#include "sim/mujoco_fixture.h"

namespace objik::sim {
namespace {

// A floor, a red box and a light: small enough to render in milliseconds.
constexpr const char* kBoxScene = R"(
<mujoco model="box">
  <visual>
    <global offwidth="64" offheight="48"/>
    <quality shadowsize="256"/>  <!-- MuJoCo's 4096 costs 0.2 s per context -->
  </visual>
  <worldbody>
    <light pos="0 0 3" dir="0 0 -1"/>
    <geom name="floor" type="plane" size="3 3 0.1" rgba="0.3 0.4 0.5 1"/>
    <geom name="box" type="box" pos="0.3 0 1" size="0.2 0.2 0.2"
          rgba="1 0.2 0.1 1"/>
  </worldbody>
</mujoco>)";

class OffscreenTest : public testing::MujocoTest {};

TEST_F(OffscreenTest, RendersANonBlankPictureOfTheScene) {
  Scene& scene = Load(kBoxScene);
  // larger than the model's 64x48 offscreen buffer: the renderer raises it
  OffscreenRenderer renderer(scene.model(), 160, 120);
  std::vector<uint8_t> rgb;
  renderer.Render(scene.data(), &rgb);
  ASSERT_EQ(rgb.size(), 3u * 160 * 120);
  const ImageStats stats = ComputeImageStats(160, 120, rgb);
  EXPECT_GT(stats.differ_fraction, 0.3) << renderer.gl().description();
  EXPECT_GT(stats.distinct_colors, 50);
  EXPECT_GT(stats.stddev, 10);
  // the caller's model is untouched
  EXPECT_EQ(scene.model()->vis.global.offwidth, 64);
}

TEST_F(OffscreenTest, FirstRowIsTheTopOfThePicture) {
  Scene& scene = Load(kBoxScene);
  OffscreenRenderer renderer(scene.model(), 64, 48);
  // looking down at the floor from above the horizon: sky on top, floor below
  renderer.SetCamera({{0, 0, 0}, 3.0, 90, -5});
  std::vector<uint8_t> rgb;
  renderer.Render(scene.data(), &rgb);
  const uint8_t* top = rgb.data();
  const uint8_t* bottom = rgb.data() + 3 * 64 * 47;
  // the floor is blue-grey (b > r); MuJoCo's default sky is black
  EXPECT_LT(top[0] + top[1] + top[2], 30);
  EXPECT_GT(bottom[2], bottom[0]);
}

TEST_F(OffscreenTest, CameraIsSettable) {
  Scene& scene = Load(kBoxScene);
  OffscreenRenderer renderer(scene.model(), 64, 48);
  std::vector<uint8_t> front, back;
  renderer.Render(scene.data(), &front);
  renderer.camera().azimuth += 180;
  renderer.Render(scene.data(), &back);
  EXPECT_NE(front, back);
  // the same camera renders the same picture
  renderer.camera().azimuth -= 180;
  std::vector<uint8_t> again;
  renderer.Render(scene.data(), &again);
  EXPECT_EQ(front, again);
}

TEST_F(OffscreenTest, TwoRenderersTakeTurnsWithoutDisturbingEachOther) {
  Scene& scene = Load(kBoxScene);
  OffscreenRenderer first(scene.model(), 64, 48);
  std::vector<uint8_t> alone;
  first.Render(scene.data(), &alone);
  OffscreenRenderer second(scene.model(), 32, 24);
  std::vector<uint8_t> small, again;
  second.Render(scene.data(), &small);
  first.Render(scene.data(), &again);
  EXPECT_EQ(small.size(), 3u * 32 * 24);
  EXPECT_EQ(alone, again);
}

TEST_F(OffscreenTest, FastRenderingDropsShadowsAndReflections) {
  Scene& scene = Load(kBoxScene);
  OffscreenRenderer renderer(scene.model(), 64, 48);
  std::vector<uint8_t> full, fast;
  renderer.Render(scene.data(), &full);
  UseFastRendering(&renderer.scene());
  renderer.Render(scene.data(), &fast);
  EXPECT_FALSE(renderer.scene().flags[mjRND_SHADOW]);
  EXPECT_NE(full, fast);  // the box's shadow is gone
  EXPECT_GT(ComputeImageStats(64, 48, fast).differ_fraction, 0.3);
}

TEST_F(OffscreenTest, OddWidthsKeepRowsAligned) {
  Scene& scene = Load(kBoxScene);
  OffscreenRenderer renderer(scene.model(), 33, 17);
  std::vector<uint8_t> rgb;
  renderer.Render(scene.data(), &rgb);
  EXPECT_EQ(rgb.size(), 3u * 33 * 17);
  EXPECT_GT(ComputeImageStats(33, 17, rgb).distinct_colors, 3);
}

TEST_F(OffscreenTest, RejectsANonPositiveSize) {
  Scene& scene = Load(kBoxScene);
  try {
    OffscreenRenderer renderer(scene.model(), 0, 10);
    FAIL() << "expected RenderError";
  } catch (const RenderError& e) {
    EXPECT_NE(std::string(e.what()).find("0x10"), std::string::npos)
        << e.what();
  }
}

TEST_F(OffscreenTest, DefaultCameraLooksAtTheTableFromTheFrontRight) {
  const mjvCamera camera = MakeFreeCamera(CameraPose{});
  EXPECT_EQ(camera.type, mjCAMERA_FREE);
  EXPECT_DOUBLE_EQ(camera.lookat[0], 0.3);
  EXPECT_DOUBLE_EQ(camera.lookat[2], 1.0);
  EXPECT_DOUBLE_EQ(camera.distance, 2.8);
  EXPECT_DOUBLE_EQ(camera.azimuth, 150);
  EXPECT_DOUBLE_EQ(camera.elevation, -20);
}

// Renders the box scene with a forced backend; exits 0 when the picture is
// not blank and the backend is the forced one.
void RenderWithBackendAndExit(const char* backend, GlBackend expected) {
  setenv(kGlBackendEnv, backend, 1);
  try {
    Scene scene = Scene::FromString(kBoxScene);
    OffscreenRenderer renderer(scene.model(), 64, 48);
    std::vector<uint8_t> rgb;
    renderer.Render(scene.data(), &rgb);
    const ImageStats stats = ComputeImageStats(64, 48, rgb);
    std::fprintf(stderr, "%s: differ %.2f\n",
                 renderer.gl().description().c_str(), stats.differ_fraction);
    std::exit(renderer.gl().backend() == expected && stats.differ_fraction > 0.3
                  ? 0
                  : 1);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    std::exit(2);
  }
}

// The backend is fixed per process (EGL here, for the other tests), so
// OSMesa runs in a fresh child.
TEST(OffscreenDeathTest, RendersWithOsMesa) {
  if (dlsym(RTLD_DEFAULT, "eglGetProcAddress")) {
    // e.g. sanitizer builds, which link without --as-needed (gl_context.h)
    GTEST_SKIP() << "libEGL is linked into this test binary, so MuJoCo "
                    "would load GL functions through EGL under OSMesa";
  }
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_EXIT(RenderWithBackendAndExit("osmesa", GlBackend::kOsMesa),
              ::testing::ExitedWithCode(0), "OSMesa: ");
}

TEST(OffscreenDeathTest, RejectsAnUnknownForcedBackend) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_EXIT(RenderWithBackendAndExit("vulkan", GlBackend::kEgl),
              ::testing::ExitedWithCode(2),
              "OBJIK_OFFSCREEN_GL='vulkan'; expected 'egl' or 'osmesa'");
}

}  // namespace
}  // namespace objik::sim
