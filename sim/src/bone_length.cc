#include "objik/sim/bone_length.h"

#include <glm/geometric.hpp>
#include <algorithm>
#include <cmath>

#include "objik/sim/mj_math.h"

namespace objik::sim {
namespace {

constexpr double kTinyOffset = 1e-9;

// How far a geom reaches along unit direction `dir` of its body frame.
double GeomReach(const mjModel* m, int geom, const ik::Vec3& dir) {
  const ik::Quat R_BG = ToQuat(m->geom_quat + 4 * geom);
  const ik::Vec3 d = glm::conjugate(R_BG) * dir;  // in the geom frame
  const mjtNum* s = m->geom_size + 3 * geom;
  double support = 0;
  switch (m->geom_type[geom]) {
    case mjGEOM_SPHERE:
      support = s[0];
      break;
    case mjGEOM_CAPSULE:
      support = std::abs(d.z) * s[1] + s[0];
      break;
    case mjGEOM_CYLINDER:
      support = std::abs(d.z) * s[1] + s[0] * std::sqrt(1 - d.z * d.z);
      break;
    case mjGEOM_BOX:
      support = std::abs(d.x) * s[0] + std::abs(d.y) * s[1] + std::abs(d.z) * s[2];
      break;
    case mjGEOM_ELLIPSOID:
      support = glm::length(ik::Vec3(d.x * s[0], d.y * s[1], d.z * s[2]));
      break;
    default:
      support = m->geom_rbound[geom];
  }
  return glm::dot(ToVec3(m->geom_pos + 3 * geom), dir) + support;
}

double LeafLength(const mjModel* m, int body) {
  const ik::Vec3 offset = ToVec3(m->body_pos + 3 * body);
  const int first = m->body_geomadr[body];
  const int count = m->body_geomnum[body];
  if (count == 0 || first < 0) return 0;
  double reach = 0;
  if (glm::length(offset) > kTinyOffset) {
    // direction from the parent, in this body's frame
    const ik::Vec3 dir = glm::conjugate(ToQuat(m->body_quat + 4 * body)) *
                         glm::normalize(offset);
    for (int g = first; g < first + count; ++g) {
      reach = std::max(reach, GeomReach(m, g, dir));
    }
    return reach;
  }
  for (int g = first; g < first + count; ++g) {
    reach = std::max(reach, glm::length(ToVec3(m->geom_pos + 3 * g)) +
                                m->geom_rbound[g]);
  }
  return reach;
}

}  // namespace

double BodyBoneLength(const mjModel* m, int body) {
  double farthest = -1;
  for (int child = body + 1; child < m->nbody; ++child) {
    if (m->body_parentid[child] != body) continue;
    farthest = std::max(farthest, glm::length(ToVec3(m->body_pos + 3 * child)));
  }
  return farthest >= 0 ? farthest : LeafLength(m, body);
}

}  // namespace objik::sim
