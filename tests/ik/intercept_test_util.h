// Shared by the interception tests: a right arm, a ball and noise-free
// fits of drag-free flights.
#ifndef OBJIK_TESTS_IK_INTERCEPT_TEST_UTIL_H_
#define OBJIK_TESTS_IK_INTERCEPT_TEST_UTIL_H_

#include <vector>

#include "objik/ik/intercept.h"
#include "objik/ik/trajectory.h"

namespace objik::ik::testing {

// A right arm at the origin's shoulder (0, -0.2, 1.43), body facing +x
// (SPEC §3 axes: right = -y, up = +z, forward = +x), palm hanging below.
inline InterceptArm RightArm() {
  InterceptArm a;
  a.arm = Arm::kRight;
  a.p_WS = Vec3(0, -0.2, 1.43);
  a.reach = {a.p_WS, 0.67};
  a.p_W_palm = Vec3(0.05, -0.22, 0.80);
  a.axes.right = Vec3(0, -1, 0);
  a.axes.up = Vec3(0, 0, 1);
  a.axes.forward = Vec3(1, 0, 0);
  a.upper_len = 0.3255;
  a.hand_len = 0.189;
  a.hand_thickness = 0.03;
  return a;
}

inline std::vector<Primitive> Ball() {
  Primitive p;
  p.type = PrimitiveType::kSphere;
  p.size = {0.037, 0, 0};
  return {p};
}

// A noise-free fit of the drag-free flight through `p_target` at time
// `flight_s` from `p_release` (released at t = 0), observed for 0.1 s.
inline TrajectoryFit FlightThrough(const Vec3& p_release, const Vec3& p_target,
                                   double flight_s) {
  BallisticPath path;
  path.p0_W = p_release;
  const Vec3 g = path.model.g_W;
  const double dt = path.model.dt;
  path.v0_W =
      (p_target - p_release - 0.5 * flight_s * (flight_s + dt) * g) / flight_s;
  ObservationWindow window(64);
  for (int n = 0; n <= 50; ++n) {
    Observation o;
    o.t = n * dt;
    o.p_WO = path.PositionAt(o.t);
    o.has_orientation = false;
    window.Push(o);
  }
  FitOptions options;
  options.fit_orientation = false;
  return Fit(window, options);
}

inline InterceptJob JobFor(const TrajectoryFit* fit,
                           const std::vector<Primitive>* p) {
  InterceptJob job;
  job.fit = fit;
  job.primitives = p;
  job.arms[0] = RightArm();
  job.arm_count = 1;
  job.t_now = 0.1;
  return job;
}

}  // namespace objik::ik::testing

#endif  // OBJIK_TESTS_IK_INTERCEPT_TEST_UTIL_H_
