// Damped-least-squares (Levenberg–Marquardt) comparison solver for the
// two-bone arm (issue 3 §5), Eigen fixed-size matrices only.
//
// Joints: the shoulder as a free 3-DOF ball, updated by a world-frame
// rotation vector composed onto the current upper arm (no parameter
// singularity); the elbow as a 1-DOF hinge in [0°, 150°] (clamped; at a limit
// the elbow column is dropped for that step, an active-set clamp). Task:
// the wrist position (3 rows). The hand is set afterwards so its axes match
// hand_long_W / hand_back_W exactly (the wrist as a free 3-DOF joint).
// Damping adapts as in Levenberg–Marquardt: a step that lowers the wrist
// error is taken and the damping shrinks; otherwise it is refused and the
// damping grows. `iterations` counts linear solves, taken or refused. The
// solve stops at tolerance_m, at max_iterations, or when the damping hits
// its ceiling (no step improves: an unreachable target, stretched toward).
#include <Eigen/Dense>
#include <algorithm>

#include "arm_ik_iter_common.h"
#include "arm_ik_solvers.h"

namespace objik::ik::internal {
namespace {

using Jacobian = Eigen::Matrix<double, 3, 4>;   // wrist (3) × joints (4)
using JointStep = Eigen::Matrix<double, 4, 1>;  // ω_W (3) [rad], elbow [rad]

// Levenberg–Marquardt damping λ [m] (the Jacobian is in m/rad): start,
// floor, ceiling, and the factors for a taken and a refused step. Tuned on
// the random targets of the tests and the benchmark (start 1e-3…1 m and
// factors 0.1…0.5 / 2…10 all converge; these take the fewest solves).
constexpr double kInitialDampingM = 0.1;
constexpr double kMinDampingM = 1e-6;
constexpr double kMaxDampingM = 1e2;
constexpr double kDampingDown = 0.5;
constexpr double kDampingUp = 4.0;

// Flexion this close to a limit counts as at the limit [rad].
constexpr double kLimitSlackRad = 1e-12;

Eigen::Vector3d ToEigen(const Vec3& v) { return {v.x, v.y, v.z}; }

// d p_WW / d(ω_W, elbow) at the arm's pose.
Jacobian WristJacobian(const ArmIkJob& job, const HingeArm& arm) {
  const Vec3 from_shoulder = arm.p_WW - job.p_WS;
  const Vec3 from_elbow = job.rig.fore_len * arm.fore_W;
  // shoulder: ω × (wrist − shoulder) = −[wrist − shoulder]× ω
  Jacobian jacobian;
  jacobian << 0, from_shoulder.z, -from_shoulder.y, 0,  //
      -from_shoulder.z, 0, from_shoulder.x, 0,          //
      from_shoulder.y, -from_shoulder.x, 0, 0;
  // elbow: hinge axis × (wrist − elbow)
  jacobian.col(3) = ToEigen(glm::cross(arm.axis_W, from_elbow));
  return jacobian;
}

// Δq = Jᵀ (J Jᵀ + λ² I)⁻¹ e.
JointStep DampedStep(const Jacobian& jacobian, const Eigen::Vector3d& error,
                     double damping_m) {
  const Eigen::Matrix3d normal =
      jacobian * jacobian.transpose() +
      damping_m * damping_m * Eigen::Matrix3d::Identity();
  return jacobian.transpose() * normal.llt().solve(error);
}

// True when the step pushes an elbow that sits at a limit past it.
bool PushesElbowLimit(const HingeArm& arm, double elbow_step) {
  return (arm.elbow_rad <= kElbowMinRad + kLimitSlackRad && elbow_step < 0) ||
         (arm.elbow_rad >= kElbowMaxRad - kLimitSlackRad && elbow_step > 0);
}

// The arm after one damped step (not yet accepted).
HingeArm DlsTrial(const ArmIkJob& job, const HingeArm& arm, double damping_m) {
  Jacobian jacobian = WristJacobian(job, arm);
  const Eigen::Vector3d error = ToEigen(job.p_WT - arm.p_WW);
  JointStep step = DampedStep(jacobian, error, damping_m);
  // an elbow held at its limit leaves the task to the shoulder
  if (PushesElbowLimit(arm, step[3])) {
    jacobian.col(3).setZero();
    step = DampedStep(jacobian, error, damping_m);
  }
  HingeArm trial = arm;
  RotateArm(Vec3(step[0], step[1], step[2]), &trial);
  const double elbow =
      std::clamp(arm.elbow_rad + step[3], kElbowMinRad, kElbowMaxRad);
  BendElbow(elbow - arm.elbow_rad, &trial);
  trial.elbow_rad = elbow;  // exactly the clamped value
  UpdateWrist(job, &trial);
  return trial;
}

}  // namespace

ArmIkResult SolveDls(const ArmIkJob& job) {
  HingeArm arm = StartOnHinge(job);
  double damping_m = kInitialDampingM;
  int iterations = 0;
  while (iterations < job.max_iterations && arm.err_m > job.tolerance_m) {
    NudgeStraightElbow(job, &arm);
    const HingeArm trial = DlsTrial(job, arm, damping_m);
    ++iterations;
    if (trial.err_m < arm.err_m) {
      arm = trial;
      damping_m = std::max(damping_m * kDampingDown, kMinDampingM);
    } else if (damping_m >= kMaxDampingM) {
      break;  // no step helps any more
    } else {
      damping_m = std::min(damping_m * kDampingUp, kMaxDampingM);
    }
  }
  return FinishHingeArm(job, arm, iterations);
}

}  // namespace objik::ik::internal
