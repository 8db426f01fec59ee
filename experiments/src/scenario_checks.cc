// Measurements of the demo scenarios (scenario_checks.h).
#include "scenario_checks.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <limits>

namespace objik::exp {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The arm bones (upper arm, forearm, twist, hand, fingers) of one arm.
std::vector<ik::BoneId> ArmBoneList(const ik::ArmBones& arm) {
  std::vector<ik::BoneId> bones = {arm.upper_arm, arm.forearm, arm.hand};
  bones.insert(bones.end(), arm.twist.begin(), arm.twist.end());
  for (const auto& finger : arm.fingers) {
    bones.insert(bones.end(), finger.begin(), finger.end());
  }
  return bones;
}

// Which arm a bone belongs to: 0 right, 1 left, -1 neither.
int ArmOfBone(const ik::Skeleton& skeleton, ik::BoneId bone) {
  for (int a = 0; a < 2; ++a) {
    const std::vector<ik::BoneId> bones = ArmBoneList(skeleton.arms[a]);
    if (std::find(bones.begin(), bones.end(), bone) != bones.end()) return a;
  }
  return -1;
}

std::string ArmPrefix(ik::Arm arm) {
  return arm == ik::Arm::kLeft ? "left " : "";
}

}  // namespace

ik::Vec3 PalmOf(const ScenarioRunner& r, int character, ik::Arm arm) {
  const ik::ArmOutputRig& rig = r.rig(character, arm);
  const ik::Character& c = *r.world().characters()[character];
  const ik::Vec3 p_WW = c.BonePosition(rig.bones.hand);
  if (rig.hand.fingers.finger_count == 0) return p_WW;
  return ik::PalmPoint(rig, p_WW, c.BoneRotation(rig.bones.hand));
}

HandAxes HandAxesOf(const ScenarioRunner& r, int character, ik::Arm arm) {
  const ik::ArmBones& bones = r.skeleton(character).arms[ik::ArmIndex(arm)];
  const ik::Quat R_WH =
      r.world().characters()[character]->BoneRotation(bones.hand);
  HandAxes axes;
  axes.long_W = R_WH * bones.rig.hand_long_H;
  axes.back_W = R_WH * bones.rig.hand_back_H;
  axes.thumb_W = ik::HandThumbAxis(arm, axes.long_W, axes.back_W);
  return axes;
}

ik::GraspResult GraspNow(const ScenarioRunner& r, int character,
                         const sim::MujocoObject& object, ik::Arm arm,
                         int primitive, int direction) {
  const ik::Skeleton& skeleton = r.skeleton(character);
  const ik::Character& c = *r.world().characters()[character];
  const ik::ArmBones& bones = skeleton.arms[ik::ArmIndex(arm)];
  ik::GraspJob job;
  const auto& primitives = object.Primitives();
  job.primitive =
      primitives[primitive < static_cast<int>(primitives.size()) ? primitive
                                                                 : 0];
  job.p_WO = object.Position();
  job.R_WO = object.Rotation();
  job.arm = arm;
  job.axes = ik::CurrentBodyAxes(skeleton, c);
  job.p_WS = c.BonePosition(bones.upper_arm);
  job.upper_len = bones.rig.upper_len;
  job.hand_len = bones.rig.hand_len;
  job.hand_thickness = bones.rig.hand_thickness;
  job.direction = direction;
  return job.Run();
}

int SelfContacts(const ScenarioRunner& r, int character, std::string* first) {
  const mjModel* m = r.model();
  const mjData* d = r.data();
  const sim::MujocoCharacter& c = *r.world().characters()[character];
  const ik::Skeleton& skeleton = r.skeleton(character);
  int count = 0;
  for (int i = 0; i < d->ncon; ++i) {
    const ik::BoneId b1 = c.BoneOfBody(m->geom_bodyid[d->contact[i].geom1]);
    const ik::BoneId b2 = c.BoneOfBody(m->geom_bodyid[d->contact[i].geom2]);
    if (b1 == ik::kNoBone || b2 == ik::kNoBone) continue;
    const int a1 = ArmOfBone(skeleton, b1);
    const int a2 = ArmOfBone(skeleton, b2);
    if ((a1 < 0 && a2 < 0) || a1 == a2) continue;
    if (first && count == 0) {
      const int body1 = m->geom_bodyid[d->contact[i].geom1];
      const int body2 = m->geom_bodyid[d->contact[i].geom2];
      *first = std::string(mj_id2name(m, mjOBJ_BODY, body1)) + "-" +
               mj_id2name(m, mjOBJ_BODY, body2);
    }
    ++count;
  }
  return count;
}

