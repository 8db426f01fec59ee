// Which way a character faces, from its geometry only (never from names):
// decides which arm is the right one (beyond SPEC §3).
#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <string>
#include <vector>

#include "skeleton_internal.h"

namespace objik::ik::skeleton_internal {
namespace {

// Toe tips ahead of the hip joints by more than this fraction of the leg's
// length tell the front (rest poses stand on flat feet).
constexpr double kFeetAheadMin = 0.05;
// Thumbs, bent elbows and hinge hints tell the front when their mean cosine
// with the candidate forward axis is beyond this.
constexpr double kDirectionCueMin = 0.3;

int SignBeyond(double value, double min) {
  if (value > min) return 1;
  if (value < -min) return -1;
  return 0;
}

// Mean over the legs of (toe tip − hip) · normal / leg length.
int FeetCue(const Character& c, BoneId legs_bone,
            const std::vector<BoneId>& leg_roots, const Vec3& normal) {
  if (legs_bone == kNoBone || leg_roots.empty()) return 0;
  double ahead = 0, length = 0;
  for (BoneId root : leg_roots) {
    const Vec3 p_hip = c.BonePosition(root);
    Vec3 p_last = p_hip, dir_last(0, 0, 0);
    BoneId from = legs_bone, leaf = root;
    for (BoneId b = root; b != kNoBone;) {
      const Vec3 p = c.BonePosition(b);
      length += glm::length(p - p_last);
      if (glm::length(p - p_last) > kTinyLength) {
        dir_last = SafeNormalize(p - p_last);
      }
      p_last = p;
      leaf = b;
      const BoneId next = LargestOnward(c, b, from);
      from = b;
      b = next;
    }
    // the leaf reaches on along its direction (a toe, or the foot itself)
    const Vec3 tip = p_last + c.BoneLength(leaf) * dir_last;
    length += c.BoneLength(leaf);
    ahead += glm::dot(tip - p_hip, normal);
  }
  return length > kTinyLength ? SignBeyond(ahead / length, kFeetAheadMin) : 0;
}

int ThumbCue(const ArmReading arms[2], const Vec3& normal) {
  double sum = 0;
  int count = 0;
  for (int i = 0; i < 2; ++i) {
    if (!arms[i].has_thumb) continue;
    sum += glm::dot(arms[i].thumb_dir_W, normal);
    ++count;
  }
  return count > 0 ? SignBeyond(sum / count, kDirectionCueMin) : 0;
}

// A bent rest-pose elbow flexes toward the front.
int ElbowBendCue(const ArmReading arms[2], const Vec3& normal) {
  double sum = 0;
  int count = 0;
  for (int i = 0; i < 2; ++i) {
    const Vec3& u = arms[i].upper_dir_W;
    const Vec3& f = arms[i].fore_dir_W;
    const double bend = std::acos(std::clamp(glm::dot(u, f), -1.0, 1.0));
    if (bend <= kBentElbowRad) continue;
    sum += glm::dot(SafeNormalize(Orthogonal(f, u)), normal);
    ++count;
  }
  return count > 0 ? SignBeyond(sum / count, kDirectionCueMin) : 0;
}

// The host's hinge: a positive rotation is taken to be flexion (as in the
// project's humanoid); the weakest cue, used last.
int HingeCue(const ArmReading arms[2], const Vec3& normal) {
  double sum = 0;
  int count = 0;
  for (int i = 0; i < 2; ++i) {
    if (!arms[i].has_hinge) continue;
    const Vec3 motion =
        SafeNormalize(glm::cross(arms[i].hinge_W, arms[i].fore_dir_W));
    if (glm::length(motion) == 0) continue;
    sum += glm::dot(motion, normal);
    ++count;
  }
  return count > 0 ? SignBeyond(sum / count, kDirectionCueMin) : 0;
}

}  // namespace

int FacingSign(const Character& c, BoneId legs_bone,
               const std::vector<BoneId>& leg_roots, const ArmReading arms[2],
               const Vec3& normal, std::string* cue) {
  if (int s = FeetCue(c, legs_bone, leg_roots, normal); s != 0) {
    *cue = "feet";
    return s;
  }
  if (int s = ThumbCue(arms, normal); s != 0) {
    *cue = "thumbs";
    return s;
  }
  if (int s = ElbowBendCue(arms, normal); s != 0) {
    *cue = "bent elbows";
    return s;
  }
  if (int s = HingeCue(arms, normal); s != 0) {
    *cue = "elbow hinge hints";
    return s;
  }
  *cue =
      "cannot tell front from back: no toes ahead of the hips, no thumbs, "
      "no bent elbows and no elbow hinge hints in the rest pose";
  return 0;
}

}  // namespace objik::ik::skeleton_internal
