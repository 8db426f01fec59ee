// The comparison solvers CCD, FABRIK and DLS (issue 3 §5) through ArmIkJob:
// every check runs for every solver.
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

// A solver and the iteration cap the experiments and the benchmark use
// (tolerance 1e-5 m): CCD and FABRIK converge linearly, slowest near the
// straight arm; Levenberg–Marquardt quadratically once its damping is small.
struct Solver {
  IkMethod method;
  int max_iterations;
};

constexpr double kMinReachedFraction = 0.99;
constexpr double kBentRestRad = 10 * M_PI / 180;

class ComparisonSolver : public ::testing::TestWithParam<Solver> {};

TEST_P(ComparisonSolver, ReachesRandomTargetsFromAStraightRestPose) {
  ExpectReachesRandomTargets(GetParam().method, GetParam().max_iterations, 0,
                             kMinReachedFraction);
}

TEST_P(ComparisonSolver, ReachesRandomTargetsFromABentRestPose) {
  ExpectReachesRandomTargets(GetParam().method, GetParam().max_iterations,
                             kBentRestRad, kMinReachedFraction);
}

TEST_P(ComparisonSolver, StretchesTowardAnUnreachableTarget) {
  ExpectStretchesTowardUnreachable(GetParam().method);
}

TEST_P(ComparisonSolver, HoldsTheElbowLimitForATooNearTarget) {
  ExpectHoldsElbowLimitForTooNearTarget(GetParam().method);
}

TEST_P(ComparisonSolver, HonoursItsStartAndIterationCap) {
  ExpectHonoursStartAndIterationCap(GetParam().method);
}

TEST_P(ComparisonSolver, RejectsInvalidInput) {
  ExpectRejectsInvalidInput(GetParam().method);
}

INSTANTIATE_TEST_SUITE_P(
    ArmIk, ComparisonSolver,
    ::testing::Values(Solver{IkMethod::kCcd, 100}, Solver{IkMethod::kFabrik, 100},
                      Solver{IkMethod::kDls, 50}),
    [](const ::testing::TestParamInfo<Solver>& info) {
      return std::string(IkMethodName(info.param.method));
    });

}  // namespace
}  // namespace objik::ik
