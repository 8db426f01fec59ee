// Decor geoms: what each shape adds, grip primitives, and the maxgeom limit.
#include "objik/sim/render/decor.h"

#include <gtest/gtest.h>

#include <cmath>

#include "sim/mujoco_fixture.h"

namespace objik::sim {
namespace {

// One object with a grip site of every kind; the sites sit in group 5, which
// MuJoCo hides by default.
constexpr const char* kGripScene = R"(
<mujoco model="grips">
  <worldbody>
    <body name="mug" pos="0.5 0 1">
      <freejoint/>
      <geom type="cylinder" size="0.04 0.05" mass="0.3"/>
      <site name="grip_mug" type="cylinder" size="0.04 0.05" group="5"/>
      <site name="grip_ball" type="sphere" size="0.03" pos="0 0 0.1"
            group="5"/>
      <site name="grip_lid" type="box" size="0.02 0.03 0.01" pos="0 0 0.06"
            group="5"/>
      <site name="grip_edge_rim" size="0.05" pos="0 0 0.05"
            zaxis="0 1 0" group="5"/>
      <site name="grip_button_on" pos="0.04 0 0" zaxis="1 0 0" group="5"/>
      <site name="handle" pos="-0.05 0 0"/>
    </body>
  </worldbody>
</mujoco>)";

// An mjvScene with room for `maxgeom` geoms (freed on destruction).
class SmallScene {
 public:
  SmallScene(const mjModel* model, int maxgeom) {
    mjv_defaultScene(&scene_);
    mjv_makeScene(model, &scene_, maxgeom);
  }
  ~SmallScene() { mjv_freeScene(&scene_); }
  mjvScene* get() { return &scene_; }

 private:
  mjvScene scene_;
};

class DecorTest : public testing::MujocoTest {};

TEST_F(DecorTest, AddsOneGeomPerShapeAndThreePerFrame) {
  Scene& scene = Load(kGripScene);
  SmallScene small(scene.model(), 100);
  Decorations decor;
  decor.arrows.push_back({{0, 0, 0}, {0, 0, 1}});
  decor.frames.push_back({});
  decor.spheres.push_back({{1, 2, 3}, 0.05, {1, 0, 0, 1}, "target"});
  decor.segments.push_back({{0, 0, 0}, {1, 0, 0}});
  EXPECT_EQ(decor.GeomCount(), 6);
  const DecorCount count = AddDecorations(decor, small.get());
  EXPECT_EQ(count.added, 6);
  EXPECT_EQ(count.dropped, 0);
  ASSERT_EQ(small.get()->ngeom, 6);
  const mjvGeom* geoms = small.get()->geoms;
  EXPECT_EQ(geoms[0].type, mjGEOM_ARROW);
  // frame axes are red, green, blue
  EXPECT_GT(geoms[1].rgba[0], 0.8f);
  EXPECT_GT(geoms[2].rgba[1], 0.7f);
  EXPECT_GT(geoms[3].rgba[2], 0.8f);
  EXPECT_EQ(geoms[4].type, mjGEOM_SPHERE);
  EXPECT_FLOAT_EQ(geoms[4].pos[2], 3.0f);
  EXPECT_STREQ(geoms[4].label, "target");
  EXPECT_EQ(geoms[5].type, mjGEOM_CAPSULE);
  for (int i = 0; i < 6; ++i) EXPECT_EQ(geoms[i].category, mjCAT_DECOR);
}

TEST_F(DecorTest, NeverWritesPastMaxgeomAndCountsWhatWasDropped) {
  Scene& scene = Load(kGripScene);
  SmallScene small(scene.model(), 4);
  small.get()->ngeom = 1;  // one slot already taken by the model
  Decorations decor;
  decor.frames.resize(2);  // 6 geoms
  const DecorCount count = AddDecorations(decor, small.get());
  EXPECT_EQ(count.added, 3);
  EXPECT_EQ(count.dropped, 3);
  EXPECT_EQ(small.get()->ngeom, 4);
  // a full scene takes nothing more
  const DecorCount more =
      AddGripPrimitives(scene.model(), scene.data(), small.get());
  EXPECT_EQ(more.added, 0);
  EXPECT_EQ(more.dropped, 6);
  EXPECT_EQ(small.get()->ngeom, 4);
}

TEST_F(DecorTest, DrawsEveryGripSiteAsItsPrimitiveWhateverItsGroup) {
  Scene& scene = Load(kGripScene);
  SmallScene small(scene.model(), 100);
  const DecorCount count =
      AddGripPrimitives(scene.model(), scene.data(), small.get());
  // cylinder, sphere, box, edge capsule, button sphere + arrow; not "handle"
  EXPECT_EQ(count.added, 6);
  ASSERT_EQ(small.get()->ngeom, 6);
  const mjvGeom* g = small.get()->geoms;
  EXPECT_EQ(g[0].type, mjGEOM_CYLINDER);
  // mjvGeom sizes: (r, r, half length) and (r, r, r), plus the margin
  const float margin = static_cast<float>(kGripMargin);
  EXPECT_FLOAT_EQ(g[0].size[0], 0.04f + margin);
  EXPECT_FLOAT_EQ(g[0].size[1], 0.04f + margin);
  EXPECT_FLOAT_EQ(g[0].size[2], 0.05f + margin);
  EXPECT_EQ(g[1].type, mjGEOM_SPHERE);
  EXPECT_FLOAT_EQ(g[1].size[2], 0.03f + margin);
  EXPECT_EQ(g[2].type, mjGEOM_BOX);
  EXPECT_FLOAT_EQ(g[2].size[1], 0.03f + margin);
  for (int i = 0; i < 3; ++i) {
    EXPECT_LT(g[i].rgba[3], 1.0f);  // translucent
    EXPECT_TRUE(g[i].transparent);
  }

  // the edge runs along site x (here world x) with half length size[0]
  EXPECT_EQ(g[3].type, mjGEOM_CAPSULE);
  EXPECT_FLOAT_EQ(g[3].size[0], static_cast<float>(kGripEdgeRadius));
  EXPECT_NEAR(g[3].size[2], 0.05, 1e-6);
  // capsule axis = geom z = column 2 of mat
  EXPECT_NEAR(std::abs(g[3].mat[2]), 1.0, 1e-6);

  // the button: a sphere at the site, an arrow along site +z (world +x)
  EXPECT_EQ(g[4].type, mjGEOM_SPHERE);
  EXPECT_NEAR(g[4].pos[0], 0.54, 1e-6);
  EXPECT_EQ(g[5].type, mjGEOM_ARROW);
  EXPECT_NEAR(g[5].mat[2], 1.0, 1e-6);
  EXPECT_NEAR(g[5].size[2], kGripButtonArrow, 1e-6);
}

TEST_F(DecorTest, GripPrimitivesFollowTheObject) {
  Scene& scene = Load(kGripScene);
  SmallScene small(scene.model(), 100);
  scene.data()->qpos[0] += 0.25;  // move the mug along x
  scene.Forward();
  AddGripPrimitives(scene.model(), scene.data(), small.get());
  EXPECT_NEAR(small.get()->geoms[0].pos[0], 0.75, 1e-6);
}

TEST(Decorations, ClearEmptiesEveryList) {
  Decorations decor;
  decor.arrows.resize(1);
  decor.frames.resize(2);
  decor.spheres.resize(3);
  decor.segments.resize(4);
  EXPECT_EQ(decor.GeomCount(), 1 + 6 + 3 + 4);
  decor.Clear();
  EXPECT_EQ(decor.GeomCount(), 0);
}

}  // namespace
}  // namespace objik::sim
