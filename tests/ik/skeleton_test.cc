// Skeleton identification (SPEC §3) on synthetic rigs: the thesis rig and
// every variation issue 3 lists. Refusals: skeleton_refusal_test.cc.
#include "objik/ik/skeleton.h"

#include <gtest/gtest.h>

#include <cmath>
#include <glm/gtc/quaternion.hpp>
#include <vector>

#include "ik/fake_character.h"
#include "ik/skeleton_expect.h"

namespace objik::ik {
namespace {

using testing::BuildHumanoidRig;
using testing::ExpectHumanoid;
using testing::FakeCharacter;
using testing::HumanoidRigOptions;
using testing::NameOf;
using testing::Names;
using testing::Near;
using Twist = HumanoidRigOptions::Twist;

constexpr double kPi = 3.14159265358979323846;

Skeleton Identify(const FakeCharacter& rig) { return IdentifySkeleton(rig); }

// Builds, identifies and checks a rig; returns the skeleton.
Skeleton Check(const HumanoidRigOptions& o, const FakeCharacter& rig) {
  const Skeleton sk = Identify(rig);
  ExpectHumanoid(rig, sk, o);
  return sk;
}

TEST(IdentifySkeleton, FindsEveryBoneOfTheThesisRig) {
  const HumanoidRigOptions o;
  const FakeCharacter rig = BuildHumanoidRig(o);
  const Skeleton sk = Check(o, rig);
  const ArmBones& right = sk.arms[ArmIndex(Arm::kRight)];
  EXPECT_NEAR(right.rig.hand_len, 0.189, 1e-9);
  EXPECT_NEAR(right.rig.hand_thickness, 0.16 * 0.189, 1e-9);
  EXPECT_TRUE(Near(sk.axes_rest.right, {0, -1, 0}));
  EXPECT_TRUE(Near(sk.axes_rest.forward, {1, 0, 0}));
}

TEST(IdentifySkeleton, FindsATwistBoneInSeriesBetweenForearmAndHand) {
  HumanoidRigOptions o;
  o.twist = Twist::kSeries;
  const FakeCharacter rig = BuildHumanoidRig(o);
  const Skeleton sk = Check(o, rig);
  EXPECT_TRUE(sk.arms[0].twist_in_series);
  EXPECT_NEAR(sk.arms[0].rig.fore_len, 0.2555, 1e-9);
}

TEST(IdentifySkeleton, FindsAParallelTwistBoneOnTheUpperArm) {
  HumanoidRigOptions o;
  o.twist = Twist::kParallel;  // added before the forearm: order is no cue
  Check(o, BuildHumanoidRig(o));
}

TEST(IdentifySkeleton, WalksThroughParentsWhenTheRootIsTheTorso) {
  HumanoidRigOptions o;
  o.root_at_torso = true;
  const FakeCharacter rig = BuildHumanoidRig(o);
  const Skeleton sk = Check(o, rig);
  EXPECT_EQ(NameOf(rig, sk.root), "spine2");
}

TEST(IdentifySkeleton, HandlesFiveSpineBonesAndTwoClavicles) {
  HumanoidRigOptions o;
  o.spine_bones = 5;
  o.clavicles = 2;
  Check(o, BuildHumanoidRig(o));
}

TEST(IdentifySkeleton, ReadsAnUpperArmHangingOnTheSpineWithoutClavicle) {
  for (int fingers : {0, 2, 5}) {
    SCOPED_TRACE(fingers);
    HumanoidRigOptions o;
    o.clavicles = 0;
    o.fingers = fingers;
    o.toes = true;  // a finger-less hand has no thumb to tell the front
    Check(o, BuildHumanoidRig(o));
  }
}

TEST(IdentifySkeleton, HandlesZeroTwoThreeOrFiveFingersOfOneToFourKnuckles) {
  for (int fingers : {0, 2, 3, 5}) {
    for (int knuckles : {1, 2, 3, 4}) {
      SCOPED_TRACE(::testing::Message()
                   << fingers << " fingers, " << knuckles << " knuckles");
      HumanoidRigOptions o;
      o.fingers = fingers;
      o.knuckles = knuckles;
      o.toes = fingers == 0;
      const FakeCharacter rig = BuildHumanoidRig(o);
      const Skeleton sk = Check(o, rig);
      if (!sk.ok) continue;
      const ArmRig& r = sk.arms[0].rig;
      if (fingers == 0) {
        EXPECT_NEAR(r.hand_len, 0.09, 1e-9);  // the hand bone's own length
      } else if (fingers >= 3 && knuckles >= 3) {
        EXPECT_GE(r.hand_len, 0.189 - 1e-9);  // the middle finger's tip
      }
    }
  }
}

TEST(IdentifySkeleton, MeasuresTheHandToTheTipOfTheFourthKnuckle) {
  HumanoidRigOptions o;
  o.knuckles = 4;  // only 3 are listed, the 4th still counts for the length
  const FakeCharacter rig = BuildHumanoidRig(o);
  const Skeleton sk = Check(o, rig);
  EXPECT_NEAR(sk.arms[0].rig.hand_len, 0.189 + 0.01, 1e-9);
}

TEST(IdentifySkeleton, IgnoresATailOnTheHip) {
  for (int tail : {1, 3, 12}) {
    SCOPED_TRACE(tail);
    HumanoidRigOptions o;
    o.tail_bones = tail;
    Check(o, BuildHumanoidRig(o));
  }
}

TEST(IdentifySkeleton, IdentifiesAYUpRig) {
  HumanoidRigOptions o;
  // canonical z up → world y up, facing +z (a typical y-up engine rig)
  o.R_W = glm::angleAxis(-kPi / 2, Vec3(1, 0, 0)) *
          glm::angleAxis(-kPi / 2, Vec3(0, 0, 1));
  const FakeCharacter rig = BuildHumanoidRig(o);
  const Skeleton sk = Check(o, rig);
  EXPECT_TRUE(Near(sk.axes_rest.up, {0, 1, 0}));
}

TEST(IdentifySkeleton, FollowsRotatedRootsAndScrambledBoneFrames) {
  const std::vector<Quat> rotations = {
      Quat(1, 0, 0, 0), glm::angleAxis(2.5, Vec3(0, 0, 1)),
      glm::angleAxis(kPi, Vec3(0, 0, 1)),
      glm::angleAxis(1.1, glm::normalize(Vec3(1, -2, 0.5))),
      glm::angleAxis(-2.9, glm::normalize(Vec3(-0.3, 0.4, 1)))};
  for (size_t i = 0; i < rotations.size(); ++i) {
    for (bool scramble : {false, true}) {
      SCOPED_TRACE(::testing::Message()
                   << "rotation " << i << " scramble " << scramble);
      HumanoidRigOptions o;
      o.R_W = rotations[i];
      o.p_W = Vec3(3, -2, 0.5);
      o.scramble_frames = scramble;
      o.twist = Twist::kSeries;
      Check(o, BuildHumanoidRig(o));
    }
  }
}

TEST(IdentifySkeleton, TellsRightFromLeftForEitherFacing) {
  for (bool mirror : {false, true}) {
    for (double yaw : {0.0, 1.0, kPi}) {
      SCOPED_TRACE(::testing::Message()
                   << "mirror " << mirror << " yaw " << yaw);
      HumanoidRigOptions o;
      o.mirror_x = mirror;  // faces -x: its right arm is the +y one
      o.R_W = glm::angleAxis(yaw, Vec3(0, 0, 1));
      Check(o, BuildHumanoidRig(o));
    }
  }
}

TEST(IdentifySkeleton, TellsTheFrontFromTheToesWhenHandsHaveNoFingers) {
  for (bool mirror : {false, true}) {
    HumanoidRigOptions o;
    o.fingers = 0;
    o.toes = true;
    o.mirror_x = mirror;
    Check(o, BuildHumanoidRig(o));
  }
}

TEST(IdentifySkeleton, TellsTheFrontFromBentElbowsWithoutToesOrThumbs) {
  for (bool mirror : {false, true}) {
    HumanoidRigOptions o;
    o.fingers = 0;
    o.legs = mirror;  // with and without legs
    o.elbow_bend_rad = 0.6;
    o.mirror_x = mirror;
    Check(o, BuildHumanoidRig(o));
  }
}

TEST(IdentifySkeleton, TellsTheFrontFromElbowHingeHints) {
  HumanoidRigOptions o;
  o.fingers = 0;
  FakeCharacter rig = BuildHumanoidRig(o);
  // hinge axes whose positive rotation moves the forearm forward (+x)
  for (const char* name : {"neg_forearm", "pos_forearm"}) {
    rig.SetHinge(rig.Id(name), {0, -1, 0});
  }
  Check(o, rig);
}

TEST(IdentifySkeleton, SignsAHingeHintSoThatPositiveIsFlexion) {
  HumanoidRigOptions o;
  FakeCharacter rig = BuildHumanoidRig(o);
  // the host's axis points the other way: positive would extend
  rig.SetHinge(rig.Id("neg_forearm"), {0, 1, 0});
  const Skeleton sk = Check(o, rig);
  EXPECT_TRUE(Near(sk.arms[0].rig.elbow_axis_F, {0, -1, 0}));
}

TEST(IdentifySkeleton, IdentifiesATPoseRigWithPalmsDown) {
  for (bool mirror : {false, true}) {
    for (int fingers : {0, 5}) {
      SCOPED_TRACE(::testing::Message() << mirror << " " << fingers);
      HumanoidRigOptions o;
      o.arm_abduction_rad = kPi / 2;
      o.mirror_x = mirror;
      o.fingers = fingers;
      o.toes = true;
      o.R_W = glm::angleAxis(0.4, glm::normalize(Vec3(1, 1, 1)));
      Check(o, BuildHumanoidRig(o));
    }
  }
}

TEST(IdentifySkeleton, IdentifiesARigWithoutLegsFromTheRoot) {
  HumanoidRigOptions o;
  o.legs = false;
  const FakeCharacter rig = BuildHumanoidRig(o);
  const Skeleton sk = Check(o, rig);
  EXPECT_EQ(sk.legs_bone, kNoBone);
}

TEST(CurrentBodyAxes, FollowTheArmsBoneWhenTheChestTurns) {
  FakeCharacter rig = BuildHumanoidRig();
  const Skeleton sk = Identify(rig);
  ASSERT_TRUE(sk.ok) << sk.reason;
  const Quat turn = glm::angleAxis(0.7, Vec3(0, 0, 1));
  rig.SetLocalRotation(sk.arms_bone, turn);
  const BodyAxes now = CurrentBodyAxes(sk, rig);
  EXPECT_TRUE(Near(now.right, turn * sk.axes_rest.right));
  EXPECT_TRUE(Near(now.up, sk.axes_rest.up));
  EXPECT_TRUE(Near(now.forward, turn * sk.axes_rest.forward));
  // the rest-pose up axis does not follow the animation
  EXPECT_TRUE(Near(sk.up_rest, {0, 0, 1}));
}

}  // namespace
}  // namespace objik::ik
