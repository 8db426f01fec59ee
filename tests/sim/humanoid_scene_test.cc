// The project's humanoid and default scene (issue 2 §2) through the adapters.
#include <gtest/gtest.h>

#include <set>
#include <string>

#include "objik/sim/errors.h"
#include "objik/sim/mj_math.h"
#include "objik/sim/world.h"
#include "sim/mujoco_fixture.h"

namespace objik::sim {
namespace {

using testing::MujocoTest;
using testing::SourcePath;

constexpr double kHeight = 1.75;  // [m], Winter's table is in units of H

std::unique_ptr<World> LoadTable(DriveMode mode = DriveMode::kKinematic,
                                 const char* scene = "scenes/table.xml") {
  WorldOptions options;
  options.mode = mode;
  return World::Load(SourcePath(scene), options);
}

TEST_F(MujocoTest, TableSceneHasOneCharacterAndSixObjects) {
  auto world = LoadTable();
  ASSERT_EQ(world->characters().size(), 1u);
  EXPECT_EQ(world->characters()[0]->RootName(), "pelvis");
  std::set<std::string> names;
  for (const auto& object : world->objects()) names.insert(object->Name());
  EXPECT_EQ(names, (std::set<std::string>{"mug", "ball", "book", "crate",
                                          "card", "panel"}));
  EXPECT_EQ(world->scene().WarningCount(), 0);
  EXPECT_TRUE(world->skipped_clips().empty());
}

// A scene may set its characters' drive frequency (objik_drive_hz): the
// catch scene's arm tracks faster than the default.
TEST_F(MujocoTest, TheSceneSetsItsCharactersDriveFrequency) {
  EXPECT_DOUBLE_EQ(LoadTable()->characters()[0]->gains().frequency_hz,
                   TrackingGains{}.frequency_hz);
  auto world = LoadTable(DriveMode::kDynamic, "scenes/catch.xml");
  EXPECT_DOUBLE_EQ(world->characters()[0]->gains().frequency_hz, 15);
  // a bad value is an error naming the scene and the numeric
  std::string xml = R"(<mujoco><custom>
    <numeric name="objik_drive_hz" data="0"/></custom><worldbody>)";
  std::string close;
  for (int i = 0; i < kMinCharacterBodies; ++i) {
    xml += "<body name=\"b" + std::to_string(i) +
           "\"><joint type=\"hinge\"/><geom size=\"0.05\"/>";
    close += "</body>";
  }
  xml += close + "</worldbody></mujoco>";
  try {
    World bad(Scene::FromString(xml, "drive.xml"), WorldOptions{});
    FAIL() << "expected SceneError";
  } catch (const SceneError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("scene 'drive.xml'"), std::string::npos) << message;
    EXPECT_NE(message.find("objik_drive_hz"), std::string::npos) << message;
  }
}

TEST_F(MujocoTest, HumanoidHasWintersProportions) {
  auto world = LoadTable();
  const MujocoCharacter& c = *world->characters()[0];
  const Scene& scene = world->scene();
  auto bone = [&](const char* name) {
    return c.BoneOfBody(scene.BodyId(name));
  };
  for (const char* side : {"r_", "l_"}) {
    const std::string s = side;
    EXPECT_NEAR(c.BoneLength(bone((s + "upper_arm").c_str())), 0.186 * kHeight,
                0.005);
    EXPECT_NEAR(glm::length(c.BonePosition(bone((s + "hand").c_str())) -
                            c.BonePosition(bone((s + "forearm").c_str()))),
                0.146 * kHeight, 0.005);
    EXPECT_NEAR(c.BonePosition(bone((s + "upper_arm").c_str())).z,
                0.818 * kHeight, 0.005);
  }
}

