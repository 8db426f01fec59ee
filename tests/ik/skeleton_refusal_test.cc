// Rigs that IdentifySkeleton must refuse, each with a reason that names the
// bone at fault (SPEC §3: "failure is reported with a reason").
#include <gtest/gtest.h>

#include <string>

#include "ik/fake_character.h"
#include "objik/ik/skeleton.h"

namespace objik::ik {
namespace {

using testing::BuildHumanoidRig;
using testing::FakeCharacter;
using testing::HumanoidRigOptions;

// Hip with two legs and a spine up to a chest; the arms are left to the test.
struct Torso {
  FakeCharacter rig;
  BoneId chest = kNoBone;
};

Torso LegsAndSpine() {
  Torso t;
  FakeCharacter& r = t.rig;
  const BoneId hip = r.Add("hip", kNoBone, {0, 0, 1});
  for (double y : {-0.085, 0.085}) {
    const std::string s = y < 0 ? "neg_" : "pos_";
    const BoneId thigh = r.Add(s + "thigh", hip, {0, y, -0.03});
    const BoneId shin = r.Add(s + "shin", thigh, {0, 0, -0.43});
    r.Add(s + "foot", shin, {0, 0, -0.43}, 0.06);
  }
  const BoneId lumbar = r.Add("lumbar", hip, {0, 0, 0.1});
  t.chest = r.Add("chest", lumbar, {0, 0, 0.25});
  const BoneId neck = r.Add("neck", t.chest, {0, 0, 0.18});
  r.Add("head", neck, {0, 0, 0.11}, 0.18);
  return t;
}

// Adds an arm of bones with the given lengths, straight down from the
// shoulder at (0, y, 0.15) of the chest; the last is a leaf.
void AddArm(Torso* t, double y, const std::vector<double>& lengths) {
  const std::string s = y < 0 ? "neg_" : "pos_";
  BoneId parent = t->chest;
  Vec3 offset(0.0, y, 0.15);
  for (size_t i = 0; i < lengths.size(); ++i) {
    parent =
        t->rig.Add(s + "arm" + std::to_string(i), parent, offset, lengths[i]);
    offset = Vec3(0, 0, -lengths[i]);
  }
}

void ExpectRefused(const Character& rig, const std::string& bone,
                   const std::string& words) {
  const Skeleton sk = IdentifySkeleton(rig);
  EXPECT_FALSE(sk.ok);
  EXPECT_NE(sk.reason.find("bone '" + bone + "'"), std::string::npos)
      << sk.reason;
  EXPECT_NE(sk.reason.find(words), std::string::npos) << sk.reason;
}

TEST(IdentifySkeleton, RefusesAChainWithoutABranchingSpineBone) {
  FakeCharacter rig;
  BoneId parent = rig.Add("root", kNoBone, {0, 0, 1});
  for (int i = 0; i < 8; ++i) {
    parent = rig.Add("bone" + std::to_string(i), parent, {0, 0, 0.1});
  }
  ExpectRefused(rig, "root", "no spine bone from here up has more than 2");
}

TEST(IdentifySkeleton, RefusesLegsWithoutABoneThatCarriesArms) {
  Torso t = LegsAndSpine();
  ExpectRefused(t.rig, "hip", "no bone carries the arms");
}

TEST(IdentifySkeleton, RefusesAnArmThatIsASingleBone) {
  Torso t = LegsAndSpine();
  AddArm(&t, -0.2, {0.3});
  AddArm(&t, 0.2, {0.3});
  ExpectRefused(t.rig, "neg_arm0", "the arm is a single bone");
}

TEST(IdentifySkeleton, RefusesAForearmWithoutAHand) {
  Torso t = LegsAndSpine();
  AddArm(&t, -0.2, {0.17, 0.33, 0.26});  // clavicle, upper arm, forearm
  AddArm(&t, 0.2, {0.17, 0.33, 0.26});
  ExpectRefused(t.rig, "neg_arm2", "has no child: no hand bone");
}

TEST(IdentifySkeleton, RefusesAnArmWithoutAnUpperArm) {
  Torso t = LegsAndSpine();
  // every bone shorter than 85 % of the next: no upper arm by SPEC §3
  AddArm(&t, -0.2, {0.05, 0.1, 0.2, 0.4, 0.8});
  AddArm(&t, 0.2, {0.05, 0.1, 0.2, 0.4, 0.8});
  ExpectRefused(t.rig, "neg_arm1", "no upper arm");
}

TEST(IdentifySkeleton, RefusesAHandWithSixFingers) {
  HumanoidRigOptions o;
  FakeCharacter rig = BuildHumanoidRig(o);
  rig.Add("neg_extra1", rig.Id("neg_hand"), {0.01, 0, -0.1});
  ExpectRefused(rig, "neg_hand", "at most 5 fingers");
}

TEST(IdentifySkeleton, RefusesARigWithNoCueForItsFront) {
  HumanoidRigOptions o;
  o.fingers = 0;  // no thumbs, no toes, straight elbows, no hinge hints
  const FakeCharacter rig = BuildHumanoidRig(o);
  ExpectRefused(rig, "spine2", "cannot tell front from back");
}

TEST(IdentifySkeleton, RefusesArmsWhoseShouldersCoincide) {
  Torso t = LegsAndSpine();
  for (const char* s : {"a_", "b_"}) {
    const std::string p = s;
    const BoneId clav = t.rig.Add(p + "clavicle", t.chest, {0, 0, 0.15});
    const BoneId upper = t.rig.Add(p + "upper", clav, {0, 0, 0});
    const BoneId fore = t.rig.Add(p + "fore", upper, {0, 0, -0.33});
    t.rig.Add(p + "hand", fore, {0, 0, -0.26}, 0.09);
  }
  ExpectRefused(t.rig, "a_upper", "the shoulders coincide");
}

TEST(IdentifySkeleton, RefusesACharacterWithoutBones) {
  const FakeCharacter rig;
  const Skeleton sk = IdentifySkeleton(rig);
  EXPECT_FALSE(sk.ok);
  EXPECT_EQ(sk.reason, "the character has no bones");
}

}  // namespace
}  // namespace objik::ik
