// ArmSwivelJob (SPEC §6 steps 4, 5): the rule's swivel kept when the wrist
// takes the hand there, else the nearest swivel in [25°, 100°] where it
// does, else the least excess; the wrist stays on its target throughout.
#include "objik/ik/arm_swivel.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "arm_ik_test_rig.h"

namespace objik::ik {
namespace {

using testing::CanonicalJob;

constexpr double kMinDeg = 25, kMaxDeg = 100;

// Seeded random targets and hand axes for both arms.
std::vector<ArmSwivelJob> RandomJobs(int count) {
  std::mt19937 rng(11);
  std::vector<ArmSwivelJob> jobs;
  for (int i = 0; i < count; ++i) {
    ArmSwivelJob job;
    job.arm = CanonicalJob(i % 2 ? Arm::kLeft : Arm::kRight);
    testing::RandomizeTarget(&rng, &job.arm);
    jobs.push_back(job);
  }
  return jobs;
}

// The excess at a forced swivel.
double ExcessAt(const ArmSwivelJob& job, double swivel_deg) {
  ArmIkJob arm = job.arm;
  arm.swivel_deg = swivel_deg;
  return WristRangeExcessDeg(arm.Run(), job.ranges);
}

TEST(ArmIkJob, TakesAGivenSwivelAndKeepsTheWristOnTarget) {
  for (const ArmSwivelJob& job : RandomJobs(50)) {
    const ArmIkResult rule = job.arm.Run();
    ArmIkJob forced = job.arm;
    forced.swivel_deg = rule.swivel_deg;  // the rule's own: the same bits
    const ArmIkResult same = forced.Run();
    EXPECT_EQ(same.pose.R_WU, rule.pose.R_WU);
    EXPECT_EQ(same.wrist_ext_deg, rule.wrist_ext_deg);
    forced.swivel_deg = 90;
    const ArmIkResult r = forced.Run();
    ASSERT_EQ(r.status, IkStatus::kOk);
    EXPECT_EQ(r.swivel_deg, 90);
    EXPECT_LE(glm::length(r.p_WW - rule.p_WW), 1e-12);
  }
}

TEST(ArmIkJob, RefusesASwivelOutsideItsRange) {
  ArmIkJob job = CanonicalJob(Arm::kRight);
  job.p_WT = job.p_WS + Vec3(0.4, 0, -0.1);
  EXPECT_TRUE(job.Validate());
  for (double bad : {24.9, 100.1, HUGE_VAL, -HUGE_VAL}) {
    job.swivel_deg = bad;
    EXPECT_FALSE(job.Validate()) << bad;
    EXPECT_EQ(job.Run().status, IkStatus::kInvalidInput) << bad;
  }
}

TEST(ArmSwivelJob, KeepsTheRulesSwivelWhenTheWristTakesTheHand) {
  int kept = 0;
  for (const ArmSwivelJob& job : RandomJobs(300)) {
    const ArmIkResult rule = job.arm.Run();
    if (WristRangeExcessDeg(rule, job.ranges) > 0) continue;
    const ArmSwivelResult r = job.Run();
    EXPECT_EQ(r.solves, 1);
    EXPECT_EQ(r.ik.swivel_deg, rule.swivel_deg);
    EXPECT_EQ(r.excess_deg, 0);
    ++kept;
  }
  EXPECT_GT(kept, 20);
}

TEST(ArmSwivelJob, ElseTakesTheNearestSwivelWhereTheWristTakesTheHand) {
  int moved = 0, nowhere = 0;
  for (const ArmSwivelJob& job : RandomJobs(300)) {
    const ArmIkResult rule = job.arm.Run();
    if (WristRangeExcessDeg(rule, job.ranges) == 0) continue;
    const ArmSwivelResult r = job.Run();
    ASSERT_EQ(r.ik.status, IkStatus::kOk);
    EXPECT_EQ(r.rule_swivel_deg, rule.swivel_deg);
    EXPECT_LE(glm::length(r.ik.p_WW - rule.p_WW), 1e-9);  // wrist unmoved
    EXPECT_DOUBLE_EQ(r.excess_deg, WristRangeExcessDeg(r.ik, job.ranges));
    // a scan every 0.05°: the nearest swivel the wrist takes
    double nearest = NAN;
    for (double s = kMinDeg; s <= kMaxDeg + 1e-9; s += 0.05) {
      if (ExcessAt(job, s) == 0 && !(std::abs(s - rule.swivel_deg) >=
                                     std::abs(nearest - rule.swivel_deg))) {
        nearest = s;
      }
    }
    if (std::isnan(nearest)) {
      // nowhere: the rule's swivel, solved alike
      EXPECT_EQ(r.ik.swivel_deg, rule.swivel_deg);
      EXPECT_EQ(r.ik.pose.R_WU, rule.pose.R_WU);
      ++nowhere;
      continue;
    }
    // the 5° samples find every feasible stretch of these targets
    EXPECT_EQ(r.excess_deg, 0);
    EXPECT_NEAR(r.ik.swivel_deg, nearest, 0.05 + 5.0 / 64);
    ++moved;
  }
  EXPECT_GT(moved, 10);   // the case occurs
  EXPECT_GT(nowhere, 0);  // and so does the fallback
}

TEST(ArmSwivelJob, FromAHintTheNearbyBoundaryInFewerSolves) {
  int tried = 0, fewer = 0;
  for (const ArmSwivelJob& job : RandomJobs(300)) {
    const ArmSwivelResult first = job.Run();
    if (first.solves == 1 || first.excess_deg > 0) continue;
    // the boundary as the last solve left it, 0.3° either side
    for (double off : {-0.3, 0.3}) {
      ArmSwivelJob held = job;
      held.hint_deg = first.ik.swivel_deg + off;
      if (held.hint_deg < kMinDeg || held.hint_deg > kMaxDeg) continue;
      const ArmSwivelResult r = held.Run();
      EXPECT_EQ(r.excess_deg, 0);
      EXPECT_NEAR(r.ik.swivel_deg, first.ik.swivel_deg, 5.0 / 64 + 1.0 / 16);
      fewer += r.solves < first.solves / 2;  // else a feasible stretch
      ++tried;                               // narrower than the bracket
    }
  }
  EXPECT_GT(tried, 10);
  EXPECT_GE(fewer, 0.9 * tried);
}

// The boundary next to `inside` (the wrist takes the hand there, not at
// `outside`), bisected to 1e-9°.
double ExactBoundary(const ArmSwivelJob& job, double inside, double outside) {
  while (std::abs(outside - inside) > 1e-9) {
    const double mid = 0.5 * (inside + outside);
    (ExcessAt(job, mid) == 0 ? inside : outside) = mid;
  }
  return inside;
}

TEST(ArmSwivelJob, AHintsStepContinuedFindsAMovingBoundaryInThreeSolves) {
  constexpr double kBracketDeg = 1.0 / 16;
  int tried = 0;
  for (const ArmSwivelJob& job : RandomJobs(300)) {
    const ArmSwivelResult first = job.Run();
    if (first.solves == 1 || first.excess_deg > 0) continue;
    const double toward = first.rule_swivel_deg > first.ik.swivel_deg ? 1 : -1;
    const double outside = first.ik.swivel_deg + toward * 5.0 / 64;
    const double boundary = ExactBoundary(
        job, first.ik.swivel_deg,
        toward * std::min(toward * outside, toward * first.rule_swivel_deg));
    // the last solve's boundary 0.3° back, continued: half a bracket short
    for (double step : {0.3, -0.3}) {
      ArmSwivelJob held = job;
      held.hint_step_deg = step * toward;
      held.hint_deg = boundary - toward * (step + 0.5 * kBracketDeg);
      if (held.hint_deg < kMinDeg || held.hint_deg > kMaxDeg) continue;
      const ArmSwivelResult r = held.Run();
      EXPECT_EQ(r.excess_deg, 0);
      EXPECT_NEAR(r.ik.swivel_deg, boundary, kBracketDeg);
      EXPECT_LE(r.solves, 3);
      // a step that misleads: the same boundary, with more solves
      held.hint_step_deg = -held.hint_step_deg;
      const ArmSwivelResult misled = held.Run();
      EXPECT_EQ(misled.excess_deg, 0);
      if (std::abs(held.hint_deg - boundary) < 0.9) {
        EXPECT_NEAR(misled.ik.swivel_deg, boundary, kBracketDeg);
        EXPECT_GT(misled.solves, 3);
      }
      ++tried;
    }
  }
  EXPECT_GT(tried, 10);
}

TEST(ArmSwivelJob, AHintFarFromTheBoundaryMovesTowardTheSearchsSwivel) {
  int tried = 0;
  for (const ArmSwivelJob& job : RandomJobs(300)) {
    const ArmSwivelResult first = job.Run();
    if (first.solves == 1) continue;
    for (double hint : {kMinDeg, kMaxDeg}) {
      if (std::abs(hint - first.ik.swivel_deg) < 2) continue;
      ArmSwivelJob held = job;
      held.hint_deg = hint;
      const ArmSwivelResult r = held.Run();
      // a boundary near the hint, or the search's answer
      if (std::abs(r.ik.swivel_deg - hint) > 1.0001) {
        EXPECT_EQ(r.ik.swivel_deg, first.ik.swivel_deg);
        ++tried;
      }
    }
  }
  EXPECT_GT(tried, 10);
}

TEST(ArmSwivelJob, AHeldElbowReturnsToTheRuleAtABoundedStep) {
  int tried = 0;
  for (const ArmSwivelJob& job : RandomJobs(300)) {
    const ArmSwivelResult first = job.Run();
    if (first.ik.swivel_deg != first.rule_swivel_deg) continue;
    // held 20° off the rule's swivel, where nothing (or the rule) fits
    const double hint =
        first.rule_swivel_deg + (first.rule_swivel_deg < 60 ? 20 : -20);
    ArmSwivelJob held = job;
    held.hint_deg = hint;
    held.max_step_deg = 5;
    const ArmSwivelResult r = held.Run();
    if (std::abs(r.ik.swivel_deg - hint) <= 1.0001) continue;  // a boundary
    EXPECT_NEAR(std::abs(r.ik.swivel_deg - hint), 5, 1e-9);
    EXPECT_NEAR(std::abs(r.ik.swivel_deg - first.rule_swivel_deg), 15, 1e-9);
    ++tried;
  }
  EXPECT_GT(tried, 20);
}

TEST(ArmSwivelJob, RefusesWhatTheArmRefuses) {
  ArmSwivelJob job;
  job.arm = CanonicalJob(Arm::kRight);
  job.arm.p_WT = job.arm.p_WS;  // target at the shoulder
  EXPECT_FALSE(job.Validate());
  EXPECT_EQ(job.Run().ik.status, IkStatus::kInvalidInput);
}

}  // namespace
}  // namespace objik::ik
