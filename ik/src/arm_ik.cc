#include "objik/ik/arm_ik.h"

#include <algorithm>
#include <cmath>
#include <glm/gtx/quaternion.hpp>

#include "arm_ik_solvers.h"
#include "arm_ik_validate.h"
#include "fast_atan2.h"

namespace objik::ik {
namespace {

constexpr double kRadToDeg = 180.0 / M_PI;

// Signed angle of the rotation about `axis` left in q (its twist) [rad],
// in [−π, π] whatever the sign of q.
double TwistAngle(const Quat& q, const Vec3& axis) {
  const double sign = q.w < 0 ? -1.0 : 1.0;
  return 2 * internal::FastAtan2(sign * glm::dot(Vec3(q.x, q.y, q.z), axis),
                                 sign * q.w);
}

}  // namespace

const char* IkMethodName(IkMethod method) {
  switch (method) {
    case IkMethod::kAnalytic:
      return "analytic";
    case IkMethod::kCcd:
      return "ccd";
    case IkMethod::kFabrik:
      return "fabrik";
    case IkMethod::kDls:
      return "dls";
  }
  return "unknown";
}

bool ArmIkJob::Validate() const {
  return internal::ValidArmIkJobExceptRig(*this) & internal::ValidArmRig(rig);
}

ArmIkResult ArmIkJob::Run() const {
  // (the analytic solver validates by itself: the rig once per rig)
  if (method == IkMethod::kAnalytic) return internal::SolveAnalytic(*this);
  if (!Validate()) return ArmIkResult{};
  switch (method) {
    case IkMethod::kAnalytic:
      break;
    case IkMethod::kCcd:
      return internal::SolveCcd(*this);
    case IkMethod::kFabrik:
      return internal::SolveFabrik(*this);
    case IkMethod::kDls:
      return internal::SolveDls(*this);
  }
  return ArmIkResult{};
}

void ArmForward(const ArmRig& rig, const Vec3& p_WS, const ArmPose& pose,
                Vec3* p_WE, Vec3* p_WW) {
  *p_WE = p_WS + pose.R_WU * rig.upper_dir_U * rig.upper_len;
  *p_WW = *p_WE + pose.R_WF * rig.fore_dir_F * rig.fore_len;
}

WristAngles ComputeWristAngles(Arm arm, const ArmRig& rig,
                               const ArmPose& pose) {
  // the hand relative to the neutral hand, in the hand frame
  const Quat neutral_WH = pose.R_WF * rig.R_FH_rest;
  const Quat R_rel = glm::conjugate(neutral_WH) * pose.R_WH;
  const Vec3 L = rig.hand_long_H;
  const Vec3 B = rig.hand_back_H;
  const Vec3 U = (arm == Arm::kLeft ? -1.0 : 1.0) * glm::cross(L, B);
  // where the fingers point now: extension and deviation
  const Vec3 l = R_rel * L;
  const double l_long = glm::dot(l, L);
  const double l_back = glm::dot(l, B);
  WristAngles angles;
  // (FastAtan2: within 2.3e-15 rad of std::atan2, a quarter of the cost)
  angles.ext_deg = internal::FastAtan2(l_back, l_long) * kRadToDeg;
  angles.ulnar_deg =
      internal::FastAtan2(glm::dot(l, U),
                          std::sqrt(l_long * l_long + l_back * l_back)) *
      kRadToDeg;
  // twist: what is left after the shortest swing that takes L to l. With
  // R_rel = swing · twist, the swing's axis ⟂ L and its w ≥ 0, the twist
  // angle is read off R_rel directly (swing–twist decomposition).
  angles.twist_deg = TwistAngle(R_rel, L) * kRadToDeg;
  return angles;
}

void FinishArmIkResult(const ArmIkJob& job, const ArmPose& pose,
                       ArmIkResult* result) {
  result->status = IkStatus::kOk;
  result->pose = pose;
  ArmForward(job.rig, job.p_WS, pose, &result->p_WE, &result->p_WW);
  const double tolerance =
      job.method == IkMethod::kAnalytic ? 1e-9 : job.tolerance_m;
  result->reached = glm::length(result->p_WW - job.p_WT) <= tolerance;
  const Vec3 upper = pose.R_WU * job.rig.upper_dir_U;
  const Vec3 fore = pose.R_WF * job.rig.fore_dir_F;
  // the angle between the bones (atan2 of |cross| and dot: accurate also
  // near straight, where acos of a dot product is not)
  result->elbow_flex_deg =
      internal::FastAtan2(glm::length(glm::cross(upper, fore)),
                          glm::dot(upper, fore)) *
      kRadToDeg;
  const WristAngles wrist = ComputeWristAngles(job.arm, job.rig, pose);
  result->wrist_ext_deg = wrist.ext_deg;
  result->wrist_ulnar_deg = wrist.ulnar_deg;
  result->wrist_twist_deg = wrist.twist_deg;
}

}  // namespace objik::ik
