#include "objik/sim/scene.h"

#include <gtest/gtest.h>

#include <string>

#include "objik/sim/errors.h"
#include "sim/mujoco_fixture.h"

namespace objik::sim {
namespace {

using testing::MujocoTest;

constexpr char kTwoBodies[] = R"(
<mujoco>
  <worldbody>
    <body name="a"><freejoint/><geom size="0.1"/></body>
    <include file="b.xml"/>
  </worldbody>
</mujoco>)";

constexpr char kIncluded[] = R"(
<mujoco><body name="b" pos="1 0 0"><geom size="0.1"/></body></mujoco>)";

TEST_F(MujocoTest, InlineSceneWithIncludeLoadsThroughVfs) {
  Scene& scene = Load(kTwoBodies, {{"b.xml", kIncluded}});
  EXPECT_EQ(scene.model()->nbody, 3);
  EXPECT_EQ(scene.BodyName(scene.BodyId("b")), "b");
}

TEST_F(MujocoTest, UnknownNameIsASceneErrorNamingIt) {
  Scene& scene = Load(kTwoBodies, {{"b.xml", kIncluded}});
  try {
    scene.BodyId("nope");
    FAIL() << "expected SceneError";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("no body 'nope'"), std::string::npos);
  }
}

TEST_F(MujocoTest, MalformedSceneReportsParserMessageAndName) {
  try {
    Scene::FromString("<mujoco><worldbody><body>", "broken.xml");
    FAIL() << "expected SceneError";
  } catch (const SceneError& e) {
    std::string message = e.what();
    EXPECT_NE(message.find("scene 'broken.xml'"), std::string::npos) << message;
    EXPECT_GT(message.size(), std::string("scene 'broken.xml': ").size());
  }
}

TEST_F(MujocoTest, MissingFileIsASceneError) {
  EXPECT_THROW(Scene::FromFile("/no/such/scene.xml"), SceneError);
}

TEST_F(MujocoTest, RefreshPosesRunsOnlyWhenStaleAndCountsItsTime) {
  Scene& scene = Load(kTwoBodies, {{"b.xml", kIncluded}});
  const double start = scene.refresh_us();
  scene.RefreshPoses();  // fresh after loading: nothing to do
  EXPECT_EQ(scene.refresh_us(), start);
  scene.data()->qpos[0] = 2;  // the free body moves
  scene.InvalidatePoses();
  scene.RefreshPoses();
  EXPECT_GT(scene.refresh_us(), start);
  EXPECT_DOUBLE_EQ(scene.data()->xpos[3 * scene.BodyId("a")], 2);
}

TEST_F(MujocoTest, CustomNumericsAreReadWithAFallback) {
  Scene& scene = Load(R"(
<mujoco><custom><numeric name="objik_hand_thickness" data="0.03"/></custom>
  <worldbody/></mujoco>)");
  EXPECT_DOUBLE_EQ(scene.Numeric("objik_hand_thickness", 0), 0.03);
  EXPECT_DOUBLE_EQ(scene.Numeric("missing", 7), 7);
}

TEST_F(MujocoTest, MujocoErrorThrowsInsteadOfExit) {
  InstallMujocoHandlers();
  EXPECT_THROW(mju_error("provoked"), MujocoError);
}

}  // namespace
}  // namespace objik::sim
