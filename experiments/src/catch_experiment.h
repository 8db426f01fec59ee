// `objik run catch` (issue 6 §5, CONTRACT.md "catch").
#ifndef OBJIK_EXP_SRC_CATCH_EXPERIMENT_H_
#define OBJIK_EXP_SRC_CATCH_EXPERIMENT_H_

#include <memory>

#include "objik/exp/experiment.h"

namespace objik::exp {

// The catch driver: seeded throws at the catcher, one CSV row per throw.
std::unique_ptr<Experiment> MakeCatchExperiment();

}  // namespace objik::exp

#endif  // OBJIK_EXP_SRC_CATCH_EXPERIMENT_H_
