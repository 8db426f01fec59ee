// `objik view`: the interactive viewer (GLFW window) and its headless twin
// (offscreen, no display) for screenshots and videos.
#ifndef OBJIK_SIM_RENDER_VIEWER_H_
#define OBJIK_SIM_RENDER_VIEWER_H_

#include <functional>
#include <string>

#include "objik/sim/render/decor.h"
#include "objik/sim/render/offscreen.h"
#include "objik/sim/scene.h"

namespace objik::sim {

// Frames per second of the headless viewer (and of its videos) [Hz].
inline constexpr int kViewerFps = 60;

// How the viewer runs.
struct ViewerOptions {
  bool headless = false;     // offscreen rendering, no window; DISPLAY unneeded
  int frames = 0;            // frames to show, >= 0; 0: until the window closes
                             // (headless: render the initial state once)
  std::string screenshot;    // PNG of the last frame; "" for none
  std::string record;        // video of all frames at kViewerFps; "" for none
  int width = 1280;          // window / image width [px], > 0 (even to record)
  int height = 720;          // window / image height [px], > 0 (even to record)
  CameraPose camera;         // initial free camera
  bool paused = false;       // interactive: start paused
  bool show_grips = true;    // draw grip primitives (AddGripPrimitives)
  bool show_overlay = true;  // sim time, paused state, selection text
  bool fast_render = false;  // no shadows or reflections (UseFastRendering)
  std::string title = "objik view";  // window title
};

// What the viewer calls; every member may be empty (then the default runs).
struct ViewerHooks {
  // Advances the simulation by one timestep; default: mj_step.
  std::function<void()> step;
  // Fills the frame's decorations (cleared before each call).
  std::function<void(Decorations*)> decorate;
  // Text for the selected body's interaction state; may return "".
  std::function<std::string(int body)> object_state;
  // Resets the simulation (Backspace); default: Scene::Reset (mj_resetData +
  // mj_forward).
  std::function<void()> reset;
  // Interactive: a key press (GLFW key code and modifier bits) with the
  // selected body (0 = none); returns true when it handled the key (then
  // the viewer's own binding, if any, is skipped).
  std::function<bool(int glfw_key, int mods, int selected_body)> key;
  // Lines added to the F1 help (drawn bottom left): keys and what they do,
  // one per line, in two texts of the same line count.
  std::string help_keys;
  std::string help_actions;
};

// Runs the viewer on `scene` until the window closes, Esc is pressed or
// `options.frames` frames were shown; then writes `options.screenshot` and
// `options.record`. Headless, each frame first advances the simulation by
// 1/kViewerFps s worth of timesteps through hooks.step; interactive, steps
// keep sim time in step with wall time. Returns 0. Throws RenderError with an
// actionable message (e.g. "cannot open a window: no DISPLAY; use
// --headless", "no offscreen OpenGL: ...", "cannot write PNG '<path>': ...")
// and lets exceptions of the hooks through; never calls exit().
int RunViewer(Scene& scene, const ViewerOptions& options,
              const ViewerHooks& hooks = {});

// The interactive part of RunViewer (options.headless is ignored).
int RunWindowViewer(Scene& scene, const ViewerOptions& options,
                    const ViewerHooks& hooks);

// The headless part of RunViewer (options.headless is ignored).
int RunHeadlessViewer(Scene& scene, const ViewerOptions& options,
                      const ViewerHooks& hooks);

}  // namespace objik::sim

#endif  // OBJIK_SIM_RENDER_VIEWER_H_
