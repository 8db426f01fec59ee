// ReachMotion and the GRAB's speed profile and recompute rules (SPEC §7, §8).
#include "objik/ik/reach_motion.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <vector>

#include "fake_character.h"
#include "objik/ik/framework.h"
#include "objik/ik/skeleton.h"

namespace objik::ik {
namespace {

using testing::BuildHumanoidRig;
using testing::FakeCharacter;

constexpr double kDt = 1.0 / 120;

class Ball final : public Object {
 public:
  explicit Ball(Vec3 p) : p_(p) {
    Primitive s;
    s.type = PrimitiveType::kSphere;
    s.size = {0.04, 0, 0};
    prims_.push_back(s);
  }
  std::string Name() const override { return "ball"; }
  Vec3 Position() const override { return p_; }
  Quat Rotation() const override { return Quat(1, 0, 0, 0); }
  void SetPosition(const Vec3& p) override { p_ = p; }
  void SetRotation(const Quat&) override {}
  const std::vector<Primitive>& Primitives() const override { return prims_; }

 private:
  Vec3 p_;
  std::vector<Primitive> prims_;
};

TEST(ReachMotion, MinimumJerkIsSmoothAndInvertible) {
  EXPECT_DOUBLE_EQ(MinimumJerk(0), 0);
  EXPECT_DOUBLE_EQ(MinimumJerk(1), 1);
  EXPECT_DOUBLE_EQ(MinimumJerk(0.5), 0.5);
  EXPECT_DOUBLE_EQ(MinimumJerk(2), 1);
  for (double s : {0.1, 0.37, 0.9}) {
    EXPECT_NEAR(MinimumJerk(InverseMinimumJerk(s)), s, 1e-12);
  }
}

TEST(ReachMotion, PhasesSplitTheProgressByPathLength) {
  const ReachTiming t = PlanReachTiming(0.6, {0.1, 0.2, 0.1});
  EXPECT_NEAR(t.arm_end, kArmEndFraction * 0.6, 1e-12);
  EXPECT_NEAR(MinimumJerk(t.pull_end / t.arm_end), 0.25, 1e-9);
  EXPECT_NEAR(MinimumJerk(t.extend_end / t.arm_end), 0.75, 1e-9);
  EXPECT_LE(t.open_start, kOpenStartFraction * 0.6);
}

TEST(ReachMotion, PullInPointMovesTowardTheShoulderWithDistance) {
  const Vec3 S(0, 0, 0);
  const Vec3 a(0.2, -0.4, -0.3), b(0.5, 0.1, -0.2);
  const Vec3 via = PullInPoint(a, b, S, 0.58);
  EXPECT_LT(glm::length(via - S), glm::length(0.5 * (a + b) - S) - 1e-3);
  const Vec3 near_b = b + Vec3(0.01, 0, 0);
  EXPECT_LT(glm::length(PullInPoint(b, near_b, S, 0.58) - 0.5 * (b + near_b)),
            0.004);
}

// A ball at chest height (a long reach from the hanging arm, ~60 cm) and
// one ~35 cm ahead of the hanging hand.
const Vec3 kFarBall(0.33, -0.25, 1.2);
const Vec3 kNearBall(0.28, -0.25, 0.93);

// Palm speeds of a GRAB of a ball at p_WO [m/s], one per Update.
std::vector<double> PalmSpeeds(double duration, const Vec3& p_WO = kFarBall,
                               double* chord_m = nullptr) {
  FakeCharacter rig = BuildHumanoidRig();
  Ball ball(p_WO);
  Framework fw;
  const int id = fw.NewInteraction(&rig, &ball, duration);
  const Vec3 start = fw.HandPosition(id);
  std::vector<double> speed;
  Vec3 prev = fw.HandPosition(id);
  for (double t = 0; t < duration; t += kDt) {
    fw.Update(kDt);
    const Vec3 p = fw.HandPosition(id);
    speed.push_back(glm::length(p - prev) / kDt);
    prev = p;
  }
  if (chord_m != nullptr) *chord_m = glm::length(prev - start);
  return speed;
}

// Peaks of `v` above `floor`: local maxima that rise more than
// kPeakProminence × the highest value above the lowest point since the last
// peak (smaller wobbles, e.g. the frame chord cutting a tight curve of the
// path, are not peaks).
constexpr double kPeakProminence = 0.01;
int CountPeaks(const std::vector<double>& v, double floor) {
  const double tol = kPeakProminence * *std::max_element(v.begin(), v.end());
  int peaks = 0;
  double valley = v.front(), top = -1;
  for (double x : v) {
    if (top < 0) {  // climbing from a valley
      valley = std::min(valley, x);
      if (x > valley + tol) top = x;
    } else if (x > top) {
      top = x;
    } else if (x < top - tol) {  // fell from a peak
      if (top > floor) ++peaks;
      top = -1;
      valley = x;
    }
  }
  if (top > floor) ++peaks;
  return peaks;
}

// Checks that `v` (one speed per kDt) is one minimum-jerk bell over the
// arm's time; returns peak / minimum-jerk peak.
double ExpectOneMinimumJerkBell(const std::vector<double>& v, double arm_time) {
  const auto peak = std::max_element(v.begin(), v.end());
  double path = 0;
  for (double x : v) path += x * kDt;
  // the minimum-jerk peak for this path length and time: 1.875 × path / T
  const double mj_peak = 1.875 * path / arm_time;
  EXPECT_LE(*peak, 1.2 * mj_peak);
  // one maximum: no secondary peak above 10 % of the main one
  EXPECT_EQ(CountPeaks(v, 0.1 * *peak), 1);
  const double t_peak = (peak - v.begin()) * kDt / arm_time;
  EXPECT_GT(t_peak, 0.35);
  EXPECT_LT(t_peak, 0.65);
  // at rest at the start and once the arm has arrived
  EXPECT_LT(v.front(), 0.05 * *peak);
  const size_t i_end = static_cast<size_t>(std::ceil(arm_time / kDt));
  EXPECT_LT(i_end, v.size());
  if (i_end < v.size()) {
    EXPECT_LT(v[i_end], 0.05 * *peak);
  }
  EXPECT_LT(v.back(), 1e-6);
  return *peak / mj_peak;
}

TEST(ReachMotion, PalmSpeedIsOneMinimumJerkBell) {
  for (const Vec3& ball : {kFarBall, kNearBall}) {
    for (double duration : {0.6, 1.0}) {
      double chord = 0;
      const std::vector<double> v = PalmSpeeds(duration, ball, &chord);
      const double ratio =
          ExpectOneMinimumJerkBell(v, kArmEndFraction * duration);
      std::printf(
          "reach %.2f m in %.1f s: peak %.2f m/s = %.3f x minimum "
          "jerk\n",
          chord, duration, *std::max_element(v.begin(), v.end()), ratio);
    }
  }
}

// A 1 s GRAB (0.8 s of arm motion, a human duration): the peak palm speed
// of a ~35 cm reach is human. (With the default 0.6 s the arm has 0.48 s and
// the palm's path is ~1.4 × its chord: ~2.2 m/s, see the printed numbers.)
TEST(ReachMotion, PeakPalmSpeedOfA35cmReachIsInTheHumanRange) {
  double chord = 0;
  const std::vector<double> v = PalmSpeeds(1.0, kNearBall, &chord);
  EXPECT_NEAR(chord, 0.37, 0.04);
  const double peak = *std::max_element(v.begin(), v.end());
  EXPECT_GT(peak, 0.5);
  EXPECT_LT(peak, 1.5);
  RecordProperty("peak_mps", std::to_string(peak));
}

TEST(ReachMotion, PalmPathRunsFromThePalmNowToThePalmAtTheTarget) {
  FakeCharacter rig = BuildHumanoidRig();
  const Skeleton sk = IdentifySkeleton(rig);
  const ArmOutputRig out = BuildArmOutputRig(rig, sk, Arm::kRight);
  ASSERT_TRUE(out.ok) << out.reason;
  const ArmBones& arm = sk.arms[0];
  ArmIkJob job;
  job.axes = CurrentBodyAxes(sk, rig);
  job.p_WS = rig.BonePosition(arm.upper_arm);
  job.p_WT = job.p_WS + Vec3(0.35, 0.0, -0.2);
  job.hand_long_W = job.axes.forward;
  job.hand_back_W = -job.axes.right;
  job.rig = arm.rig;
  const ArmIkResult ik = job.Run();
  ASSERT_EQ(ik.status, IkStatus::kOk);
  const Quat R_W_parent = rig.BoneRotation(rig.Parent(arm.upper_arm));
  ReachKeys keys;
  keys.pull_in = keys.hand_rough = ReadSlotRotations(rig, out);
  ArmLocalFromWorld(out, ik.pose, ik.wrist_twist_deg, R_W_parent,
                    &keys.final_pose);
  keys.extend = keys.final_pose;
  const PalmPath path = SamplePalmPath(out, ReadSlotRotations(rig, out), keys,
                                       job.p_WS, R_W_parent);
  ASSERT_EQ(path.q.size(), 3u * kPalmPathSamples + 1);
  const Vec3 palm_now =
      PalmPoint(out, rig.BonePosition(arm.hand), rig.BoneRotation(arm.hand));
  EXPECT_LT(glm::length(path.p_W.front() - palm_now), 1e-9);
  EXPECT_LT(
      glm::length(path.p_W.back() - PalmPoint(out, ik.p_WW, ik.pose.R_WH)),
      1e-6);
  EXPECT_DOUBLE_EQ(path.lambda.front(), 0);
  EXPECT_NEAR(path.lambda.back(), 1, 1e-12);
  for (size_t j = 1; j < path.q.size(); ++j) {
    EXPECT_GT(path.lambda[j], path.lambda[j - 1]);
  }
  EXPECT_GE(path.length_m, glm::length(path.p_W.back() - path.p_W.front()));
  // a pull-in phase that stays put still gets some time
  const ReachTiming t = PlanPalmPathTiming(0.6, path);
  EXPECT_GT(t.pull_end, 0);
  EXPECT_GT(t.extend_end, t.pull_end);
}

// Recomputes during a GRAB + 0.5 s HOLD while the body breathes (2 mm).
int RecomputesUnderBreathing(RecomputePolicy policy) {
  FakeCharacter rig = BuildHumanoidRig();
  Ball ball({0.33, -0.25, 1.2});
  Framework fw;
  fw.SetRecomputePolicy(policy);
  const int id = fw.NewInteraction(&rig, &ball);
  const Vec3 p0 = rig.Position();
  for (double t = 0; t < 1.1; t += kDt) {
    rig.SetRootPose(p0 + Vec3(0, 0, 0.002 * std::sin(2 * M_PI * 0.25 * t)),
                    rig.Rotation());
    fw.Update(kDt);
  }
  EXPECT_TRUE(fw.HasGrabbed(id));
  EXPECT_LT(glm::length(fw.HandPosition(id) - ball.Position()), 0.04 + 1e-6);
  return fw.Info(id).recomputes;
}

TEST(ReachMotion, ThesisRulesRecomputeLessThanEveryFrameUnderBreathing) {
  const int thesis = RecomputesUnderBreathing(RecomputePolicy::kThesisRules);
  const int every = RecomputesUnderBreathing(RecomputePolicy::kEveryFrame);
  EXPECT_LT(thesis, every);
  RecordProperty("thesis", thesis);
  RecordProperty("every", every);
  std::printf("recomputes: thesis %d, every frame %d\n", thesis, every);
}

}  // namespace
}  // namespace objik::ik

