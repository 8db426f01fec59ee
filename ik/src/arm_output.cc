// Arm output: world IK rotations to parent-local SetBone rotations.
#include "objik/ik/arm_output.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>

#include "arm_output_wrist.h"

namespace objik::ik {
namespace {

constexpr double kDegToRad = M_PI / 180.0;

// Rest rotation and translation of `bone` in its parent's frame.
ArmSlot MakeSlot(const Character& c, BoneId bone, SlotGroup group,
                 BoneFlag flag) {
  ArmSlot slot;
  slot.bone = bone;
  slot.group = group;
  slot.flag = flag;
  const BoneId parent = c.Parent(bone);
  const Quat R_WP = c.BoneRotation(parent);
  slot.R_P_rest = glm::normalize(glm::conjugate(R_WP) * c.BoneRotation(bone));
  slot.p_P_rest =
      glm::conjugate(R_WP) * (c.BonePosition(bone) - c.BonePosition(parent));
  return slot;
}

// Twist bones in the order their shares grow: series as found (forearm
// outward), parallel by distance from the elbow.
std::vector<BoneId> OrderedTwist(const Character& c, const ArmBones& arm) {
  std::vector<BoneId> twist = arm.twist;
  if (!arm.twist_in_series) {
    const Vec3 p_E = c.BonePosition(arm.forearm);
    std::stable_sort(twist.begin(), twist.end(), [&](BoneId a, BoneId b) {
      return glm::length(c.BonePosition(a) - p_E) <
             glm::length(c.BonePosition(b) - p_E);
    });
  }
  return twist;
}

// The axis twist bone `t` turns about, forearm frame: its hinge axis when
// it has exactly one (a hinge cannot follow a twist about another axis; a
// MuJoCo forearm-twist hinge lies along the forearm, which can be several
// degrees off the hand's long axis), else the neutral hand's long axis.
Vec3 TwistAxis(const Character& c, const ArmBones& b, BoneId t,
               const Quat& R_FT_rest) {
  const ArmRig& a = b.rig;
  const Vec3 L_F = glm::normalize(a.R_FH_rest * a.hand_long_H);
  Vec3 axis_T(0.0);
  if (!c.BoneHingeAxis(t, &axis_T) || glm::length(axis_T) < 1e-9) return L_F;
  const Vec3 axis_F = glm::normalize(R_FT_rest * axis_T);
  return glm::dot(axis_F, L_F) < 0 ? -axis_F : axis_F;
}

}  // namespace

ArmOutputRig BuildArmOutputRig(const Character& c, const Skeleton& skeleton,
                               Arm arm) {
  ArmOutputRig rig;
  rig.arm = arm;
  rig.bones = skeleton.arms[ArmIndex(arm)];
  const ArmBones& b = rig.bones;
  if (!b.ok || b.upper_arm == kNoBone || b.forearm == kNoBone ||
      b.hand == kNoBone || c.Parent(b.upper_arm) == kNoBone) {
    rig.reason = b.reason.empty() ? "arm not identified" : b.reason;
    return rig;
  }
  rig.bones.twist = OrderedTwist(c, b);
  rig.slots.push_back(MakeSlot(c, b.upper_arm, kGroupArm, BoneFlag::kArm));
  rig.slots.push_back(MakeSlot(c, b.forearm, kGroupArm, BoneFlag::kArm));
  const Quat R_WF = c.BoneRotation(b.forearm);
  const int n = static_cast<int>(rig.bones.twist.size());
  rig.twist_count = n;
  for (int i = 0; i < n; ++i) {
    const BoneId t = rig.bones.twist[i];
    rig.slots.push_back(MakeSlot(c, t, kGroupTwist, BoneFlag::kArm));
    rig.R_FT_rest.push_back(
        glm::normalize(glm::conjugate(R_WF) * c.BoneRotation(t)));
    rig.p_FT_rest.push_back(glm::conjugate(R_WF) *
                            (c.BonePosition(t) - c.BonePosition(b.forearm)));
    rig.twist_share.push_back(b.twist_in_series ? (i + 1.0) / n
                                                : (i + 1.0) / (n + 1));
    rig.twist_axis_F.push_back(TwistAxis(c, b, t, rig.R_FT_rest.back()));
  }
  rig.hand_slot = static_cast<int>(rig.slots.size());
  rig.slots.push_back(MakeSlot(c, b.hand, kGroupHand, BoneFlag::kHand));
  rig.wrist = internal::MeasureWristHinges(c, rig);
  rig.shoulder = internal::MeasureShoulderHinges(c, rig);
  rig.hand = BuildHandRig(c, b);
  for (auto& row : rig.finger_slot) row.fill(-1);
  for (int f = 0; f < rig.hand.fingers.finger_count; ++f) {
    for (int k = 0; k < rig.hand.fingers.knuckle_count[f]; ++k) {
      rig.finger_slot[f][k] = static_cast<int>(rig.slots.size());
      ArmSlot slot;
      slot.bone = rig.hand.bone[f][k];
      slot.group = kGroupFingers;
      slot.flag = BoneFlag::kFingers;
      slot.R_P_rest = rig.hand.R_PB_rest[f][k];
      slot.p_P_rest = rig.hand.p_PB_rest[f][k];
      rig.slots.push_back(slot);
    }
  }
  rig.ok = true;
  return rig;
}

Quat TwistBoneWorld(const ArmOutputRig& rig, const ArmPose& pose,
                    double wrist_twist_deg, int i) {
  // the bone's twist axis (its hinge, else the neutral hand's long axis)
  const ArmRig& a = rig.bones.rig;
  const Vec3 axis_F = i < static_cast<int>(rig.twist_axis_F.size())
                          ? rig.twist_axis_F[i]
                          : glm::normalize(a.R_FH_rest * a.hand_long_H);
  const double angle = rig.twist_share[i] * wrist_twist_deg * kDegToRad;
  return glm::normalize(pose.R_WF * glm::angleAxis(angle, axis_F) *
                        rig.R_FT_rest[i]);
}

void ArmLocalFromWorld(const ArmOutputRig& rig, const ArmPose& pose,
                       double ik_twist_deg, const Quat& R_W_parent,
                       SlotRotations* out) {
  const double wrist_twist_deg = OutputTwistDeg(rig, pose, ik_twist_deg);
  out->resize(rig.slots.size(), Quat(1, 0, 0, 0));
  SlotRotations& R = *out;
  R[0] = glm::normalize(glm::conjugate(R_W_parent) * pose.R_WU);
  R[1] = glm::normalize(glm::conjugate(pose.R_WU) * pose.R_WF);
  // twist bones: series hang on each other from the forearm, parallel on
  // the upper arm (they get the forearm's rotation explicitly, SPEC §3)
  const bool series = rig.bones.twist_in_series;
  Quat R_W_prev = series ? pose.R_WF : pose.R_WU;
  for (int i = 0; i < rig.twist_count; ++i) {
    const Quat R_WT = TwistBoneWorld(rig, pose, wrist_twist_deg, i);
    R[2 + i] = glm::normalize(glm::conjugate(R_W_prev) * R_WT);
    if (series) R_W_prev = R_WT;
  }
  // the hand carries the rest, so its world rotation is R_WH exactly
  const Quat R_W_hand_parent = series ? R_W_prev : pose.R_WF;
  R[rig.hand_slot] =
      glm::normalize(glm::conjugate(R_W_hand_parent) * pose.R_WH);
}

void FingerLocalFromGrip(const ArmOutputRig& rig,
                         const FingerRotations& rotations, SlotRotations* out) {
  out->resize(rig.slots.size(), Quat(1, 0, 0, 0));
  const auto local = FingerLocalRotations(rig.hand, rotations);
  for (int f = 0; f < kPoseFingers; ++f) {
    for (int k = 0; k < kPoseKnuckles; ++k) {
      const int s = rig.finger_slot[f][k];
      if (s >= 0) (*out)[s] = local[f][k];
    }
  }
}

SlotRotations ReadSlotRotations(const Character& c, const ArmOutputRig& rig) {
  SlotRotations R(rig.slots.size());
  for (size_t i = 0; i < rig.slots.size(); ++i) {
    const BoneId b = rig.slots[i].bone;
    R[i] = glm::normalize(glm::conjugate(c.BoneRotation(c.Parent(b))) *
                          c.BoneRotation(b));
  }
  return R;
}

void SendSlots(Character* c, const ArmOutputRig& rig,
               const SlotRotations& rotations, unsigned groups) {
  const Arm arm = rig.arm;
  for (size_t i = 0; i < rig.slots.size() && i < rotations.size(); ++i) {
    const ArmSlot& s = rig.slots[i];
    if ((s.group & groups) == 0) continue;
    Vec3 p_P = s.p_P_rest;
    const int t = static_cast<int>(i) - 2;
    if (s.group == kGroupTwist && !rig.bones.twist_in_series) {
      p_P = rig.slots[1].p_P_rest + rotations[1] * rig.p_FT_rest[t];
    }
    c->SetBone(s.bone, p_P, rotations[i], s.flag, arm);
  }
}

Vec3 PalmPoint(const ArmOutputRig& rig, const Vec3& p_WW, const Quat& R_WH) {
  return p_WW + R_WH * rig.hand.p_H_palm;
}

void ForwardSlots(const ArmOutputRig& rig, const Vec3& p_WS,
                  const Quat& R_W_parent, const SlotRotations& R, Vec3* p_WW,
                  Quat* R_WH) {
  const Quat R_WU = glm::normalize(R_W_parent * R[0]);
  const Quat R_WF = glm::normalize(R_WU * R[1]);
  const Vec3 p_WE = p_WS + R_WU * rig.slots[1].p_P_rest;
  // the hand hangs on the last series twist bone, else on the forearm
  Vec3 p = p_WE;
  Quat R_WP = R_WF;
  if (rig.bones.twist_in_series) {
    for (int i = 0; i < rig.twist_count; ++i) {
      p += R_WP * rig.slots[2 + i].p_P_rest;
      R_WP = glm::normalize(R_WP * R[2 + i]);
    }
  }
  *p_WW = p + R_WP * rig.slots[rig.hand_slot].p_P_rest;
  *R_WH = glm::normalize(R_WP * R[rig.hand_slot]);
}

}  // namespace objik::ik
