// ArmOutput: world IK rotations become parent-local SetBone rotations.
#include "objik/ik/arm_output.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>

#include "fake_character.h"
#include "objik/ik/rotation.h"
#include "objik/ik/skeleton.h"

namespace objik::ik {
namespace {

using testing::BuildHumanoidRig;
using testing::FakeCharacter;
using testing::HumanoidRigOptions;
using Twist = HumanoidRigOptions::Twist;

// Solves the right arm of `rig` for a target ahead of the shoulder.
ArmIkResult SolveRight(const FakeCharacter& rig, const Skeleton& sk,
                       const Vec3& offset) {
  const ArmBones& arm = sk.arms[ArmIndex(Arm::kRight)];
  ArmIkJob job;
  job.arm = Arm::kRight;
  job.axes = CurrentBodyAxes(sk, rig);
  job.p_WS = rig.BonePosition(arm.upper_arm);
  job.p_WT = job.p_WS + offset;
  job.hand_long_W = job.axes.forward;
  job.hand_back_W = -job.axes.right;
  job.rig = arm.rig;
  return job.Run();
}

class ArmOutputTwist : public ::testing::TestWithParam<Twist> {};

TEST_P(ArmOutputTwist, HandLandsOnTheIkRotationAndWrist) {
  HumanoidRigOptions o;
  o.twist = GetParam();
  o.scramble_frames = true;
  FakeCharacter rig = BuildHumanoidRig(o);
  const Skeleton sk = IdentifySkeleton(rig);
  ASSERT_TRUE(sk.ok) << sk.reason;
  const ArmOutputRig out = BuildArmOutputRig(rig, sk, Arm::kRight);
  ASSERT_TRUE(out.ok) << out.reason;
  EXPECT_EQ(out.twist_count, o.twist == Twist::kNone ? 0 : 1);
  const ArmBones& arm = sk.arms[0];
  for (const Vec3 offset : {Vec3(0.35, 0.05, -0.2), Vec3(0.2, 0.25, 0.1),
                            Vec3(0.1, -0.3, -0.35)}) {
    const ArmIkResult ik = SolveRight(rig, sk, offset);
    ASSERT_EQ(ik.status, IkStatus::kOk);
    SlotRotations R;
    ArmLocalFromWorld(out, ik.pose, ik.wrist_twist_deg,
                      rig.BoneRotation(rig.Parent(arm.upper_arm)), &R);
    SendSlots(&rig, out, R, kGroupAll);
    EXPECT_LT(RotationAngle(rig.BoneRotation(arm.hand), ik.pose.R_WH), 1e-9);
    EXPECT_LT(RotationAngle(rig.BoneRotation(arm.forearm), ik.pose.R_WF),
              1e-9);
    Vec3 p_WE, p_WW;
    ArmForward(arm.rig, rig.BonePosition(arm.upper_arm), ik.pose, &p_WE,
               &p_WW);
    EXPECT_LT(glm::length(rig.BonePosition(arm.hand) - p_WW), 1e-9);
    EXPECT_LT(glm::length(rig.BonePosition(arm.forearm) - p_WE), 1e-9);
    // the twist bones turn by their share of the hand twist
    for (int i = 0; i < out.twist_count; ++i) {
      const Quat R_WT = rig.BoneRotation(out.bones.twist[i]);
      EXPECT_LT(RotationAngle(R_WT, TwistBoneWorld(out, ik.pose,
                                                   ik.wrist_twist_deg, i)),
                1e-9);
      const Quat untwisted = ik.pose.R_WF * out.R_FT_rest[i];
      const double share = out.twist_share[i] * std::abs(ik.wrist_twist_deg);
      EXPECT_NEAR(RotationAngle(R_WT, untwisted) * 180 / M_PI, share, 1e-6);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(SeriesParallelNone, ArmOutputTwist,
                         ::testing::Values(Twist::kNone, Twist::kSeries,
                                           Twist::kParallel));

TEST(ArmOutput, SeriesTwistBoneCarriesTheWholeHandTwist) {
  HumanoidRigOptions o;
  o.twist = Twist::kSeries;
  FakeCharacter rig = BuildHumanoidRig(o);
  const Skeleton sk = IdentifySkeleton(rig);
  const ArmOutputRig out = BuildArmOutputRig(rig, sk, Arm::kRight);
  ASSERT_EQ(out.twist_count, 1);
  EXPECT_DOUBLE_EQ(out.twist_share[0], 1.0);
  // the hand relative to its twist parent keeps no twist about its long axis
  const ArmIkResult ik = SolveRight(rig, sk, Vec3(0.3, 0.1, -0.25));
  SlotRotations R;
  ArmLocalFromWorld(out, ik.pose, ik.wrist_twist_deg,
                    rig.BoneRotation(rig.Parent(sk.arms[0].upper_arm)), &R);
  const Quat rel = glm::conjugate(out.slots[out.hand_slot].R_P_rest) *
                   R[out.hand_slot];
  const Vec3 L = sk.arms[0].rig.hand_long_H;
  const double twist = 2 * std::atan2(glm::dot(Vec3(rel.x, rel.y, rel.z), L),
                                      rel.w);
  EXPECT_NEAR(twist, 0, 1e-9);
}

TEST(ArmOutput, ParallelTwistBoneFollowsTheForearm) {
  HumanoidRigOptions o;
  o.twist = Twist::kParallel;
  FakeCharacter rig = BuildHumanoidRig(o);
  const Skeleton sk = IdentifySkeleton(rig);
  const ArmOutputRig out = BuildArmOutputRig(rig, sk, Arm::kRight);
  ASSERT_EQ(out.twist_count, 1);
  EXPECT_FALSE(out.bones.twist_in_series);
  EXPECT_DOUBLE_EQ(out.twist_share[0], 0.5);
  const ArmIkResult ik = SolveRight(rig, sk, Vec3(0.3, 0.1, -0.25));
  SlotRotations R;
  ArmLocalFromWorld(out, ik.pose, ik.wrist_twist_deg,
                    rig.BoneRotation(rig.Parent(sk.arms[0].upper_arm)), &R);
  SendSlots(&rig, out, R, kGroupAll);
  // the translation sent puts the twist bone where the forearm carries it
  const auto& calls = rig.calls();
  const BoneId t = out.bones.twist[0];
  const auto it = std::find_if(calls.begin(), calls.end(),
                               [&](const auto& c) { return c.bone == t; });
  ASSERT_NE(it, calls.end());
  const BoneId upper = sk.arms[0].upper_arm;
  const Vec3 p_sent = rig.BonePosition(upper) +
                      rig.BoneRotation(upper) * it->translation_P;
  const Vec3 p_expected = rig.BonePosition(sk.arms[0].forearm) +
                          ik.pose.R_WF * out.p_FT_rest[0];
  EXPECT_LT(glm::length(p_sent - p_expected), 1e-9);
  EXPECT_EQ(it->flag, BoneFlag::kArm);
}

TEST(ArmOutput, FingersGetRestTimesGripRotation) {
  FakeCharacter rig = BuildHumanoidRig();
  const Skeleton sk = IdentifySkeleton(rig);
  const ArmOutputRig out = BuildArmOutputRig(rig, sk, Arm::kRight);
  ASSERT_EQ(out.hand.fingers.finger_count, 5);
  ApplyGripPoseJob job;
  job.pose = GetGripPoseData(GripPoseType::kCylinder).closed;
  job.hand_long_H = sk.arms[0].rig.hand_long_H;
  job.hand_back_H = sk.arms[0].rig.hand_back_H;
  job.fingers = out.hand.fingers;
  const FingerRotations fr = job.Run();
  ASSERT_EQ(fr.status, IkStatus::kOk);
  SlotRotations R = ReadSlotRotations(rig, out);
  FingerLocalFromGrip(out, fr, &R);
  const int s = out.finger_slot[1][1];
  ASSERT_GE(s, 0);
  EXPECT_LT(RotationAngle(R[s], out.hand.R_PB_rest[1][1] * fr.q_B[1][1]),
            1e-12);
  SendSlots(&rig, out, R, kGroupFingers);
  EXPECT_EQ(rig.calls().size(), 15u);
  EXPECT_EQ(rig.calls()[0].flag, BoneFlag::kFingers);
}

TEST(ArmOutput, RefusesAnUnidentifiedArm) {
  FakeCharacter rig = BuildHumanoidRig();
  Skeleton sk;  // not identified
  const ArmOutputRig out = BuildArmOutputRig(rig, sk, Arm::kLeft);
  EXPECT_FALSE(out.ok);
  EXPECT_FALSE(out.reason.empty());
}

}  // namespace
}  // namespace objik::ik
