// The solvers behind ArmIkJob::Run (internal). Each gets a validated job,
// except SolveAnalytic, which validates it itself.
#ifndef OBJIK_IK_SRC_ARM_IK_SOLVERS_H_
#define OBJIK_IK_SRC_ARM_IK_SOLVERS_H_

#include "objik/ik/arm_ik.h"

namespace objik::ik::internal {

ArmIkResult SolveAnalytic(const ArmIkJob& job);  // arm_ik_analytic.cc
ArmIkResult SolveCcd(const ArmIkJob& job);       // arm_ik_iterative.cc
ArmIkResult SolveFabrik(const ArmIkJob& job);    // arm_ik_iterative.cc
ArmIkResult SolveDls(const ArmIkJob& job);       // arm_ik_dls.cc

}  // namespace objik::ik::internal

#endif  // OBJIK_IK_SRC_ARM_IK_SOLVERS_H_
