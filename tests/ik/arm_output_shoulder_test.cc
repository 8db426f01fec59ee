// The shoulder's hinges (ArmOutputRig::shoulder) and how far an upper-arm
// rotation lies beyond their limits (ShoulderLimitExcessRad, ArmExcessDeg).
#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>

#include "objik/ik/arm_output.h"
#include "objik/ik/arm_swivel.h"
#include "wrist_rig.h"

namespace objik::ik {
namespace {

using testing::LocalOf;
using testing::WristRig;

constexpr double kDeg = M_PI / 180;

// WristRig with its right upper arm turning about three hinges in order
// (world y, x, z at rest), limits as scenes/humanoid_body.xml's shoulder.
struct ShoulderRig {
  WristRig w;
  HingeChain chain;

  explicit ShoulderRig(bool describe = true) {
    if (!describe) return;
    const BoneId u = w.arm.upper_arm;
    const Quat R_WU = w.rig.BoneRotation(u);
    chain.count = 3;
    chain.R_P_zero = LocalOf(w.rig, u);
    chain.axis[0] = glm::normalize(glm::conjugate(R_WU) * Vec3(0, -1, 0));
    chain.axis[1] = glm::normalize(glm::conjugate(R_WU) * Vec3(-1, 0, 0));
    chain.axis[2] = glm::normalize(glm::conjugate(R_WU) * Vec3(0, 0, 1));
    chain.lower_rad = {-60 * kDeg, -30 * kDeg, -90 * kDeg};
    chain.upper_rad = {180 * kDeg, 180 * kDeg, 90 * kDeg};
    w.rig.SetHingeChain(u, chain);
  }

  // The upper arm's parent-local rotation at these hinge angles.
  Quat At(double a0, double a1, double a2) const {
    return chain.R_P_zero * glm::angleAxis(a0, chain.axis[0]) *
           glm::angleAxis(a1, chain.axis[1]) *
           glm::angleAxis(a2, chain.axis[2]);
  }
};

TEST(ArmOutputShoulder, MeasuredOnlyWhenTheHostDescribesThreeHinges) {
  ShoulderRig described;
  const ArmOutputRig out =
      BuildArmOutputRig(described.w.rig, described.w.sk, Arm::kRight);
  EXPECT_TRUE(out.shoulder.ok);
  EXPECT_DOUBLE_EQ(out.shoulder.second_upper_rad, 90 * kDeg);
  ShoulderRig silent(false);
  EXPECT_FALSE(
      BuildArmOutputRig(silent.w.rig, silent.w.sk, Arm::kRight).shoulder.ok);
  EXPECT_TRUE(std::isnan(ShoulderLimitExcessRad(
      BuildArmOutputRig(silent.w.rig, silent.w.sk, Arm::kRight),
      Quat(1, 0, 0, 0))));
}

TEST(ArmOutputShoulder, ExcessIsZeroWithinTheLimitsAndGrowsBeyond) {
  ShoulderRig s;
  const ArmOutputRig out = BuildArmOutputRig(s.w.rig, s.w.sk, Arm::kRight);
  ASSERT_TRUE(out.shoulder.ok);
  for (double a0 : {-55.0, 0.0, 90.0, 170.0}) {
    for (double a1 : {-25.0, 40.0, 85.0}) {
      for (double a2 : {-85.0, 0.0, 85.0}) {
        EXPECT_LT(
            ShoulderLimitExcessRad(out, s.At(a0 * kDeg, a1 * kDeg, a2 * kDeg)),
            1e-7)
            << a0 << " " << a1 << " " << a2;
      }
    }
  }
  // 20° beyond the internal rotation limit, the others well inside
  const double beyond =
      ShoulderLimitExcessRad(out, s.At(30 * kDeg, 40 * kDeg, 110 * kDeg));
  EXPECT_GT(beyond, 1 * kDeg);
  EXPECT_LE(beyond, 20 * kDeg + 1e-9);
}

TEST(ArmOutputShoulder, OnlyThePrincipalSplitCounts) {
  ShoulderRig s;
  const ArmOutputRig out = BuildArmOutputRig(s.w.rig, s.w.sk, Arm::kRight);
  ASSERT_TRUE(out.shoulder.ok);
  // abducted past 90° within every limit: its principal split (170°, 30°,
  // 150°) is 60° past the rotation limit, so the pose counts as beyond
  const double twin_only =
      ShoulderLimitExcessRad(out, s.At(-10 * kDeg, 150 * kDeg, -30 * kDeg));
  EXPECT_NEAR(twin_only, 60 * kDeg, 1e-6);
  // the same limits, but the principal split within them: 0
  EXPECT_LT(
      ShoulderLimitExcessRad(out, s.At(-10 * kDeg, 30 * kDeg, -30 * kDeg)),
      1e-7);
}

TEST(ArmExcessDeg, AddsTheShoulderWeighedAboveTheWrist) {
  ShoulderRig s;
  const ArmOutputRig out = BuildArmOutputRig(s.w.rig, s.w.sk, Arm::kRight);
  ASSERT_TRUE(out.shoulder.ok && out.wrist.ok);
  const Quat R_WP = s.w.rig.BoneRotation(s.w.rig.Parent(s.w.arm.upper_arm));
  ArmIkResult ik;
  ik.status = IkStatus::kOk;
  ik.pose.R_WF = s.w.rig.BoneRotation(s.w.arm.forearm);
  ik.pose.R_WH = ik.pose.R_WF * s.w.Pose(0, 0, 0);  // a wrist within
  ik.pose.R_WU = R_WP * s.At(30 * kDeg, 40 * kDeg, 10 * kDeg);
  const WristRanges ranges;
  EXPECT_EQ(ArmExcessDeg(&out, ranges, R_WP, ik), 0);
  ik.pose.R_WU = R_WP * s.At(30 * kDeg, 40 * kDeg, 110 * kDeg);
  const double shoulder_deg =
      ShoulderLimitExcessRad(out, s.At(30 * kDeg, 40 * kDeg, 110 * kDeg)) /
      kDeg;
  EXPECT_NEAR(ArmExcessDeg(&out, ranges, R_WP, ik), 100 * shoulder_deg, 1e-9);
  // without the hinges only the wrist counts
  EXPECT_EQ(ArmExcessDeg(nullptr, ranges, R_WP, ik),
            WristRangeExcessDeg(ik, ranges));
}

}  // namespace
}  // namespace objik::ik