double TiltDeg(const sim::MujocoObject& object, const ik::Vec3& z0_W) {
  const ik::Vec3 z_W = object.Rotation() * ik::Vec3(0, 0, 1);
  const double cosine =
      std::clamp(glm::dot(z_W, glm::normalize(z0_W)), -1.0, 1.0);
  return glm::degrees(std::acos(cosine));
}

ik::Vec3 SitePosition(const ScenarioRunner& r, const std::string& site) {
  const int id = mj_name2id(r.model(), mjOBJ_SITE, site.c_str());
  if (id < 0) return ik::Vec3(kNaN);
  const mjtNum* p = r.data()->site_xpos + 3 * id;
  return ik::Vec3(p[0], p[1], p[2]);
}

double SiteDistance(const ScenarioRunner& r, const std::string& site,
                    const ik::Vec3& p_W) {
  return glm::length(SitePosition(r, site) - p_W);
}

GripProbe::GripProbe(std::string interaction, std::string object, ik::Arm arm,
                     int primitive, int direction, int character,
                     std::string tip_site)
    : interaction_(std::move(interaction)),
      object_(std::move(object)),
      tip_site_(std::move(tip_site)),
      arm_(arm),
      primitive_(primitive),
      direction_(direction),
      character_(character) {}

void GripProbe::Sample(const ScenarioRunner& r) {
  std::string pair;
  const int contacts = SelfContacts(r, character_, &pair);
  if (contacts > 0 && first_contact_.empty()) {
    first_contact_ = pair + " at " + std::to_string(r.time()) + " s";
  }
  self_contacts_max_ = std::max(self_contacts_max_, contacts);
  if (ended_) return;
  const int id = r.InteractionId(interaction_);
  if (id_ >= 0 && id != id_) {
    ended_ = true;  // released (or replaced): stop following
    return;
  }
  if (id < 0) return;
  id_ = id;
  const sim::MujocoObject* object = r.FindObject(object_);
  const ik::Vec3 palm = tip_site_.empty() ? PalmOf(r, character_, arm_)
                                          : SitePosition(r, tip_site_);
  const ik::Vec3 p_WO = object->Position();
  const ik::Quat R_WO = object->Rotation();
  if (!grabbed_) {
    if (!r.framework().HasGrabbed(id)) return;
    grabbed_ = true;
    grab_s_ = r.time();
    const ik::GraspResult grasp =
        GraspNow(r, character_, *object, arm_, primitive_, direction_);
    const ik::Vec3& contact = tip_site_.empty() ? grasp.p_WC : grasp.p_WI;
    palm_err_mm_ = 1e3 * glm::length(palm - contact);
    p_OH_ = glm::conjugate(R_WO) * (palm - p_WO);
    return;
  }
  const ik::Vec3 glued = p_WO + R_WO * p_OH_;
  drift_mm_max_ = std::max(drift_mm_max_, 1e3 * glm::length(palm - glued));
}

void GripProbe::Report(ScenarioResult* result, const std::string& prefix,
                       double palm_tol_mm, double drift_tol_mm) const {
  result->Set(prefix + "grabbed", grabbed_ ? 1 : 0);
  result->Set(prefix + "grab_s", grabbed_ ? grab_s_ : kNaN);
  const std::string point = tip_site_.empty() ? "palm" : "tip";
  result->Set(prefix + point + "_err_mm", grabbed_ ? palm_err_mm_ : kNaN);
  result->Set(prefix + "drift_mm_max", grabbed_ ? drift_mm_max_ : kNaN);
  const std::string who = ArmPrefix(arm_) + "hand";
  result->Require(grabbed_, who + " never closed on " + object_);
  if (!grabbed_) return;
  result->Require(palm_err_mm_ <= palm_tol_mm,
                  who + " " + point + " " + std::to_string(palm_err_mm_) +
                      " mm from the contact point");
  result->Require(drift_mm_max_ <= drift_tol_mm,
                  who + " drifted " + std::to_string(drift_mm_max_) +
                      " mm off the glued contact");
}

void RequireNoSelfContact(const GripProbe& probe, ScenarioResult* result) {
  result->Set("self_contacts_max", probe.self_contacts_max());
  result->Require(probe.self_contacts_max() == 0,
                  "arm touched the body (" +
                      std::to_string(probe.self_contacts_max()) +
                      " contacts; first " + probe.first_self_contact() + ")");
}

}  // namespace objik::exp
