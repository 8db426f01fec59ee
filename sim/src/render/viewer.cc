#include "objik/sim/render/viewer.h"

#include <memory>
#include <vector>

#include "objik/sim/render/image_io.h"
#include "objik/sim/render/video.h"
#include "objik/sim/render/viewer_support.h"

namespace objik::sim {

int RunViewer(Scene& scene, const ViewerOptions& options,
              const ViewerHooks& hooks) {
  ValidateViewerOptions(options);
  return options.headless ? RunHeadlessViewer(scene, options, hooks)
                          : RunWindowViewer(scene, options, hooks);
}

int RunHeadlessViewer(Scene& scene, const ViewerOptions& options,
                      const ViewerHooks& user_hooks) {
  ValidateViewerOptions(options);
  const ViewerHooks hooks = WithDefaultHooks(scene, user_hooks);
  OffscreenRenderer renderer(scene.model(), options.width, options.height);
  renderer.SetCamera(options.camera);
  if (options.fast_render) UseFastRendering(&renderer.scene());
  std::unique_ptr<VideoRecorder> video;
  if (!options.record.empty()) {
    video = std::make_unique<VideoRecorder>(options.record, options.width,
                                            options.height, kViewerFps);
  }
  scene.Forward();

  // one frame: decorations, then the overlay of the frame's state
  Decorations scratch;
  OverlayInfo overlay;
  FrameHooks frame_hooks;
  frame_hooks.decorate = [&](mjvScene* mjv_scene) {
    overlay.dropped_geoms =
        DecorateScene(scene, options, hooks, &scratch, mjv_scene).dropped;
  };
  if (options.show_overlay) {
    frame_hooks.overlay = [&](const mjrRect& viewport,
                              const mjrContext* context) {
      overlay.time = scene.data()->time;
      DrawOverlay(overlay, viewport, context);
    };
  }

  // frames == 0: the initial state only; otherwise step, then render
  std::vector<uint8_t> rgb;
  int rendered = 0;
  do {
    const int steps =
        options.frames > 0 ? StepsForFrame(scene.model(), rendered + 1) : 0;
    for (int i = 0; i < steps; ++i) hooks.step();
    renderer.Render(scene.data(), &rgb, frame_hooks);
    if (video) video->AddFrame(rgb);
    ++rendered;
  } while (rendered < options.frames);

  if (!options.screenshot.empty()) {
    WritePng(options.screenshot, options.width, options.height, rgb);
  }
  if (video) video->Close();
  return 0;
}

}  // namespace objik::sim
