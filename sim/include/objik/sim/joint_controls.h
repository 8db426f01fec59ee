// Joint-space drive of a character: which dofs, which actuators, and the
// computed-torque tracking of the dynamic mode (SPEC §1).
#ifndef OBJIK_SIM_JOINT_CONTROLS_H_
#define OBJIK_SIM_JOINT_CONTROLS_H_

#include <mujoco/mujoco.h>

#include <vector>

namespace objik::sim {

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
  // Tracks `target_qpos` (nq): desired acceleration kp·error − kd·qvel on
  // the driven dofs, torque = M·acc + qfrc_bias (+ joint springs and the
  // damping Euler applies implicitly, so qacc = acc exactly), written
  // to the motors (clamped to ctrlrange) or qfrc_applied. Call between
  // mj_step1 and mj_step2. `scratch` and `acc` are nv-sized work arrays.
  void TrackTarget(const mjModel* m, mjData* d, const double* target_qpos,
                   double kp, double kd, double* scratch, double* acc) const;

 private:
  std::vector<int> all_dofs_;      // every dof of the range
  std::vector<int> driven_dofs_;   // all but free-joint dofs
  std::vector<int> actuator_;      // per driven dof: motor id or -1
  std::vector<double> gain_;       // per driven dof: force per unit ctrl
};

}  // namespace objik::sim

#endif  // OBJIK_SIM_JOINT_CONTROLS_H_
