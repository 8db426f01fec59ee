// The hand the wrist's hinges can take (interaction_press.cc), which the
// button press aims its fingertip through (SPEC §4 rule 5).
#include <gtest/gtest.h>

#include <glm/gtc/quaternion.hpp>

#include "interaction.h"
#include "objik/ik/arm_output.h"
#include "objik/ik/rotation.h"
#include "wrist_rig.h"

namespace objik::ik::internal {
namespace {

using testing::kWristRigDeg;
using testing::WristRig;

// An arm solution whose hand turns by R_FH relative to the forearm now.
ArmIkResult SolutionWith(const WristRig& w, const Quat& R_FH) {
  ArmIkResult ik;
  ik.status = IkStatus::kOk;
  ik.pose.R_WF = w.rig.BoneRotation(w.arm.forearm);
  ik.pose.R_WH = glm::normalize(ik.pose.R_WF * R_FH);
  return ik;
}

TEST(ReachableHand, IsTheSolutionsOwnHandWithinTheWristsRange) {
  WristRig w;
  const ArmOutputRig out = BuildArmOutputRig(w.rig, w.sk, Arm::kRight);
  ASSERT_TRUE(out.wrist.ok);
  const double d = kWristRigDeg;
  const ArmIkResult ik = SolutionWith(w, w.Pose(20 * d, -40 * d, 15 * d));
  EXPECT_LT(RotationAngle(ReachableHand(out, ik), ik.pose.R_WH), 1e-9);
}

TEST(ReachableHand, BeyondTheRangeIsAHandTheHingesTake) {
  WristRig w;
  const ArmOutputRig out = BuildArmOutputRig(w.rig, w.sk, Arm::kRight);
  const double d = kWristRigDeg;
  // extension 90° and radial deviation 30°: beyond -70° and -20°
  const ArmIkResult ik = SolutionWith(w, w.Pose(10 * d, -90 * d, -30 * d));
  const Quat R_WH = ReachableHand(out, ik);
  EXPECT_GT(RotationAngle(R_WH, ik.pose.R_WH), 5 * d);
  // the hinges at the best fit within their limits turn the hand so
  const WristSplit fit = SplitWrist(
      out, glm::normalize(glm::conjugate(ik.pose.R_WF) * ik.pose.R_WH), 10 * d);
  EXPECT_FALSE(fit.exact);
  EXPECT_GE(fit.first_rad, -70 * d - 1e-9);
  EXPECT_GE(fit.second_rad, -20 * d - 1e-9);
  const Quat R_WH_fit = glm::normalize(
      ik.pose.R_WF * w.Pose(fit.twist_rad, fit.first_rad, fit.second_rad));
  EXPECT_LT(RotationAngle(R_WH, R_WH_fit), 1e-9);
}

TEST(ReachableHand, WithoutHingeDescriptionsIsTheSolutionsHand) {
  WristRig w(false);
  const ArmOutputRig out = BuildArmOutputRig(w.rig, w.sk, Arm::kRight);
  ASSERT_FALSE(out.wrist.ok);
  const ArmIkResult ik =
      SolutionWith(w, glm::angleAxis(2.0, glm::normalize(Vec3(1, 2, 3))));
  EXPECT_LT(RotationAngle(ReachableHand(out, ik), ik.pose.R_WH), 1e-12);
}

}  // namespace
}  // namespace objik::ik::internal
