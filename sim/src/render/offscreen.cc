#include "objik/sim/render/offscreen.h"

#include <algorithm>
#include <string>
#include <utility>

#include "objik/sim/errors.h"
#include "objik/sim/render/image_io.h"
#include "objik/sim/render/render_error.h"

namespace objik::sim {
namespace {

std::string SizeText(int width, int height) {
  return std::to_string(width) + "x" + std::to_string(height);
}

// Larger fonts for larger images, so overlays stay readable.
int FontScale(int height) {
  return height >= 700 ? mjFONTSCALE_150 : mjFONTSCALE_100;
}

}  // namespace

mjvCamera MakeFreeCamera(const CameraPose& pose) {
  mjvCamera camera;
  mjv_defaultCamera(&camera);
  camera.type = mjCAMERA_FREE;
  for (int i = 0; i < 3; ++i) camera.lookat[i] = pose.lookat[i];
  camera.distance = pose.distance;
  camera.azimuth = pose.azimuth_deg;
  camera.elevation = pose.elevation_deg;
  return camera;
}

void UseFastRendering(mjvScene* scene) {
  scene->flags[mjRND_SHADOW] = 0;
  scene->flags[mjRND_REFLECTION] = 0;
}

OffscreenRenderer::OffscreenRenderer(const mjModel* model, int width,
                                     int height)
    : model_(model), width_(width), height_(height) {
  if (!model) throw RenderError("offscreen renderer: model is null");
  if (width <= 0 || height <= 0) {
    throw RenderError("offscreen renderer: size " + SizeText(width, height) +
                      "; expected positive width and height");
  }
  InstallMujocoHandlers();
  mjv_defaultScene(&scene_);
  mjv_defaultOption(&option_);
  mjr_defaultContext(&context_);
  camera_ = MakeFreeCamera(CameraPose{});
  gl_ = GlContext::Create();

  // a shallow copy with a large enough offscreen buffer (see the header)
  mjModel sized = *model;
  sized.vis.global.offwidth = std::max(sized.vis.global.offwidth, width);
  sized.vis.global.offheight = std::max(sized.vis.global.offheight, height);
  try {
    mjv_makeScene(model, &scene_, kSceneMaxGeom);
    mjr_makeContext(&sized, &context_, FontScale(height));
    mjr_setBuffer(mjFB_OFFSCREEN, &context_);
  } catch (const MujocoError& e) {
    Release();
    throw RenderError(std::string("offscreen renderer (") + gl_->description() +
                      "): MuJoCo: " + e.what());
  }
  if (context_.currentBuffer != mjFB_OFFSCREEN || context_.offWidth < width ||
      context_.offHeight < height) {
    const std::string got = SizeText(context_.offWidth, context_.offHeight);
    Release();
    throw RenderError("offscreen renderer (" + gl_->description() +
                      "): cannot create a " + SizeText(width, height) +
                      " offscreen framebuffer (got " + got + ")");
  }
}

OffscreenRenderer::~OffscreenRenderer() { Release(); }

void OffscreenRenderer::Release() {
  if (gl_) {
    try {
      gl_->MakeCurrent();
      mjr_freeContext(&context_);
    } catch (const std::exception&) {
      // the context is going away anyway; its GL objects die with it
    }
  }
  mjv_freeScene(&scene_);
}

void OffscreenRenderer::Render(const mjData* data, std::vector<uint8_t>* rgb,
                               const FrameHooks& hooks) {
  gl_->MakeCurrent();
  mjr_setBuffer(mjFB_OFFSCREEN, &context_);
  // mjv_updateScene only reads the state; it is not const-correct
  mjv_updateScene(model_, const_cast<mjData*>(data), &option_, nullptr,
                  &camera_, mjCAT_ALL, &scene_);
  if (hooks.decorate) hooks.decorate(&scene_);
  const mjrRect viewport = {0, 0, width_, height_};
  mjr_render(viewport, &scene_, &context_);
  if (hooks.overlay) hooks.overlay(viewport, &context_);
  rgb->resize(3 * static_cast<size_t>(width_) * height_);
  mjr_readPixels(rgb->data(), nullptr, viewport, &context_);
  FlipRowsInPlace(width_, height_, rgb);
}

}  // namespace objik::sim
