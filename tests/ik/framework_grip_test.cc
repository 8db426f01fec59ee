// The framework's GRAB grips (SPEC §4, §6): the alternative the wrist can
// take, one given, the face kept while the object turns, a grip reference.
#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>
#include <random>

#include "fake_character.h"
#include "framework_test_util.h"
#include "objik/ik/framework.h"
#include "objik/ik/grasp.h"
#include "objik/ik/grasp_choice.h"

namespace objik::ik {
namespace {

using testing::BuildHumanoidRig;
using testing::FakeCharacter;
using testing::FakeObject;
using testing::kDt;
using testing::RightGrasp;
using testing::RunFor;
using testing::SmallBook;

// The GRAB takes the grip GripChoiceJob chooses for the arm as it stands
// (SPEC §4, §6): where the usual grip is beyond the wrist's ranges, the
// contact is the alternative's, and the fingers close on it.
TEST(Framework, GrabTakesTheGripTheWristCanTake) {
  FakeCharacter rig = BuildHumanoidRig();
  const Skeleton sk = IdentifySkeleton(rig);
  ASSERT_TRUE(sk.ok) << sk.reason;
  const ArmBones& arm = sk.arms[ArmIndex(Arm::kRight)];
  const Primitive book = SmallBook();
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1, 1);
  int checked = 0;
  for (int i = 0; i < 200 && checked < 3; ++i) {
    FakeObject object(
        rig.BonePosition(arm.upper_arm) +
            Vec3(0.35 + 0.1 * u(rng), 0.2 * u(rng), -0.2 + 0.2 * u(rng)),
        {book});
    object.SetRotation(glm::angleAxis(
        3.0 * u(rng), glm::normalize(Vec3(u(rng), u(rng), u(rng)))));
    GripChoiceJob choice;
    choice.grasp = RightGrasp(rig, sk, book, object);
    choice.arm.arm = Arm::kRight;
    choice.arm.axes = choice.grasp.axes;
    choice.arm.p_WS = choice.grasp.p_WS;
    choice.arm.rig = arm.rig;
    if (!choice.Validate()) continue;
    const GripChoiceResult chosen = choice.Run();
    if (chosen.variant == 0 || !chosen.ik.reached || chosen.excess_deg > 0) {
      continue;  // the usual grip fits, or none does
    }
    Framework fw;
    const int id = fw.NewInteraction(&rig, &object, 0.6, Arm::kRight);
    ASSERT_GE(id, 0) << fw.RefusalReason(id);
    RunFor(&fw, 0.7);
    ASSERT_TRUE(fw.HasGrabbed(id));
    const ContactInfo k = fw.Info(id).contacts[0];
    EXPECT_LT(glm::length(k.p_WC - chosen.grasp.p_WC), 1e-9);
    EXPECT_LT(glm::length(k.hand_long_W - chosen.grasp.hand_long_W), 1e-9);
    EXPECT_LT(k.palm_error_m, 1e-6);
    EXPECT_LT(k.axis_error_deg, 1e-4);
    ++checked;
    rig = BuildHumanoidRig();  // back to the rest pose
  }
  EXPECT_EQ(checked, 3);  // such placements exist
}

// A GRAB given an alternative grip (NewInteraction's grip_variant, as the
// catcher gives the one it checked) takes that grip; one out of range
// falls back to the framework's own choice.
TEST(Framework, GrabTakesTheGripItIsGiven) {
  FakeCharacter rig = BuildHumanoidRig();
  const Skeleton sk = IdentifySkeleton(rig);
  ASSERT_TRUE(sk.ok) << sk.reason;
  const ArmBones& arm = sk.arms[ArmIndex(Arm::kRight)];
  const Primitive book = SmallBook();
  FakeObject placed(rig.BonePosition(arm.upper_arm) + Vec3(0.35, 0.05, -0.2),
                    {book});
  placed.SetRotation(glm::angleAxis(0.4, glm::normalize(Vec3(1, 2, 3))));
  GraspJob grasp = RightGrasp(rig, sk, book, placed);
  ASSERT_EQ(GraspVariantCount(grasp), kBoxOneHandVariants);
  // -1 and one out of range: the framework's own choice
  const auto contact = [&](int variant) {
    FakeObject object(grasp.p_WO, {book});
    object.SetRotation(grasp.R_WO);
    Framework fw;
    const int id = fw.NewInteraction(&rig, &object, 0.6, Arm::kRight,
                                     Action::kGrab, 0, 0, -1, variant);
    EXPECT_GE(id, 0) << fw.RefusalReason(id);
    RunFor(&fw, 0.1);
    const ContactInfo k = fw.Info(id).contacts[0];
    rig = BuildHumanoidRig();  // back to the rest pose
    return k;
  };
  const ContactInfo chosen = contact(-1);
  for (int variant : {1, 2, 5}) {
    grasp.variant = variant;
    const GraspResult g = grasp.Run();
    ASSERT_EQ(g.status, IkStatus::kOk);
    const ContactInfo k = contact(variant);
    EXPECT_LT(glm::length(k.p_WC - g.p_WC), 1e-9) << variant;
    EXPECT_LT(glm::length(k.hand_long_W - g.hand_long_W), 1e-9) << variant;
    EXPECT_LT(glm::length(k.hand_back_W - g.hand_back_W), 1e-9) << variant;
  }
  const ContactInfo fallback = contact(kBoxOneHandVariants);
  EXPECT_LT(glm::length(fallback.p_WC - chosen.p_WC), 1e-12);
  EXPECT_LT(glm::length(fallback.hand_long_W - chosen.hand_long_W), 1e-12);
}

// A GRAB of an object that turns while the hand reaches keeps its hand on
// the face and side it took (as the catcher's tumbling objects need): the
// contact stays where it was in the object frame, though half a turn about
// the vertical swaps the face nearer the shoulder.
TEST(Framework, GrabOfATurningObjectKeepsItsFace) {
  FakeCharacter rig = BuildHumanoidRig();
  const Skeleton sk = IdentifySkeleton(rig);
  ASSERT_TRUE(sk.ok) << sk.reason;
  const ArmBones& arm = sk.arms[ArmIndex(Arm::kRight)];
  const Quat start = glm::angleAxis(0.4, glm::normalize(Vec3(1, 2, 3)));
  FakeObject book(rig.BonePosition(arm.upper_arm) + Vec3(0.35, 0.05, -0.2),
                  {SmallBook()});
  book.SetRotation(start);
  Framework fw;
  const int id = fw.NewInteraction(&rig, &book, 0.6, Arm::kRight, Action::kGrab,
                                   0, 0, -1, 0);
  ASSERT_GE(id, 0) << fw.RefusalReason(id);
  const auto contact_O = [&] {
    const ContactInfo k = fw.Info(id).contacts[0];
    return glm::conjugate(book.Rotation()) * (k.p_WC - book.Position());
  };
  fw.Update(kDt);
  const Vec3 first = contact_O();
  const int frames = 30;
  for (int i = 1; i <= frames; ++i) {
    const double turn = M_PI * i / frames;
    book.SetRotation(glm::angleAxis(turn, Vec3(0, 0, 1)) * start);
    fw.Update(kDt);
    EXPECT_LT(glm::length(contact_O() - first), 1e-9) << i;
  }
  EXPECT_NE(fw.Info(id).contacts[0].grip_variant, 0);  // variant 0 jumped
}

// A GRAB given a grip reference (SetGripReference, as the catcher gives the
// grip it checked at the catch pose) takes, at every solve, the alternative
// nearest it in the object frame: where the object ends up in the pose the
// reference came from, the hand takes that very grip.
TEST(Framework, GrabWithAGripReferenceTakesTheNearestGrip) {
  FakeCharacter rig = BuildHumanoidRig();
  const Skeleton sk = IdentifySkeleton(rig);
  ASSERT_TRUE(sk.ok) << sk.reason;
  const ArmBones& arm = sk.arms[ArmIndex(Arm::kRight)];
  const Quat start = glm::angleAxis(0.4, glm::normalize(Vec3(1, 2, 3)));
  const Quat later =
      glm::angleAxis(2.5, glm::normalize(Vec3(-1, 3, 1))) * start;
  FakeObject book(rig.BonePosition(arm.upper_arm) + Vec3(0.35, 0.05, -0.2),
                  {SmallBook()});
  book.SetRotation(later);
  GraspJob grasp = RightGrasp(rig, sk, SmallBook(), book);
  grasp.variant = 5;
  const GraspResult planned = grasp.Run();
  ASSERT_EQ(planned.status, IkStatus::kOk);
  const Vec3 long_O = glm::conjugate(later) * planned.hand_long_W;
  const Vec3 back_O = glm::conjugate(later) * planned.hand_back_W;
  book.SetRotation(start);
  Framework fw;
  const int id = fw.NewInteraction(&rig, &book, 0.6, Arm::kRight, Action::kGrab,
                                   0, 0, -1, 0);
  ASSERT_GE(id, 0) << fw.RefusalReason(id);
  EXPECT_FALSE(fw.SetGripReference(id, 2.0 * long_O, back_O));
  EXPECT_FALSE(fw.SetGripReference(id + 1, long_O, back_O));
  ASSERT_TRUE(fw.SetGripReference(id, long_O, back_O));
  // the object turns to where the reference came from; the GRAB re-solves
  // (SPEC §8) and takes that grip, then keeps the nearest as it turns on
  book.SetRotation(later);
  RunFor(&fw, 0.45);
  const ContactInfo k = fw.Info(id).contacts[0];
  EXPECT_EQ(k.grip_variant, 5);
  EXPECT_LT(glm::length(k.p_WC - planned.p_WC), 1e-9);
  EXPECT_LT(glm::length(k.hand_long_W - planned.hand_long_W), 1e-9);
  EXPECT_LT(glm::length(k.hand_back_W - planned.hand_back_W), 1e-9);
  for (int i = 1; i <= 6; ++i) {  // still the GRAB (0.6 s)
    book.SetRotation(glm::angleAxis(0.5 * i, Vec3(0, 0, 1)) * later);
    GraspJob now = RightGrasp(rig, sk, SmallBook(), book);
    now.variant = fw.Info(id).contacts[0].grip_variant;  // kept on ties
    fw.Update(kDt);
    EXPECT_EQ(fw.Info(id).contacts[0].grip_variant,
              NearestGraspVariant(now, long_O, back_O))
        << i;
  }
}

}  // namespace
}  // namespace objik::ik
