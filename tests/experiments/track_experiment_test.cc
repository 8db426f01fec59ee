// `objik run track` (issue 5 §3): a smoke run reports every CONTRACT.md
// metric and a bad scene fails with one line.
#include <gtest/gtest.h>

#include <cmath>

#include "ik_experiment_testing.h"

namespace objik::exp {
namespace {

using testing::FreshDir;
using testing::Objik;
using testing::RunSmall;

TEST(TrackExperiment, ASmokeRunReportsEveryContractMetric) {
  const std::string out = FreshDir("track_smoke");
  // trial 2 is the line at 1 m/s
  const Summary summary = RunSmall("track", 3, 1, out);
  for (const char* key :
       {"grab_success_fraction", "track_err_mm_rms", "track_err_mm_max",
        "track_err_mm_rms_at_1mps", "lag_ms", "step_us_p50", "physics_us_p50",
        "ik_us_p50"}) {
    ASSERT_NE(summary.metrics.Find(key), nullptr) << key;
    EXPECT_TRUE(std::isfinite(*summary.metrics.Find(key))) << key;
  }
  EXPECT_EQ(*summary.metrics.Find("grab_success_fraction"), 1);
  EXPECT_TRUE(std::filesystem::exists(out + "/track_series.csv"));
}

// The lines are drawn where the arm can grip the ball all along them, and
// the ball turns with its direction from the shoulder: a kinematic HOLD
// then follows the 0.1, 0.5 and 1 m/s lines exactly (before, the 0.5 and
// 1 m/s lines ran where the wrist could not follow: 24.9 and 4.87 mm).
TEST(TrackExperiment, FollowsGrippableLinesExactlyInKinematicMode) {
  const Summary summary = RunSmall("track", 3, 1, FreshDir("track_exact"));
  for (const char* key :
       {"track_err_mm_rms_line_100mmps", "track_err_mm_rms_line_500mmps",
        "track_err_mm_rms_line_1000mmps"}) {
    ASSERT_NE(summary.metrics.Find(key), nullptr) << key;
    EXPECT_LT(*summary.metrics.Find(key), 1e-3) << key;
  }
}

TEST(TrackExperiment, ABadScenePathFailsWithOneLineNamingIt) {
  const testing::Result r =
      Objik({"run", "track", "--scene", "/no/such/track.xml", "--out",
             FreshDir("track_bad")});
  EXPECT_EQ(r.code, 1);
  EXPECT_TRUE(testing::OneLine(r.err)) << r.err;
  EXPECT_NE(r.err.find("/no/such/track.xml"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace objik::exp
