// The reach envelope, object inertia and the air drag switch (issue 6 §1).
#include <algorithm>

#include "objik/sim/errors.h"
#include "objik/sim/mj_math.h"
#include "objik/sim/throws.h"

namespace objik::sim {
namespace {

// Air at 20 °C.
constexpr double kAirDensity = 1.204;      // [kg/m³]
constexpr double kAirViscosity = 1.81e-5;  // [Pa·s]

}  // namespace

ik::SphereCrossing ReachEnvelope::Cross(const ik::BallisticPath& path,
                                        double t_begin, double t_end,
                                        int* arm) const {
  ik::SphereCrossing best;
  int best_arm = -1;
  for (int i = 0; i < 2; ++i) {
    const ik::SphereCrossing c = ik::CrossSphere(path, arms[i], t_begin, t_end);
    if (c.enters && (best_arm < 0 || c.t_enter < best.t_enter)) {
      best = c;
      best_arm = i;
    }
  }
  if (arm != nullptr) *arm = best_arm;
  return best;
}

double ReachEnvelope::Clearance(const ik::Vec3& p_W) const {
  return std::min(glm::length(p_W - arms[0].centre_W) - arms[0].radius,
                  glm::length(p_W - arms[1].centre_W) - arms[1].radius);
}

ReachEnvelope ShoulderEnvelope(const Scene& scene, double radius_m) {
  if (radius_m <= 0) {
    radius_m = scene.Numeric("objik_reach_radius", kDefaultReachRadius);
  }
  ReachEnvelope envelope;
  const char* shoulders[2] = {"r_upper_arm", "l_upper_arm"};
  for (int i = 0; i < 2; ++i) {
    const int body = scene.BodyId(shoulders[i]);
    envelope.arms[i].centre_W = ToVec3(scene.data()->xpos + 3 * body);
    envelope.arms[i].radius = radius_m;
  }
  // forward = up × (left shoulder → right shoulder), horizontal
  const ik::Vec3 right = envelope.arms[0].centre_W - envelope.arms[1].centre_W;
  const ik::Vec3 forward = glm::cross(ik::Vec3(0, 0, 1), right);
  if (glm::length(forward) > 1e-9) envelope.forward_W = glm::normalize(forward);
  return envelope;
}

ik::RigidInertia InertiaOf(const Scene& scene, int body) {
  const mjModel* m = scene.model();
  ik::RigidInertia inertia;
  inertia.principal = ToVec3(m->body_inertia + 3 * body);
  inertia.q_OI = ToQuat(m->body_iquat + 4 * body);
  return inertia;
}

void SetAirDrag(Scene* scene, bool on) {
  scene->model()->opt.density = on ? kAirDensity : 0.0;
  scene->model()->opt.viscosity = on ? kAirViscosity : 0.0;
}

}  // namespace objik::sim
