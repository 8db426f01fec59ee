// BM_ArmIk/ccd, /fabrik, /dls: the comparison solvers (issue 3 §5) over the
// same fixed 4096 targets as BM_ArmIk/analytic (arm_ik_targets.h), each
// starting from the rest pose and stopping at 1e-5 m. Time per solve; the
// counters give the mean solver iterations per solve and the number of
// unreached solves over the whole run.
#include <benchmark/benchmark.h>

#include <cstddef>
#include <vector>

#include "arm_ik_targets.h"

namespace objik::bench {
namespace {

constexpr int kTargetCount = 4096;  // issue 3: one fixed set of 4096
constexpr double kToleranceM = 1e-5;
// Iteration caps, as in tests/ik/arm_ik_{iterative,dls}_test.cc.
constexpr int kCcdFabrikIterations = 100;
constexpr int kDlsIterations = 50;

void BM_ArmIkIterative(benchmark::State& state, ik::IkMethod method) {
  std::vector<ik::ArmIkJob> jobs = MakeArmIkJobs(kTargetCount, method);
  for (ik::ArmIkJob& job : jobs) {
    job.tolerance_m = kToleranceM;
    job.max_iterations =
        method == ik::IkMethod::kDls ? kDlsIterations : kCcdFabrikIterations;
  }
  std::size_t i = 0;
  double solver_iterations = 0;
  int unreached = 0;
  for (auto _ : state) {
    const ik::ArmIkResult result = jobs[i].Run();
    benchmark::DoNotOptimize(result);
    solver_iterations += result.iterations;
    unreached += !result.reached;
    i = i + 1 == jobs.size() ? 0 : i + 1;
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["iterations"] =
      benchmark::Counter(solver_iterations, benchmark::Counter::kAvgIterations);
  state.counters["unreached"] = unreached;
}
BENCHMARK_CAPTURE(BM_ArmIkIterative, ccd, ik::IkMethod::kCcd)
    ->Name("BM_ArmIk/ccd");
BENCHMARK_CAPTURE(BM_ArmIkIterative, fabrik, ik::IkMethod::kFabrik)
    ->Name("BM_ArmIk/fabrik");
BENCHMARK_CAPTURE(BM_ArmIkIterative, dls, ik::IkMethod::kDls)
    ->Name("BM_ArmIk/dls");

}  // namespace
}  // namespace objik::bench
