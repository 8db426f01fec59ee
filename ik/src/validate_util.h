// Input checks shared by the jobs' Validate() (internal).
#ifndef OBJIK_IK_SRC_VALIDATE_UTIL_H_
#define OBJIK_IK_SRC_VALIDATE_UTIL_H_

#include <cmath>

#include "objik/ik/types.h"

namespace objik::ik::internal {

// |v| = 1 (and q) within this, for Validate().
inline constexpr double kUnitTolerance = 1e-6;

// Every component finite.
inline bool IsFinite(const Vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

// Finite and of unit length within kUnitTolerance.
inline bool IsUnit(const Vec3& v) {
  return IsFinite(v) && std::abs(glm::length(v) - 1) < kUnitTolerance;
}

// A finite unit quaternion within kUnitTolerance.
inline bool IsUnit(const Quat& q) {
  return std::isfinite(q.w) && std::isfinite(q.x) && std::isfinite(q.y) &&
         std::isfinite(q.z) && std::abs(glm::length(q) - 1) < kUnitTolerance;
}

}  // namespace objik::ik::internal

#endif  // OBJIK_IK_SRC_VALIDATE_UTIL_H_
