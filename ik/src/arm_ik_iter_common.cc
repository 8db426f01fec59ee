#include "arm_ik_iter_common.h"

#include <algorithm>
#include <cmath>

namespace objik::ik::internal {
namespace {

constexpr double kTinyLength = 1e-12;  // [m] or unitless

// Signed angle of the rotation about the unit `axis` left in q, in [−π, π].
double TwistAngle(Quat q, const Vec3& axis) {
  if (q.w < 0) q = -q;
  return 2 * std::atan2(glm::dot(Vec3(q.x, q.y, q.z), axis), q.w);
}

// Orthonormal frame (a, b', a × b') as the columns of a matrix.
glm::dmat3 Frame(const Vec3& a, const Vec3& b) {
  const Vec3 x = glm::normalize(a);
  const Vec3 y = glm::normalize(b - x * glm::dot(x, b));
  return glm::dmat3(x, y, glm::cross(x, y));
}

}  // namespace

Vec3 RotateAbout(const Vec3& v, const Vec3& k, double c, double s) {
  return v * c + glm::cross(k, v) * s + k * (glm::dot(k, v) * (1 - c));
}

void UpdateWrist(const ArmIkJob& job, HingeArm* arm) {
  arm->p_WW = job.p_WS + job.rig.upper_len * arm->upper_W +
              job.rig.fore_len * arm->fore_W;
  arm->err_m = glm::length(arm->p_WW - job.p_WT);
}

HingeArm StartOnHinge(const ArmIkJob& job) {
  const ArmRig& rig = job.rig;
  const Quat R_WU = glm::normalize(job.start.R_WU);
  // forearm relative to its rest place on the upper arm
  const Quat R_UF = glm::conjugate(R_WU) * glm::normalize(job.start.R_WF);
  const Quat hinge = glm::conjugate(rig.R_UF_rest) * R_UF;
  double elbow = rig.elbow_rest_rad + TwistAngle(hinge, rig.elbow_axis_F);
  // wrap into [−π, π] before clamping, so a full turn is not a limit
  elbow = std::remainder(elbow, 2 * M_PI);
  HingeArm arm;
  arm.elbow_rad = std::clamp(elbow, kElbowMinRad, kElbowMaxRad);
  arm.upper_W = R_WU * rig.upper_dir_U;
  arm.axis_W = R_WU * (rig.R_UF_rest * rig.elbow_axis_F);
  arm.fore_W = ForearmRotation(rig, R_WU, arm.elbow_rad) * rig.fore_dir_F;
  UpdateWrist(job, &arm);
  return arm;
}

void BendElbow(double delta_rad, HingeArm* arm) {
  arm->fore_W = RotateAbout(arm->fore_W, arm->axis_W, std::cos(delta_rad),
                            std::sin(delta_rad));
  arm->elbow_rad += delta_rad;
}

void RotateArm(const Vec3& omega_W, HingeArm* arm) {
  const double angle = glm::length(omega_W);
  if (!(angle > 0)) return;
  const Vec3 k = omega_W / angle;
  const double c = std::cos(angle);
  const double s = std::sin(angle);
  arm->upper_W = RotateAbout(arm->upper_W, k, c, s);
  arm->axis_W = RotateAbout(arm->axis_W, k, c, s);
  arm->fore_W = RotateAbout(arm->fore_W, k, c, s);
}

bool NudgeStraightElbow(const ArmIkJob& job, HingeArm* arm) {
  if (arm->elbow_rad >= kStraightElbowRad) return false;
  const double target_m = glm::length(job.p_WT - job.p_WS);
  const double wrist_m = glm::length(arm->p_WW - job.p_WS);
  if (target_m >= wrist_m - job.tolerance_m) return false;
  BendElbow(kNudgeElbowRad - arm->elbow_rad, arm);
  arm->elbow_rad = kNudgeElbowRad;
  UpdateWrist(job, arm);
  return true;
}

void AimWristAtTarget(const ArmIkJob& job, HingeArm* arm) {
  const Vec3 from =
      job.rig.upper_len * arm->upper_W + job.rig.fore_len * arm->fore_W;
  const double from_m = glm::length(from);
  if (from_m < kTinyLength) return;
  // the target is never at the shoulder (Validate)
  const Vec3 p = from / from_m;
  const Vec3 q = glm::normalize(job.p_WT - job.p_WS);
  const double c = glm::dot(p, q);
  if (c > -1 + kTinyLength) {
    // shortest rotation p → q: v c + k × v + k (k·v) / (1 + c), k = p × q
    const Vec3 k = glm::cross(p, q);
    const auto swing = [&](const Vec3& v) {
      return v * c + glm::cross(k, v) + k * (glm::dot(k, v) / (1 + c));
    };
    arm->upper_W = swing(arm->upper_W);
    arm->axis_W = swing(arm->axis_W);
    arm->fore_W = swing(arm->fore_W);
  } else {
    // opposite: half a turn about an axis normal to p
    const Vec3 side = std::abs(p.x) < 0.9 ? Vec3(1, 0, 0) : Vec3(0, 1, 0);
    RotateArm(M_PI * glm::normalize(glm::cross(p, side)), arm);
  }
  UpdateWrist(job, arm);
}

Quat AlignFrames(const Vec3& a_from, const Vec3& b_from, const Vec3& a_to,
                 const Vec3& b_to) {
  const glm::dmat3 from = Frame(a_from, b_from);
  const glm::dmat3 to = Frame(a_to, b_to);
  return glm::normalize(glm::quat_cast(to * glm::transpose(from)));
}

Quat ForearmRotation(const ArmRig& rig, const Quat& R_WU, double elbow_rad) {
  const Quat hinge =
      glm::angleAxis(elbow_rad - rig.elbow_rest_rad, rig.elbow_axis_F);
  return glm::normalize(R_WU * rig.R_UF_rest * hinge);
}

ArmPose HingeArmPose(const ArmIkJob& job, const HingeArm& arm) {
  const ArmRig& rig = job.rig;
  ArmPose pose;
  pose.R_WU = AlignFrames(rig.upper_dir_U, rig.R_UF_rest * rig.elbow_axis_F,
                          arm.upper_W, arm.axis_W);
  pose.R_WF = ForearmRotation(rig, pose.R_WU, arm.elbow_rad);
  pose.R_WH = AlignFrames(rig.hand_long_H, rig.hand_back_H, job.hand_long_W,
                          job.hand_back_W);
  return pose;
}

ArmIkResult FinishHingeArm(const ArmIkJob& job, const HingeArm& arm,
                           int iterations) {
  ArmIkResult result;
  FinishArmIkResult(job, HingeArmPose(job, arm), &result);
  result.iterations = iterations;
  return result;
}

}  // namespace objik::ik::internal
