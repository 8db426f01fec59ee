// TrialWorld and the small helpers the IK experiments share
// (ik_experiments.h).
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "ik_experiments.h"
#include "objik/ik/arm_ik.h"
#include "objik/ik/grasp_choice.h"
#include "objik/sim/mj_math.h"

namespace objik::exp {
namespace {

constexpr double kRadToDeg = 180.0 / M_PI;
// Parked objects wait this far behind the character [m].
constexpr double kParkX = -3.0;

// Angle between two directions [deg].
double AngleDeg(const ik::Vec3& a, const ik::Vec3& b) {
  const double la = glm::length(a), lb = glm::length(b);
  if (!(la > 0) || !(lb > 0)) return std::nan("");
  return std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b)) * kRadToDeg;
}

bool Finite(const ik::Vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

}  // namespace

// ---------------------------------------------------------------------------
// TrialWorld.

TrialWorld::TrialWorld(const RunConfig& config)
    : world_(config.LoadWorld()), method_(ParseIkMethod(config.method)) {
  world_->Reset();
  // identify as the framework does (default options, rest pose)
  skeleton_ = ik::IdentifySkeleton(character());
  if (!skeleton_.ok) {
    throw std::runtime_error("scene '" + config.scene + "': character '" +
                             character().RootName() +
                             "' not identified: " + skeleton_.reason);
  }
  const mjModel* m = world_->scene().model();
  in_character_.assign(m->nbody, false);
  for (int b = 1; b < m->nbody; ++b) {
    in_character_[b] = character().BoneOfBody(b) != ik::kNoBone;
  }
  for (ik::Arm arm : {ik::Arm::kRight, ik::Arm::kLeft}) {
    const int i = ik::ArmIndex(arm);
    rigs_[i] = ik::BuildArmOutputRig(character(), skeleton_, arm);
    rest_shoulder_[i] = character().BonePosition(skeleton_.arms[i].upper_arm);
    rest_parent_[i] = character().BoneRotation(
        character().Parent(skeleton_.arms[i].upper_arm));
    // the arm: the upper arm's body and every body below it
    const int upper = character().BodyOf(skeleton_.arms[i].upper_arm);
    in_arm_[i].assign(m->nbody, false);
    for (int b = 1; b < m->nbody; ++b) {
      int a = b;
      while (a > 0 && a != upper) a = m->body_parentid[a];
      in_arm_[i][b] = a == upper;
    }
  }
  for (const auto& object : world_->objects()) {
    scene_poses_.push_back({object->Position(), object->Rotation()});
  }
  RecordRestContacts();
  ResetTrial(nullptr);
}

std::string TrialWorld::ArmWarning() const {
  // rotational DOF the IK's poses use (SPEC §6 step 5)
  constexpr int kShoulderDof = 3, kWristDof = 3;
  const mjModel* m = world_->scene().model();
  const sim::MujocoCharacter& ch = *world_->characters()[0];
  const auto name = [m](int body) {
    const char* n = mj_id2name(m, mjOBJ_BODY, body);
    return std::string(n != nullptr ? n : "?");
  };
  std::string out;
  for (ik::Arm arm : {ik::Arm::kRight, ik::Arm::kLeft}) {
    const ik::ArmBones& b = skeleton_.arms[ik::ArmIndex(arm)];
    const int upper = ch.BodyOf(b.upper_arm);
    const int forearm = ch.BodyOf(b.forearm);
    const int hand = ch.BodyOf(b.hand);
    // the wrist: every body after the forearm down to the hand
    int wrist = 0;
    for (int a = hand; a > 0 && a != forearm; a = m->body_parentid[a]) {
      wrist += m->body_dofnum[a];
    }
    const int shoulder = m->body_dofnum[upper];
    if (shoulder >= kShoulderDof && wrist >= kWristDof) continue;
    out += std::string(out.empty() ? "" : "; ") + "character '" +
           ch.RootName() + "': " + (arm == ik::Arm::kLeft ? "left" : "right") +
           " arm: shoulder '" + name(upper) + "' has " +
           std::to_string(shoulder) + " of " + std::to_string(kShoulderDof) +
           " DOF, wrist ('" + name(forearm) + "' to '" + name(hand) + "') " +
           std::to_string(wrist) + " of " + std::to_string(kWristDof) +
           " (SPEC §6); the poses the joints cannot take are best-fit, so the"
           " errors measure the rig, not the IK";
  }
  return out;
}

