#include "objik/ik/rotation.h"

#include <cmath>

namespace objik::ik {

Vec3 RotationVector(Quat q) {
  if (q.w < 0) q = -q;
  const Vec3 v(q.x, q.y, q.z);
  const double s = glm::length(v);
  if (s < 1e-15) return 2.0 * v;  // small angle: sin(θ/2) ≈ θ/2
  return v * (2.0 * std::atan2(s, q.w) / s);
}

double RotationAngle(const Quat& a, const Quat& b) {
  return glm::length(RotationVector(glm::conjugate(a) * b));
}

}  // namespace objik::ik
