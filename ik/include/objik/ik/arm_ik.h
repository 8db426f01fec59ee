// Arm IK (SPEC §6): a wrist target and hand axes in, world rotations of the
// upper arm, forearm and hand out. One job interface for the analytic solver
// of the thesis and the comparison solvers (CCD, FABRIK, DLS).
#ifndef OBJIK_IK_ARM_IK_H_
#define OBJIK_IK_ARM_IK_H_

#include <cmath>

#include "objik/ik/body_axes.h"
#include "objik/ik/skeleton.h"
#include "objik/ik/types.h"

namespace objik::ik {

// Which solver runs.
enum class IkMethod { kAnalytic, kCcd, kFabrik, kDls };

// Returns "analytic", "ccd", "fabrik" or "dls".
const char* IkMethodName(IkMethod method);

// World rotations of the three arm bones (a pose of the arm).
struct ArmPose {
  Quat R_WU{1, 0, 0, 0};  // upper arm
  Quat R_WF{1, 0, 0, 0};  // forearm
  Quat R_WH{1, 0, 0, 0};  // hand
};

// Result of ArmIkJob::Run.
struct ArmIkResult {
  IkStatus status = IkStatus::kInvalidInput;
  bool reached = false;        // false: stretched toward the target
  ArmPose pose;                // world rotations of upper arm, forearm, hand
  Vec3 p_WE{0.0};              // elbow reached, world [m]
  Vec3 p_WW{0.0};              // wrist reached, world [m]
  double swivel_deg = 0;       // analytic: in [25, 100] (SPEC §6 step 4, or
                               // the job's swivel_deg)
  double rule_swivel_deg = 0;  // analytic: the SPEC §6 step 4 swivel
  double elbow_flex_deg = 0;
  double wrist_ext_deg = 0;    // wrist extension (+) / flexion (−)
  double wrist_ulnar_deg = 0;  // ulnar (+) / radial (−) deviation
  double wrist_twist_deg = 0;  // hand twist about the forearm axis, to share
                               // among the twist bones (SPEC §3, §5.8.3)
  int iterations = 0;          // iterative methods
};

// Solves one arm for a wrist target (SPEC §6).
struct ArmIkJob {
  Arm arm = Arm::kRight;      // kRight or kLeft
  BodyAxes axes;              // current body axes, world (SPEC §3)
  Vec3 p_WS{0.0};             // shoulder (upper-arm origin), world [m]
  Vec3 p_WT{0.0};             // wrist target, world [m]
  Vec3 hand_long_W{1, 0, 0};  // desired hand long axis at the target, unit
  Vec3 hand_back_W{0, 1, 0};  // desired back-of-hand axis, unit, ⟂ long
  ArmRig rig;                 // from IdentifySkeleton (lengths > 0)
  IkMethod method = IkMethod::kAnalytic;
  // analytic only: when not NaN, the elbow swivel to take [deg], within
  // [25, 100], instead of the SPEC §6 step 4 rule's (ArmSwivelJob moves
  // it to where the wrist's joints take the hand)
  double swivel_deg = std::nan("");
  // iterative methods only:
  ArmPose start;              // pose to start from (e.g. the rest pose)
  double tolerance_m = 1e-5;  // stop when the wrist is this close [m]
  int max_iterations = 100;

  // True when every input is finite, the axes and hand axes are unit and
  // orthogonal, the lengths are positive, the target is not at the
  // shoulder and swivel_deg is NaN or within [25, 100].
  bool Validate() const;
  // Never throws, never allocates.
  ArmIkResult Run() const;
};

// Wrist angles of a pose (SPEC §6 step 4): the hand relative to the
// neutral hand R_WF · R_FH_rest, decomposed as extension (about the side axis,
// + toward the back of the hand), ulnar deviation (about the back axis,
// + toward the little finger) and twist about the hand long axis [deg].
struct WristAngles {
  double ext_deg = 0;
  double ulnar_deg = 0;
  double twist_deg = 0;
};
WristAngles ComputeWristAngles(Arm arm, const ArmRig& rig, const ArmPose& pose);

// Elbow and wrist positions of a pose (forward kinematics), world [m].
void ArmForward(const ArmRig& rig, const Vec3& p_WS, const ArmPose& pose,
                Vec3* p_WE, Vec3* p_WW);

// Fills a result from a solved pose: positions, elbow and wrist angles,
// `reached` (wrist within tolerance_m of the target), status kOk.
void FinishArmIkResult(const ArmIkJob& job, const ArmPose& pose,
                       ArmIkResult* result);

}  // namespace objik::ik

#endif  // OBJIK_IK_ARM_IK_H_