TrialWorld::~TrialWorld() { world_->stepper().SetIkUpdate(nullptr); }

const ScenePose& TrialWorld::scene_pose(const sim::MujocoObject* object) const {
  const auto& objects = world_->objects();
  for (size_t i = 0; i < objects.size(); ++i) {
    if (objects[i].get() == object) return scene_poses_[i];
  }
  throw std::invalid_argument("object '" + object->Name() +
                              "' is not in this world");
}

double TrialWorld::arm_length(ik::Arm arm) const {
  const ik::ArmRig& rig = skeleton_.arms[ik::ArmIndex(arm)].rig;
  return rig.upper_len + rig.fore_len;
}

ik::Vec3 TrialWorld::Shoulder(ik::Arm arm) const {
  return world_->characters()[0]->BonePosition(
      skeleton_.arms[ik::ArmIndex(arm)].upper_arm);
}

ik::Vec3 TrialWorld::Palm(ik::Arm arm) const {
  const ik::BoneId hand = skeleton_.arms[ik::ArmIndex(arm)].hand;
  const sim::MujocoCharacter& ch = *world_->characters()[0];
  return ik::PalmPoint(rigs_[ik::ArmIndex(arm)], ch.BonePosition(hand),
                       ch.BoneRotation(hand));
}

void TrialWorld::RecordRestContacts() {
  mjModel* m = world_->scene().model();
  mjData* d = world_->scene().data();
  mj_fwdPosition(m, d);
  for (int i : {0, 1}) {
    rest_pairs_[i].clear();
    for (int c = 0; c < d->ncon; ++c) {
      const int b1 = m->geom_bodyid[d->contact[c].geom1];
      const int b2 = m->geom_bodyid[d->contact[c].geom2];
      rest_pairs_[i].emplace_back(std::min(b1, b2), std::max(b1, b2));
    }
  }
}

void TrialWorld::ResetTrial(const sim::MujocoObject* keep,
                            ik::RecomputePolicy policy) {
  world_->stepper().SetIkUpdate(nullptr);
  for (const auto& object : world_->objects()) object->IKStopCarrying();
  mjModel* m = world_->scene().model();
  for (const MovedBody& moved : moved_) {
    mju_copy3(m->body_pos + 3 * moved.body, moved.pos);
    mju_copy4(m->body_quat + 4 * moved.body, moved.quat);
  }
  moved_.clear();
  for (const MutedGeom& g : muted_) {
    m->geom_contype[g.geom] = g.contype;
    m->geom_conaffinity[g.geom] = g.conaffinity;
  }
  muted_.clear();
  world_->Reset();
  framework_ = std::make_unique<ik::Framework>();
  framework_->SetIkMethod(method_);
  framework_->SetRecomputePolicy(policy);
  world_->stepper().SetIkUpdate([this](double dt) { framework_->Update(dt); });
  // everything but the trial object waits far behind the character
  int parked = 0;
  for (const auto& object : world_->objects()) {
    if (object.get() == keep || !object->is_free()) continue;
    Place(object.get(), ik::Vec3(kParkX - 0.5 * parked++, 0, 0.5),
          ik::Quat(1, 0, 0, 0));
  }
  have_elbow_[0] = have_elbow_[1] = false;
}

void TrialWorld::ClearScenery() {
  mjModel* m = world_->scene().model();
  std::vector<bool> is_object(m->nbody, false);
  for (const auto& object : world_->objects()) is_object[object->body()] = true;
  for (int g = 0; g < m->ngeom; ++g) {
    const int b = m->geom_bodyid[g];
    if (b == 0 || in_character_[b] || is_object[b]) continue;
    m->geom_contype[g] = m->geom_conaffinity[g] = 0;
  }
}

