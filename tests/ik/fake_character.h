// A test rig builder implementing objik::ik::Character (header-only, so any
// tests/ik/*_test.cc can include it): bones with parent-local offsets and
// rotations, world poses by forward kinematics, lengths as MujocoCharacter
// computes them (origin to the farthest child; a leaf: `leaf_length`).
#ifndef OBJIK_TESTS_IK_FAKE_CHARACTER_H_
#define OBJIK_TESTS_IK_FAKE_CHARACTER_H_

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "objik/ik/character.h"
#include "objik/ik/types.h"

namespace objik::ik::testing {

// A character built bone by bone. Bone 0 is the root; its offset and rotation
// are the character's world pose.
class FakeCharacter final : public Character {
 public:
  // One SetBone call as received.
  struct SetBoneCall {
    BoneId bone;
    Vec3 translation_P;
    Quat rotation_P;
    BoneFlag flag;
    Arm arm;
  };

  // Adds a bone under `parent` (kNoBone: the root, only once) at `offset_P`
  // in the parent frame, rotated by `rotation_P`; returns its id. A leaf's
  // length is `leaf_length`.
  BoneId Add(const std::string& name, BoneId parent, const Vec3& offset_P,
             double leaf_length = 0.05,
             const Quat& rotation_P = Quat(1, 0, 0, 0)) {
    const BoneId id = static_cast<BoneId>(bones_.size());
    bones_.push_back({name, parent, offset_P, rotation_P, leaf_length, {}});
    if (parent != kNoBone) bones_[parent].children.push_back(id);
    return id;
  }
  // Id of a bone by name (kNoBone if none).
  BoneId Id(const std::string& name) const {
    for (size_t i = 0; i < bones_.size(); ++i) {
      if (bones_[i].name == name) return static_cast<BoneId>(i);
    }
    return kNoBone;
  }
  // Optional elbow/knuckle hinge hint for a bone (its own frame).
  void SetHinge(BoneId bone, const Vec3& axis_B) { hinges_[bone] = axis_B; }
  // Optional hinge-chain hint for a bone (Character::BoneHinges).
  void SetHingeChain(BoneId bone, const HingeChain& chain) {
    chains_[bone] = chain;
  }
  // Sets a bone's parent-local rotation (e.g. to re-pose the rig).
  void SetLocalRotation(BoneId bone, const Quat& rotation_P) {
    bones_[bone].rotation_P = rotation_P;
  }
  // Moves and turns the whole rig (the root's world pose).
  void SetRootPose(const Vec3& p_W, const Quat& R_W) {
    bones_[0].offset_P = p_W;
    bones_[0].rotation_P = R_W;
  }
  // The SetBone calls received so far.
  const std::vector<SetBoneCall>& calls() const { return calls_; }

  // Character.
  int BoneCount() const override { return static_cast<int>(bones_.size()); }
  std::string BoneName(BoneId bone) const override { return bones_[bone].name; }
  Vec3 BonePosition(BoneId bone) const override { return World(bone).first; }
  Quat BoneRotation(BoneId bone) const override { return World(bone).second; }
  double BoneLength(BoneId bone) const override {
    const Bone& b = bones_[bone];
    if (b.children.empty()) return b.leaf_length;
    double farthest = 0;
    for (BoneId child : b.children) {
      farthest = std::max(farthest, glm::length(bones_[child].offset_P));
    }
    return farthest;
  }
  Vec3 Position() const override { return BonePosition(0); }
  Quat Rotation() const override { return BoneRotation(0); }
  BoneId RootBone() const override { return 0; }
  int ChildCount(BoneId bone) const override {
    return static_cast<int>(bones_[bone].children.size());
  }
  BoneId Child(BoneId bone, int index) const override {
    return bones_[bone].children[index];
  }
  BoneId Parent(BoneId bone) const override { return bones_[bone].parent; }
  void SetBone(BoneId bone, const Vec3& translation_P, const Quat& rotation_P,
               BoneFlag flag, Arm arm) override {
    calls_.push_back({bone, translation_P, rotation_P, flag, arm});
    bones_[bone].rotation_P = rotation_P;
  }
  bool BoneHingeAxis(BoneId bone, Vec3* axis_B) const override {
    const auto it = hinges_.find(bone);
    if (it == hinges_.end()) return false;
    *axis_B = it->second;
    return true;
  }
  bool BoneHinges(BoneId bone, HingeChain* chain) const override {
    const auto it = chains_.find(bone);
    if (it == chains_.end()) return false;
    *chain = it->second;
    return true;
  }

 private:
  struct Bone {
    std::string name;
    BoneId parent;
    Vec3 offset_P;
    Quat rotation_P;
    double leaf_length;
    std::vector<BoneId> children;
  };
  // World position and rotation by forward kinematics.
  std::pair<Vec3, Quat> World(BoneId bone) const {
    const Bone& b = bones_[bone];
    if (b.parent == kNoBone) return {b.offset_P, glm::normalize(b.rotation_P)};
    const auto [p, R] = World(b.parent);
    return {p + R * b.offset_P, glm::normalize(R * b.rotation_P)};
  }