TEST_F(MujocoTest, EveryHumanoidJointHasAnActuatorOfItsName) {
  auto world = LoadTable();
  const mjModel* m = world->scene().model();
  const MujocoCharacter& c = *world->characters()[0];
  int joints = 0;
  for (int j = 0; j < m->njnt; ++j) {
    if (c.BoneOfBody(m->jnt_bodyid[j]) == ik::kNoBone) continue;
    ++joints;
    const std::string name = world->scene().JointName(j);
    const int actuator = mj_name2id(m, mjOBJ_ACTUATOR, name.c_str());
    ASSERT_GE(actuator, 0) << name;
    EXPECT_EQ(m->actuator_trnid[2 * actuator], j) << name;
  }
  EXPECT_GT(joints, 60);
}

TEST_F(MujocoTest, RestPoseHasNoSelfContact) {
  auto world = LoadTable();
  const mjModel* m = world->scene().model();
  const mjData* d = world->scene().data();
  const MujocoCharacter& c = *world->characters()[0];
  for (int i = 0; i < d->ncon; ++i) {
    const int b1 = m->geom_bodyid[d->contact[i].geom1];
    const int b2 = m->geom_bodyid[d->contact[i].geom2];
    EXPECT_FALSE(c.BoneOfBody(b1) != ik::kNoBone &&
                 c.BoneOfBody(b2) != ik::kNoBone)
        << world->scene().BodyName(b1) << " touches "
        << world->scene().BodyName(b2);
  }
}

TEST_F(MujocoTest, ObjectsRestOnTheTable) {
  auto world = LoadTable();
  std::vector<ik::Vec3> start;
  for (const auto& object : world->objects())
    start.push_back(object->Position());
  while (world->stepper().time() < 1.0) world->stepper().Step();
  for (size_t i = 0; i < start.size(); ++i) {
    EXPECT_LT(glm::length(world->objects()[i]->Position() - start[i]), 0.005)
        << world->objects()[i]->Name();
  }
}

// Issue 2: a held pose stays within 1 mm of the target at the hand.
TEST_F(MujocoTest, DynamicHumanoidHoldsAnArmPoseWithinAMillimetre) {
  auto world = LoadTable(DriveMode::kDynamic, "scenes/humanoid.xml");
  MujocoCharacter& c = *world->characters()[0];
  const Scene& scene = world->scene();
  const ik::BoneId upper = c.BoneOfBody(scene.BodyId("r_upper_arm"));
  const ik::BoneId fore = c.BoneOfBody(scene.BodyId("r_forearm"));
  const ik::BoneId hand = c.BoneOfBody(scene.BodyId("r_hand"));
  // arm raised forward 60 degrees with the elbow bent 70 degrees, as the IK
  // would send it: parent-local rotations
  const ik::Quat rest_upper =
      ToQuat(scene.model()->body_quat + 4 * c.BodyOf(upper));
  const ik::Quat rest_fore =
      ToQuat(scene.model()->body_quat + 4 * c.BodyOf(fore));
  const ik::Quat upper_pose =
      rest_upper * glm::angleAxis(glm::radians(60.0), ik::Vec3(0, -1, 0));
  const ik::Quat fore_pose =
      rest_fore * glm::angleAxis(glm::radians(70.0), ik::Vec3(0, -1, 0));
  world->stepper().SetIkUpdate([&](double) {
    c.SetBone(upper, {}, upper_pose, ik::BoneFlag::kArm, ik::Arm::kRight);
    c.SetBone(fore, {}, fore_pose, ik::BoneFlag::kArm, ik::Arm::kRight);
  });
  while (world->stepper().time() < 1.0) world->stepper().Step();
  const ik::Vec3 held = c.BonePosition(hand);
  // the same targets, kinematically
  c.SetMode(DriveMode::kKinematic);
  world->stepper().Step();
  const ik::Vec3 target = c.BonePosition(hand);
  EXPECT_LT(glm::length(held - target), 1e-3)
      << "held " << held.x << " " << held.y << " " << held.z << " target "
      << target.x << " " << target.y << " " << target.z;
  // the arm did move: the hand is well away from its rest position
  EXPECT_GT(target.x, 0.2);
}

}  // namespace
}  // namespace objik::sim
