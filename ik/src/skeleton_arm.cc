// One arm of SPEC §3: clavicles, upper arm, forearm, twist bones, hand,
// fingers, and the rest-pose rig the arm IK needs.
#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>
#include <string>
#include <vector>

#include "skeleton_internal.h"

namespace objik::ik::skeleton_internal {
namespace {

constexpr int kMaxFingers = 5;   // SPEC §3: 0–5 fingers handled
constexpr int kMaxKnuckles = 3;  // SPEC §3: up to 3 knuckles per finger used
// Beyond SPEC §3: single-child bones between forearm and hand (wrist twist
// segments of motion-capture rigs) are read as series twist bones.
constexpr int kMaxSeriesTwist = 2;
// A forearm carries the hand, and at most one more bone (ignored).
constexpr int kMaxForearmChildren = 2;
// Palm thickness / hand length when the host gives none: 30 mm / 189 mm,
// scenes/humanoid_body.xml after Winter (2009) (used by SPEC §4 wrist target).
constexpr double kHandThicknessPerLength = 0.16;
// A host hinge hint is used as the elbow axis only when it is this close to
// ⟂ the forearm (|cos| below; a twist hinge along the forearm is not one).
constexpr double kHingeMaxCosToForearm = 0.5;

// The bone's child with the largest subtree; kNoBone for a leaf.
BoneId LargestChild(const Character& c, BoneId bone) {
  return LargestOnward(c, bone, c.Parent(bone));
}

// From `first` on, always into the largest child, down to a leaf.
std::vector<BoneId> MainChain(const Character& c, BoneId first) {
  std::vector<BoneId> chain;
  for (BoneId b = first; b != kNoBone; b = LargestChild(c, b)) {
    chain.push_back(b);
  }
  return chain;
}

// Index of the upper arm in `chain`, searching from `first` (SPEC §3: longer
// than `ratio` × the next bone, or more than one child); -1 if none.
int FindUpperArm(const Character& c, const std::vector<BoneId>& chain,
                 int first, double ratio) {
  for (int i = first; i + 1 < static_cast<int>(chain.size()); ++i) {
    if (c.ChildCount(chain[i]) > 1) return i;
    if (c.BoneLength(chain[i]) > ratio * c.BoneLength(chain[i + 1])) return i;
  }
  return -1;
}

// Reads clavicles .. hand with the upper arm searched from chain[first].
bool ReadChain(const Character& c, const std::vector<BoneId>& chain, int first,
               double ratio, ArmBones* arm, std::string* reason) {
  const int u = FindUpperArm(c, chain, first, ratio);
  if (u < 0) {
    *reason = Named(c, chain[first]) +
              ": no bone from here outward is longer than 85 % of the next "
              "or has more than one child (no upper arm, SPEC §3)";
    return false;
  }
  *arm = ArmBones{};
  arm->clavicles.assign(chain.begin(), chain.begin() + u);
  arm->upper_arm = chain[u];
  arm->forearm = chain[u + 1];
  // parallel twist bones: the upper arm's other children
  for (int i = 0; i < c.ChildCount(arm->upper_arm); ++i) {
    const BoneId child = c.Child(arm->upper_arm, i);
    if (child != arm->forearm) arm->twist.push_back(child);
  }
  if (c.ChildCount(arm->forearm) > kMaxForearmChildren) {
    *reason = Named(c, arm->forearm) + " (forearm) has " +
              std::to_string(c.ChildCount(arm->forearm)) +
              " children; a forearm carries the hand (and at most one more)";
    return false;
  }
  BoneId hand = LargestChild(c, arm->forearm);
  if (hand == kNoBone) {
    *reason = Named(c, arm->forearm) +
              " (forearm) has no child: no hand bone (add a hand body; it "
              "may be a leaf without fingers)";
    return false;
  }
  // series twist bones: single-child bones between forearm and hand
  std::vector<BoneId> series;
  while (c.ChildCount(hand) == 1 &&
         static_cast<int>(series.size()) < kMaxSeriesTwist) {
    series.push_back(hand);
    hand = c.Child(hand, 0);
  }
  if (!series.empty() && !arm->twist.empty()) {
    *reason = Named(c, arm->upper_arm) +
              ": twist bones both in parallel and in series are not supported";
    return false;
  }
  if (!series.empty()) {
    arm->twist = series;
    arm->twist_in_series = true;
  }
  arm->hand = hand;
  return true;
}

// |log(upper arm length / forearm length)| of a reading (0 = equal).
double SegmentMismatch(const Character& c, const ArmBones& arm) {
  const Vec3 p_E = c.BonePosition(arm.forearm);
  const double upper = glm::length(p_E - c.BonePosition(arm.upper_arm));
  const double fore = glm::length(c.BonePosition(arm.hand) - p_E);
  if (upper < kTinyLength || fore < kTinyLength) return 1e9;
  return std::abs(std::log(upper / fore));
}

// Tip of a finger chain: its last bone's origin plus its length along the
// direction from its parent (or `fallback_dir`).
Vec3 FingerTip(const Character& c, const std::vector<BoneId>& chain,
               const Vec3& fallback_dir) {
  const BoneId last = chain.back();
  const Vec3 p = c.BonePosition(last);
  Vec3 dir = SafeNormalize(p - c.BonePosition(c.Parent(last)));
  if (glm::length(dir) == 0) dir = fallback_dir;
  return p + c.BoneLength(last) * dir;
}

// Finger order (thumb first, then from the thumb side outward) from the
// finger bases; sets the hand long axis and the radial (thumb) direction.
std::vector<int> OrderFingers(const std::vector<Vec3>& base, const Vec3& p_WW,
                              ArmReading* arm) {
  const int count = static_cast<int>(base.size());
  // thumb: the finger whose base is nearest the wrist
  int thumb = 0;
  for (int i = 1; i < count; ++i) {
    if (glm::length(base[i] - p_WW) < glm::length(base[thumb] - p_WW)) {
      thumb = i;
    }
  }
  std::vector<int> others;
  Vec3 centroid(0, 0, 0);
  for (int i = 0; i < count; ++i) {
    if (count > 1 && i == thumb) continue;
    others.push_back(i);
    centroid += base[i];
  }
  centroid /= static_cast<double>(others.size());
  const Vec3 long_dir = SafeNormalize(centroid - p_WW);
  if (glm::length(long_dir) > 0) arm->hand_long_W = long_dir;
  const Vec3& L = arm->hand_long_W;
  if (count > 1) {
    arm->thumb_dir_W = SafeNormalize(Orthogonal(base[thumb] - centroid, L));
    arm->has_thumb = glm::length(arm->thumb_dir_W) > 0;
  }
  // the others from the thumb side outward (index, middle, ring, little)
  const Vec3 T = arm->thumb_dir_W;
  std::stable_sort(others.begin(), others.end(), [&](int a, int b) {
    return glm::dot(base[a], T) > glm::dot(base[b], T);
  });
  // radial: along the line of the other finger bases (in the palm plane),
  // toward the thumb; with a single other finger, the thumb direction
  if (others.size() >= 2) {
    const Vec3 line = SafeNormalize(
        Orthogonal(base[others.front()] - base[others.back()], L));
    if (glm::length(line) > 0) arm->thumb_dir_W = line;
  }
  if (count > 1) others.insert(others.begin(), thumb);
  return others;
}

// Fingers (thumb first), hand long axis, thumb direction and hand length.
bool ReadHand(const Character& c, ArmReading* arm, std::string* reason) {
  ArmBones& bones = arm->bones;
  const Vec3 p_WW = c.BonePosition(bones.hand);  // wrist
  const int count = c.ChildCount(bones.hand);
  if (count > kMaxFingers) {
    *reason = Named(c, bones.hand) + " (hand) has " + std::to_string(count) +
              " children; at most 5 fingers are handled (SPEC §3)";
    return false;
  }
  arm->hand_long_W = arm->fore_dir_W;
  bones.rig.hand_len = c.BoneLength(bones.hand);
  if (count == 0) return true;
  std::vector<std::vector<BoneId>> chains;
  std::vector<Vec3> bases;
  for (int i = 0; i < count; ++i) {
    chains.push_back(MainChain(c, c.Child(bones.hand, i)));
    bases.push_back(c.BonePosition(chains.back().front()));
  }
  bones.rig.hand_len = 0;
  for (int i : OrderFingers(bases, p_WW, arm)) {
    const std::vector<BoneId>& chain = chains[i];
    const int used = std::min<int>(kMaxKnuckles, chain.size());
    bones.fingers.emplace_back(chain.begin(), chain.begin() + used);
    const Vec3 tip = FingerTip(c, chain, arm->hand_long_W);
    bones.rig.hand_len = std::max(bones.rig.hand_len, glm::length(tip - p_WW));
  }
  return true;
}

}  // namespace

ArmReading ReadArm(const Character& c, BoneId first,
                   const IdentifyOptions& options) {
  ArmReading arm;
  ArmBones& bones = arm.bones;
  const std::vector<BoneId> chain = MainChain(c, first);
  if (chain.size() < 3) {
    bones.reason = Named(c, first) + ": the arm is " +
                   (chain.size() == 1 ? std::string("a single bone")
                                      : std::string("a chain of 2 bones")) +
                   "; expected (clavicles,) upper arm, forearm and hand";
    return arm;
  }
  // the thesis reading (at least one clavicle) and one without (robots,
  // MuJoCo's sample humanoid: the upper arm hangs on the spine); when both
  // read, the one with the more similar upper arm and forearm wins
  std::string reason, ignored;
  ArmBones without;
  const bool with_ok =
      ReadChain(c, chain, 1, options.upper_arm_ratio, &bones, &reason);
  const bool without_ok =
      ReadChain(c, chain, 0, options.upper_arm_ratio, &without, &ignored);
  if (!with_ok && !without_ok) {
    bones = ArmBones{};
    bones.reason = reason;
    return arm;
  }
  if (!with_ok ||
      (without_ok && SegmentMismatch(c, without) < SegmentMismatch(c, bones))) {
    bones = without;
  }
  // rest-pose geometry
  arm.p_WS = c.BonePosition(bones.upper_arm);
  const Vec3 p_WE = c.BonePosition(bones.forearm);
  const Vec3 p_WW = c.BonePosition(bones.hand);
  bones.rig.upper_len = glm::length(p_WE - arm.p_WS);
  bones.rig.fore_len = glm::length(p_WW - p_WE);
  if (bones.rig.upper_len < kTinyLength || bones.rig.fore_len < kTinyLength) {
    const BoneId zero =
        bones.rig.upper_len < kTinyLength ? bones.upper_arm : bones.forearm;
    bones.reason = Named(c, zero) +
                   " has zero length (its child starts at "
                   "its origin); cannot be an arm segment";
    return arm;
  }
  arm.upper_dir_W = (p_WE - arm.p_WS) / bones.rig.upper_len;
  arm.fore_dir_W = (p_WW - p_WE) / bones.rig.fore_len;
  Vec3 hinge_F;
  if (c.BoneHingeAxis(bones.forearm, &hinge_F)) {
    arm.hinge_W = SafeNormalize(c.BoneRotation(bones.forearm) * hinge_F);
    arm.has_hinge = glm::length(arm.hinge_W) > 0;
  }
  if (!ReadHand(c, &arm, &reason)) {
    bones.reason = reason;
    return arm;
  }
  bones.rig.hand_thickness = options.hand_thickness > 0
                                 ? options.hand_thickness
                                 : kHandThicknessPerLength * bones.rig.hand_len;
  bones.ok = true;
  return arm;
}

namespace {

// The elbow flexion axis in world: the rest-pose bend plane when bent, else
// ⟂ the forearm so that flexion moves it to the front (then up); a host hinge
// hint replaces it, signed the same way.
Vec3 RestElbowAxisW(const ArmReading& arm, const BodyAxes& axes) {
  const Vec3& u = arm.upper_dir_W;
  const Vec3& f = arm.fore_dir_W;
  const double bend = std::acos(std::clamp(glm::dot(u, f), -1.0, 1.0));
  Vec3 axis = SafeNormalize(glm::cross(u, f));
  if (bend <= kBentElbowRad || glm::length(axis) == 0) {
    axis = SafeNormalize(glm::cross(f, axes.forward));
    if (glm::length(axis) == 0) axis = SafeNormalize(glm::cross(f, axes.up));
  }
  if (arm.has_hinge &&
      std::abs(glm::dot(arm.hinge_W, f)) < kHingeMaxCosToForearm) {
    return glm::dot(arm.hinge_W, axis) >= 0 ? arm.hinge_W : -arm.hinge_W;
  }
  return axis;
}

// Out of the back of the hand (SPEC §3 hand axes): from the thumb side when
// the hand has one, else from the elbow axis (its side of the hand in the
// rest pose), made ⟂ to the long axis.
Vec3 RestHandBackW(const ArmReading& arm, Arm side, const Vec3& elbow_axis_W,
                   const BodyAxes& axes) {
  const Vec3& L = arm.hand_long_W;
  const bool right = side == Arm::kRight;
  Vec3 back;
  if (arm.has_thumb) {
    back =
        right ? glm::cross(L, arm.thumb_dir_W) : glm::cross(arm.thumb_dir_W, L);
  } else {
    back = right ? elbow_axis_W : -elbow_axis_W;
  }
  back = SafeNormalize(Orthogonal(back, L));
  if (glm::length(back) == 0) back = SafeNormalize(glm::cross(axes.up, L));
  if (glm::length(back) == 0) back = SafeNormalize(glm::cross(axes.right, L));
  return back;
}

}  // namespace

void FinishArmRig(const Character& c, Arm side, const BodyAxes& axes,
                  ArmReading* arm) {
  ArmBones& bones = arm->bones;
  ArmRig& rig = bones.rig;
  const Quat R_WU = c.BoneRotation(bones.upper_arm);
  const Quat R_WF = c.BoneRotation(bones.forearm);
  const Quat R_WH = c.BoneRotation(bones.hand);
  const Vec3 elbow_W = RestElbowAxisW(*arm, axes);
  rig.upper_dir_U = glm::conjugate(R_WU) * arm->upper_dir_W;
  rig.fore_dir_F = glm::conjugate(R_WF) * arm->fore_dir_W;
  rig.elbow_axis_F = glm::conjugate(R_WF) * elbow_W;
  rig.R_UF_rest = glm::normalize(glm::conjugate(R_WU) * R_WF);
  rig.elbow_rest_rad = std::atan2(
      glm::dot(glm::cross(arm->upper_dir_W, arm->fore_dir_W), elbow_W),
      glm::dot(arm->upper_dir_W, arm->fore_dir_W));
  rig.R_FH_rest = glm::normalize(glm::conjugate(R_WF) * R_WH);
  rig.hand_long_H = glm::conjugate(R_WH) * arm->hand_long_W;
  rig.hand_back_H =
      glm::conjugate(R_WH) * RestHandBackW(*arm, side, elbow_W, axes);
}

}  // namespace objik::ik::skeleton_internal
