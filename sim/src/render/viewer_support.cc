#include "objik/sim/render/viewer_support.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "objik/sim/render/render_error.h"

namespace objik::sim {
namespace {

// Sim time further behind wall time than this is given up on [s].
constexpr double kMaxLag = 0.1;

constexpr const char* kHelpKeys =
    "F1\nSpace\nRight arrow\nBackspace\nEsc\n"
    "Left drag\nShift + left drag\nRight drag\nShift + right drag\n"
    "Scroll / middle drag\nLeft double-click\nRight double-click\n"
    "Ctrl + left drag\nCtrl + right drag";
constexpr const char* kHelpActions =
    "help on/off\npause / run\nstep once (paused)\nreset\nquit\n"
    "rotate camera\nrotate camera (horizontal)\nmove camera\n"
    "move camera (horizontal)\nzoom\nselect body\ncentre camera on point\n"
    "rotate selected body\nmove selected body";

}  // namespace

ViewerHooks WithDefaultHooks(Scene& scene, const ViewerHooks& hooks) {
  ViewerHooks out = hooks;
  if (!out.step) {
    out.step = [&scene] { mj_step(scene.model(), scene.data()); };
  }
  if (!out.reset) out.reset = [&scene] { scene.Reset(); };
  return out;
}

int StepsPerFrame(const mjModel* model) {
  const double steps = 1.0 / (kViewerFps * model->opt.timestep);
  return std::max(1, static_cast<int>(std::lround(steps)));
}

int StepsForFrame(const mjModel* model, int frame) {
  const double steps_per_second = 1.0 / model->opt.timestep;
  auto total = [&](int f) {
    return std::lround(f * steps_per_second / kViewerFps);
  };
  return std::max(1, static_cast<int>(total(frame) - total(frame - 1)));
}

void ValidateViewerOptions(const ViewerOptions& options) {
  if (options.width <= 0 || options.height <= 0) {
    throw RenderError("viewer: size " + std::to_string(options.width) + "x" +
                      std::to_string(options.height) +
                      "; expected positive width and height");
  }
  if (options.frames < 0) {
    throw RenderError("viewer: frames " + std::to_string(options.frames) +
                      "; expected >= 0");
  }
}

DecorCount DecorateScene(const Scene& sim, const ViewerOptions& options,
                         const ViewerHooks& hooks, Decorations* scratch,
                         mjvScene* scene) {
  DecorCount count;
  if (options.show_grips) {
    count += AddGripPrimitives(sim.model(), sim.data(), scene);
  }
  if (hooks.decorate) {
    scratch->Clear();
    hooks.decorate(scratch);
    count += AddDecorations(*scratch, scene);
  }
  return count;
}

void DrawOverlay(const OverlayInfo& info, const mjrRect& viewport,
                 const mjrContext* context) {
  // sim time (and run state), bottom left
  char values[128];
  std::snprintf(values, sizeof(values), "%.3f s", info.time);
  std::string keys = "Time";
  std::string text = values;
  if (info.interactive) {
    keys += "\nState";
    text += info.paused ? "\nPAUSED" : "\nrunning";
  }
  if (info.dropped_geoms > 0) {
    keys += "\nDropped geoms";
    text += "\n" + std::to_string(info.dropped_geoms);
  }
  mjr_overlay(mjFONT_NORMAL, mjGRID_BOTTOMLEFT, viewport, keys.c_str(),
              text.c_str(), context);

  // selection, top right
  if (info.selected_body > 0) {
    std::string title =
        "Selected: " + (info.body_name.empty()
                            ? "body " + std::to_string(info.selected_body)
                            : info.body_name);
    mjr_overlay(mjFONT_NORMAL, mjGRID_TOPRIGHT, viewport, title.c_str(),
                info.object_state.c_str(), context);
  }

  // controls, top left
  if (!info.interactive) return;
  if (info.help) {
    mjr_overlay(mjFONT_NORMAL, mjGRID_TOPLEFT, viewport, kHelpKeys,
                kHelpActions, context);
  } else {
    mjr_overlay(mjFONT_NORMAL, mjGRID_TOPLEFT, viewport, "F1", "help", context);
  }
}

int RealTimePacer::Advance(const mjData* data,
                           const std::function<void()>& step,
                           std::chrono::duration<double> budget) {
  const Clock::time_point now = Clock::now();
  if (!synced_) {
    wall0_ = now;
    sim0_ = data->time;
    synced_ = true;
  }
  const double target =
      sim0_ + std::chrono::duration<double>(now - wall0_).count();
  const Clock::time_point deadline =
      now + std::chrono::duration_cast<Clock::duration>(budget);
  int steps = 0;
  while (data->time < target && Clock::now() < deadline) {
    const double before = data->time;
    step();
    ++steps;
    if (data->time <= before) break;  // reset inside the hook, or no progress
  }
  // too slow, or time jumped (a reset): restart from here
  if (std::abs(target - data->time) > kMaxLag) Resync();
  return steps;
}

}  // namespace objik::sim
