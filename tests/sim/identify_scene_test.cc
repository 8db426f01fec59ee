// Skeleton identification (SPEC §3) through MujocoCharacter on real scenes:
// the project's humanoid (as is and turned), and MuJoCo's sample humanoid
// whose root is the torso.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "objik/ik/skeleton.h"
#include "objik/sim/mujoco_character.h"
#include "sim/mujoco_fixture.h"

namespace objik::sim {
namespace {

using ik::Arm;
using ik::ArmIndex;
using ik::BoneId;
using ik::Skeleton;
using ik::Vec3;
using testing::MujocoTest;
using testing::SourcePath;

constexpr char kSampleHumanoid[] =
    "/usr/share/mujoco/model/humanoid/humanoid.xml";

std::string ReadText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

std::vector<std::string> Names(const ik::Character& c,
                               const std::vector<BoneId>& bones) {
  std::vector<std::string> out;
  for (BoneId b : bones) out.push_back(c.BoneName(b));
  return out;
}

std::string NameOf(const ik::Character& c, BoneId bone) {
  return bone == ik::kNoBone ? "-" : c.BoneName(bone);
}

bool Near(const Vec3& a, const Vec3& b, double tol = 1e-9) {
  return glm::length(a - b) <= tol;
}

// The project humanoid's identification; `R_W` turns its expected axes.
void ExpectProjectHumanoid(const MujocoCharacter& c, const Skeleton& sk,
                           const ik::Quat& R_W) {
  ASSERT_TRUE(sk.ok) << sk.reason;
  EXPECT_EQ(
      Names(c, sk.spine),
      (std::vector<std::string>{"lumbar", "thorax", "chest", "neck", "head"}));
  EXPECT_EQ(NameOf(c, sk.legs_bone), "pelvis");
  EXPECT_EQ(NameOf(c, sk.arms_bone), "chest");
  for (Arm side : {Arm::kRight, Arm::kLeft}) {
    const std::string s = side == Arm::kRight ? "r_" : "l_";
    const ik::ArmBones& arm = sk.arms[ArmIndex(side)];
    EXPECT_TRUE(arm.ok);
    EXPECT_EQ(Names(c, arm.clavicles),
              std::vector<std::string>{s + "clavicle"});
    EXPECT_EQ(NameOf(c, arm.upper_arm), s + "upper_arm");
    EXPECT_EQ(NameOf(c, arm.forearm), s + "forearm");
    EXPECT_EQ(Names(c, arm.twist),
              std::vector<std::string>{s + "forearm_twist"});
    EXPECT_TRUE(arm.twist_in_series);
    EXPECT_EQ(NameOf(c, arm.hand), s + "hand");
    std::vector<std::vector<std::string>> fingers;
    for (const auto& finger : arm.fingers) fingers.push_back(Names(c, finger));
    std::vector<std::vector<std::string>> expected;
    for (const char* f : {"thumb", "index", "middle", "ring", "little"}) {
      expected.push_back({s + f + "1", s + f + "2", s + f + "3"});
    }
    EXPECT_EQ(fingers, expected);
    EXPECT_NEAR(arm.rig.upper_len, 0.3255, 1e-9);
    EXPECT_NEAR(arm.rig.fore_len, 0.2555, 1e-9);
    EXPECT_NEAR(arm.rig.hand_len, 0.189, 1e-3);
    // the elbow hinge of the scene (+ = flexion) is taken as it is
    Vec3 hinge_F;
    ASSERT_TRUE(c.BoneHingeAxis(arm.forearm, &hinge_F));
    EXPECT_TRUE(Near(arm.rig.elbow_axis_F, hinge_F));
    // the back of the hand: right -y, left +y (world, before turning)
    const Vec3 back_W = c.BoneRotation(arm.hand) * arm.rig.hand_back_H;
    const Vec3 expected_back =
        R_W * Vec3(0, side == Arm::kRight ? -1.0 : 1.0, 0);
    EXPECT_GT(glm::dot(back_W, expected_back), 0.999) << s;
    const Vec3 long_W = c.BoneRotation(arm.hand) * arm.rig.hand_long_H;
    EXPECT_GT(glm::dot(long_W, R_W * Vec3(0, 0, -1)), 0.99) << s;
  }
  EXPECT_TRUE(Near(sk.axes_rest.right, R_W * Vec3(0, -1, 0)));
  EXPECT_TRUE(Near(sk.axes_rest.up, R_W * Vec3(0, 0, 1)));
  EXPECT_TRUE(Near(sk.axes_rest.forward, R_W * Vec3(1, 0, 0)));
  EXPECT_TRUE(Near(sk.up_rest, R_W * Vec3(0, 0, 1)));
}

using IdentifyScene = MujocoTest;

TEST_F(IdentifyScene, IdentifiesTheProjectHumanoid) {
  for (const char* file : {"scenes/humanoid.xml", "scenes/humanoid_free.xml",
                           "scenes/table.xml"}) {
    SCOPED_TRACE(file);
    Scene& scene = LoadFile(file);
    MujocoCharacter character(&scene, "pelvis");
    ExpectProjectHumanoid(character, ik::IdentifySkeleton(character),
                          ik::Quat(1, 0, 0, 0));
  }
}

TEST_F(IdentifyScene, IdentifiesTheProjectHumanoidTurnedAndLyingYUp) {
  const std::vector<VirtualFile> files = {
      {"humanoid_common.xml",
       ReadText(SourcePath("scenes/humanoid_common.xml"))},
      {"humanoid_body.xml", ReadText(SourcePath("scenes/humanoid_body.xml"))}};
  // (euler in degrees, MuJoCo's default xyz order)
  for (const char* euler : {"0 0 135", "90 0 0", "-90 0 90", "30 -50 200"}) {
    SCOPED_TRACE(euler);
    const std::string xml = std::string(R"(
<mujoco>
  <compiler angle="degree" autolimits="true"/>
  <include file="humanoid_common.xml"/>
  <worldbody>
    <body name="pelvis" pos="1 -2 0.96" euler=")") +
                            euler + R"(" childclass="humanoid">
      <include file="humanoid_body.xml"/>
    </body>
  </worldbody>
</mujoco>)";
    Scene& scene = Load(xml, files);
    MujocoCharacter character(&scene, "pelvis");
    ExpectProjectHumanoid(character, ik::IdentifySkeleton(character),
                          character.Rotation());
  }
}

TEST_F(IdentifyScene, IdentifiesMujocosSampleHumanoidRootedAtTheTorso) {
  if (!std::filesystem::exists(kSampleHumanoid)) {
    GTEST_SKIP() << kSampleHumanoid << " is not installed (libmujoco-samples)";
  }
  Scene& scene = Load(ReadText(kSampleHumanoid));
  MujocoCharacter c(&scene, "torso");
  const Skeleton sk = ik::IdentifySkeleton(c);
  ASSERT_TRUE(sk.ok) << sk.reason;
  EXPECT_EQ(NameOf(c, sk.root), "torso");
  EXPECT_EQ(Names(c, sk.spine),
            (std::vector<std::string>{"lower_waist", "torso", "head"}));
  EXPECT_EQ(NameOf(c, sk.legs_bone), "pelvis");
  EXPECT_EQ(NameOf(c, sk.arms_bone), "torso");
  for (Arm side : {Arm::kRight, Arm::kLeft}) {
    const std::string s = side == Arm::kRight ? "right_" : "left_";
    const ik::ArmBones& arm = sk.arms[ArmIndex(side)];
    // no clavicle, no twist bones, a hand without fingers
    EXPECT_TRUE(arm.clavicles.empty());
    EXPECT_EQ(NameOf(c, arm.upper_arm), s + "upper_arm");
    EXPECT_EQ(NameOf(c, arm.forearm), s + "lower_arm");
    EXPECT_TRUE(arm.twist.empty());
    EXPECT_EQ(NameOf(c, arm.hand), s + "hand");
    EXPECT_TRUE(arm.fingers.empty());
    EXPECT_NEAR(arm.rig.upper_len, 0.18 * std::sqrt(3.0), 1e-9);
    EXPECT_NEAR(arm.rig.fore_len, 0.18 * std::sqrt(3.0), 1e-9);
    // its elbows are bent forward in the rest pose: that is the flexion
    EXPECT_GT(arm.rig.elbow_rest_rad, 1.5);
  }
  EXPECT_TRUE(Near(sk.axes_rest.right, {0, -1, 0}));
  EXPECT_TRUE(Near(sk.axes_rest.up, {0, 0, 1}));
  EXPECT_TRUE(Near(sk.axes_rest.forward, {1, 0, 0}));
}

}  // namespace
}  // namespace objik::sim
