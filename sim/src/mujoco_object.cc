#include "objik/sim/mujoco_object.h"

#include "objik/ik/rotation.h"
#include "objik/sim/errors.h"
#include "objik/sim/mj_math.h"

namespace objik::sim {

MujocoObject::MujocoObject(Scene* scene, const std::string& body)
    : scene_(scene), body_(scene->BodyId(body)), name_(body) {
  primitives_ = GripPrimitives(*scene, body_);
  const mjModel* m = scene->model();
  if (m->body_jntnum[body_] == 1 &&
      m->jnt_type[m->body_jntadr[body_]] == mjJNT_FREE) {
    free_qpos_ = m->jnt_qposadr[m->body_jntadr[body_]];
    free_dof_ = m->jnt_dofadr[m->body_jntadr[body_]];
  }
}

std::vector<std::unique_ptr<MujocoObject>> MujocoObject::FindAll(Scene* scene) {
  const mjModel* m = scene->model();
  std::vector<bool> has_grip(m->nbody, false);
  for (int site = 0; site < m->nsite; ++site) {
    if (scene->SiteName(site).rfind("grip", 0) == 0) {
      has_grip[m->site_bodyid[site]] = true;
    }
  }
  std::vector<std::unique_ptr<MujocoObject>> objects;
  for (int body = 1; body < m->nbody; ++body) {
    if (!has_grip[body]) continue;
    objects.push_back(
        std::make_unique<MujocoObject>(scene, scene->BodyName(body)));
  }
  return objects;
}

ik::Vec3 MujocoObject::Position() const {
  scene_->RefreshPoses();
  return ToVec3(scene_->data()->xpos + 3 * body_);
}

ik::Quat MujocoObject::Rotation() const {
  scene_->RefreshPoses();
  return ToQuat(scene_->data()->xquat + 4 * body_);
}

void MujocoObject::SetPosition(const ik::Vec3& p_WO) {
  if (!is_free()) return;
  p_WO_ = p_WO;
  placed_since_step_ = carried_;
  FromVec3(p_WO, scene_->data()->qpos + free_qpos_);
  scene_->InvalidatePoses();
}

void MujocoObject::SetRotation(const ik::Quat& R_WO) {
  if (!is_free()) return;
  R_WO_ = glm::normalize(R_WO);
  placed_since_step_ = carried_;
  FromQuat(R_WO_, scene_->data()->qpos + free_qpos_ + 3);
  scene_->InvalidatePoses();
}

void MujocoObject::SetCollisions(bool on) {
  mjModel* m = scene_->model();
  const int first = m->body_geomadr[body_];
  const int count = m->body_geomnum[body_];
  if (!on) {
    saved_contype_.assign(m->geom_contype + first,
                          m->geom_contype + first + count);
    saved_conaffinity_.assign(m->geom_conaffinity + first,
                              m->geom_conaffinity + first + count);
  }
  for (int i = 0; i < count; ++i) {
    m->geom_contype[first + i] = on ? saved_contype_[i] : 0;
    m->geom_conaffinity[first + i] = on ? saved_conaffinity_[i] : 0;
  }
}

void MujocoObject::IKStartCarrying() {
  if (!is_free() || carried_) return;
  const mjtNum* qpos = scene_->data()->qpos + free_qpos_;
  p_WO_ = p_prev_ = ToVec3(qpos);
  R_WO_ = R_prev_ = ToQuat(qpos + 3);
  v_W_ = w_W_ = ik::Vec3(0.0);
  placed_since_step_ = false;
  carried_ = true;
  SetCollisions(false);
  Pin();
}

void MujocoObject::IKStopCarrying() {
  if (!carried_) return;
  // placed again since the last step began (a release between steps): the
  // velocity of that last placement, not of the step before
  if (placed_since_step_ && dt_ > 0) CarriedVelocity();
  carried_ = false;
  SetCollisions(true);
  Pin();  // leaves with the carried velocity
}

void MujocoObject::Pin() {
  mjData* d = scene_->data();
  FromVec3(p_WO_, d->qpos + free_qpos_);
  FromQuat(R_WO_, d->qpos + free_qpos_ + 3);
  // free joint: linear velocity in the world frame, angular in the body frame
  FromVec3(v_W_, d->qvel + free_dof_);
  FromVec3(glm::conjugate(R_WO_) * w_W_, d->qvel + free_dof_ + 3);
  scene_->InvalidatePoses();
}

void MujocoObject::CarriedVelocity() {
  v_W_ = (p_WO_ - p_prev_) / dt_;
  w_W_ = ik::RotationVector(R_WO_ * glm::conjugate(R_prev_)) / dt_;
}

void MujocoObject::PrepareStep(double dt) {
  if (!carried_) return;
  dt_ = dt;
  CarriedVelocity();
  placed_since_step_ = false;
  p_prev_ = p_WO_;
  R_prev_ = R_WO_;
  Pin();
}

void MujocoObject::FinishStep() {
  if (carried_) Pin();
}

}  // namespace objik::sim
