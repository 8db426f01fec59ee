// The catch grip's check against the arm (intercept_grip.cc): with the
// arm's hinges given, a grip counts only where the framework's solve has
// them take the hand; NarrowedHinges gives that check its margin.
#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>
#include <random>
#include <vector>

#include "intercept_internal.h"
#include "intercept_test_util.h"
#include "objik/ik/intercept.h"
#include "wrist_rig.h"

namespace objik::ik {
namespace {

using testing::Ball;
using testing::FlightThrough;
using testing::WristRig;

constexpr double kDeg = M_PI / 180;

// The right arm of the wrist rig as the interception sees it.
InterceptArm ArmOf(const WristRig& w, const ArmOutputRig* output) {
  InterceptArm a;
  a.arm = Arm::kRight;
  a.p_WS = w.rig.BonePosition(w.arm.upper_arm);
  a.rig = output->bones.rig;
  a.reach = {a.p_WS, a.rig.upper_len + a.rig.fore_len + a.rig.hand_len};
  a.p_W_palm = PalmPoint(*output, w.rig.BonePosition(w.arm.hand),
                         w.rig.BoneRotation(w.arm.hand));
  a.axes = CurrentBodyAxes(w.sk, w.rig);
  a.upper_len = a.rig.upper_len;
  a.hand_len = a.rig.hand_len;
  a.hand_thickness = a.rig.hand_thickness;
  a.output = output;
  a.R_W_parent = w.rig.BoneRotation(w.rig.Parent(w.arm.upper_arm));
  return a;
}

// A ball thrown at the arm from 2 m ahead, arriving after 1 s.
TrajectoryFit ThrowAt(const InterceptArm& a) {
  const Vec3 target =
      a.p_WS + 0.4 * a.axes.forward - 0.15 * a.axes.up + 0.05 * a.axes.right;
  return FlightThrough(target + 2.0 * a.axes.forward + 0.2 * a.axes.up, target,
                       1.0);
}

// How far the arm's hinges are from taking the plan's grip at the catch
// (the arm's output set to `hinges`).
double PlannedGripExcess(const InterceptJob& job, const InterceptPlan& plan,
                         const ArmOutputRig* hinges) {
  InterceptArm a = job.arms[plan.arm];
  a.output = hinges;
  const TrajectoryState s = job.fit->Predict(plan.schedule.t_catch);
  const GraspResult g =
      internal::CatchGraspJob(job, a, plan.primitive, plan.back_W,
                              plan.direction, plan.variant, s)
          .Run();
  EXPECT_EQ(g.status, IkStatus::kOk);
  return internal::HingeExcess(a, g);  // 180 when not reached
}

TEST(NarrowedHinges, NarrowsEachDescribedHingeToItsMiddleAtMost) {
  WristRig w;
  const ArmOutputRig out = BuildArmOutputRig(w.rig, w.sk, Arm::kRight);
  ASSERT_TRUE(out.wrist.ok);
  const ArmOutputRig narrowed = NarrowedHinges(out, 10);
  const WristHinges& a = out.wrist;
  const WristHinges& n = narrowed.wrist;
  EXPECT_NEAR(n.twist_lower_rad, a.twist_lower_rad + 10 * kDeg, 1e-12);
  EXPECT_NEAR(n.twist_upper_rad, a.twist_upper_rad - 10 * kDeg, 1e-12);
  EXPECT_NEAR(n.first_lower_rad, a.first_lower_rad + 10 * kDeg, 1e-12);
  EXPECT_NEAR(n.first_upper_rad, a.first_upper_rad - 10 * kDeg, 1e-12);
  EXPECT_NEAR(n.second_lower_rad, a.second_lower_rad + 10 * kDeg, 1e-12);
  EXPECT_NEAR(n.second_upper_rad, a.second_upper_rad - 10 * kDeg, 1e-12);
  // a margin wider than half the range locks the hinge at its middle
  const WristHinges& locked = NarrowedHinges(out, 1000).wrist;
  EXPECT_EQ(locked.second_lower_rad, locked.second_upper_rad);
  EXPECT_NEAR(locked.second_lower_rad,
              0.5 * (a.second_lower_rad + a.second_upper_rad), 1e-12);
  // what the character does not describe stays as it is
  EXPECT_EQ(narrowed.shoulder.ok, out.shoulder.ok);
  if (!out.shoulder.ok) {
    EXPECT_EQ(narrowed.shoulder.first_lower_rad, out.shoulder.first_lower_rad);
  }
}

TEST(InterceptJob, TakesOnlyAGripTheArmsHingesTake) {
  WristRig w;
  const ArmOutputRig out = BuildArmOutputRig(w.rig, w.sk, Arm::kRight);
  ASSERT_TRUE(out.wrist.ok);
  const std::vector<Primitive> ball = Ball();
  InterceptJob job;
  job.primitives = &ball;
  job.arms[0] = ArmOf(w, &out);
  job.arm_count = 1;
  job.t_now = 0.1;
  const TrajectoryFit fit = ThrowAt(job.arms[0]);
  ASSERT_TRUE(fit.ok());
  job.fit = &fit;
  // the hinges as they are: the chosen grip is one they take
  const InterceptPlan plan = job.Run();
  ASSERT_TRUE(plan.ok());
  EXPECT_EQ(PlannedGripExcess(job, plan, &out), 0);
  // hinges locked at their middles take none of the ball's grips
  const ArmOutputRig locked = NarrowedHinges(out, 1000);
  job.arms[0].output = &locked;
  const InterceptPlan refused = job.Run();
  EXPECT_FALSE(refused.ok());
  EXPECT_GT(refused.wrist_excess_deg, 0);
  // without the hinges the wrist range alone (here unlimited) decides
  job.arms[0].output = nullptr;
  EXPECT_TRUE(job.Run().ok());
}

TEST(InterceptJob, PlansTheAlternativeGripTheArmTakes) {
  WristRig w;
  const ArmOutputRig out = BuildArmOutputRig(w.rig, w.sk, Arm::kRight);
  ASSERT_TRUE(out.wrist.ok);
  InterceptJob job;
  job.arms[0] = ArmOf(w, &out);
  job.arm_count = 1;
  job.t_now = 0.1;
  const TrajectoryFit fit = ThrowAt(job.arms[0]);
  job.fit = &fit;
  // a bottle's body in random orientations: where the usual grip (variant
  // 0) is not taken but an alternative is, the plan names that one
  Primitive bottle;
  bottle.type = PrimitiveType::kCylinder;
  bottle.size = {0.035, 0.09, 0};
  std::vector<Primitive> primitives{bottle};
  job.primitives = &primitives;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  int alternatives = 0;
  for (int i = 0; i < 60; ++i) {
    primitives[0].R_OP = glm::angleAxis(
        3.0 * u(rng), glm::normalize(Vec3(u(rng), u(rng), u(rng))));
    const InterceptPlan plan = job.Run();
    if (!plan.ok()) continue;
    EXPECT_EQ(PlannedGripExcess(job, plan, &out), 0) << i;
    if (plan.variant > 0) ++alternatives;
  }
  EXPECT_GT(alternatives, 0);  // such orientations exist
}

}  // namespace
}  // namespace objik::ik
