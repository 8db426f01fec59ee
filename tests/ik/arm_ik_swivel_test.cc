// The elbow swivel of the analytic arm IK (SPEC §6 step 4): its definition,
// the wrist-comfort and across-the-body rules, continuity, and the
// equivalence with the thesis's base pose + three upper-arm steps.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <glm/gtx/quaternion.hpp>
#include <random>

#include "arm_ik_test_rig.h"
#include "objik/ik/arm_ik.h"

namespace objik::ik {
namespace {

using testing::CanonicalJob;
using testing::kDeg;

// The rule's numbers, as documented in ik/src/swivel.h.
constexpr double kExtDeg = 20, kUlnarDeg = 10;        // functional position
constexpr double kExtDevDeg = 30, kUlnarDevDeg = 20;  // allowed deviation
constexpr double kAcrossStartDeg = 10, kAcrossFullDeg = 70;
constexpr double kBandMargin = 0.5;  // band widening past the best compromise

Vec3 SwivelAxis(const ArmIkJob& job) {
  const Vec3 n = glm::normalize(job.p_WT - job.p_WS);
  return job.arm == Arm::kLeft ? n : -n;
}

// The solved pose turned about the shoulder → target axis to swivel ψ.
ArmPose PoseAtSwivel(const ArmIkJob& job, const ArmIkResult& r, double psi) {
  const Quat turn =
      glm::angleAxis((psi - r.swivel_deg) * kDeg, SwivelAxis(job));
  ArmPose pose = r.pose;
  pose.R_WU = turn * pose.R_WU;
  pose.R_WF = turn * pose.R_WF;
  return pose;
}

void ExpectNear(const Vec3& a, const Vec3& b) {
  EXPECT_LE(glm::length(a - b), 1e-9);
}

// Swivel of a pose measured from the geometry: the elbow's angle about the
// swivel axis from −up made ⟂ to the shoulder → target axis.
double MeasuredSwivelDeg(const ArmIkJob& job, const Vec3& p_WE) {
  const Vec3 n = glm::normalize(job.p_WT - job.p_WS);
  const Vec3 down = glm::normalize(glm::dot(job.axes.up, n) * n - job.axes.up);
  Vec3 elbow = p_WE - job.p_WS;
  elbow -= glm::dot(elbow, n) * n;
  return std::atan2(glm::dot(glm::cross(down, elbow), SwivelAxis(job)),
                    glm::dot(down, elbow)) /
         kDeg;
}

// Hand axes in the functional position (20° extension, 10° ulnar) of `pose`.
void SetFunctionalHand(const ArmPose& pose, ArmIkJob* job) {
  const ArmRig& rig = job->rig;
  const Vec3 L = rig.hand_long_H, B = rig.hand_back_H;
  const Vec3 U = (job->arm == Arm::kLeft ? -1.0 : 1.0) * glm::cross(L, B);
  const Vec3 l = std::cos(kUlnarDeg * kDeg) * (std::cos(kExtDeg * kDeg) * L +
                                               std::sin(kExtDeg * kDeg) * B) +
                 std::sin(kUlnarDeg * kDeg) * U;
  const Quat R_WH = pose.R_WF * rig.R_FH_rest * glm::rotation(L, l);
  job->hand_long_W = R_WH * L;
  job->hand_back_W = R_WH * B;
}

// The swivel rule re-implemented by brute force from ComputeWristAngles.
double ExpectedSwivelDeg(const ArmIkJob& job, const ArmIkResult& r) {
  const WristAngles lo =
      ComputeWristAngles(job.arm, job.rig, PoseAtSwivel(job, r, 25));
  const WristAngles hi =
      ComputeWristAngles(job.arm, job.rig, PoseAtSwivel(job, r, 100));
  // extension: from the low to the high end the short way round, the
  // deviation taken the short way round ±180° at the middle of the range
  const double ext_step = std::remainder(hi.ext_deg - lo.ext_deg, 360);
  const double ext_dev =
      std::remainder(lo.ext_deg - kExtDeg + ext_step / 2, 360) - ext_step / 2;
  const auto f = [&](double t) {
    const double ulnar = lo.ulnar_deg + t * (hi.ulnar_deg - lo.ulnar_deg);
    return std::max(std::abs(ext_dev + t * ext_step) / kExtDevDeg,
                    std::abs(ulnar - kUlnarDeg) / kUlnarDevDeg);
  };
  double best_f = f(0);
  for (int i = 0; i <= 20000; ++i) best_f = std::min(best_f, f(i * 5e-5));
  const double level = std::max(1.0, best_f + kBandMargin);
  double t_in = 0;
  while (f(t_in) > level && t_in < 1) t_in += 5e-5;
  const double wrist = 25 + 75 * t_in;
  const Vec3 n = glm::normalize(job.p_WT - job.p_WS);
  const Vec3 inward = (job.arm == Arm::kLeft ? 1.0 : -1.0) * job.axes.right;
  const double across = std::asin(glm::dot(n, inward)) / kDeg;
  const double t = std::clamp(
      (across - kAcrossStartDeg) / (kAcrossFullDeg - kAcrossStartDeg), 0.0,
      1.0);
  return std::clamp(std::max(wrist, 25 + 75 * t), 25.0, 100.0);
}

TEST(ArmIkSwivel, MatchesItsDefinitionForBothArms) {
  std::mt19937 rng(11);
  for (const Arm arm : {Arm::kRight, Arm::kLeft}) {
    ArmIkJob job = CanonicalJob(arm);
    for (int i = 0; i < 2000; ++i) {
      testing::RandomizeTarget(&rng, &job);
      const Vec3 n = glm::normalize(job.p_WT - job.p_WS);
      if (std::abs(glm::dot(n, job.axes.up)) > 0.999) continue;  // branch
      const ArmIkResult r = job.Run();
      ASSERT_NEAR(MeasuredSwivelDeg(job, r.p_WE), r.swivel_deg, 1e-6);
    }
  }
}

TEST(ArmIkSwivel, PositiveSwivelMovesTheElbowOutward) {
  for (const Arm arm : {Arm::kRight, Arm::kLeft}) {
    ArmIkJob job = CanonicalJob(arm);
    job.p_WT = job.p_WS + 0.45 * job.axes.forward;  // straight ahead
    const ArmIkResult r = job.Run();
    const Vec3 outward = (arm == Arm::kLeft ? -1.0 : 1.0) * job.axes.right;
    EXPECT_GT(glm::dot(r.p_WE - job.p_WS, outward), 0.0);
    // at 90° the elbow is straight out at shoulder height
    const Vec3 e90 = PoseAtSwivel(job, r, 90).R_WU * job.rig.upper_dir_U;
    EXPECT_NEAR(glm::dot(e90, job.axes.up), 0, 1e-9);
  }
}

TEST(ArmIkSwivel, FollowsTheWristAndAcrossBodyRuleOnRandomTargets) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> uniform(0, 1);
  for (const Arm arm : {Arm::kRight, Arm::kLeft}) {
    ArmIkJob job = CanonicalJob(arm);
    for (int i = 0; i < 300; ++i) {
      testing::RandomizeTarget(&rng, &job);
      // half the hands near a comfortable pose at some swivel
      if (i % 2)
        SetFunctionalHand(PoseAtSwivel(job, job.Run(), 25 + 75 * uniform(rng)),
                          &job);
      const ArmIkResult r = job.Run();
      ASSERT_NEAR(r.swivel_deg, ExpectedSwivelDeg(job, r), 1e-2) << i;
    }
  }
}

TEST(ArmIkSwivel, KeepsTheLowestSwivelWhenTheWristIsFunctionalThere) {
  for (const Arm arm : {Arm::kRight, Arm::kLeft}) {
    ArmIkJob job = CanonicalJob(arm);
    const Vec3 outward = (arm == Arm::kLeft ? -1.0 : 1.0) * job.axes.right;
    job.p_WT =
        job.p_WS + 0.45 * glm::normalize(job.axes.forward + 0.3 * outward -
                                         0.3 * job.axes.up);
    SetFunctionalHand(PoseAtSwivel(job, job.Run(), 25), &job);
    const ArmIkResult r = job.Run();
    EXPECT_NEAR(r.swivel_deg, 25, 1e-6);
    EXPECT_NEAR(r.wrist_ext_deg, kExtDeg, 1e-6);
    EXPECT_NEAR(r.wrist_ulnar_deg, kUlnarDeg, 1e-6);
  }
}

TEST(ArmIkSwivel, RaisesTheElbowOnlyAsFarAsTheWristNeeds) {
  for (const Arm arm : {Arm::kRight, Arm::kLeft}) {
    ArmIkJob job = CanonicalJob(arm);
    job.p_WT = job.p_WS + Vec3(0.35, 0, -0.25);
    SetFunctionalHand(PoseAtSwivel(job, job.Run(), 100), &job);
    const ArmIkResult r = job.Run();
    EXPECT_GT(r.swivel_deg, 25);
    EXPECT_LT(r.swivel_deg, 100);  // the band is reached before 100°
    EXPECT_LE(std::abs(r.wrist_ext_deg - kExtDeg), kExtDevDeg + 2);
    EXPECT_LE(std::abs(r.wrist_ulnar_deg - kUlnarDeg), kUlnarDevDeg + 2);
  }
}

TEST(ArmIkSwivel, AcrossTheBodyRaisesTheElbow) {
  for (const Arm arm : {Arm::kRight, Arm::kLeft}) {
    const Vec3 inward =
        (arm == Arm::kLeft ? 1.0 : -1.0) * testing::CanonicalAxes().right;
    for (const double across_deg : {0.0, 10.0, 40.0, 70.0, 90.0}) {
      ArmIkJob job = CanonicalJob(arm);
      job.p_WT =
          job.p_WS + 0.4 * (std::cos(across_deg * kDeg) * job.axes.forward +
                            std::sin(across_deg * kDeg) * inward);
      SetFunctionalHand(PoseAtSwivel(job, job.Run(), 25), &job);
      const double expected =
          25 + 75 * std::clamp((across_deg - 10) / 60, 0.0, 1.0);
      EXPECT_NEAR(job.Run().swivel_deg, expected, 1e-6) << across_deg;
    }
  }
}

// Thesis §5.6: base pose (arm along x, elbow axis = up, palm down), elbow,
// fold 90° about z, twist about y toward the target, lift about the twisted
// x axis by (angle to −y) − α. The solver's pose turned back to ψ = 0 is it.
TEST(ArmIkSwivel, ZeroSwivelIsTheThesisThreeStepPose) {
  std::mt19937 rng(3);
  for (const Arm arm : {Arm::kRight, Arm::kLeft}) {
    const double side = arm == Arm::kLeft ? -1.0 : 1.0;
    ArmIkJob job = CanonicalJob(arm);
    const BodyAxes& ax = job.axes;
    // the test rig's rest pose is the base pose
    Quat R_base = glm::angleAxis(0.7, glm::normalize(Vec3(1, 2, 3)));
    if (arm == Arm::kLeft) R_base = testing::Mirror(R_base);
    for (int i = 0; i < 500; ++i) {
      testing::RandomizeTarget(&rng, &job);
      const Vec3 d = job.p_WT - job.p_WS;
      const double a = job.rig.upper_len, b = job.rig.fore_len,
                   c = glm::length(d);
      const Vec3 n_h = d - glm::dot(d, ax.up) * ax.up;
      if (glm::length(n_h) < 1e-3 * c) continue;  // twist undefined
      const Quat fold = glm::angleAxis(side * 90 * kDeg, ax.forward);
      const double twist =
          std::atan2(glm::dot(glm::cross(ax.forward, n_h), ax.up),
                     glm::dot(ax.forward, n_h));
      const Quat turn = glm::angleAxis(twist, ax.up);
      const double alpha = std::acos((a * a + c * c - b * b) / (2 * a * c));
      const double to_down = std::acos(glm::dot(d / c, -ax.up));
      const Vec3 x_twisted = turn * (fold * (side * ax.up));
      const Quat lift = glm::angleAxis(to_down - alpha, x_twisted);
      const Quat thesis = lift * turn * fold * R_base;
      const ArmIkResult r = job.Run();
      const Quat ours = PoseAtSwivel(job, r, 0).R_WU;
      ASSERT_GT(std::abs(glm::dot(thesis, ours)), 1 - 1e-12) << i;
    }
  }
}

// Whether the desired hand lies outside the wrist's anatomical range
// (extension 70°, flexion 80°, ulnar 40°, radial 25°) at either sampled
// swivel, 25° or 100°.
bool HandOutsideAnatomy(const ArmIkJob& job) {
  const ArmIkResult r = job.Run();
  for (const double psi : {25.0, 100.0}) {
    const WristAngles w =
        ComputeWristAngles(job.arm, job.rig, PoseAtSwivel(job, r, psi));
    if (w.ext_deg > 70 || w.ext_deg < -80 || w.ulnar_deg > 40 ||
        w.ulnar_deg < -25) {
      return true;
    }
  }
  return false;
}

// A random reachable target in front of the shoulder's frontal plane.
void RandomFrontTarget(std::mt19937* rng, ArmIkJob* job) {
  testing::RandomizeTarget(rng, job);
  const Vec3 d = job->p_WT - job->p_WS;
  const double behind = glm::dot(d, job->axes.forward);
  if (behind < 0) job->p_WT -= 2 * behind * job->axes.forward;
}

// 1-mm steps along random lines through the front of the workspace, the
// hand held in a fixed orientation (comfortable mid-sweep): the swivel never
// jumps by more than 5°, except where the solution must branch:
//  - within kBranchRadius of the vertical through the shoulder, the
//    swivel's zero (−up made ⟂ the shoulder → target axis) turns by half a
//    turn as the target passes under or over the shoulder (at 1 cm by ~6°
//    per mm);
//  - where the hand is outside the wrist's anatomical range at one of the
//    two sampled swivels the rule interpolates between: that sample is then
//    near the decomposition's singularities (extension ±180° from the
//    functional position, ulnar ±90°) or far from the band and flat in the
//    swivel, and the smallest swivel of the (widened) band moves quickly.
TEST(ArmIkSwivel, IsContinuousAlongOneMillimetreSweeps) {
  constexpr double kBranchRadius = 0.02;  // [m] from the shoulder vertical
  std::mt19937 rng(17);
  int steps = 0, comfortable_steps = 0, jumps = 0;
  for (const Arm arm : {Arm::kRight, Arm::kLeft}) {
    ArmIkJob job = CanonicalJob(arm);
    for (int sweep = 0; sweep < 40; ++sweep) {
      RandomFrontTarget(&rng, &job);
      const Vec3 from = job.p_WT;
      RandomFrontTarget(&rng, &job);
      const Vec3 to = job.p_WT;
      // hand: functional at the middle of the sweep, fixed along it
      job.p_WT = 0.5 * (from + to);
      SetFunctionalHand(PoseAtSwivel(job, job.Run(), 40), &job);
      const int n = static_cast<int>(glm::length(to - from) / 1e-3);
      double last = -1;
      bool last_outside = false;
      for (int s = 0; s <= n; ++s) {
        job.p_WT = from + (to - from) * (static_cast<double>(s) / n);
        const Vec3 d = job.p_WT - job.p_WS;
        const double c = glm::length(d);
        if (c < testing::FoldedReach() || c > 0.58) {
          last = -1;
          continue;
        }
        const double psi = job.Run().swivel_deg;
        const bool outside = HandOutsideAnatomy(job);
        if (last >= 0 && std::abs(psi - last) > 5) {
          const double radial =
              glm::length(d - glm::dot(d, job.axes.up) * job.axes.up);
          EXPECT_TRUE(radial < kBranchRadius || outside || last_outside)
              << "sweep " << sweep << " step " << s << " radial " << radial;
          ++jumps;
        }
        last = psi;
        last_outside = outside;
        ++steps;
        comfortable_steps += !outside;
      }
    }
  }
  EXPECT_GT(steps, 20000);
  // (measured: 29478 steps, 11545 comfortable, no jump at all)
  EXPECT_GT(comfortable_steps, steps / 3);  // the test is not vacuous
  EXPECT_LE(jumps, 10);
}

// The documented branch: as the target passes straight under the shoulder
// the swivel's zero turns by half a turn within kBranchRadius, so the elbow
// swaps sides there (and only there).
TEST(ArmIkSwivel, BranchesOnlyRightUnderTheShoulder) {
  constexpr double kBranchRadius = 0.02;  // [m], as above
  for (const Arm arm : {Arm::kRight, Arm::kLeft}) {
    ArmIkJob job = CanonicalJob(arm);
    const Vec3 below = job.p_WS - 0.4 * job.axes.up;
    Vec3 last_elbow(0.0);
    int flips = 0;
    for (int s = -100; s <= 100; ++s) {
      const double x = s * 1e-3 + 0.5e-3;  // never exactly on the vertical
      job.p_WT = below + x * job.axes.forward;
      const ArmIkResult r = job.Run();
      ExpectNear(r.p_WW, job.p_WT);
      if (s > -100 && glm::length(r.p_WE - last_elbow) > 0.05) {
        EXPECT_LT(std::abs(x), kBranchRadius);
        ++flips;
      }
      last_elbow = r.p_WE;
    }
    EXPECT_EQ(flips, 1);
  }
}

}  // namespace
}  // namespace objik::ik
