// Sphere crossing and closest approach against dense sampling.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "objik/ik/trajectory.h"

namespace objik::ik {
namespace {

// A straight line (no gravity) at unit speed along +x through y = offset.
BallisticPath Line(double offset) {
  BallisticPath path;
  path.p0_W = Vec3(-2, offset, 0);
  path.v0_W = Vec3(1, 0, 0);
  path.model.g_W = Vec3(0.0);
  return path;
}

TEST(CrossSphere, FindsTheChordOfAStraightLine) {
  const Sphere sphere{Vec3(0.0), 1.0};
  const SphereCrossing c = CrossSphere(Line(0.6), sphere, 0, 10);
  ASSERT_TRUE(c.enters);
  EXPECT_FALSE(c.starts_inside);
  EXPECT_NEAR(c.t_enter, 2 - 0.8, 1e-12);
  EXPECT_NEAR(c.t_exit, 2 + 0.8, 1e-12);
  EXPECT_NEAR(glm::length(c.p_enter_W), 1.0, 1e-12);
}

TEST(CrossSphere, MissesAndStartsInside) {
  const Sphere sphere{Vec3(0.0), 1.0};
  EXPECT_FALSE(CrossSphere(Line(1.001), sphere, 0, 10).enters);
  // the interval ends before the entry
  EXPECT_FALSE(CrossSphere(Line(0.6), sphere, 0, 1.1).enters);
  const SphereCrossing inside = CrossSphere(Line(0.0), sphere, 1.5, 10);
  EXPECT_TRUE(inside.starts_inside);
  EXPECT_EQ(inside.t_enter, 1.5);
  EXPECT_NEAR(inside.t_exit, 3.0, 1e-12);
  // still inside at the end of the interval
  EXPECT_EQ(CrossSphere(Line(0.0), sphere, 0, 2.5).t_exit, 2.5);
}

TEST(ClosestApproach, OfAStraightLineIsThePerpendicularFoot) {
  const ClosestApproach c = ClosestApproachTo(Line(0.3), Vec3(0.5, 0, 0), 0, 5);
  EXPECT_NEAR(c.t, 2.5, 1e-12);
  EXPECT_NEAR(c.distance, 0.3, 1e-12);
  // clamped to the interval
  EXPECT_NEAR(ClosestApproachTo(Line(0.3), Vec3(0.5, 0, 0), 0, 1).t, 1, 1e-12);
}

// Random throws (discrete model, gravity) against a 0.1 ms sampling.
TEST(CrossSphere, AgreesWithDenseSamplingOnRandomThrows) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  const Sphere sphere{Vec3(0, -0.2, 1.43), 0.67};
  int entered = 0;
  for (int k = 0; k < 200; ++k) {
    BallisticPath path;
    path.p0_W = Vec3(3.5 + 1.5 * u(rng), u(rng), 1.5 + 0.5 * u(rng));
    path.v0_W = Vec3(-4 + 2 * u(rng), 1.2 * u(rng), 3 + 2 * u(rng));
    const SphereCrossing c = CrossSphere(path, sphere, 0, 1.2);
    const ClosestApproach a = ClosestApproachTo(path, sphere.centre_W, 0, 1.2);
    double t_in = -1, t_out = -1, best = 1e9;
    for (double t = 0; t <= 1.2; t += 1e-4) {
      const double d = glm::length(path.PositionAt(t) - sphere.centre_W);
      best = std::min(best, d);
      if (d <= sphere.radius && t_in < 0) t_in = t;
      if (d > sphere.radius && t_in >= 0 && t_out < 0) t_out = t;
    }
    EXPECT_LE(a.distance, best + 1e-12);
    EXPECT_GT(a.distance, best - 1e-6);
    ASSERT_EQ(c.enters, t_in >= 0) << "throw " << k;
    if (!c.enters) continue;
    ++entered;
    EXPECT_NEAR(c.t_enter, t_in, 1.1e-4);
    if (t_out >= 0) {
      EXPECT_NEAR(c.t_exit, t_out, 1.1e-4);
    }
  }
  EXPECT_GT(entered, 20);
}

}  // namespace
}  // namespace objik::ik
