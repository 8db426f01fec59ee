// Shared helpers of the five grasp primitives (grasp*.cc only).
#ifndef OBJIK_IK_SRC_GRASP_INTERNAL_H_
#define OBJIK_IK_SRC_GRASP_INTERNAL_H_

#include <cmath>
#include <glm/geometric.hpp>

#include "objik/ik/grasp.h"

namespace objik::ik::grasp_internal {

inline constexpr double kDegToRad = M_PI / 180.0;
inline constexpr double kTinyNorm = 1e-9;  // below: a direction is undefined
inline constexpr double kTieEps = 1e-12;   // |dot| below: a sign tie

// The primitive in the world, plus arm-dependent body directions.
struct GraspFrame {
  Vec3 p_WP{0.0};   // primitive origin
  Vec3 x{1, 0, 0};  // primitive axes, world
  Vec3 y{0, 1, 0};
  Vec3 z{0, 0, 1};
  Vec3 outward{1, 0, 0};  // from the body centre out through this shoulder
};

// Unit part of v orthogonal to unit n; zero when v is (nearly) along n.
inline Vec3 PerpUnit(const Vec3& v, const Vec3& n) {
  const Vec3 p = v - glm::dot(v, n) * n;
  const double len = glm::length(p);
  return len > kTinyNorm ? p / len : Vec3(0.0);
}

// First nonzero of PerpUnit(a, n), PerpUnit(b, n), PerpUnit(c, n).
inline Vec3 PerpUnit(const Vec3& a, const Vec3& b, const Vec3& c,
                     const Vec3& n) {
  Vec3 p = PerpUnit(a, n);
  if (glm::length(p) == 0) p = PerpUnit(b, n);
  if (glm::length(p) == 0) p = PerpUnit(c, n);
  return p;
}

// Unit v, or `fallback` when v is (nearly) zero.
inline Vec3 UnitOr(const Vec3& v, const Vec3& fallback) {
  const double len = glm::length(v);
  return len > kTinyNorm ? v / len : fallback;
}

// cos(a) u + sin(a) w: turns unit u toward unit w ⟂ u by `deg`.
inline Vec3 Turn(const Vec3& u, const Vec3& w, double deg) {
  return std::cos(deg * kDegToRad) * u + std::sin(deg * kDegToRad) * w;
}

// +1 / −1 by the sign of the first of (a, b, c) that is not a tie.
inline double SignOf(double a, double b, double c) {
  if (std::abs(a) > kTieEps) return a > 0 ? 1 : -1;
  if (std::abs(b) > kTieEps) return b > 0 ? 1 : -1;
  return c >= 0 ? 1 : -1;
}

// Back-of-hand axis from long and thumb axes (inverse of HandThumbAxis).
inline Vec3 BackFromLongThumb(Arm arm, const Vec3& hand_long,
                              const Vec3& thumb) {
  return arm == Arm::kLeft ? glm::cross(thumb, hand_long)
                           : glm::cross(hand_long, thumb);
}

// Long axis from thumb and back axes (inverse of HandThumbAxis).
inline Vec3 LongFromThumbBack(Arm arm, const Vec3& thumb, const Vec3& back) {
  return arm == Arm::kLeft ? glm::cross(back, thumb) : glm::cross(thumb, back);
}

// Sign making `v` point away from the body: forward first, then along the
// shoulder → contact direction `reach`, then outward.
inline double AwaySign(const Vec3& v, const GraspJob& job, const Vec3& reach,
                       const GraspFrame& frame) {
  return SignOf(glm::dot(v, job.axes.forward), glm::dot(v, reach),
                glm::dot(v, frame.outward));
}

// The primitives (grasp_round.cc, grasp_box.cc, grasp_thin.cc): fill
// pose, size, contact and the three hand axes of `out`.
void CylinderGrasp(const GraspJob& job, const GraspFrame& frame,
                   GraspResult* out);
void SphereGrasp(const GraspJob& job, const GraspFrame& frame,
                 GraspResult* out);
void BoxGrasp(const GraspJob& job, const GraspFrame& frame, GraspResult* out);
// True when the box fits one hand (shortest edge <= the hand span, SPEC §4).
bool BoxIsOneHand(const GraspJob& job);
void EdgeGrasp(const GraspJob& job, const GraspFrame& frame, GraspResult* out);
void ButtonGrasp(const GraspJob& job, const GraspFrame& frame,
                 GraspResult* out);

}  // namespace objik::ik::grasp_internal

#endif  // OBJIK_IK_SRC_GRASP_INTERNAL_H_
