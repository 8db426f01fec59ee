// Elbow swivel choice of the analytic arm IK (SPEC §6 step 4; thesis §2.3,
// §5.6), internal. Pure functions of a few numbers, so the rule can be read
// and tested apart from the arm geometry.
//
// The swivel ψ [deg] turns the arm plane about the shoulder → target axis;
// arm_ik_analytic.cc defines its zero and sign. The rule of the thesis:
//  - wrist comfort: the wrist angles (extension, ulnar deviation) are sampled
//    with the hand on the contact frame at ψ = kMinSwivelDeg and at
//    ψ = kMaxSwivelDeg, interpolated linearly in between, and the SMALLEST ψ
//    whose two angles both lie within the allowed deviation of the
//    functional hand position is taken (WristSwivelDeg);
//  - self-collision: a ψ that grows with how far the target lies across the
//    body (AcrossBodySwivelDeg);
//  - the larger of the two, never below kMinSwivelDeg (ChooseSwivelDeg).
#ifndef OBJIK_IK_SRC_SWIVEL_H_
#define OBJIK_IK_SRC_SWIVEL_H_

#include "fast_atan2.h"
#include "lanes.h"

namespace objik::ik::internal {

// Smallest swivel: a straight-down elbow looks stiff and collides with the
// body (SPEC §6 step 4).
inline constexpr double kMinSwivelDeg = 25;
// Largest swivel, about the human maximum (SPEC §6 step 4).
inline constexpr double kMaxSwivelDeg = 100;

// Functional hand position: 20° extension, 10° ulnar deviation (adduction)
// (SPEC §6 step 4; thesis §2.3).
inline constexpr double kFunctionalExtDeg = 20;
inline constexpr double kFunctionalUlnarDeg = 10;

// Allowed deviation from the functional position, per wrist angle (the
// thesis's "erlaubte Standardabweichung", §5.6, gives no number). Chosen from
// the functional range of motion of the wrist (Ryu et al. 1991, J Hand Surg:
// most daily activities need 40° flexion/extension, 10° radial and 30° ulnar
// deviation; Palmer et al. 1985: 5° flexion to 30° extension, 10° radial to
// 15° ulnar): extension 20° ± 30° = [−10°, 50°] and ulnar 10° ± 20° =
// [−10°, 30°] — comfortably inside the anatomical limits (about 70°
// extension, 80° flexion, 30–40° ulnar, 20° radial) so the elbow is only
// raised when the hand would otherwise bend far.
inline constexpr double kAllowedExtDeviationDeg = 30;
inline constexpr double kAllowedUlnarDeviationDeg = 20;
// Widening of the band beyond the best compromise (see WristSwivelDeg), in
// units of the allowed deviation (0.5 = 15° extension, 10° ulnar).
inline constexpr double kBandMargin = 0.5;

// Across-the-body measure (replaces the thesis's "upper arm's twist about
// itself", §5.6): the angle by which the shoulder → target direction points
// past the shoulder's sagittal plane toward the other side of the body,
// asin(n · inward) with inward = −right for the right arm and +right for the
// left [deg, −90..90]. For a target at shoulder height it equals that twist
// (the angle from forward to the target's horizontal direction, toward the
// midline); unlike it, it is continuous everywhere (straight up or down,
// behind the body). The swivel for self-collision rises linearly from
// kMinSwivelDeg at kAcrossStartDeg to kMaxSwivelDeg at kAcrossFullDeg.
inline constexpr double kAcrossStartDeg = 10;
inline constexpr double kAcrossFullDeg = 70;

// Wrist angles [deg] (as ComputeWristAngles) with the hand on the contact
// frame, sampled at the two ends of the swivel range.
struct WristSamples {
  double ext_at_min = 0;    // extension at kMinSwivelDeg
  double ulnar_at_min = 0;  // ulnar deviation at kMinSwivelDeg
  double ext_at_max = 0;    // extension at kMaxSwivelDeg
  double ulnar_at_max = 0;  // ulnar deviation at kMaxSwivelDeg
};

// The smallest swivel in [kMinSwivelDeg, kMaxSwivelDeg] at which both
// linearly interpolated wrist angles lie within the allowed deviation of the
// functional position (extension deviations are measured the short way
// round ±180° at the middle of the range). The band (in units of the allowed
// deviation) is widened to max(1, m + kBandMargin), m the smallest reachable
// larger-of-the-two deviation: when no swivel is inside, the smallest swivel
// within kBandMargin of the best compromise is taken. The margin keeps the
// choice continuous: a band that touches the deviations at one point only
// (level = m) would jump between the range ends when the deviations are nearly
// flat in the swivel.
inline double WristSwivelDeg(const WristSamples& samples);

// The self-collision swivel for an across-the-body angle [deg] (see
// kAcrossStartDeg), in [kMinSwivelDeg, kMaxSwivelDeg].
inline double AcrossBodySwivelDeg(double across_deg);

// The final swivel: the larger of the two, clamped to the swivel range.
inline double ChooseSwivelDeg(double wrist_swivel_deg,
                              double across_swivel_deg);

// Definitions (inline: the arm IK runs the rule on every solve).
namespace swivel_detail {

inline constexpr double kSwivelSpanDeg = kMaxSwivelDeg - kMinSwivelDeg;
// The rule below is written without data-dependent branches (min / max and
// ±1 factors instead): which way each comparison goes changes from target
// to target, so branches would often mispredict. Both wrist angles are
// handled at once: lane 0 the extension, lane 1 the ulnar deviation.
inline constexpr Double2 kFunctional = {kFunctionalExtDeg, kFunctionalUlnarDeg};
inline constexpr Double2 kInvAllowed = {1 / kAllowedExtDeviationDeg,
                                        1 / kAllowedUlnarDeviationDeg};

// Two deviations that are linear in t ∈ [0, 1] (t = 0 at kMinSwivelDeg, 1
// at kMaxSwivelDeg), normalised by their allowed deviations: |g(t)| ≤ 1 is
// inside.
struct Lines {
  Double2 at0;        // g(0)
  Double2 slope;      // g(1) − g(0)
  Double2 inv_slope;  // 1 / slope (±inf when flat)
  Double2 meets;      // the t where e = u and where e = −u (unclamped)
};

// Wraps angle differences in [−360°, 360°] into [−180°, 180°].
inline Double2 Wrap180(Double2 deg) {
  // (selects, not a ±1 factor: the compares and the sums run side by side)
  const Double2 down = deg - 360, up = deg + 360;
  return deg > 180 ? down : (deg < -180 ? up : deg);
}

inline Lines NormalisedDeviations(const WristSamples& samples) {
  const Double2 at_min = {samples.ext_at_min, samples.ulnar_at_min};
  const Double2 at_max = {samples.ext_at_max, samples.ulnar_at_max};
  // The angle goes the shorter way round from the sample at the low end to
  // the one at the high end (an extension past ±180° wraps), and the
  // deviation along that path is taken the short way round at the middle
  // of the range: anchored at one end instead, it would flip from −180° to
  // +180° (and the chosen swivel jump) as that end's sample passes the
  // point opposite the functional position, while the rest of the range is
  // well inside. (A no-op for the ulnar deviation, within ±90°.)
  const Double2 step_deg = Wrap180(at_max - at_min);
  const Double2 at0_deg =
      Wrap180(at_min - kFunctional + 0.5 * step_deg) - 0.5 * step_deg;
  const Double2 at0 = at0_deg * kInvAllowed;
  const Double2 slope = step_deg * kInvAllowed;
  // 1 / slope and the meeting points from one division, which needs the
  // slopes only (they are known before at0)
  const Double4 inv =
      1 / Double4{slope[0], slope[1], slope[0] - slope[1], slope[0] + slope[1]};
  return {at0, slope, Double2{inv[0], inv[1]},
          Double2{at0[1] - at0[0], -at0[1] - at0[0]} * Double2{inv[2], inv[3]}};
}

// t clamped to [0, 1] lane-wise; NaN (0 / 0) becomes 0.
inline Double2 Clamp01(Double2 t) { return Clamp(t, Splat(0), Splat(1)); }

// max(|e(t)|, |u(t)|) at the two t of the lanes
inline Double2 Deviation(const Lines& g, Double2 t) {
  const Double2 e = g.at0[0] + g.slope[0] * t;
  const Double2 u = g.at0[1] + g.slope[1] * t;
  return Max(Abs(e), Abs(u));
}

// The smallest value of max(|e(t)|, |u(t)|) over t in [0, 1]. The function
// is convex and piecewise linear, so its minimum is at an end, at a zero of
// e or u, or where |e| = |u|. Every candidate is a t in [0, 1], so one of
// (nearly) parallel lines — a crossing far outside, at ±inf or 0 / 0 —
// only repeats an end.
inline double MinimaxDeviation(const Lines& g) {
  const Double2 ends = {0, 1};
  const Double2 zeros = Clamp01(-g.at0 * g.inv_slope);  // e = 0, u = 0
  const Double2 meets = Clamp01(g.meets);               // e = u, e = −u
  return LaneMin(
      Min(Deviation(g, ends), Min(Deviation(g, zeros), Deviation(g, meets))));
}

}  // namespace swivel_detail

inline double WristSwivelDeg(const WristSamples& samples) {
  const swivel_detail::Lines g = swivel_detail::NormalisedDeviations(samples);
  // the band: the allowed deviation, or widened to the best compromise
  // plus a margin when no swivel is inside it
  const double level =
      BranchFreeMax(swivel_detail::MinimaxDeviation(g) + kBandMargin, 1.0);
  // the smallest swivel inside the band (never empty: level > minimum):
  // where each |g(t)| ≤ level, t1 and t2 its ends (a flat g is within the
  // band throughout: its t1 and t2 lie far outside [0, 1], or are ∓inf)
  const Double2 t1 = (-level - g.at0) * g.inv_slope;
  const Double2 t2 = (level - g.at0) * g.inv_slope;
  const double lo = BranchFreeMax(LaneMax(Min(t1, t2)), 0.0);
  const double hi = BranchFreeMin(LaneMin(Max(t1, t2)), 1.0);
  return kMinSwivelDeg + swivel_detail::kSwivelSpanDeg * BranchFreeMin(lo, hi);
}

inline double AcrossBodySwivelDeg(double across_deg) {
  const double t =
      (across_deg - kAcrossStartDeg) * (1 / (kAcrossFullDeg - kAcrossStartDeg));
  return kMinSwivelDeg +
         swivel_detail::kSwivelSpanDeg * BranchFreeClamp(t, 0.0, 1.0);
}

inline double ChooseSwivelDeg(double wrist_swivel_deg,
                              double across_swivel_deg) {
  const double larger = std::max(wrist_swivel_deg, across_swivel_deg);
  return BranchFreeClamp(larger, kMinSwivelDeg, kMaxSwivelDeg);
}

}  // namespace objik::ik::internal

#endif  // OBJIK_IK_SRC_SWIVEL_H_
