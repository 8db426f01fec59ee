// The wrist split over the host's hinges (Character::BoneHinges): forearm
// twist, then the hand's two hinges, as the MJCF humanoid has them.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>
#include <random>

#include "fake_character.h"
#include "objik/ik/arm_output.h"
#include "objik/ik/grasp_choice.h"
#include "objik/ik/rotation.h"
#include "objik/ik/skeleton.h"
#include "wrist_rig.h"

namespace objik::ik {
namespace {

using testing::BuildHumanoidRig;
using testing::FakeCharacter;
using testing::HumanoidRigOptions;
using Twist = HumanoidRigOptions::Twist;

constexpr double kDeg = M_PI / 180;

using testing::WristRig;

TEST(ArmOutputWrist, MeasuredOnlyWhenTheHostDescribesTheHinges) {
  WristRig described;
  EXPECT_TRUE(
      BuildArmOutputRig(described.rig, described.sk, Arm::kRight).wrist.ok);
  WristRig silent(false);
  EXPECT_FALSE(BuildArmOutputRig(silent.rig, silent.sk, Arm::kRight).wrist.ok);
  // parallel twist bones do not carry the hand: no split
  WristRig parallel(true, Twist::kParallel);
  EXPECT_FALSE(
      BuildArmOutputRig(parallel.rig, parallel.sk, Arm::kRight).wrist.ok);
}

// Every hand rotation the joints can make within their limits is split
// back into exactly those angles, the branch chosen by the twist hint.
TEST(ArmOutputWrist, SplitRecoversTheJointAngles) {
  WristRig w;
  const ArmOutputRig out = BuildArmOutputRig(w.rig, w.sk, Arm::kRight);
  ASSERT_TRUE(out.wrist.ok);
  int checked = 0;
  for (double tw : {-80.0, -30.0, 0.0, 45.0, 84.0}) {
    for (double f : {-65.0, -20.0, 0.0, 35.0, 75.0}) {
      for (double d : {-18.0, 0.0, 12.0, 33.0}) {
        const Quat R_FH = w.Pose(tw * kDeg, f * kDeg, d * kDeg);
        const WristSplit s = SplitWrist(out, R_FH, (tw + 7) * kDeg);
        ASSERT_TRUE(s.exact) << tw << " " << f << " " << d;
        EXPECT_NEAR(s.twist_rad / kDeg, tw, 1e-7);
        EXPECT_NEAR(s.first_rad / kDeg, f, 1e-7);
        EXPECT_NEAR(s.second_rad / kDeg, d, 1e-7);
        ++checked;
      }
    }
  }
  EXPECT_EQ(checked, 100);
}

// Beyond a limit no exact split exists: the best fit within the limits,
// no worse than the exact angles clamped.
TEST(ArmOutputWrist, BeyondTheLimitsTheBestFitWithinThem) {
  WristRig w;
  const ArmOutputRig out = BuildArmOutputRig(w.rig, w.sk, Arm::kRight);
  const Quat R_FH = w.Pose(30 * kDeg, 100 * kDeg, -30 * kDeg);
  const WristSplit s = SplitWrist(out, R_FH, 30 * kDeg);
  EXPECT_FALSE(s.exact);
  EXPECT_LE(s.first_rad, 80 * kDeg + 1e-12);
  EXPECT_GE(s.second_rad, -20 * kDeg - 1e-12);
  const double fit =
      RotationAngle(w.Pose(s.twist_rad, s.first_rad, s.second_rad), R_FH);
  const double clamped =
      RotationAngle(w.Pose(30 * kDeg, 80 * kDeg, -20 * kDeg), R_FH);
  EXPECT_LT(fit, clamped - 1e-3);
}

// Beyond the limits, on random rotations: within the limits, the hand's two
// angles at their best for the twist found (no nearby pair within the
// limits closer), and along a smooth path the split moves smoothly (no jump
// back and forth between optima).
TEST(ArmOutputWrist, BeyondTheLimitsAnOptimumThatMovesSmoothly) {
  WristRig w;
  const ArmOutputRig out = BuildArmOutputRig(w.rig, w.sk, Arm::kRight);
  const WristHinges& h = out.wrist;
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> deg(-180, 180);
  int beyond = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const Quat R_FH = w.Pose(deg(rng) * kDeg, deg(rng) * kDeg, deg(rng) * kDeg);
    const WristSplit s = SplitWrist(out, R_FH, 0.3 * deg(rng) * kDeg);
    if (s.exact) continue;
    ++beyond;
    EXPECT_GE(s.twist_rad, h.twist_lower_rad - 1e-12);
    EXPECT_LE(s.twist_rad, h.twist_upper_rad + 1e-12);
    EXPECT_GE(s.first_rad, h.first_lower_rad - 1e-12);
    EXPECT_LE(s.first_rad, h.first_upper_rad + 1e-12);
    EXPECT_GE(s.second_rad, h.second_lower_rad - 1e-12);
    EXPECT_LE(s.second_rad, h.second_upper_rad + 1e-12);
    const double fit =
        RotationAngle(w.Pose(s.twist_rad, s.first_rad, s.second_rad), R_FH);
    for (const double d1 : {-1e-4, 0.0, 1e-4}) {
      for (const double d2 : {-1e-4, 0.0, 1e-4}) {
        const double f =
            std::clamp(s.first_rad + d1, h.first_lower_rad, h.first_upper_rad);
        const double g = std::clamp(s.second_rad + d2, h.second_lower_rad,
                                    h.second_upper_rad);
        EXPECT_GE(RotationAngle(w.Pose(s.twist_rad, f, g), R_FH), fit - 1e-12)
            << "trial " << trial;
      }
    }
  }
  EXPECT_GT(beyond, 100);
  // one switch where the two optima's costs cross (twist weighed against
  // residual), no back and forth
  WristSplit previous;
  int jumps = 0;
  for (int i = 0; i <= 100; ++i) {
    const double f = (90 + 0.4 * i) * kDeg;
    const WristSplit s =
        SplitWrist(out, w.Pose(30 * kDeg, f, -30 * kDeg), 30 * kDeg);
    ASSERT_FALSE(s.exact);
    if (i > 0 && (std::abs(s.twist_rad - previous.twist_rad) > 2 * kDeg ||
                  std::abs(s.first_rad - previous.first_rad) > 2 * kDeg ||
                  std::abs(s.second_rad - previous.second_rad) > 2 * kDeg)) {
      ++jumps;
    }
    previous = s;
  }
  EXPECT_LE(jumps, 1);
}

// The cheap limit score (no fit) and the miss of the fit: both 0 for every
// rotation the joints make within their limits; beyond them the score is
// at most the exact angles' excess and the miss is the best fit's angle.
TEST(ArmOutputWrist, LimitExcessAndMissAreZeroExactlyWithinTheLimits) {
  WristRig w;
  const ArmOutputRig out = BuildArmOutputRig(w.rig, w.sk, Arm::kRight);
  ASSERT_TRUE(out.wrist.ok);
  for (double tw : {-80.0, 0.0, 84.0}) {
    for (double f : {-65.0, 0.0, 75.0}) {
      for (double d : {-18.0, 33.0}) {
        const Quat R_FH = w.Pose(tw * kDeg, f * kDeg, d * kDeg);
        EXPECT_LT(WristLimitExcessRad(out, R_FH, tw * kDeg), 1e-7);
        EXPECT_EQ(WristMissDeg(out, R_FH, tw), 0);
      }
    }
  }
  const Quat R_FH = w.Pose(30 * kDeg, 100 * kDeg, -30 * kDeg);
  const double excess = WristLimitExcessRad(out, R_FH, 30 * kDeg);
  EXPECT_GT(excess, 1 * kDeg);
  EXPECT_LE(excess, 30 * kDeg + 1e-9);  // 20° of flexion + 10° of deviation
  const WristSplit s = SplitWrist(out, R_FH, 30 * kDeg);
  const double fit_deg =
      RotationAngle(w.Pose(s.twist_rad, s.first_rad, s.second_rad), R_FH) /
      kDeg;
  EXPECT_NEAR(WristMissDeg(out, R_FH, 30), fit_deg, 1e-6);
  // no described hinges: no score
  WristRig silent(false);
  const ArmOutputRig none =
      BuildArmOutputRig(silent.rig, silent.sk, Arm::kRight);
  EXPECT_TRUE(std::isnan(WristLimitExcessRad(none, R_FH, 0)));
  EXPECT_TRUE(std::isnan(WristMissDeg(none, R_FH, 0)));
}

// With the split on, the hand slot sent is one the two hand hinges take
// exactly and the hand lands on the pose's rotation; off (the default), the
// twist is the arm IK's.
TEST(ArmOutputWrist, SentHandRotationIsOneTheHingesTake) {
  WristRig w;
  ArmOutputRig out = BuildArmOutputRig(w.rig, w.sk, Arm::kRight);
  const ArmBones& arm = w.arm;
  ArmIkJob job;
  job.arm = Arm::kRight;
  job.axes = CurrentBodyAxes(w.sk, w.rig);
  job.p_WS = w.rig.BonePosition(arm.upper_arm);
  job.p_WT = job.p_WS + Vec3(0.3, 0.1, -0.25);
  job.hand_long_W = job.axes.forward;
  job.hand_back_W = -job.axes.right;
  job.rig = arm.rig;
  ArmIkResult ik = job.Run();
  ASSERT_EQ(ik.status, IkStatus::kOk);
  // a wrist 40° twisted, 50° extended and 25° deviated
  const Quat R_FH = w.Pose(40 * kDeg, -50 * kDeg, 25 * kDeg);
  ik.pose.R_WH = glm::normalize(ik.pose.R_WF * R_FH);
  const double ik_twist =
      ComputeWristAngles(Arm::kRight, arm.rig, ik.pose).twist_deg;
  ASSERT_TRUE(out.use_wrist_hinges);  // the default
  EXPECT_NEAR(OutputTwistDeg(out, ik.pose, ik_twist), 40, 1e-7);
  out.use_wrist_hinges = false;  // the arm IK's own split
  EXPECT_EQ(OutputTwistDeg(out, ik.pose, ik_twist), ik_twist);
  out.use_wrist_hinges = true;
  // the IK's own swing-twist split leaves the hand a turn its hinges lack
  EXPECT_GT(std::abs(ik_twist - 40), 1.0);
  SlotRotations R;
  const Quat R_W_parent = w.rig.BoneRotation(w.rig.Parent(arm.upper_arm));
  ArmLocalFromWorld(out, ik.pose, ik_twist, R_W_parent, &R);
  SendSlots(&w.rig, out, R, kGroupAll);
  EXPECT_LT(RotationAngle(w.rig.BoneRotation(arm.hand), ik.pose.R_WH), 1e-9);
  const Quat hinges = w.hand.R_P_zero *
                      glm::angleAxis(-50 * kDeg, w.hand.axis[0]) *
                      glm::angleAxis(25 * kDeg, w.hand.axis[1]);
  EXPECT_LT(RotationAngle(R[out.hand_slot], hinges), 1e-9);
  const Quat twist =
      w.twist.R_P_zero * glm::angleAxis(40 * kDeg, w.twist.axis[0]);
  EXPECT_LT(RotationAngle(R[2], twist), 1e-9);
}

}  // namespace
}  // namespace objik::ik
