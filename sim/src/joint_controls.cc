#include "objik/sim/joint_controls.h"

#include <algorithm>

namespace objik::sim {
namespace {

// The plain motor acting on `joint`, or -1.
int MotorOf(const mjModel* m, int joint) {
  for (int a = 0; a < m->nu; ++a) {
    const bool plain = m->actuator_trntype[a] == mjTRN_JOINT &&
                       m->actuator_gaintype[a] == mjGAIN_FIXED &&
                       m->actuator_biastype[a] == mjBIAS_NONE &&
                       m->actuator_dyntype[a] == mjDYN_NONE;
    if (plain && m->actuator_trnid[2 * a] == joint) return a;
  }
  return -1;
}

}  // namespace

JointControls::JointControls(const mjModel* m, int first_body, int last_body) {
  for (int j = 0; j < m->njnt; ++j) {
    const int body = m->jnt_bodyid[j];
    if (body < first_body || body > last_body) continue;
    const int type = m->jnt_type[j];
    const int ndof = type == mjJNT_FREE ? 6 : (type == mjJNT_BALL ? 3 : 1);
    const int motor = ndof == 1 ? MotorOf(m, j) : -1;
    for (int k = 0; k < ndof; ++k) {
      const int dof = m->jnt_dofadr[j] + k;
      all_dofs_.push_back(dof);
      if (type == mjJNT_FREE) continue;
      driven_dofs_.push_back(dof);
      actuator_.push_back(motor);
      gain_.push_back(motor < 0 ? 1.0
                                : m->actuator_gainprm[mjNGAIN * motor] *
                                      m->actuator_gear[6 * motor]);
    }
  }
}

void JointControls::CopyCharacterDofs(const double* from, double* to) const {
  for (int dof : all_dofs_) to[dof] = from[dof];
}

void JointControls::ZeroControls(mjData* d) const {
  for (size_t i = 0; i < driven_dofs_.size(); ++i) {
    d->qfrc_applied[driven_dofs_[i]] = 0;
    if (actuator_[i] >= 0) d->ctrl[actuator_[i]] = 0;
  }
}

void JointControls::TrackTarget(const mjModel* m, mjData* d,
                                const double* target_qpos, double kp,
                                double kd, double* scratch,
                                double* acc) const {
  // joint-space error, then the desired acceleration of every driven dof
  mj_differentiatePos(m, scratch, 1.0, d->qpos, target_qpos);
  std::fill(acc, acc + m->nv, 0.0);
  for (int dof : driven_dofs_) acc[dof] = kp * scratch[dof] - kd * d->qvel[dof];
  // torque = M acc + bias (gravity, Coriolis) + what the passive forces take
  // away; Euler treats joint damping D implicitly, (M + hD) qacc = f, so the
  // damping terms are h D acc + D qvel
  mj_mulM(m, d, scratch, acc);
  const double h = m->opt.timestep;
  for (size_t i = 0; i < driven_dofs_.size(); ++i) {
    const int dof = driven_dofs_[i];
    const int joint = m->dof_jntid[dof];
    const double damping = m->dof_damping[dof];
    double torque = scratch[dof] + d->qfrc_bias[dof] +
                    damping * (h * acc[dof] + d->qvel[dof]);
    if (m->jnt_type[joint] == mjJNT_HINGE || m->jnt_type[joint] == mjJNT_SLIDE) {
      const int adr = m->jnt_qposadr[joint];
      torque += m->jnt_stiffness[joint] * (d->qpos[adr] - m->qpos_spring[adr]);
    }
    const int motor = actuator_[i];
    if (motor < 0) {
      d->qfrc_applied[dof] = torque;
      continue;
    }
    double ctrl = torque / gain_[i];
    if (m->actuator_ctrllimited[motor]) {
      ctrl = std::clamp(ctrl, m->actuator_ctrlrange[2 * motor],
                        m->actuator_ctrlrange[2 * motor + 1]);
    }
    d->ctrl[motor] = ctrl;
    d->qfrc_applied[dof] = 0;
  }
}

}  // namespace objik::sim
