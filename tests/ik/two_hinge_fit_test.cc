#include "objik/ik/two_hinge_fit.h"

#include <gtest/gtest.h>

#include <glm/gtc/quaternion.hpp>
#include <random>

#include "objik/ik/rotation.h"

namespace objik::ik {
namespace {

Quat Chain(const TwoHinges& h, double t0, double t1) {
  return glm::angleAxis(t0, h.axis[0]) * glm::angleAxis(t1, h.axis[1]);
}

Vec3 RandomAxis(std::mt19937* rng) {
  std::normal_distribution<double> n(0, 1);
  return glm::normalize(Vec3(n(*rng), n(*rng), n(*rng)));
}

Quat RandomRotation(std::mt19937* rng) {
  std::normal_distribution<double> n(0, 1);
  return glm::normalize(Quat(n(*rng), n(*rng), n(*rng), n(*rng)));
}

TwoHinges RandomChain(std::mt19937* rng) {
  std::uniform_real_distribution<double> lim(0.2, 2.5);
  TwoHinges h;
  for (int k = 0; k < 2; ++k) {
    h.axis[k] = RandomAxis(rng);
    h.lower[k] = -lim(*rng);
    h.upper[k] = lim(*rng);
  }
  return h;
}

TEST(FitTwoHinges, RecoversRotationsWithinTheLimitsExactly) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> unit(0, 1);
  for (int trial = 0; trial < 500; ++trial) {
    const TwoHinges h = RandomChain(&rng);
    const double t0 = h.lower[0] + unit(rng) * (h.upper[0] - h.lower[0]);
    const double t1 = h.lower[1] + unit(rng) * (h.upper[1] - h.lower[1]);
    const double near[2] = {0, 0};
    const TwoHingeAngles fit = FitTwoHinges(h, Chain(h, t0, t1), near);
    EXPECT_LT(fit.error_rad, 1e-9) << "trial " << trial;
    EXPECT_NEAR(
        RotationAngle(Chain(h, fit.angle[0], fit.angle[1]), Chain(h, t0, t1)),
        fit.error_rad, 1e-12);
  }
}

// Beyond the limits (and off the chain's two-dimensional set): within the
// limits, and no worse than the best of a fine grid polished nowhere.
TEST(FitTwoHinges, IsTheBestWithinTheLimitsForAnyRotation) {
  std::mt19937 rng(5);
  for (int trial = 0; trial < 200; ++trial) {
    const TwoHinges h = RandomChain(&rng);
    const Quat target = RandomRotation(&rng);
    const double near[2] = {0.1, -0.1};
    const TwoHingeAngles fit = FitTwoHinges(h, target, near);
    for (int k = 0; k < 2; ++k) {
      EXPECT_GE(fit.angle[k], h.lower[k]);
      EXPECT_LE(fit.angle[k], h.upper[k]);
    }
    double grid_best = M_PI;
    constexpr int kSteps = 120;
    for (int i = 0; i <= kSteps; ++i) {
      for (int j = 0; j <= kSteps; ++j) {
        const double t0 = h.lower[0] + (h.upper[0] - h.lower[0]) * i / kSteps;
        const double t1 = h.lower[1] + (h.upper[1] - h.lower[1]) * j / kSteps;
        grid_best =
            std::min(grid_best, RotationAngle(Chain(h, t0, t1), target));
      }
    }
    EXPECT_LE(fit.error_rad, grid_best + 1e-12) << "trial " << trial;
    // and a local optimum: no nearby angles within the limits do better
    for (const double d0 : {-1e-5, 0.0, 1e-5}) {
      for (const double d1 : {-1e-5, 0.0, 1e-5}) {
        const double t0 = std::clamp(fit.angle[0] + d0, h.lower[0], h.upper[0]);
        const double t1 = std::clamp(fit.angle[1] + d1, h.lower[1], h.upper[1]);
        EXPECT_GE(RotationAngle(Chain(h, t0, t1), target),
                  fit.error_rad - 1e-12);
      }
    }
  }
}

TEST(FitTwoHinges, UnlimitedHingesStayNearTheStartingAngles) {
  TwoHinges h;  // unlimited
  const double truth[2] = {0.4, -0.7};
  const double near[2] = {0.4 + 4 * M_PI, -0.7 - 2 * M_PI + 0.1};
  const TwoHingeAngles fit =
      FitTwoHinges(h, Chain(h, truth[0], truth[1]), near);
  EXPECT_LT(fit.error_rad, 1e-9);
  EXPECT_NEAR(fit.angle[0], truth[0] + 4 * M_PI, 1e-9);
  EXPECT_NEAR(fit.angle[1], truth[1] - 2 * M_PI, 1e-9);
}

}  // namespace
}  // namespace objik::ik
