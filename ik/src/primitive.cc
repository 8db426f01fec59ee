#include "objik/ik/primitive.h"

namespace objik::ik {

const char* PrimitiveTypeName(PrimitiveType type) {
  switch (type) {
    case PrimitiveType::kCylinder:
      return "cylinder";
    case PrimitiveType::kSphere:
      return "sphere";
    case PrimitiveType::kBox:
      return "box";
    case PrimitiveType::kEdge:
      return "edge";
    case PrimitiveType::kButton:
      return "button";
  }
  return "unknown";
}

int PrimitiveSizeCount(PrimitiveType type) {
  switch (type) {
    case PrimitiveType::kCylinder:
      return 2;
    case PrimitiveType::kSphere:
      return 1;
    case PrimitiveType::kBox:
      return 3;
    case PrimitiveType::kEdge:
      return 1;
    case PrimitiveType::kButton:
      return 0;
  }
  return 0;
}

}  // namespace objik::ik
