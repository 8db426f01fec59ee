// QuatFromFrame (ik/src/quat_from_frame.h): the branch-free matrix →
// quaternion conversion agrees with glm::quat_cast in each of its four
// cases, sign included.
#include "quat_from_frame.h"

#include <gtest/gtest.h>

#include <cstring>
#include <glm/gtc/quaternion.hpp>
#include <random>

namespace objik::ik::internal {
namespace {

double MaxComponentDifference(const Quat& a, const Quat& b) {
  return std::max({std::abs(a.w - b.w), std::abs(a.x - b.x),
                   std::abs(a.y - b.y), std::abs(a.z - b.z)});
}

TEST(QuatFromFrame, AgreesWithGlmQuatCastOnRandomRotations) {
  std::mt19937 rng(5);
  std::normal_distribution<double> gauss(0, 1);
  int cases_seen[4] = {0, 0, 0, 0};
  for (int i = 0; i < 20000; ++i) {
    const Quat q =
        glm::normalize(Quat(gauss(rng), gauss(rng), gauss(rng), gauss(rng)));
    const glm::dmat3 m = glm::mat3_cast(q);
    const Quat expected = glm::quat_cast(m);
    EXPECT_LE(MaxComponentDifference(QuatFromFrame(m), expected), 1e-15);
    // which case (the largest component) this rotation exercised
    const double abs[4] = {std::abs(q.w), std::abs(q.x), std::abs(q.y),
                           std::abs(q.z)};
    ++cases_seen[std::max_element(abs, abs + 4) - abs];
  }
  for (int k = 0; k < 4; ++k) EXPECT_GT(cases_seen[k], 1000) << "case " << k;
}

TEST(QuatsFromFrames, EachEqualsQuatFromFrameBitForBit) {
  std::mt19937 rng(6);
  std::normal_distribution<double> gauss(0, 1);
  for (int i = 0; i < 5000; ++i) {
    const glm::dmat3 a = glm::mat3_cast(
        glm::normalize(Quat(gauss(rng), gauss(rng), gauss(rng), gauss(rng))));
    const glm::dmat3 b = glm::mat3_cast(
        glm::normalize(Quat(gauss(rng), gauss(rng), gauss(rng), gauss(rng))));
    Quat q_a, q_b;
    QuatsFromFrames(a, b, &q_a, &q_b);
    const Quat single_a = QuatFromFrame(a), single_b = QuatFromFrame(b);
    EXPECT_EQ(std::memcmp(&q_a, &single_a, sizeof q_a), 0);
    EXPECT_EQ(std::memcmp(&q_b, &single_b, sizeof q_b), 0);
  }
}

TEST(QuatFromFrame, HalfTurnsAboutEachAxis) {
  const Vec3 axes[] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  for (const Vec3& axis : axes) {
    const glm::dmat3 m = glm::mat3_cast(glm::angleAxis(M_PI, axis));
    const Quat q = QuatFromFrame(m);
    EXPECT_LE(MaxComponentDifference(q, glm::quat_cast(m)), 1e-15);
    EXPECT_NEAR(glm::length(Vec3(q.x, q.y, q.z) - axis), 0, 1e-15);
  }
}

}  // namespace
}  // namespace objik::ik::internal
