// Grasp primitives as the object interface hands them over (SPEC §1, §4).
#ifndef OBJIK_IK_PRIMITIVE_H_
#define OBJIK_IK_PRIMITIVE_H_

#include <array>
#include <string>

#include "objik/ik/types.h"

namespace objik::ik {

// The five primitive kinds of SPEC §4.
enum class PrimitiveType { kCylinder, kSphere, kBox, kEdge, kButton };

// A primitive fixed in its object's frame O.
struct Primitive {
  PrimitiveType type = PrimitiveType::kSphere;
  std::string name;      // e.g. the MJCF site name; for reports only
  Vec3 p_OP{0.0};        // primitive origin in the object frame [m]
  Quat R_OP{1, 0, 0, 0};  // primitive frame in the object frame
  // Size values [m]: cylinder (radius, half length); sphere (radius); box
  // (half extents x, y, z); edge (half length); button (unused).
  std::array<double, 3> size{0, 0, 0};
};

// Returns "cylinder", "sphere", "box", "edge" or "button".
const char* PrimitiveTypeName(PrimitiveType type);

// Number of size values a primitive of this type uses (0..3).
int PrimitiveSizeCount(PrimitiveType type);

}  // namespace objik::ik

#endif  // OBJIK_IK_PRIMITIVE_H_
