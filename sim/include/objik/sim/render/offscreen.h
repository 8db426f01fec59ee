// Renders a MuJoCo scene into an RGB buffer with no window and no display.
#ifndef OBJIK_SIM_RENDER_OFFSCREEN_H_
#define OBJIK_SIM_RENDER_OFFSCREEN_H_

#include <mujoco/mujoco.h>

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "objik/sim/render/gl_context.h"

namespace objik::sim {

// A free camera (mjCAMERA_FREE) pose. The default looks at the humanoid and
// the table from the front-right, slightly above.
struct CameraPose {
  std::array<double, 3> lookat = {0.3, 0.0, 1.0};  // world frame [m]
  double distance = 2.8;                           // lookat to eye [m], > 0
  double azimuth_deg = 150;    // view direction about world +z, from +x
  double elevation_deg = -20;  // view direction above the horizon (< 0: down)
};

// The mjvCamera for `pose`.
mjvCamera MakeFreeCamera(const CameraPose& pose);

// Optional drawing steps inside one frame.
struct FrameHooks {
  // After mjv_updateScene, before mjr_render: add decor geoms.
  std::function<void(mjvScene* scene)> decorate;
  // After mjr_render, before the pixels are read: mjr_overlay and friends.
  std::function<void(const mjrRect& viewport, const mjrContext* context)>
      overlay;
};

// Owns an offscreen GL context (GlContext) and MuJoCo's mjvScene, mjvCamera,
// mjvOption and mjrContext for one model; renders into MuJoCo's offscreen
// framebuffer (mjFB_OFFSCREEN) of exactly width x height pixels.
//
// MuJoCo sizes that framebuffer from model->vis.global.offwidth/offheight
// (640 x 480 by default). Rather than clamping the requested size or
// deep-copying the model, the constructor hands mjr_makeContext a shallow
// copy of the mjModel struct with offwidth/offheight raised to at least
// width/height: mjr_makeContext only reads the model, and the caller's model
// stays untouched and is the one every frame renders.
//
// The model must outlive the renderer. Not copyable or movable; use from one
// thread at a time.
class OffscreenRenderer {
 public:
  // Creates the GL context and MuJoCo's rendering state. Throws RenderError
  // when no offscreen OpenGL is available, the size is not positive or
  // exceeds the GL limit, or MuJoCo cannot create its context.
  OffscreenRenderer(const mjModel* model, int width, int height);
  ~OffscreenRenderer();
  OffscreenRenderer(const OffscreenRenderer&) = delete;
  OffscreenRenderer& operator=(const OffscreenRenderer&) = delete;

  // Renders `data` (which must belong to the model) and writes width x
  // height RGB pixels, rows top-down, into `rgb` (resized to 3*w*h).
  void Render(const mjData* data, std::vector<uint8_t>* rgb,
              const FrameHooks& hooks = {});

  // Image width [px].
  int width() const { return width_; }
  // Image height [px].
  int height() const { return height_; }
  // The camera every frame uses; change it freely between frames.
  mjvCamera& camera() { return camera_; }
  // Sets a free camera pose.
  void SetCamera(const CameraPose& pose) { camera_ = MakeFreeCamera(pose); }
  // MuJoCo's visualisation options (groups, frames, contact points, ...).
  mjvOption& option() { return option_; }
  // The abstract scene of the last frame; its flags (mjRND_SHADOW,
  // mjRND_REFLECTION, ...) may be changed between frames.
  mjvScene& scene() { return scene_; }
  // The GL context (backend and description).
  const GlContext& gl() const { return *gl_; }

 private:
  void Release();

  const mjModel* model_;
  int width_;
  int height_;
  std::unique_ptr<GlContext> gl_;
  mjvScene scene_;
  mjvCamera camera_;
  mjvOption option_;
  mjrContext context_;
};

// Capacity of the renderer's and viewer's mjvScene (model plus decor geoms).
inline constexpr int kSceneMaxGeom = 10000;

// Turns shadows and reflections off: about 3-4x faster with software GL
// (llvmpipe), at the cost of depth cues.
void UseFastRendering(mjvScene* scene);

}  // namespace objik::sim

#endif  // OBJIK_SIM_RENDER_OFFSCREEN_H_
