// Internal pieces of skeleton identification (SPEC §3), shared by
// skeleton.cc (spine walk, body axes), skeleton_arm.cc (arm, hand, fingers)
// and skeleton_tree.cc (the hierarchy read as an undirected tree).
#ifndef OBJIK_IK_SRC_SKELETON_INTERNAL_H_
#define OBJIK_IK_SRC_SKELETON_INTERNAL_H_

#include <string>
#include <vector>

#include "objik/ik/character.h"
#include "objik/ik/skeleton.h"
#include "objik/ik/types.h"

namespace objik::ik::skeleton_internal {

// Lengths below this are "zero" (coinciding origins, degenerate axes) [m].
inline constexpr double kTinyLength = 1e-9;
// An elbow bent more than this in the rest pose gives its own flexion plane
// and tells the front (beyond SPEC §3; 10°).
inline constexpr double kBentElbowRad = 0.17453292519943295;

// "bone 'name'", for reasons a user can act on.
std::string Named(const Character& character, BoneId bone);

// The neighbours of `bone` in the hierarchy read as an undirected tree,
// without `from`: its children, then its parent (when that is not `from`).
std::vector<BoneId> Onward(const Character& character, BoneId bone,
                           BoneId from);
// Number of bones reachable from `bone` without passing through `from`.
int BranchSize(const Character& character, BoneId bone, BoneId from);
// Canonical topology of that branch (equal strings = same shape, in any
// child order): used to find mirrored limb pairs.
std::string BranchShape(const Character& character, BoneId bone, BoneId from);
// The onward neighbour with the largest branch (first on ties); kNoBone for
// a leaf.
BoneId LargestOnward(const Character& character, BoneId bone, BoneId from);
// Unit vector of v, or zero when |v| is tiny.
Vec3 SafeNormalize(const Vec3& v);
// v made orthogonal to unit u.
Vec3 Orthogonal(const Vec3& v, const Vec3& u);

// An arm as read from its chain, before left and right are known.
struct ArmReading {
  ArmBones bones;             // ok / reason, bone ids, lengths filled
  Vec3 p_WS{0, 0, 0};         // shoulder (upper-arm origin), world
  Vec3 upper_dir_W{0, 0, 0};  // shoulder → elbow, unit
  Vec3 fore_dir_W{0, 0, 0};   // elbow → wrist, unit
  Vec3 hand_long_W{0, 0, 0};  // wrist → finger bases, unit
  bool has_thumb = false;     // >= 2 fingers: thumb_dir_W is meaningful
  // radial direction (toward the thumb side), ⟂ long, unit: along the line
  // of the non-thumb finger bases, or finger → thumb base for 2 fingers
  Vec3 thumb_dir_W{0, 0, 0};
  bool has_hinge = false;  // the host knows the elbow hinge axis
  Vec3 hinge_W{0, 0, 0};   // that axis in world (host's sign), unit
};

// Reads one arm from its first bone (a child of the arms bone): clavicles,
// upper arm (SPEC §3 85 % rule or > 1 child), forearm, twist bones, hand,
// fingers and lengths. Side-agnostic; bones.ok = false with a reason.
ArmReading ReadArm(const Character& character, BoneId first,
                   const IdentifyOptions& options);

// Completes the rest-pose rig of an arm once its side and the body axes are
// known: elbow axis, back of the hand, everything in the bones' frames.
void FinishArmRig(const Character& character, Arm side, const BodyAxes& axes,
                  ArmReading* arm);

// Decides which way the character faces along `normal` (a unit vector
// ⟂ to up and to the shoulder line): +1 / -1, or 0 when no cue decides
// (then *cue says why). Cues in order: toes/feet, thumbs, bent elbows,
// elbow hinge hints (SPEC §3; see skeleton.h).
int FacingSign(const Character& character, BoneId legs_bone,
               const std::vector<BoneId>& leg_roots, const ArmReading arms[2],
               const Vec3& normal, std::string* cue);

}  // namespace objik::ik::skeleton_internal

#endif  // OBJIK_IK_SRC_SKELETON_INTERNAL_H_
