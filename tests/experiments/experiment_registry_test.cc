// The experiment registry and runner (experiment.h) and `objik run`'s
// clean failures (CONTRACT.md "Commands", issue 5).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>

#include "cli_runner.h"
#include "objik/exp/experiment.h"
#include "objik/exp/metrics.h"
#include "objik/sim/errors.h"

namespace objik::exp {
namespace {

namespace fs = std::filesystem;
using testing::Objik;
using testing::OneLine;
using testing::Result;
using testing::Source;

// A test-only driver: steps the scene a few times and records the first
// object's height per step. Never registered outside these tests.
class StepExperiment : public Experiment {
 public:
  explicit StepExperiment(std::string name = "reach")
      : name_(std::move(name)) {}
  std::string Name() const override { return name_; }
  int DefaultTrials() const override { return 3; }
  void Run(const RunConfig& config, ResultSink* sink) const override {
    std::unique_ptr<sim::World> world = config.LoadWorld();
    CsvTable* table = sink->AddTable({"trial", "t", "object_z", "object"});
    for (int trial = 0; trial < config.trials; ++trial) {
      sink->Step(&world->stepper());
      table->AddRow({trial, world->stepper().time(),
                     world->objects()[0]->Position().z + 0.001 * config.seed,
                     world->objects()[0]->Name()});
      sink->ReportProgress(trial + 1, config.trials);
    }
    sink->SetConfig("steps", config.trials);
    sink->SetMetric("object_z_max", Max(table->Column("object_z")));
    sink->SetMetric("unmeasured", std::numeric_limits<double>::quiet_NaN());
    sink->AddPlot(
        {"z", "object height", "", "t", {"object_z"}, PlotKind::kLines});
  }

