// Basic math and enum types shared by the IK layer (SPEC §1).
#ifndef OBJIK_IK_TYPES_H_
#define OBJIK_IK_TYPES_H_

#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

namespace objik::ik {

// 3-vector in metres (positions) or unitless (directions).
using Vec3 = glm::dvec3;
// Unit quaternion (w, x, y, z); glm stores it as (x, y, z, w).
using Quat = glm::dquat;

// Index of a bone in a character's hierarchy; -1 means "none".
using BoneId = int;
inline constexpr BoneId kNoBone = -1;

// What a SetBone call belongs to (SPEC §1).
enum class BoneFlag { kArm, kHand, kFingers };

// Which arm (SPEC §1, §2). kBoth is only valid for NewInteraction.
enum class Arm { kRight, kLeft, kBoth };

}  // namespace objik::ik

#endif  // OBJIK_IK_TYPES_H_
