#include "objik/sim/joint_controls.h"

#include <algorithm>
#include <cmath>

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

JointControls::JointControls(const mjModel* m, int first_body, int last_body)
    : first_body_(first_body),
      body_scale_(std::max(last_body - first_body + 1, 0), 1.0) {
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
  ref_vel_.assign(driven_dofs_.size(), 0.0);
  ref_acc_.assign(driven_dofs_.size(), 0.0);
  fixed_.assign(driven_dofs_.size(), 0.0);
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

void JointControls::UpdateReference(const mjModel* m, const mjData* d,
                                    const double* target_qpos,
                                    double* scratch) {
  const double h = m->opt.timestep;
  // one call per step: anything else (a reset, a first call) starts over
  if (history_ > 0 && std::abs(d->time - prev_time_ - h) > 1e-6 * h) {
    history_ = 0;
  }
  if (history_ == 0) {
    std::fill(ref_vel_.begin(), ref_vel_.end(), 0.0);
    std::fill(ref_acc_.begin(), ref_acc_.end(), 0.0);
  } else {
    mj_differentiatePos(m, scratch, h, prev_target_.data(), target_qpos);
    for (size_t i = 0; i < driven_dofs_.size(); ++i) {
      const double v =
          std::clamp(scratch[driven_dofs_[i]], -kMaxFeedForwardSpeed_radps,
                     kMaxFeedForwardSpeed_radps);
      ref_acc_[i] = history_ < 2 ? 0.0
                                 : std::clamp((v - ref_vel_[i]) / h,
                                              -kMaxFeedForwardAccel_radps2,
                                              kMaxFeedForwardAccel_radps2);
      ref_vel_[i] = v;
    }
  }
  prev_target_.assign(target_qpos, target_qpos + m->nq);
  prev_time_ = d->time;
  history_ = std::min(history_ + 1, 2);
}

double JointControls::FixedTorque(const mjModel* m, const mjData* d,
                                  size_t i) const {
  const int dof = driven_dofs_[i];
  const int joint = m->dof_jntid[dof];
  double torque = d->qfrc_bias[dof] + m->dof_damping[dof] * d->qvel[dof];
  if (m->jnt_type[joint] == mjJNT_HINGE || m->jnt_type[joint] == mjJNT_SLIDE) {
    const int adr = m->jnt_qposadr[joint];
    torque += m->jnt_stiffness[joint] * (d->qpos[adr] - m->qpos_spring[adr]);
  }
  return torque;
}

void JointControls::ScaleToTorqueLimits(const mjModel* m, const mjData* d,
                                        double* acc, double* scratch) {
  const double h = m->opt.timestep;
  std::fill(body_scale_.begin(), body_scale_.end(), 1.0);
  bool scaled = false;
  for (size_t i = 0; i < driven_dofs_.size(); ++i) {
    const int motor = actuator_[i];
    if (motor < 0 || !m->actuator_ctrllimited[motor]) continue;
    const int dof = driven_dofs_[i];
    // torque = fixed + s · scaled; the largest s in [0, 1] within limits
    const double fixed = fixed_[i];
    const double scaled_part =
        scratch[dof] + m->dof_damping[dof] * h * acc[dof];
    const double lo = gain_[i] * m->actuator_ctrlrange[2 * motor];
    const double hi = gain_[i] * m->actuator_ctrlrange[2 * motor + 1];
    if (!(fixed >= std::min(lo, hi) && fixed <= std::max(lo, hi))) continue;
    const double total = fixed + scaled_part;
    double s = 1;
    if (total > std::max(lo, hi)) s = (std::max(lo, hi) - fixed) / scaled_part;
    if (total < std::min(lo, hi)) s = (std::min(lo, hi) - fixed) / scaled_part;
    if (s >= 1) continue;
    double& b = body_scale_[m->dof_bodyid[dof] - first_body_];
    b = std::min(b, std::max(s, 0.0));
    scaled = true;
  }
  if (!scaled) return;
  // bodies come after their parents: a subtree takes its root's factor
  for (size_t k = 0; k < body_scale_.size(); ++k) {
    const int parent = m->body_parentid[first_body_ + static_cast<int>(k)];
    if (parent >= first_body_ && parent < first_body_ + static_cast<int>(k)) {
      body_scale_[k] =
          std::min(body_scale_[k], body_scale_[parent - first_body_]);
    }
  }
  for (int dof : driven_dofs_) {
    acc[dof] *= body_scale_[m->dof_bodyid[dof] - first_body_];
  }
  mj_mulM(m, d, scratch, acc);
}

void JointControls::TrackTarget(const mjModel* m, mjData* d,
                                const double* target_qpos, double kp, double kd,
                                double* scratch, double* acc) {
  UpdateReference(m, d, target_qpos, scratch);
  // joint-space error, then the desired acceleration of every driven dof
  mj_differentiatePos(m, scratch, 1.0, d->qpos, target_qpos);
  std::fill(acc, acc + m->nv, 0.0);
  for (size_t i = 0; i < driven_dofs_.size(); ++i) {
    const int dof = driven_dofs_[i];
    acc[dof] =
        ref_acc_[i] + kd * (ref_vel_[i] - d->qvel[dof]) + kp * scratch[dof];
  }
  // torque = M acc + bias (gravity, Coriolis) + what the passive forces take
  // away; Euler treats joint damping D implicitly, (M + hD) qacc = f, so the
  // damping terms are h D acc + D qvel
  mj_mulM(m, d, scratch, acc);
  for (size_t i = 0; i < driven_dofs_.size(); ++i) {
    fixed_[i] = FixedTorque(m, d, i);
  }
  ScaleToTorqueLimits(m, d, acc, scratch);
  const double h = m->opt.timestep;
  for (size_t i = 0; i < driven_dofs_.size(); ++i) {
    const int dof = driven_dofs_[i];
    const double torque =
        scratch[dof] + m->dof_damping[dof] * h * acc[dof] + fixed_[i];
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
