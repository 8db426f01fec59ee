// From an arm IK result (world rotations) to the parent-local rotations sent
// with Character::SetBone (SPEC §1, §3, §5.8.3): upper arm, forearm, every
// twist bone (with its share of the hand twist), hand and fingers.
#ifndef OBJIK_IK_ARM_OUTPUT_H_
#define OBJIK_IK_ARM_OUTPUT_H_

#include <string>
#include <vector>

#include "objik/ik/arm_ik.h"
#include "objik/ik/character.h"
#include "objik/ik/hand_rig.h"
#include "objik/ik/skeleton.h"
#include "objik/ik/types.h"

namespace objik::ik {

// Which part of the arm a slot belongs to (bit mask values).
enum SlotGroup : unsigned {
  kGroupArm = 1,      // upper arm, forearm
  kGroupTwist = 2,    // extra forearm (twist) bones
  kGroupHand = 4,     // the hand bone
  kGroupFingers = 8,  // finger bones
  kGroupAll = 15,
};

// One bone the framework may send.
struct ArmSlot {
  BoneId bone = kNoBone;
  SlotGroup group = kGroupArm;
  BoneFlag flag = BoneFlag::kArm;  // as sent with SetBone
  Vec3 p_P_rest{0.0};              // rest origin in the parent frame [m]
  Quat R_P_rest{1, 0, 0, 0};       // rest rotation in the parent frame
};

// The wrist as the character's joints turn it (Character::BoneHinges): the
// series twist bones, one hinge each about one line, then a hand bone of
// two hinges (flexion, then deviation in the humanoid). With
// R_FZ the hand's frame at zero hand angles and rest twist (forearm frame),
// the hand turns relative to the forearm by
//   R_FH = R_FZ · Rot(twist_Z, τ) · Rot(first_Z, θ1) · Rot(second_1, θ2).
struct WristHinges {
  bool ok = false;             // false: the host gave no such description
  Quat R_FZ{1, 0, 0, 0};       // frame Z in the forearm frame
  Vec3 twist_Z{0, 0, 1};       // twist axis (twist_axis_F.back()), Z, unit
  Vec3 first_Z{1, 0, 0};       // the hand's first hinge axis, Z, unit
  Vec3 second_1{0, 1, 0};      // its second, in the frame the first leaves
  double twist_lower_rad = 0;  // total twist τ the twist bones' limits allow,
  double twist_upper_rad = 0;  // relative to the rest pose
  double first_lower_rad = 0, first_upper_rad = 0;  // hand hinge limits
  double second_lower_rad = 0, second_upper_rad = 0;
};

// The hand's rotation relative to the forearm split over the wrist's three
// hinges (SplitWrist).
struct WristSplit {
  bool exact = false;     // the angles give R_FH exactly, all within limits
  double twist_rad = 0;   // τ, shared among the twist bones
  double first_rad = 0;   // θ1, the hand's first hinge
  double second_rad = 0;  // θ2, its second
};

// Parent-local rotations of every slot of an ArmOutputRig, by slot index.
using SlotRotations = std::vector<Quat>;

// Rest data to turn world arm poses into SetBone calls, measured once.
// Slots: 0 upper arm, 1 forearm, 2 .. 2+n-1 twist bones, then the hand,
// then the fingers (thumb first, knuckle by knuckle).
struct ArmOutputRig {
  bool ok = false;
  std::string reason;  // why not ok
  Arm arm = Arm::kRight;
  ArmBones bones;  // from IdentifySkeleton
  HandRig hand;    // fingers (BuildHandRig)
  std::vector<ArmSlot> slots;
  int twist_count = 0;
  int hand_slot = 2;
  // Twist bone frames in the forearm frame at rest (twist_count).
  std::vector<Quat> R_FT_rest;
  // Twist bone origins in the forearm frame at rest [m] (twist_count); a
  // parallel twist bone is sent the translation that keeps it there.
  std::vector<Vec3> p_FT_rest;
  // Fraction of the hand twist each twist bone turns by, relative to the
  // forearm (twist_count). Series: i/n (the last carries all, the hand
  // none). Parallel (ordered from the elbow): i/(n+1), the hand all.
  std::vector<double> twist_share;
  // Axis each twist bone turns about, forearm frame, unit (twist_count):
  // the bone's own hinge axis when the character reports one (so a hinge
  // joint can take the twist exactly), else the neutral hand's long axis.
  // Oriented along the hand's long axis (a positive twist turns the same
  // way about both).
  std::vector<Vec3> twist_axis_F;
  // The wrist's hinges when the character describes them (else ok = false
  // and the hand's twist is the arm IK's swing-twist one).
  WristHinges wrist;
  // The upper arm's three hinges (the shoulder) in the same form when the
  // character describes them (else ok = false): R_FZ its parent-local
  // rotation at zero angles, twist_Z, first_Z, second_1 its hinge axes in
  // order (HingeChain), the limits theirs.
  WristHinges shoulder;
  // Whether OutputTwistDeg splits the hand over `wrist` (off: the arm IK's
  // swing-twist split, the host best-fitting the hand's hinges, which a
  // flexion-then-deviation wrist cannot take exactly at large angles).
  bool use_wrist_hinges = true;
  // Finger slot of (finger, knuckle), -1 if unused.
  std::array<std::array<int, kPoseKnuckles>, kPoseFingers> finger_slot;
};

// Measures an arm for output in the character's current (rest) pose.
// ok = false with a reason when the skeleton's arm was not identified.
ArmOutputRig BuildArmOutputRig(const Character& character,
                               const Skeleton& skeleton, Arm arm);

// Splits the hand's rotation relative to the forearm, R_FH, over the
// wrist's hinges (rig.wrist) in closed form: of the (up to two) exact
// solutions the one within every limit, the twist nearest `near_twist_rad`
// if both are. When neither fits the limits, exact = false and the angles
// are the best fit within them (geodesic error; of the local optima the
// one nearest `near_twist_rad` in twist, weighed against its error). All
// zero when rig.wrist.ok is false.
WristSplit SplitWrist(const ArmOutputRig& rig, const Quat& R_FH,
                      double near_twist_rad);

// One closed-form split of a rotation over three hinges.
struct HingeSplitCandidate {
  WristSplit split;         // τ, θ1, θ2 (each wrapped toward its limits)
  double excess_rad = 0;    // summed distance outside the limits
  double residual_rad = 0;  // angle between its rotation and the target
};

// The two closed-form splits of R = w.R_FZ · Rot(w.twist_Z, τ) ·
// Rot(w.first_Z, θ1) · Rot(w.second_1, θ2) (any three hinges with the
// WristHinges layout, w.ok set by the caller), τ wrapped nearest
// `near_twist_rad`; exact (residual ≈ 0) unless R is out of the chain's
// reach. False when R cannot be split (second_1 along first_Z).
bool ClosedFormHingeSplits(const WristHinges& w, const Quat& R,
                           double near_twist_rad, HingeSplitCandidate out[2]);

// Of the two closed-form splits of R over the hinges `w` (as
// ClosedFormHingeSplits), the smaller sum of the angles beyond their limits
// plus the split's residual [rad] (no constrained fit); NaN when R cannot
// be split.
double HingeLimitExcessRad(const WristHinges& w, const Quat& R,
                           double near_twist_rad);

// How far [rad] R_FH lies beyond the wrist's hinge limits (rig.wrist): of
// SplitWrist's two closed-form splits the smaller sum of the angles beyond
// their limits plus the split's residual; 0 when SplitWrist is exact. A
// cheap score (no constrained fit). NaN when rig.wrist.ok is false or the
// hinge axes are degenerate.
double WristLimitExcessRad(const ArmOutputRig& rig, const Quat& R_FH,
                           double near_twist_rad);

// How far [rad] R_PU, the upper arm's rotation relative to its parent,
// lies beyond the shoulder's hinge limits (rig.shoulder) with its
// principal closed-form split, the one whose middle hinge is within ±90°.
// The twin split (middle hinge past 90°, first and third turned half
// round) is not counted: the host fits hinges nearest their current
// angles, so an arm coming from rest reaches a twin-only pose by flipping
// its first and third hinges through their range on the way (a jump a
// simulated arm cannot follow), or by passing the gimbal lock at 90°.
// 0 when the principal split is exact within the limits. NaN when
// rig.shoulder.ok is false.
double ShoulderLimitExcessRad(const ArmOutputRig& rig, const Quat& R_PU);

// The hand twist [deg] the twist bones share for this pose: with
// rig.use_wrist_hinges and rig.wrist.ok, SplitWrist's (exact, or the best
// fit within the limits); else the arm IK's `ik_twist_deg` (swing-twist,
// the hand's hinges best-fit by the host).
double OutputTwistDeg(const ArmOutputRig& rig, const ArmPose& pose,
                      double ik_twist_deg);

// Writes the parent-local rotations of the arm, twist and hand slots into
// `out` (resized to the slot count) so that the bones' world rotations are
// pose.R_WU, pose.R_WF and pose.R_WH, the twist bones turned by their share
// of OutputTwistDeg(rig, pose, ik_twist_deg) about their twist axis
// (twist_axis_F; the hand slot takes what that leaves of the hand's
// rotation). `R_W_parent` is the current world rotation of the upper arm's
// parent bone.
void ArmLocalFromWorld(const ArmOutputRig& rig, const ArmPose& pose,
                       double ik_twist_deg, const Quat& R_W_parent,
                       SlotRotations* out);

// World rotation of twist bone i for this pose with the hand twist
// `wrist_twist_deg` (OutputTwistDeg's; for checks and rendering).
Quat TwistBoneWorld(const ArmOutputRig& rig, const ArmPose& pose,
                    double wrist_twist_deg, int i);

// Writes the finger slots of `out` from an ApplyGripPoseJob result.
void FingerLocalFromGrip(const ArmOutputRig& rig,
                         const FingerRotations& rotations, SlotRotations* out);

// Reads every slot's current parent-local rotation from the character.
SlotRotations ReadSlotRotations(const Character& character,
                                const ArmOutputRig& rig);

// Sends the slots whose group is in `groups` (SlotGroup bits), in slot
// order (parents before children), with their rest translations (parallel
// twist bones: where the forearm's rotation in `rotations` carries them).
void SendSlots(Character* character, const ArmOutputRig& rig,
               const SlotRotations& rotations, unsigned groups);

// The palm point (HandRig::p_H_palm) for a wrist position and hand
// rotation (where the contact point lies when the hand grips, SPEC §4).
Vec3 PalmPoint(const ArmOutputRig& rig, const Vec3& p_WW, const Quat& R_WH);

// Forward kinematics of the arm, twist and hand slots: the wrist (hand bone
// origin) *p_WW and hand rotation *R_WH in world for the parent-local
// `rotations`, the upper arm's origin at p_WS and its parent turned by
// R_W_parent (the rest translations as SendSlots sends them).
void ForwardSlots(const ArmOutputRig& rig, const Vec3& p_WS,
                  const Quat& R_W_parent, const SlotRotations& rotations,
                  Vec3* p_WW, Quat* R_WH);

}  // namespace objik::ik

#endif  // OBJIK_IK_ARM_OUTPUT_H_
