// Joint-space drive of a character: which dofs, which actuators, and the
// computed-torque tracking of the dynamic mode (SPEC §1).
#ifndef OBJIK_SIM_JOINT_CONTROLS_H_
#define OBJIK_SIM_JOINT_CONTROLS_H_

#include <mujoco/mujoco.h>

#include <vector>

namespace objik::sim {

// Bounds of the reference feed-forward taken from successive targets: a
// target that jumps (a new pose, a branch switch of the IK) would ask for
// jump/h velocity and jump/h² acceleration; beyond these the PD alone
// closes the gap. A fast human arm moves its joints at up to ~20 rad/s, but
// a hand matching a thrown object's speed (`objik run catch`, up to ~6 m/s)
// asks the shoulder and forearm twist for up to ~35 rad/s: a bound below
// that cut the feed-forward of a real motion, and the drive slowed the hand
// by ~1 m/s in the last steps before the fingers closed (issue 6). A jump
// of more than 0.1 rad in one 2 ms step is still cut. Likewise the catch's
// hand ramps up to the object's speed and re-targets as observations
// arrive: with 1500 rad/s² the acceleration feed-forward was cut there too
// (`objik run catch` with 5 mm noise at 50 Hz: success 0.214 -> 0.25 at
// 4000); the acceleration of a one-step jump beyond 4000·h² = 0.016 rad
// is still cut.
inline constexpr double kMaxFeedForwardSpeed_radps = 50;
inline constexpr double kMaxFeedForwardAccel_radps2 = 4000;

// The dofs of a body range [first_body, last_body] and their actuators.
class JointControls {
 public:
  JointControls() = default;
  // A dof is driven through the plain motor (fixed gain, no bias, no
  // dynamics) whose transmission is its joint, else through qfrc_applied.
  // Free-joint dofs (a floating root) are not driven.
  JointControls(const mjModel* m, int first_body, int last_body);

  // Copies the range's dof entries of an nv-vector.
  void CopyCharacterDofs(const double* from, double* to) const;
  // Sets the range's motors and applied forces to zero.
  void ZeroControls(mjData* d) const;
  // Tracks `target_qpos` (nq) with computed torque: desired acceleration
  //   acc = a_ref + kd·(v_ref − qvel) + kp·(target − qpos)
  // on the driven dofs, where v_ref and a_ref are the target's velocity
  // and acceleration, differentiated from the targets of the previous calls
  // (one call per physics step; bounded by kMaxFeedForward*; zero after a
  // gap in d->time such as a reset). torque = M·acc + qfrc_bias (+ joint
  // springs and the damping Euler applies implicitly, so qacc = acc
  // exactly), written to the motors (clamped to ctrlrange) or qfrc_applied.
  // Where a motor would pass its limit, the desired accelerations of its
  // body's subtree (the motor's own dof and every dof below it) are scaled
  // down together to the largest factor that keeps that motor within, the
  // smallest factor of any ancestor winning: a saturating shoulder slows
  // the whole arm along its path instead of bending it off that path, and
  // a finger pressing on a held object slows only that finger.
  // Call between mj_step1 and mj_step2. `scratch` and `acc` are nv-sized
  // work arrays.
  void TrackTarget(const mjModel* m, mjData* d, const double* target_qpos,
                   double kp, double kd, double* scratch, double* acc);
  // Forgets the target history (the next call has no feed-forward).
  void ResetFeedForward() { history_ = 0; }

 private:
  // v_ref, a_ref of the driven dofs from this step's target (history_).
  void UpdateReference(const mjModel* m, const mjData* d,
                       const double* target_qpos, double* scratch);
  // The torque of driven dof i that does not scale with its acceleration
  // (bias, damping of the velocity, joint spring).
  double FixedTorque(const mjModel* m, const mjData* d, size_t i) const;
  // Scales the desired accelerations `acc` (nv) of every subtree whose
  // root motor would pass its limit by the largest factor that keeps it
  // within (scratch = M acc on entry and on return; fixed_ filled).
  void ScaleToTorqueLimits(const mjModel* m, const mjData* d, double* acc,
                           double* scratch);

  std::vector<int> all_dofs_;       // every dof of the range
  std::vector<int> driven_dofs_;    // all but free-joint dofs
  std::vector<int> actuator_;       // per driven dof: motor id or -1
  std::vector<double> gain_;        // per driven dof: force per unit ctrl
  int first_body_ = 0;              // the range's bodies
  std::vector<double> body_scale_;  // per body of the range (work array)
  std::vector<double> fixed_;       // per driven dof: FixedTorque (work)
  // reference history
  std::vector<double> prev_target_;  // (nq) target of the previous call
  std::vector<double> ref_vel_;      // per driven dof: v_ref [rad/s]
  std::vector<double> ref_acc_;      // per driven dof: a_ref [rad/s²]
  double prev_time_ = 0;             // d->time of the previous call
  int history_ = 0;  // previous calls usable: 0, 1 (v_ref), 2 (a_ref)
};

}  // namespace objik::sim

#endif  // OBJIK_SIM_JOINT_CONTROLS_H_
