// The checks of ArmIkJob::Validate (internal), inline: the analytic solver
// runs them on every solve.
#ifndef OBJIK_IK_SRC_ARM_IK_VALIDATE_H_
#define OBJIK_IK_SRC_ARM_IK_VALIDATE_H_

#include <cmath>

#include "objik/ik/arm_ik.h"
#include "swivel.h"
#include "validate_util.h"

namespace objik::ik::internal {

inline constexpr double kMinTargetDistance = 1e-9;  // [m]

// The checks below combine with `&` rather than `&&`: a valid job (the step
// loop's case) runs every check anyway, so straight-line code without a
// branch per check costs less; they accept and refuse exactly what the
// short-circuit chain did.

// 0 for a finite v, NaN otherwise (0 · ±inf and 0 · NaN are NaN); sums of
// these are 0 exactly when every term is finite.
inline double NotFinite(const Vec3& v) { return 0 * v.x + 0 * v.y + 0 * v.z; }

inline double NotFinite(const Quat& q) {
  return (0 * q.w + 0 * q.x) + (0 * q.y + 0 * q.z);
}

// |v| within kUnitTolerance of 1 (|v|² − 1 ≈ 2(|v| − 1); no square
// root). False for a non-finite v (the comparison with NaN fails).
inline bool Unit(const Vec3& v) {
  return std::abs(glm::dot(v, v) - 1) < 2 * kUnitTolerance;
}

// |a · b| below kUnitTolerance; false for a non-finite a or b.
inline bool Orthogonal(const Vec3& a, const Vec3& b) {
  return std::abs(glm::dot(a, b)) < kUnitTolerance;
}

// Unit body axes, pairwise orthogonal.
inline bool ValidAxes(const BodyAxes& axes) {
  return Unit(axes.right) & Unit(axes.up) & Unit(axes.forward) &
         Orthogonal(axes.right, axes.up) & Orthogonal(axes.up, axes.forward) &
         Orthogonal(axes.right, axes.forward);
}

// The rig half of ArmIkJob::Validate.
inline bool ValidArmRig(const ArmRig& rig) {
  return Unit(rig.upper_dir_U) & Unit(rig.fore_dir_F) & Unit(rig.elbow_axis_F) &
         Unit(rig.hand_long_H) & Unit(rig.hand_back_H) &
         Orthogonal(rig.hand_long_H, rig.hand_back_H) &
         (NotFinite(rig.R_UF_rest) + NotFinite(rig.R_FH_rest) +
              0 * rig.elbow_rest_rad ==
          0) &
         (rig.upper_len > 0) & (rig.fore_len > 0) & (rig.hand_len >= 0) &
         (rig.hand_thickness >= 0);
}

// The rest of ArmIkJob::Validate.
inline bool ValidArmIkJobExceptRig(const ArmIkJob& job) {
  const Vec3 p_ST = job.p_WT - job.p_WS;
  bool ok = (job.arm == Arm::kRight) | (job.arm == Arm::kLeft);
  ok &= ValidAxes(job.axes);
  ok &= Unit(job.hand_long_W) & Unit(job.hand_back_W) &
        Orthogonal(job.hand_long_W, job.hand_back_W);
  ok &= NotFinite(job.p_WS) + NotFinite(job.p_WT) == 0;
  // |p_ST| ≥ kMinTargetDistance, squared (false for NaN)
  ok &= glm::dot(p_ST, p_ST) >= kMinTargetDistance * kMinTargetDistance;
  // NaN (the SPEC rule) or within the swivel range (false for ±inf)
  ok &= !(job.swivel_deg < kMinSwivelDeg) & !(job.swivel_deg > kMaxSwivelDeg);
  if (job.method != IkMethod::kAnalytic) {
    ok &= (job.tolerance_m > 0) & (job.max_iterations >= 1) &
          (NotFinite(job.start.R_WU) + NotFinite(job.start.R_WF) +
               NotFinite(job.start.R_WH) ==
           0);
  }
  return ok;
}

}  // namespace objik::ik::internal

#endif  // OBJIK_IK_SRC_ARM_IK_VALIDATE_H_
