// ApplyGripPoseJob (SPEC §5): knuckle axes from the hand frame, and hands
// with fewer fingers or knuckles, or none.
#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>

#include "objik/ik/grip_pose.h"
#include "objik/ik/rotation.h"

namespace objik::ik {
namespace {

// The right hand of scenes/humanoid_body.xml: fingers along −z, palm +y,
// thumb rest direction (0.22, 0.22, −0.95); mirrored for the left hand.
ApplyGripPoseJob HumanoidHandJob(int fingers, int knuckles, bool left = false) {
  ApplyGripPoseJob job;
  const double s = left ? -1 : 1;
  job.hand_long_H = {0, 0, -1};
  job.hand_back_H = {0, -s, 0};
  job.fingers.finger_count = fingers;
  for (int f = 0; f < fingers; ++f) {
    job.fingers.knuckle_count[f] = knuckles;
    const Vec3 dir =
        f == 0 ? glm::normalize(Vec3(0.22, s * 0.22, -0.95)) : Vec3(0, 0, -1);
    for (int k = 0; k < knuckles; ++k) job.fingers.bones[f][k].dir_H = dir;
  }
  job.pose = GetGripPoseData(GripPoseType::kCylinder).closed;
  return job;
}

double AngleDeg(const Quat& q) {
  return glm::length(RotationVector(q)) * 180 / M_PI;
}

TEST(GripPoseApply, CurlsFingersTowardThePalmAboutTheHumanoidsKnuckleAxes) {
  for (bool left : {false, true}) {
    ApplyGripPoseJob job = HumanoidHandJob(5, 3, left);
    job.pose = GetGripPoseData(GripPoseType::kButton).closed;  // no spread
    const FingerRotations out = job.Run();
    ASSERT_EQ(out.status, IkStatus::kOk);
    for (int f = 1; f < 5; ++f) {
      for (int k = 0; k < 3; ++k) {
        const Vec3 axis = glm::normalize(RotationVector(out.q_B[f][k]));
        // scenes/humanoid_body.xml: finger flexion axes (±1, 0, 0)
        EXPECT_NEAR(axis.x, left ? -1 : 1, 1e-9);
        EXPECT_NEAR(AngleDeg(out.q_B[f][k]), job.pose[f].flex_deg[k], 1e-9);
        // the bone turns toward the palm (away from the back of the hand)
        const Vec3 bent = out.q_B[f][k] * job.fingers.bones[f][k].dir_H;
        EXPECT_LT(glm::dot(bent, job.hand_back_H), 0);
      }
    }
  }
}

TEST(GripPoseApply, CurlsTheThumbAcrossThePalmTowardTheLittleFinger) {
  ApplyGripPoseJob job = HumanoidHandJob(5, 3);
  job.pose[0] = {{40, 0, 0}, 0};
  const FingerRotations out = job.Run();
  const Vec3 bent = out.q_B[0][0] * job.fingers.bones[0][0].dir_H;
  const Vec3 rest = job.fingers.bones[0][0].dir_H;
  EXPECT_GT(bent.y, rest.y);  // toward the palm (+y)
  EXPECT_LT(bent.x, rest.x);  // toward the little finger (−x)
}

TEST(GripPoseApply, ExpressesRotationsInEachBonesOwnFrame) {
  ApplyGripPoseJob job = HumanoidHandJob(5, 3);
  const Quat R_HB = glm::angleAxis(0.7, glm::normalize(Vec3(1, 2, 3)));
  job.fingers.bones[2][1].R_HB = R_HB;
  const FingerRotations turned = job.Run();
  const FingerRotations plain = HumanoidHandJob(5, 3).Run();
  const Quat in_H = R_HB * turned.q_B[2][1] * glm::conjugate(R_HB);
  EXPECT_LT(RotationAngle(in_H, plain.q_B[2][1]), 1e-12);
}

TEST(GripPoseApply, MapsAThreeFingerHandToThumbIndexAndMergedRest) {
  const FingerRotations out = HumanoidHandJob(3, 3).Run();
  const HandPose& pose = GetGripPoseData(GripPoseType::kCylinder).closed;
  ASSERT_EQ(out.finger_count, 3);
  EXPECT_EQ(out.source_finger[0], 0);
  EXPECT_EQ(out.source_finger[1], 1);
  EXPECT_EQ(out.source_finger[2], -1);
  for (int k = 0; k < 3; ++k) {
    const double mean =
        (pose[2].flex_deg[k] + pose[3].flex_deg[k] + pose[4].flex_deg[k]) / 3;
    // merged finger: mean flexion (plus the mean ulnar spread, 0 here)
    EXPECT_NEAR(AngleDeg(out.q_B[2][k]), mean, 1e-9);
    EXPECT_NEAR(AngleDeg(out.q_B[1][k]), pose[1].flex_deg[k], 1e-9);
  }
}

TEST(GripPoseApply, MapsFewerFingersFromTheThumbOutward) {
  const FingerRotations five = HumanoidHandJob(5, 3).Run();
  for (int n = 1; n <= 4; ++n) {
    const FingerRotations out = HumanoidHandJob(n, 3).Run();
    for (int f = 0; f < n - 1 || (n == 1 && f == 0); ++f) {
      EXPECT_EQ(out.source_finger[f], f);
      for (int k = 0; k < 3; ++k) {
        EXPECT_LT(RotationAngle(out.q_B[f][k], five.q_B[f][k]), 1e-12);
      }
    }
    for (int f = n; f < kPoseFingers; ++f) {  // absent fingers untouched
      for (int k = 0; k < 3; ++k) EXPECT_EQ(out.q_B[f][k], Quat(1, 0, 0, 0));
    }
  }
}

TEST(GripPoseApply, SkipsMissingKnucklesAndLeavesTheRestAlone) {
  const FingerRotations five = HumanoidHandJob(5, 3).Run();
  for (int knuckles = 1; knuckles <= 2; ++knuckles) {
    const FingerRotations out = HumanoidHandJob(5, knuckles).Run();
    for (int f = 0; f < 5; ++f) {
      for (int k = 0; k < 3; ++k) {
        if (k < knuckles) {
          EXPECT_LT(RotationAngle(out.q_B[f][k], five.q_B[f][k]), 1e-12);
        } else {
          EXPECT_EQ(out.q_B[f][k], Quat(1, 0, 0, 0));
        }
      }
    }
  }
}

TEST(GripPoseApply, DoesNothingToAHandWithoutFingers) {
  const FingerRotations out = HumanoidHandJob(0, 0).Run();
  EXPECT_EQ(out.status, IkStatus::kOk);
  EXPECT_EQ(out.finger_count, 0);
  for (const auto& finger : out.q_B) {
    for (const Quat& q : finger) EXPECT_EQ(q, Quat(1, 0, 0, 0));
  }
}

TEST(GripPoseApply, ValidateRefusesBadAxesAndCounts) {
  ApplyGripPoseJob job = HumanoidHandJob(5, 3);
  ASSERT_TRUE(job.Validate());
  job.hand_back_H = {0, -1, 0.2};
  EXPECT_FALSE(job.Validate());
  job = HumanoidHandJob(5, 3);
  job.fingers.finger_count = 6;
  EXPECT_FALSE(job.Validate());
  job = HumanoidHandJob(5, 3);
  job.fingers.knuckle_count[2] = 4;
  EXPECT_FALSE(job.Validate());
  job = HumanoidHandJob(5, 3);
  job.fingers.bones[1][1].dir_H = {0, 0, 0};
  EXPECT_FALSE(job.Validate());
  EXPECT_EQ(job.Run().status, IkStatus::kInvalidInput);
}

}  // namespace
}  // namespace objik::ik
