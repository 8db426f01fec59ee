#include "objik/sim/hinge_fit.h"

#include <gtest/gtest.h>

#include <random>
#include <stdexcept>

namespace objik::sim {
namespace {

std::vector<Hinge> ThreeAxes() {
  return {{{1, 0, 0}, -3, 3}, {{0, 1, 0}, -1.5, 1.5}, {{0, 0, 1}, -3, 3}};
}

TEST(FitHinges, RecoversReachableRotationsOfThreeAxesExactly) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> angle(-1.4, 1.4);
  const std::vector<Hinge> hinges = ThreeAxes();
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<double> truth = {angle(rng), angle(rng), angle(rng)};
    ik::Quat target = HingeRotation(hinges, truth);
    HingeFitResult fit = FitHinges(hinges, target, {0, 0, 0});
    EXPECT_LT(fit.error_rad, 1e-9) << "trial " << trial;
    EXPECT_LT(RotationAngle(HingeRotation(hinges, fit.angles), target), 1e-9);
  }
}

// The humanoid's shoulder (flexion, abduction, rotation; limits of
// scenes/humanoid_body.xml): a rotation within the limits is taken exactly
// and within them from any start, also where a local fit from that start
// stops at a limit.
TEST(FitHinges, ThreeLimitedHingesAreTakenExactlyFromAnyStart) {
  constexpr double kDeg = M_PI / 180;
  const std::vector<Hinge> hinges = {{{0, -1, 0}, -60 * kDeg, 180 * kDeg},
                                     {{-1, 0, 0}, -30 * kDeg, 180 * kDeg},
                                     {{0, 0, 1}, -90 * kDeg, 90 * kDeg}};
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0, 1);
  auto draw = [&] {
    std::vector<double> a(3);
    for (int k = 0; k < 3; ++k) {
      a[k] = hinges[k].lower + u(rng) * (hinges[k].upper - hinges[k].lower);
    }
    return a;
  };
  int stuck = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const ik::Quat target = HingeRotation(hinges, draw());
    const std::vector<double> start = draw();
    const HingeFitResult fit = FitHinges(hinges, target, start);
    EXPECT_LT(fit.error_rad, 1e-9) << "trial " << trial;
    for (int k = 0; k < 3; ++k) {
      EXPECT_GE(fit.angles[k], hinges[k].lower - 1e-12);
      EXPECT_LE(fit.angles[k], hinges[k].upper + 1e-12);
    }
    stuck += RefineHinges(hinges, target, start).error_rad > 1e-6;
  }
  EXPECT_GT(stuck, 0);  // the local fit alone does stop at limits here
}

TEST(FitHinges, OfTwoExactSplitsKeepsTheOneNearTheStart) {
  const std::vector<Hinge> hinges = {
      {{1, 0, 0}, -3.1, 3.1}, {{0, 1, 0}, -3.1, 3.1}, {{0, 0, 1}, -3.1, 3.1}};
  const std::vector<double> a = {0.4, 0.5, 0.3};
  // the other split of the same rotation (x, y, z Euler angles)
  const std::vector<double> b = {a[0] - M_PI, M_PI - a[1], a[2] - M_PI};
  const ik::Quat target = HingeRotation(hinges, a);
  ASSERT_LT(RotationAngle(HingeRotation(hinges, b), target), 1e-12);
  for (const auto& start : {a, b}) {
    const HingeFitResult fit = FitHinges(hinges, target, start);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(fit.angles[k], start[k], 1e-9);
  }
}

TEST(FitHinges, SkewAxesAreRecoveredToo) {
  const std::vector<Hinge> hinges = {
      {glm::normalize(ik::Vec3(1, 0.3, 0)), -2, 2},
      {glm::normalize(ik::Vec3(0, 1, 0.5)), -2, 2},
      {glm::normalize(ik::Vec3(0.2, -0.4, 1)), -2, 2}};
  const std::vector<double> truth = {0.4, -0.9, 1.1};
  HingeFitResult fit = FitHinges(hinges, HingeRotation(hinges, truth), {});
  EXPECT_LT(fit.error_rad, 1e-9);
}

