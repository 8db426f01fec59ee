#include "objik/sim/mujoco_object.h"

#include <gtest/gtest.h>

#include "objik/sim/errors.h"
#include "objik/sim/mj_math.h"
#include "objik/sim/stepper.h"
#include "sim/mujoco_fixture.h"

namespace objik::sim {
namespace {

using testing::MujocoTest;

constexpr char kObjects[] = R"(
<mujoco>
  <option timestep="0.002"/>
  <worldbody>
    <geom name="floor" type="plane" size="2 2 0.1"/>
    <body name="mug" pos="0 0 0.5">
      <freejoint/>
      <geom type="cylinder" size="0.04 0.05" mass="0.3"/>
      <site name="grip_handle" type="cylinder" size="0.01 0.04"
            pos="0.06 0 0" quat="1 0 0 0"/>
      <site name="grip_edge_rim" size="0.03" pos="0 0 0.05"/>
      <site name="grip_button_top" pos="0 0 0.06"/>
      <site name="label" pos="0 0 0"/>
    </body>
    <body name="panel" pos="1 0 0.5">
      <geom type="box" size="0.1 0.1 0.01"/>
      <site name="grip_box" type="box" size="0.1 0.1 0.01"/>
    </body>
  </worldbody>
</mujoco>)";

TEST_F(MujocoTest, GripSitesBecomePrimitivesInModelOrder) {
  Scene& scene = Load(kObjects);
  MujocoObject mug(&scene, "mug");
  ASSERT_EQ(mug.Primitives().size(), 3u);
  EXPECT_EQ(mug.Primitives()[0].type, ik::PrimitiveType::kCylinder);
  EXPECT_DOUBLE_EQ(mug.Primitives()[0].size[0], 0.01);
  EXPECT_DOUBLE_EQ(mug.Primitives()[0].size[1], 0.04);
  EXPECT_NEAR(mug.Primitives()[0].p_OP.x, 0.06, 1e-12);
  EXPECT_EQ(mug.Primitives()[1].type, ik::PrimitiveType::kEdge);
  EXPECT_EQ(mug.Primitives()[2].type, ik::PrimitiveType::kButton);
  EXPECT_TRUE(mug.is_free());
  MujocoObject panel(&scene, "panel");
  EXPECT_FALSE(panel.is_free());
  EXPECT_EQ(panel.Primitives()[0].type, ik::PrimitiveType::kBox);
}

TEST_F(MujocoTest, FindAllReturnsEveryBodyWithGripSites) {
  Scene& scene = Load(kObjects);
  auto objects = MujocoObject::FindAll(&scene);
  ASSERT_EQ(objects.size(), 2u);
  EXPECT_EQ(objects[0]->Name(), "mug");
  EXPECT_EQ(objects[1]->Name(), "panel");
}

// MuJoCo rejects a zero size itself for most site types; either way the
// message names the scene and the site.
TEST_F(MujocoTest, ZeroSizeGripSiteIsAClearError) {
  try {
    Scene scene = Scene::FromString(R"(
<mujoco><worldbody><body name="ball"><freejoint/><geom size="0.04"/>
  <site name="grip_ball" type="sphere" size="0"/></body></worldbody></mujoco>)",
                                    "zero.xml");
    MujocoObject ball(&scene, "ball");
    FAIL() << "expected SceneError";
  } catch (const SceneError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("scene 'zero.xml'"), std::string::npos) << message;
    EXPECT_NE(message.find("grip_ball"), std::string::npos) << message;
  }
}

// MuJoCo checks sizes when it compiles; a model edited at run time (or
// loaded from .mjb) is checked by the adapter.
TEST_F(MujocoTest, ZeroSizeInAnEditedModelIsRejectedByTheAdapter) {
  Scene& scene = Load(kObjects);
  scene.model()->site_size[3 * scene.SiteId("grip_handle")] = 0;
  try {
    MujocoObject mug(&scene, "mug");
    FAIL() << "expected SceneError";
  } catch (const SceneError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("site 'grip_handle' on body 'mug'"),
              std::string::npos)
        << message;
    EXPECT_NE(message.find("radius"), std::string::npos) << message;
    EXPECT_NE(message.find("expected > 0"), std::string::npos) << message;
  }
}

TEST_F(MujocoTest, CarriedObjectFollowsTheSetPoseExactly) {
  Scene& scene = Load(kObjects);
  MujocoObject mug(&scene, "mug");
  Stepper stepper(&scene);
  stepper.AddObject(&mug);
  const ik::Vec3 start = mug.Position();
  mug.IKStartCarrying();
  // no snap: the first step keeps it where it was, gravity has no effect
  stepper.Step();
  EXPECT_EQ(mug.Position(), start);
  const ik::Quat turn = glm::angleAxis(0.3, glm::normalize(ik::Vec3(1, 2, 0)));
  int step = 0;
  stepper.SetIkUpdate([&](double) {
    ++step;
    mug.SetPosition(start + ik::Vec3(0.001 * step, 0, 0.0005 * step));
    mug.SetRotation(turn);
  });
  for (int i = 0; i < 50; ++i) {
    stepper.Step();
    EXPECT_EQ(mug.Position(), start + ik::Vec3(0.001 * step, 0, 0.0005 * step));
    EXPECT_LT(glm::length(glm::dvec4(
                  mug.Rotation().x - turn.x, mug.Rotation().y - turn.y,
                  mug.Rotation().z - turn.z, mug.Rotation().w - turn.w)),
              1e-12);
  }
}

TEST_F(MujocoTest, ReleasedObjectLeavesWithTheCarriedVelocity) {
  Scene& scene = Load(kObjects);
  MujocoObject mug(&scene, "mug");
  Stepper stepper(&scene);
  stepper.AddObject(&mug);
  mug.IKStartCarrying();
  const ik::Vec3 start = mug.Position();
  const ik::Vec3 velocity(2.0, -0.5, 1.0);  // [m/s]
  const ik::Vec3 spin(0, 0, 6.0);           // [rad/s], about world z
  const ik::Quat tilt = glm::angleAxis(0.6, ik::Vec3(1, 0, 0));
  stepper.SetIkUpdate([&](double) {
    const double t = stepper.time();
    mug.SetPosition(start + velocity * t);
    // tilted, so the body-frame and world-frame spin axes differ
    mug.SetRotation(glm::angleAxis(spin.z * t, ik::Vec3(0, 0, 1)) * tilt);
  });
  for (int i = 0; i < 20; ++i) stepper.Step();
  stepper.SetIkUpdate(nullptr);
  mug.IKStopCarrying();
  const double dt = scene.timestep();
  const ik::Vec3 before = mug.Position();
  const ik::Quat rotation_before = mug.Rotation();
  stepper.Step();
  // free flight over one step: horizontal velocity and spin are unchanged
  const ik::Vec3 moved = (mug.Position() - before) / dt;
  EXPECT_NEAR(moved.x, velocity.x, 0.01 * std::abs(velocity.x));
  EXPECT_NEAR(moved.y, velocity.y, 0.01 * std::abs(velocity.y));
  EXPECT_NEAR(moved.z, velocity.z, 0.01 * glm::length(velocity));
  const ik::Quat delta = mug.Rotation() * glm::conjugate(rotation_before);
  const double spun = 2 * std::atan2(delta.z, delta.w) / dt;
  EXPECT_NEAR(spun, spin.z, 0.01 * spin.z);
}

}  // namespace
}  // namespace objik::sim
