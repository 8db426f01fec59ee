#include "objik/ik/rotation.h"

#include <gtest/gtest.h>

namespace objik::ik {
namespace {

TEST(RotationVector, IsAxisTimesAngle) {
  const Vec3 axis = glm::normalize(Vec3(1, -2, 0.5));
  const Vec3 v = RotationVector(glm::angleAxis(1.2, axis));
  EXPECT_NEAR(glm::length(v), 1.2, 1e-12);
  EXPECT_NEAR(glm::dot(glm::normalize(v), axis), 1.0, 1e-12);
}

TEST(RotationVector, TakesTheShortWayForTheNegatedQuaternion) {
  const Quat q = glm::angleAxis(0.4, Vec3(0, 0, 1));
  const Vec3 v = RotationVector(-q);
  EXPECT_NEAR(v.z, 0.4, 1e-12);
}

TEST(RotationAngle, IsZeroForEqualAndPiForOpposite) {
  const Quat a = glm::angleAxis(0.3, Vec3(1, 0, 0));
  EXPECT_NEAR(RotationAngle(a, a), 0.0, 1e-12);
  EXPECT_NEAR(RotationAngle(a, a * glm::angleAxis(M_PI, Vec3(0, 1, 0))), M_PI,
              1e-9);
}

}  // namespace
}  // namespace objik::ik
