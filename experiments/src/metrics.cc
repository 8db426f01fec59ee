// Order statistics, RMS and lag (metrics.h).
#include "objik/exp/metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

namespace objik::exp {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The finite-or-infinite (non-NaN) values of `values`, sorted.
std::vector<double> SortedWithoutNaN(std::vector<double> values) {
  values.erase(std::remove_if(values.begin(), values.end(),
                              [](double v) { return std::isnan(v); }),
               values.end());
  std::sort(values.begin(), values.end());
  return values;
}

// Type-7 percentile of sorted, NaN-free values.
double SortedPercentile(const std::vector<double>& sorted, double p) {
  if (sorted.empty()) return kNaN;
  const double rank = p / 100.0 * static_cast<double>(sorted.size() - 1);
  const size_t below = static_cast<size_t>(std::floor(rank));
  const size_t above = std::min(below + 1, sorted.size() - 1);
  const double t = rank - static_cast<double>(below);
  if (t == 0) return sorted[below];
  return sorted[below] + t * (sorted[above] - sorted[below]);
}

void CheckRate(double sample_rate_hz, const char* function) {
  if (!(sample_rate_hz > 0) || !std::isfinite(sample_rate_hz)) {
    throw std::invalid_argument(std::string(function) +
                                ": sample rate must be > 0");
  }
}

// Normalised cross-correlation of reference[i - k] and delayed[i] over their
// overlap (means already removed); NaN when the overlap is flat.
double Correlation(const std::vector<double>& r, const std::vector<double>& d,
                   int k) {
  const int n = static_cast<int>(d.size());
  double rd = 0, rr = 0, dd = 0;
  for (int i = std::max(0, k); i < std::min(n, n + k); ++i) {
    rd += r[i - k] * d[i];
    rr += r[i - k] * r[i - k];
    dd += d[i] * d[i];
  }
  if (rr <= 0 || dd <= 0) return kNaN;
  return rd / std::sqrt(rr * dd);
}

// `values` minus their mean, truncated to n samples.
std::vector<double> Centred(const std::vector<double>& values, size_t n) {
  std::vector<double> out(values.begin(), values.begin() + n);
  const double mean = Mean(out);
  for (double& v : out) v -= mean;
  return out;
}

}  // namespace

double Percentile(std::vector<double> values, double p) {
  if (!(p >= 0 && p <= 100)) {
    throw std::invalid_argument("Percentile: p must be in [0, 100]");
  }
  return SortedPercentile(SortedWithoutNaN(std::move(values)), p);
}

Percentiles SummarizePercentiles(std::vector<double> values) {
  const std::vector<double> sorted = SortedWithoutNaN(std::move(values));
  Percentiles out;
  out.p50 = SortedPercentile(sorted, 50);
  out.p95 = SortedPercentile(sorted, 95);
  out.max = sorted.empty() ? kNaN : sorted.back();
  return out;
}

double Max(const std::vector<double>& values) {
  double best = kNaN;
  for (double v : values) {
    if (!std::isnan(v) && (std::isnan(best) || v > best)) best = v;
  }
  return best;
}

double Mean(const std::vector<double>& values) {
  double sum = 0;
  size_t count = 0;
  for (double v : values) {
    if (std::isnan(v)) continue;
    sum += v;
    ++count;
  }
  return count == 0 ? kNaN : sum / static_cast<double>(count);
}

double Rms(const std::vector<double>& values) {
  double sum = 0;
  size_t count = 0;
  for (double v : values) {
    if (std::isnan(v)) continue;
    sum += v * v;
    ++count;
  }
  return count == 0 ? kNaN : std::sqrt(sum / static_cast<double>(count));
}

double Fraction(const std::vector<bool>& flags) {
  if (flags.empty()) return kNaN;
  const auto count = std::count(flags.begin(), flags.end(), true);
  return static_cast<double>(count) / static_cast<double>(flags.size());
}

double LagSeconds(const std::vector<double>& reference,
                  const std::vector<double>& delayed, double sample_rate_hz,
                  double max_lag_s) {
  CheckRate(sample_rate_hz, "LagSeconds");
  if (!(max_lag_s >= 0)) {
    throw std::invalid_argument("LagSeconds: max_lag_s must be >= 0");
  }
  const size_t n = std::min(reference.size(), delayed.size());
  if (n < 3) return kNaN;
  const std::vector<double> r = Centred(reference, n);
  const std::vector<double> d = Centred(delayed, n);
  // at least 3 samples must overlap at the largest shift
  const int max_lag = static_cast<int>(
      std::min<double>(std::floor(max_lag_s * sample_rate_hz), n - 3.0));
  // coarse search over whole samples
  std::vector<double> c(2 * max_lag + 1);
  int best = 0;
  for (int k = -max_lag; k <= max_lag; ++k) {
    c[k + max_lag] = Correlation(r, d, k);
    const double best_c = c[best + max_lag];
    if (!std::isnan(c[k + max_lag]) &&
        (std::isnan(best_c) || c[k + max_lag] > best_c)) {
      best = k;
    }
  }
  if (std::isnan(c[best + max_lag])) return kNaN;
  // parabola through the peak and its neighbours
  double shift = best;
  if (best > -max_lag && best < max_lag) {
    const double left = c[best + max_lag - 1], mid = c[best + max_lag],
                 right = c[best + max_lag + 1];
    const double curvature = left - 2 * mid + right;
    if (curvature < 0) shift += 0.5 * (left - right) / curvature;
  }
  return shift / sample_rate_hz;
}

}  // namespace objik::exp
