#include "swivel.h"

#include <algorithm>
#include <cmath>

namespace objik::ik::internal {
namespace {

constexpr double kSwivelSpanDeg = kMaxSwivelDeg - kMinSwivelDeg;
constexpr double kFlatSlope = 1e-12;  // a deviation that does not change

// A deviation that is linear in t ∈ [0, 1] (t = 0 at kMinSwivelDeg, 1 at
// kMaxSwivelDeg), normalised by its allowed deviation: |g(t)| ≤ 1 is inside.
struct Line {
  double at0;    // g(0)
  double slope;  // g(1) − g(0)
  double At(double t) const { return at0 + slope * t; }
};

// Wraps an angle difference in [−360°, 360°] into [−180°, 180°].
double Wrap180(double deg) {
  if (deg > 180) return deg - 360;
  if (deg < -180) return deg + 360;
  return deg;
}

Line NormalisedDeviation(double at_min, double at_max, double functional,
                         double allowed) {
  // measured the shorter way round (an extension past ±180° wraps), so the
  // deviation stays continuous when a sample wraps
  return {Wrap180(at_min - functional) / allowed,
          Wrap180(at_max - at_min) / allowed};
}

// Narrows [*lo, *hi] to the t where |g(t)| ≤ level.
void ClipToBand(const Line& g, double level, double* lo, double* hi) {
  if (std::abs(g.slope) < kFlatSlope) return;  // |g| ≤ level throughout
  const double t1 = (-level - g.at0) / g.slope;
  const double t2 = (level - g.at0) / g.slope;
  *lo = std::max(*lo, std::min(t1, t2));
  *hi = std::min(*hi, std::max(t1, t2));
}

// The smallest value of max(|e(t)|, |u(t)|) over t in [0, 1]. The function
// is convex and piecewise linear, so its minimum is at an end, at a zero of
// e or u, or where |e| = |u|.
double MinimaxDeviation(const Line& e, const Line& u) {
  double candidates[6] = {0, 1, 0, 0, 0, 0};
  int count = 2;
  const auto add = [&](double num, double den) {
    if (std::abs(den) >= kFlatSlope) {
      candidates[count++] = std::clamp(num / den, 0.0, 1.0);
    }
  };
  add(-e.at0, e.slope);                    // e = 0
  add(-u.at0, u.slope);                    // u = 0
  add(u.at0 - e.at0, e.slope - u.slope);   // e = u
  add(-u.at0 - e.at0, e.slope + u.slope);  // e = −u
  double best = INFINITY;
  for (int i = 0; i < count; ++i) {
    const double t = candidates[i];
    best = std::min(best, std::max(std::abs(e.At(t)), std::abs(u.At(t))));
  }
  return best;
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
      (across_deg - kAcrossStartDeg) / (kAcrossFullDeg - kAcrossStartDeg);
  return kMinSwivelDeg + kSwivelSpanDeg * std::clamp(t, 0.0, 1.0);
}

double ChooseSwivelDeg(double wrist_swivel_deg, double across_swivel_deg) {
  return std::clamp(std::max(wrist_swivel_deg, across_swivel_deg),
                    kMinSwivelDeg, kMaxSwivelDeg);
}

}  // namespace objik::ik::internal
