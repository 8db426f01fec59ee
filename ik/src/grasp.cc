// GraspJob: validation, the primitive dispatch and the wrist rule (SPEC §4).
#include "objik/ik/grasp.h"

#include <cmath>
#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>

#include "grasp_internal.h"
#include "validate_util.h"

namespace objik::ik {
namespace {

using grasp_internal::GraspFrame;

using internal::IsFinite;
using internal::IsUnit;
using internal::kUnitTolerance;

// NearestGraspVariant: how much nearer (cosine sum) another alternative
// must be to replace the current one.
constexpr double kNearerBy = 1e-9;

bool AxesValid(const BodyAxes& axes) {
  return IsUnit(axes.right) && IsUnit(axes.up) && IsUnit(axes.forward) &&
         std::abs(glm::dot(axes.right, axes.up)) < kUnitTolerance &&
         std::abs(glm::dot(axes.right, axes.forward)) < kUnitTolerance &&
         std::abs(glm::dot(axes.up, axes.forward)) < kUnitTolerance;
}

bool SizesValid(const Primitive& primitive) {
  const int count = PrimitiveSizeCount(primitive.type);
  for (int i = 0; i < count; ++i) {
    if (!std::isfinite(primitive.size[i]) || primitive.size[i] <= 0) {
      return false;
    }
  }
  return true;
}

bool IndexValid(const IndexFinger& index) {
  for (int k = 0; k < 3; ++k) {
    if (!std::isfinite(index.len_m[k]) || index.len_m[k] <= 0) return false;
    if (!std::isfinite(index.flex_deg[k])) return false;
  }
  return std::isfinite(index.mcp_long_m) && std::isfinite(index.mcp_radial_m) &&
         std::isfinite(index.mcp_back_m);
}

// True when the shoulder point s_P (primitive frame) lies inside the solid.
bool ShoulderInside(const Primitive& primitive, const Vec3& s_P) {
  const auto& size = primitive.size;
  switch (primitive.type) {
    case PrimitiveType::kCylinder:
      return std::hypot(s_P.x, s_P.y) <= size[0] && std::abs(s_P.z) <= size[1];
    case PrimitiveType::kSphere:
      return glm::length(s_P) <= size[0];
    case PrimitiveType::kBox:
      return std::abs(s_P.x) <= size[0] && std::abs(s_P.y) <= size[1] &&
             std::abs(s_P.z) <= size[2];
    default:
      return false;  // edge and button are 2-D
  }
}

}  // namespace

Vec3 HandThumbAxis(Arm arm, const Vec3& hand_long, const Vec3& hand_back) {
  return arm == Arm::kLeft ? glm::cross(hand_long, hand_back)
                           : glm::cross(hand_back, hand_long);
}

int GraspVariantCount(const GraspJob& job) {
  switch (job.primitive.type) {
    case PrimitiveType::kCylinder:
      return kCylinderTiltSides * static_cast<int>(kCylinderPivotDrops.size());
    case PrimitiveType::kBox:
      return grasp_internal::BoxIsOneHand(job) ? kBoxOneHandVariants : 1;
    default:
      return 1;
  }
}

int NearestGraspVariant(const GraspJob& job, const Vec3& long_O,
                        const Vec3& back_O) {
  // the sum of the two axes' cosines, in the object frame (-inf: refused)
  const Quat R_OW = glm::conjugate(job.R_WO);
  const auto score = [&](int variant) {
    GraspJob each = job;
    each.variant = variant;
    const GraspResult r = each.Run();
    if (r.status != IkStatus::kOk) return -HUGE_VAL;
    return glm::dot(R_OW * r.hand_long_W, long_O) +
           glm::dot(R_OW * r.hand_back_W, back_O);
  };
  // job.variant stays unless another is nearer by more than a rounding
  int nearest = job.variant;
  double best = score(job.variant) + kNearerBy;
  for (int v = 0; v < GraspVariantCount(job); ++v) {
    const double s = v == job.variant ? -HUGE_VAL : score(v);
    if (s > best) {
      best = s;
      nearest = v;
    }
  }
  return nearest;
}

bool GraspJob::Validate() const {
  if (arm != Arm::kRight && arm != Arm::kLeft) return false;
  if (!IsFinite(p_WO) || !IsFinite(primitive.p_OP) || !IsFinite(p_WS)) {
    return false;
  }
  if (!IsUnit(R_WO) || !IsUnit(primitive.R_OP) || !AxesValid(axes)) {
    return false;
  }
  if (!(upper_len > 0) || !(hand_len > 0) || !(hand_thickness >= 0) ||
      !std::isfinite(upper_len) || !std::isfinite(hand_len) ||
      !std::isfinite(hand_thickness)) {
    return false;
  }
  if (!SizesValid(primitive)) return false;
  if (variant < 0 || variant >= GraspVariantCount(*this)) return false;
  if (primitive.type == PrimitiveType::kButton && !IndexValid(index)) {
    return false;
  }
  // the primitive must not sit at (or around) the shoulder
  const Quat R_WP = R_WO * primitive.R_OP;
  const Vec3 p_WP = p_WO + R_WO * primitive.p_OP;
  if (glm::length(p_WP - p_WS) < kMinShoulderDistance_m) return false;
  return !ShoulderInside(primitive, glm::conjugate(R_WP) * (p_WS - p_WP));
}

GraspResult GraspJob::Run() const {
  GraspResult result;
  if (!Validate()) return result;

  // the primitive in the world and this arm's outward direction
  GraspFrame frame;
  const Quat R_WP = glm::normalize(R_WO * primitive.R_OP);
  frame.p_WP = p_WO + R_WO * primitive.p_OP;
  frame.x = R_WP * Vec3(1, 0, 0);
  frame.y = R_WP * Vec3(0, 1, 0);
  frame.z = R_WP * Vec3(0, 0, 1);
  frame.outward = arm == Arm::kLeft ? -axes.right : axes.right;

  // contact point and hand axes, by primitive type
  switch (primitive.type) {
    case PrimitiveType::kCylinder:
      grasp_internal::CylinderGrasp(*this, frame, &result);
      break;
    case PrimitiveType::kSphere:
      grasp_internal::SphereGrasp(*this, frame, &result);
      break;
    case PrimitiveType::kBox:
      grasp_internal::BoxGrasp(*this, frame, &result);
      break;
    case PrimitiveType::kEdge:
      grasp_internal::EdgeGrasp(*this, frame, &result);
      break;
    case PrimitiveType::kButton:
      grasp_internal::ButtonGrasp(*this, frame, &result);
      break;
  }
  if (primitive.type != PrimitiveType::kButton) result.p_WI = result.p_WC;

  // wrist target: back along the long axis, out along the back-of-hand axis
  result.p_WT = result.p_WC - kWristBackFactor * hand_len * result.hand_long_W +
                kWristOutFactor * hand_thickness * result.hand_back_W;
  result.status = IkStatus::kOk;
  return result;
}

}  // namespace objik::ik
