// GripChoiceJob (SPEC §4, §6): the usual grip kept when the wrist takes it,
// else the first alternative it takes, else the one least beyond.
#include "objik/ik/grasp_choice.h"

#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "ik/arm_ik_test_rig.h"
#include "ik/grasp_test_util.h"

namespace objik::ik {
namespace {

using grasp_test::AxisAngle;
using grasp_test::MakeJob;

// A choice for one arm of the test rig on a primitive (grasp and arm share
// the shoulder and the body axes).
GripChoiceJob MakeChoice(PrimitiveType type, const Vec3& p_WO, const Quat& R_WO,
                         std::array<double, 3> size, Arm arm) {
  GripChoiceJob job;
  job.arm = testing::CanonicalJob(arm);
  job.grasp = MakeJob(type, p_WO, R_WO, size, arm);
  job.arm.p_WS = job.grasp.p_WS;  // the grasp's shoulders mirror about y = 0
  job.grasp.axes = job.arm.axes;
  job.grasp.upper_len = job.arm.rig.upper_len;
  job.grasp.hand_len = job.arm.rig.hand_len;
  return job;
}

// Seeded cylinders and one-hand boxes over the arm's workspace, both arms.
std::vector<GripChoiceJob> RandomChoices(int count) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<GripChoiceJob> jobs;
  for (int i = 0; static_cast<int>(jobs.size()) < count; ++i) {
    const Arm arm = i % 2 ? Arm::kLeft : Arm::kRight;
    const bool box = (i / 2) % 2 != 0;
    const Vec3 p(0.3 + 0.15 * u(rng), 0.35 * u(rng), 1.2 + 0.3 * u(rng));
    const Quat R = AxisAngle(180 * u(rng), Vec3(u(rng), u(rng), u(rng)));
    GripChoiceJob job =
        box ? MakeChoice(PrimitiveType::kBox, p, R, {0.1, 0.07, 0.02}, arm)
            : MakeChoice(PrimitiveType::kCylinder, p, R, {0.02, 0.08, 0}, arm);
    if (job.Validate()) jobs.push_back(job);
  }
  return jobs;
}

// The analytic solve of one variant's grip, its swivel moved to where the
// wrist takes the hand (ArmSwivelJob).
ArmIkResult SolveVariant(const GripChoiceJob& job, int variant,
                         GraspResult* grasp) {
  GraspJob g = job.grasp;
  g.variant = variant;
  *grasp = g.Run();
  ArmSwivelJob arm;
  arm.arm = job.arm;
  arm.arm.p_WT = grasp->p_WT;
  arm.arm.hand_long_W = grasp->hand_long_W;
  arm.arm.hand_back_W = grasp->hand_back_W;
  arm.ranges = job.ranges;
  return arm.Run().ik;
}

TEST(WristRangeExcessDeg, SumsTheDegreesBeyondEachRange) {
  WristRanges r;
  ArmIkResult ik;
  ik.wrist_ext_deg = 30;
  ik.wrist_ulnar_deg = 0;
  ik.wrist_twist_deg = -40;
  EXPECT_DOUBLE_EQ(WristRangeExcessDeg(ik, r), 0);
  ik.wrist_ext_deg = 75;     // 5 beyond extension
  ik.wrist_ulnar_deg = -26;  // 6 beyond radial
  ik.wrist_twist_deg = 100;  // 15 beyond pronation
  EXPECT_DOUBLE_EQ(WristRangeExcessDeg(ik, r), 26);
  ik.wrist_ext_deg = -90;   // 10 beyond flexion
  ik.wrist_ulnar_deg = 40;  // 5 beyond ulnar
  ik.wrist_twist_deg = -85;
  EXPECT_DOUBLE_EQ(WristRangeExcessDeg(ik, r), 15);
}

TEST(GripChoiceJob, KeepsTheUsualGripWhenTheWristTakesIt) {
  int kept = 0;
  for (const GripChoiceJob& job : RandomChoices(200)) {
    GraspResult usual;
    const ArmIkResult ik = SolveVariant(job, 0, &usual);
    if (!ik.reached || WristRangeExcessDeg(ik, job.ranges) > 0) continue;
    const GripChoiceResult r = job.Run();
    ASSERT_EQ(r.status, IkStatus::kOk);
    EXPECT_EQ(r.variant, 0);
    EXPECT_EQ(r.tried, 1);
    EXPECT_EQ(glm::length(r.grasp.p_WT - usual.p_WT), 0);
    ++kept;
  }
  EXPECT_GT(kept, 10);  // the case occurs
}

TEST(GripChoiceJob, ElseTakesTheFirstAlternativeThatFitsOrTheLeastBeyond) {
  int improved = 0, none_fits = 0;
  for (const GripChoiceJob& job : RandomChoices(200)) {
    const GripChoiceResult r = job.Run();
    ASSERT_EQ(r.status, IkStatus::kOk);
    if (r.tried == 1) continue;
    const bool fits = r.ik.reached && r.excess_deg == 0;
    // every variant tried before the chosen one does not fit
    EXPECT_EQ(r.tried, fits ? r.variant + 1 : GraspVariantCount(job.grasp));
    for (int v = 0; v < r.tried; ++v) {
      GraspResult g;
      const ArmIkResult ik = SolveVariant(job, v, &g);
      const double excess = WristRangeExcessDeg(ik, job.ranges);
      if (v < r.variant || !fits) {
        EXPECT_FALSE(ik.reached && excess == 0) << v;
      }
      if (fits) continue;
      // none fits: the chosen one is reached if any is, and least beyond
      EXPECT_FALSE(ik.reached && !r.ik.reached) << v;
      if (ik.reached == r.ik.reached) {
        EXPECT_GE(excess, r.excess_deg - 1e-6) << v;
      }
    }
    // the chosen grip is the variant's grip and solve
    GraspResult g;
    const ArmIkResult ik = SolveVariant(job, r.variant, &g);
    EXPECT_EQ(glm::length(r.grasp.p_WT - g.p_WT), 0);
    EXPECT_EQ(r.ik.wrist_ext_deg, ik.wrist_ext_deg);
    EXPECT_DOUBLE_EQ(r.excess_deg, WristRangeExcessDeg(ik, job.ranges));
    ++(fits ? improved : none_fits);
  }
  EXPECT_GT(improved, 10);  // the alternatives do bring wrists into range
  EXPECT_GT(none_fits, 0);  // and the fallback is exercised
}

TEST(GripChoiceJob, ChoosesTheSameGripForMirroredArms) {
  for (const GripChoiceJob& job : RandomChoices(60)) {
    if (job.grasp.arm != Arm::kRight) continue;
    GripChoiceJob m = job;
    m.arm = testing::MirrorJob(job.arm);
    m.grasp = grasp_test::MirrorJob(job.grasp);
    EXPECT_EQ(m.Run().variant, job.Run().variant);
  }
}

TEST(GripChoiceJob, RefusesWhatItsGraspOrArmRefuses) {
  GripChoiceJob job =
      MakeChoice(PrimitiveType::kCylinder, {0.4, -0.2, 1.1}, Quat(1, 0, 0, 0),
                 {0.02, 0.08, 0}, Arm::kRight);
  ASSERT_TRUE(job.Validate());
  GripChoiceJob bad = job;
  bad.grasp.primitive.size[0] = 0;
  EXPECT_FALSE(bad.Validate());
  EXPECT_EQ(bad.Run().status, IkStatus::kInvalidInput);
  bad = job;
  bad.arm.rig.upper_len = 0;
  EXPECT_FALSE(bad.Validate());
  EXPECT_EQ(bad.Run().status, IkStatus::kInvalidInput);
}

}  // namespace
}  // namespace objik::ik
