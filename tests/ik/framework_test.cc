// Framework: actions, transitions, refusals and out-of-reach (SPEC §2).
#include "objik/ik/framework.h"

#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>
#include <limits>
#include <vector>

#include "fake_character.h"
#include "framework_test_util.h"
#include "objik/ik/rotation.h"

namespace objik::ik {
namespace {

using testing::Ball;
using testing::BuildHumanoidRig;
using testing::FakeCharacter;
using testing::FakeObject;
using testing::HumanoidRigOptions;
using testing::kDt;
using testing::RunFor;

TEST(Framework, GrabClosesOnTheBallAndBecomesHold) {
  FakeCharacter rig = BuildHumanoidRig();
  FakeObject ball = Ball();
  Framework fw;
  const int id = fw.NewInteraction(&rig, &ball);
  ASSERT_GE(id, 0) << fw.RefusalReason(id);
  EXPECT_TRUE(fw.IsInReach(&rig, &ball, Arm::kRight));
  double t = 0;
  while (!fw.HasGrabbed(id) && t < 2) {
    fw.Update(kDt);
    t += kDt;
  }
  EXPECT_NEAR(t, 0.6, 2 * kDt);
  EXPECT_EQ(fw.Info(id).action, Action::kHold);
  // the palm lies on the sphere's surface
  EXPECT_NEAR(glm::length(fw.HandPosition(id) - ball.Position()), 0.04, 1e-6);
}

TEST(Framework, HoldFollowsTheMovingObjectAndNeverMovesTheOtherArm) {
  FakeCharacter rig = BuildHumanoidRig();
  FakeObject ball = Ball();
  Framework fw;
  const int id = fw.NewInteraction(&rig, &ball);
  RunFor(&fw, 0.7);
  ASSERT_TRUE(fw.HasGrabbed(id));
  const Vec3 palm_in_ball = fw.HandPosition(id) - ball.Position();
  ball.SetPosition(ball.Position() + Vec3(0.03, 0.02, 0.04));
  fw.Update(kDt);
  EXPECT_LT(glm::length(fw.HandPosition(id) - ball.Position() - palm_in_ball),
            1e-6);
  for (const auto& call : rig.calls()) EXPECT_EQ(call.arm, Arm::kRight);
}

TEST(Framework, RefusesWithAReason) {
  Framework fw;
  FakeCharacter rig = BuildHumanoidRig();
  FakeCharacter blob;
  blob.Add("root", kNoBone, {0, 0, 1});
  FakeObject ball = Ball();
  FakeObject bare({0.3, 0, 1});
  FakeObject nan_ball = Ball({std::nan(""), 0, 1});
  const int a = fw.NewInteraction(&blob, &ball);
  const int b = fw.NewInteraction(&rig, &bare);
  const int c = fw.NewInteraction(&rig, &nan_ball);
  const int d = fw.NewInteraction(nullptr, &ball);
  for (int id : {a, b, c, d}) {
    EXPECT_LT(id, 0);
    EXPECT_FALSE(fw.RefusalReason(id).empty());
  }
  EXPECT_NE(fw.RefusalReason(a), fw.RefusalReason(b));
  // dead ids: every call answers without effect
  EXPECT_FALSE(fw.HasGrabbed(42));
  EXPECT_FALSE(fw.SetAction(42, Action::kHold));
  EXPECT_FALSE(fw.TerminateInteraction(a));
  EXPECT_TRUE(std::isnan(fw.HandPosition(-1).x));
}

TEST(Framework, InvalidPrimitiveIndexFallsBackToTheFirst) {
  FakeCharacter rig = BuildHumanoidRig();
  FakeObject ball = Ball();
  Framework fw;
  const int id =
      fw.NewInteraction(&rig, &ball, 0.6, Arm::kRight, Action::kGrab, 7);
  EXPECT_GE(id, 0);
}

TEST(Framework, BadPoseInTheLoopIsReportedThenEndsTheInteraction) {
  FakeCharacter rig = BuildHumanoidRig();
  FakeObject ball = Ball();
  Framework fw;
  std::vector<std::string> log;
  fw.SetLogSink([&](LogLevel, const std::string& m) { log.push_back(m); });
  const int id = fw.NewInteraction(&rig, &ball);
  fw.Update(kDt);
  ball.SetPosition(Vec3(std::numeric_limits<double>::quiet_NaN()));
  fw.Update(kDt);
  EXPECT_TRUE(fw.Info(id).alive);
  EXPECT_FALSE(fw.Info(id).last_error.empty());
  RunFor(&fw, kMaxBadFrames * kDt);
  EXPECT_FALSE(fw.Info(id).alive);
  ASSERT_FALSE(log.empty());
  // the level leads the text
  EXPECT_EQ(log.front().rfind("[warning] ", 0), 0u) << log.front();
  EXPECT_EQ(log.back().rfind("[error] ", 0), 0u) << log.back();
}

TEST(Framework, InfoGivesTheContactAndThePalmOnIt) {
  FakeCharacter rig = BuildHumanoidRig();
  FakeObject ball = Ball();
  Framework fw;
  const int id = fw.NewInteraction(&rig, &ball);
  RunFor(&fw, 0.7);
  const InteractionInfo info = fw.Info(id);
  ASSERT_EQ(info.contacts.size(), 1u);
  const ContactInfo& k = info.contacts[0];
  EXPECT_EQ(k.arm, Arm::kRight);
  EXPECT_NEAR(glm::length(k.p_WC - ball.Position()), 0.04, 1e-9);
  EXPECT_LT(k.palm_error_m, 1e-6);
  EXPECT_LT(glm::length(k.p_W_palm - fw.HandPosition(id)), 1e-12);
  EXPECT_LT(k.axis_error_deg, 1e-4);
  EXPECT_NEAR(glm::length(k.hand_long_W), 1, 1e-12);
  EXPECT_NEAR(glm::dot(k.hand_long_W, k.hand_back_W), 0, 1e-9);
  EXPECT_LT(glm::length(k.p_WT - k.p_WW), 1e-6);  // the wrist on its target
}

TEST(Framework, OutOfReachStretchesWithOpenFingersAndClosesWhenBack) {
  FakeCharacter rig = BuildHumanoidRig();
  FakeObject ball = Ball({0.9, -0.25, 1.3});
  Framework fw;
  EXPECT_FALSE(fw.IsInReach(&rig, &ball, Arm::kRight));
  const int id = fw.NewInteraction(&rig, &ball);
  ASSERT_GE(id, 0);
  RunFor(&fw, 1.0);
  EXPECT_FALSE(fw.HasGrabbed(id));
  EXPECT_FALSE(fw.Info(id).reached);
  // stretched toward the ball: the wrist an arm's length from the shoulder
  const Skeleton sk = IdentifySkeleton(BuildHumanoidRig());
  const ArmBones& arm = sk.arms[0];
  const double reach =
      glm::length(rig.BonePosition(arm.hand) - rig.BonePosition(arm.upper_arm));
  EXPECT_NEAR(reach, arm.rig.upper_len + arm.rig.fore_len, 1e-6);
  ball.SetPosition({0.33, -0.25, 1.2});
  RunFor(&fw, 0.4);
  EXPECT_TRUE(fw.HasGrabbed(id));
}

TEST(Framework, HeldObjectPulledOutOfReachOpensTheFingers) {
  FakeCharacter rig = BuildHumanoidRig();
  FakeObject ball = Ball();
  Framework fw;
  const int id = fw.NewInteraction(&rig, &ball);
  RunFor(&fw, 0.7);
  const Skeleton sk = IdentifySkeleton(BuildHumanoidRig());
  const BoneId knuckle = sk.arms[0].fingers[1][1];
  const Quat closed = rig.BoneRotation(knuckle);
  ball.SetPosition({1.2, -0.25, 1.3});
  RunFor(&fw, 0.3);
  EXPECT_FALSE(fw.Info(id).reached);
  const double opened =
      RotationAngle(closed, rig.BoneRotation(knuckle)) * 180 / M_PI;
  EXPECT_GT(opened, 1.0);
  EXPECT_TRUE(fw.HasGrabbed(id));  // latched (thesis: stays true)
}

TEST(Framework, CarryPlacesTheObjectOnTheAnimatedHand) {
  FakeCharacter rig = BuildHumanoidRig();
  FakeObject ball = Ball();
  Framework fw;
  const int id = fw.NewInteraction(&rig, &ball);
  RunFor(&fw, 0.7);
  ASSERT_TRUE(fw.SetAction(id, Action::kCarry));
  EXPECT_EQ(ball.starts, 1);
  const size_t before = rig.calls().size();
  // the host animation moves the arm: the ball follows the palm
  const Skeleton sk = IdentifySkeleton(BuildHumanoidRig());
  const BoneId upper = sk.arms[0].upper_arm;
  for (int i = 0; i < 10; ++i) {
    rig.SetLocalRotation(upper, glm::angleAxis(-0.05 * i, Vec3(0, 1, 0)) *
                                    rig.calls()[0].rotation_P);
    fw.Update(kDt);
    EXPECT_NEAR(glm::length(fw.HandPosition(id) - ball.Position()), 0.04, 1e-9);
  }
  for (size_t i = before; i < rig.calls().size(); ++i) {
    EXPECT_EQ(rig.calls()[i].flag, BoneFlag::kFingers);
  }
  ASSERT_TRUE(fw.TerminateInteraction(id));
  EXPECT_EQ(ball.stops, 1);
  const size_t after = rig.calls().size();
  fw.Update(kDt);
  EXPECT_EQ(rig.calls().size(), after);  // no more bones after release
}

TEST(Framework, MostRecentCarryPlacesTheObject) {
  FakeCharacter rig = BuildHumanoidRig();
  FakeObject ball = Ball({0.35, 0.0, 1.2});
  Framework fw;
  const int r =
      fw.NewInteraction(&rig, &ball, 0.6, Arm::kRight, Action::kCarry);
  const int l = fw.NewInteraction(&rig, &ball, 0.6, Arm::kLeft, Action::kCarry);
  ASSERT_GE(r, 0);
  ASSERT_GE(l, 0);
  fw.Update(kDt);
  EXPECT_FALSE(fw.Info(r).places_object);
  EXPECT_TRUE(fw.Info(l).places_object);
  EXPECT_EQ(ball.starts, 1);
  fw.TerminateInteraction(l);
  EXPECT_TRUE(fw.Info(r).places_object);
  EXPECT_EQ(ball.stops, 0);
  fw.TerminateInteraction(r);
  EXPECT_EQ(ball.stops, 1);
}

TEST(Framework, CarrySteadyTurnsTheObjectOnlyAboutTheUpAxis) {
  FakeCharacter rig = BuildHumanoidRig();
  FakeObject ball = Ball();
  Framework fw;
  const int id = fw.NewInteraction(&rig, &ball);
  RunFor(&fw, 0.7);
  const Quat R0 = ball.Rotation();
  ASSERT_TRUE(fw.SetAction(id, Action::kCarrySteady));
  const Skeleton sk = IdentifySkeleton(BuildHumanoidRig());
  const BoneId fore = sk.arms[0].forearm;
  const Quat rest = rig.calls()[1].rotation_P;
  for (int i = 1; i <= 10; ++i) {
    rig.SetLocalRotation(
        fore, glm::angleAxis(0.04 * i, glm::normalize(Vec3(1, 1, 1))) * rest);
    fw.Update(kDt);
    const Vec3 up(0, 0, 1);
    EXPECT_LT(glm::length(ball.Rotation() * glm::conjugate(R0) * up - up),
              1e-9);
    EXPECT_NEAR(glm::length(fw.HandPosition(id) - ball.Position()), 0.04, 1e-9);
  }
}

TEST(Framework, CarryAsIsKeepsTheObjectRelativeToTheBody) {
  FakeCharacter rig = BuildHumanoidRig();
  FakeObject ball = Ball();
  Framework fw;
  const int id = fw.NewInteraction(&rig, &ball);
  RunFor(&fw, 0.7);
  ASSERT_TRUE(fw.SetAction(id, Action::kCarryAsIs));
  const Vec3 offset = ball.Position() - rig.Position();
  rig.SetRootPose(rig.Position() + Vec3(0.5, 0.2, 0), rig.Rotation());
  fw.Update(kDt);
  EXPECT_LT(glm::length(ball.Position() - rig.Position() - offset), 1e-9);
}

TEST(Framework, CarryWithBothArmsAlignsTheContactsWithTheShoulders) {
  FakeCharacter rig = BuildHumanoidRig();
  Primitive box;
  box.type = PrimitiveType::kBox;
  box.size = {0.12, 0.22, 0.12};  // 0.24 m shortest edge: flat hands
  FakeObject crate({0.4, 0.0, 1.15}, {box});
  Framework fw;
  const int id = fw.NewInteraction(&rig, &crate, 0.6, Arm::kBoth);
  ASSERT_GE(id, 0) << fw.RefusalReason(id);
  RunFor(&fw, 0.8);
  EXPECT_TRUE(fw.HasGrabbed(id));
  ASSERT_TRUE(fw.SetAction(id, Action::kCarry));
  // turn the character: the crate swings with the shoulders
  rig.SetRootPose(rig.Position(), glm::angleAxis(0.3, Vec3(0, 0, 1)));
  fw.Update(kDt);
  const Vec3 y_O = crate.Rotation() * Vec3(0, 1, 0);
  const Vec3 shoulders = glm::angleAxis(0.3, Vec3(0, 0, 1)) * Vec3(0, 1, 0);
  EXPECT_GT(std::abs(glm::dot(y_O, shoulders)), 1 - 1e-9);
  for (const auto& call : rig.calls()) (void)call;
  EXPECT_TRUE(fw.Info(id).places_object);
}

}  // namespace
}  // namespace objik::ik
