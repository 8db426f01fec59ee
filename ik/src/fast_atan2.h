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
#include <cstdint>
#include <cstring>
#include <type_traits>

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

// v clamped to [lo, hi]; NaN becomes lo.
inline double BranchFreeClamp(double v, double lo, double hi) {
  return BranchFreeMin(BranchFreeMax(v, lo), hi);
}

// Two doubles in the lanes of one register (GCC / Clang vector extension:
// the arithmetic is lane-wise, SSE2 on x86-64, NEON on AArch64).
typedef double Double2 __attribute__((vector_size(16)));
typedef std::int64_t Int2 __attribute__((vector_size(16)));

namespace fast_atan2_detail {

// The lane-wise helpers FastAtan2Core needs, for double and for Double2.
inline double Abs(double v) { return std::abs(v); }
inline double Min(double a, double b) { return BranchFreeMin(a, b); }
inline double Max(double a, double b) { return BranchFreeMax(a, b); }
inline double CopySign(double magnitude, double sign) {
  return std::copysign(magnitude, sign);
}

inline Double2 Bits(Int2 bits) {
  Double2 v;
  std::memcpy(&v, &bits, sizeof v);
  return v;
}
inline Int2 Bits(Double2 v) {
  Int2 bits;
  std::memcpy(&bits, &v, sizeof bits);
  return bits;
}
constexpr std::int64_t kSignBit = INT64_MIN;
constexpr double kTiny = 4.9406564584124654e-324;  // denorm_min
inline Double2 Abs(Double2 v) { return Bits(Bits(v) & ~kSignBit); }
inline Double2 Min(Double2 a, Double2 b) { return a < b ? a : b; }
inline Double2 Max(Double2 a, Double2 b) { return a > b ? a : b; }
inline Double2 CopySign(Double2 magnitude, Double2 sign) {
  return Bits((Bits(magnitude) & ~kSignBit) | (Bits(sign) & kSignBit));
}

// The constant c in every lane (a vector constant GCC loads in one go,
// where a scalar in an expression with a vector is broadcast each time).
template <typename T>
constexpr T K(double c) {
  if constexpr (std::is_same_v<T, double>) {
    return c;
  } else {
    return T{c, c};
  }
}

// atan2 lane-wise: a degree-35 odd minimax-like polynomial (Chebyshev fit
// of atan(√s)/√s on s ∈ [0, 1]) after reduction to the first octant. The
// same operations in the same order for double and Double2, so a lane of
// the pair equals the single result bit for bit.
template <typename T>
T FastAtan2Core(T y, T x) {
  const T ax = Abs(x);
  const T ay = Abs(y);
  // tan of the octant angle; both zero gives 0 / denorm_min = 0
  const T big = Max(Max(ax, ay), K<T>(kTiny));
  const T r = Min(ax, ay) / big;
  const T s = r * r;
  const T s2 = s * s;
  const T s4 = s2 * s2;
  const T s8 = s4 * s4;
  // the polynomial in s by Estrin's scheme: pairs, then pairs of pairs, …
  // (a short dependency chain: the arm IK waits on these)
  const T p01 = K<T>(0.9999999999999974) + s * K<T>(-0.33333333333230764);
  const T p23 = K<T>(0.19999999990831438) + s * K<T>(-0.14285713932904778);
  const T p45 = K<T>(0.11111103503391935) + s * K<T>(-0.09090804770439528);
  const T p67 = K<T>(0.07691330149889382) + s * K<T>(-0.06660109624890538);
  const T p89 = K<T>(0.058498237788686916) + s * K<T>(-0.05140850062161917);
  const T p1011 = K<T>(0.04406526774982922) + s * K<T>(-0.0353632448008284);
  const T p1213 = K<T>(0.025190312912066776) + s * K<T>(-0.014997736612955729);
  const T p1415 = K<T>(0.00698494811852773) + s * K<T>(-0.0023443539937337238);
  const T p1617 =
      K<T>(0.0004986127217610676) + s * K<T>(-5.009969075520833e-05);
  const T p0_3 = p01 + s2 * p23;
  const T p4_7 = p45 + s2 * p67;
  const T p8_11 = p89 + s2 * p1011;
  const T p12_15 = p1213 + s2 * p1415;
  const T p0_7 = p0_3 + s4 * p4_7;
  const T p8_15 = p8_11 + s4 * p12_15;
  const T poly = (p0_7 + s8 * p8_15) + (s8 * s8) * p1617;
  // the octant and the quadrant by ±1 factors rather than branches (which
  // way they go depends on the data, so a branch would often mispredict):
  // a → π/2 − a when |y| > |x|, then a → π − a when x < 0 (exact for a = 0)
  const T half = K<T>(0.5);
  const T octant = CopySign(K<T>(1.0), ax - ay);
  const T a = (half - half * octant) * K<T>(M_PI_2) + octant * (r * poly);
  const T quadrant = CopySign(K<T>(1.0), x);
  return CopySign((half - half * quadrant) * K<T>(M_PI) + quadrant * a, y);
}

}  // namespace fast_atan2_detail

// atan2(y, x) [rad], within 2.3e-15 rad of std::atan2, about 4x cheaper.
// atan2(±0, ±0) = ±0; atan2(y, −0) = ±π/2 and atan2(±0, x < 0) = ±π as
// std::atan2.
inline double FastAtan2(double y, double x) {
  return fast_atan2_detail::FastAtan2Core(y, x);
}

// FastAtan2 of two pairs at once, lane by lane: {atan2(y[0], x[0]),
// atan2(y[1], x[1])}, each equal to FastAtan2 of its lane.
inline Double2 FastAtan2(Double2 y, Double2 x) {
  return fast_atan2_detail::FastAtan2Core(y, x);
}

}  // namespace objik::ik::internal

#endif  // OBJIK_IK_SRC_FAST_ATAN2_H_
