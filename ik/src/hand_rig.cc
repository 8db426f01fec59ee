// HandRig: finger rest data from a character (SPEC §5).
#include "objik/ik/hand_rig.h"

#include <algorithm>
#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>

#include "objik/ik/grasp.h"

namespace objik::ik {
namespace {

constexpr double kTinyLength = 1e-9;  // [m] below: no direction

// Unit direction of a finger bone in world: toward its first child, else
// away from its parent (a leaf continues its parent's direction).
Vec3 FingerBoneDir(const Character& c, BoneId bone) {
  const Vec3 p = c.BonePosition(bone);
  if (c.ChildCount(bone) > 0) {
    const Vec3 d = c.BonePosition(c.Child(bone, 0)) - p;
    if (glm::length(d) > kTinyLength) return glm::normalize(d);
  }
  const Vec3 d = p - c.BonePosition(c.Parent(bone));
  if (glm::length(d) > kTinyLength) return glm::normalize(d);
  return Vec3(0.0);
}

}  // namespace

HandRig BuildHandRig(const Character& c, const ArmBones& arm) {
  HandRig rig;
  for (auto& row : rig.bone) row.fill(kNoBone);
  for (auto& row : rig.R_PB_rest) row.fill(Quat(1, 0, 0, 0));
  for (auto& row : rig.p_PB_rest) row.fill(Vec3(0.0));
  const ArmRig& a = arm.rig;
  rig.p_H_palm = kWristBackFactor * a.hand_len * a.hand_long_H -
                 kWristOutFactor * a.hand_thickness * a.hand_back_H;
  if (arm.hand == kNoBone) return rig;
  const Quat R_WH = c.BoneRotation(arm.hand);
  const int fingers =
      std::min<int>(static_cast<int>(arm.fingers.size()), kPoseFingers);
  int used = 0;
  for (int f = 0; f < fingers; ++f) {
    const auto& chain = arm.fingers[f];
    const int knuckles =
        std::min<int>(static_cast<int>(chain.size()), kPoseKnuckles);
    for (int k = 0; k < knuckles; ++k) {
      const BoneId b = chain[k];
      const BoneId p = c.Parent(b);
      const Quat R_WB = c.BoneRotation(b);
      const Quat R_WP = c.BoneRotation(p);
      const Vec3 dir_W = FingerBoneDir(c, b);
      FingerBoneRest& rest = rig.fingers.bones[f][k];
      rest.R_HB = glm::normalize(glm::conjugate(R_WH) * R_WB);
      rest.dir_H = glm::length(dir_W) > 0 ? glm::conjugate(R_WH) * dir_W
                                          : a.hand_long_H;
      rig.bone[f][k] = b;
      rig.R_PB_rest[f][k] = glm::normalize(glm::conjugate(R_WP) * R_WB);
      rig.p_PB_rest[f][k] =
          glm::conjugate(R_WP) * (c.BonePosition(b) - c.BonePosition(p));
    }
    rig.fingers.knuckle_count[f] = knuckles;
    used = f + 1;
  }
  rig.fingers.finger_count = used;
  return rig;
}

std::array<std::array<Quat, kPoseKnuckles>, kPoseFingers> FingerLocalRotations(
    const HandRig& rig, const FingerRotations& rotations) {
  std::array<std::array<Quat, kPoseKnuckles>, kPoseFingers> out;
  for (int f = 0; f < kPoseFingers; ++f) {
    for (int k = 0; k < kPoseKnuckles; ++k) {
      out[f][k] = glm::normalize(rig.R_PB_rest[f][k] * rotations.q_B[f][k]);
    }
  }
  return out;
}

}  // namespace objik::ik
