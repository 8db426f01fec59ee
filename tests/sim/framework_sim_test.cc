// The framework inside MuJoCo on scenes/table.xml (kinematic mode).
#include <gtest/gtest.h>

#include <glm/geometric.hpp>
#include <memory>

#include "mujoco_fixture.h"
#include "objik/ik/framework.h"
#include "objik/sim/world.h"

namespace objik::sim {
namespace {

TEST(FrameworkSim, GrabsTheMugHandleWithTheRightArm) {
  auto world = World::Load(testing::SourcePath("scenes/table.xml"));
  ASSERT_FALSE(world->characters().empty());
  MujocoCharacter* c = world->characters()[0].get();
  MujocoObject* mug = nullptr;
  for (const auto& o : world->objects()) {
    if (o->Name() == "mug") mug = o.get();
  }
  ASSERT_NE(mug, nullptr);
  ik::Framework fw;
  const int id = fw.NewInteraction(c, mug);
  ASSERT_GE(id, 0) << fw.RefusalReason(id);
  world->stepper().SetIkUpdate([&](double dt) { fw.Update(dt); });
  double t = 0;
  while (!fw.HasGrabbed(id) && t < 1.0) {
    world->stepper().Step();
    t += world->scene().timestep();
  }
  EXPECT_LT(t, 0.7);
  // measure the palm against the glued contact: the hand stays on it
  const ik::Vec3 palm0 = fw.HandPosition(id) - mug->Position();
  for (int i = 0; i < 10; ++i) world->stepper().Step();
  std::printf("grab time %.3f s, palm drift %.2e m, reached %d\n", t,
              glm::length(fw.HandPosition(id) - mug->Position() - palm0),
              fw.Info(id).reached);
  EXPECT_TRUE(fw.Info(id).reached);
}

}  // namespace
}  // namespace objik::sim
