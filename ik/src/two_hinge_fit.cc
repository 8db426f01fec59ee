#include "objik/ik/two_hinge_fit.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>

#include "objik/ik/rotation.h"

namespace objik::ik {
namespace {

// Errors this close [rad] count as equally good (ties go to `near`); the
// error, not the quaternion dot, is compared (1 - dot ~ error² / 8 cannot
// tell errors below ~1e-7 rad apart).
constexpr double kTie = 1e-13;
// Singular values whose squares differ by less than this count as equal:
// the optimum is then not unique and ties are looked for.
constexpr double kDistinct = 1e-9;

// The 2×2 form K with q(θ0, θ1) · target = (c0, s0) K (c1, s1)ᵀ.
Eigen::Matrix2d Form(const TwoHinges& h, const Quat& target) {
  const Vec3& a = h.axis[0];
  const Vec3& b = h.axis[1];
  const Vec3 v(target.x, target.y, target.z);
  Eigen::Matrix2d K;
  K << target.w, glm::dot(b, v), glm::dot(a, v),
      -glm::dot(a, b) * target.w + glm::dot(glm::cross(a, b), v);
  return K;
}

Eigen::Vector2d Half(double angle) {
  return {std::cos(0.5 * angle), std::sin(0.5 * angle)};
}

// The angle ≡ `angle` (mod 2π) within [lower, upper] nearest `near`;
// false when there is none.
bool Representative(double angle, double lower, double upper, double near,
                    double* out) {
  const double aim = std::clamp(near, lower, upper);
  const double x = angle + 2 * M_PI * std::round((aim - angle) / (2 * M_PI));
  for (const double y : {x, x - 2 * M_PI, x + 2 * M_PI}) {
    if (y >= lower && y <= upper) {
      *out = y;
      return true;
    }
  }
  return false;
}

// The angle within [lower, upper] maximizing |w · (c, s)|: the peak
// 2 atan2(w1, w0) (mod 2π) if the limits hold one, else the nearer limit.
double BestAngle(const Eigen::Vector2d& w, double lower, double upper,
                 double near) {
  double angle;
  if (Representative(2 * std::atan2(w[1], w[0]), lower, upper, near, &angle)) {
    return angle;
  }
  return std::abs(w.dot(Half(lower))) >= std::abs(w.dot(Half(upper))) ? lower
                                                                      : upper;
}

struct Best {
  double angle[2] = {0, 0};
  double error_rad = 4 * M_PI;  // geodesic, smaller is closer
  double distance = 0;          // from `near`
};

void Consider(const TwoHinges& h, const Quat& target, double t0, double t1,
              const double near[2], Best* best) {
  const double error = RotationAngle(
      glm::angleAxis(t0, h.axis[0]) * glm::angleAxis(t1, h.axis[1]), target);
  const double distance = std::abs(t0 - near[0]) + std::abs(t1 - near[1]);
  if (error < best->error_rad - kTie ||
      (error < best->error_rad + kTie && distance < best->distance)) {
    best->angle[0] = t0;
    best->angle[1] = t1;
    best->error_rad = error;
    best->distance = distance;
  }
}

}  // namespace

TwoHingeAngles FitTwoHinges(const TwoHinges& h, const Quat& target,
                            const double near[2]) {
  const Eigen::Matrix2d K = Form(h, target);
  Best best;
  // the unconstrained optimum: K's top singular pair (v: the top
  // eigenvector of KᵀK, in closed form; u = K v)
  const Eigen::Matrix2d KtK = K.transpose() * K;
  const double half_diff = 0.5 * (KtK(0, 0) - KtK(1, 1));
  const double gap = 2 * std::hypot(half_diff, KtK(0, 1));  // σ1² - σ2²
  const double beta = 0.5 * std::atan2(KtK(0, 1), half_diff);
  const Eigen::Vector2d u = K * Eigen::Vector2d(std::cos(beta), std::sin(beta));
  double t0, t1;
  if (Representative(2 * std::atan2(u[1], u[0]), h.lower[0], h.upper[0],
                     near[0], &t0) &&
      Representative(2 * beta, h.lower[1], h.upper[1], near[1], &t1)) {
    Consider(h, target, t0, t1, near, &best);
    // within the limits and the only optimum (up to whole turns)
    if (gap > kDistinct) return {{t0, t1}, best.error_rad};
  }
  // else on an edge of the limits (no other interior maximum), the other
  // angle at its best; and from `near` (ties, e.g. equal singular values)
  for (int k = 0; k < 2; ++k) {
    const bool bounded = h.upper[k] - h.lower[k] < 2 * M_PI;
    const double fixed[3] = {h.lower[k], h.upper[k],
                             std::clamp(near[k], h.lower[k], h.upper[k])};
    for (int i = bounded ? 0 : 2; i < 3; ++i) {
      const Eigen::Vector2d w =
          k == 0 ? Eigen::Vector2d(K.transpose() * Half(fixed[i]))
                 : Eigen::Vector2d(K * Half(fixed[i]));
      const int o = 1 - k;
      const double other = BestAngle(w, h.lower[o], h.upper[o], near[o]);
      if (k == 0) {
        Consider(h, target, fixed[i], other, near, &best);
      } else {
        Consider(h, target, other, fixed[i], near, &best);
      }
    }
  }
  return {{best.angle[0], best.angle[1]}, best.error_rad};
}

}  // namespace objik::ik
