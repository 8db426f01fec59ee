// The swivel rule on its own (ik/src/swivel.h): continuity where a wrist
// sample passes the point opposite the functional position.
#include "swivel.h"

#include <gtest/gtest.h>

namespace objik::ik::internal {
namespace {

// Samples from `objik run jitter`'s across-the-body sweep, one 0.4 mm step
// apart: the extension at the low end of the range passes −160° (180° from
// the functional 20°) while the rest of the range is far inside.
TEST(WristSwivelDeg, StaysPutWhenTheLowEndSamplePassesTheOppositePoint) {
  WristSamples before;
  before.ext_at_min = -159.988;
  before.ext_at_max = -66.854;
  before.ulnar_at_min = 76.710;
  before.ulnar_at_max = 46.516;
  WristSamples after = before;
  after.ext_at_min = -160.187;
  after.ext_at_max = -66.919;
  after.ulnar_at_min = 76.703;
  after.ulnar_at_max = 46.513;
  const double a = WristSwivelDeg(before);
  const double b = WristSwivelDeg(after);
  EXPECT_NEAR(a, b, 0.1);
  // the hand improves toward the high end: the rule goes there
  EXPECT_GT(a, 80);
}

TEST(WristSwivelDeg, IsTheSameForAnExtensionAndItsTurnByAFullCircle) {
  WristSamples s;
  s.ext_at_min = 170;
  s.ext_at_max = -150;  // 40° on, through ±180°
  s.ulnar_at_min = 5;
  s.ulnar_at_max = 15;
  WristSamples turned = s;
  turned.ext_at_max = 210;  // the same angle, written past 180°
  EXPECT_DOUBLE_EQ(WristSwivelDeg(s), WristSwivelDeg(turned));
}

}  // namespace
}  // namespace objik::ik::internal
