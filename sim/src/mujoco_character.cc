#include "objik/sim/mujoco_character.h"

#include <algorithm>
#include <cmath>

#include "objik/sim/bone_length.h"
#include "objik/sim/errors.h"
#include "objik/sim/mj_math.h"

namespace objik::sim {

MujocoCharacter::MujocoCharacter(Scene* scene, const std::string& root_body)
    : scene_(scene) {
  const mjModel* m = scene->model();
  const int root = scene->BodyId(root_body);
  if (root == 0) {
    throw SceneError("scene '" + scene->path() +
                     "': the world body cannot be a character root");
  }
  bone_of_body_.assign(m->nbody, ik::kNoBone);
  // model order is depth first, so a subtree is one run of ids from its root
  for (int body = root; body < m->nbody; ++body) {
    if (body != root && bone_of_body_[m->body_parentid[body]] == ik::kNoBone) {
      break;
    }
    Bone bone;
    bone.body = body;
    bone.parent =
        body == root ? ik::kNoBone : bone_of_body_[m->body_parentid[body]];
    bone.joints = BoneJoints::ForBody(m, body, scene->path());
    bone_of_body_[body] = static_cast<ik::BoneId>(bones_.size());
    if (bone.parent != ik::kNoBone) {
      bones_[bone.parent].children.push_back(bone_of_body_[body]);
    }
    bones_.push_back(std::move(bone));
  }
  for (Bone& bone : bones_) bone.length = BodyBoneLength(m, bone.body);
  Reset();
  scratch_.assign(m->nv, 0.0);
  torque_.assign(m->nv, 0.0);
  controls_ = JointControls(m, bones_.front().body, bones_.back().body);
}

std::string MujocoCharacter::BoneName(ik::BoneId bone) const {
  return scene_->BodyName(bones_[bone].body);
}

void MujocoCharacter::RefreshIfDirty() const { scene_->RefreshPoses(); }

ik::Vec3 MujocoCharacter::BonePosition(ik::BoneId bone) const {
  RefreshIfDirty();
  return ToVec3(scene_->data()->xpos + 3 * bones_[bone].body);
}

ik::Quat MujocoCharacter::BoneRotation(ik::BoneId bone) const {
  RefreshIfDirty();
  return ToQuat(scene_->data()->xquat + 4 * bones_[bone].body);
}

double MujocoCharacter::BoneLength(ik::BoneId bone) const {
  return bones_[bone].length;
}

int MujocoCharacter::ChildCount(ik::BoneId bone) const {
  return static_cast<int>(bones_[bone].children.size());
}

ik::BoneId MujocoCharacter::Child(ik::BoneId bone, int index) const {
  return bones_[bone].children[index];
}

ik::BoneId MujocoCharacter::Parent(ik::BoneId bone) const {
  return bones_[bone].parent;
}

bool MujocoCharacter::BoneHingeAxis(ik::BoneId bone, ik::Vec3* axis_B) const {
  if (bone < 0 || bone >= BoneCount()) return false;
  const BoneJoints& joints = bones_[bone].joints;
  if (joints.kind != JointKind::kHinges || joints.hinges.size() != 1) {
    return false;
  }
  *axis_B = joints.hinges[0].axis;
  return true;
}

bool MujocoCharacter::BoneHinges(ik::BoneId bone, ik::HingeChain* chain) const {
  if (bone < 0 || bone >= BoneCount()) return false;
  const BoneJoints& joints = bones_[bone].joints;
  if (joints.kind != JointKind::kHinges || joints.hinges.empty() ||
      joints.hinges.size() > ik::kMaxBoneHinges) {
    return false;
  }
  *chain = ik::HingeChain{};
  chain->count = static_cast<int>(joints.hinges.size());
  chain->R_P_zero = glm::normalize(
      ToQuat(scene_->model()->body_quat + 4 * bones_[bone].body));
  for (int k = 0; k < chain->count; ++k) {
    const Hinge& hinge = joints.hinges[k];
    chain->axis[k] = hinge.axis;
    chain->lower_rad[k] = hinge.lower;
    chain->upper_rad[k] = hinge.upper;
  }
  return true;
}

ik::BoneId MujocoCharacter::BoneOfBody(int body) const {
  if (body < 0 || body >= static_cast<int>(bone_of_body_.size())) {
    return ik::kNoBone;
  }
  return bone_of_body_[body];
}

void MujocoCharacter::SetBone(ik::BoneId bone_id, const ik::Vec3& translation_P,
                              const ik::Quat& rotation_P, ik::BoneFlag,
                              ik::Arm) {
  if (bone_id < 0 || bone_id >= BoneCount()) return;
  Bone& bone = bones_[bone_id];
  const mjModel* m = scene_->model();
  // continue from what the joints are driven to now (continuity of the fit)
  if (bone.override_weight == 0) {
    bone.joints.Copy(m, target_.data(), override_.data());
  }
  bone.joints.Solve(m, bone.body, translation_P, rotation_P, override_.data());
  bone.override_weight = 1;
  bone.joints.Copy(m, override_.data(), target_.data());
  if (mode_ == DriveMode::kKinematic) {
    bone.joints.Copy(m, override_.data(), scene_->data()->qpos);
    scene_->InvalidatePoses();
  }
}

void MujocoCharacter::ResetAnimationPose() {
  const mjModel* m = scene_->model();
  for (const Bone& bone : bones_)
    bone.joints.Copy(m, m->qpos0, animation_.data());
}

void MujocoCharacter::Reset() {
  const mjModel* m = scene_->model();
  for (Bone& bone : bones_) bone.override_weight = 0;
  animation_.assign(m->qpos0, m->qpos0 + m->nq);
  override_ = animation_;
  target_ = animation_;
  const mjData* d = scene_->data();
  previous_target_.assign(d->qpos, d->qpos + m->nq);
}

void MujocoCharacter::ComposeTarget() {
  const mjModel* m = scene_->model();
  for (const Bone& bone : bones_) {
    if (bone.override_weight <= 0) {
      bone.joints.Copy(m, animation_.data(), target_.data());
    } else {
      bone.joints.Blend(m, animation_.data(), override_.data(),
                        bone.override_weight, target_.data());
    }
  }
}

void MujocoCharacter::WriteTargetToQpos() {
  const mjModel* m = scene_->model();
  for (const Bone& bone : bones_) {
    bone.joints.Copy(m, target_.data(), scene_->data()->qpos);
  }
  scene_->InvalidatePoses();
}

void MujocoCharacter::BeginIkFrame(double dt) {
  // every override fades as though the IK sent nothing this frame; SetBone
  // puts a sent bone back at weight 1, so what the IK reads (the hand a
  // carried object is placed in) is the pose this frame ends with
  for (Bone& bone : bones_) {
    if (bone.override_weight <= 0) continue;
    const double fade = blend_out_s_ > 0 ? dt / blend_out_s_ : 1.0;
    bone.override_weight = std::max(0.0, bone.override_weight - fade);
  }
  ComposeTarget();
  if (mode_ == DriveMode::kKinematic) WriteTargetToQpos();
}

void MujocoCharacter::EndIkFrame() {
  ComposeTarget();
  if (mode_ == DriveMode::kKinematic) WriteTargetToQpos();
}

void MujocoCharacter::PrepareStep(double dt) {
  ComposeTarget();
  const mjModel* m = scene_->model();
  mjData* d = scene_->data();
  if (mode_ == DriveMode::kKinematic) {
    // joints move along the target path, with its velocity for contacts
    mj_differentiatePos(m, scratch_.data(), dt, previous_target_.data(),
                        target_.data());
    controls_.CopyCharacterDofs(scratch_.data(), d->qvel);
    controls_.ZeroControls(d);
    WriteTargetToQpos();
  }
  previous_target_ = target_;
}

void MujocoCharacter::ComputeControls() {
  if (mode_ != DriveMode::kDynamic) return;
  const double omega = 2 * M_PI * gains_.frequency_hz;
  controls_.TrackTarget(scene_->model(), scene_->data(), target_.data(),
                        omega * omega, 2 * gains_.damping_ratio * omega,
                        scratch_.data(), torque_.data());
}

void MujocoCharacter::FinishStep() {
  if (mode_ == DriveMode::kKinematic) WriteTargetToQpos();
}

}  // namespace objik::sim
