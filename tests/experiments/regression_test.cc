// Regression tests (issue 5 §5): the small seeded runs of reach, jitter and
// track must not be worse than results/baseline/*.summary.json beyond the
// tolerance of BaselineTolerance. The baselines change only through
// `make baseline` (the same runs with the objik binary).
#include <gtest/gtest.h>

#include <string>

#include "ik_experiment_testing.h"

namespace objik::exp {
namespace {

// The sizes `make baseline` uses (Makefile).
struct BaselineRun {
  const char* experiment;
  int trials;
};
constexpr BaselineRun kRuns[] = {{"reach", 20}, {"jitter", 1}, {"track", 6}};

// DefaultBaselineRule (10 % of the baseline) plus an absolute slack per
// unit, so a baseline near 0 does not fail on rounding: one trial of 20 for
// fractions, 0.05 mm, 0.1°, 2 ms, 0.05 for smoothness and recompute rates.
BaselineRule BaselineTolerance(const std::string& metric) {
  BaselineRule rule = DefaultBaselineRule(metric);
  const auto has = [&metric](const char* part) {
    return metric.find(part) != std::string::npos;
  };
  if (has("_fraction")) rule.absolute = 0.051;
  if (has("_mm")) rule.absolute = 0.05;
  if (has("_deg")) rule.absolute = 0.1;
  if (has("lag_ms")) rule.absolute = 2;
  if (has("sparc") || has("ldlj") || has("recomputes")) rule.absolute = 0.05;
  return rule;
}

class Regression : public ::testing::TestWithParam<BaselineRun> {};

TEST_P(Regression, IsNotWorseThanItsBaseline) {
  const BaselineRun run = GetParam();
  const std::string name = run.experiment;
  const Summary baseline = ReadSummary(
      testing::Source("results/baseline/" + name + ".summary.json"));
  ASSERT_EQ(baseline.trials, run.trials) << "rerun `make baseline`";
  const Summary current = testing::RunSmall(
      name, run.trials, 1, testing::FreshDir("regression_" + name));
  for (const auto& regression :
       CompareWithBaseline(current, baseline, BaselineTolerance)) {
    ADD_FAILURE() << Describe(name, regression);
  }
}

INSTANTIATE_TEST_SUITE_P(
    SmallSeededRuns, Regression, ::testing::ValuesIn(kRuns),
    [](const ::testing::TestParamInfo<BaselineRun>& info) {
      return std::string(info.param.experiment);
    });

}  // namespace
}  // namespace objik::exp
