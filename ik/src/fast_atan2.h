// atan2 without libm's cost, for the arm IK's inner loop (internal).
#ifndef OBJIK_IK_SRC_FAST_ATAN2_H_
#define OBJIK_IK_SRC_FAST_ATAN2_H_

#include <algorithm>
#include <cmath>

namespace objik::ik::internal {

// atan2(y, x) [rad], within 2e-15 rad of std::atan2 (a degree-35 odd
// minimax-like polynomial — Chebyshev fit of atan(√s)/√s on s ∈ [0, 1] —
// after reduction to the first octant), about 4x cheaper. atan2(0, 0) = 0.
inline double FastAtan2(double y, double x) {
  const double ax = std::abs(x);
  const double ay = std::abs(y);
  const double big = std::max(ax, ay);
  if (!(big > 0)) return 0;
  const double r = std::min(ax, ay) / big;  // tan of the octant angle
  const double s = r * r;
  const double s2 = s * s;
  const double s9 = s2 * s2 * s2 * s2 * s;
  // two halves of the polynomial in s, evaluated side by side
  const double low =
      0.9999999999999974 +
      s * (-0.33333333333230764 +
           s * (0.19999999990831438 +
                s * (-0.14285713932904778 +
                     s * (0.11111103503391935 +
                          s * (-0.09090804770439528 +
                               s * (0.07691330149889382 +
                                    s * (-0.06660109624890538 +
                                         s * 0.058498237788686916)))))));
  const double high =
      -0.05140850062161917 +
      s * (0.04406526774982922 +
           s * (-0.0353632448008284 +
                s * (0.025190312912066776 +
                     s * (-0.014997736612955729 +
                          s * (0.00698494811852773 +
                               s * (-0.0023443539937337238 +
                                    s * (0.0004986127217610676 +
                                         s * -5.009969075520833e-05)))))));
  double a = r * (low + s9 * high);
  if (ay > ax) a = M_PI_2 - a;
  if (x < 0) a = M_PI - a;
  return std::signbit(y) ? -a : a;
}

}  // namespace objik::ik::internal

#endif  // OBJIK_IK_SRC_FAST_ATAN2_H_
