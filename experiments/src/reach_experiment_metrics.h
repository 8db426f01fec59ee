// The summary metrics of `objik run reach` from its trial table
// (CONTRACT.md "reach"), internal to the reach driver.
#ifndef OBJIK_EXPERIMENTS_SRC_REACH_EXPERIMENT_METRICS_H_
#define OBJIK_EXPERIMENTS_SRC_REACH_EXPERIMENT_METRICS_H_

#include <string>
#include <vector>

#include "objik/exp/experiment.h"
#include "objik/exp/results_io.h"

namespace objik::exp {

// Sets the CONTRACT.md reach metrics, the per-kind p95s and the in-range
// split from the trial table (columns as reach_experiment.cc writes them);
// `kinds` is each row's primitive kind, `solve_ns` the timed solves of the
// grabbed trials.
void SetReachMetrics(const CsvTable& table,
                     const std::vector<std::string>& kinds,
                     const std::vector<double>& solve_ns, ResultSink* sink);

}  // namespace objik::exp

#endif  // OBJIK_EXPERIMENTS_SRC_REACH_EXPERIMENT_METRICS_H_
