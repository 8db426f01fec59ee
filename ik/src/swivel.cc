#include "swivel.h"

#include <algorithm>
#include <cmath>

#include "lanes.h"
#include "fast_atan2.h"

namespace objik::ik::internal {
namespace {

constexpr double kSwivelSpanDeg = kMaxSwivelDeg - kMinSwivelDeg;
// The rule below is written without data-dependent branches (min / max and
// ±1 factors instead): which way each comparison goes changes from target
// to target, so branches would often mispredict. Both wrist angles are
// handled at once: lane 0 the extension, lane 1 the ulnar deviation.
const Double2 kFunctional = {kFunctionalExtDeg, kFunctionalUlnarDeg};
const Double2 kInvAllowed = {1 / kAllowedExtDeviationDeg,
                             1 / kAllowedUlnarDeviationDeg};

// Two deviations that are linear in t ∈ [0, 1] (t = 0 at kMinSwivelDeg, 1
// at kMaxSwivelDeg), normalised by their allowed deviations: |g(t)| ≤ 1 is
// inside.
struct Lines {
  Double2 at0;        // g(0)
  Double2 slope;      // g(1) − g(0)
  Double2 inv_slope;  // 1 / slope (±inf when flat)
};

// Wraps angle differences in [−360°, 360°] into [−180°, 180°].
Double2 Wrap180(Double2 deg) {
  const Double2 turns =
      (deg > 180 ? Splat(1) : Splat(0)) - (deg < -180 ? Splat(1) : Splat(0));
  return deg - 360 * turns;
}

Lines NormalisedDeviations(const WristSamples& samples) {
  const Double2 at_min = {samples.ext_at_min, samples.ulnar_at_min};
  const Double2 at_max = {samples.ext_at_max, samples.ulnar_at_max};
  // measured the shorter way round (an extension past ±180° wraps), so the
  // deviation stays continuous when a sample wraps (a no-op for the ulnar
  // deviation, which stays within ±90°)
  const Double2 slope = Wrap180(at_max - at_min) * kInvAllowed;
  return {Wrap180(at_min - kFunctional) * kInvAllowed, slope, 1 / slope};
}

// t clamped to [0, 1] lane-wise; NaN (0 / 0) becomes 0.
Double2 Clamp01(Double2 t) { return Clamp(t, Splat(0), Splat(1)); }

// max(|e(t)|, |u(t)|) at the two t of the lanes
Double2 Deviation(const Lines& g, Double2 t) {
  const Double2 e = g.at0[0] + g.slope[0] * t;
  const Double2 u = g.at0[1] + g.slope[1] * t;
  return Max(Abs(e), Abs(u));
}

// The smallest value of max(|e(t)|, |u(t)|) over t in [0, 1]. The function
// is convex and piecewise linear, so its minimum is at an end, at a zero of
// e or u, or where |e| = |u|. Every candidate is a t in [0, 1], so one of
// (nearly) parallel lines — a crossing far outside, at ±inf or 0 / 0 —
// only repeats an end.
double MinimaxDeviation(const Lines& g) {
  const Double2 ends = {0, 1};
  const Double2 zeros = Clamp01(-g.at0 * g.inv_slope);  // e = 0, u = 0
  // e = u, e = −u
  const Double2 meets =
      Clamp01(Double2{g.at0[1] - g.at0[0], -g.at0[1] - g.at0[0]} /
              Double2{g.slope[0] - g.slope[1], g.slope[0] + g.slope[1]});
  return LaneMin(
      Min(Deviation(g, ends), Min(Deviation(g, zeros), Deviation(g, meets))));
}

}  // namespace

double WristSwivelDeg(const WristSamples& samples) {
  const Lines g = NormalisedDeviations(samples);
  // the band: the allowed deviation, or widened to the best compromise
  // plus a margin when no swivel is inside it
  const double level = BranchFreeMax(MinimaxDeviation(g) + kBandMargin, 1.0);
  // the smallest swivel inside the band (never empty: level > minimum):
  // where each |g(t)| ≤ level, t1 and t2 its ends (a flat g is within the
  // band throughout: its t1 and t2 lie far outside [0, 1], or are ∓inf)
  const Double2 t1 = (-level - g.at0) * g.inv_slope;
  const Double2 t2 = (level - g.at0) * g.inv_slope;
  const double lo = BranchFreeMax(LaneMax(Min(t1, t2)), 0.0);
  const double hi = BranchFreeMin(LaneMin(Max(t1, t2)), 1.0);
  return kMinSwivelDeg + kSwivelSpanDeg * BranchFreeMin(lo, hi);
}

double AcrossBodySwivelDeg(double across_deg) {
  const double t =
      (across_deg - kAcrossStartDeg) * (1 / (kAcrossFullDeg - kAcrossStartDeg));
  return kMinSwivelDeg + kSwivelSpanDeg * BranchFreeClamp(t, 0.0, 1.0);
}

double ChooseSwivelDeg(double wrist_swivel_deg, double across_swivel_deg) {
  const double larger = std::max(wrist_swivel_deg, across_swivel_deg);
  return BranchFreeClamp(larger, kMinSwivelDeg, kMaxSwivelDeg);
}

}  // namespace objik::ik::internal
