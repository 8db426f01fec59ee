// `objik run reach` (issue 5 §1): a smoke run reports every CONTRACT.md
// metric, the same seed gives the same CSV bytes, and a bad scene fails
// with one line.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "ik_experiment_testing.h"

namespace objik::exp {
namespace {

using testing::FreshDir;
using testing::Objik;
using testing::ReadText;
using testing::RunSmall;

TEST(ReachExperiment, ASmokeRunReportsEveryContractMetric) {
  const std::string out = FreshDir("reach_smoke");
  const Summary summary = RunSmall("reach", 7, 3, out);
  for (const char* key :
       {"trials", "reachable", "grabbed_fraction", "palm_err_mm_p50",
        "palm_err_mm_p95", "wrist_err_mm_p95", "axis_err_deg_p95",
        "wrist_comfort_dev_deg_p50", "self_collision_fraction",
        "joint_limit_violation_fraction", "unreachable_fingers_open_fraction",
        "time_to_grab_ms_p50", "solve_ns_p50", "step_us_p50", "physics_us_p50",
        "ik_us_p50"}) {
    EXPECT_NE(summary.metrics.Find(key), nullptr) << key;
  }
  EXPECT_EQ(*summary.metrics.Find("trials"), 7);
  // one trial in six is placed out of reach, and its fingers stay open
  EXPECT_EQ(*summary.metrics.Find("unreachable_fingers_open_fraction"), 1);
  EXPECT_GT(*summary.metrics.Find("grabbed_fraction"), 0.5);
  EXPECT_TRUE(std::filesystem::exists(out + "/reach.csv"));
}

TEST(ReachExperiment, TheSameSeedGivesTheSameCsvBytes) {
  const std::string a = FreshDir("reach_seed_a"), b = FreshDir("reach_seed_b");
  RunSmall("reach", 4, 5, a);
  RunSmall("reach", 4, 5, b);
  EXPECT_EQ(ReadText(a + "/reach.csv"), ReadText(b + "/reach.csv"));
  const std::string c = FreshDir("reach_seed_c");
  RunSmall("reach", 4, 6, c);
  EXPECT_NE(ReadText(a + "/reach.csv"), ReadText(c + "/reach.csv"));
}

TEST(ReachExperiment, RunsInDynamicModeAndWithAnotherSolver) {
  const Summary dynamic =
      RunSmall("reach", 3, 1, FreshDir("reach_dynamic"), "dynamic");
  EXPECT_EQ(dynamic.config.Find("mode")->Csv(), "dynamic");
  const testing::Result r = Objik({"run", "reach", "--trials", "2", "--method",
                                   "ccd", "--out", FreshDir("reach_ccd")});
  EXPECT_EQ(r.code, 0) << r.err;
}

TEST(ReachExperiment, SplitsOffTheTrialsTheWristCanTakeOnTheDefaultScene) {
  const Summary summary = RunSmall("reach", 12, 1, FreshDir("reach_range"));
  const double* reachable = summary.metrics.Find("reachable");
  const double* in_range = summary.metrics.Find("in_range_reachable");
  ASSERT_NE(in_range, nullptr);
  EXPECT_LE(*in_range, *reachable);
  EXPECT_GT(*in_range, 0);
  ASSERT_NE(summary.metrics.Find("palm_err_mm_p95_in_range"), nullptr);
  // the project's humanoid has every joint the IK's poses need
  EXPECT_EQ(summary.config.Find("arm_warning"), nullptr);
}

// The column `name` of a CSV file written by a driver (numbers; a text
// cell reads as NaN).
std::vector<double> CsvColumn(const std::string& path,
                              const std::string& name) {
  std::istringstream text(ReadText(path));
  std::string line, cell;
  std::getline(text, line);
  std::istringstream header(line);
  int index = -1;
  for (int i = 0; std::getline(header, cell, ','); ++i) {
    if (cell == name) index = i;
  }
  if (index < 0) throw std::runtime_error(path + ": no column " + name);
  std::vector<double> values;
  while (std::getline(text, line)) {
    std::istringstream row(line);
    for (int i = 0; i <= index; ++i) std::getline(row, cell, ',');
    values.push_back(std::strtod(cell.c_str(), nullptr));
  }
  return values;
}

TEST(ReachExperiment, DrawsEveryTrialWithinReachAsOneTheArmCanGrip) {
  const std::string out = FreshDir("reach_presentable");
  const Summary summary = RunSmall("reach", 12, 1, out);
  const std::string csv = out + "/reach.csv";
  const std::vector<double> far = CsvColumn(csv, "placed_far"),
                            draws = CsvColumn(csv, "draws"),
                            presentable = CsvColumn(csv, "presentable"),
                            in_range = CsvColumn(csv, "in_range");
  ASSERT_EQ(far.size(), 12u);
  for (size_t i = 0; i < far.size(); ++i) {
    EXPECT_GE(draws[i], 1) << "trial " << i;
    if (far[i] != 0) {
      EXPECT_EQ(draws[i], 1) << "trial " << i;  // far trials: one draw
      continue;
    }
    EXPECT_EQ(presentable[i], 1) << "trial " << i;
    // the grip the choice found at rest is the one the GRAB ends in
    EXPECT_EQ(in_range[i], 1) << "trial " << i;
  }
  const double* fraction = summary.metrics.Find("presentable_draw_fraction");
  ASSERT_NE(fraction, nullptr);
  EXPECT_GT(*fraction, 0);
  EXPECT_LE(*fraction, 1);
  EXPECT_EQ(*summary.metrics.Find("unpresentable"), 0);
}

// A rig built differently from the project's humanoid (see the file's
// comment): ball-joint shoulders and wrists, a T-pose at rest, facing +y,
// three fingers. The kinematic reach is exact on it too.
TEST(ReachExperiment, ReachesExactlyOnARigBuiltDifferently) {
  RunConfig config;
  config.experiment = "reach";
  config.scene = testing::Source("scenes/rigs/ball_joint_humanoid.xml");
  config.seed = 1;
  config.trials = 12;
  config.out_dir = FreshDir("reach_ball_rig");
  ResultSink sink("reach", nullptr, false);
  ExperimentRegistry::BuiltIn().Find("reach")->Run(config, &sink);
  const Summary summary =
      WriteRunOutputs(config, sink, "test", OBJIK_SOURCE_DIR);
  EXPECT_EQ(summary.config.Find("arm_warning"), nullptr);
  EXPECT_EQ(*summary.metrics.Find("grabbed_fraction"), 1);
  EXPECT_EQ(*summary.metrics.Find("unpresentable"), 0);
  EXPECT_LT(*summary.metrics.Find("palm_err_mm_p95"), 1e-3);
  EXPECT_LT(*summary.metrics.Find("axis_err_deg_p95"), 1e-3);
  EXPECT_EQ(*summary.metrics.Find("unreachable_fingers_open_fraction"), 1);
}

// MuJoCo's sample humanoid (libmujoco-samples): 2-DOF shoulders, no wrist.
constexpr char kSampleHumanoid[] =
    "/usr/share/mujoco/model/humanoid/humanoid.xml";

TEST(ReachExperiment, RunsOnMujocosSampleHumanoidAndNamesTheJointsItLacks) {
  if (!std::filesystem::exists(kSampleHumanoid)) {
    GTEST_SKIP() << kSampleHumanoid << " not installed";
  }
  // the sample humanoid with a ball to reach (include paths are relative)
  const std::string dir = FreshDir("reach_sample_humanoid");
  const std::string scene = dir + "/scene.xml";
  std::ofstream(scene)
      << "<mujoco><include file=\""
      << std::filesystem::relative(kSampleHumanoid, dir).string()
      << "\"/><worldbody><body name=\"ball\" pos=\"0.4 -0.3 1.2\">"
         "<freejoint/><geom type=\"sphere\" size=\"0.037\" mass=\"0.1\"/>"
         "<site name=\"grip_ball\" type=\"sphere\" size=\"0.037\"/>"
         "</body></worldbody></mujoco>";
  const testing::Result r = Objik({"run", "reach", "--scene", scene, "--trials",
                                   "2", "--out", dir + "/out"});
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string summary = ReadText(dir + "/out/reach.summary.json");
  EXPECT_NE(summary.find("\"arm_warning\""), std::string::npos);
  EXPECT_NE(summary.find("shoulder 'right_upper_arm' has 2 of 3 DOF"),
            std::string::npos)
      << summary;
  EXPECT_NE(summary.find("'left_hand') 0 of 3"), std::string::npos) << summary;
}

TEST(ReachExperiment, ABadScenePathFailsWithOneLineNamingIt) {
  const testing::Result r =
      Objik({"run", "reach", "--scene", "/no/such/reach.xml", "--out",
             FreshDir("reach_bad")});
  EXPECT_EQ(r.code, 1);
  EXPECT_TRUE(testing::OneLine(r.err)) << r.err;
  EXPECT_NE(r.err.find("/no/such/reach.xml"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace objik::exp
