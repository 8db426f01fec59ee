#include "objik/sim/mujoco_character.h"

#include <gtest/gtest.h>

#include <random>

#include "objik/sim/hinge_fit.h"
#include "objik/sim/mj_math.h"
#include "objik/sim/stepper.h"
#include "sim/mujoco_fixture.h"

namespace objik::sim {
namespace {

using testing::MujocoTest;

// A chain: root (fixed) -> ball bone (rotated body frame) -> 3 hinges ->
// 1 hinge (skew axis) -> leaf with a box; motors on the hinges.
constexpr char kChain[] = R"(
<mujoco>
  <compiler angle="radian" autolimits="true"/>
  <option timestep="0.002"/>
  <worldbody>
    <body name="root" pos="0 0 1">
      <geom type="capsule" size="0.05" fromto="0 0 0 0 0 0.3" mass="5"/>
      <body name="ball_bone" pos="0 0 0.3" quat="0.9 0.1 0.3 0.2">
        <joint name="ball" type="ball" damping="1"/>
        <geom type="capsule" size="0.04" fromto="0 0 0 0.3 0 0" mass="2"/>
        <body name="hinge3" pos="0.3 0 0" quat="0.8 0 0.6 0">
          <joint name="h_x" axis="1 0 0" range="-3 3" damping="0.5"/>
          <joint name="h_y" axis="0 1 0" range="-1.5 1.5" damping="0.5"/>
          <joint name="h_z" axis="0 0 1" range="-3 3" damping="0.5"/>
          <geom type="capsule" size="0.03" fromto="0 0 0 0.25 0 0" mass="1"/>
          <body name="hinge1" pos="0.25 0 0">
            <joint name="h1" axis="0 1 1" range="-2 2" damping="0.2"/>
            <geom type="box" size="0.1 0.02 0.02" pos="0.1 0 0" mass="0.5"/>
          </body>
        </body>
      </body>
    </body>
  </worldbody>
  <actuator>
    <motor name="h_x" joint="h_x"/>
    <motor name="h_y" joint="h_y"/>
    <motor name="h_z" joint="h_z"/>
    <motor name="h1" joint="h1" gear="2"/>
  </actuator>
</mujoco>)";

ik::Quat LocalRotation(const MujocoCharacter& c, ik::BoneId bone) {
  return glm::conjugate(c.BoneRotation(c.Parent(bone))) * c.BoneRotation(bone);
}

// The parent-local rotation a bone has at the given hinge angles.
ik::Quat HingeBoneRotation(const mjModel* m, int body,
                           const std::vector<Hinge>& hinges,
                           const std::vector<double>& angles) {
  return ToQuat(m->body_quat + 4 * body) * HingeRotation(hinges, angles);
}

TEST_F(MujocoTest, CharacterMirrorsTheBodySubtree) {
  Scene& scene = Load(kChain);
  MujocoCharacter character(&scene, "root");
  ASSERT_EQ(character.BoneCount(), 4);
  EXPECT_EQ(character.BoneName(character.RootBone()), "root");
  EXPECT_EQ(character.ChildCount(0), 1);
  EXPECT_EQ(character.BoneName(character.Child(0, 0)), "ball_bone");
  EXPECT_EQ(character.Parent(0), ik::kNoBone);
  EXPECT_EQ(character.Parent(3), 2);
  EXPECT_EQ(character.ChildCount(3), 0);
  EXPECT_NEAR(character.BoneLength(0), 0.3, 1e-12);
  EXPECT_NEAR(character.BoneLength(2), 0.25, 1e-12);
  // leaf: the box reaches 0.2 m along the direction from its parent
  EXPECT_NEAR(character.BoneLength(3), 0.2, 1e-12);
}

TEST_F(MujocoTest, SingleHingeBonesReportTheirAxis) {
  Scene& scene = Load(kChain);
  MujocoCharacter character(&scene, "root");
  ik::Vec3 axis;
  ASSERT_TRUE(character.BoneHingeAxis(3, &axis));
  EXPECT_NEAR(glm::length(axis - glm::normalize(ik::Vec3(0, 1, 1))), 0, 1e-12);
  EXPECT_FALSE(character.BoneHingeAxis(2, &axis));  // three hinges
  EXPECT_FALSE(character.BoneHingeAxis(1, &axis));  // ball
}

// The hinge-chain hint: body_quat, the axes in order, ranges about qpos0;
// the rotation it describes is the one the joints give the bone.
TEST_F(MujocoTest, HingeBonesDescribeTheirChain) {
  Scene& scene = Load(kChain);
  MujocoCharacter character(&scene, "root");
  ik::HingeChain chain;
  EXPECT_FALSE(character.BoneHinges(1, &chain));  // ball
  EXPECT_FALSE(character.BoneHinges(0, &chain));  // no joint
  ASSERT_TRUE(character.BoneHinges(2, &chain));
  ASSERT_EQ(chain.count, 3);
  EXPECT_NEAR(glm::length(chain.axis[0] - ik::Vec3(1, 0, 0)), 0, 1e-12);
  EXPECT_NEAR(glm::length(chain.axis[1] - ik::Vec3(0, 1, 0)), 0, 1e-12);
  EXPECT_NEAR(glm::length(chain.axis[2] - ik::Vec3(0, 0, 1)), 0, 1e-12);
  EXPECT_DOUBLE_EQ(chain.lower_rad[1], -1.5);
  EXPECT_DOUBLE_EQ(chain.upper_rad[1], 1.5);
  const double angles[3] = {0.4, -0.7, 1.1};
  const mjModel* m = scene.model();
  for (int k = 0; k < 3; ++k) {
    const int joint = m->body_jntadr[character.BodyOf(2)] + k;
    scene.data()->qpos[m->jnt_qposadr[joint]] = angles[k];
  }
  scene.InvalidatePoses();
  ik::Quat R = chain.R_P_zero;
  for (int k = 0; k < 3; ++k) R = R * glm::angleAxis(angles[k], chain.axis[k]);
  EXPECT_LT(RotationAngle(LocalRotation(character, 2), R), 1e-9);
  ASSERT_TRUE(character.BoneHinges(3, &chain));
  EXPECT_EQ(chain.count, 1);
}

TEST_F(MujocoTest, BallJointRoundTripIsExact) {
  Scene& scene = Load(kChain);
  MujocoCharacter character(&scene, "root");
  std::mt19937 rng(3);
  std::normal_distribution<double> n(0, 1);
  for (int trial = 0; trial < 50; ++trial) {
    ik::Quat target = glm::normalize(ik::Quat(n(rng), n(rng), n(rng), n(rng)));
    character.SetBone(1, {}, target, ik::BoneFlag::kArm, ik::Arm::kRight);
    EXPECT_LT(RotationAngle(LocalRotation(character, 1), target), 1e-9);
  }
}

TEST_F(MujocoTest, HingeGroupRoundTripIsExactWithinRange) {
  Scene& scene = Load(kChain);
  MujocoCharacter character(&scene, "root");
  const BoneJoints joints =
      BoneJoints::ForBody(scene.model(), character.BodyOf(2), scene.path());
  ASSERT_EQ(joints.kind, JointKind::kHinges);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> angle(-1.3, 1.3);
  for (int trial = 0; trial < 50; ++trial) {
    std::vector<double> truth = {angle(rng), angle(rng), angle(rng)};
    ik::Quat target = HingeBoneRotation(scene.model(), character.BodyOf(2),
                                        joints.hinges, truth);
    character.SetBone(2, {}, target, ik::BoneFlag::kArm, ik::Arm::kRight);
    EXPECT_LT(RotationAngle(LocalRotation(character, 2), target), 1e-9);
  }
}

// Solve skips the refit only when nothing it depends on changed: the same
// values as a fresh BoneJoints computes, in every case.
TEST_F(MujocoTest, HingeSolveSkipsOnlyAnUnchangedFit) {
  Scene& scene = Load(kChain);
  MujocoCharacter character(&scene, "root");
  const mjModel* m = scene.model();
  const int body = character.BodyOf(2);
  const BoneJoints joints = BoneJoints::ForBody(m, body, scene.path());
  // beyond the range, so the fit is not exact and depends on the start
  const ik::Quat far = HingeBoneRotation(m, body, joints.hinges, {2.9, 2, -3});
  const ik::Quat near = HingeBoneRotation(m, body, joints.hinges, {0.3, 0, 0});
  std::vector<double> qpos(m->qpos0, m->qpos0 + m->nq);
  auto fresh = [&](const ik::Quat& target, std::vector<double> from) {
    BoneJoints::ForBody(m, body, scene.path())
        .Solve(m, body, {}, target, from.data());
    return from;
  };
  for (const ik::Quat* target : {&far, &far, &near, &near, &far}) {
    const std::vector<double> expected = fresh(*target, qpos);
    joints.Solve(m, body, {}, *target, qpos.data());
    EXPECT_EQ(qpos, expected);
  }
  // the joints moved by someone else: refitted from there
  qpos[m->jnt_qposadr[joints.first_joint]] += 0.5;
  const std::vector<double> expected = fresh(far, qpos);
  joints.Solve(m, body, {}, far, qpos.data());
  EXPECT_EQ(qpos, expected);
}

TEST_F(MujocoTest, SingleHingeTakesTheDocumentedBestFit) {
  Scene& scene = Load(kChain);
  MujocoCharacter character(&scene, "root");
  const int body = character.BodyOf(3);
  const BoneJoints joints = BoneJoints::ForBody(scene.model(), body, "x");
  // a target the hinge cannot reach exactly: 0.8 rad about it, then a swing
  ik::Quat target =
      HingeBoneRotation(scene.model(), body, joints.hinges, {0.8}) *
      glm::angleAxis(0.2, ik::Vec3(1, 0, 0));
  character.SetBone(3, {}, target, ik::BoneFlag::kHand, ik::Arm::kRight);
  const double q =
      scene.data()->qpos[scene.model()->jnt_qposadr[scene.JointId("h1")]];
  const ik::Quat R_BJ =
      glm::conjugate(ToQuat(scene.model()->body_quat + 4 * body)) * target;
  EXPECT_NEAR(q, FitHinges(joints.hinges, R_BJ, {0}).angles[0], 1e-12);
  EXPECT_NEAR(q, 0.8, 0.05);
}

TEST_F(MujocoTest, HingeTargetsOutsideTheRangeAreClamped) {
  Scene& scene = Load(kChain);
  MujocoCharacter character(&scene, "root");
  const int body = character.BodyOf(3);
  const BoneJoints joints = BoneJoints::ForBody(scene.model(), body, "x");
  character.SetBone(
      3, {}, HingeBoneRotation(scene.model(), body, joints.hinges, {2.8}),
      ik::BoneFlag::kHand, ik::Arm::kRight);
  EXPECT_NEAR(
      scene.data()->qpos[scene.model()->jnt_qposadr[scene.JointId("h1")]], 2.0,
      1e-12);
}

TEST_F(MujocoTest, UnsupportedJointMixIsASceneErrorNamingTheBody) {
  Scene& scene = Load(R"(
<mujoco><worldbody><body name="r"><geom size="0.1"/>
  <body name="bad" pos="0 0 0.2"><joint axis="1 0 0"/><joint type="slide"/>
    <geom size="0.1"/></body></body></worldbody></mujoco>)");
  try {
    MujocoCharacter character(&scene, "r");
    FAIL() << "expected SceneError";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("body 'bad'"), std::string::npos)
        << e.what();
  }
}

