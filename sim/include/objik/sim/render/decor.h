// Debug drawing: decor geoms (arrows, frames, spheres, segments, grip
// primitives) added to an mjvScene after mjv_updateScene.
#ifndef OBJIK_SIM_RENDER_DECOR_H_
#define OBJIK_SIM_RENDER_DECOR_H_

#include <mujoco/mujoco.h>

#include <array>
#include <glm/mat3x3.hpp>
#include <string>
#include <vector>

#include "objik/ik/types.h"

namespace objik::sim {

// A colour: red, green, blue, alpha, each in [0, 1]; alpha < 1 is translucent.
using Rgba = std::array<float, 4>;

// An arrow from `from` to `to` (world frame [m]).
struct DecorArrow {
  ik::Vec3 from{0.0};    // tail, world frame [m]
  ik::Vec3 to{0.0};      // head, world frame [m]
  double width = 0.008;  // shaft radius [m], > 0
  Rgba rgba = {1.0f, 0.8f, 0.0f, 1.0f};
};

// A coordinate frame (an axis triad, a contact frame) drawn as red, green and
// blue arrows along its x, y and z axes.
struct DecorFrame {
  ik::Vec3 p_WF{0.0};    // origin, world frame [m]
  glm::dmat3 R_WF{1.0};  // orientation; columns are x, y, z in world
  double length = 0.1;   // arrow length [m], > 0
  double width = 0.005;  // arrow shaft radius [m], > 0
};

// A sphere, e.g. a wrist target.
struct DecorSphere {
  ik::Vec3 p_W{0.0};     // centre, world frame [m]
  double radius = 0.02;  // [m], > 0
  Rgba rgba = {1.0f, 0.2f, 0.7f, 0.8f};
  std::string label;  // drawn next to the sphere when not empty
};

// A segment between two points: a thin capsule, or a GL line.
struct DecorSegment {
  ik::Vec3 from{0.0};    // world frame [m]
  ik::Vec3 to{0.0};      // world frame [m]
  double width = 0.004;  // capsule radius [m]; line width [px] if line
  Rgba rgba = {1.0f, 1.0f, 1.0f, 1.0f};
  bool line = false;  // true: mjGEOM_LINE instead of a capsule
};

// What a caller wants drawn in one frame; refill (or Clear()) every frame.
struct Decorations {
  std::vector<DecorArrow> arrows;      // each adds 1 geom
  std::vector<DecorFrame> frames;      // each adds 3 geoms
  std::vector<DecorSphere> spheres;    // each adds 1 geom
  std::vector<DecorSegment> segments;  // each adds 1 geom

  // Removes everything.
  void Clear();
  // Number of mjvGeom this needs.
  int GeomCount() const;
};

// How many decor geoms were added and how many did not fit into
// mjvScene::maxgeom.
struct DecorCount {
  int added = 0;    // geoms appended to the scene
  int dropped = 0;  // geoms skipped because the scene was full

  // Sums two counts.
  DecorCount& operator+=(const DecorCount& other);
};

// Colour of grip primitives: translucent cyan.
inline constexpr Rgba kGripRgba = {0.1f, 0.85f, 1.0f, 0.3f};
// Grip cylinders, spheres and boxes are drawn this much larger than the
// primitive (radius and half extents) so that a primitive that coincides
// with the object's surface does not z-fight with it [m].
inline constexpr double kGripMargin = 0.002;
// Radius of the capsule drawn along a grip_edge site [m].
inline constexpr double kGripEdgeRadius = 0.004;
// Radius of the sphere drawn at a grip_button site [m].
inline constexpr double kGripButtonRadius = 0.01;
// Length of the arrow drawn along a grip_button site's +z [m].
inline constexpr double kGripButtonArrow = 0.06;

// Appends `decor` to `scene` as mjCAT_DECOR geoms, in the order arrows,
// frames, spheres, segments. Never writes past scene->maxgeom: what does not
// fit is counted in `dropped`.
DecorCount AddDecorations(const Decorations& decor, mjvScene* scene);

// Draws every site whose name starts with "grip" as its grasp primitive
// (CONTRACT "Grasp primitives"): cylinder/capsule, sphere, box or ellipsoid
// from the site type and size (plus kGripMargin); `grip_edge*` as a thin
// capsule along site x with half length size[0]; `grip_button*` as a small
// sphere plus an arrow along site +z. Uses kGripRgba and ignores site group
// visibility. Same maxgeom rule as AddDecorations.
DecorCount AddGripPrimitives(const mjModel* model, const mjData* data,
                             mjvScene* scene);

}  // namespace objik::sim

#endif  // OBJIK_SIM_RENDER_DECOR_H_