void TrialWorld::Place(sim::MujocoObject* object, const ik::Vec3& p_WO,
                       const ik::Quat& R_WO) {
  if (object->is_free()) {
    object->IKStartCarrying();
    object->SetPosition(p_WO);
    object->SetRotation(R_WO);
    return;
  }
  // a fixed or hinged body: move its frame in the parent, keeping whatever
  // its joints add (J) as it is now
  sim::Scene& scene = world_->scene();
  scene.RefreshPoses();
  mjModel* m = scene.model();
  const mjData* d = scene.data();
  const int b = object->body();
  const int parent = m->body_parentid[b];
  if (std::none_of(moved_.begin(), moved_.end(),
                   [b](const MovedBody& x) { return x.body == b; })) {
    MovedBody moved{b, {}, {}};
    mju_copy3(moved.pos, m->body_pos + 3 * b);
    mju_copy4(moved.quat, m->body_quat + 4 * b);
    moved_.push_back(moved);
    for (int g = 0; g < m->ngeom; ++g) {
      if (m->geom_bodyid[g] != b) continue;
      muted_.push_back({g, m->geom_contype[g], m->geom_conaffinity[g]});
      m->geom_contype[g] = m->geom_conaffinity[g] = 0;
    }
  }
  const ik::Vec3 p_WP = sim::ToVec3(d->xpos + 3 * parent);
  const ik::Quat R_WP = sim::ToQuat(d->xquat + 4 * parent);
  const ik::Vec3 p_PB = sim::ToVec3(m->body_pos + 3 * b);
  const ik::Quat R_PB = sim::ToQuat(m->body_quat + 4 * b);
  const ik::Quat R_WB0 = R_WP * R_PB;
  const ik::Quat R_J = glm::conjugate(R_WB0) * sim::ToQuat(d->xquat + 4 * b);
  const ik::Vec3 p_J = glm::conjugate(R_WB0) *
                       (sim::ToVec3(d->xpos + 3 * b) - p_WP - R_WP * p_PB);
  const ik::Quat R_new = glm::normalize(R_WO) * glm::conjugate(R_J);
  const ik::Quat R_PB_new = glm::normalize(glm::conjugate(R_WP) * R_new);
  const ik::Vec3 p_PB_new = glm::conjugate(R_WP) * (p_WO - R_new * p_J - p_WP);
  sim::FromVec3(p_PB_new, m->body_pos + 3 * b);
  sim::FromQuat(R_PB_new, m->body_quat + 4 * b);
  scene.InvalidatePoses();
}

void TrialWorld::PlacePrimitive(sim::MujocoObject* object, int primitive,
                                const ik::Vec3& p_WP, const ik::Quat& R_WO) {
  const ik::Primitive& p = object->Primitives()[primitive];
  Place(object, p_WP - R_WO * p.p_OP, R_WO);
}

ArmMeasure TrialWorld::Measure(int id, ik::Arm arm) const {
  ArmMeasure out;
  const ik::InteractionInfo info = framework_->Info(id);
  const ik::ArmBones& bones = skeleton_.arms[ik::ArmIndex(arm)];
  const sim::MujocoCharacter& ch = *world_->characters()[0];
  ik::ArmPose pose;
  pose.R_WU = ch.BoneRotation(bones.upper_arm);
  pose.R_WF = ch.BoneRotation(bones.forearm);
  for (const ik::ContactInfo& c : info.contacts) {
    if (c.arm != arm || !Finite(c.p_WC)) continue;
    // the hand rotation that puts the hand axes on the contact frame
    const ik::Vec3 L = bones.rig.hand_long_H, B = bones.rig.hand_back_H;
    const glm::dmat3 M_H(L, B, glm::cross(L, B));
    const glm::dmat3 M_W(c.hand_long_W, c.hand_back_W,
                         glm::cross(c.hand_long_W, c.hand_back_W));
    pose.R_WH = glm::quat_cast(M_W * glm::transpose(M_H));
    const ik::WristAngles want = ik::ComputeWristAngles(arm, bones.rig, pose);
    out.want_ext_deg = want.ext_deg;
    out.want_ulnar_deg = want.ulnar_deg;
    out.want_twist_deg = want.twist_deg;
    const ik::ArmOutputRig& output = rig(arm);
    out.want_miss_deg =
        output.wrist.ok
            ? ik::WristMissDeg(output, glm::conjugate(pose.R_WF) * pose.R_WH,
                               want.twist_deg)
            : ik::WristRangeExcessDeg(want, ik::WristRanges());
    out.valid = true;
    out.p_W_palm = c.p_W_palm;
    out.p_WC = c.p_WC;
    out.palm_err_mm = 1e3 * glm::length(c.p_W_palm - c.p_WC);
    out.wrist_err_mm = 1e3 * glm::length(c.p_WW - c.p_WT);
    out.axis_err_deg =
        std::max(AngleDeg(c.R_WH * bones.rig.hand_long_H, c.hand_long_W),
                 AngleDeg(c.R_WH * bones.rig.hand_back_H, c.hand_back_W));
  }
  pose.R_WH = ch.BoneRotation(bones.hand);
  const ik::WristAngles wrist = ik::ComputeWristAngles(arm, bones.rig, pose);
  out.wrist_ext_deg = wrist.ext_deg;
  out.wrist_ulnar_deg = wrist.ulnar_deg;
  out.comfort_dev_deg = std::hypot(wrist.ext_deg - kFunctionalExtDeg,
                                   wrist.ulnar_deg - kFunctionalUlnarDeg);
  return out;
}