// Holds a pose in dynamic mode: the IK sends the same bones every frame.
TEST_F(MujocoTest, DynamicModeHoldsAPoseAtTheTipWithinAMillimetre) {
  Scene& scene = Load(kChain);
  MujocoCharacter character(&scene, "root");
  const int body2 = character.BodyOf(2);
  const BoneJoints joints = BoneJoints::ForBody(scene.model(), body2, "x");
  const ik::Quat pose2 =
      HingeBoneRotation(scene.model(), body2, joints.hinges, {0.6, -0.4, 0.9});
  const ik::Quat pose1 = glm::angleAxis(0.5, glm::normalize(ik::Vec3(1, 1, 0)));
  auto send = [&](double) {
    character.SetBone(1, {}, pose1, ik::BoneFlag::kArm, ik::Arm::kRight);
    character.SetBone(2, {}, pose2, ik::BoneFlag::kArm, ik::Arm::kRight);
  };
  // the tip position the pose has kinematically
  send(0);
  const ik::Vec3 expected = character.BonePosition(3);

  scene.Reset();
  MujocoCharacter dynamic(&scene, "root");
  dynamic.SetMode(DriveMode::kDynamic);
  Stepper stepper(&scene);
  stepper.AddCharacter(&dynamic);
  stepper.SetIkUpdate([&](double) {
    dynamic.SetBone(1, {}, pose1, ik::BoneFlag::kArm, ik::Arm::kRight);
    dynamic.SetBone(2, {}, pose2, ik::BoneFlag::kArm, ik::Arm::kRight);
  });
  while (stepper.time() < 1.0) stepper.Step();
  EXPECT_LT(glm::length(dynamic.BonePosition(3) - expected), 1e-3);
  // and it got there through the motors, not by writing qpos
  EXPECT_NE(scene.data()->ctrl[scene.ActuatorId("h_y")], 0.0);
}

