// Small rotation helpers shared by the IK layer and its hosts.
#ifndef OBJIK_IK_ROTATION_H_
#define OBJIK_IK_ROTATION_H_

#include "objik/ik/types.h"

namespace objik::ik {

// Rotation vector (unit axis × angle [rad]) of a unit quaternion, taking the
// shorter way round (angle in [0, pi]).
Vec3 RotationVector(Quat q);

// Geodesic angle between two rotations [rad], in [0, pi].
double RotationAngle(const Quat& a, const Quat& b);

}  // namespace objik::ik

#endif  // OBJIK_IK_ROTATION_H_
