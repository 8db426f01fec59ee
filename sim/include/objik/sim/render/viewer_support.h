// Pieces shared by the windowed and the headless viewer: default hooks,
// frame decoration, overlays and real-time pacing.
#ifndef OBJIK_SIM_RENDER_VIEWER_SUPPORT_H_
#define OBJIK_SIM_RENDER_VIEWER_SUPPORT_H_

#include <mujoco/mujoco.h>

#include <chrono>
#include <functional>
#include <string>

#include "objik/sim/render/decor.h"
#include "objik/sim/render/viewer.h"

namespace objik::sim {

// `hooks` with empty step/reset replaced by mj_step / Scene::Reset.
ViewerHooks WithDefaultHooks(Scene& scene, const ViewerHooks& hooks);

// Timesteps per 1/kViewerFps s of simulation, rounded, >= 1.
int StepsPerFrame(const mjModel* model);

// Timesteps that frame `frame` (1-based) takes so that after it the
// simulation has advanced by round(frame / kViewerFps / timestep) steps in
// total: 8 or 9 steps at a 2 ms timestep, never drifting from real time.
int StepsForFrame(const mjModel* model, int frame);

// Checks size and frame count; throws RenderError naming the bad option.
void ValidateViewerOptions(const ViewerOptions& options);

// Adds grip primitives (if options.show_grips) and the hook's decorations to
// `scene`; `scratch` is reused between frames.
DecorCount DecorateScene(const Scene& sim, const ViewerOptions& options,
                         const ViewerHooks& hooks, Decorations* scratch,
                         mjvScene* scene);

// What the overlay shows.
struct OverlayInfo {
  double time = 0;           // sim time [s]
  bool paused = false;       // simulation paused
  int selected_body = -1;    // > 0: a selected body
  std::string body_name;     // its name ("" if unnamed)
  std::string object_state;  // ViewerHooks::object_state text
  int dropped_geoms = 0;     // decor geoms that did not fit into the scene
  bool help = false;         // show the controls (F1)
  bool interactive = false;  // window: also the run state and the F1 hint
};

// Draws the overlay with mjr_overlay into `viewport`.
void DrawOverlay(const OverlayInfo& info, const mjrRect& viewport,
                 const mjrContext* context);

// Keeps sim time in step with wall time (real-time factor 1). When the
// simulation cannot keep up, it falls behind gracefully (slow motion) instead
// of trying to catch up.
class RealTimePacer {
 public:
  // Steps `data` with `step` until its time reaches the wall-clock target,
  // spending at most `budget` of wall time. Returns the steps taken.
  int Advance(const mjData* data, const std::function<void()>& step,
              std::chrono::duration<double> budget);
  // Forgets the past (after a pause, a reset or a stall).
  void Resync() { synced_ = false; }

 private:
  using Clock = std::chrono::steady_clock;
  bool synced_ = false;
  Clock::time_point wall0_;
  double sim0_ = 0;
};

}  // namespace objik::sim

#endif  // OBJIK_SIM_RENDER_VIEWER_SUPPORT_H_
