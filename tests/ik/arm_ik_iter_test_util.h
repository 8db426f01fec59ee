// Test helpers for the comparison arm IK solvers (CCD, FABRIK, DLS): a rig
// built by hand, root transforms, seeded random targets and the checks every
// solver's result must pass. Independent of the analytic solver.
#ifndef OBJIK_TESTS_IK_ARM_IK_ITER_TEST_UTIL_H_
#define OBJIK_TESTS_IK_ARM_IK_ITER_TEST_UTIL_H_

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "objik/ik/arm_ik.h"

namespace objik::ik::iter_test {

inline constexpr double kUpperLen = 0.3255;  // [m]
inline constexpr double kForeLen = 0.2555;   // [m]
inline constexpr double kHandLen = 0.189;    // [m]
inline constexpr double kElbowMaxDeg = 150;  // SPEC §6 step 5

// A root transform applied to the whole character (STYLE.md: identity,
// translated, rotated; the mirrored case is the left arm).
struct Root {
  std::string name;
  Quat R{1, 0, 0, 0};
  Vec3 p{0.0};
};

inline std::vector<Root> AllRoots() {
  return {{"identity", {1, 0, 0, 0}, {0, 0, 0}},
          {"translated", {1, 0, 0, 0}, {1.5, -2.0, 0.3}},
          {"rotated",
           glm::angleAxis(2.1, glm::normalize(Vec3(0.3, -1.0, 0.6))),
           {-0.4, 0.7, 0.1}}};
}

// A job for one arm of a character standing z-up, facing +x (right = −y),
// the arm hanging down (palm toward the body) in its rest pose with the
// elbow flexed by `elbow_rest_rad`, bone frames deliberately not aligned
// with the world. The target is the shoulder until set.
inline ArmIkJob MakeJob(IkMethod method, Arm arm, double elbow_rest_rad = 0,
                        const Root& root = {}) {
  const double side = arm == Arm::kLeft ? 1.0 : -1.0;  // +y is the left
  const Vec3 down(0, 0, -1);
  const Vec3 flex_axis(0, -1, 0);  // positive rotation swings the forearm
                                   // forward (+x), for either arm
  const Vec3 out(0, side, 0);      // away from the body
  // arbitrary bone frames in world, rest pose
  const Quat Q_U = glm::angleAxis(0.7, glm::normalize(Vec3(1, 2, 3)));
  const Quat Q_F_straight =
      glm::angleAxis(-1.3, glm::normalize(Vec3(-2, 1, 1)));
  const Quat Q_F = glm::angleAxis(elbow_rest_rad, flex_axis) * Q_F_straight;
  const Quat Q_H = glm::angleAxis(2.4, glm::normalize(Vec3(0.5, -1, 2)));
  ArmIkJob job;
  job.arm = arm;
  job.method = method;
  ArmRig& rig = job.rig;
  rig.upper_dir_U = glm::conjugate(Q_U) * down;
  rig.fore_dir_F = glm::conjugate(Q_F_straight) * down;
  rig.elbow_axis_F = glm::conjugate(Q_F_straight) * flex_axis;
  rig.R_UF_rest = glm::conjugate(Q_U) * Q_F;
  rig.elbow_rest_rad = elbow_rest_rad;
  // the hand continues the forearm; its back faces outward
  const Vec3 fore_rest = Q_F * rig.fore_dir_F;
  rig.R_FH_rest = glm::conjugate(Q_F) * Q_H;
  rig.hand_long_H = glm::conjugate(Q_H) * fore_rest;
  rig.hand_back_H = glm::normalize(
      glm::conjugate(Q_H) * (out - fore_rest * glm::dot(out, fore_rest)));
  rig.upper_len = kUpperLen;
  rig.fore_len = kForeLen;
  rig.hand_len = kHandLen;
  rig.hand_thickness = 0.03;
  // the character in world, through the root transform
  job.axes.right = root.R * Vec3(0, -1, 0);
  job.axes.up = root.R * Vec3(0, 0, 1);
  job.axes.forward = root.R * Vec3(1, 0, 0);
  job.p_WS = root.p + root.R * Vec3(0, 0.18 * side, 1.4);
  job.start.R_WU = root.R * Q_U;
  job.start.R_WF = root.R * Q_F;
  job.start.R_WH = root.R * Q_H;
  job.p_WT = job.p_WS;
  return job;
}

// Uniform random unit vector.
inline Vec3 RandomUnit(std::mt19937& rng) {
  std::normal_distribution<double> normal;
  Vec3 v;
  do {
    v = Vec3(normal(rng), normal(rng), normal(rng));
  } while (glm::length(v) < 1e-6);
  return glm::normalize(v);
}

// Sets a random target at `reach_frac` × (upper + fore) in a uniform random
// direction from the shoulder, and random orthonormal hand axes.
inline void SetRandomTarget(std::mt19937& rng, double reach_frac,
                            ArmIkJob* job) {
  const double reach = job->rig.upper_len + job->rig.fore_len;
  job->p_WT = job->p_WS + reach_frac * reach * RandomUnit(rng);
  job->hand_long_W = RandomUnit(rng);
  const Vec3 other = RandomUnit(rng);
  job->hand_back_W = glm::normalize(
      other - job->hand_long_W * glm::dot(other, job->hand_long_W));
}

// Reachable distances as a fraction of the full reach: from just outside the
// fully flexed elbow (150°: 28 % of the reach) to 97 % of the reach.
inline constexpr double kMinReachFrac = 0.32;
inline constexpr double kMaxReachFrac = 0.97;

// The elbow flexion of a result about the rig's hinge; fails the test when
// the forearm is not a pure hinge rotation of the upper arm (1e-9).
inline double CheckHingeElbowDeg(const ArmIkJob& job,
                                 const ArmIkResult& result) {
  const Quat hinge = glm::conjugate(job.rig.R_UF_rest) *
                     glm::conjugate(result.pose.R_WU) * result.pose.R_WF;
  // a rotation about the axis leaves the axis where it is
  const Vec3 moved = hinge * job.rig.elbow_axis_F;
  EXPECT_NEAR(glm::length(moved - job.rig.elbow_axis_F), 0, 1e-9);
  const Quat h = hinge.w < 0 ? -hinge : hinge;
  const double rel =
      2 * std::atan2(glm::dot(Vec3(h.x, h.y, h.z), job.rig.elbow_axis_F), h.w);
  return (job.rig.elbow_rest_rad + rel) * 180 / M_PI;
}

// Checks shared by every solved result: finite, a pure hinge elbow in
// [0°, 150°], the hand axes exactly as asked.
inline void CheckSolvedPose(const ArmIkJob& job, const ArmIkResult& result) {
  ASSERT_EQ(result.status, IkStatus::kOk);
  ASSERT_TRUE(std::isfinite(result.p_WW.x) && std::isfinite(result.p_WW.y) &&
              std::isfinite(result.p_WW.z));
  const double elbow_deg = CheckHingeElbowDeg(job, result);
  EXPECT_GE(elbow_deg, -1e-9);
  EXPECT_LE(elbow_deg, kElbowMaxDeg + 1e-9);
  // FinishArmIkResult takes acos of a dot product: ~1e-6° near straight
  EXPECT_NEAR(elbow_deg, result.elbow_flex_deg, 1e-5);
  const Vec3 hand_long = result.pose.R_WH * job.rig.hand_long_H;
  const Vec3 hand_back = result.pose.R_WH * job.rig.hand_back_H;
  EXPECT_NEAR(glm::length(hand_long - job.hand_long_W), 0, 1e-9);
  EXPECT_NEAR(glm::length(hand_back - job.hand_back_W), 0, 1e-9);
  EXPECT_LE(result.iterations, job.max_iterations);
}

// Outcome of solving many random targets with one job set-up.
struct SweepStats {
  int count = 0;
  int reached = 0;
  double mean_iterations = 0;
  double worst_reached_err_m = 0;  // over the reached targets
};

// Solves `count` seeded random reachable targets from the job's start pose,
// checking every result (CheckSolvedPose, `reached` honest).
inline SweepStats SolveRandomTargets(ArmIkJob job, int count, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> frac(kMinReachFrac, kMaxReachFrac);
  SweepStats stats;
  for (int i = 0; i < count; ++i) {
    SetRandomTarget(rng, frac(rng), &job);
    const ArmIkResult result = job.Run();
    CheckSolvedPose(job, result);
    const double err_m = glm::length(result.p_WW - job.p_WT);
    EXPECT_EQ(result.reached, err_m <= job.tolerance_m);
    ++stats.count;
    stats.mean_iterations += result.iterations;
    if (result.reached) {
      ++stats.reached;
      stats.worst_reached_err_m = std::max(stats.worst_reached_err_m, err_m);
    }
  }
  stats.mean_iterations /= count;
  return stats;
}

// Every root × both arms: at least `min_fraction` of 1000 random reachable
// targets reached from the rest pose (elbow rest flexion `elbow_rest_rad`).
inline void ExpectReachesRandomTargets(IkMethod method, int max_iterations,
                                       double elbow_rest_rad,
                                       double min_fraction) {
  for (const Root& root : AllRoots()) {
    for (Arm arm : {Arm::kRight, Arm::kLeft}) {
      SCOPED_TRACE(root.name + (arm == Arm::kLeft ? " left" : " right"));
      ArmIkJob job = MakeJob(method, arm, elbow_rest_rad, root);
      job.max_iterations = max_iterations;
      const SweepStats stats = SolveRandomTargets(job, 1000, 7);
      EXPECT_GE(stats.reached, min_fraction * stats.count)
          << "mean iterations " << stats.mean_iterations;
      EXPECT_LE(stats.worst_reached_err_m, job.tolerance_m);
    }
  }
}

// Validate() rejections come back as kInvalidInput with default outputs.
inline void ExpectRejectsInvalidInput(IkMethod method) {
  const ArmIkJob good = [&] {
    ArmIkJob job = MakeJob(method, Arm::kRight);
    job.p_WT = job.p_WS + Vec3(0.3, 0, -0.2);
    return job;
  }();
  ASSERT_EQ(good.Run().status, IkStatus::kOk);
  std::vector<std::pair<std::string, ArmIkJob>> bad;
  auto add = [&](const std::string& name, auto edit) {
    ArmIkJob job = good;
    edit(job);
    bad.emplace_back(name, job);
  };
  add("NaN target", [](ArmIkJob& j) { j.p_WT.x = std::nan(""); });
  add("target at the shoulder", [](ArmIkJob& j) { j.p_WT = j.p_WS; });
  add("zero tolerance", [](ArmIkJob& j) { j.tolerance_m = 0; });
  add("no iterations", [](ArmIkJob& j) { j.max_iterations = 0; });
  add("NaN start", [](ArmIkJob& j) { j.start.R_WF.w = std::nan(""); });
  add("hand axes not orthogonal",
      [](ArmIkJob& j) { j.hand_back_W = j.hand_long_W; });
  add("zero upper arm", [](ArmIkJob& j) { j.rig.upper_len = 0; });
  for (const auto& [name, job] : bad) {
    SCOPED_TRACE(name);
    const ArmIkResult result = job.Run();
    EXPECT_EQ(result.status, IkStatus::kInvalidInput);
    EXPECT_FALSE(result.reached);
    EXPECT_EQ(result.iterations, 0);
  }
}

// A target beyond the straight arm: finite, not reached, the arm stretched
// toward it (wrist on the shoulder → target ray, nearly straight elbow).
inline void ExpectStretchesTowardUnreachable(IkMethod method) {
  std::mt19937 rng(11);
  for (const Root& root : AllRoots()) {
    for (Arm arm : {Arm::kRight, Arm::kLeft}) {
      ArmIkJob job = MakeJob(method, arm, 0.3, root);
      for (int i = 0; i < 50; ++i) {
        SetRandomTarget(rng, 1.6, &job);
        const ArmIkResult result = job.Run();
        CheckSolvedPose(job, result);
        EXPECT_FALSE(result.reached);
        const Vec3 wrist = result.p_WW - job.p_WS;
        const Vec3 target = glm::normalize(job.p_WT - job.p_WS);
        EXPECT_NEAR(glm::dot(glm::normalize(wrist), target), 1, 1e-6);
        EXPECT_GT(glm::length(wrist), 0.999 * (kUpperLen + kForeLen));
      }
    }
  }
}

// A target nearer than the fully flexed elbow allows: finite, not reached,
// elbow at its 150° limit, wrist toward the target.
inline void ExpectHoldsElbowLimitForTooNearTarget(IkMethod method) {
  std::mt19937 rng(13);
  ArmIkJob job = MakeJob(method, Arm::kRight, 0.3);
  for (int i = 0; i < 50; ++i) {
    SetRandomTarget(rng, 0.15, &job);
    const ArmIkResult result = job.Run();
    CheckSolvedPose(job, result);
    EXPECT_FALSE(result.reached);
    EXPECT_NEAR(result.elbow_flex_deg, kElbowMaxDeg, 0.5);
  }
}

// A start already on target takes no iteration; a cap of one iteration is
// honoured; a start whose forearm is off the hinge (twisted) still ends on
// the hinge.
inline void ExpectHonoursStartAndIterationCap(IkMethod method) {
  ArmIkJob job = MakeJob(method, Arm::kRight, 0.3);
  Vec3 p_WE, p_WW;
  ArmForward(job.rig, job.p_WS, job.start, &p_WE, &p_WW);
  job.p_WT = p_WW;
  ArmIkResult result = job.Run();
  CheckSolvedPose(job, result);
  EXPECT_TRUE(result.reached);
  EXPECT_EQ(result.iterations, 0);

  std::mt19937 rng(17);
  SetRandomTarget(rng, 0.7, &job);
  job.max_iterations = 1;
  result = job.Run();
  CheckSolvedPose(job, result);
  EXPECT_EQ(result.iterations, 1);

  job.max_iterations = 100;
  job.start.R_WF =
      job.start.R_WF * glm::angleAxis(0.5, job.rig.fore_dir_F);  // twisted
  CheckSolvedPose(job, job.Run());
}

}  // namespace objik::ik::iter_test

#endif  // OBJIK_TESTS_IK_ARM_IK_ITER_TEST_UTIL_H_