TEST(FitHinges, OneHingeTakesTheTwistAboutItsAxis) {
  const Hinge hinge{{0, 0, 1}, -3, 3};
  // a rotation with 0.7 rad about z and a 0.3 rad swing about x
  ik::Quat target = glm::angleAxis(0.7, ik::Vec3(0, 0, 1)) *
                    glm::angleAxis(0.3, ik::Vec3(1, 0, 0));
  HingeFitResult fit = FitHinges({hinge}, target, {0});
  ASSERT_EQ(fit.angles.size(), 1u);
  // the best fit: no nearby angle is closer to the target
  for (double delta : {-1e-4, 1e-4}) {
    double nearby =
        RotationAngle(HingeRotation({hinge}, {fit.angles[0] + delta}), target);
    EXPECT_GE(nearby, fit.error_rad);
  }
  EXPECT_NEAR(fit.error_rad, 0.3, 0.01);
}

TEST(FitHinges, ClampsToTheRange) {
  std::vector<Hinge> hinges = ThreeAxes();
  hinges[1].upper = 0.5;
  const std::vector<double> truth = {0.2, 1.2, -0.3};
  HingeFitResult fit = FitHinges(hinges, HingeRotation(hinges, truth), {});
  EXPECT_LE(fit.angles[1], 0.5 + 1e-12);
  EXPECT_GT(fit.error_rad, 0.1);
}

TEST(FitHinges, RefusesMoreThanThreeHinges) {
  std::vector<Hinge> hinges = ThreeAxes();
  hinges.push_back(hinges[0]);
  EXPECT_THROW(FitHinges(hinges, ik::Quat(1, 0, 0, 0), {}),
               std::invalid_argument);
}

TEST(FitHinges, NoHingesReportsTheWholeRotationAsError) {
  HingeFitResult fit =
      FitHinges({}, glm::angleAxis(0.5, ik::Vec3(0, 1, 0)), {});
  EXPECT_NEAR(fit.error_rad, 0.5, 1e-12);
}

// Two hinges (closed form) against the iterative fit from the start and from
// zero, on random rotations inside and beyond the limits.
TEST(FitHinges, TwoHingesAreNoWorseThanTheIterativeFit) {
  std::mt19937 rng(11);
  std::normal_distribution<double> n(0, 1);
  std::uniform_real_distribution<double> lim(0.3, 2.0);
  int exact = 0;
  for (int trial = 0; trial < 300; ++trial) {
    std::vector<Hinge> hinges(2);
    for (Hinge& h : hinges) {
      h.axis = glm::normalize(ik::Vec3(n(rng), n(rng), n(rng)));
      h.lower = -lim(rng);
      h.upper = lim(rng);
    }
    // even trials: reachable within the limits; odd: any rotation
    const ik::Quat target =
        trial % 2 == 0
            ? HingeRotation(hinges, {0.9 * hinges[0].lower * n(rng) / 3,
                                     0.9 * hinges[1].upper * n(rng) / 3})
            : glm::normalize(ik::Quat(n(rng), n(rng), n(rng), n(rng)));
    const std::vector<double> start = {0.2, -0.1};
    const HingeFitResult fit = FitHinges(hinges, target, start);
    const HingeFitResult warm = RefineHinges(hinges, target, start);
    const HingeFitResult zero = RefineHinges(hinges, target, {0, 0});
    EXPECT_LE(fit.error_rad, std::min(warm.error_rad, zero.error_rad) + 1e-9)
        << "trial " << trial;
    // where the iterative fit reaches the same optimum, the same angles
    if (std::abs(fit.error_rad - warm.error_rad) < 1e-12 &&
        fit.error_rad < 1e-9) {
      ++exact;
      EXPECT_NEAR(fit.angles[0], warm.angles[0], 1e-9);
      EXPECT_NEAR(fit.angles[1], warm.angles[1], 1e-9);
    }
  }
  EXPECT_GT(exact, 50);
}

}  // namespace
}  // namespace objik::sim
