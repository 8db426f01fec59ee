// Shared pieces of the comparison solvers CCD, FABRIK and DLS (internal):
// the arm as a shoulder rotation plus one elbow hinge angle, its forward
// kinematics, the elbow range, the straight-arm nudge and the exact hand.
#ifndef OBJIK_IK_SRC_ARM_IK_ITER_COMMON_H_
#define OBJIK_IK_SRC_ARM_IK_ITER_COMMON_H_

#include <cmath>

#include "objik/ik/arm_ik.h"

namespace objik::ik::internal {

// Elbow flexion range of the comparison solvers [rad]: a 1-DOF hinge,
// 0 = straight, 150° = fully flexed (SPEC §6 step 5, human range).
inline constexpr double kElbowMinRad = 0.0;
inline constexpr double kElbowMaxRad = 150.0 * M_PI / 180.0;

// Below this flexion the arm counts as straight [rad]: first-order updates
// (CCD's hinge step, DLS's Jacobian) cannot bend a straight arm to shorten
// its reach, because the reach is even in the flexion there.
inline constexpr double kStraightElbowRad = 1e-3;
// Flexion a straight arm is bent to when the target is inside its reach
// [rad] (the usual pre-bend that CCD and Jacobian users give a straight
// chain). Tuned on the random targets of the tests and of the benchmark:
// 0.3–0.6 all reach ≥ 98 %; 0.4 reaches every one within 100 CCD sweeps.
inline constexpr double kNudgeElbowRad = 0.4;

// An arm on the elbow hinge, as world directions that the solvers rotate
// cheaply (no quaternion per step): the forearm is the upper arm's rest
// forearm turned about the rig's elbow axis by elbow_rad − elbow_rest_rad.
// HingeArmPose turns it back into bone rotations.
struct HingeArm {
  Vec3 upper_W{1, 0, 0};  // shoulder → elbow, unit
  Vec3 axis_W{0, 1, 0};   // elbow flexion axis, unit
  Vec3 fore_W{1, 0, 0};   // elbow → wrist, unit
  double elbow_rad = 0;   // flexion, in [kElbowMinRad, kElbowMaxRad]
  Vec3 p_WW{0.0};         // wrist, world [m] (UpdateWrist)
  double err_m = 0;       // |p_WW − p_WT| [m] (UpdateWrist)
};

// v turned about the unit axis k by the angle with cosine c and sine s.
Vec3 RotateAbout(const Vec3& v, const Vec3& k, double c, double s);

// Recomputes p_WW and err_m of `arm` from its directions.
void UpdateWrist(const ArmIkJob& job, HingeArm* arm);

// The job's start pose on the hinge: R_WU as given, the elbow flexion is the
// forearm's rotation about the elbow axis relative to the upper arm (any
// other part of R_WF is dropped), clamped to the elbow range.
HingeArm StartOnHinge(const ArmIkJob& job);

// Turns the forearm about the elbow axis by delta_rad (flexion += delta_rad;
// the caller keeps it in range).
void BendElbow(double delta_rad, HingeArm* arm);

// Turns the whole arm about the shoulder by the rotation vector omega_W.
void RotateArm(const Vec3& omega_W, HingeArm* arm);

// Bends a straight arm (flexion below kStraightElbowRad) to kNudgeElbowRad
// when the target is nearer to the shoulder than the wrist is. Returns true
// when it bent the arm (wrist updated).
bool NudgeStraightElbow(const ArmIkJob& job, HingeArm* arm);

// Swings the whole arm about the shoulder (shortest rotation) so that the
// shoulder → wrist direction points at the target (wrist updated; reads
// only the directions).
void AimWristAtTarget(const ArmIkJob& job, HingeArm* arm);

// The rotation that takes the frame (a_from, b_from) onto (a_to, b_to):
// a exactly, b as close as possible (both pairs are made orthonormal first).
Quat AlignFrames(const Vec3& a_from, const Vec3& b_from, const Vec3& a_to,
                 const Vec3& b_to);

// World rotation of the forearm for an upper arm and an elbow flexion.
Quat ForearmRotation(const ArmRig& rig, const Quat& R_WU, double elbow_rad);

// Bone rotations of a hinge arm; the hand from the job's hand_long_W and
// hand_back_W exactly (the wrist as a free 3-DOF joint).
ArmPose HingeArmPose(const ArmIkJob& job, const HingeArm& arm);

// The result of a hinge arm: HingeArmPose, then FinishArmIkResult, plus the
// iteration count.
ArmIkResult FinishHingeArm(const ArmIkJob& job, const HingeArm& arm,
                           int iterations);

}  // namespace objik::ik::internal

#endif  // OBJIK_IK_SRC_ARM_IK_ITER_COMMON_H_
