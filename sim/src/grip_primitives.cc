// Reading grip sites into ik::Primitive (CONTRACT.md "Grasp primitives").
#include <string>
#include <vector>

#include "objik/sim/errors.h"
#include "objik/sim/mj_math.h"
#include "objik/sim/mujoco_object.h"

namespace objik::sim {
namespace {

bool StartsWith(const std::string& text, const char* prefix) {
  return text.rfind(prefix, 0) == 0;
}

// Primitive type of a grip site; throws for a site type that fits none.
ik::PrimitiveType TypeOf(const Scene& scene, int site, const std::string& name) {
  if (StartsWith(name, "grip_edge")) return ik::PrimitiveType::kEdge;
  if (StartsWith(name, "grip_button")) return ik::PrimitiveType::kButton;
  switch (scene.model()->site_type[site]) {
    case mjGEOM_CYLINDER:
    case mjGEOM_CAPSULE:
      return ik::PrimitiveType::kCylinder;
    case mjGEOM_SPHERE:
      return ik::PrimitiveType::kSphere;
    case mjGEOM_BOX:
      return ik::PrimitiveType::kBox;
    default:
      throw SceneError("scene '" + scene.path() + "': site '" + name +
                       "' has a type no primitive uses; expected cylinder, "
                       "capsule, sphere or box, or a name starting "
                       "'grip_edge' or 'grip_button'");
  }
}

// Names of the size values each primitive uses (CONTRACT.md).
std::vector<const char*> SizeNames(ik::PrimitiveType type) {
  switch (type) {
    case ik::PrimitiveType::kCylinder:
      return {"radius (size[0])", "half length (size[1])"};
    case ik::PrimitiveType::kSphere:
      return {"radius (size[0])"};
    case ik::PrimitiveType::kBox:
      return {"half extent x (size[0])", "half extent y (size[1])",
              "half extent z (size[2])"};
    case ik::PrimitiveType::kEdge:
      return {"half length (size[0])"};
    case ik::PrimitiveType::kButton:
      return {};
  }
  return {};
}

}  // namespace

std::vector<ik::Primitive> GripPrimitives(const Scene& scene, int body) {
  const mjModel* m = scene.model();
  std::vector<ik::Primitive> primitives;
  for (int site = 0; site < m->nsite; ++site) {
    if (m->site_bodyid[site] != body) continue;
    const std::string name = scene.SiteName(site);
    if (!StartsWith(name, "grip")) continue;
    ik::Primitive primitive;
    primitive.type = TypeOf(scene, site, name);
    primitive.name = name;
    primitive.p_OP = ToVec3(m->site_pos + 3 * site);
    primitive.R_OP = ToQuat(m->site_quat + 4 * site);
    const std::vector<const char*> fields = SizeNames(primitive.type);
    for (size_t i = 0; i < fields.size(); ++i) {
      const double value = m->site_size[3 * site + i];
      if (!(value > 0)) {
        throw SceneError("scene '" + scene.path() + "': site '" + name +
                         "' on body '" + scene.BodyName(body) + "' has " +
                         fields[i] + " " + std::to_string(value) +
                         "; expected > 0");
      }
      primitive.size[i] = value;
    }
    primitives.push_back(std::move(primitive));
  }
  return primitives;
}

}  // namespace objik::sim
