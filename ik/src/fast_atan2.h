// atan2 without libm's cost — one at a time or two at once in the lanes of
// a vector register — and min / max / clamp without branches, for the arm
// IK's inner loop (internal).
#ifndef OBJIK_IK_SRC_FAST_ATAN2_H_
#define OBJIK_IK_SRC_FAST_ATAN2_H_

#if defined(__SSE2__)
#include <emmintrin.h>  // part of every x86-64 target
#endif

#include <algorithm>
#include <cmath>

#include "lanes.h"

namespace objik::ik::internal {

// min(a, b) and max(a, b) without a branch. (GCC compiles std::min and
// std::max against constants — a clamp — into branches, which mispredict
// on the data the arm IK sees; minsd / maxsd do not branch. The operands
// are broadcast rather than zero-extended: GCC's zero-extending vmovq has
// a register form that Debian's valgrind 3.19 cannot decode.) For a NaN
// argument the result is b.
inline double BranchFreeMin(double a, double b) {
#if defined(__SSE2__)
  return _mm_cvtsd_f64(_mm_min_sd(_mm_set1_pd(a), _mm_set1_pd(b)));
#else
  return a < b ? a : b;
#endif
}

inline double BranchFreeMax(double a, double b) {
#if defined(__SSE2__)
  return _mm_cvtsd_f64(_mm_max_sd(_mm_set1_pd(a), _mm_set1_pd(b)));
#else
  return a > b ? a : b;
#endif
}

// v clamped to [lo, hi]; NaN becomes lo.
inline double BranchFreeClamp(double v, double lo, double hi) {
  return BranchFreeMin(BranchFreeMax(v, lo), hi);
}

namespace fast_atan2_detail {

constexpr double kTiny = 4.9406564584124654e-324;  // denorm_min

// atan(r) / r as a polynomial in s = r², r ∈ [0, 1]: degree 17 in s (a
// degree-35 odd polynomial in r, Chebyshev fit of atan(√s)/√s on [0, 1]),
// by Estrin's scheme: pairs, then pairs of pairs, … (a short dependency
// chain: the arm IK waits on these).
template <typename T>
__attribute__((always_inline)) inline void AtanOverR(const T& s, T* poly) {
  const T s2 = s * s;
  const T s4 = s2 * s2;
  const T s8 = s4 * s4;
  const T p01 = 0.9999999999999974 + s * -0.33333333333230764;
  const T p23 = 0.19999999990831438 + s * -0.14285713932904778;
  const T p45 = 0.11111103503391935 + s * -0.09090804770439528;
  const T p67 = 0.07691330149889382 + s * -0.06660109624890538;
  const T p89 = 0.058498237788686916 + s * -0.05140850062161917;
  const T p1011 = 0.04406526774982922 + s * -0.0353632448008284;
  const T p1213 = 0.025190312912066776 + s * -0.014997736612955729;
  const T p1415 = 0.00698494811852773 + s * -0.0023443539937337238;
  const T p1617 = 0.0004986127217610676 + s * -5.009969075520833e-05;
  const T p0_3 = p01 + s2 * p23;
  const T p4_7 = p45 + s2 * p67;
  const T p8_11 = p89 + s2 * p1011;
  const T p12_15 = p1213 + s2 * p1415;
  const T p0_7 = p0_3 + s4 * p4_7;
  const T p8_15 = p8_11 + s4 * p12_15;
  *poly = (p0_7 + s8 * p8_15) + (s8 * s8) * p1617;
}

// atan2 from the first-octant angle atan(r) = r_poly, in units of
// 1 / `scale` rad (1: radians): the octant and the quadrant by ±1 factors
// rather than branches (which way they go depends on the data, so a branch
// would often mispredict): a → π/2 − a when `octant` (|x| − |y|, or its
// squares) is negative, then a → π − a when x has its sign bit set (exact
// for a = 0); the sign of y last.
template <typename T>
__attribute__((always_inline)) inline void FinishAtan2(const T& r_poly,
                                                       const T& octant_sign,
                                                       const T& x, const T& y,
                                                       double scale, T* angle) {
  const T one = T{} + 1.0;
  T octant, quadrant;
  CopySignOf(one, octant_sign, &octant);
  const T a = (0.5 - 0.5 * octant) * (M_PI_2 * scale) + octant * r_poly;
  CopySignOf(one, x, &quadrant);
  CopySignOf((0.5 - 0.5 * quadrant) * (M_PI * scale) + quadrant * a, y, angle);
}

// atan2 lane-wise after reduction to the first octant. The same operations
// in the same order for double and Double2, so a lane equals the
// single result bit for bit.
template <typename T>
__attribute__((always_inline)) inline void FastAtan2Core(const T& y, const T& x,
                                                         T* angle) {
  T ax, ay, big, small;
  AbsOf(x, &ax);
  AbsOf(y, &ay);
  // tan of the octant angle; both zero gives 0 / denorm_min = 0
  MaxOf(ax, ay, &big);
  MaxOf(big, T{} + kTiny, &big);
  MinOf(ax, ay, &small);
  const T r = small / big;
  T poly;
  AtanOverR(r * r, &poly);
  FinishAtan2(r * poly, ax - ay, x, y, 1.0, angle);
}

// The same from the squares y², x² (and the signs of y and x), in units of
// 1 / `scale` rad: the tangent r = √(min / max of the squares) is needed
// only for the last product, so its square root (and the scaling) runs
// beside the polynomial rather than before it (a caller that has x² + y²
// for an x = |(x, y)| saves that square root too).
template <typename T>
__attribute__((always_inline)) inline void FastAtan2SquaresCore(
    const T& y2, const T& x2, const T& y, const T& x, double scale, T* angle) {
  T big, small;
  MaxOf(x2, y2, &big);
  MaxOf(big, T{} + kTiny, &big);
  MinOf(x2, y2, &small);
  const T s = small / big;
  T r, poly;
  SqrtOf(s, &r);
  AtanOverR(s, &poly);
  FinishAtan2((r * scale) * poly, x2 - y2, x, y, scale, angle);
}

}  // namespace fast_atan2_detail

// atan2(y, x) [rad], within 2.3e-15 rad of std::atan2, about 4x cheaper.
// Signed zeros as std::atan2: atan2(±0, +0) = ±0, atan2(±0, −0) = ±π.
inline double FastAtan2(double y, double x) {
  double angle;
  fast_atan2_detail::FastAtan2Core(y, x, &angle);
  return angle;
}

// FastAtan2 of two pairs at once, lane by lane: {atan2(y[0], x[0]),
// atan2(y[1], x[1])}, each equal to FastAtan2 of its lane.
inline Double2 FastAtan2(Double2 y, Double2 x) {
  Double2 angle;
  fast_atan2_detail::FastAtan2Core(y, x, &angle);
  return angle;
}

// atan2 in degrees of four pairs given as squares: {atan2(y[i], x[i])}
// from y2[i] = y[i]², x2[i] = x[i]² and the signs of y[i] and x[i] (x[i]
// may be 1 for a non-negative x). Within 3e-13 deg (5e-15 rad) of
// std::atan2; not bit-identical to FastAtan2 (the tangent is rounded
// differently, and the degrees are folded in).
__attribute__((always_inline)) inline void FastAtan2DegFromSquares(
    const Double4& y2, const Double4& x2, const Double4& y, const Double4& x,
    Double4* degrees) {
  fast_atan2_detail::FastAtan2SquaresCore(y2, x2, y, x, 180 / M_PI, degrees);
}

// The same for two pairs, each lane equal to the four-lane version's.
__attribute__((always_inline)) inline void FastAtan2DegFromSquares(
    const Double2& y2, const Double2& x2, const Double2& y, const Double2& x,
    Double2* degrees) {
  fast_atan2_detail::FastAtan2SquaresCore(y2, x2, y, x, 180 / M_PI, degrees);
}

}  // namespace objik::ik::internal

#endif  // OBJIK_IK_SRC_FAST_ATAN2_H_
