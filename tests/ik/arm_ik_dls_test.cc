// Damped-least-squares comparison solver (issue 3 §5) through ArmIkJob.
#include <gtest/gtest.h>

#include "ik/arm_ik_iter_test_util.h"
#include "objik/ik/arm_ik.h"

namespace objik::ik {
namespace {

using iter_test::ExpectHoldsElbowLimitForTooNearTarget;
using iter_test::ExpectHonoursStartAndIterationCap;
using iter_test::ExpectReachesRandomTargets;
using iter_test::ExpectRejectsInvalidInput;
using iter_test::ExpectStretchesTowardUnreachable;

// Iteration cap used by the experiments (and the benchmark's 1e-5 m):
// Levenberg–Marquardt converges quadratically once the damping is small.
constexpr int kDlsIterations = 50;
constexpr double kMinReachedFraction = 0.99;
constexpr double kBentRestRad = 10 * M_PI / 180;

TEST(ArmIkDls, ReachesRandomTargetsFromAStraightRestPose) {
  ExpectReachesRandomTargets(IkMethod::kDls, kDlsIterations, 0,
                             kMinReachedFraction);
}

TEST(ArmIkDls, ReachesRandomTargetsFromABentRestPose) {
  ExpectReachesRandomTargets(IkMethod::kDls, kDlsIterations, kBentRestRad,
                             kMinReachedFraction);
}

TEST(ArmIkDls, StretchesTowardAnUnreachableTarget) {
  ExpectStretchesTowardUnreachable(IkMethod::kDls);
}

TEST(ArmIkDls, HoldsTheElbowLimitForATooNearTarget) {
  ExpectHoldsElbowLimitForTooNearTarget(IkMethod::kDls);
}

TEST(ArmIkDls, HonoursItsStartAndIterationCap) {
  ExpectHonoursStartAndIterationCap(IkMethod::kDls);
}

TEST(ArmIkDls, RejectsInvalidInput) {
  ExpectRejectsInvalidInput(IkMethod::kDls);
}

}  // namespace
}  // namespace objik::ik