 private:
  std::string name_;
};

// A driver that fails half-way, after another run wrote its files.
class FailingExperiment : public StepExperiment {
 public:
  void Run(const RunConfig&, ResultSink* sink) const override {
    sink->AddTable({"trial"})->AddRow({0});
    throw std::runtime_error("driver failed");
  }
};

fs::path FreshDir(const std::string& name) {
  return testing::FreshDir("objik_registry_test", name, false);
}

std::string Read(const fs::path& path) { return testing::ReadFile(path); }

RunConfig Config(const std::string& experiment, const fs::path& out) {
  RunConfig config;
  config.experiment = experiment;
  config.scene = Source("scenes/mug_only.xml");
  config.seed = 7;
  config.out_dir = out.string();
  return config;
}

TEST(ExperimentRegistry, FindsByNameAndRunsTheSuiteInContractOrder) {
  ExperimentRegistry registry;
  registry.Add(std::make_unique<StepExperiment>("custom"));
  registry.Add(std::make_unique<StepExperiment>("track"));
  registry.Add(std::make_unique<StepExperiment>("reach"));
  EXPECT_EQ(registry.Find("track")->Name(), "track");
  EXPECT_EQ(registry.Find("catch"), nullptr);
  std::vector<std::string> order;
  for (const Experiment* e : registry.Suite()) order.push_back(e->Name());
  EXPECT_EQ(order, (std::vector<std::string>{"reach", "track", "custom"}));
  EXPECT_THROW(registry.Add(std::make_unique<StepExperiment>("reach")),
               std::invalid_argument);
}

TEST(ExperimentRegistry, BuiltInHoldsOnlyContractExperiments) {
  for (const Experiment* e : ExperimentRegistry::BuiltIn().Suite()) {
    const auto& names = SuiteOrder();
    EXPECT_NE(std::find(names.begin(), names.end(), e->Name()), names.end())
        << e->Name();
  }
}

TEST(RunExperiments, WritesCsvSummaryAndReport) {
  ExperimentRegistry registry;
  registry.Add(std::make_unique<StepExperiment>());
  const fs::path out = FreshDir("run");
  std::ostringstream stdout_text, stderr_text;
  ASSERT_EQ(RunExperiments(registry, Config("reach", out), OBJIK_SOURCE_DIR,
                           stdout_text, stderr_text),
            0)
      << stderr_text.str();
  EXPECT_EQ(stderr_text.str(), "");  // progress only on a terminal
  const std::string csv = Read(out / "reach.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "trial,t,object_z,object");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 4);  // header + 3
  const Summary summary = ReadSummary(out / "reach.summary.json");
  EXPECT_EQ(summary.seed, 7);
  EXPECT_EQ(summary.trials, 3);
  EXPECT_FALSE(summary.commit.empty());
  std::vector<std::string> keys;
  for (const auto& entry : summary.config.entries())
    keys.push_back(entry.first);
  EXPECT_EQ(keys, (std::vector<std::string>{"mode", "method", "air_drag",
                                            "scene", "steps"}));
  EXPECT_EQ(summary.config.Find("scene")->Json(), "\"scenes/mug_only.xml\"");
  keys.clear();
  for (const auto& entry : summary.metrics.entries())
    keys.push_back(entry.first);
  EXPECT_EQ(keys, (std::vector<std::string>{"object_z_max", "unmeasured",
                                            "step_us_p50", "physics_us_p50",
                                            "ik_us_p50", "kinematics_us_p50"}));
  EXPECT_GT(*summary.metrics.Find("step_us_p50"), 0);
  EXPECT_NE(Read(out / "reach.summary.json").find("\"unmeasured\": null"),
            std::string::npos);
  EXPECT_TRUE(fs::exists(out / "reach.gp"));
  EXPECT_NE(Read(out / "REPORT.md").find("## reach"), std::string::npos);
}

TEST(RunExperiments, SameSeedGivesByteIdenticalCsv) {
  ExperimentRegistry registry;
  registry.Add(std::make_unique<StepExperiment>());
  std::ostringstream ignored;
  const fs::path a = FreshDir("same_a"), b = FreshDir("same_b"),
                 c = FreshDir("other_seed");
  RunConfig config = Config("all", a);
  ASSERT_EQ(
      RunExperiments(registry, config, OBJIK_SOURCE_DIR, ignored, ignored), 0);
  config.out_dir = b.string();
  ASSERT_EQ(
      RunExperiments(registry, config, OBJIK_SOURCE_DIR, ignored, ignored), 0);
  config.out_dir = c.string();
  config.seed = 8;
  ASSERT_EQ(
      RunExperiments(registry, config, OBJIK_SOURCE_DIR, ignored, ignored), 0);
  EXPECT_EQ(Read(a / "reach.csv"), Read(b / "reach.csv"));
  EXPECT_NE(Read(a / "reach.csv"), Read(c / "reach.csv"));
}

TEST(RunExperiments, AFailingDriverLeavesThePreviousFilesIntact) {
  const fs::path out = FreshDir("failing");
  std::ostringstream ignored;
  ExperimentRegistry good;
  good.Add(std::make_unique<StepExperiment>());
  ASSERT_EQ(RunExperiments(good, Config("reach", out), OBJIK_SOURCE_DIR,
                           ignored, ignored),
            0);
  const std::string csv = Read(out / "reach.csv");
  ExperimentRegistry bad;
  bad.Add(std::make_unique<FailingExperiment>());
  EXPECT_THROW(RunExperiments(bad, Config("reach", out), OBJIK_SOURCE_DIR,
                              ignored, ignored),
               std::runtime_error);
  EXPECT_EQ(Read(out / "reach.csv"), csv);
}

TEST(RunExperiments, AnEmptyRegistrySaysSoAndWritesNothing) {
  const fs::path out = FreshDir("empty");
  std::ostringstream stdout_text, stderr_text;
  EXPECT_EQ(RunExperiments(ExperimentRegistry(), Config("all", out),
                           OBJIK_SOURCE_DIR, stdout_text, stderr_text),
            0);
  EXPECT_NE(stdout_text.str().find("0 of 5 experiments"), std::string::npos);
  EXPECT_FALSE(fs::exists(out));
  EXPECT_EQ(RunExperiments(ExperimentRegistry(), Config("jitter", out),
                           OBJIK_SOURCE_DIR, stdout_text, stderr_text),
            1);
  EXPECT_NE(stderr_text.str().find("jitter: not implemented yet"),
            std::string::npos);
  EXPECT_EQ(RunExperiments(ExperimentRegistry(), Config("sprint", out),
                           OBJIK_SOURCE_DIR, stdout_text, stderr_text),
            2);
}

TEST(RunExperiments, ChecksTheSceneBeforeRunning) {
  RunConfig config = Config("all", FreshDir("no_objects"));
  config.scene = Source("scenes/humanoid.xml");
  std::ostringstream ignored;
  try {
    RunExperiments(ExperimentRegistry(), config, OBJIK_SOURCE_DIR, ignored,
                   ignored);
    FAIL() << "no exception";
  } catch (const sim::SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("no object"), std::string::npos)
        << e.what();
  }
}

TEST(ObjikRun, ABadSceneFailsWithOneLineNamingIt) {
  for (const char* experiment : {"reach", "all"}) {
    Result r = Objik({"run", experiment, "--scene", "/no/such/scene.xml"});
    EXPECT_EQ(r.code, 1);
    EXPECT_TRUE(OneLine(r.err)) << r.err;
    EXPECT_NE(r.err.find("scene '/no/such/scene.xml'"), std::string::npos)
        << r.err;
  }
  const std::string broken = testing::WriteScene(
      "objik_registry_test", "broken.xml", "<mujoco><worldbody><body>");
  Result r = Objik({"run", "reach", "--scene", broken});
  EXPECT_EQ(r.code, 1);
  EXPECT_TRUE(OneLine(r.err)) << r.err;
}

TEST(ObjikRun, ASceneWithoutObjectsOrCharacterFailsWithOneLine) {
  Result r = Objik({"run", "reach", "--scene", Source("scenes/humanoid.xml")});
  EXPECT_EQ(r.code, 1);
  EXPECT_TRUE(OneLine(r.err)) << r.err;
  EXPECT_NE(r.err.find("no object"), std::string::npos) << r.err;
  const std::string ball =
      testing::WriteScene("objik_registry_test", "ball.xml", R"(
<mujoco><worldbody><body name="ball"><freejoint/><geom size="0.04"/>
  <site name="grip_ball" type="sphere" size="0.04"/></body></worldbody></mujoco>)");
  r = Objik({"run", "all", "--scene", ball});
  EXPECT_EQ(r.code, 1);
  EXPECT_TRUE(OneLine(r.err)) << r.err;
  EXPECT_NE(r.err.find("no character"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace objik::exp
