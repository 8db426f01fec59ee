// CCD and FABRIK comparison solvers (issue 3 §5) through ArmIkJob.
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

// Iteration caps used by the experiments (and the benchmark's 1e-5 m): CCD
// and FABRIK converge linearly, slowest near the straight arm.
constexpr int kCcdIterations = 100;
constexpr int kFabrikIterations = 100;
constexpr double kMinReachedFraction = 0.99;
constexpr double kBentRestRad = 10 * M_PI / 180;

TEST(ArmIkCcd, ReachesRandomTargetsFromAStraightRestPose) {
  ExpectReachesRandomTargets(IkMethod::kCcd, kCcdIterations, 0,
                             kMinReachedFraction);
}

TEST(ArmIkCcd, ReachesRandomTargetsFromABentRestPose) {
  ExpectReachesRandomTargets(IkMethod::kCcd, kCcdIterations, kBentRestRad,
                             kMinReachedFraction);
}

TEST(ArmIkCcd, StretchesTowardAnUnreachableTarget) {
  ExpectStretchesTowardUnreachable(IkMethod::kCcd);
}

TEST(ArmIkCcd, HoldsTheElbowLimitForATooNearTarget) {
  ExpectHoldsElbowLimitForTooNearTarget(IkMethod::kCcd);
}

TEST(ArmIkCcd, HonoursItsStartAndIterationCap) {
  ExpectHonoursStartAndIterationCap(IkMethod::kCcd);
}

TEST(ArmIkCcd, RejectsInvalidInput) {
  ExpectRejectsInvalidInput(IkMethod::kCcd);
}

TEST(ArmIkFabrik, ReachesRandomTargetsFromAStraightRestPose) {
  ExpectReachesRandomTargets(IkMethod::kFabrik, kFabrikIterations, 0,
                             kMinReachedFraction);
}

TEST(ArmIkFabrik, ReachesRandomTargetsFromABentRestPose) {
  ExpectReachesRandomTargets(IkMethod::kFabrik, kFabrikIterations, kBentRestRad,
                             kMinReachedFraction);
}

TEST(ArmIkFabrik, StretchesTowardAnUnreachableTarget) {
  ExpectStretchesTowardUnreachable(IkMethod::kFabrik);
}

TEST(ArmIkFabrik, HoldsTheElbowLimitForATooNearTarget) {
  ExpectHoldsElbowLimitForTooNearTarget(IkMethod::kFabrik);
}

TEST(ArmIkFabrik, HonoursItsStartAndIterationCap) {
  ExpectHonoursStartAndIterationCap(IkMethod::kFabrik);
}

TEST(ArmIkFabrik, RejectsInvalidInput) {
  ExpectRejectsInvalidInput(IkMethod::kFabrik);
}

}  // namespace
}  // namespace objik::ik
