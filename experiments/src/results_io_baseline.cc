// Regression checks of a summary against its baseline (results_io.h).
#include <cmath>
#include <limits>

#include "objik/exp/results_io.h"

namespace objik::exp {
namespace {

bool Contains(const std::string& text, const char* part) {
  return text.find(part) != std::string::npos;
}

bool EndsWith(const std::string& text, const std::string& suffix) {
  return text.size() >= suffix.size() &&
         text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
}

}  // namespace

BaselineRule DefaultBaselineRule(const std::string& metric) {
  BaselineRule rule;
  if (Contains(metric, "_us_") || Contains(metric, "_ns_") ||
      EndsWith(metric, "_us") || EndsWith(metric, "_ns") ||
      metric == "trials" || metric == "reachable" || metric == "throws" ||
      metric == "catchable") {
    rule.better = Better::kIgnored;
  } else if (Contains(metric, "sparc") || Contains(metric, "ldlj") ||
             EndsWith(metric, "_pass") || metric == "pass_fraction" ||
             metric == "grabbed_fraction" ||
             metric == "grab_success_fraction" || metric == "success_rate" ||
             metric == "unreachable_fingers_open_fraction" ||
             metric == "in_range_reachable") {
    rule.better = Better::kHigher;
  }
  return rule;
}

std::vector<Regression> CompareWithBaseline(
    const Summary& current, const Summary& baseline,
    const std::function<BaselineRule(const std::string&)>& rule) {
  std::vector<Regression> regressions;
  for (const auto& [metric, base] : baseline.metrics.entries()) {
    const BaselineRule r = rule(metric);
    if (r.better == Better::kIgnored || !std::isfinite(base)) continue;
    const double slack = r.absolute + r.relative * std::abs(base);
    const double limit =
        r.better == Better::kLower ? base + slack : base - slack;
    const double* found = current.metrics.Find(metric);
    const double value =
        found ? *found : std::numeric_limits<double>::quiet_NaN();
    const bool ok =
        std::isfinite(value) &&
        (r.better == Better::kLower ? value <= limit : value >= limit);
    if (!ok) regressions.push_back({metric, base, value, limit});
  }
  return regressions;
}

std::string Describe(const std::string& experiment,
                     const Regression& regression) {
  return experiment + ": " + regression.metric + " = " +
         (std::isfinite(regression.current) ? FormatNumber(regression.current)
                                            : std::string("missing/null")) +
         ", worse than the limit " + FormatNumber(regression.limit) +
         " (baseline " + FormatNumber(regression.baseline) + ")";
}

}  // namespace objik::exp
