// The demo scenario runner: one short scenario end to end, and the
// runner's refusals of scripts that do not fit their scene.
#include "objik/exp/scenario.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <memory>
#include <string>
#include <vector>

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

// Every scenario of issue 4 §4 that is scripted passes its own checks
// (scenario_list.cc, scenario_hold.cc, scenario_throw.cc): hand on the
// contact point, fingers closed, no self-contact, the object where it
// should be.
class DemoScenario : public ::testing::TestWithParam<std::string> {};

TEST_P(DemoScenario, PassesItsChecks) {
  const Scenario* scenario = FindScenario(GetParam());
  ASSERT_NE(scenario, nullptr);
  const ScenarioResult result = RunScenario(*scenario, Source());
  EXPECT_TRUE(result.pass) << result.note;
  EXPECT_EQ(result.Get("self_contacts_max"), 0);
}

std::vector<std::string> ScenarioNames() {
  std::vector<std::string> names;
  for (const Scenario& scenario : DemoScenarios()) {
    names.push_back(scenario.name);
  }
  return names;
}

INSTANTIATE_TEST_SUITE_P(Demo, DemoScenario,
                         ::testing::ValuesIn(ScenarioNames()),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           return info.param;
                         });

// The button press puts the index fingertip itself on the button (the
// wrist target aimed through the hand the wrist can take), not only the
// thesis's virtual palm point.
TEST(ScenarioChecks, ButtonPressPutsTheFingertipOnTheButton) {
  const ScenarioResult result =
      RunScenario(*FindScenario("button_press"), Source());
  EXPECT_LE(result.Get("fingertip_err_mm_max"), 3);
  EXPECT_LE(result.Get("tip_err_mm"), 3);
}

// The re-grip ends the first HOLD and closes on the next primitive.
TEST(ScenarioChecks, WheelRegripGrabsTheNextPrimitiveAfterTheFirstHold) {
  const ScenarioResult result =
      RunScenario(*FindScenario("wheel_regrip"), Source());
  EXPECT_EQ(result.Get("first_grabbed"), 1);
  EXPECT_EQ(result.Get("second_grabbed"), 1);
  EXPECT_GT(result.Get("second_grab_s"), result.Get("first_grab_s"));
  EXPECT_LE(result.Get("second_palm_err_mm"), 10);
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
