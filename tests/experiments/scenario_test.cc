// The demo scenario runner: one short scenario end to end, and the
// runner's refusals of scripts that do not fit their scene.
#include "objik/exp/scenario.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <memory>

namespace objik::exp {
namespace {

std::string Source() { return OBJIK_SOURCE_DIR; }

// Smoke test: the scenario runs to its end and measures. Whether it passes
// depends on the framework's accuracy (see `objik run demo`), so that is
// printed, not asserted.
TEST(ScenarioRunner, RunsBookPickupToItsEndAndMeasuresIt) {
  const Scenario* scenario = FindScenario("book_pickup");
  ASSERT_NE(scenario, nullptr);
  int steps = 0;
  const ScenarioResult result =
      RunScenario(*scenario, Source(), [&](sim::Stepper*) { ++steps; });
  std::printf("book_pickup pass %d %s\n", result.pass, result.note.c_str());
  EXPECT_GT(steps, 0);
  EXPECT_EQ(result.Get("grabbed"), 1);
  EXPECT_LT(result.Get("palm_err_mm"), 50);  // finite and near
  EXPECT_GT(result.Get("lift_m"), 0.05);     // CARRY lifted the book
  EXPECT_NEAR(result.sim_s,
              ReadScriptFile(Source() + "/" + scenario->script).end_s, 0.01);
}

TEST(ScenarioRunner, RefusesAScriptNamingAnUnknownObject) {
  auto world = LoadScenarioWorld(Source() + "/scenes/demo/book_pickup.xml");
  const Script script = ParseScript("0.1 grab boook\n", "bad.script");
  try {
    ScenarioRunner runner(world.get(), script);
    FAIL() << "expected a ScriptError";
  } catch (const ScriptError& e) {
    EXPECT_NE(std::string(e.what()).find("script 'bad.script' line 1"),
              std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("boook"), std::string::npos);
  }
}

TEST(ScenarioRunner, RefusesAnUnknownClip) {
  auto world = LoadScenarioWorld(Source() + "/scenes/demo/book_pickup.xml");
  const Script script = ParseScript("\n0.1 play dance\n", "x.script");
  EXPECT_THROW(ScenarioRunner(world.get(), script), ScriptError);
}

TEST(ScenarioRunner, TurnNeedsAHingeAndMoveAFreeBody) {
  auto world = LoadScenarioWorld(Source() + "/scenes/demo/book_pickup.xml");
  EXPECT_THROW(
      ScenarioRunner(world.get(), ParseScript("0 turn book 30\n", "x")),
      ScriptError);
  EXPECT_NO_THROW(ScenarioRunner(
      world.get(), ParseScript("0 move book 0.4 -0.2 1.2 over=1\n", "x")));
}

TEST(ScenarioRunner, MovesAPinnedObjectAlongItsPath) {
  auto world = LoadScenarioWorld(Source() + "/scenes/demo/book_pickup.xml");
  ScenarioRunner runner(
      world.get(),
      ParseScript("0 move book 0.4 -0.2 1.2 over=0.5\n1 end\n", "x"));
  runner.RunUntil(0.6);
  const ik::Vec3 p = runner.FindObject("book")->Position();
  EXPECT_NEAR(p.x, 0.4, 1e-6);
  EXPECT_NEAR(p.y, -0.2, 1e-6);
  EXPECT_NEAR(p.z, 1.2, 1e-6);
}

// Prints every scenario's result (run with --gtest_also_run_disabled_tests).
TEST(ScenarioRunner, DISABLED_PrintsEveryScenario) {
  for (const Scenario& scenario : DemoScenarios()) {
    const ScenarioResult result = RunScenario(scenario, Source());
    std::printf("%-16s pass %d  %s\n", result.name.c_str(), result.pass,
                result.note.c_str());
    for (const auto& [key, value] : result.measurements) {
      std::printf("    %-24s %.4g\n", key.c_str(), value);
    }
  }
}

}  // namespace
}  // namespace objik::exp