  std::vector<Bone> bones_;
  std::map<BoneId, Vec3> hinges_;
  std::map<BoneId, HingeChain> chains_;
  std::vector<SetBoneCall> calls_;
};

// What BuildHumanoidRig builds. The canonical rig stands with z up, faces
// +x (its right arm on -y), arms hanging, palms toward the thighs, thumbs
// forward, like scenes/humanoid.xml; bones on the -y side are named "neg_*",
// on the +y side "pos_*" (names carry no side: the geometry decides).
struct HumanoidRigOptions {
  // How extra forearm bones are attached.
  enum class Twist { kNone, kSeries, kParallel };
  int spine_bones = 3;  // above the hip; the last carries the arms
  int clavicles = 1;    // per arm: 0, 1 or 2
  Twist twist = Twist::kNone;
  int fingers = 5;   // 0, 2, 3 or 5 (thumb, index, middle, ring, little)
  int knuckles = 3;  // per finger, 1..4
  bool legs = true;
  bool toes = false;   // each foot carries a toe bone ahead of the ankle
  int tail_bones = 0;  // a tail on the hip
  bool root_at_torso = false;  // the arms bone is the root, the hip hangs below
  bool mirror_x = false;       // mirrored: faces -x, its right arm is on +y
  double elbow_bend_rad = 0;   // rest-pose elbow flexion (forearm forward)
  double arm_abduction_rad = 0;  // arms raised sideways (pi / 2: T-pose)
  bool scramble_frames = false;  // bone frames not aligned with the body
  Quat R_W{1, 0, 0, 0};          // world rotation of the canonical frame
  Vec3 p_W{0, 0, 1};             // world position of the hip
};

// The canonical rotation of the arm on side `sy` (-1: -y) raised sideways.
inline Quat ArmTurn(const HumanoidRigOptions& o, int sy) {
  return glm::angleAxis(sy * o.arm_abduction_rad, Vec3(1, 0, 0));
}

// Builds a humanoid test rig (see HumanoidRigOptions).
class HumanoidRigBuilder {
 public:
  explicit HumanoidRigBuilder(const HumanoidRigOptions& o) : o_(o) {}

  // Builds the rig into `rig` (which must be empty).
  void Build(FakeCharacter* rig) {
    rig_ = rig;
    const int n = o_.spine_bones;
    std::vector<Vec3> spine;
    for (int i = 0; i < n; ++i) spine.push_back({0, 0, 0.08 + 0.12 * i});
    const Vec3 chest = spine.back();
    BoneId arms_bone = kNoBone, hip = kNoBone;
    if (!o_.root_at_torso) {
      hip = Joint("hip", kNoBone, {0, 0, 0});
      BoneId parent = hip;
      for (int i = 0; i < n; ++i) {
        parent = Joint("spine" + std::to_string(i), parent, spine[i]);
      }
      arms_bone = parent;
    } else {
      arms_bone = Joint("spine" + std::to_string(n - 1), kNoBone, chest);
    }
    const BoneId neck = Joint("neck", arms_bone, chest + Vec3(0, 0, 0.18));
    Joint("head", neck, chest + Vec3(0, 0, 0.29), 0.18);
    Arm(arms_bone, chest, -1);
    Arm(arms_bone, chest, +1);
    if (o_.root_at_torso) {
      BoneId parent = arms_bone;
      for (int i = n - 2; i >= 0; --i) {
        parent = Joint("spine" + std::to_string(i), parent, spine[i]);
      }
      hip = Joint("hip", parent, {0, 0, 0});
    }
    if (o_.legs) {
      Leg(hip, -1);
      Leg(hip, +1);
    }
    BoneId parent = hip;
    for (int i = 0; i < o_.tail_bones; ++i) {
      parent = Joint("tail" + std::to_string(i), parent,
                     {-0.1 - 0.1 * i, 0, -0.02 - 0.04 * i}, 0.1);
    }
  }

 private:
  // Adds a bone at canonical position `c` (its frame: R_W, or scrambled).
  BoneId Joint(const std::string& name, BoneId parent, Vec3 c,
               double leaf_length = 0.05) {
    if (o_.mirror_x) c.x = -c.x;
    const Quat R = glm::normalize(o_.R_W * Scramble(rig_->BoneCount()));
    canonical_.push_back(c);
    world_rot_.push_back(R);
    if (parent == kNoBone) {
      return rig_->Add(name, kNoBone, o_.p_W + o_.R_W * c, leaf_length, R);
    }
    const Quat R_P = world_rot_[parent];
    const Vec3 offset =
        glm::conjugate(R_P) * (o_.R_W * (c - canonical_[parent]));
    return rig_->Add(name, parent, offset, leaf_length,
                     glm::conjugate(R_P) * R);
  }
  Quat Scramble(int i) const {
    if (!o_.scramble_frames) return Quat(1, 0, 0, 0);
    const Vec3 axis = glm::normalize(
        Vec3(std::sin(1.3 * i + 0.2), std::cos(0.7 * i + 1.1), 0.5));
    return glm::angleAxis(0.4 + 0.9 * i, axis);
  }
  static std::string Side(int sy) { return sy < 0 ? "neg_" : "pos_"; }

