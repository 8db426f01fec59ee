// The throw scenario's check (SPEC §9): the ball released from a CARRY
// under the throw clip lands where its release position and velocity say.
#include <cmath>
#include <glm/geometric.hpp>
#include <string>

#include "scenario_checks.h"

namespace objik::exp {
namespace {

// Landing within this of the ballistic prediction [mm] (or 1 % of range).
constexpr double kLandingTolMm = 10;
constexpr double kLandingTolFraction = 0.01;
// A throw worth the name flies at least this far [m].
constexpr double kMinThrowRange_m = 0.5;

// State of the ball at the release and at its first floor contact.
struct Flight {
  bool released = false, landed = false;
  ik::Vec3 p_release{0.0}, v_release{0.0}, p_land{0.0};
};

bool TouchesGeom(const mjModel* m, const mjData* d, int body, int geom) {
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& c = d->contact[i];
    if ((c.geom1 == geom && m->geom_bodyid[c.geom2] == body) ||
        (c.geom2 == geom && m->geom_bodyid[c.geom1] == body)) {
      return true;
    }
  }
  return false;
}

// Where a ball released at p with velocity v reaches height z under
// gravity g (< 0) on its way down; NaN if it never does.
ik::Vec3 Ballistic(const ik::Vec3& p, const ik::Vec3& v, double g, double z) {
  const double disc = v.z * v.z + 2 * g * (z - p.z);
  if (disc < 0 || g >= 0) return ik::Vec3(NAN);
  const double t = (v.z + std::sqrt(disc)) / -g;
  return p + v * t + ik::Vec3(0, 0, 0.5 * g * t * t);
}

}  // namespace

void CheckThrow(ScenarioRunner* r, ScenarioResult* result) {
  GripProbe grip("ball", "ball", ik::Arm::kRight);
  sim::MujocoObject* ball = r->FindObject("ball");
  const mjModel* m = r->model();
  const int floor = mj_name2id(m, mjOBJ_GEOM, "floor");
  const int dof = m->jnt_dofadr[m->body_jntadr[ball->body()]];
  Flight f;
  bool was_carried = false;
  r->RunUntil(r->script().end_s, [&] {
    grip.Sample(*r);
    const bool carried = ball->carried();
    if (was_carried && !carried && !f.released &&
        r->InteractionId("ball") < 0) {
      f.released = true;
      f.p_release = ball->Position();
      const mjtNum* v = r->data()->qvel + dof;  // free joint: world linear
      f.v_release = ik::Vec3(v[0], v[1], v[2]);
    }
    was_carried = carried;
    if (f.released && !f.landed &&
        TouchesGeom(m, r->data(), ball->body(), floor)) {
      f.landed = true;
      f.p_land = ball->Position();
    }
  });
  grip.Report(result, "", kPalmTolMm, 1e9);  // the throw moves the hand
  RequireNoSelfContact(grip, result);
  result->Set("release_speed_mps", f.released ? glm::length(f.v_release) : NAN);
  result->Require(f.released, "the ball was never released from a carry");
  if (!f.released) return;
  result->Require(f.landed, "the ball did not land within the script");
  if (!f.landed) return;
  const ik::Vec3 predicted =
      Ballistic(f.p_release, f.v_release, m->opt.gravity[2], f.p_land.z);
  const ik::Vec3 flat(1, 1, 0);
  const double range = glm::length((f.p_land - f.p_release) * flat);
  const double err_mm = 1e3 * glm::length((predicted - f.p_land) * flat);
  result->Set("throw_range_m", range);
  result->Set("landing_err_mm", err_mm);
  result->Require(range >= kMinThrowRange_m,
                  "the ball flew only " + std::to_string(range) + " m");
  result->Require(
      err_mm <= std::max(kLandingTolMm, 1e3 * kLandingTolFraction * range),
      "landed " + std::to_string(err_mm) + " mm from the ballistic prediction");
}

}  // namespace objik::exp
