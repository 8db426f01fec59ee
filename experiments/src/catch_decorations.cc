// The catch viewer's drawing (catch_decorations.h).
#include "catch_decorations.h"

#include <algorithm>

namespace objik::exp {
namespace {

constexpr sim::Rgba kObservationRgba = {0.2f, 0.4f, 1.0f, 0.9f};
constexpr sim::Rgba kPredictionRgba = {0.1f, 0.9f, 0.2f, 1.0f};
constexpr sim::Rgba kCatchRgba = {1.0f, 0.15f, 0.1f, 0.9f};
constexpr sim::Rgba kReadyRgba = {1.0f, 0.6f, 0.1f, 0.9f};
constexpr double kObservationRadius_m = 0.008;
constexpr double kPointRadius_m = 0.02;
constexpr double kLineWidth_px = 3;

}  // namespace

void AddCatchDecorations(const Catcher& catcher, double t_now,
                         sim::Decorations* decor) {
  const std::vector<ik::Observation>& seen = catcher.observations();
  const size_t first =
      seen.size() > kDrawnObservations ? seen.size() - kDrawnObservations : 0;
  for (size_t i = first; i < seen.size(); ++i) {
    sim::DecorSphere s;
    s.p_W = seen[i].p_WO;
    s.radius = kObservationRadius_m;
    s.rgba = kObservationRgba;
    decor->spheres.push_back(s);
  }
  const ik::TrajectoryFit& fit = catcher.fit();
  if (!fit.ok()) return;
  const int segments =
      static_cast<int>(kDrawnPrediction_s / kDrawnPredictionStep_s);
  for (int k = 0; k < segments; ++k) {
    sim::DecorSegment line;
    line.from = fit.path.PositionAt(t_now + k * kDrawnPredictionStep_s);
    line.to = fit.path.PositionAt(t_now + (k + 1) * kDrawnPredictionStep_s);
    line.width = kLineWidth_px;
    line.rgba = kPredictionRgba;
    line.line = true;
    decor->segments.push_back(line);
  }
  if (!catcher.attempted()) return;
  const ik::InterceptPlan& plan = catcher.plan();
  sim::DecorSphere catch_point;
  catch_point.p_W = plan.p_WC_catch;
  catch_point.radius = kPointRadius_m;
  catch_point.rgba = kCatchRgba;
  catch_point.label = "catch";
  decor->spheres.push_back(catch_point);
  sim::DecorSphere ready;
  ready.p_W = fit.path.PositionAt(plan.schedule.sigma_ready());
  ready.radius = kPointRadius_m;
  ready.rgba = kReadyRgba;
  ready.label = "ready";
  decor->spheres.push_back(ready);
}

}  // namespace objik::exp
