// The per-thread table of rig constants behind the analytic arm IK
// (ik/src/arm_ik_analytic_rig.h): a solve gives the same answer whether
// its rig's constants are kept or computed anew, with more rigs in turn
// than the table keeps, and after a rig is changed in place.
#include "arm_ik_analytic_rig.h"

#include <gtest/gtest.h>

#include <cstring>
#include <random>
#include <vector>

#include "arm_ik_test_rig.h"
#include "objik/ik/arm_ik.h"

namespace objik::ik {
namespace {

using testing::CanonicalJob;

bool SameBits(const ArmIkResult& a, const ArmIkResult& b) {
  return a.status == b.status && a.reached == b.reached &&
         std::memcmp(&a.pose, &b.pose, sizeof a.pose) == 0 &&
         std::memcmp(&a.p_WE, &b.p_WE, sizeof a.p_WE) == 0 &&
         a.swivel_deg == b.swivel_deg && a.elbow_flex_deg == b.elbow_flex_deg &&
         a.wrist_ext_deg == b.wrist_ext_deg &&
         a.wrist_ulnar_deg == b.wrist_ulnar_deg &&
         a.wrist_twist_deg == b.wrist_twist_deg;
}

// Six rigs (more than the table keeps): rest flexions 0°–50°, both arms.
std::vector<ArmIkJob> JobsOnSixRigs() {
  std::vector<ArmIkJob> jobs;
  std::mt19937 rng(3);
  for (int i = 0; i < 6; ++i) {
    ArmIkJob job = CanonicalJob(i % 2 ? Arm::kLeft : Arm::kRight, 10.0 * i);
    testing::RandomizeTarget(&rng, &job);
    jobs.push_back(job);
  }
  return jobs;
}

TEST(AnalyticRigTable, GivesTheSameAnswerWithRigsInTurn) {
  const std::vector<ArmIkJob> jobs = JobsOnSixRigs();
  std::vector<ArmIkResult> first;
  for (const ArmIkJob& job : jobs) first.push_back(job.Run());
  // round and round: every rig is evicted and computed again
  for (int round = 0; round < 3; ++round) {
    for (size_t i = 0; i < jobs.size(); ++i) {
      ASSERT_EQ(first[i].status, IkStatus::kOk);
      EXPECT_TRUE(SameBits(jobs[i].Run(), first[i])) << i;
    }
  }
  // the same rig many times in a row (always kept)
  for (int k = 0; k < 10; ++k) EXPECT_TRUE(SameBits(jobs[0].Run(), first[0]));
}

TEST(AnalyticRigTable, SeesARigChangedInPlace) {
  ArmIkJob job = CanonicalJob(Arm::kRight);
  const ArmIkResult before = job.Run();
  ASSERT_EQ(before.status, IkStatus::kOk);
  job.rig.upper_len *= 1.01;  // the same object, other bits
  const ArmIkResult after = job.Run();
  ASSERT_EQ(after.status, IkStatus::kOk);
  Vec3 p_WE, p_WW;
  ArmForward(job.rig, job.p_WS, after.pose, &p_WE, &p_WW);
  EXPECT_LE(glm::length(p_WW - job.p_WT), 1e-9);
  EXPECT_NE(after.elbow_flex_deg, before.elbow_flex_deg);
  // and an invalid change is refused, not served from the table
  job.rig.fore_len = -1;
  EXPECT_EQ(job.Run().status, IkStatus::kInvalidInput);
}

TEST(AnalyticRigTable, RigConstantsReproduceTheRigsOwnRotations) {
  const ArmRig rig = testing::RightArmRig(20);
  const internal::AnalyticRig constants = internal::MakeAnalyticRig(rig);
  ASSERT_TRUE(constants.ok);
  // at the rest place (φ = 0) the forearm is R_UF_rest and the neutral
  // hand's long axis is R_UF_rest · R_FH_rest · hand_long_H
  const Quat fore = constants.fore_c;
  EXPECT_LE(glm::length(fore * Vec3(1, 2, 3) - rig.R_UF_rest * Vec3(1, 2, 3)),
            1e-12);
  const Vec3 long_U = constants.neutral_U[0].At(1, 0);
  EXPECT_LE(
      glm::length(long_U - rig.R_UF_rest * (rig.R_FH_rest * rig.hand_long_H)),
      1e-12);
  // a quarter turn about the hinge
  const Quat quarter = glm::angleAxis(M_PI / 2, rig.elbow_axis_F);
  const Vec3 turned = constants.neutral_U[1].At(0, 1);
  EXPECT_LE(glm::length(turned - rig.R_UF_rest * (quarter * (rig.R_FH_rest *
                                                             rig.hand_back_H))),
            1e-12);
}

TEST(AnalyticRigTable, ReachLengthsFollowFromTheFlexionAlone) {
  // the hinge of the test rig, and one tilted 20° off ⟂ the bones
  ArmRig tilted = testing::RightArmRig(20);
  tilted.elbow_axis_F =
      glm::angleAxis(glm::radians(20.0), Vec3(0, 0, 1)) * tilted.elbow_axis_F;
  for (const ArmRig& rig : {testing::RightArmRig(20), tilted}) {
    const internal::AnalyticRig constants = internal::MakeAnalyticRig(rig);
    ASSERT_TRUE(constants.ok);
    for (double beta_deg = 0; beta_deg <= 150; beta_deg += 7.5) {
      const double c = std::cos(glm::radians(beta_deg));
      const double s = std::sin(glm::radians(beta_deg));
      const Vec3 wrist = constants.wrist_U.At(c, s);
      const Vec3 side = constants.wrist_x_hinge.At(c, s);
      const double reach2 = constants.reach2_fixed + constants.reach2_cos * c;
      EXPECT_NEAR(reach2, glm::dot(wrist, wrist), 1e-15) << beta_deg;
      EXPECT_NEAR(reach2 - constants.wrist_along_hinge2, glm::dot(side, side),
                  1e-15)
          << beta_deg;
    }
  }
}

}  // namespace
}  // namespace objik::ik
