// The analytic arm IK (SPEC §6): exactness, joint ranges, the elbow hinge,
// out-of-reach and degenerate targets, on every root transform.
#include "objik/ik/arm_ik.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "arm_ik_test_rig.h"

namespace objik::ik {
namespace {

using testing::Apply;
using testing::CanonicalJob;
using testing::kDeg;
using testing::kRootCount;
using testing::Roots;
using testing::RootTransform;

constexpr double kTol = 1e-9;

// Elbow flexion from the pose: the forearm must be the upper arm turned
// about the rig's elbow axis only, from R_UF_rest. Returns the hinge angle
// [deg] and the size of any rotation off the hinge axis.
double HingeFlexDeg(const ArmRig& rig, const ArmPose& pose, double* off_axis) {
  Quat h =
      glm::conjugate(rig.R_UF_rest) * (glm::conjugate(pose.R_WU) * pose.R_WF);
  if (h.w < 0) h = -h;
  const Vec3 v(h.x, h.y, h.z);
  const Vec3& e = rig.elbow_axis_F;
  *off_axis = glm::length(v - glm::dot(v, e) * e);
  return (rig.elbow_rest_rad + 2 * std::atan2(glm::dot(v, e), h.w)) / kDeg;
}

// Every property a solved reachable target must have.
void ExpectSolved(const ArmIkJob& job, const ArmIkResult& result) {
  ASSERT_EQ(result.status, IkStatus::kOk);
  EXPECT_TRUE(result.reached);
  Vec3 p_WE, p_WW;
  ArmForward(job.rig, job.p_WS, result.pose, &p_WE, &p_WW);
  EXPECT_LE(glm::length(p_WW - job.p_WT), kTol);
  EXPECT_GE(result.swivel_deg, 25.0);
  EXPECT_LE(result.swivel_deg, 100.0);
  EXPECT_GE(result.elbow_flex_deg, -kTol);
  EXPECT_LE(result.elbow_flex_deg, testing::kMaxFlexDeg + kTol);
  double off_axis = 0;
  const double flex = HingeFlexDeg(job.rig, result.pose, &off_axis);
  EXPECT_LE(off_axis, kTol);
  EXPECT_NEAR(flex, result.elbow_flex_deg, 1e-6);
  EXPECT_LE(
      glm::length(result.pose.R_WH * job.rig.hand_long_H - job.hand_long_W),
      kTol);
  EXPECT_LE(
      glm::length(result.pose.R_WH * job.rig.hand_back_H - job.hand_back_W),
      kTol);
  // the reported wrist angles are those of the final pose
  const WristAngles wrist = ComputeWristAngles(job.arm, job.rig, result.pose);
  EXPECT_NEAR(result.wrist_ext_deg, wrist.ext_deg, 1e-9);
  EXPECT_NEAR(result.wrist_ulnar_deg, wrist.ulnar_deg, 1e-9);
}

TEST(ArmIkJob, ReachesEveryReachableTargetOnEveryRoot) {
  constexpr int kTargets = 10000;  // issue 3: per arm and root transform
  for (int r = 0; r < kRootCount; ++r) {
    const RootTransform root = Roots(r);
    for (const Arm arm : {Arm::kRight, Arm::kLeft}) {
      SCOPED_TRACE(::testing::Message()
                   << root.name << " arm " << static_cast<int>(arm));
      std::mt19937 rng(1234 + r);
      ArmIkJob canonical = CanonicalJob(arm);
      int failures = 0;
      for (int i = 0; i < kTargets && failures == 0; ++i) {
        testing::RandomizeTarget(&rng, &canonical);
        const ArmIkJob job = Apply(root, canonical);
        const ArmIkResult result = job.Run();
        ExpectSolved(job, result);
        // the same solution as in the canonical frame
        const ArmIkResult reference = canonical.Run();
        EXPECT_NEAR(result.swivel_deg, reference.swivel_deg, 1e-6);
        EXPECT_NEAR(result.elbow_flex_deg, reference.elbow_flex_deg, 1e-6);
        failures += ::testing::Test::HasFailure();
      }
    }
  }
}

TEST(ArmIkJob, LeftArmIsTheMirrorImageOfTheRightArm) {
  std::mt19937 rng(7);
  ArmIkJob right = CanonicalJob(Arm::kRight);
  for (int i = 0; i < 2000; ++i) {
    testing::RandomizeTarget(&rng, &right);
    const ArmIkJob left = testing::MirrorJob(right);
    const ArmIkResult r = right.Run();
    const ArmIkResult l = left.Run();
    ASSERT_NEAR(l.swivel_deg, r.swivel_deg, 1e-6);
    ASSERT_LE(glm::length(l.p_WE - testing::Mirror(r.p_WE)), kTol);
    ASSERT_NEAR(l.wrist_ext_deg, r.wrist_ext_deg, 1e-6);
    ASSERT_NEAR(l.wrist_ulnar_deg, r.wrist_ulnar_deg, 1e-6);
    ASSERT_NEAR(l.wrist_twist_deg, -r.wrist_twist_deg, 1e-6);
  }
}

TEST(ArmIkJob, StraightTRestRigIsAHingeToo) {
  std::mt19937 rng(99);
  for (const Arm arm : {Arm::kRight, Arm::kLeft}) {
    ArmIkJob job = CanonicalJob(arm, /*rest_flex_deg=*/0);
    for (int i = 0; i < 1000; ++i) {
      testing::RandomizeTarget(&rng, &job);
      ExpectSolved(job, job.Run());
    }
  }
}

TEST(ArmIkJob, TargetsStraightAboveAndBelowTheShoulderAreSolved) {
  for (const Arm arm : {Arm::kRight, Arm::kLeft}) {
    for (const double sign : {1.0, -1.0}) {
      for (const double c : {0.2, 0.4, 0.57}) {
        ArmIkJob job = CanonicalJob(arm);
        job.p_WT = job.p_WS + sign * c * job.axes.up;
        ExpectSolved(job, job.Run());
      }
    }
  }
}

TEST(ArmIkJob, StretchesTowardOutOfReachTargets) {
  for (const Arm arm : {Arm::kRight, Arm::kLeft}) {
    for (const double c : {0.5811, 0.6, 2.0, 1e3, 1e9}) {
      ArmIkJob job = CanonicalJob(arm);
      const Vec3 n = glm::normalize(Vec3(0.3, 0.5, -0.2));
      job.p_WT = job.p_WS + c * n;
      const ArmIkResult result = job.Run();
      ASSERT_EQ(result.status, IkStatus::kOk);
      EXPECT_FALSE(result.reached) << c;
      const Vec3 expected =
          job.p_WS + (testing::kUpperLen + testing::kForeLen) * n;
      EXPECT_LE(glm::length(result.p_WW - expected), kTol) << c;
      EXPECT_NEAR(result.elbow_flex_deg, 0, 1e-6);
      EXPECT_TRUE(std::isfinite(result.swivel_deg));
      EXPECT_TRUE(std::isfinite(result.pose.R_WU.w));
    }
  }
}

TEST(ArmIkJob, FoldsAsFarAsTheElbowAllowsForTooCloseTargets) {
  const double folded = testing::FoldedReach();
  for (const Arm arm : {Arm::kRight, Arm::kLeft}) {
    // inside |a − b|, and between |a − b| and the 150° fold
    for (const double c : {1e-6, 0.03, 0.07, 0.12, folded - 1e-3}) {
      ArmIkJob job = CanonicalJob(arm);
      const Vec3 n = glm::normalize(Vec3(0.6, -0.2, -0.5));
      job.p_WT = job.p_WS + c * n;
      const ArmIkResult result = job.Run();
      ASSERT_EQ(result.status, IkStatus::kOk);
      EXPECT_FALSE(result.reached) << c;
      EXPECT_NEAR(result.elbow_flex_deg, testing::kMaxFlexDeg, 1e-6);
      EXPECT_LE(glm::length(result.p_WW - (job.p_WS + folded * n)), kTol);
    }
  }
}

TEST(ArmIkJob, RejectsDegenerateInputs) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const ArmIkJob good = CanonicalJob(Arm::kRight);
  ASSERT_TRUE(good.Validate());
  struct Case {
    const char* name;
    void (*spoil)(ArmIkJob*, double nan, double inf);
  };
  const Case cases[] = {
      {"target at the shoulder",
       [](ArmIkJob* j, double, double) { j->p_WT = j->p_WS; }},
      {"NaN target", [](ArmIkJob* j, double n, double) { j->p_WT.y = n; }},
      {"infinite target", [](ArmIkJob* j, double, double i) { j->p_WT.x = i; }},
      {"NaN shoulder", [](ArmIkJob* j, double n, double) { j->p_WS.z = n; }},
      {"non-unit hand long axis",
       [](ArmIkJob* j, double, double) { j->hand_long_W *= 1.1; }},
      {"hand axes not orthogonal",
       [](ArmIkJob* j, double, double) { j->hand_back_W = j->hand_long_W; }},
      {"NaN hand axis",
       [](ArmIkJob* j, double n, double) { j->hand_back_W.x = n; }},
      {"non-unit body axis",
       [](ArmIkJob* j, double, double) { j->axes.up *= 0.5; }},
      {"zero upper arm",
       [](ArmIkJob* j, double, double) { j->rig.upper_len = 0; }},
      {"zero forearm",
       [](ArmIkJob* j, double, double) { j->rig.fore_len = 0; }},
      {"negative forearm",
       [](ArmIkJob* j, double, double) { j->rig.fore_len = -0.2; }},
      {"NaN upper arm length",
       [](ArmIkJob* j, double n, double) { j->rig.upper_len = n; }},
      {"zero elbow axis",
       [](ArmIkJob* j, double, double) { j->rig.elbow_axis_F = Vec3(0.0); }},
      {"NaN rest rotation",
       [](ArmIkJob* j, double n, double) { j->rig.R_UF_rest.w = n; }},
      {"arm kBoth", [](ArmIkJob* j, double, double) { j->arm = Arm::kBoth; }},
  };
  for (const Case& c : cases) {
    ArmIkJob job = good;
    c.spoil(&job, nan, inf);
    EXPECT_FALSE(job.Validate()) << c.name;
    EXPECT_EQ(job.Run().status, IkStatus::kInvalidInput) << c.name;
  }
}

TEST(ArmIkJob, RefusesARigWhoseElbowAxisLiesAlongTheArm) {
  ArmIkJob job = CanonicalJob(Arm::kRight);
  job.rig.elbow_axis_F = job.rig.fore_dir_F;  // valid unit vector, no hinge
  EXPECT_EQ(job.Run().status, IkStatus::kInvalidInput);
}

}  // namespace
}  // namespace objik::ik
