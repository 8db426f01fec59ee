// Metric functions of the experiments (issue 5, CONTRACT.md "Metrics"):
// percentiles, RMS, the >5 Hz RMS of a sampled signal, movement smoothness
// (SPARC and LDLJ of Balasubramanian et al. 2015) and lag by
// cross-correlation. Plain functions of std::vector<double>; no state.
//
// Conventions: NaN samples are skipped by the order statistics and by Rms;
// an empty input (or one that is all NaN) gives NaN, which the summary
// writes as null. Signal functions take uniformly sampled signals at
// `sample_rate_hz` and throw std::invalid_argument on a bad rate.
#ifndef OBJIK_EXP_METRICS_H_
#define OBJIK_EXP_METRICS_H_

#include <array>
#include <complex>
#include <vector>

namespace objik::exp {

// ---------------------------------------------------------------------------
// Order statistics.

// The p-th percentile (p in [0, 100]) with linear interpolation between
// order statistics (numpy's default, Hyndman & Fan type 7). Throws
// std::invalid_argument when p is outside [0, 100].
double Percentile(std::vector<double> values, double p);

// The three order statistics every error metric reports.
struct Percentiles {
  double p50 = 0;  // median
  double p95 = 0;  // 95th percentile
  double max = 0;  // largest value
};
// p50, p95 and max of `values` in one sort (NaN each when empty).
Percentiles SummarizePercentiles(std::vector<double> values);

// Largest value (NaN when empty).
double Max(const std::vector<double>& values);
// Arithmetic mean (NaN when empty).
double Mean(const std::vector<double>& values);
// Root mean square sqrt(mean(x^2)) (NaN when empty).
double Rms(const std::vector<double>& values);
// The fraction of `flags` that are true (NaN when empty).
double Fraction(const std::vector<bool>& flags);

// ---------------------------------------------------------------------------
// High-pass RMS (hold jitter).

// The jitter cut-off of CONTRACT.md ("RMS of the >5 Hz part").
inline constexpr double kJitterCutoffHz = 5.0;
// Order of the Butterworth prototype (two biquads); run forward and
// backward, the magnitude response is |H|^2 (effective order 8, -6 dB at
// the cut-off, zero phase).
inline constexpr int kHighPassOrder = 4;

// Zero-phase high-pass filter: a 4th-order Butterworth high-pass (bilinear
// transform with pre-warping, two cascaded biquads in transposed direct form
// II) applied forward, then backward (like scipy.signal.filtfilt). Edge
// transients are suppressed as filtfilt does: the signal is extended at both
// ends by odd reflection (2 x[0] - x[k], up to 3 periods of the cut-off or
// n - 1 samples) and each pass starts in the steady state of its first
// sample. Returns a signal of the same length. Throws std::invalid_argument
// unless 0 < cutoff_hz < sample_rate_hz / 2.
std::vector<double> HighPass(const std::vector<double>& signal,
                             double sample_rate_hz,
                             double cutoff_hz = kJitterCutoffHz);

// RMS of HighPass(signal): for a sine of amplitude A well above the cut-off
// this is A / sqrt(2); well below, about 0. NaN when empty.
double HighPassRms(const std::vector<double>& signal, double sample_rate_hz,
                   double cutoff_hz = kJitterCutoffHz);

// RMS of the length of the high-passed vector signal (each axis filtered on
// its own): sqrt(sum over axes of HighPassRms^2). For the palm-to-contact
// offset (n x 3).
double HighPassRms(const std::vector<std::array<double, 3>>& signal,
                   double sample_rate_hz, double cutoff_hz = kJitterCutoffHz);

// ---------------------------------------------------------------------------
// Smoothness of a speed profile (Balasubramanian, Melendez-Calderon,
// Roby-Brami & Burdet 2015, "On the analysis of movement smoothness",
// J NeuroEng Rehabil 12:112, and their reference code).

// SPARC parameters of Balasubramanian et al. 2015.
inline constexpr double kSparcAmplitudeThreshold = 0.05;  // of the peak
inline constexpr double kSparcMaxCutoffHz = 10.0;         // upper bound
inline constexpr int kSparcPadLevel = 4;  // FFT length 2^(ceil(log2 n) + 4)

// Spectral arc length of a speed profile: the negative arc length of its
// Fourier magnitude spectrum, normalised to its peak, with frequency
// normalised by the cut-off, from 0 Hz up to the adaptive cut-off (the last
// frequency <= kSparcMaxCutoffHz where the magnitude is >= 0.05, after the
// first such frequency). Dimensionless, <= 0; a minimum-jerk reach scores
// -1.40, less smooth movements lower values. The spectrum is the radix-2 FFT
// of the profile zero-padded to 2^(ceil(log2 n) + 4) points. NaN for fewer
// than 2 samples or a profile that is all zero.
double Sparc(const std::vector<double>& speed, double sample_rate_hz);

// Log dimensionless jerk of a speed profile v(t), t in [0, T]:
//   LDLJ = -ln( T^3 / v_peak^2 * integral of (d^2 v / dt^2)^2 dt ),
// the speed-based variant of Balasubramanian et al. 2015 (their eq. for
// speed; jerk is the second derivative of speed, by second differences;
// T = n / rate as in their reference code). A minimum-jerk reach scores
// -ln(204.8) = -5.32 in this variant (the position-based variant,
// T^5 / A^2 * integral of position jerk^2, would give -ln(720) = -6.58). NaN
// for fewer than 3 samples or a zero profile.
double Ldlj(const std::vector<double>& speed, double sample_rate_hz);

// ---------------------------------------------------------------------------
// Lag.

// How far `delayed` lags behind `reference` [s]: the shift that maximises
// their normalised cross-correlation (means removed, each lag normalised by
// the energy of the overlapping parts), searched over
// [-max_lag_s, max_lag_s] and refined to a fraction of a sample by a
// parabola through the peak. Positive when `delayed` follows `reference`
// (delayed(t) ~ reference(t - lag)). Both signals are sampled at the same
// times. The signals must vary: for an object moving on a line correlate
// velocities, not positions (a ramp correlates equally at every shift).
// NaN when fewer than 3 samples overlap or a signal is constant. Throws
// std::invalid_argument on a bad rate or a negative max_lag_s.
double LagSeconds(const std::vector<double>& reference,
                  const std::vector<double>& delayed, double sample_rate_hz,
                  double max_lag_s);

// ---------------------------------------------------------------------------
// Building blocks, exposed for tests.

// In-place iterative radix-2 FFT (forward, no scaling). Throws
// std::invalid_argument unless the size is a power of two.
void Fft(std::vector<std::complex<double>>* data);

}  // namespace objik::exp

#endif  // OBJIK_EXP_METRICS_H_
