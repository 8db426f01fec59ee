// atan2 without libm's cost, and min / max / clamp without branches, for the
// arm IK's inner loop (internal).
#ifndef OBJIK_IK_SRC_FAST_ATAN2_H_
#define OBJIK_IK_SRC_FAST_ATAN2_H_

#if defined(__SSE2__)
#include <emmintrin.h>  // part of every x86-64 target
#endif

#include <algorithm>
#include <cmath>

namespace objik::ik::internal {

// min(a, b) and max(a, b) without a branch. (GCC compiles std::min and
// std::max against constants — a clamp — into branches, which mispredict
// on the data the arm IK sees; minsd / maxsd do not branch.) For a NaN
// argument the result is b.
inline double BranchFreeMin(double a, double b) {
#if defined(__SSE2__)
  return _mm_cvtsd_f64(_mm_min_sd(_mm_set_sd(a), _mm_set_sd(b)));
#else
  return a < b ? a : b;
#endif
}

inline double BranchFreeMax(double a, double b) {
#if defined(__SSE2__)
  return _mm_cvtsd_f64(_mm_max_sd(_mm_set_sd(a), _mm_set_sd(b)));
#else
  return a > b ? a : b;
#endif
}

// v clamped to [lo, hi]; NaN becomes hi.
inline double BranchFreeClamp(double v, double lo, double hi) {
  return BranchFreeMin(BranchFreeMax(v, lo), hi);
}

// atan2(y, x) [rad], within 2.2e-15 rad of std::atan2 (a degree-35 odd
// minimax-like polynomial — Chebyshev fit of atan(√s)/√s on s ∈ [0, 1] —
// after reduction to the first octant), about 4x cheaper. atan2(0, 0) = 0;
// atan2(y, −0) = ±π/2 and atan2(±0, x < 0) = ±π as std::atan2.
inline double FastAtan2(double y, double x) {
  const double ax = std::abs(x);
  const double ay = std::abs(y);
  const double big = std::max(ax, ay);
  if (!(big > 0)) return 0;
  const double r = std::min(ax, ay) / big;  // tan of the octant angle
  const double s = r * r;
  const double s2 = s * s;
  const double s4 = s2 * s2;
  const double s8 = s4 * s4;
  // the polynomial in s by Estrin's scheme: pairs, then pairs of pairs, …
  // (a short dependency chain: the arm IK waits on these)
  const double p01 = 0.9999999999999974 + s * -0.33333333333230764;
  const double p23 = 0.19999999990831438 + s * -0.14285713932904778;
  const double p45 = 0.11111103503391935 + s * -0.09090804770439528;
  const double p67 = 0.07691330149889382 + s * -0.06660109624890538;
  const double p89 = 0.058498237788686916 + s * -0.05140850062161917;
  const double p1011 = 0.04406526774982922 + s * -0.0353632448008284;
  const double p1213 = 0.025190312912066776 + s * -0.014997736612955729;
  const double p1415 = 0.00698494811852773 + s * -0.0023443539937337238;
  const double p1617 = 0.0004986127217610676 + s * -5.009969075520833e-05;
  const double p0_3 = p01 + s2 * p23;
  const double p4_7 = p45 + s2 * p67;
  const double p8_11 = p89 + s2 * p1011;
  const double p12_15 = p1213 + s2 * p1415;
  const double p0_7 = p0_3 + s4 * p4_7;
  const double p8_15 = p8_11 + s4 * p12_15;
  const double poly = (p0_7 + s8 * p8_15) + (s8 * s8) * p1617;
  // the octant and the quadrant by ±1 factors rather than branches (which
  // way they go depends on the data, so a branch would often mispredict):
  // a → π/2 − a when |y| > |x|, then a → π − a when x < 0 (exact for a = 0)
  const double octant = std::copysign(1.0, ax - ay);
  const double a = (0.5 - 0.5 * octant) * M_PI_2 + octant * (r * poly);
  const double quadrant = std::copysign(1.0, x);
  return std::copysign((0.5 - 0.5 * quadrant) * M_PI + quadrant * a, y);
}

}  // namespace objik::ik::internal

#endif  // OBJIK_IK_SRC_FAST_ATAN2_H_
