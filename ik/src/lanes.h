// Two or four doubles in the lanes of one register, for the arm IK's inner
// loop (internal). GCC / Clang vector extension: the arithmetic is
// lane-wise and each lane rounds exactly as the same scalar operation
// would. A Double4 is one AVX register where the code is compiled for AVX,
// else two SSE2 registers — the same results either way.
#ifndef OBJIK_IK_SRC_LANES_H_
#define OBJIK_IK_SRC_LANES_H_

#include <cmath>
#include <cstdint>
#include <cstring>

#if defined(__SSE2__)
#include <emmintrin.h>  // part of every x86-64 target
#endif

namespace objik::ik::internal {

typedef double Double2 __attribute__((vector_size(16)));
typedef double Double4 __attribute__((vector_size(32)));

inline Double2 Splat(double v) { return Double2{v, v}; }

// Lane-wise helpers for double, Double2 and Double4 (V). They write
// through an out-parameter: a Double4 returned by value would be returned
// differently with and without AVX (GCC's -Wpsabi), and these are used in
// code compiled both ways.
template <typename V>
using LaneBits = decltype(V{} < V{});  // the integer vector of a compare

inline constexpr std::int64_t kSignBit = INT64_MIN;

// |v|
template <typename V>
inline void AbsOf(const V& v, V* out) {
  LaneBits<V> bits;
  std::memcpy(&bits, &v, sizeof v);
  bits &= ~kSignBit;
  std::memcpy(out, &bits, sizeof v);
}
inline void AbsOf(double v, double* out) { *out = std::abs(v); }

// a < b ? a : b and a > b ? a : b (for a NaN a: b), as minsd / maxsd
template <typename V>
inline void MinOf(const V& a, const V& b, V* out) {
  *out = a < b ? a : b;
}
template <typename V>
inline void MaxOf(const V& a, const V& b, V* out) {
  *out = a > b ? a : b;
}

// |magnitude| with the sign (bit) of `sign`
template <typename V>
inline void CopySignOf(const V& magnitude, const V& sign, V* out) {
  LaneBits<V> m, s;
  std::memcpy(&m, &magnitude, sizeof m);
  std::memcpy(&s, &sign, sizeof s);
  const LaneBits<V> bits = (m & ~kSignBit) | (s & kSignBit);
  std::memcpy(out, &bits, sizeof bits);
}
inline void CopySignOf(double magnitude, double sign, double* out) {
  *out = std::copysign(magnitude, sign);
}

// √v lane by lane
template <typename V>
inline void SqrtOf(const V& v, V* out) {
  for (int i = 0; i < static_cast<int>(sizeof(V) / sizeof(double)); ++i) {
    (*out)[i] = std::sqrt(v[i]);
  }
}
inline void SqrtOf(double v, double* out) { *out = std::sqrt(v); }
#if defined(__SSE2__)
// (GCC leaves the two-lane loop as two scalar roots)
inline void SqrtOf(const Double2& v, Double2* out) {
  *out = reinterpret_cast<Double2>(_mm_sqrt_pd(reinterpret_cast<__m128d>(v)));
}
#endif

// The same returning the value, for Double2.
inline Double2 Abs(Double2 v) {
  Double2 out;
  AbsOf(v, &out);
  return out;
}
inline Double2 Min(Double2 a, Double2 b) {
  Double2 out;
  MinOf(a, b, &out);
  return out;
}
inline Double2 Max(Double2 a, Double2 b) {
  Double2 out;
  MaxOf(a, b, &out);
  return out;
}
// v clamped to [lo, hi] lane-wise; NaN becomes lo.
inline Double2 Clamp(Double2 v, Double2 lo, Double2 hi) {
  return Min(Max(v, lo), hi);
}
// The smaller and the larger of the two lanes.
inline double LaneMin(Double2 v) { return v[1] < v[0] ? v[1] : v[0]; }
inline double LaneMax(Double2 v) { return v[1] > v[0] ? v[1] : v[0]; }

}  // namespace objik::ik::internal

#endif  // OBJIK_IK_SRC_LANES_H_
