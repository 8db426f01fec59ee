// The summary metrics of `objik run reach` (reach_experiment_metrics.h).
#include "reach_experiment_metrics.h"

#include <algorithm>

#include "ik_experiments.h"
#include "objik/exp/metrics.h"

namespace objik::exp {
namespace {

// The reachable, grabbed trials whose contact frame the wrist's joints can
// take (in_range: want_miss_deg within kJointLimitSlackDeg): their count and
// palm / axis errors, apart from the trials whose grip asks the wrist for
// the impossible.
void SetInRangeMetrics(const CsvTable& table, ResultSink* sink) {
  const std::vector<double> reachable = table.Column("reachable"),
                            grabbed = table.Column("grabbed"),
                            in_range = table.Column("in_range"),
                            palm = table.Column("palm_err_mm"),
                            axis = table.Column("axis_err_deg");
  int count = 0;
  std::vector<double> p, a;
  for (size_t i = 0; i < reachable.size(); ++i) {
    if (reachable[i] == 0 || in_range[i] == 0) continue;
    ++count;
    if (grabbed[i] == 0) continue;
    p.push_back(palm[i]);
    a.push_back(axis[i]);
  }
  sink->SetMetric("in_range_reachable", count);
  sink->SetMetric("palm_err_mm_p95_in_range", Percentile(p, 95));
  sink->SetMetric("axis_err_deg_p95_in_range", Percentile(a, 95));
}

// palm_err_mm_p95_KIND and axis_err_deg_p95_KIND per primitive kind
// (reachable, grabbed trials), kinds in order of first appearance.
void SetPerKindMetrics(const CsvTable& table,
                       const std::vector<std::string>& kinds,
                       ResultSink* sink) {
  const std::vector<double> reachable = table.Column("reachable"),
                            grabbed = table.Column("grabbed"),
                            palm = table.Column("palm_err_mm"),
                            axis = table.Column("axis_err_deg");
  std::vector<std::string> seen;
  for (const std::string& kind : kinds) {
    if (std::find(seen.begin(), seen.end(), kind) != seen.end()) continue;
    seen.push_back(kind);
    std::vector<double> p, a;
    for (size_t i = 0; i < kinds.size(); ++i) {
      if (kinds[i] != kind || reachable[i] == 0 || grabbed[i] == 0) continue;
      p.push_back(palm[i]);
      a.push_back(axis[i]);
    }
    sink->SetMetric("palm_err_mm_p95_" + kind, Percentile(p, 95));
    sink->SetMetric("axis_err_deg_p95_" + kind, Percentile(a, 95));
  }
}

// How often a drawn placement within reach is one the arm can grip from
// rest (reach_experiment.cc redraws until it is): the share of placements
// drawn for the near trials that were (presentable_draw_fraction, the
// workspace the grip rules and joint limits cover) and the near trials
// left without one (unpresentable).
void SetPresentMetrics(const CsvTable& table, ResultSink* sink) {
  const std::vector<double> far = table.Column("placed_far"),
                            draws = table.Column("draws"),
                            presentable = table.Column("presentable");
  double drawn = 0, taken = 0, left = 0;
  for (size_t i = 0; i < far.size(); ++i) {
    if (far[i] != 0) continue;
    drawn += draws[i];
    taken += presentable[i];
    left += 1 - presentable[i];
  }
  sink->SetMetric("presentable_draw_fraction", drawn > 0 ? taken / drawn : 0);
  sink->SetMetric("unpresentable", left);
}

}  // namespace

// Sets the CONTRACT.md reach metrics from the table.
void SetReachMetrics(const CsvTable& table,
                     const std::vector<std::string>& kinds,
                     const std::vector<double>& solve_ns, ResultSink* sink) {
  const std::vector<double> reachable = table.Column("reachable");
  const std::vector<double> grabbed = table.Column("grabbed");
  std::vector<bool> grabbed_of_reachable, fingers_open, self, limits;
  std::vector<double> palm, wrist, axis, comfort, time;
  const auto column = [&table](const char* name) { return table.Column(name); };
  const std::vector<double> palm_all = column("palm_err_mm"),
                            wrist_all = column("wrist_err_mm"),
                            axis_all = column("axis_err_deg"),
                            comfort_all = column("comfort_dev_deg"),
                            time_all = column("time_to_grab_ms"),
                            contacts = column("self_contacts"),
                            excess = column("joint_limit_excess_deg");
  for (size_t i = 0; i < reachable.size(); ++i) {
    self.push_back(contacts[i] > 0);
    limits.push_back(excess[i] > kJointLimitSlackDeg);
    if (reachable[i] == 0) {
      fingers_open.push_back(grabbed[i] == 0);
      continue;
    }
    grabbed_of_reachable.push_back(grabbed[i] != 0);
    if (grabbed[i] == 0) continue;
    palm.push_back(palm_all[i]);
    wrist.push_back(wrist_all[i]);
    axis.push_back(axis_all[i]);
    comfort.push_back(comfort_all[i]);
    time.push_back(time_all[i]);
  }
  sink->SetMetric("trials", static_cast<double>(reachable.size()));
  sink->SetMetric("reachable",
                  static_cast<double>(grabbed_of_reachable.size()));
  sink->SetMetric("grabbed_fraction", Fraction(grabbed_of_reachable));
  sink->SetMetric("palm_err_mm_p50", Percentile(palm, 50));
  sink->SetMetric("palm_err_mm_p95", Percentile(palm, 95));
  sink->SetMetric("wrist_err_mm_p95", Percentile(wrist, 95));
  sink->SetMetric("axis_err_deg_p95", Percentile(axis, 95));
  sink->SetMetric("wrist_comfort_dev_deg_p50", Percentile(comfort, 50));
  sink->SetMetric("self_collision_fraction", Fraction(self));
  sink->SetMetric("joint_limit_violation_fraction", Fraction(limits));
  sink->SetMetric("unreachable_fingers_open_fraction", Fraction(fingers_open));
  sink->SetMetric("time_to_grab_ms_p50", Percentile(time, 50));
  sink->SetMetric("solve_ns_p50", Percentile(solve_ns, 50));
  sink->SetMetric("palm_err_mm_max", Max(palm));
  sink->SetMetric("axis_err_deg_max", Max(axis));
  SetPerKindMetrics(table, kinds, sink);
  SetInRangeMetrics(table, sink);
  SetPresentMetrics(table, sink);
}

}  // namespace objik::exp
