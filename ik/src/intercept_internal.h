// Shared by the interception units (intercept.cc, intercept_grip.cc).
#ifndef OBJIK_IK_INTERCEPT_INTERNAL_H_
#define OBJIK_IK_INTERCEPT_INTERNAL_H_

#include "objik/ik/grasp.h"
#include "objik/ik/intercept.h"

namespace objik::ik::internal {

// The catch grip at the predicted state `at_catch` (intercept.h: "the
// primitive's grip ... has the palm facing the incoming object and the
// wrist can take it"): of every primitive's catch grips (a sphere: the
// candidate catch normals, catch_grip.h; a cylinder: both thumb
// directions) and their alternatives (GraspVariantCount), the one with the
// palm facing the incoming object best among those the arm takes: wrist
// angles inside the arm's range (with the margin) at the rule's swivel,
// and with the arm's hinges given, the hinges taking the hand at the
// framework's swivel. Fills the plan's grip fields; false when no grip is
// taken (plan->wrist_excess_deg: the smallest excess seen).
bool BestGrip(const InterceptJob& job, const InterceptArm& arm,
              const TrajectoryState& at_catch, InterceptPlan* plan);

// The grasp of one catch grip of the object in state `s`: the primitive's
// catch grip (CatchGripOf with the catch normal `normal`; a cylinder's
// thumb `direction`) and the alternative `variant`, for `arm`.
GraspJob CatchGraspJob(const InterceptJob& job, const InterceptArm& arm,
                       int primitive, const Vec3& normal, int direction,
                       int variant, const TrajectoryState& s);

// How far the arm's hinges (arm.output, not null) are from taking the grip
// at the swivel the framework chooses (ArmSwivelJob: ArmExcessDeg) [deg];
// 180 when the arm cannot reach the wrist target.
double HingeExcess(const InterceptArm& arm, const GraspResult& grasp);

}  // namespace objik::ik::internal

#endif  // OBJIK_IK_INTERCEPT_INTERNAL_H_
