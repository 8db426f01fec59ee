// The catch grip (catch_grip.h).
#include "objik/ik/catch_grip.h"

#include <cmath>
#include <glm/geometric.hpp>
#include <glm/gtx/quaternion.hpp>

namespace objik::ik {

CatchGrip CatchGripOf(const Primitive& primitive, const Quat& R_WO,
                      const Vec3& back_W) {
  CatchGrip grip{primitive, 0};
  const double len = glm::length(back_W);
  if (primitive.type != PrimitiveType::kSphere || !(len > 1e-9)) return grip;
  // a primitive frame whose z is back_W, in the object frame
  const Quat R_WP = glm::rotation(Vec3(0, 0, 1), back_W / len);
  grip.primitive.R_OP = glm::normalize(glm::conjugate(R_WO) * R_WP);
  grip.direction = 1;
  return grip;
}

Vec3 CatchNormal(const Vec3& incoming_W, int i) {
  if (i <= 0) return incoming_W;
  const int ring = (i - 1) / kCatchAzimuths;
  const double tilt = kCatchTiltsDeg[ring] * M_PI / 180;
  const double azimuth = 2 * M_PI * ((i - 1) % kCatchAzimuths) / kCatchAzimuths;
  // two unit vectors perpendicular to incoming_W
  const Vec3 helper =
      std::abs(incoming_W.z) < 0.9 ? Vec3(0, 0, 1) : Vec3(1, 0, 0);
  const Vec3 u = glm::normalize(glm::cross(incoming_W, helper));
  const Vec3 w = glm::cross(incoming_W, u);
  const Vec3 side = std::cos(azimuth) * u + std::sin(azimuth) * w;
  return std::cos(tilt) * incoming_W + std::sin(tilt) * side;
}

}  // namespace objik::ik
