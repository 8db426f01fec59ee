#include "objik/sim/render/decor.h"

#include <cstring>

namespace objik::sim {
namespace {

constexpr Rgba kAxisRgba[3] = {{0.9f, 0.1f, 0.1f, 1.0f},
                               {0.1f, 0.8f, 0.1f, 1.0f},
                               {0.1f, 0.2f, 0.95f, 1.0f}};
constexpr Rgba kButtonArrowRgba = {1.0f, 0.6f, 0.1f, 0.9f};

// Appends geoms to a scene without ever passing maxgeom.
class GeomWriter {
 public:
  explicit GeomWriter(mjvScene* scene) : scene_(scene) {}

  // The next free geom, initialised as decor with `rgba`; nullptr (and one
  // more dropped) when the scene is full.
  mjvGeom* Next(int type, const Rgba& rgba) {
    if (scene_->ngeom >= scene_->maxgeom) {
      ++count_.dropped;
      return nullptr;
    }
    mjvGeom* geom = scene_->geoms + scene_->ngeom++;
    mjv_initGeom(geom, type, nullptr, nullptr, nullptr, rgba.data());
    geom->category = mjCAT_DECOR;
    geom->objtype = mjOBJ_UNKNOWN;
    geom->objid = -1;
    geom->transparent = rgba[3] < 1.0f;
    ++count_.added;
    return geom;
  }

  // A connector (arrow, capsule, line) between two points.
  void Connector(int type, double width, const ik::Vec3& a, const ik::Vec3& b,
                 const Rgba& rgba) {
    if (mjvGeom* geom = Next(type, rgba)) {
      mjv_makeConnector(geom, type, width, a.x, a.y, a.z, b.x, b.y, b.z);
    }
  }

  // A shape with a pose; `mat` is row-major (MuJoCo's xmat), nullptr: identity.
  void Shape(int type, const mjtNum size[3], const mjtNum pos[3],
             const mjtNum mat[9], const Rgba& rgba, const char* label = "") {
    if (mjvGeom* geom = Next(type, rgba)) {
      mjtNum identity[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
      mjv_initGeom(geom, type, size, pos, mat ? mat : identity, rgba.data());
      geom->category = mjCAT_DECOR;
      geom->transparent = rgba[3] < 1.0f;
      std::strncpy(geom->label, label, sizeof(geom->label) - 1);
    }
  }

  const DecorCount& count() const { return count_; }

 private:
  mjvScene* scene_;
  DecorCount count_;
};

bool StartsWith(const char* text, const char* prefix) {
  return std::strncmp(text, prefix, std::strlen(prefix)) == 0;
}

// Column `c` of a row-major 3x3 matrix.
ik::Vec3 Column(const mjtNum* mat, int c) {
  return {mat[c], mat[3 + c], mat[6 + c]};
}

void AddEdge(const ik::Vec3& p, const mjtNum* mat, const mjtNum* size,
             GeomWriter* out) {
  const ik::Vec3 half = size[0] * Column(mat, 0);
  out->Connector(mjGEOM_CAPSULE, kGripEdgeRadius, p - half, p + half,
                 kGripRgba);
}

void AddButton(const ik::Vec3& p, const mjtNum* pos, const mjtNum* mat,
               GeomWriter* out) {
  const mjtNum size[3] = {kGripButtonRadius, 0, 0};
  out->Shape(mjGEOM_SPHERE, size, pos, mat, kGripRgba);
  out->Connector(mjGEOM_ARROW, 0.25 * kGripButtonRadius, p,
                 p + kGripButtonArrow * Column(mat, 2), kButtonArrowRgba);
}

}  // namespace

void Decorations::Clear() {
  arrows.clear();
  frames.clear();
  spheres.clear();
  segments.clear();
}

int Decorations::GeomCount() const {
  return static_cast<int>(arrows.size() + 3 * frames.size() + spheres.size() +
                          segments.size());
}

DecorCount& DecorCount::operator+=(const DecorCount& other) {
  added += other.added;
  dropped += other.dropped;
  return *this;
}

DecorCount AddDecorations(const Decorations& decor, mjvScene* scene) {
  GeomWriter out(scene);
  for (const DecorArrow& a : decor.arrows) {
    out.Connector(mjGEOM_ARROW, a.width, a.from, a.to, a.rgba);
  }
  for (const DecorFrame& f : decor.frames) {
    for (int axis = 0; axis < 3; ++axis) {
      out.Connector(mjGEOM_ARROW, f.width, f.p_WF,
                    f.p_WF + f.length * f.R_WF[axis], kAxisRgba[axis]);
    }
  }
  for (const DecorSphere& s : decor.spheres) {
    const mjtNum size[3] = {s.radius, s.radius, s.radius};
    const mjtNum pos[3] = {s.p_W.x, s.p_W.y, s.p_W.z};
    out.Shape(mjGEOM_SPHERE, size, pos, nullptr, s.rgba, s.label.c_str());
  }
  for (const DecorSegment& s : decor.segments) {
    out.Connector(s.line ? mjGEOM_LINE : mjGEOM_CAPSULE, s.width, s.from, s.to,
                  s.rgba);
  }
  return out.count();
}

DecorCount AddGripPrimitives(const mjModel* model, const mjData* data,
                             mjvScene* scene) {
  GeomWriter out(scene);
  for (int i = 0; i < model->nsite; ++i) {
    const char* name = mj_id2name(model, mjOBJ_SITE, i);
    if (!name || !StartsWith(name, "grip")) continue;
    const mjtNum* pos = data->site_xpos + 3 * i;
    const mjtNum* mat = data->site_xmat + 9 * i;
    const mjtNum* size = model->site_size + 3 * i;
    const ik::Vec3 p(pos[0], pos[1], pos[2]);
    if (StartsWith(name, "grip_edge")) {
      AddEdge(p, mat, size, &out);
    } else if (StartsWith(name, "grip_button")) {
      AddButton(p, pos, mat, &out);
    } else {
      // mjv_initGeom maps model sizes to (r, r, r) / (r, r, half length)
      const mjtNum drawn[3] = {size[0] + kGripMargin, size[1] + kGripMargin,
                               size[2] + kGripMargin};
      out.Shape(model->site_type[i], drawn, pos, mat, kGripRgba);
    }
  }
  return out.count();
}

}  // namespace objik::sim
