// Sphere crossing and closest approach of a ballistic path (issue 6 §3-4).
//
// Relative to a point c, the path is q(τ) = a + b τ + k τ² with a = p0 − c,
// b = v0 + ½ g dt, k = ½ g, so its squared distance d²(τ) is a quartic whose
// derivative is the cubic 2 q·q' = 0. The real roots of that cubic split the
// interval into pieces on which d² is monotone: the minimum is at a piece
// end, and each sign change of d² − r² is found by bisection on its piece.
#include <algorithm>
#include <cmath>

#include "trajectory_internal.h"

namespace objik::ik {
namespace {

// Bisection steps on a monotone piece (2^-80 of the piece: far below 1e-12 s).
constexpr int kBisections = 80;

// The path relative to a point, as a polynomial in τ = t − t0.
struct RelativePath {
  double t0;
  Vec3 a, b, k;
  Vec3 At(double t) const {
    const double tau = t - t0;
    return a + tau * (b + tau * k);
  }
  double DistSq(double t) const {
    const Vec3 q = At(t);
    return glm::dot(q, q);
  }
};

RelativePath Relative(const BallisticPath& path, const Vec3& p_W) {
  const BallisticModel& m = path.model;
  return {path.t0, path.p0_W - p_W, path.v0_W + 0.5 * m.dt * m.g_W,
          0.5 * m.g_W};
}

// Piece ends: t_begin, the stationary points of d² inside, t_end (sorted).
int PieceEnds(const RelativePath& r, double t_begin, double t_end,
              double ends[5]) {
  // d/dτ |a + bτ + kτ²|² / 2 = (a + bτ + kτ²)·(b + 2kτ)
  const double c3 = 2.0 * glm::dot(r.k, r.k);
  const double c2 = 3.0 * glm::dot(r.b, r.k);
  const double c1 = glm::dot(r.b, r.b) + 2.0 * glm::dot(r.a, r.k);
  const double c0 = glm::dot(r.a, r.b);
  double roots[3];
  const int n = internal::RealCubicRoots(c3, c2, c1, c0, roots);
  int count = 0;
  ends[count++] = t_begin;
  for (int i = 0; i < n; ++i) {
    const double t = r.t0 + roots[i];
    if (t > t_begin && t < t_end) ends[count++] = t;
  }
  ends[count++] = t_end;
  std::sort(ends, ends + count);
  return count;
}

// On a monotone piece [lo, hi] where inside(lo) != inside(hi), the first
// time whose "inside" status equals inside(hi).
double Bisect(const RelativePath& r, double r_sq, double lo, double hi) {
  const bool hi_inside = r.DistSq(hi) <= r_sq;
  for (int i = 0; i < kBisections && hi - lo > 0; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (mid <= lo || mid >= hi) break;
    if ((r.DistSq(mid) <= r_sq) == hi_inside) {
      hi = mid;
    } else {
      lo = mid;
    }
  }
  return hi;
}

}  // namespace

SphereCrossing CrossSphere(const BallisticPath& path, const Sphere& sphere,
                           double t_begin, double t_end) {
  SphereCrossing out;
  const RelativePath r = Relative(path, sphere.centre_W);
  const double r_sq = sphere.radius * sphere.radius;
  double ends[5];
  const int n = PieceEnds(r, t_begin, std::max(t_begin, t_end), ends);
  // entry: inside at the start, or the first outside-to-inside piece
  int piece = 0;
  if (r.DistSq(ends[0]) <= r_sq) {
    out.enters = out.starts_inside = true;
    out.t_enter = ends[0];
  }
  for (; !out.enters && piece + 1 < n; ++piece) {
    if (r.DistSq(ends[piece + 1]) <= r_sq) {
      out.enters = true;
      out.t_enter = Bisect(r, r_sq, ends[piece], ends[piece + 1]);
    }
  }
  if (!out.enters) return out;
  if (piece > 0) --piece;  // the loop stepped past the entry piece
  out.p_enter_W = path.PositionAt(out.t_enter);
  // exit: the first inside-to-outside piece from the entry on
  out.t_exit = ends[n - 1];
  double lo = out.t_enter;
  for (; piece + 1 < n; ++piece) {
    const double hi = ends[piece + 1];
    if (hi <= lo) continue;
    if (r.DistSq(hi) > r_sq) {
      out.t_exit = Bisect(r, r_sq, lo, hi);
      break;
    }
    lo = hi;
  }
  return out;
}

ClosestApproach ClosestApproachTo(const BallisticPath& path, const Vec3& p_W,
                                  double t_begin, double t_end) {
  const RelativePath r = Relative(path, p_W);
  double ends[5];
  const int n = PieceEnds(r, t_begin, std::max(t_begin, t_end), ends);
  ClosestApproach best;
  double best_sq = -1;
  for (int i = 0; i < n; ++i) {
    const double d_sq = r.DistSq(ends[i]);
    if (best_sq < 0 || d_sq < best_sq) {
      best_sq = d_sq;
      best.t = ends[i];
    }
  }
  best.p_W = path.PositionAt(best.t);
  best.distance = std::sqrt(best_sq);
  return best;
}

namespace internal {
namespace {

// Two Newton steps on the cubic (roots from the closed form lose digits).
double Polish(double c3, double c2, double c1, double c0, double x) {
  for (int i = 0; i < 2; ++i) {
    const double f = ((c3 * x + c2) * x + c1) * x + c0;
    const double df = (3.0 * c3 * x + 2.0 * c2) * x + c1;
    if (df == 0) break;
    x -= f / df;
  }
  return x;
}

int QuadraticRoots(double c2, double c1, double c0, double roots[3]) {
  if (c2 == 0) {
    if (c1 == 0) return 0;
    roots[0] = -c0 / c1;
    return 1;
  }
  const double disc = c1 * c1 - 4.0 * c2 * c0;
  if (disc < 0) return 0;
  // the stable form: q = −½ (c1 + sign(c1) √disc)
  const double q = -0.5 * (c1 + std::copysign(std::sqrt(disc), c1));
  roots[0] = q / c2;
  roots[1] = q != 0 ? c0 / q : roots[0];
  return 2;
}

}  // namespace

int RealCubicRoots(double c3, double c2, double c1, double c0,
                   double roots[3]) {
  const double scale = std::max({std::abs(c2), std::abs(c1), std::abs(c0)});
  if (std::abs(c3) <= 1e-14 * scale || c3 == 0) {
    return QuadraticRoots(c2, c1, c0, roots);
  }
  // depressed cubic y³ + p y + q = 0 with x = y − b/3
  const double b = c2 / c3, c = c1 / c3, d = c0 / c3;
  const double p = c - b * b / 3.0;
  const double q = 2.0 * b * b * b / 27.0 - b * c / 3.0 + d;
  const double disc = 0.25 * q * q + p * p * p / 27.0;
  int n = 0;
  if (disc > 0) {
    const double s = std::sqrt(disc);
    roots[n++] = std::cbrt(-0.5 * q + s) + std::cbrt(-0.5 * q - s) - b / 3.0;
  } else if (p == 0) {
    roots[n++] = -b / 3.0;
  } else {
    // three real roots (trigonometric form)
    const double m = 2.0 * std::sqrt(-p / 3.0);
    const double arg = std::clamp(3.0 * q / (p * m), -1.0, 1.0);
    const double phi = std::acos(arg) / 3.0;
    for (int k = 0; k < 3; ++k) {
      roots[n++] = m * std::cos(phi - 2.0 * M_PI * k / 3.0) - b / 3.0;
    }
  }
  for (int i = 0; i < n; ++i) roots[i] = Polish(c3, c2, c1, c0, roots[i]);
  return n;
}

}  // namespace internal
}  // namespace objik::ik