int TrialWorld::SelfContacts(ik::Arm arm) {
  const int i = ik::ArmIndex(arm);
  mjModel* m = world_->scene().model();
  mjData* d = world_->scene().data();
  mj_fwdPosition(m, d);
  int count = 0;
  for (int c = 0; c < d->ncon; ++c) {
    const int b1 = m->geom_bodyid[d->contact[c].geom1];
    const int b2 = m->geom_bodyid[d->contact[c].geom2];
    if (!in_character_[b1] || !in_character_[b2]) continue;
    if (in_arm_[i][b1] == in_arm_[i][b2]) continue;
    const std::pair<int, int> pair(std::min(b1, b2), std::max(b1, b2));
    if (std::find(rest_pairs_[i].begin(), rest_pairs_[i].end(), pair) !=
        rest_pairs_[i].end()) {
      continue;
    }
    ++count;
  }
  return count;
}

double TrialWorld::WorstJointLimitDeg() const {
  const mjModel* m = world_->scene().model();
  const mjData* d = world_->scene().data();
  double worst = 0;
  for (int j = 0; j < m->njnt; ++j) {
    if (m->jnt_type[j] != mjJNT_HINGE || !m->jnt_limited[j]) continue;
    if (!in_character_[m->jnt_bodyid[j]]) continue;
    const double q = d->qpos[m->jnt_qposadr[j]];
    const double excess =
        std::max(m->jnt_range[2 * j] - q, q - m->jnt_range[2 * j + 1]);
    worst = std::max(worst, excess * kRadToDeg);
  }
  return worst;
}

double TrialWorld::FingerFlexDeg(ik::Arm arm) const {
  const mjModel* m = world_->scene().model();
  const mjData* d = world_->scene().data();
  const sim::MujocoCharacter& ch = *world_->characters()[0];
  double sum = 0;
  int count = 0;
  for (const auto& finger : skeleton_.arms[ik::ArmIndex(arm)].fingers) {
    for (ik::BoneId bone : finger) {
      const int body = ch.BodyOf(bone);
      for (int k = 0; k < m->body_jntnum[body]; ++k) {
        const int j = m->body_jntadr[body] + k;
        if (m->jnt_type[j] != mjJNT_HINGE) continue;
        sum += std::abs(d->qpos[m->jnt_qposadr[j]]) * kRadToDeg;
        ++count;
      }
    }
  }
  return count > 0 ? sum / count : 0;
}

double TrialWorld::SwivelStepDeg(ik::Arm arm) {
  const int i = ik::ArmIndex(arm);
  const ik::ArmBones& bones = skeleton_.arms[i];
  const sim::MujocoCharacter& ch = *world_->characters()[0];
  const ik::Vec3 p_WS = ch.BonePosition(bones.upper_arm);
  const ik::Vec3 p_WE = ch.BonePosition(bones.forearm);
  const ik::Vec3 axis = glm::normalize(ch.BonePosition(bones.hand) - p_WS);
  // the elbow's offset from the shoulder–wrist axis
  const ik::Vec3 e = (p_WE - p_WS) - glm::dot(p_WE - p_WS, axis) * axis;
  if (glm::length(e) < 1e-6) return 0;  // straight arm: no swivel defined
  const ik::Vec3 dir = glm::normalize(e);
  double step = 0;
  if (have_elbow_[i]) {
    const ik::Vec3 last = last_elbow_dir_[i];
    step = AngleDeg(last - glm::dot(last, axis) * axis, dir);
    if (!std::isfinite(step)) step = 0;
  }
  last_elbow_dir_[i] = dir;
  have_elbow_[i] = true;
  return step;
}

}  // namespace objik::exp
