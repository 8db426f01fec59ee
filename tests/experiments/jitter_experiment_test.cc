// `objik run jitter` (issue 5 §2): a smoke run reports every CONTRACT.md
// metric and a bad scene fails with one line.
#include <gtest/gtest.h>

#include <cmath>

#include "ik_experiment_testing.h"

namespace objik::exp {
namespace {

using testing::FreshDir;
using testing::Objik;
using testing::RunSmall;

TEST(JitterExperiment, ASmokeRunReportsEveryContractMetric) {
  const std::string out = FreshDir("jitter_smoke");
  const Summary summary = RunSmall("jitter", 1, 1, out);
  for (const char* key :
       {"hold_jitter_mm_rms", "hold_drift_mm_max", "reach_sparc_p50",
        "reach_ldlj_p50", "swivel_flips", "recomputes_per_frame",
        "step_us_p50", "physics_us_p50", "ik_us_p50"}) {
    ASSERT_NE(summary.metrics.Find(key), nullptr) << key;
    EXPECT_TRUE(std::isfinite(*summary.metrics.Find(key))) << key;
  }
  // the thesis rules skip work that every-frame recomputing does
  EXPECT_LT(*summary.metrics.Find("recomputes_per_frame"),
            *summary.metrics.Find("recomputes_per_frame_every_frame"));
  for (const char* file : {"jitter.csv", "jitter_speed.csv",
                           "jitter_sweep.csv", "jitter_recompute.csv"}) {
    EXPECT_TRUE(std::filesystem::exists(out + "/" + file)) << file;
  }
}

TEST(JitterExperiment, ABadScenePathFailsWithOneLineNamingIt) {
  const testing::Result r =
      Objik({"run", "jitter", "--scene", "/no/such/jitter.xml", "--out",
             FreshDir("jitter_bad")});
  EXPECT_EQ(r.code, 1);
  EXPECT_TRUE(testing::OneLine(r.err)) << r.err;
  EXPECT_NE(r.err.find("/no/such/jitter.xml"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace objik::exp
