// BM_GraspPrimitive/<type>: one primitive → contact, hand axes and wrist
// target (SPEC §4), over a fixed set of 256 reachable placements, both arms.
#include <benchmark/benchmark.h>

#include <glm/gtc/quaternion.hpp>
#include <random>
#include <vector>

#include "objik/ik/grasp.h"

namespace objik::ik {
namespace {

// The humanoid's placements of one primitive type (fixed seed).
std::vector<GraspJob> Jobs(PrimitiveType type) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<GraspJob> jobs;
  while (jobs.size() < 256) {
    GraspJob job;
    job.primitive.type = type;
    job.primitive.size = {0.03, 0.1, 0.02 + 0.2 * (u(rng) + 1)};
    job.p_WO = {0.4 + 0.1 * u(rng), 0.3 * u(rng), 1.1 + 0.3 * u(rng)};
    job.R_WO = glm::angleAxis(3.0 * u(rng),
                              glm::normalize(Vec3(u(rng), u(rng), u(rng))));
    job.arm = jobs.size() % 2 ? Arm::kLeft : Arm::kRight;
    job.axes.right = {0, -1, 0};
    job.axes.up = {0, 0, 1};
    job.axes.forward = {1, 0, 0};
    job.p_WS = {0, job.arm == Arm::kLeft ? 0.2 : -0.2, 1.4315};
    job.upper_len = 0.3255;
    job.hand_len = 0.189;
    job.hand_thickness = 0.03;
    if (job.Validate()) jobs.push_back(job);
  }
  return jobs;
}

void BM_GraspPrimitive(benchmark::State& state, PrimitiveType type) {
  const std::vector<GraspJob> jobs = Jobs(type);
  size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(jobs[i].Run());
    i = (i + 1) % jobs.size();
  }
}
BENCHMARK_CAPTURE(BM_GraspPrimitive, cylinder, PrimitiveType::kCylinder);
BENCHMARK_CAPTURE(BM_GraspPrimitive, sphere, PrimitiveType::kSphere);
BENCHMARK_CAPTURE(BM_GraspPrimitive, box, PrimitiveType::kBox);
BENCHMARK_CAPTURE(BM_GraspPrimitive, edge, PrimitiveType::kEdge);
BENCHMARK_CAPTURE(BM_GraspPrimitive, button, PrimitiveType::kButton);

}  // namespace
}  // namespace objik::ik
