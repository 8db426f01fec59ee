// What the viewer draws of the IK for every grip primitive: the contact frame
// and the wrist target the nearer arm would get (SPEC §4).
#ifndef OBJIK_EXP_SRC_GRASP_DECORATIONS_H_
#define OBJIK_EXP_SRC_GRASP_DECORATIONS_H_

#include <vector>

#include "objik/ik/skeleton.h"
#include "objik/sim/render/decor.h"
#include "objik/sim/world.h"

namespace objik::exp {

// Identifies every character of the world (IdentifySkeleton), with the
// scene's `objik_hand_thickness` numeric as the palm thickness when present.
std::vector<ik::Skeleton> IdentifyAll(sim::World& world);

// Adds, for each object primitive and each identified character, the
// contact frame (arrows: red = hand long axis, green = back of the hand,
// blue = thumb side) and the wrist target (a sphere) for the arm whose
// shoulder is nearer the object.
void AddGraspDecorations(const sim::World& world,
                         const std::vector<ik::Skeleton>& skeletons,
                         sim::Decorations* decor);

}  // namespace objik::exp

#endif  // OBJIK_EXP_SRC_GRASP_DECORATIONS_H_
