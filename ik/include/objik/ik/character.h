// The character interface of SPEC §1 (the thesis's IKCharBase): everything the
// IK layer knows about a skeleton. A host (MuJoCo in sim/, a game engine
// elsewhere) implements it.
#ifndef OBJIK_IK_CHARACTER_H_
#define OBJIK_IK_CHARACTER_H_

#include <array>
#include <string>

#include "objik/ik/types.h"

namespace objik::ik {

// Most hinges a bone's joint chain may have (Character::BoneHinges).
inline constexpr int kMaxBoneHinges = 3;

// The hinges a bone turns about, in the order they are applied: its
// parent-local rotation is R_P_zero · Rot(axis[0], θ0) · Rot(axis[1], θ1) · …,
// each axis in the frame the hinges before it leave (so the last one is in
// the bone's own frame). Angles θ in [lower_rad, upper_rad].
struct HingeChain {
  int count = 0;              // 1 .. kMaxBoneHinges
  Quat R_P_zero{1, 0, 0, 0};  // parent-local rotation at every angle 0
  std::array<Vec3, kMaxBoneHinges> axis{};         // unit axes
  std::array<double, kMaxBoneHinges> lower_rad{};  // angle limits [rad]
  std::array<double, kMaxBoneHinges> upper_rad{};
};

// A skeleton the IK layer can read and drive. Bone ids are dense in
// [0, BoneCount()). All positions and rotations are in the world frame unless
// the name says otherwise.
class Character {
 public:
  virtual ~Character() = default;

  // Number of bones; ids are 0 .. BoneCount() - 1.
  virtual int BoneCount() const = 0;
  // Human-readable bone name (for reports and JSON; never used for logic).
  virtual std::string BoneName(BoneId bone) const = 0;

  // World position of the bone's origin (its joint) [m].
  virtual Vec3 BonePosition(BoneId bone) const = 0;
  // World rotation of the bone frame.
  virtual Quat BoneRotation(BoneId bone) const = 0;
  // Bone length [m]: origin to the first child's origin; for a leaf bone, the
  // extent of its geometry along the direction from its parent.
  virtual double BoneLength(BoneId bone) const = 0;

  // World pose of the character as a whole (its root frame).
  virtual Vec3 Position() const = 0;
  virtual Quat Rotation() const = 0;

  // The hierarchy: root bone, children of a bone in a stable order.
  virtual BoneId RootBone() const = 0;
  virtual int ChildCount(BoneId bone) const = 0;
  virtual BoneId Child(BoneId bone, int index) const = 0;
  // Parent of a bone; kNoBone for the root.
  virtual BoneId Parent(BoneId bone) const = 0;

  // The one output (SPEC §1): sets a bone's rotation relative to its parent
  // bone's frame (the parent-local rotation, as in Cal3D), with weight 1 so it
  // overrides the animation. `translation_P` is the bone origin in the parent
  // frame; hosts whose joints cannot translate ignore it. `flag` and `arm` say
  // which part of which arm the bone belongs to.
  virtual void SetBone(BoneId bone, const Vec3& translation_P,
                       const Quat& rotation_P, BoneFlag flag, Arm arm) = 0;

  // Optional hint: when a bone turns about a single hinge (an elbow, a
  // knuckle), its axis in the bone's own frame. Hosts that do not know
  // return false and the IK infers the axis from the rest pose.
  virtual bool BoneHingeAxis(BoneId /*bone*/, Vec3* /*axis_B*/) const {
    return false;
  }

  // Optional hint: when a bone turns only about 1-3 hinges (a wrist's
  // flexion then deviation, a forearm twist), their axes, order and limits,
  // so the IK can send rotations the joints take exactly (SPEC §6 step 5).
  // Hosts that do not know, or whose bone has other joints, return false.
  virtual bool BoneHinges(BoneId /*bone*/, HingeChain* /*chain*/) const {
    return false;
  }

  // Called once before the bones of a frame are sent (optional).
  virtual void StartFrame() {}
};

}  // namespace objik::ik

#endif  // OBJIK_IK_CHARACTER_H_
