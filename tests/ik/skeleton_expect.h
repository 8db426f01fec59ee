// Expectations shared by the skeleton identification tests: what
// IdentifySkeleton must find on a rig built by BuildHumanoidRig.
#ifndef OBJIK_TESTS_IK_SKELETON_EXPECT_H_
#define OBJIK_TESTS_IK_SKELETON_EXPECT_H_

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>
#include <string>
#include <vector>

#include "ik/fake_character.h"
#include "objik/ik/skeleton.h"

namespace objik::ik::testing {

// Names of bones.
inline std::vector<std::string> Names(const Character& c,
                                      const std::vector<BoneId>& bones) {
  std::vector<std::string> out;
  for (BoneId b : bones) out.push_back(b == kNoBone ? "-" : c.BoneName(b));
  return out;
}

// Name of one bone ("-" for none).
inline std::string NameOf(const Character& c, BoneId bone) {
  return bone == kNoBone ? "-" : c.BoneName(bone);
}

// Vectors equal within `tol`.
inline ::testing::AssertionResult Near(const Vec3& a, const Vec3& b,
                                       double tol = 1e-9) {
  if (glm::length(a - b) <= tol) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure()
         << "(" << a.x << ", " << a.y << ", " << a.z << ") vs (" << b.x << ", "
         << b.y << ", " << b.z << ")";
}

// The world direction of the canonical vector `v` for a rig built with `o`.
inline Vec3 World(const HumanoidRigOptions& o, Vec3 v) {
  if (o.mirror_x) v.x = -v.x;
  return o.R_W * v;
}

// The arm bone names a rig built with `o` has on the side `prefix`.
inline void ExpectArmNames(const Character& c, const ArmBones& arm,
                           const HumanoidRigOptions& o,
                           const std::string& prefix) {
  std::vector<std::string> clavicles;
  for (int i = 1; i <= o.clavicles; ++i) {
    clavicles.push_back(prefix + "clavicle" + std::to_string(i));
  }
  EXPECT_EQ(Names(c, arm.clavicles), clavicles);
  EXPECT_EQ(NameOf(c, arm.upper_arm), prefix + "upper_arm");
  EXPECT_EQ(NameOf(c, arm.forearm), prefix + "forearm");
  EXPECT_EQ(NameOf(c, arm.hand), prefix + "hand");
  std::vector<std::string> twist;
  if (o.twist != HumanoidRigOptions::Twist::kNone) {
    twist.push_back(prefix + "forearm_twist");
  }
  EXPECT_EQ(Names(c, arm.twist), twist);
  EXPECT_EQ(arm.twist_in_series, o.twist == HumanoidRigOptions::Twist::kSeries);
  const std::vector<std::string> all = {"thumb", "index", "middle", "ring",
                                        "little"};
  std::vector<std::vector<std::string>> fingers;
  for (int f = 0; f < o.fingers; ++f) {
    std::vector<std::string> knuckles;
    for (int k = 1; k <= std::min(3, o.knuckles); ++k) {
      knuckles.push_back(prefix + all[f] + std::to_string(k));
    }
    fingers.push_back(knuckles);
  }
  std::vector<std::vector<std::string>> found;
  for (const auto& finger : arm.fingers) found.push_back(Names(c, finger));
  EXPECT_EQ(found, fingers);
}

// The rest-pose rig of one arm: directions in the bones' frames map back to
// the canonical world directions; flexion moves the forearm forward; the back
// of the hand points outward (away from the body's mid-plane; up for arms
// raised sideways with the palms down).
inline void ExpectArmRig(const Character& c, const ArmBones& arm, Arm side,
                         const HumanoidRigOptions& o, const BodyAxes& axes) {
  const ArmRig& rig = arm.rig;
  const Quat R_WU = c.BoneRotation(arm.upper_arm);
  const Quat R_WF = c.BoneRotation(arm.forearm);
  const Quat R_WH = c.BoneRotation(arm.hand);
  const double b = o.elbow_bend_rad;
  // canonical side of this arm, and its sideways raise
  const int sy = (side == Arm::kRight) == o.mirror_x ? 1 : -1;
  const Quat R_abd = ArmTurn(o, sy);
  const Vec3 fore_dir = World(o, R_abd * Vec3(std::sin(b), 0, -std::cos(b)));
  EXPECT_TRUE(Near(R_WU * rig.upper_dir_U, World(o, R_abd * Vec3(0, 0, -1))));
  EXPECT_TRUE(Near(R_WF * rig.fore_dir_F, fore_dir));
  EXPECT_NEAR(rig.upper_len, 0.3255, 1e-9);
  EXPECT_NEAR(rig.fore_len, 0.2555, 1e-9);
  EXPECT_NEAR(rig.elbow_rest_rad, b, 1e-9);
  const Quat R_UF = glm::conjugate(R_WU) * R_WF;
  EXPECT_NEAR(std::abs(glm::dot(R_UF, rig.R_UF_rest)), 1.0, 1e-9);
  const Quat R_FH = glm::conjugate(R_WF) * R_WH;
  EXPECT_NEAR(std::abs(glm::dot(R_FH, rig.R_FH_rest)), 1.0, 1e-9);
  // positive rotation about the elbow axis flexes: the forearm moves forward
  const Vec3 elbow_W = R_WF * rig.elbow_axis_F;
  EXPECT_NEAR(glm::length(elbow_W), 1.0, 1e-9);
  EXPECT_NEAR(glm::dot(elbow_W, fore_dir), 0.0, 1e-9);
  EXPECT_GT(glm::dot(glm::cross(elbow_W, fore_dir), axes.forward), 0.5);
  // hand axes: unit, orthogonal, back outward, long along the fingers
  const Vec3 long_W = R_WH * rig.hand_long_H;
  const Vec3 back_W = R_WH * rig.hand_back_H;
  EXPECT_NEAR(glm::length(long_W), 1.0, 1e-9);
  EXPECT_NEAR(glm::length(back_W), 1.0, 1e-9);
  EXPECT_NEAR(glm::dot(long_W, back_W), 0.0, 1e-9);
  EXPECT_GT(glm::dot(long_W, fore_dir), 0.95);
  const Vec3 outward = World(o, R_abd * Vec3(0, sy, 0));  // T-pose: up
  // a 2-finger hand has only the (palmar) thumb base for the radial line
  const double min_cos = o.fingers == 2 ? 0.85 : 0.999;
  EXPECT_GT(glm::dot(back_W, outward), min_cos) << "side " << ArmIndex(side);
  EXPECT_GT(rig.hand_thickness, 0.0);
}

// Everything IdentifySkeleton must find on a rig built with `o`.
inline void ExpectHumanoid(const FakeCharacter& c, const Skeleton& sk,
                           const HumanoidRigOptions& o) {
  ASSERT_TRUE(sk.ok) << sk.reason;
  EXPECT_EQ(sk.reason, "");
  EXPECT_EQ(sk.root, c.RootBone());
  std::vector<std::string> spine;
  if (!o.legs && !o.root_at_torso) spine.push_back("hip");
  for (int i = 0; i < o.spine_bones; ++i) {
    spine.push_back("spine" + std::to_string(i));
  }
  spine.push_back("neck");
  spine.push_back("head");
  EXPECT_EQ(Names(c, sk.spine), spine);
  EXPECT_EQ(NameOf(c, sk.legs_bone), o.legs ? "hip" : "-");
  EXPECT_EQ(NameOf(c, sk.arms_bone),
            "spine" + std::to_string(o.spine_bones - 1));
  const std::string right = o.mirror_x ? "pos_" : "neg_";
  const std::string left = o.mirror_x ? "neg_" : "pos_";
  ExpectArmNames(c, sk.arms[ArmIndex(Arm::kRight)], o, right);
  ExpectArmNames(c, sk.arms[ArmIndex(Arm::kLeft)], o, left);
  // body axes: right on the side named `right`, up the spine, forward ahead
  const BodyAxes& axes = sk.axes_rest;
  EXPECT_TRUE(Near(axes.right, World(o, {0, o.mirror_x ? 1.0 : -1.0, 0})));
  EXPECT_TRUE(Near(axes.up, World(o, {0, 0, 1})));
  EXPECT_TRUE(Near(axes.forward, World(o, {1, 0, 0})));
  EXPECT_TRUE(Near(sk.up_rest, axes.up));
  EXPECT_TRUE(Near(c.Rotation() * sk.up_in_character, sk.up_rest));
  const BodyAxes now = CurrentBodyAxes(sk, c);
  EXPECT_TRUE(Near(now.right, axes.right));
  EXPECT_TRUE(Near(now.up, axes.up));
  EXPECT_TRUE(Near(now.forward, axes.forward));
  for (Arm side : {Arm::kRight, Arm::kLeft}) {
    const ArmBones& arm = sk.arms[ArmIndex(side)];
    EXPECT_TRUE(arm.ok) << arm.reason;
    ExpectArmRig(c, arm, side, o, axes);
  }
}

}  // namespace objik::ik::testing

#endif  // OBJIK_TESTS_IK_SKELETON_EXPECT_H_
