// objik_bench: speed of the host layer (Google Benchmark). Speed targets live
// here, never in unit tests.
#include <benchmark/benchmark.h>

#include <string>

#include "objik/sim/hinge_fit.h"
#include "objik/sim/world.h"

namespace objik::sim {
namespace {

std::string TableScene() {
  return std::string(OBJIK_SOURCE_DIR) + "/scenes/table.xml";
}

// FitHinges for a shoulder-like group of three hinges.
void BM_FitThreeHinges(benchmark::State& state) {
  const std::vector<Hinge> hinges = {
      {{1, 0, 0}, -1, 3}, {{0, 1, 0}, -0.5, 3}, {{0, 0, 1}, -1.5, 1.5}};
  const ik::Quat target = HingeRotation(hinges, {0.7, 0.4, -0.3});
  for (auto _ : state) {
    benchmark::DoNotOptimize(FitHinges(hinges, target, {0, 0, 0}));
  }
}
BENCHMARK(BM_FitThreeHinges);

// One full Stepper step of the default scene with the idle clip playing.
void BM_StepTableScene(benchmark::State& state) {
  WorldOptions options;
  options.mode = state.range(0) ? DriveMode::kDynamic : DriveMode::kKinematic;
  auto world = World::Load(TableScene(), options);
  if (const AnimationClip* idle = world->FindClip("idle")) {
    world->player(0).Play(*idle, 0);
  }
  double physics = 0;
  for (auto _ : state) {
    world->stepper().Step();
    physics += world->stepper().timing().physics_us;
  }
  state.counters["physics_us"] =
      benchmark::Counter(physics, benchmark::Counter::kAvgIterations);
}
BENCHMARK(BM_StepTableScene)->Arg(0)->Arg(1)->ArgName("dynamic");

}  // namespace
}  // namespace objik::sim

BENCHMARK_MAIN();
