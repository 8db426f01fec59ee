// The character hierarchy read as an undirected tree (SPEC §3 identification
// walks it from the hip, which need not be the root bone).
#include <algorithm>
#include <glm/geometric.hpp>
#include <string>
#include <vector>

#include "skeleton_internal.h"

namespace objik::ik::skeleton_internal {

std::string Named(const Character& character, BoneId bone) {
  if (bone == kNoBone) return "bone (none)";
  return "bone '" + character.BoneName(bone) + "'";
}

std::vector<BoneId> Onward(const Character& character, BoneId bone,
                           BoneId from) {
  std::vector<BoneId> out;
  const int count = character.ChildCount(bone);
  for (int i = 0; i < count; ++i) {
    const BoneId child = character.Child(bone, i);
    if (child != from) out.push_back(child);
  }
  const BoneId parent = character.Parent(bone);
  if (parent != kNoBone && parent != from) out.push_back(parent);
  return out;
}

int BranchSize(const Character& character, BoneId bone, BoneId from) {
  int size = 1;
  for (BoneId next : Onward(character, bone, from)) {
    size += BranchSize(character, next, bone);
  }
  return size;
}

std::string BranchShape(const Character& character, BoneId bone, BoneId from) {
  // AHU canonical form: sorted child shapes in brackets
  std::vector<std::string> parts;
  for (BoneId next : Onward(character, bone, from)) {
    parts.push_back(BranchShape(character, next, bone));
  }
  std::sort(parts.begin(), parts.end());
  std::string shape = "(";
  for (const std::string& part : parts) shape += part;
  return shape + ")";
}

BoneId LargestOnward(const Character& character, BoneId bone, BoneId from) {
  BoneId best = kNoBone;
  int best_size = 0;
  for (BoneId next : Onward(character, bone, from)) {
    const int size = BranchSize(character, next, bone);
    if (size > best_size) {
      best = next;
      best_size = size;
    }
  }
  return best;
}

Vec3 SafeNormalize(const Vec3& v) {
  const double length = glm::length(v);
  return length > kTinyLength ? v / length : Vec3(0, 0, 0);
}

Vec3 Orthogonal(const Vec3& v, const Vec3& u) { return v - glm::dot(v, u) * u; }

}  // namespace objik::ik::skeleton_internal
