// Skeleton identification (SPEC §3): which bones are the spine, the arms,
// the hands and the fingers, plus the rest-pose data the arm IK needs.
#ifndef OBJIK_IK_SKELETON_H_
#define OBJIK_IK_SKELETON_H_

#include <string>
#include <vector>

#include "objik/ik/body_axes.h"
#include "objik/ik/character.h"
#include "objik/ik/types.h"

namespace objik::ik {

// Rest-pose data of one arm, in the bones' own frames, so it holds for any
// later pose. U = upper-arm bone frame, F = forearm (elbow) bone frame,
// H = hand bone frame. Measured once by IdentifySkeleton.
struct ArmRig {
  Vec3 upper_dir_U{1, 0, 0};   // shoulder → elbow, unit
  Vec3 fore_dir_F{1, 0, 0};    // elbow → wrist, unit
  Vec3 elbow_axis_F{0, 1, 0};  // elbow flexion axis (positive = flexion)
  Quat R_UF_rest{1, 0, 0, 0};  // forearm frame in the upper-arm frame, rest
  double elbow_rest_rad = 0;   // elbow flexion in the rest pose (0 = straight)
  Quat R_FH_rest{1, 0, 0, 0};  // hand frame in the forearm frame, rest (through
                               // any series twist bones)
  Vec3 hand_long_H{1, 0, 0};   // wrist → fingers (hand long axis), unit
  Vec3 hand_back_H{0, 1, 0};   // out of the back of the hand, unit, ⟂ long
  double upper_len = 0;        // shoulder → elbow [m]
  double fore_len = 0;         // elbow → wrist [m]
  double hand_len = 0;         // wrist → tip of the longest finger [m]
  double hand_thickness = 0;   // palm thickness [m] (host hint or estimate)
};

// The bones of one arm (SPEC §3). Bone ids are the character's.
struct ArmBones {
  bool ok = false;
  std::string reason;                 // why not ok, for the user
  std::vector<BoneId> clavicles;      // from the spine outward; >= 1 in
                                      // the thesis, empty for an upper arm
                                      // that hangs on the spine (robots)
  BoneId upper_arm = kNoBone;
  BoneId forearm = kNoBone;           // the elbow bone
  std::vector<BoneId> twist;          // extra forearm (twist) bones
  bool twist_in_series = false;       // between forearm and hand (else
                                      // parallel: children of the upper arm)
  BoneId hand = kNoBone;
  std::vector<std::vector<BoneId>> fingers;  // thumb first; <= 3 knuckles each
  ArmRig rig;
};

// A character's identified skeleton.
struct Skeleton {
  bool ok = false;            // both arms identified
  std::string reason;         // why not ok
  BoneId root = kNoBone;
  std::vector<BoneId> spine;  // bottom-up, from the bone above the one that
                              // carries the legs (or from the root for a rig
                              // without legs) through arms_bone to the head
  BoneId legs_bone = kNoBone; // kNoBone for a rig without legs
  BoneId arms_bone = kNoBone;
  ArmBones arms[2];           // indexed by Arm::kRight (0), Arm::kLeft (1)
  BodyAxes axes_rest;         // body axes in the rest (identification) pose
  Vec3 up_rest{0, 0, 1};      // rest-pose up axis (CARRY_STEADY), world
  // up_rest in the character's own frame (Character::Rotation()), so that it
  // follows only the character's overall rotation (SPEC §2 CARRY_STEADY).
  Vec3 up_in_character{0, 0, 1};
  // The body axes expressed in the arms bone's frame (constant), so that
  // CurrentBodyAxes can follow the animated pose.
  BodyAxes axes_in_arms_bone;
};

// Options of IdentifySkeleton.
struct IdentifyOptions {
  double upper_arm_ratio = 0.85;  // SPEC §3: upper arm > 85 % of the next bone
  double hand_thickness = 0;      // [m]; 0 = estimate from the hand length
};

// Identifies the skeleton in the character's current pose (take it in the
// rest pose). Never throws: failures come back as ok = false with a reason
// that names the bone at fault. Beyond the thesis (SPEC §3): the hip need not
// be the root (the spine is then walked through parents), a rig without legs,
// arms without clavicles, twist bones in series (single-child bones between
// forearm and hand, at most 2), hands without fingers (hand_len = the hand
// bone's length, long axis = the forearm's); an arm whose forearm has no
// child is refused (no hand to place). Left and right come from geometry
// only: the front is told by the toes (ahead of the hips), else the thumbs,
// else bent rest-pose elbows, else the host's elbow hinge hints (positive =
// flexion); right = forward × up. A one-finger hand is not supported (it
// reads as a series twist bone).
Skeleton IdentifySkeleton(const Character& character,
                          const IdentifyOptions& options = {});

// The body axes of SPEC §3 in the character's current pose.
BodyAxes CurrentBodyAxes(const Skeleton& skeleton, const Character& character);

// Index of an arm in Skeleton::arms.
inline int ArmIndex(Arm arm) { return arm == Arm::kLeft ? 1 : 0; }

}  // namespace objik::ik

#endif  // OBJIK_IK_SKELETON_H_
