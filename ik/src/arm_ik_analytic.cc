// Placeholder until the solver lands; replaced by its implementation.
#include "arm_ik_solvers.h"

namespace objik::ik::internal {

ArmIkResult SolveAnalytic(const ArmIkJob&) { return ArmIkResult{}; }

}  // namespace objik::ik::internal