  void Arm(BoneId arms_bone, const Vec3& chest, int sy) {
    const std::string s = Side(sy);
    const Vec3 start = chest + Vec3(0.04, sy * 0.035, 0.135);
    const Vec3 shoulder = chest + Vec3(0, sy * 0.2, 0.1515);
    BoneId parent = arms_bone;
    if (o_.clavicles >= 1) parent = Joint(s + "clavicle1", parent, start);
    if (o_.clavicles >= 2) {
      parent =
          Joint(s + "clavicle2", parent, start + Vec3(-0.01, sy * 0.05, 0.005));
    }
    const BoneId upper = Joint(s + "upper_arm", parent, shoulder);
    // the arm raised sideways about the body's x axis (T-pose: pi / 2)
    const Quat R_abd = ArmTurn(o_, sy);
    const Vec3 elbow = shoulder + R_abd * Vec3(0, 0, -0.3255);
    const double b = o_.elbow_bend_rad;
    const Vec3 fore_dir = R_abd * Vec3(std::sin(b), 0, -std::cos(b));
    const Vec3 wrist = elbow + 0.2555 * fore_dir;
    if (o_.twist == HumanoidRigOptions::Twist::kParallel) {
      Joint(s + "forearm_twist", upper, elbow + 0.12 * fore_dir, 0.1);
    }
    const BoneId fore = Joint(s + "forearm", upper, elbow);
    BoneId hand_parent = fore;
    if (o_.twist == HumanoidRigOptions::Twist::kSeries) {
      hand_parent = Joint(s + "forearm_twist", fore, wrist);
    }
    // the hand turns with the bent forearm (about the elbow axis, y)
    const Quat R_bend = glm::angleAxis(-b, Vec3(0, 1, 0));
    const BoneId hand = Joint(s + "hand", hand_parent, wrist, 0.09);
    Fingers(hand, wrist, R_abd * R_bend, sy);
  }

  void Fingers(BoneId hand, const Vec3& wrist, const Quat& R, int sy) {
    const std::string s = Side(sy);
    struct F {
      const char* name;
      Vec3 base;
      Vec3 dir;
      double len[4];
    };
    const Vec3 down(0, 0, -1);
    const F all[5] = {
        {"little", {-0.039, 0, -0.09}, down, {0.033, 0.019, 0.017, 0.01}},
        {"ring", {-0.02, 0, -0.097}, down, {0.041, 0.025, 0.019, 0.01}},
        {"middle", {0, 0, -0.1}, down, {0.044, 0.026, 0.019, 0.01}},
        {"thumb",
         {0.026, -sy * 0.01, -0.024},
         glm::normalize(Vec3(0.22, -sy * 0.22, -0.95)),
         {0.045, 0.031, 0.026, 0.01}},
        {"index", {0.021, 0, -0.097}, down, {0.042, 0.025, 0.02, 0.01}}};
    // which fingers a hand with n fingers has (thumb first outward)
    auto has = [&](const std::string& name) {
      const int n = o_.fingers;
      if (name == "thumb") return n >= 2;
      if (name == "index") return n >= 2;
      if (name == "middle") return n >= 3;
      return n >= 5;
    };
    for (const F& f : all) {
      if (!has(f.name)) continue;
      BoneId parent = hand;
      Vec3 p = wrist + R * f.base;
      for (int k = 0; k < o_.knuckles; ++k) {
        const bool leaf = k + 1 == o_.knuckles;
        parent = Joint(s + f.name + std::to_string(k + 1), parent, p,
                       leaf ? f.len[k] : 0.05);
        p += f.len[k] * (R * f.dir);
      }
    }
  }

  void Leg(BoneId hip, int sy) {
    const std::string s = Side(sy);
    const BoneId thigh = Joint(s + "thigh", hip, {0, sy * 0.085, -0.03});
    const BoneId shin = Joint(s + "shin", thigh, {0, sy * 0.085, -0.46});
    const BoneId foot = Joint(s + "foot", shin, {0, sy * 0.085, -0.89}, 0.06);
    if (o_.toes) Joint(s + "toes", foot, {0.13, sy * 0.085, -0.94}, 0.04);
  }

  HumanoidRigOptions o_;
  FakeCharacter* rig_ = nullptr;
  std::vector<Vec3> canonical_;  // per bone, canonical position
  std::vector<Quat> world_rot_;  // per bone, world frame rotation
};

// A FakeCharacter built from `options` (see HumanoidRigOptions).
inline FakeCharacter BuildHumanoidRig(const HumanoidRigOptions& options = {}) {
  FakeCharacter rig;
  HumanoidRigBuilder(options).Build(&rig);
  return rig;
}

}  // namespace objik::ik::testing

#endif  // OBJIK_TESTS_IK_FAKE_CHARACTER_H_