namespace objik::ik {
namespace {

// A path whose palm progress runs unevenly along q (fast, then slow).
PalmPath UnevenPath() {
  PalmPath path;
  for (int j = 0; j <= 12; ++j) {
    const double q = j / 12.0;
    path.q.push_back(q);
    path.lambda.push_back(q < 0.5 ? 1.4 * q : 0.7 + 0.6 * (q - 0.5));
  }
  return path;
}

TEST(ProgressAt, PassesThroughTheSamplesAndNeverTurnsBack) {
  const PalmPath path = UnevenPath();
  for (size_t j = 0; j < path.q.size(); ++j) {
    EXPECT_NEAR(ProgressAt(path, path.lambda[j]), path.q[j], 1e-12) << j;
  }
  double last = -1;
  for (int i = 0; i <= 10000; ++i) {
    const double q = ProgressAt(path, i / 10000.0);
    EXPECT_GE(q, last) << i;
    last = q;
  }
}

TEST(ProgressAt, HasNoKinkAtASample) {
  const PalmPath path = UnevenPath();
  constexpr double kH = 1e-7;
  for (size_t j = 1; j + 1 < path.q.size(); ++j) {
    const double s = path.lambda[j];
    const double left = (ProgressAt(path, s) - ProgressAt(path, s - kH)) / kH;
    const double right = (ProgressAt(path, s + kH) - ProgressAt(path, s)) / kH;
    EXPECT_NEAR(left, right, 1e-4) << j;
  }
}

}  // namespace
}  // namespace objik::ik