TEST_F(MujocoTest, KinematicOverridesFadeBackToTheAnimation) {
  Scene& scene = Load(kChain);
  MujocoCharacter character(&scene, "root");
  character.SetBlendOut(0.1);
  Stepper stepper(&scene);
  stepper.AddCharacter(&character);
  bool send = true;
  const ik::Quat pose = glm::angleAxis(0.7, ik::Vec3(0, 0, 1));
  stepper.SetIkUpdate([&](double) {
    if (send)
      character.SetBone(1, {}, pose, ik::BoneFlag::kArm, ik::Arm::kRight);
  });
  for (int i = 0; i < 10; ++i) stepper.Step();
  EXPECT_LT(RotationAngle(LocalRotation(character, 1), pose), 1e-9);
  send = false;
  stepper.Step();
  const double partly = RotationAngle(LocalRotation(character, 1), pose);
  EXPECT_GT(partly, 0.0);
  for (int i = 0; i < 60; ++i) stepper.Step();
  // back at the animation (the rest pose): identity joint rotation
  const ik::Quat rest =
      ToQuat(scene.model()->body_quat + 4 * character.BodyOf(1));
  EXPECT_LT(RotationAngle(LocalRotation(character, 1), rest), 1e-9);
}

// After a reset the character starts from its reset pose: the first
// dynamic step does not drive the joints back to the pose the IK sent
// before (each trial of an experiment resets the world).
TEST_F(MujocoTest, AResetForgetsTheOverrides) {
  Scene& scene = Load(kChain);
  MujocoCharacter character(&scene, "root");
  character.SetMode(DriveMode::kDynamic);
  Stepper stepper(&scene);
  stepper.AddCharacter(&character);
  const ik::Quat pose = glm::angleAxis(0.7, ik::Vec3(0, 0, 1));
  stepper.SetIkUpdate([&](double) {
    character.SetBone(1, {}, pose, ik::BoneFlag::kArm, ik::Arm::kRight);
  });
  while (stepper.time() < 0.3) stepper.Step();
  scene.Reset();
  character.Reset();
  stepper.SetIkUpdate(nullptr);
  const mjModel* m = scene.model();
  for (int i = 0; i < m->nq; ++i) {
    EXPECT_EQ(character.target_pose()[i], m->qpos0[i]) << "qpos " << i;
  }
  const ik::Vec3 tip = character.BonePosition(3);
  stepper.Step();
  // held at rest by the drive (gravity's sag within one step only)
  EXPECT_LT(glm::length(character.BonePosition(3) - tip), 1e-4);
}

}  // namespace
}  // namespace objik::sim
