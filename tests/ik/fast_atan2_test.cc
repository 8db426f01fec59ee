// FastAtan2 (ik/src/fast_atan2.h): accuracy against std::atan2 over every
// octant and the signed zeros, and the lanes of the pair version equal to
// the single version bit for bit.
#include "fast_atan2.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>

namespace objik::ik::internal {
namespace {

constexpr double kAtan2Tolerance = 2.3e-15;  // [rad], as documented

TEST(FastAtan2, MatchesStdAtan2InEveryOctant) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI);
  std::uniform_real_distribution<double> log_radius(-20, 20);
  double worst = 0;
  for (int i = 0; i < 200000; ++i) {
    const double a = angle(rng);
    const double r = std::exp(log_radius(rng));
    const double y = r * std::sin(a);
    const double x = r * std::cos(a);
    worst = std::max(worst, std::abs(FastAtan2(y, x) - std::atan2(y, x)));
  }
  EXPECT_LE(worst, kAtan2Tolerance);
}

TEST(FastAtan2, HandlesAxesAndSignedZerosAsStdAtan2) {
  const double values[] = {0.0, -0.0, 1.0, -1.0, 1e-300, -3.5, 4.9e-324};
  for (const double y : values) {
    for (const double x : values) {
      const double expected = std::atan2(y, x);
      const double got = FastAtan2(y, x);
      if (y == 0 && x == 0 && !std::signbit(x)) {
        EXPECT_EQ(got, 0) << y << ", " << x;
        continue;
      }
      EXPECT_NEAR(got, expected, kAtan2Tolerance) << y << ", " << x;
      EXPECT_EQ(std::signbit(got), std::signbit(expected)) << y << ", " << x;
    }
  }
}

TEST(FastAtan2, PairLanesEqualTheSingleResultBitForBit) {
  std::mt19937 rng(12);
  std::uniform_real_distribution<double> value(-3, 3);
  for (int i = 0; i < 10000; ++i) {
    const Double2 y = {value(rng), value(rng)};
    const Double2 x = {value(rng), i % 7 == 0 ? -0.0 : value(rng)};
    const Double2 pair = FastAtan2(y, x);
    for (int lane = 0; lane < 2; ++lane) {
      const double single = FastAtan2(y[lane], x[lane]);
      EXPECT_EQ(std::memcmp(&single, &pair[lane], sizeof single), 0)
          << y[lane] << ", " << x[lane];
    }
  }
}

constexpr double kRadToDeg = 180 / M_PI;

TEST(FastAtan2DegFromSquares, MatchesStdAtan2InEveryOctant) {
  std::mt19937 rng(14);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI);
  std::uniform_real_distribution<double> log_radius(-20, 20);
  double worst = 0;
  for (int i = 0; i < 50000; ++i) {
    Double4 y, x;
    for (int lane = 0; lane < 4; ++lane) {
      const double a = angle(rng), r = std::exp(log_radius(rng));
      y[lane] = r * std::sin(a);
      x[lane] = r * std::cos(a);
    }
    Double4 got;
    FastAtan2DegFromSquares(y * y, x * x, y, x, &got);
    for (int lane = 0; lane < 4; ++lane) {
      const double expected = kRadToDeg * std::atan2(y[lane], x[lane]);
      worst = std::max(worst, std::abs(got[lane] - expected));
    }
  }
  EXPECT_LE(worst, 3e-13);
}

TEST(FastAtan2DegFromSquares, TakesTheSignsFromYAndX) {
  const Double4 y = {0.0, -0.0, 1.0, -2.0};
  const Double4 x = {-0.0, -1.0, -0.0, 0.0};
  Double4 got;
  FastAtan2DegFromSquares(y * y, x * x, y, x, &got);
  for (int lane = 0; lane < 4; ++lane) {
    EXPECT_NEAR(got[lane], kRadToDeg * std::atan2(y[lane], x[lane]), 1e-13)
        << lane;
    EXPECT_EQ(std::signbit(got[lane]), std::signbit(y[lane])) << lane;
  }
}

TEST(FastAtan2DegFromSquares, TwoLanesEqualTheFourLaneVersion) {
  std::mt19937 rng(15);
  std::uniform_real_distribution<double> coordinate(-3, 3);
  for (int i = 0; i < 10000; ++i) {
    const Double2 y = {coordinate(rng), coordinate(rng)};
    const Double2 x = {coordinate(rng), coordinate(rng)};
    Double2 pair;
    FastAtan2DegFromSquares(y * y, x * x, y, x, &pair);
    const Double4 y4 = {y[0], y[1], 0, 0}, x4 = {x[0], x[1], 1, 1};
    Double4 four;
    FastAtan2DegFromSquares(y4 * y4, x4 * x4, y4, x4, &four);
    for (int lane = 0; lane < 2; ++lane) {
      EXPECT_EQ(std::memcmp(&pair[lane], &four[lane], sizeof(double)), 0)
          << y[lane] << ", " << x[lane];
    }
  }
}

TEST(BranchFreeClamp, ClampsAndSendsNanToTheLowerBound) {
  // (volatile: the compiler folds the intrinsics on a constant NaN
  // differently from what the instructions do)
  volatile double nan = std::nan("");
  volatile double below = -2.0, inside = 0.25, above = 3.0;
  EXPECT_EQ(BranchFreeClamp(below, -1.0, 1.0), -1.0);
  EXPECT_EQ(BranchFreeClamp(inside, -1.0, 1.0), 0.25);
  EXPECT_EQ(BranchFreeClamp(above, -1.0, 1.0), 1.0);
  EXPECT_EQ(BranchFreeClamp(nan, -1.0, 1.0), -1.0);
}

}  // namespace
}  // namespace objik::ik::internal
