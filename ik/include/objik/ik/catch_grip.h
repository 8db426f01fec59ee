// The grip a catcher takes from the hand's approach side (issue 6 §4: "a
// grip that the primitive allows from the hand's approach side").
//
// SPEC §4 orients a grip from the shoulder, which suits an object at rest.
// A caught object arrives from its flight direction and must land in the
// palm. The sphere primitive allows any grip around its centre and, with
// `direction` != 0, puts the primitive's normal through the back of the
// hand (SPEC §2); the catch grip turns that normal to the object's flight
// direction, so the palm faces the incoming ball. The other primitives fix
// the palm's side by their geometry (cylinder axis, box faces, edge): they
// are taken as they are and judged by their approach cosine.
#ifndef OBJIK_IK_CATCH_GRIP_H_
#define OBJIK_IK_CATCH_GRIP_H_

#include <iterator>

#include "objik/ik/primitive.h"
#include "objik/ik/types.h"

namespace objik::ik {

// A primitive as the catcher offers it to the grasp, and its direction.
struct CatchGrip {
  Primitive primitive;
  int direction = 0;  // NewInteraction's / GraspJob's direction
};

// The catch grip of `primitive` on an object at orientation R_WO with the
// back of the hand along `back_W` (unit, world; the flight direction or a
// direction near it). A sphere gets its normal (frame z) along back_W,
// seen from the object frame, and direction 1: the palm at the ball's side
// that faces −back_W. Any other primitive (or a zero back_W) is returned
// as is with direction 0.
CatchGrip CatchGripOf(const Primitive& primitive, const Quat& R_WO,
                      const Vec3& back_W);

// Candidate back-of-hand directions for a sphere's catch grip: the flight
// direction itself, then rings tilted kCatchTiltsDeg from it (so the wrist
// can take one of them), kCatchAzimuths per ring.
inline constexpr double kCatchTiltsDeg[] = {10, 20, 30, 40, 50,
                                            60, 70, 80, 90, 100};
inline constexpr int kCatchAzimuths = 12;
inline constexpr int kCatchNormals =
    1 + static_cast<int>(std::size(kCatchTiltsDeg)) * kCatchAzimuths;
// Candidate i in [0, kCatchNormals) around unit `incoming_W`.
Vec3 CatchNormal(const Vec3& incoming_W, int i);

}  // namespace objik::ik

#endif  // OBJIK_IK_CATCH_GRIP_H_
