// The interception choice (intercept.h): inside reach, feasible time,
// refusal of uncatchable throws, and the catch schedule.
#include "objik/ik/intercept.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

#include "arm_ik_test_rig.h"
#include "intercept_test_util.h"
#include "objik/ik/catch_grip.h"
#include "objik/ik/reach_motion.h"

namespace objik::ik {
namespace {

using testing::Ball;
using testing::FlightThrough;
using testing::JobFor;
using testing::RightArm;

TEST(CatchSchedule, MatchesTheObjectAtTheCatchAndRestsAtBothEnds) {
  CatchSchedule s{0.5, 0.6, 0.7};
  double rate = -1, accel = -1;
  EXPECT_DOUBLE_EQ(s.Sigma(0.4, &rate), s.sigma_ready());
  EXPECT_DOUBLE_EQ(rate, 0);
  EXPECT_NEAR(s.Sigma(0.6, &rate, &accel), 0.6, 1e-12);
  EXPECT_NEAR(rate, 1, 1e-12);
  EXPECT_NEAR(accel, 0, 1e-12);
  EXPECT_NEAR(s.Sigma(0.7 - 1e-12, &rate), s.sigma_stop(), 1e-9);
  EXPECT_NEAR(rate, 0, 1e-9);
  // σ is continuous and never runs ahead of the object after the catch
  double prev = s.Sigma(0.45);
  for (double t = 0.45; t < 0.75; t += 1e-4) {
    const double now = s.Sigma(t);
    EXPECT_GE(now, prev - 1e-12);
    EXPECT_LT(now - prev, 1.1e-4);
    prev = now;
  }
}

TEST(MinGrabDuration, GrowsWithDistanceAboveTheMinimum) {
  EXPECT_DOUBLE_EQ(MinGrabDuration(0.0), kMinCatchGrab_s);
  EXPECT_GT(MinGrabDuration(1.0), MinGrabDuration(0.6));
  EXPECT_NEAR(MinGrabDuration(1.0, 6.0, 0.0),
              1.875 * 1.25 / 6.0 / kArmEndFraction, 1e-12);
}

TEST(InterceptJob, ChoosesAFeasiblePointInsideReach) {
  // a slow lob from 2.2 m, through the middle of the right arm's sphere
  const TrajectoryFit fit =
      FlightThrough(Vec3(2.2, -0.2, 1.6), Vec3(0.35, -0.2, 1.35), 1.1);
  ASSERT_TRUE(fit.ok());
  const std::vector<Primitive> ball = Ball();
  InterceptJob job = JobFor(&fit, &ball);
  // the sphere grip of SPEC §4 takes a ball from above: any side here
  // (the approach condition has its own test)
  job.options.min_approach_cos = -1;
  ASSERT_TRUE(job.Validate());
  const InterceptPlan plan = job.Run();
  ASSERT_TRUE(plan.ok()) << "margin " << plan.margin_m << " slack "
                         << plan.time_slack_s << " accel "
                         << plan.peak_accel_mps2 << " cos " << plan.approach_cos
                         << " t " << plan.schedule.t_catch;
  EXPECT_EQ(plan.arm, 0);
  const InterceptArm& a = job.arms[0];
  EXPECT_LE(glm::length(plan.p_WO_catch - a.reach.centre_W),
            a.reach.radius - job.options.limits.margin_m);
  EXPECT_LE(glm::length(plan.p_WC_catch - a.reach.centre_W), a.reach.radius);
  EXPECT_GE(plan.margin_m, 0);
  EXPECT_GE(plan.time_slack_s, 0);
  EXPECT_LE(plan.peak_accel_mps2, job.options.limits.max_accel_mps2 + 1e-9);
  EXPECT_GE(plan.approach_cos, job.options.min_approach_cos);
  // the time is one the arm can make: the GRAB covers the reach to the
  // ready point, and the catch is where the fit says the object will be
  EXPECT_NEAR(plan.grab_s, plan.schedule.t_catch - plan.t_start, 1e-12);
  EXPECT_GE(plan.t_start, job.t_now);
  const Vec3 ready = fit.path.PositionAt(plan.schedule.sigma_ready());
  EXPECT_GE(plan.grab_s, MinGrabDuration(glm::length(ready - a.p_W_palm)));
  // the closing phase holds the ramp and the match
  EXPECT_GE(plan.grab_s, ClosingGrabDuration(plan.schedule) - 1e-12);
  EXPECT_LT(
      glm::length(plan.p_WO_catch - fit.path.PositionAt(plan.schedule.t_catch)),
      1e-12);
}

TEST(InterceptJob, PrefersTheCatchTheShoulderTurnsSlowerFor) {
  const TrajectoryFit fit =
      FlightThrough(Vec3(2.2, -0.2, 1.6), Vec3(0.35, -0.2, 1.35), 1.1);
  const std::vector<Primitive> ball = Ball();
  InterceptJob job = JobFor(&fit, &ball);
  job.options.min_approach_cos = -1;
  job.options.shoulder_rate_weight_m = 0;
  const InterceptPlan roomy = job.Run();
  job.options.shoulder_rate_weight_m = 0.05;
  const InterceptPlan slow = job.Run();
  ASSERT_TRUE(roomy.ok());
  ASSERT_TRUE(slow.ok());
  // the rate is that of the line from the shoulder to the contact point
  // when the hand moves with the object there
  const Vec3 d = slow.p_WC_catch - job.arms[slow.arm].p_WS;
  const Vec3 u = glm::normalize(d);
  const Vec3 across = slow.v_WO_catch - glm::dot(slow.v_WO_catch, u) * u;
  EXPECT_NEAR(slow.shoulder_rate_radps, glm::length(across) / glm::length(d),
              1e-12);
  EXPECT_LT(slow.shoulder_rate_radps, roomy.shoulder_rate_radps - 0.5)
      << slow.shoulder_rate_radps << " " << roomy.shoulder_rate_radps;
  job.options.shoulder_rate_weight_m = -1;
  EXPECT_FALSE(job.Validate());
}

TEST(InterceptJob, RefusesAThrowThatMissesTheEnvelope) {
  // passes 0.3 m beside the right sphere's surface
  const TrajectoryFit fit =
      FlightThrough(Vec3(3, -1.2, 1.5), Vec3(0.3, -1.17, 1.4), 0.9);
  const std::vector<Primitive> ball = Ball();
  const InterceptPlan plan = JobFor(&fit, &ball).Run();
  EXPECT_EQ(plan.status, InterceptStatus::kNoFeasiblePoint);
  EXPECT_EQ(plan.failure, InterceptFailure::kReach);
  EXPECT_LT(plan.margin_m, 0);
}

TEST(InterceptJob, RefusesACatchTheArmCannotMakeInTime) {
  // inside reach, but the object arrives before any GRAB could
  const TrajectoryFit fit =
      FlightThrough(Vec3(2.2, -0.2, 1.6), Vec3(0.35, -0.2, 1.35), 1.1);
  const std::vector<Primitive> ball = Ball();
  InterceptJob job = JobFor(&fit, &ball);
  job.t_now = 1.0;  // 0.1 s before the object is there
  job.options.horizon_s = 0.15;
  const InterceptPlan plan = job.Run();
  EXPECT_FALSE(plan.ok());
  EXPECT_EQ(plan.failure, InterceptFailure::kTime);
  const InterceptPlan late = job.Evaluate(0, 1.1);
  EXPECT_FALSE(late.ok());
  EXPECT_EQ(late.failure, InterceptFailure::kTime);
  EXPECT_LT(late.time_slack_s, 0);
  EXPECT_LT(late.t_start, job.t_now);
}

TEST(InterceptJob, TurnsThePalmOfABallGripToTheIncomingBall) {
  // the lob falls steeply: SPEC §4's sphere grip would take the ball from
  // above with the back of the hand toward it; the catch grip puts the
  // sphere's normal along the flight (catch_grip.h)
  const TrajectoryFit fit =
      FlightThrough(Vec3(2.2, -0.2, 1.6), Vec3(0.35, -0.2, 1.35), 1.1);
  const std::vector<Primitive> ball = Ball();
  InterceptJob job = JobFor(&fit, &ball);
  const InterceptPlan plan = job.Run();
  ASSERT_TRUE(plan.ok());
  EXPECT_EQ(plan.failure, InterceptFailure::kNone);
  EXPECT_EQ(plan.direction, 1);
  EXPECT_GT(plan.approach_cos, 0.99);
  EXPECT_NEAR(glm::dot(plan.back_W, glm::normalize(plan.v_WO_catch)), 1, 1e-9);
  // no palm faces the flight better than straight on: refused for it
  job.options.min_approach_cos = 1.01;
  const InterceptPlan turned = job.Run();
  EXPECT_FALSE(turned.ok());
  EXPECT_EQ(turned.failure, InterceptFailure::kApproach);
}

TEST(InterceptJob, RefusesAThrowTooFastForTheHandToMatch) {
  // a flat 14 m/s throw through the middle of the sphere: no corridor
  // inside reach lets the hand reach its speed and stop again
  const TrajectoryFit fit =
      FlightThrough(Vec3(5.0, -0.2, 1.45), Vec3(0.35, -0.2, 1.40), 0.33);
  const std::vector<Primitive> ball = Ball();
  InterceptJob job = JobFor(&fit, &ball);
  job.t_now = 0.0;
  const InterceptPlan plan = job.Run();
  EXPECT_FALSE(plan.ok());
  EXPECT_LT(plan.margin_m, 0);
}

TEST(CatchSchedule, MovesWithTheObjectThroughTheMatchWindow) {
  CatchSchedule s{0.5, 0.6, 0.7, 0.56};
  double rate = -1;
  EXPECT_NEAR(s.Sigma(0.56, &rate), 0.56, 1e-12);
  EXPECT_NEAR(rate, 1, 1e-12);
  EXPECT_DOUBLE_EQ(s.Sigma(0.58, &rate), 0.58);
  EXPECT_DOUBLE_EQ(rate, 1);
  EXPECT_NEAR(s.sigma_ready(), 0.56 - 0.03, 1e-12);
}

TEST(MatchSchedule, TakesTheShortestRampAndStopTheLimitsAllow) {
  CatchLimits l;
  const CatchSchedule c = MatchSchedule(1.0, 6.0, l);
  EXPECT_DOUBLE_EQ(c.t_catch, 1.0);
  EXPECT_NEAR(c.match(), 1.0 - l.match_s, 1e-12);
  EXPECT_NEAR(c.match() - c.t_arm, 1.5 * 6.0 / l.max_accel_mps2, 1e-12);
  EXPECT_NEAR(c.t_stop - 1.0, 1.5 * 6.0 / l.stop_accel_mps2, 1e-12);
  // the peak of σ'' × speed is the limit
  double peak = 0;
  for (double t = c.t_arm; t < c.match(); t += 1e-4) {
    double rate = 0, accel = 0;
    c.Sigma(t, &rate, &accel);
    peak = std::max(peak, 6.0 * accel);
  }
  EXPECT_NEAR(peak, l.max_accel_mps2, 1.0);
  EXPECT_NEAR(ClosingGrabDuration(c), (1.0 - c.t_arm) / (1 - kArmEndFraction),
              1e-12);
}

TEST(MatchableJob, AcceptsASlowLobAndRejectsAFastThrowAndAMiss) {
  const auto matchable = [](const TrajectoryFit& fit) {
    MatchableJob job;
    job.path = &fit.path;
    job.arms = {Sphere{Vec3(0, -0.2, 1.43), 0.67},
                Sphere{Vec3(0, 0.2, 1.43), 0.67}};
    job.t_earliest_start = kCatchReaction_s;
    job.t_end = 1.5;
    return job.Run();
  };
  // FlightThrough anchors the path at its last observation: same positions
  EXPECT_TRUE(matchable(
      FlightThrough(Vec3(2.2, -0.2, 1.6), Vec3(0.35, -0.2, 1.35), 1.1)));
  EXPECT_FALSE(matchable(
      FlightThrough(Vec3(5.0, -0.2, 1.45), Vec3(0.35, -0.2, 1.40), 0.33)));
  EXPECT_FALSE(
      matchable(FlightThrough(Vec3(3, -1.2, 1.5), Vec3(0.3, -1.17, 1.4), 0.9)));
}

TEST(CatchGripOf, PutsASpheresNormalAlongTheBackAndLeavesOthersAlone) {
  Primitive sphere = Ball()[0];
  const Quat R_WO = glm::angleAxis(0.7, glm::normalize(Vec3(1, 2, 3)));
  const Vec3 back = glm::normalize(Vec3(-1, 0.2, -0.5));
  const CatchGrip g = CatchGripOf(sphere, R_WO, back);
  EXPECT_EQ(g.direction, 1);
  const Vec3 z_W = R_WO * (g.primitive.R_OP * Vec3(0, 0, 1));
  EXPECT_NEAR(glm::length(z_W - back), 0, 1e-12);
  Primitive box;
  box.type = PrimitiveType::kBox;
  EXPECT_EQ(CatchGripOf(box, R_WO, back).direction, 0);
  // the candidate normals: the direction itself, then tilted rings
  EXPECT_EQ(CatchNormal(back, 0), back);
  for (int i = 1; i < kCatchNormals; ++i) {
    const Vec3 n = CatchNormal(back, i);
    EXPECT_NEAR(glm::length(n), 1, 1e-12);
    const double tilt = std::acos(glm::dot(n, back)) * 180 / M_PI;
    EXPECT_NEAR(tilt, kCatchTiltsDeg[(i - 1) / kCatchAzimuths], 1e-6);
  }
}

TEST(WristExcessDeg, IsZeroInsideAndTheLargestOvershootOutside) {
  WristRange r;
  r.ext_min_deg = -80;
  r.ext_max_deg = 70;
  r.ulnar_min_deg = -20;
  r.ulnar_max_deg = 35;
  r.twist_max_deg = 85;
  EXPECT_EQ(WristExcessDeg(r, 0, 0, 0), 0);
  EXPECT_EQ(WristExcessDeg(r, 70, -20, -85), 0);
  EXPECT_DOUBLE_EQ(WristExcessDeg(r, 75, 0, 0), 5);
  EXPECT_DOUBLE_EQ(WristExcessDeg(r, 0, -30, 90), 10);
  EXPECT_DOUBLE_EQ(WristExcessDeg(r, 0, 0, -100), 15);
}

// With the arm's rig given, a grip counts only when the analytic arm IK
// takes it with the wrist inside its range: the same lob is caught with an
// unlimited wrist and refused with a wrist that cannot bend at all.
TEST(InterceptJob, RefusesAGripTheWristCannotTake) {
  const TrajectoryFit fit =
      FlightThrough(Vec3(2.2, -0.2, 1.6), Vec3(0.35, -0.2, 1.35), 1.1);
  const std::vector<Primitive> ball = Ball();
  InterceptJob job = JobFor(&fit, &ball);
  job.options.min_approach_cos = -1;
  job.arms[0].rig = testing::RightArmRig(0);
  job.arms[0].p_WS = testing::RightShoulder();
  job.arms[0].reach.centre_W = job.arms[0].p_WS;
  job.arms[0].axes = testing::CanonicalAxes();
  const InterceptPlan free_wrist = job.Run();
  ASSERT_TRUE(free_wrist.ok());
  EXPECT_EQ(free_wrist.wrist_excess_deg, 0);
  WristRange rigid;
  rigid.ext_min_deg = rigid.ext_max_deg = 0;
  rigid.ulnar_min_deg = rigid.ulnar_max_deg = 0;
  rigid.twist_max_deg = 0;
  job.arms[0].wrist = rigid;
  job.options.wrist_margin_deg = 0;
  const InterceptPlan refused = job.Run();
  EXPECT_FALSE(refused.ok());
  EXPECT_EQ(refused.failure, InterceptFailure::kGrip);
  EXPECT_GT(refused.wrist_excess_deg, 0);
}

TEST(InterceptJob, RejectsInvalidInput) {
  InterceptJob job;
  EXPECT_FALSE(job.Validate());
  EXPECT_EQ(job.Run().status, InterceptStatus::kInvalidInput);
  const TrajectoryFit fit =
      FlightThrough(Vec3(2.2, -0.2, 1.6), Vec3(0.35, -0.2, 1.35), 1.1);
  const std::vector<Primitive> none;
  EXPECT_FALSE(JobFor(&fit, &none).Validate());
}

}  // namespace
}  // namespace objik::ik
