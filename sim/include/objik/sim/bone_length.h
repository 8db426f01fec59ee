// Bone lengths of MuJoCo bodies (SPEC §1: origin to child origin; leaves
// from their geoms).
#ifndef OBJIK_SIM_BONE_LENGTH_H_
#define OBJIK_SIM_BONE_LENGTH_H_

#include <mujoco/mujoco.h>

namespace objik::sim {

// Length of the bone of `body` [m]: the distance from its origin to the
// farthest child origin; for a leaf, how far its geoms reach along the
// direction it hangs off its parent (or their farthest extent when it sits
// on the parent's origin); 0 for a leaf without geoms.
double BodyBoneLength(const mjModel* m, int body);

}  // namespace objik::sim

#endif  // OBJIK_SIM_BONE_LENGTH_H_
