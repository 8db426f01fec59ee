// A test humanoid whose right wrist the host describes as hinges
// (Character::BoneHinges), as scenes/humanoid_body.xml has them: for the
// wrist split (arm_output_wrist_test.cc) and the hand the wrist can take
// (interaction_press_test.cc).
#ifndef OBJIK_TESTS_IK_WRIST_RIG_H_
#define OBJIK_TESTS_IK_WRIST_RIG_H_

#include <cmath>
#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>

#include "fake_character.h"
#include "objik/ik/skeleton.h"

namespace objik::ik::testing {

inline constexpr double kWristRigDeg = M_PI / 180;

// The parent-local rotation of a bone now.
inline Quat LocalOf(const FakeCharacter& rig, BoneId bone) {
  return glm::normalize(glm::conjugate(rig.BoneRotation(rig.Parent(bone))) *
                        rig.BoneRotation(bone));
}

// A series-twist humanoid (scrambled bone frames) whose right twist bone
// turns about the forearm (±85°) and whose hand turns about two hinges in
// order (-70..80°, then -20..35°), like scenes/humanoid_body.xml.
struct WristRig {
  FakeCharacter rig;
  Skeleton sk;
  ArmBones arm;
  HingeChain twist, hand;

  explicit WristRig(
      bool describe = true,
      HumanoidRigOptions::Twist kind = HumanoidRigOptions::Twist::kSeries) {
    HumanoidRigOptions o;
    o.twist = kind;
    o.scramble_frames = true;
    rig = BuildHumanoidRig(o);
    sk = IdentifySkeleton(rig);
    arm = sk.arms[ArmIndex(Arm::kRight)];
    if (!describe || arm.twist.empty()) return;
    const BoneId t = arm.twist[0];
    const Vec3 along_W = glm::normalize(rig.BonePosition(arm.hand) -
                                        rig.BonePosition(arm.forearm));
    twist.count = 1;
    twist.R_P_zero = LocalOf(rig, t);
    twist.axis[0] =
        glm::normalize(glm::conjugate(rig.BoneRotation(t)) * along_W);
    twist.lower_rad[0] = -85 * kWristRigDeg;
    twist.upper_rad[0] = 85 * kWristRigDeg;
    rig.SetHinge(t, twist.axis[0]);
    rig.SetHingeChain(t, twist);
    // hand hinges: flexion about the world x axis, then deviation about y
    const Quat R_WH = rig.BoneRotation(arm.hand);
    hand.count = 2;
    hand.R_P_zero = LocalOf(rig, arm.hand);
    hand.axis[0] = glm::normalize(glm::conjugate(R_WH) * Vec3(1, 0, 0));
    hand.axis[1] = glm::normalize(glm::conjugate(R_WH) * Vec3(0, 1, 0));
    hand.lower_rad = {-70 * kWristRigDeg, -20 * kWristRigDeg, 0};
    hand.upper_rad = {80 * kWristRigDeg, 35 * kWristRigDeg, 0};
    rig.SetHingeChain(arm.hand, hand);
  }

  // Poses the wrist's joints and returns the hand relative to the forearm.
  Quat Pose(double twist_rad, double first_rad, double second_rad) {
    rig.SetLocalRotation(
        arm.twist[0],
        twist.R_P_zero * glm::angleAxis(twist_rad, twist.axis[0]));
    rig.SetLocalRotation(
        arm.hand, hand.R_P_zero * glm::angleAxis(first_rad, hand.axis[0]) *
                      glm::angleAxis(second_rad, hand.axis[1]));
    return glm::normalize(glm::conjugate(rig.BoneRotation(arm.forearm)) *
                          rig.BoneRotation(arm.hand));
  }
};

}  // namespace objik::ik::testing

#endif  // OBJIK_TESTS_IK_WRIST_RIG_H_
