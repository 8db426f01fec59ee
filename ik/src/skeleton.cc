// Skeleton identification (SPEC §3): the spine walk, left and right, the
// body axes. Arms: skeleton_arm.cc; facing: skeleton_facing.cc.
#include "objik/ik/skeleton.h"

#include <algorithm>
#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>
#include <string>
#include <vector>

#include "skeleton_internal.h"

namespace objik::ik {
namespace {

using skeleton_internal::ArmReading;
using skeleton_internal::BranchShape;
using skeleton_internal::BranchSize;
using skeleton_internal::FacingSign;
using skeleton_internal::FinishArmRig;
using skeleton_internal::LargestOnward;
using skeleton_internal::Named;
using skeleton_internal::Onward;
using skeleton_internal::Orthogonal;
using skeleton_internal::ReadArm;
using skeleton_internal::SafeNormalize;

// A spine bone branches (carries limbs) with more than this many onward
// bones (SPEC §3: "more than 2 children").
constexpr int kBranchingChildren = 2;

// What one walk up the spine found.
struct SpineWalk {
  bool ok = false;
  std::string reason;
  int branchings = 0;  // branching spine bones met (<= 2 used)
  BoneId legs_bone = kNoBone;
  BoneId arms_bone = kNoBone;
  std::vector<BoneId> leg_roots;  // first bone of each leg
  std::vector<BoneId> arm_roots;  // first bone of each arm
  std::vector<BoneId> spine;      // above the legs bone up to the head
  std::vector<BoneId> visited;    // the path walked, from the start
};

// The limbs at a branching spine bone and the spine's continuation.
struct Branches {
  BoneId limb[2] = {kNoBone, kNoBone};
  BoneId next = kNoBone;  // the spine onward (largest remaining branch)
};

// Limbs = the largest pair of branches with the same shape (mirror images);
// without one, by size: arms are the two largest branches, legs the next two
// after the largest (the spine above the hip carries the arms).
Branches SplitBranches(const Character& c, BoneId bone, BoneId from,
                       bool arms) {
  const std::vector<BoneId> onward = Onward(c, bone, from);
  const int n = static_cast<int>(onward.size());
  std::vector<int> size(n);
  std::vector<std::string> shape(n);
  for (int i = 0; i < n; ++i) {
    size[i] = BranchSize(c, onward[i], bone);
    shape[i] = BranchShape(c, onward[i], bone);
  }
  int a = -1, b = -1;
  for (int i = 0; i < n; ++i) {
    for (int j = i + 1; j < n; ++j) {
      if (shape[i] == shape[j] && (a < 0 || size[i] > size[a])) a = i, b = j;
    }
  }
  std::vector<int> order(n);
  for (int i = 0; i < n; ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(),
                   [&](int x, int y) { return size[x] > size[y]; });
  if (a < 0) {
    a = arms ? order[0] : order[1];
    b = arms ? order[1] : order[2];
  }
  Branches out;
  out.limb[0] = onward[std::min(a, b)];
  out.limb[1] = onward[std::max(a, b)];
  for (int i : order) {
    if (i != a && i != b) {
      out.next = onward[i];
      break;
    }
  }
  return out;
}

// Walks up the spine from `start` (SPEC §3): the first spine bone with more
// than 2 onward bones carries the legs, the next the arms. `legless`: the
// first one carries the arms (a rig without legs).
SpineWalk WalkSpine(const Character& c, BoneId start, bool legless) {
  SpineWalk walk;
  walk.branchings = legless ? 1 : 0;
  bool in_spine = legless;
  BoneId prev = kNoBone;
  for (BoneId cur = start; cur != kNoBone;) {
    walk.visited.push_back(cur);
    if (in_spine) walk.spine.push_back(cur);
    BoneId next = LargestOnward(c, cur, prev);
    const int onward = static_cast<int>(Onward(c, cur, prev).size());
    if (onward > kBranchingChildren && walk.branchings < 2) {
      const Branches split = SplitBranches(c, cur, prev, walk.branchings == 1);
      if (walk.branchings == 0) {
        walk.legs_bone = cur;
        walk.leg_roots = {split.limb[0], split.limb[1]};
        in_spine = true;
      } else {
        walk.arms_bone = cur;
        walk.arm_roots = {split.limb[0], split.limb[1]};
      }
      ++walk.branchings;
      next = split.next;
    }
    prev = cur;
    cur = next;
  }
  if (walk.branchings == 0) {
    walk.reason = Named(c, start) +
                  ": no spine bone from here up has more than 2 children "
                  "(the legs and the arms branch off such bones, SPEC §3)";
  } else if (walk.arms_bone == kNoBone) {
    walk.reason = Named(c, walk.legs_bone) +
                  " carries the legs, but no spine bone above it has more "
                  "than 2 children (no bone carries the arms, SPEC §3)";
  } else {
    walk.ok = true;
  }
  return walk;
}

// Direction of the arms bone (SPEC §3 body y): toward the next spine bone
// up, else from the spine bone below it; zero if the origins coincide.
Vec3 ArmsBoneDirection(const Character& c, const SpineWalk& walk) {
  const Vec3 p = c.BonePosition(walk.arms_bone);
  const auto at =
      std::find(walk.visited.begin(), walk.visited.end(), walk.arms_bone);
  for (auto it = at + 1; it != walk.visited.end(); ++it) {
    const Vec3 d = SafeNormalize(c.BonePosition(*it) - p);
    if (glm::length(d) > 0) return d;
  }
  for (auto it = at; it != walk.visited.begin();) {
    --it;
    const Vec3 d = SafeNormalize(p - c.BonePosition(*it));
    if (glm::length(d) > 0) return d;
  }
  return Vec3(0, 0, 0);
}

// The body axes and which reading is the right arm (0 or 1); false with
// `sk->reason` when up or the front cannot be told.
bool SolveAxes(const Character& c, const SpineWalk& walk, bool legless,
               const ArmReading arms[2], Skeleton* sk, int* right) {
  const Vec3 across = arms[0].p_WS - arms[1].p_WS;
  const Vec3 s = SafeNormalize(across);
  if (glm::length(s) == 0) {
    sk->reason = Named(c, arms[0].bones.upper_arm) + " and " +
                 Named(c, arms[1].bones.upper_arm) +
                 ": the shoulders coincide; cannot tell left from right";
    return false;
  }
  const Vec3 up = SafeNormalize(Orthogonal(ArmsBoneDirection(c, walk), s));
  if (glm::length(up) == 0) {
    sk->reason = Named(c, walk.arms_bone) +
                 ": its direction lies along the shoulder line (or has zero "
                 "length); cannot tell up (SPEC §3)";
    return false;
  }
  const Vec3 p_WA = c.BonePosition(walk.arms_bone);
  if (legless && glm::dot(arms[0].p_WS + arms[1].p_WS - 2.0 * p_WA, up) < 0) {
    sk->reason = Named(c, walk.arms_bone) +
                 ": the only limbs branch off below it (legs, no arms)";
    return false;
  }
  std::string cue;
  const int sign = FacingSign(c, walk.legs_bone, walk.leg_roots, arms,
                              glm::cross(up, s), &cue);
  if (sign == 0) {
    sk->reason = Named(c, walk.arms_bone) + ": " + cue;
    return false;
  }
  *right = sign > 0 ? 0 : 1;
  BodyAxes& axes = sk->axes_rest;
  axes.right = sign > 0 ? s : -s;
  axes.up = up;
  axes.forward = glm::cross(up, axes.right);
  return true;
}

// One identification from a given spine start; `walk_out` gets the walk.
Skeleton IdentifyFrom(const Character& c, BoneId start, bool legless,
                      const IdentifyOptions& options, SpineWalk* walk_out) {
  Skeleton sk;
  sk.root = c.RootBone();
  SpineWalk& walk = *walk_out;
  walk = WalkSpine(c, start, legless);
  sk.spine = walk.spine;
  sk.legs_bone = walk.legs_bone;
  sk.arms_bone = walk.arms_bone;
  if (!walk.ok) {
    sk.reason = walk.reason;
    return sk;
  }
  ArmReading arms[2];
  for (int i = 0; i < 2; ++i) {
    if (c.Parent(walk.arms_bone) == walk.arm_roots[i]) {
      sk.reason = Named(c, walk.arm_roots[i]) +
                  ": an arm that is the parent of the arms bone is not "
                  "supported (root the rig at the hip or the chest)";
      return sk;
    }
    arms[i] = ReadArm(c, walk.arm_roots[i], options);
    sk.arms[i] = arms[i].bones;
  }
  for (int i = 0; i < 2; ++i) {
    if (!arms[i].bones.ok) {
      sk.reason = arms[i].bones.reason;
      return sk;
    }
  }
  int right = 0;
  if (!SolveAxes(c, walk, legless, arms, &sk, &right)) return sk;
  FinishArmRig(c, Arm::kRight, sk.axes_rest, &arms[right]);
  FinishArmRig(c, Arm::kLeft, sk.axes_rest, &arms[1 - right]);
  sk.arms[ArmIndex(Arm::kRight)] = arms[right].bones;
  sk.arms[ArmIndex(Arm::kLeft)] = arms[1 - right].bones;
  // constant parts: the axes in the arms bone's frame, up in the character's
  const Quat R_AW = glm::conjugate(c.BoneRotation(sk.arms_bone));
  sk.axes_in_arms_bone = {R_AW * sk.axes_rest.right, R_AW * sk.axes_rest.up,
                          R_AW * sk.axes_rest.forward};
  sk.up_rest = sk.axes_rest.up;
  sk.up_in_character = glm::conjugate(c.Rotation()) * sk.up_rest;
  sk.ok = true;
  return sk;
}

}  // namespace

Skeleton IdentifySkeleton(const Character& character,
                          const IdentifyOptions& options) {
  if (character.BoneCount() == 0) {
    Skeleton sk;
    sk.reason = "the character has no bones";
    return sk;
  }
  // the thesis: the root is the hip
  const BoneId root = character.RootBone();
  SpineWalk walk;
  Skeleton first = IdentifyFrom(character, root, false, options, &walk);
  if (first.ok) return first;
  // beyond the thesis: the hip is a branching bone elsewhere on that path
  // (a rig rooted at the torso); the spine is then walked through parents
  if (walk.branchings < 2) {
    const std::vector<BoneId> path = walk.visited;
    for (BoneId start : path) {
      if (start == root || Onward(character, start, kNoBone).size() <= 2) {
        continue;
      }
      SpineWalk other;
      Skeleton sk = IdentifyFrom(character, start, false, options, &other);
      if (sk.ok) return sk;
    }
    // a rig without legs: its one branching spine bone carries the arms
    if (walk.branchings == 1) {
      Skeleton sk = IdentifyFrom(character, root, true, options, &walk);
      if (sk.ok) return sk;
    }
  }
  return first;
}

BodyAxes CurrentBodyAxes(const Skeleton& skeleton, const Character& character) {
  if (!skeleton.ok || skeleton.arms_bone == kNoBone) return skeleton.axes_rest;
  const Quat R_WA = character.BoneRotation(skeleton.arms_bone);
  const BodyAxes& a = skeleton.axes_in_arms_bone;
  return {R_WA * a.right, R_WA * a.up, R_WA * a.forward};
}

}  // namespace objik::ik
