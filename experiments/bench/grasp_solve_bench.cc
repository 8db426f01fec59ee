// BM_GraspSolve/<arm>: the whole per-arm grasp solve of one frame (issue 3):
// primitive → contact, hand axes and wrist target (SPEC §4) → analytic arm
// IK with the swivel choice (SPEC §6) → grip pose for the primitive's size
// (SPEC §5). Rigs come from identifying scenes/humanoid.xml, so the numbers
// are for the project's character.
#include <benchmark/benchmark.h>

#include <glm/gtc/quaternion.hpp>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "objik/ik/arm_ik.h"
#include "objik/ik/grasp.h"
#include "objik/ik/grip_pose.h"
#include "objik/ik/skeleton.h"
#include "objik/sim/mujoco_character.h"
#include "objik/sim/scene.h"

namespace objik::ik {
namespace {

constexpr int kPlacements = 256;

// One frame's inputs for one arm.
struct SolveInput {
  GraspJob grasp;
  ArmIkJob arm;  // everything but the target and hand axes
};

Skeleton HumanoidSkeleton() {
  sim::Scene scene = sim::Scene::FromFile(std::string(OBJIK_SOURCE_DIR) +
                                          "/scenes/humanoid.xml");
  sim::MujocoCharacter character(&scene, "pelvis");
  IdentifyOptions options;
  options.hand_thickness = scene.Numeric("objik_hand_thickness", 0);
  Skeleton skeleton = IdentifySkeleton(character, options);
  if (!skeleton.ok) throw std::runtime_error(skeleton.reason);
  return skeleton;
}

// Seeded placements of every primitive type in front of the shoulder, each
// with a wrist target the arm can reach.
std::vector<SolveInput> Inputs(Arm arm) {
  const Skeleton skeleton = HumanoidSkeleton();
  const ArmBones& bones = skeleton.arms[ArmIndex(arm)];
  const double side = arm == Arm::kLeft ? 1 : -1;
  const Vec3 p_WS(0, 0.2 * side, 1.4315);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<SolveInput> inputs;
  const PrimitiveType types[] = {PrimitiveType::kCylinder, PrimitiveType::kSphere,
                                 PrimitiveType::kBox, PrimitiveType::kEdge,
                                 PrimitiveType::kButton};
  while (static_cast<int>(inputs.size()) < kPlacements) {
    SolveInput input;
    GraspJob& g = input.grasp;
    g.primitive.type = types[inputs.size() % 5];
    g.primitive.size = {0.02 + 0.02 * (u(rng) + 1), 0.06, 0.03 + 0.05 * (u(rng) + 1)};
    g.p_WO = p_WS + Vec3(0.35 + 0.1 * u(rng), 0.15 * u(rng), -0.25 + 0.2 * u(rng));
    g.R_WO = glm::angleAxis(0.5 * u(rng), Vec3(0, 0, 1));
    g.arm = arm;
    g.axes = skeleton.axes_rest;
    g.p_WS = p_WS;
    g.upper_len = bones.rig.upper_len;
    g.hand_len = bones.rig.hand_len;
    g.hand_thickness = bones.rig.hand_thickness;
    if (!g.Validate()) continue;
    const GraspResult grasp = g.Run();
    if (glm::length(grasp.p_WT - p_WS) > 0.95 * (bones.rig.upper_len + bones.rig.fore_len)) {
      continue;
    }
    input.arm.arm = arm;
    input.arm.axes = skeleton.axes_rest;
    input.arm.p_WS = p_WS;
    input.arm.rig = bones.rig;
    inputs.push_back(input);
  }
  return inputs;
}

void BM_GraspSolve(benchmark::State& state, Arm arm) {
  const std::vector<SolveInput> inputs = Inputs(arm);
  const GripApertureTable table = BuildGripApertureTable(HumanoidHandGeometry());
  size_t i = 0;
  int64_t unreached = 0;
  for (auto _ : state) {
    const SolveInput& input = inputs[i];
    const GraspResult grasp = input.grasp.Run();
    ArmIkJob job = input.arm;
    job.p_WT = grasp.p_WT;
    job.hand_long_W = grasp.hand_long_W;
    job.hand_back_W = grasp.hand_back_W;
    const ArmIkResult solved = job.Run();
    GripPoseJob pose;
    pose.type = grasp.pose;
    pose.size_m = grasp.size_m;
    pose.table = &table;
    benchmark::DoNotOptimize(pose.Run());
    unreached += !solved.reached;
    i = (i + 1) % inputs.size();
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["unreached"] = static_cast<double>(unreached);
}
BENCHMARK_CAPTURE(BM_GraspSolve, right, Arm::kRight);
BENCHMARK_CAPTURE(BM_GraspSolve, left, Arm::kLeft);

}  // namespace
}  // namespace objik::ik
