// Closed-form best fit of a chain of two hinges to a target rotation.
#ifndef OBJIK_IK_TWO_HINGE_FIT_H_
#define OBJIK_IK_TWO_HINGE_FIT_H_

#include "objik/ik/types.h"

namespace objik::ik {

// A chain R = Rot(axis[0], θ0) · Rot(axis[1], θ1) (axis[1] in the frame the
// first hinge leaves), θk within [lower[k], upper[k]].
struct TwoHinges {
  Vec3 axis[2] = {{1, 0, 0}, {0, 1, 0}};  // unit axes
  double lower[2] = {-1e9, -1e9};         // angle limits [rad]
  double upper[2] = {1e9, 1e9};
};

// Result of FitTwoHinges.
struct TwoHingeAngles {
  double angle[2] = {0, 0};  // [rad], within the limits
  double error_rad = 0;      // geodesic angle between R(angle) and target
};

// The angles within the limits whose rotation is closest (geodesic angle)
// to `target`: the global optimum, in closed form. With c = cos(θ/2),
// s = sin(θ/2), the quaternion dot q(θ0, θ1) · target is the bilinear form
// (c0, s0) K (c1, s1)ᵀ of a 2×2 K, so the unconstrained optimum is K's top
// singular pair and, when that lies beyond the limits, the optimum lies on
// an edge of the limits' rectangle, where the other angle has a closed form.
// Of equally good angles (whole turns, ties) those nearest `near` are taken
// (continuity with the previous frame). No allocation.
TwoHingeAngles FitTwoHinges(const TwoHinges& hinges, const Quat& target,
                            const double near[2]);

}  // namespace objik::ik

#endif  // OBJIK_IK_TWO_HINGE_FIT_H_
