// The finger rest data a grip pose needs (SPEC §5), measured from a
// character's rest pose: HandFingerRig for ApplyGripPoseJob plus what is
// needed to send the result back with SetBone.
#ifndef OBJIK_IK_HAND_RIG_H_
#define OBJIK_IK_HAND_RIG_H_

#include <array>

#include "objik/ik/character.h"
#include "objik/ik/grip_pose.h"
#include "objik/ik/skeleton.h"
#include "objik/ik/types.h"

namespace objik::ik {

// Per finger bone (thumb first, <= kPoseKnuckles each), measured once.
struct HandRig {
  HandFingerRig fingers;  // rest data in the hand frame (ApplyGripPoseJob)
  // Bone ids (kNoBone where unused).
  std::array<std::array<BoneId, kPoseKnuckles>, kPoseFingers> bone;
  // Rest rotation of each bone in its parent's frame.
  std::array<std::array<Quat, kPoseKnuckles>, kPoseFingers> R_PB_rest;
  // Rest origin of each bone in its parent's frame [m].
  std::array<std::array<Vec3, kPoseKnuckles>, kPoseFingers> p_PB_rest;
  // Palm point (where the object touches, SPEC §4: 75 % of the hand length
  // along the long axis, half the thickness toward the palm), hand frame [m].
  Vec3 p_H_palm{0.0};
};

// Measures the fingers of `arm` in the character's current pose (take the
// rest pose, as IdentifySkeleton). Fingers beyond kPoseFingers and knuckles
// beyond kPoseKnuckles are left out (the host's pose stays on them). Never
// throws; a hand without fingers gives finger_count = 0.
HandRig BuildHandRig(const Character& character, const ArmBones& arm);

// Parent-local rotations of the finger bones for a grip result:
// R_PB = R_PB_rest * q_B (grip_pose.h). (kPoseFingers x kPoseKnuckles)
std::array<std::array<Quat, kPoseKnuckles>, kPoseFingers> FingerLocalRotations(
    const HandRig& rig, const FingerRotations& rotations);

}  // namespace objik::ik

#endif  // OBJIK_IK_HAND_RIG_H_
