// The velocity-matching corridor of a catch (intercept.h): its schedule,
// its clearance from the reach limits, and whether a flight has one.
#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

#include "objik/ik/intercept.h"
#include "objik/ik/reach_motion.h"

namespace objik::ik {

CatchSchedule MatchSchedule(double t_catch, double speed_mps,
                            const CatchLimits& limits) {
  // a smoothstep ramp to `speed` peaks at 3/2 of its mean acceleration
  const double speed = std::max(speed_mps, 0.0);
  CatchSchedule c;
  c.t_catch = t_catch;
  c.t_match = t_catch - limits.match_s;
  c.t_arm = c.t_match - kSmoothstepPeakRatio * speed / limits.max_accel_mps2;
  c.t_stop =
      t_catch + std::max(limits.min_stop_s,
                         kSmoothstepPeakRatio * speed / limits.stop_accel_mps2);
  return c;
}

double ClosingGrabDuration(const CatchSchedule& schedule) {
  return (schedule.t_catch - schedule.t_arm) / (1 - kArmEndFraction);
}

double CorridorMargin(const BallisticPath& path, const CatchSchedule& schedule,
                      const Sphere& reach, const Vec3& p_WS,
                      const Vec3& forward_W, const CatchLimits& limits) {
  double margin = 1e9;
  const double end = schedule.sigma_stop();
  for (double sigma = schedule.sigma_ready();;
       sigma += limits.corridor_step_s) {
    sigma = std::min(sigma, end);
    const Vec3 p = path.PositionAt(sigma);
    const double inside =
        reach.radius - limits.margin_m - glm::length(p - reach.centre_W);
    const double ahead = glm::dot(p - p_WS, forward_W) - limits.min_forward_m;
    margin = std::min({margin, inside, ahead});
    if (sigma >= end) break;
  }
  return margin;
}

bool MatchableJob::Run() const {
  if (path == nullptr || !(step_s > 0)) return false;
  for (double t = t_begin; t <= t_end + 1e-9; t += step_s) {
    const CatchSchedule c =
        MatchSchedule(t, glm::length(path->VelocityAt(t)), limits);
    const double closing = ClosingGrabDuration(c);
    if (t - closing < t_earliest_start) continue;
    const Vec3 ready = path->PositionAt(c.sigma_ready());
    for (int i = 0; i < 2; ++i) {
      const Sphere& s = arms[i];
      if (has_palms && t - MinGrabDuration(glm::length(ready - p_W_palm[i]),
                                           peak_speed_mps, min_grab_s) <
                           t_earliest_start) {
        continue;
      }
      if (CorridorMargin(*path, c, s, s.centre_W, forward_W, limits) >= 0) {
        return true;
      }
    }
  }
  return false;
}

}  // namespace objik::ik
