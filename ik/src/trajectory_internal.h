// Helpers shared by the trajectory sources (not part of the public API).
#ifndef OBJIK_IK_SRC_TRAJECTORY_INTERNAL_H_
#define OBJIK_IK_SRC_TRAJECTORY_INTERNAL_H_

#include "objik/ik/trajectory.h"

namespace objik::ik::internal {

// Unit quaternion of a rotation vector r (axis × angle [rad]).
Quat ExpRotation(const Vec3& r);

// One step of the torque-free rigid rotation in the principal frame I, as
// MuJoCo's Euler step: ω += dt I⁻¹ (−ω × Iω), then q ← q ⊗ exp(½ ω dt).
void RigidStep(const Vec3& inertia_I, double dt, Quat* q_WI, Vec3* w_I);

// Fits a constant world angular velocity to the orientations in `window`
// (anchored at the newest observation's time). False when fewer than two
// observations carry an orientation. Successive orientations must differ by
// less than π (the rotation is unwrapped step by step).
bool FitSpin(const ObservationWindow& window, const FitOptions& options,
             SpinPath* spin);

// Real roots of c3 x³ + c2 x² + c1 x + c0 = 0 (any leading coefficient,
// including 0), unsorted, written to roots[0..2]; returns their count
// (0 when every coefficient is 0).
int RealCubicRoots(double c3, double c2, double c1, double c0, double roots[3]);

}  // namespace objik::ik::internal

#endif  // OBJIK_IK_SRC_TRAJECTORY_INTERNAL_H_
