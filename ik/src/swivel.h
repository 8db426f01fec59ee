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
// round ±180°). The band (in units of the allowed deviation) is widened to
// max(1, m + kBandMargin), m the smallest reachable larger-of-the-two
// deviation: when no swivel is inside, the smallest swivel within
// kBandMargin of the best compromise is taken. The margin keeps the choice
// continuous: a band that touches the deviations at one point only (level
// = m) would jump between the range ends when the deviations are nearly
// flat in the swivel.
double WristSwivelDeg(const WristSamples& samples);

// The self-collision swivel for an across-the-body angle [deg] (see
// kAcrossStartDeg), in [kMinSwivelDeg, kMaxSwivelDeg].
double AcrossBodySwivelDeg(double across_deg);

// The final swivel: the larger of the two, clamped to the swivel range.
double ChooseSwivelDeg(double wrist_swivel_deg, double across_swivel_deg);

}  // namespace objik::ik::internal

#endif  // OBJIK_IK_SRC_SWIVEL_H_
