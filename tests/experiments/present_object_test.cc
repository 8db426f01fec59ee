// PresentObject (experiments/src/ik_experiments.h): an object placed
// around the shoulder is turned with its placement, so the arm meets it as
// the scene presents it.
#include <gtest/gtest.h>

#include <cmath>

#include "cli_runner.h"
#include "ik_experiments.h"

namespace objik::exp {
namespace {

constexpr double kRadToDeg = 180.0 / M_PI;

// The azimuth of v about `up` [deg], + toward `right`.
double AzimuthDeg(const ik::BodyAxes& axes, const ik::Vec3& v) {
  return kRadToDeg *
         std::atan2(glm::dot(v, axes.right), glm::dot(v, axes.forward));
}

// The first primitive of the object named `name` in `refs`.
PrimitiveRef Find(const std::vector<PrimitiveRef>& refs,
                  const std::string& name) {
  for (const PrimitiveRef& ref : refs) {
    if (ref.object->Name() == name) return ref;
  }
  throw std::runtime_error("no object " + name);
}

TEST(PresentObject, TurnsTheObjectAsThePlacementTurnsAboutTheShoulder) {
  RunConfig config;
  config.scene = testing::Source("scenes/table.xml");
  TrialWorld tw(config);
  const PrimitiveRef card = Find(ScenePrimitives(tw.world()), "card");
  const ik::BodyAxes& axes = tw.skeleton().axes_rest;
  const ik::Vec3 p_WS = tw.rest_shoulder(ik::Arm::kRight);
  const ScenePose& scene = tw.scene_pose(card.object);
  const ik::Vec3 edge_scene = scene.R_WO * ik::Vec3(1, 0, 0);
  TrialRandom random(1);
  for (double turn_deg : {-40.0, 0.0, 30.0, 60.0}) {
    // the scene's placement turned about the shoulder's up axis toward
    // the right by turn_deg
    const ik::Quat turn = glm::angleAxis(-turn_deg / kRadToDeg, axes.up);
    const ik::Vec3 p_WP = p_WS + turn * (scene.p_WO - p_WS);
    const ik::Quat R_WO =
        PresentObject(tw, card, ik::Arm::kRight, p_WP, 0, 0, &random);
    const ik::Vec3 edge = R_WO * ik::Vec3(1, 0, 0);
    EXPECT_NEAR(AzimuthDeg(axes, edge) - AzimuthDeg(axes, edge_scene), turn_deg,
                1e-9)
        << "turn " << turn_deg;
    EXPECT_NEAR(glm::dot(edge, axes.up), glm::dot(edge_scene, axes.up), 1e-12);
  }
}

}  // namespace
}  // namespace objik::exp
