// The choice among a primitive's alternative grips (SPEC §4 leaves some
// freedom, GraspVariantCount): each is scored by the analytic arm IK's
// solve (SPEC §6) against the wrist's joint ranges, and the first the arm
// can take is kept.
#ifndef OBJIK_IK_GRASP_CHOICE_H_
#define OBJIK_IK_GRASP_CHOICE_H_

#include "objik/ik/arm_ik.h"
#include "objik/ik/arm_output.h"
#include "objik/ik/arm_swivel.h"
#include "objik/ik/grasp.h"

namespace objik::ik {

// How far [deg] the hand misses the rotation R_FH (relative to the forearm)
// when the character's wrist hinges (rig.wrist, SplitWrist) turn it as close
// as their limits allow: 0 when they take it exactly. `near_twist_deg` is
// the arm IK's twist (as OutputTwistDeg passes it). NaN when the character
// does not describe its wrist hinges (rig.wrist.ok false).
double WristMissDeg(const ArmOutputRig& rig, const Quat& R_FH,
                    double near_twist_deg);

// Result of GripChoiceJob::Run.
struct GripChoiceResult {
  IkStatus status = IkStatus::kInvalidInput;
  int variant = 0;        // the chosen GraspJob::variant
  int tried = 0;          // variants solved (1 when the usual grip fits)
  GraspResult grasp;      // the chosen grip
  ArmIkResult ik;         // the analytic solve for it (ArmSwivelJob)
  double excess_deg = 0;  // the chosen grip's score [deg]: ArmExcessDeg
};

// Chooses the grip of one arm on one primitive (SPEC §4, §6): the first
// variant, in GraspJob::variant order (0 = the usual grip), that the arm
// reaches with its joints taking the pose at the swivel ArmSwivelJob
// chooses for it; when none does, of all variants the one reached, then
// least beyond the limits, then nearest the functional hand position
// (ties: the lower variant). The score is ArmExcessDeg: with `output`
// describing the wrist's hinges, how far they (and, when described, the
// shoulder's) are from taking the pose exactly within their limits; else
// how far the arm IK's wrist angles lie outside `ranges`.
struct GripChoiceJob {
  GraspJob grasp;  // the primitive and body; `variant` is ignored
  ArmIkJob arm;    // rig, axes, shoulder, arm; target and hand axes ignored;
                   // always solved analytically
  WristRanges ranges;
  const ArmOutputRig* output = nullptr;  // optional: the arm's wrist and
                                         // shoulder hinges
  Quat R_W_parent{1, 0, 0, 0};           // the upper arm's parent bone, world

  // True when grasp and arm validate (with the usual grip's target).
  bool Validate() const;
  // Never throws, never allocates. kInvalidInput when Validate() fails.
  GripChoiceResult Run() const;
};

}  // namespace objik::ik

#endif  // OBJIK_IK_GRASP_CHOICE_H_
