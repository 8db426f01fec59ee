// `objik run catch` (issue 6 §4-5): a throw in dynamic mode end to end, and
// the seeded regression check against results/baseline/catch.summary.json.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <sstream>
#include <string>

#include "../../experiments/src/catch_trial.h"
#include "objik/exp/experiment.h"
#include "objik/exp/results_io.h"

namespace objik::exp {
namespace {

namespace fs = std::filesystem;

std::unique_ptr<sim::World> DynamicCatchWorld() {
  sim::WorldOptions options;
  options.mode = sim::DriveMode::kDynamic;
  return sim::World::Load(std::string(OBJIK_SOURCE_DIR) + "/scenes/catch.xml",
                          options);
}

// The run's catcher (catch_experiment.cc): no lead, the joint drive's
// feed-forward follows the moving target.
CatcherOptions DynamicCatcher(sim::World* world) {
  (void)world;
  return CatcherOptions{};
}

// Seed 1's throws 0-1 (as in the baseline): 0 is a catchable ball, 1 an
// uncatchable throw. The ball is caught in dynamic mode within the issue's
// tolerances (palm within 20 mm of the contact, under 1 m/s relative to
// the ball at the closing) and held for 0.5 s; the miss is not gone for.
TEST(CatchTrials, CatchesAndHoldsABallInDynamicMode) {
  std::unique_ptr<sim::World> world = DynamicCatchWorld();
  CatchTrials trials(world.get(), sim::ThrowOptions{}, 1,
                     DynamicCatcher(world.get()), ik::IkMethod::kAnalytic);
  const auto step = [](sim::Stepper* s) { s->Step(); };
  const CatchTrialResult r = trials.RunNext(step);
  EXPECT_EQ(r.object, "ball");
  ASSERT_TRUE(r.thrown.catchable);
  ASSERT_TRUE(r.attempted);
  EXPECT_FALSE(r.aborted);
  EXPECT_TRUE(r.closed);
  EXPECT_GE(r.grab_s, ik::kMinCatchGrab_s);
  EXPECT_GE(r.reaction_ms, 1e3 * ik::kCatchReaction_s - 1e-6);
  EXPECT_GE(r.margin_mm, 0);
  EXPECT_GT(r.approach_cos, 0);          // the palm toward the incoming ball
  EXPECT_LT(r.pred_err_300ms_mm, 1e-6);  // ground truth: exact
  // a catch is counted only within the tolerances
  EXPECT_EQ(r.caught, r.palm_err_mm <= 20 && r.rel_speed_mps < 1);
  EXPECT_TRUE(r.caught) << "palm " << r.palm_err_mm << " mm, rel speed "
                        << r.rel_speed_mps << " m/s";
  EXPECT_TRUE(r.held);
  const CatchTrialResult miss = trials.RunNext(step);
  EXPECT_FALSE(miss.thrown.catchable);
  EXPECT_FALSE(miss.attempted);  // no false attempt
}

// Higher is better for the success figures and the diagnostic fractions.
BaselineRule CatchRule(const std::string& metric) {
  BaselineRule rule = DefaultBaselineRule(metric);
  const std::string suffix = "_fraction";
  if (metric.size() > suffix.size() &&
      metric.compare(metric.size() - suffix.size(), suffix.size(), suffix) ==
          0) {
    rule.better = Better::kHigher;
  }
  return rule;
}

// `objik run catch --trials 10 --seed 1` against the committed baseline.
TEST(CatchExperiment, MatchesTheBaselineSummary) {
  const fs::path out = fs::temp_directory_path() / "objik_catch_regression";
  fs::remove_all(out);
  RunConfig config;
  config.experiment = "catch";
  config.scene = std::string(OBJIK_SOURCE_DIR) + "/scenes/catch.xml";
  config.seed = 1;
  config.trials = 10;
  config.out_dir = out.string();
  std::ostringstream ignored;
  ASSERT_EQ(RunExperiments(ExperimentRegistry::BuiltIn(), config,
                           OBJIK_SOURCE_DIR, ignored, ignored),
            0);
  const Summary current = ReadSummary(out / "catch.summary.json");
  const Summary baseline = ReadSummary(fs::path(OBJIK_SOURCE_DIR) /
                                       "results/baseline/catch.summary.json");
  ASSERT_NE(current.config.Find("mode"), nullptr);
  EXPECT_EQ(current.config.Find("mode")->Csv(), "dynamic");
  for (const Regression& r :
       CompareWithBaseline(current, baseline, CatchRule)) {
    ADD_FAILURE() << Describe("catch", r);
  }
}

TEST(CatchExperiment, FailsCleanlyOnABadScene) {
  RunConfig config;
  config.experiment = "catch";
  config.scene = "no/such/scene.xml";
  config.trials = 1;
  config.out_dir = (fs::temp_directory_path() / "objik_catch_bad").string();
  std::ostringstream out, err;
  EXPECT_ANY_THROW(RunExperiments(ExperimentRegistry::BuiltIn(), config,
                                  OBJIK_SOURCE_DIR, out, err));
}

}  // namespace
}  // namespace objik::exp
