// CCD and FABRIK comparison solvers for the two-bone arm (issue 3 §5).
//
// Both start from job.start (CCD projects it onto the elbow hinge, see
// StartOnHinge; FABRIK takes its joint positions) and stop when the wrist is
// within job.tolerance_m of the target, when an iteration no longer improves
// the wrist, or after job.max_iterations. The shoulder is a free 3-DOF ball
// joint (no limits), the elbow a 1-DOF hinge in [0°, 150°], and the wrist a
// free 3-DOF joint: the hand is set afterwards so its axes match hand_long_W /
// hand_back_W exactly (HingeArmPose).
#include <algorithm>
#include <cmath>

#include "arm_ik_iter_common.h"
#include "arm_ik_solvers.h"

namespace objik::ik::internal {
namespace {

// An iteration that improves the wrist by less than this fraction of the
// tolerance ends the solve (unreachable targets, a stalled chain).
constexpr double kStallFraction = 1e-3;

constexpr double kTinyLength = 1e-12;  // [m]

// ---------------------------------------------------------------- CCD ----

// CCD at the elbow: the rotation that turns elbow → wrist toward
// elbow → target, projected onto the hinge axis, clamped to the range.
void CcdElbowStep(const ArmIkJob& job, HingeArm* arm) {
  const Vec3& axis = arm->axis_W;
  const Vec3 to_target = job.p_WT - job.p_WS - job.rig.upper_len * arm->upper_W;
  // both directions in the plane of the hinge
  const Vec3 w = arm->fore_W - axis * glm::dot(axis, arm->fore_W);
  const Vec3 t = to_target - axis * glm::dot(axis, to_target);
  const double sin_part = glm::dot(axis, glm::cross(w, t));
  const double cos_part = glm::dot(w, t);
  const double norm = std::hypot(sin_part, cos_part);
  if (!(norm > kTinyLength)) return;
  const double step = std::atan2(sin_part, cos_part);
  const double elbow =
      std::clamp(arm->elbow_rad + step, kElbowMinRad, kElbowMaxRad);
  if (elbow == arm->elbow_rad + step) {
    // the unclamped turn: its cosine and sine are at hand
    arm->fore_W =
        RotateAbout(arm->fore_W, axis, cos_part / norm, sin_part / norm);
    arm->elbow_rad = elbow;
  } else {
    BendElbow(elbow - arm->elbow_rad, arm);
  }
}

// ------------------------------------------------------------- FABRIK ----

// Joint positions of the FABRIK chain, world [m]; the shoulder is fixed.
struct Chain {
  Vec3 p_WE{0.0};
  Vec3 p_WW{0.0};
};

Vec3 NormalizeOr(const Vec3& v, const Vec3& fallback) {
  const double length = glm::length(v);
  return length > kTinyLength ? v / length : fallback;
}

// One forward (wrist on the target) and backward (shoulder fixed) pass.
void FabrikPass(const ArmIkJob& job, Chain* chain) {
  const double upper = job.rig.upper_len;
  const double fore = job.rig.fore_len;
  const Vec3 toward_shoulder = glm::normalize(job.p_WS - job.p_WT);
  // forward: wrist onto the target, elbow pulled after it
  const Vec3 wrist = job.p_WT;
  const Vec3 elbow =
      wrist + fore * NormalizeOr(chain->p_WE - wrist, toward_shoulder);
  // backward: elbow back at upper_len from the shoulder, wrist after it
  const Vec3 upper_dir = NormalizeOr(elbow - job.p_WS, -toward_shoulder);
  chain->p_WE = job.p_WS + upper * upper_dir;
  chain->p_WW =
      chain->p_WE + fore * NormalizeOr(wrist - chain->p_WE, upper_dir);
}

// True when the target is beyond the straight arm.
bool OutOfReach(const ArmIkJob& job) {
  return glm::length(job.p_WT - job.p_WS) >=
         job.rig.upper_len + job.rig.fore_len;
}

// The straight chain from the shoulder toward the target.
void StretchToward(const ArmIkJob& job, Chain* chain) {
  const Vec3 dir = glm::normalize(job.p_WT - job.p_WS);
  chain->p_WE = job.p_WS + job.rig.upper_len * dir;
  chain->p_WW = chain->p_WE + job.rig.fore_len * dir;
}

// Hinge arm of the joint positions: the upper arm points at the elbow and
// is twisted so that the rig's elbow axis is the normal of the
// shoulder-elbow-wrist plane; the flexion is the angle between the bones
// (for a rig whose bones are normal to the elbow axis), clamped to the elbow
// range (FABRIK has no hinge limit of its own). A straight chain keeps the
// start's elbow axis. When the clamp moved the wrist, the arm is swung to
// point it at the target again.
HingeArm HingeArmFromChain(const ArmIkJob& job, const Chain& chain) {
  const ArmRig& rig = job.rig;
  HingeArm arm;
  arm.upper_W =
      NormalizeOr(chain.p_WE - job.p_WS, job.start.R_WU * rig.upper_dir_U);
  arm.fore_W = NormalizeOr(chain.p_WW - chain.p_WE, arm.upper_W);
  const Vec3 normal = glm::cross(arm.upper_W, arm.fore_W);
  const double sin_flex = glm::length(normal);
  if (sin_flex > kTinyLength) {
    arm.axis_W = normal / sin_flex;
  } else {
    const Vec3 start = job.start.R_WU * (rig.R_UF_rest * rig.elbow_axis_F);
    const Vec3 any =
        std::abs(arm.upper_W.x) < 0.9 ? Vec3(1, 0, 0) : Vec3(0, 1, 0);
    arm.axis_W = NormalizeOr(start - arm.upper_W * glm::dot(arm.upper_W, start),
                             glm::normalize(glm::cross(arm.upper_W, any)));
  }
  const double flex = std::atan2(sin_flex, glm::dot(arm.upper_W, arm.fore_W));
  arm.elbow_rad = std::clamp(flex, kElbowMinRad, kElbowMaxRad);
  if (arm.elbow_rad != flex) {
    arm.fore_W = RotateAbout(arm.upper_W, arm.axis_W, std::cos(arm.elbow_rad),
                             std::sin(arm.elbow_rad));
    AimWristAtTarget(job, &arm);
  }
  return arm;
}

}  // namespace

ArmIkResult SolveCcd(const ArmIkJob& job) {
  HingeArm arm = StartOnHinge(job);
  int iterations = 0;
  while (iterations < job.max_iterations && arm.err_m > job.tolerance_m) {
    const double err_before = arm.err_m;
    // a straight arm is bent, then aimed, so that the target lies on the
    // flexion side of the hinge plane
    const bool nudged = NudgeStraightElbow(job, &arm);
    if (nudged) AimWristAtTarget(job, &arm);
    // one sweep from the end of the chain to its root
    CcdElbowStep(job, &arm);
    AimWristAtTarget(job, &arm);  // CCD at the ball shoulder
    ++iterations;
    if (!nudged && err_before - arm.err_m < kStallFraction * job.tolerance_m) {
      break;
    }
  }
  return FinishHingeArm(job, arm, iterations);
}

ArmIkResult SolveFabrik(const ArmIkJob& job) {
  Chain chain;
  ArmForward(job.rig, job.p_WS, job.start, &chain.p_WE, &chain.p_WW);
  int iterations = 0;
  if (OutOfReach(job)) {
    StretchToward(job, &chain);  // FABRIK's reach test: no iterations needed
    iterations = 1;
  } else {
    double err = glm::length(chain.p_WW - job.p_WT);
    while (iterations < job.max_iterations && err > job.tolerance_m) {
      FabrikPass(job, &chain);
      ++iterations;
      const double err_after = glm::length(chain.p_WW - job.p_WT);
      const bool stalled = err - err_after < kStallFraction * job.tolerance_m;
      err = err_after;
      if (stalled) break;
    }
  }
  return FinishHingeArm(job, HingeArmFromChain(job, chain), iterations);
}

}  // namespace objik::ik::internal
