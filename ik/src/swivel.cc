#include "swivel.h"

#include <algorithm>
#include <cmath>

#include "fast_atan2.h"

namespace objik::ik::internal {
namespace {

constexpr double kSwivelSpanDeg = kMaxSwivelDeg - kMinSwivelDeg;
// The rule below is written without data-dependent branches (min / max and
// ±1 factors instead): which way each comparison goes changes from target
// to target, so branches would often mispredict.

// A deviation that is linear in t ∈ [0, 1] (t = 0 at kMinSwivelDeg, 1 at
// kMaxSwivelDeg), normalised by its allowed deviation: |g(t)| ≤ 1 is inside.
struct Line {
  double at0;        // g(0)
  double slope;      // g(1) − g(0)
  double inv_slope;  // 1 / slope (±inf when flat)
  double At(double t) const { return at0 + slope * t; }
};

// Wraps an angle difference in [−360°, 360°] into [−180°, 180°].
double Wrap180(double deg) {
  const double turns =
      static_cast<double>(deg > 180) - static_cast<double>(deg < -180);
  return deg - 360 * turns;
}

Line NormalisedDeviation(double at_min, double at_max, double functional,
                         double allowed) {
  // measured the shorter way round (an extension past ±180° wraps), so the
  // deviation stays continuous when a sample wraps
  const double inv_allowed = 1 / allowed;
  const double slope = Wrap180(at_max - at_min) * inv_allowed;
  return {Wrap180(at_min - functional) * inv_allowed, slope, 1 / slope};
}

// t clamped to [0, 1]; NaN (0 / 0) becomes 0.
double Clamp01(double t) { return BranchFreeClamp(t, 0.0, 1.0); }

// Narrows [*lo, *hi] to the t where |g(t)| ≤ level. A flat g is within the
// band throughout (level exceeds |g| by at least kBandMargin, see
// WristSwivelDeg): its t1 and t2 lie far outside [0, 1], or are ∓inf.
void ClipToBand(const Line& g, double level, double* lo, double* hi) {
  const double t1 = (-level - g.at0) * g.inv_slope;
  const double t2 = (level - g.at0) * g.inv_slope;
  *lo = std::max(*lo, std::min(t1, t2));
  *hi = std::min(*hi, std::max(t1, t2));
}

// max(|e(t)|, |u(t)|)
double Deviation(const Line& e, const Line& u, double t) {
  return std::max(std::abs(e.At(t)), std::abs(u.At(t)));
}

// The smallest value of max(|e(t)|, |u(t)|) over t in [0, 1]. The function
// is convex and piecewise linear, so its minimum is at an end, at a zero of
// e or u, or where |e| = |u|. Every candidate is a t in [0, 1], so one of
// (nearly) parallel lines — a crossing far outside, at ±inf or 0 / 0 —
// only repeats an end.
double MinimaxDeviation(const Line& e, const Line& u) {
  const double t_e = Clamp01(-e.at0 * e.inv_slope);                    // e = 0
  const double t_u = Clamp01(-u.at0 * u.inv_slope);                    // u = 0
  const double t_eq = Clamp01((u.at0 - e.at0) / (e.slope - u.slope));  // e = u
  const double t_opp =
      Clamp01((-u.at0 - e.at0) / (e.slope + u.slope));  // e = −u
  const double ends = std::min(Deviation(e, u, 0), Deviation(e, u, 1));
  const double zeros = std::min(Deviation(e, u, t_e), Deviation(e, u, t_u));
  const double meets = std::min(Deviation(e, u, t_eq), Deviation(e, u, t_opp));
  return std::min(ends, std::min(zeros, meets));
}

}  // namespace

double WristSwivelDeg(const WristSamples& samples) {
  const Line ext =
      NormalisedDeviation(samples.ext_at_min, samples.ext_at_max,
                          kFunctionalExtDeg, kAllowedExtDeviationDeg);
  const Line ulnar =
      NormalisedDeviation(samples.ulnar_at_min, samples.ulnar_at_max,
                          kFunctionalUlnarDeg, kAllowedUlnarDeviationDeg);
  // the band: the allowed deviation, or widened to the best compromise
  // plus a margin when no swivel is inside it
  const double level =
      std::max(1.0, MinimaxDeviation(ext, ulnar) + kBandMargin);
  // the smallest swivel inside the band (never empty: level > minimum)
  double lo = 0;
  double hi = 1;
  ClipToBand(ext, level, &lo, &hi);
  ClipToBand(ulnar, level, &lo, &hi);
  return kMinSwivelDeg + kSwivelSpanDeg * std::min(lo, hi);
}

double AcrossBodySwivelDeg(double across_deg) {
  const double t =
      (across_deg - kAcrossStartDeg) * (1 / (kAcrossFullDeg - kAcrossStartDeg));
  return kMinSwivelDeg + kSwivelSpanDeg * Clamp01(t);
}

double ChooseSwivelDeg(double wrist_swivel_deg, double across_swivel_deg) {
  const double larger = std::max(wrist_swivel_deg, across_swivel_deg);
  return BranchFreeClamp(larger, kMinSwivelDeg, kMaxSwivelDeg);
}

}  // namespace objik::ik::internal
