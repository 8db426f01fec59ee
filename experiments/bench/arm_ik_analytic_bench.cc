// BM_ArmIk/analytic: the analytic arm IK with its swivel choice (SPEC §6)
// over the fixed 4096 targets of arm_ik_targets.h; ns per solve.
#include <benchmark/benchmark.h>

#include <cstddef>
#include <vector>

#include "arm_ik_targets.h"

namespace objik::bench {
namespace {

constexpr int kArmIkTargetCount = 4096;  // issue 3: one fixed set of 4096

void BM_ArmIkAnalytic(benchmark::State& state) {
  const std::vector<ik::ArmIkJob> jobs =
      MakeArmIkJobs(kArmIkTargetCount, ik::IkMethod::kAnalytic);
  std::size_t i = 0;
  int unreached = 0;
  for (auto _ : state) {
    const ik::ArmIkResult result = jobs[i].Run();
    benchmark::DoNotOptimize(result);
    unreached += !result.reached;
    i = i + 1 == jobs.size() ? 0 : i + 1;
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["unreached"] = unreached;
}
BENCHMARK(BM_ArmIkAnalytic)->Name("BM_ArmIk/analytic");

}  // namespace
}  // namespace objik::bench
