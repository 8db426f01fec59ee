// The button press (SPEC §4 rule 5): the wrist target that puts the index
// fingertip itself on the button, with the hand turned only as far as the
// wrist's hinges allow (interaction.h).
#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>

#include "interaction.h"

namespace objik::ik::internal {
namespace {

// Fixed-point steps of the wrist target on the fingertip error.
constexpr int kPressIterations = 6;
// A fingertip this close to the button ends the iteration early [m].
constexpr double kPressTolerance_m = 1e-5;
// The wrist target moves at most this far from the thesis's [m]: what a
// wrist at its limits can miss by (about the index finger's length).
constexpr double kMaxTipShift_m = 0.08;

// The index fingertip in the hand frame with the fingers as `fingers` turn
// them (the slots the grip pose sends): down the index's bones from the
// hand, then the last phalanx (no bone of its own; IndexFinger's length)
// along the last bone's rest offset. NaN-free: a hand without an index
// gives the hand origin.
Vec3 IndexTip_H(const ArmOutputRig& rig, const SlotRotations& fingers) {
  constexpr int kIndex = 1;  // thumb first (SPEC §5)
  Vec3 p_H{0.0}, dir_B{0.0};
  Quat R_HB{1, 0, 0, 0};
  for (int k = 0; k < kPoseKnuckles; ++k) {
    const int slot = rig.finger_slot[kIndex][k];
    if (slot < 0) break;
    const ArmSlot& bone = rig.slots[slot];
    p_H += R_HB * bone.p_P_rest;
    R_HB = R_HB * fingers[slot];
    if (k > 0 && glm::length(bone.p_P_rest) > 0) {
      dir_B = glm::conjugate(bone.R_P_rest) * glm::normalize(bone.p_P_rest);
    }
  }
  return p_H + R_HB * (IndexFinger().len_m[2] * dir_B);
}

// True when the wrist's best fit for the solution has its twist at a limit
// of the twist bones (the fingertip aim then leaves the thesis's target:
// the host cannot follow a hand turned past the forearm's range).
bool TwistAtLimit(const ArmOutputRig& rig, const ArmIkResult& ik) {
  const WristHinges& w = rig.wrist;
  if (!w.ok || !rig.use_wrist_hinges) return false;
  const Quat R_FH = glm::normalize(glm::conjugate(ik.pose.R_WF) * ik.pose.R_WH);
  const WristSplit split =
      SplitWrist(rig, R_FH, ik.wrist_twist_deg * M_PI / 180);
  constexpr double kAtLimit_rad = 1e-6;
  return !split.exact && (split.twist_rad <= w.twist_lower_rad + kAtLimit_rad ||
                          split.twist_rad >= w.twist_upper_rad - kAtLimit_rad);
}

}  // namespace

Quat ReachableHand(const ArmOutputRig& rig, const ArmIkResult& ik) {
  const WristHinges& w = rig.wrist;
  if (!w.ok || !rig.use_wrist_hinges) return ik.pose.R_WH;
  const Quat R_FH = glm::normalize(glm::conjugate(ik.pose.R_WF) * ik.pose.R_WH);
  const WristSplit split =
      SplitWrist(rig, R_FH, ik.wrist_twist_deg * M_PI / 180);
  if (split.exact) return ik.pose.R_WH;
  // R_FH = R_FZ · Rot(twist_Z, τ) · Rot(first_Z, θ1) · Rot(second_1, θ2)
  const Quat R_FH_fit = w.R_FZ * glm::angleAxis(split.twist_rad, w.twist_Z) *
                        glm::angleAxis(split.first_rad, w.first_Z) *
                        glm::angleAxis(split.second_rad, w.second_1);
  return glm::normalize(ik.pose.R_WF * R_FH_fit);
}

void AimFingertip(const Context& ctx, const Interaction& in, const Sensed& st,
                  ArmSolver* s) {
  GraspResult& g = s->grasp;
  const ArmRig& rig = s->rig->bones.rig;
  if (s->closed.empty()) return;  // no fingers: nothing to aim
  const Vec3 tip_H = IndexTip_H(*s->rig, s->closed);
  // the wrist target moves by the fingertip's miss until it lands; a target
  // the arm cannot reach ends it (out of reach, SPEC §2: the thesis's
  // target stays), and so does a correction beyond kMaxTipShift_m
  Vec3 p_WT = g.p_WT;
  Vec3 p_WT_good = g.p_WT;
  for (int i = 0; i < kPressIterations; ++i) {
    const ArmIkResult ik =
        SolveArm(ctx, in, st, *s, p_WT, g.hand_long_W, g.hand_back_W);
    if (ik.status != IkStatus::kOk || !ik.reached) break;
    if (i == 0 && TwistAtLimit(*s->rig, ik)) break;
    p_WT_good = p_WT;
    const Vec3 tip = ik.p_WW + ReachableHand(*s->rig, ik) * tip_H;
    const Vec3 error = g.p_WI - tip;
    if (glm::length(error) < kPressTolerance_m) break;
    if (glm::length(p_WT + error - g.p_WT) > kMaxTipShift_m) break;
    p_WT += error;
  }
  p_WT = p_WT_good;
  // the contact the common wrist rule maps back onto that target
  g.p_WT = p_WT;
  g.p_WC = p_WT + kWristBackFactor * rig.hand_len * g.hand_long_W -
           kWristOutFactor * rig.hand_thickness * g.hand_back_W;
}

}  // namespace objik::ik::internal
