// Conversions between MuJoCo arrays (w-first quaternions) and GLM types.
#ifndef OBJIK_SIM_MJ_MATH_H_
#define OBJIK_SIM_MJ_MATH_H_

#include <mujoco/mujoco.h>

#include "objik/ik/types.h"

namespace objik::sim {

// Reads a 3-vector from a MuJoCo array.
inline ik::Vec3 ToVec3(const mjtNum* v) { return ik::Vec3(v[0], v[1], v[2]); }
// Reads a MuJoCo quaternion (w, x, y, z).
inline ik::Quat ToQuat(const mjtNum* q) {
  return glm::normalize(ik::Quat(q[0], q[1], q[2], q[3]));
}
// Writes a 3-vector into a MuJoCo array.
inline void FromVec3(const ik::Vec3& v, mjtNum* out) {
  out[0] = v.x;
  out[1] = v.y;
  out[2] = v.z;
}
// Writes a quaternion as MuJoCo's (w, x, y, z).
inline void FromQuat(const ik::Quat& q, mjtNum* out) {
  out[0] = q.w;
  out[1] = q.x;
  out[2] = q.y;
  out[3] = q.z;
}

}  // namespace objik::sim

#endif  // OBJIK_SIM_MJ_MATH_H_
