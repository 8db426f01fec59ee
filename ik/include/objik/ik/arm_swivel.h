// The elbow swivel moved to where the arm's joints take the pose (SPEC §6
// steps 4 and 5): the rule's swivel when the wrist and the shoulder take
// it there, else the nearest swivel in [25°, 100°] at which they do, else
// the rule's.
#ifndef OBJIK_IK_ARM_SWIVEL_H_
#define OBJIK_IK_ARM_SWIVEL_H_

#include <cmath>

#include "objik/ik/arm_ik.h"
#include "objik/ik/arm_output.h"

namespace objik::ik {

// The wrist's joint ranges in the arm IK's wrist angles (WristAngles) [deg].
// Defaults: the human ranges (SPEC §6 step 5) as scenes/humanoid_body.xml
// models them (flexion 80°, extension 70°, radial 20°, ulnar 35°, forearm
// pronation / supination 85°).
struct WristRanges {
  double ext_min_deg = -80, ext_max_deg = 70;      // flexion (−) .. extension
  double ulnar_min_deg = -20, ulnar_max_deg = 35;  // radial (−) .. ulnar
  double twist_min_deg = -85, twist_max_deg = 85;  // about the forearm
};

// How far wrist angles lie outside `ranges`: the sum over the three angles
// of the degrees beyond their range (0 = within every range).
double WristRangeExcessDeg(const WristAngles& angles,
                           const WristRanges& ranges);
// The same for the wrist angles of an arm IK result.
double WristRangeExcessDeg(const ArmIkResult& ik, const WristRanges& ranges);

// How far the hand of an arm IK result lies beyond what the wrist takes
// [deg]: with `output` describing the wrist's hinges (output->wrist.ok),
// WristLimitExcessRad of the hand relative to the forearm (0 when the
// hinges take it exactly within their limits, to 1e-7 rad); else
// WristRangeExcessDeg against `ranges`.
double WristExcessDeg(const ArmOutputRig* output, const WristRanges& ranges,
                      const ArmIkResult& ik);
// The same plus, with output->shoulder.ok, 100 times how far the upper arm
// lies beyond the shoulder's hinge limits (ShoulderLimitExcessRad, 0 to
// 1e-7 rad) with its parent bone at world rotation R_W_parent [deg]: a
// shoulder clamped at its limits moves the wrist off its target, a wrist
// only turns the hand.
double ArmExcessDeg(const ArmOutputRig* output, const WristRanges& ranges,
                    const Quat& R_W_parent, const ArmIkResult& ik);

// The bound on a held swivel's step per solve the framework's HOLD uses
// (ArmSwivelJob::max_step_deg) [deg].
inline constexpr double kHeldSwivelStepDeg = 5;

// Result of ArmSwivelJob::Run.
struct ArmSwivelResult {
  ArmIkResult ik;         // the analytic solve at the chosen swivel
  double excess_deg = 0;  // ArmExcessDeg there (0: the joints take it)
  double rule_swivel_deg = std::nan("");  // the SPEC §6 step 4 swivel
  int solves = 0;                         // analytic solves made
};

// Solves one arm analytically (SPEC §6) and, when the joints cannot take
// the pose at the rule's swivel ψ0 (ArmExcessDeg > 0), moves the swivel
// within [25°, 100°] to the nearest one at which they do (sampled every 5°,
// the boundary bisected to 0.08°); where they take it nowhere, the swivel
// stays ψ0. With `hint_deg` (the last solve's swivel for the same
// target) and `hint_step_deg` (how far that solve moved it), a boundary
// near the hint moved on by that step is taken instead: within 1/16° of it
// (three solves, for most solves of a target moving steadily), else within
// 1° (bisected to 0.06°); with `max_step_deg` too, a return to
// ψ0 moves from the hint by at most that per solve (a held elbow does not
// jump where the fitting stretch it followed vanishes). The swivel does
// not move the wrist, so the wrist target is met as before. Nothing is
// kept but the hint, so a simulated arm driven toward the pose is not
// shaken by it.
struct ArmSwivelJob {
  ArmIkJob arm;  // solved analytically; arm.swivel_deg is ignored
  const ArmOutputRig* output = nullptr;  // optional: the wrist's and the
                                         // shoulder's hinges
  WristRanges ranges;                    // used without the wrist's
  Quat R_W_parent{1, 0, 0, 0};           // the upper arm's parent bone, world
  double hint_deg = std::nan("");
  double hint_step_deg = std::nan("");  // NaN: none
  double max_step_deg = -1;             // < 0: no bound
  // false: only the rule's swivel and the hint's bracket are tried (a held
  // target where nothing fitted on the last solves; ψ0 when neither fits)
  bool search = true;

  // True when arm validates (with swivel_deg NaN).
  bool Validate() const;
  // Never throws, never allocates. ik.status kInvalidInput when Validate()
  // fails.
  ArmSwivelResult Run() const;
};

}  // namespace objik::ik

#endif  // OBJIK_IK_ARM_SWIVEL_H_
