// Signal metrics (metrics.h): zero-phase Butterworth high-pass, radix-2 FFT,
// SPARC and LDLJ (Balasubramanian et al. 2015).
#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "objik/exp/metrics.h"

namespace objik::exp {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kPi = 3.14159265358979323846;

// One second-order section y = (b0 + b1 z^-1 + b2 z^-2) / (1 + a1 z^-1 +
// a2 z^-2) x, run in transposed direct form II.
struct Biquad {
  double b0, b1, b2, a1, a2;

  // Filters `x` in place, starting in the steady state of a constant input
  // equal to x[0] (so a step at the start causes no transient).
  void Run(std::vector<double>* x) const {
    if (x->empty()) return;
    const double x0 = x->front();
    const double y0 = x0 * (b0 + b1 + b2) / (1 + a1 + a2);
    double z1 = (b1 + b2) * x0 - (a1 + a2) * y0;
    double z2 = b2 * x0 - a2 * y0;
    for (double& v : *x) {
      const double in = v;
      const double out = b0 * in + z1;
      z1 = b1 * in - a1 * out + z2;
      z2 = b2 * in - a2 * out;
      v = out;
    }
  }
};

// The Butterworth high-pass of order kHighPassOrder as biquads: RBJ
// high-pass sections (bilinear transform pre-warped at the cut-off) with the
// Butterworth pole quality factors Q_k = 1 / (2 cos((2k + 1) pi / 2n)).
std::vector<Biquad> ButterworthHighPass(double sample_rate_hz,
                                        double cutoff_hz) {
  const double w0 = 2 * kPi * cutoff_hz / sample_rate_hz;
  const double cos_w0 = std::cos(w0), sin_w0 = std::sin(w0);
  std::vector<Biquad> sections;
  for (int k = 0; k < kHighPassOrder / 2; ++k) {
    const double q =
        1 / (2 * std::cos((2 * k + 1) * kPi / (2 * kHighPassOrder)));
    const double alpha = sin_w0 / (2 * q);
    const double a0 = 1 + alpha;
    const double b = (1 + cos_w0) / 2 / a0;
    sections.push_back({b, -2 * b, b, -2 * cos_w0 / a0, (1 - alpha) / a0});
  }
  return sections;
}

// One pass of every section over `x`.
void Cascade(const std::vector<Biquad>& sections, std::vector<double>* x) {
  for (const Biquad& section : sections) section.Run(x);
}

// `signal` extended by `pad` samples at each end by odd reflection about the
// end samples (keeps value and slope continuous).
std::vector<double> OddExtension(const std::vector<double>& signal,
                                 size_t pad) {
  const size_t n = signal.size();
  std::vector<double> out;
  out.reserve(n + 2 * pad);
  for (size_t k = pad; k >= 1; --k) out.push_back(2 * signal[0] - signal[k]);
  out.insert(out.end(), signal.begin(), signal.end());
  for (size_t k = 1; k <= pad; ++k) {
    out.push_back(2 * signal[n - 1] - signal[n - 1 - k]);
  }
  return out;
}

void CheckRate(double sample_rate_hz, const char* function) {
  if (!(sample_rate_hz > 0) || !std::isfinite(sample_rate_hz)) {
    throw std::invalid_argument(std::string(function) +
                                ": sample rate must be > 0");
  }
}

}  // namespace

std::vector<double> HighPass(const std::vector<double>& signal,
                             double sample_rate_hz, double cutoff_hz) {
  CheckRate(sample_rate_hz, "HighPass");
  if (!(cutoff_hz > 0 && cutoff_hz < sample_rate_hz / 2)) {
    throw std::invalid_argument(
        "HighPass: cut-off must be in (0, sample rate / 2)");
  }
  if (signal.size() < 2) return std::vector<double>(signal.size(), 0.0);
  const std::vector<Biquad> sections =
      ButterworthHighPass(sample_rate_hz, cutoff_hz);
  // odd extension: 3 periods of the cut-off, at most n - 1 samples
  const size_t pad =
      std::min(signal.size() - 1,
               static_cast<size_t>(std::ceil(3 * sample_rate_hz / cutoff_hz)));
  std::vector<double> x = OddExtension(signal, pad);
  // forward, backward: zero phase, magnitude |H|^2
  Cascade(sections, &x);
  std::reverse(x.begin(), x.end());
  Cascade(sections, &x);
  std::reverse(x.begin(), x.end());
  return std::vector<double>(x.begin() + pad, x.end() - pad);
}

double HighPassRms(const std::vector<double>& signal, double sample_rate_hz,
                   double cutoff_hz) {
  if (signal.empty()) return kNaN;
  return Rms(HighPass(signal, sample_rate_hz, cutoff_hz));
}

double HighPassRms(const std::vector<std::array<double, 3>>& signal,
                   double sample_rate_hz, double cutoff_hz) {
  if (signal.empty()) return kNaN;
  double sum = 0;
  for (int axis = 0; axis < 3; ++axis) {
    std::vector<double> component(signal.size());
    for (size_t i = 0; i < signal.size(); ++i) component[i] = signal[i][axis];
    const double rms = HighPassRms(component, sample_rate_hz, cutoff_hz);
    sum += rms * rms;
  }
  return std::sqrt(sum);
}

void Fft(std::vector<std::complex<double>>* data) {
  std::vector<std::complex<double>>& a = *data;
  const size_t n = a.size();
  if (n == 0 || (n & (n - 1)) != 0) {
    throw std::invalid_argument("Fft: size must be a power of two");
  }
  // bit-reversal permutation
  for (size_t i = 1, j = 0; i < n; ++i) {
    size_t bit = n >> 1;
    for (; j & bit; bit >>= 1) j ^= bit;
    j ^= bit;
    if (i < j) std::swap(a[i], a[j]);
  }
  // butterflies, doubling the transform length each pass
  for (size_t len = 2; len <= n; len <<= 1) {
    const double angle = -2 * kPi / static_cast<double>(len);
    for (size_t start = 0; start < n; start += len) {
      for (size_t k = 0; k < len / 2; ++k) {
        const std::complex<double> w = std::polar(1.0, angle * k);
        const std::complex<double> u = a[start + k];
        const std::complex<double> v = a[start + k + len / 2] * w;
        a[start + k] = u + v;
        a[start + k + len / 2] = u - v;
      }
    }
  }
}

double Sparc(const std::vector<double>& speed, double sample_rate_hz) {
  CheckRate(sample_rate_hz, "Sparc");
  if (speed.size() < 2) return kNaN;
  // zero-padded spectrum, normalised to its peak
  const int levels =
      static_cast<int>(std::ceil(std::log2(static_cast<double>(speed.size()))));
  const size_t nfft = size_t{1} << (levels + kSparcPadLevel);
  std::vector<std::complex<double>> spectrum(nfft);
  std::copy(speed.begin(), speed.end(), spectrum.begin());
  Fft(&spectrum);
  std::vector<double> magnitude(nfft);
  for (size_t k = 0; k < nfft; ++k) magnitude[k] = std::abs(spectrum[k]);
  const double peak = *std::max_element(magnitude.begin(), magnitude.end());
  if (!(peak > 0)) return kNaN;
  // bins up to the maximum cut-off, then the adaptive (threshold) band
  const double df = sample_rate_hz / static_cast<double>(nfft);
  const size_t last_bin = std::min(
      nfft - 1, static_cast<size_t>(std::floor(kSparcMaxCutoffHz / df)));
  size_t first = nfft, last = 0;
  for (size_t k = 0; k <= last_bin; ++k) {
    if (magnitude[k] / peak >= kSparcAmplitudeThreshold) {
      first = std::min(first, k);
      last = k;
    }
  }
  if (first >= last) return 0;  // a single point has no arc length
  // arc length with frequency normalised by the band width
  const double band = static_cast<double>(last - first) * df;
  double length = 0;
  for (size_t k = first + 1; k <= last; ++k) {
    const double dm = (magnitude[k] - magnitude[k - 1]) / peak;
    length += std::hypot(df / band, dm);
  }
  return -length;
}

double Ldlj(const std::vector<double>& speed, double sample_rate_hz) {
  CheckRate(sample_rate_hz, "Ldlj");
  if (speed.size() < 3) return kNaN;
  double peak = 0;
  for (double v : speed) peak = std::max(peak, std::abs(v));
  if (!(peak > 0)) return kNaN;
  // integral of the squared second derivative of speed (second differences)
  const double dt = 1 / sample_rate_hz;
  double integral = 0;
  for (size_t i = 1; i + 1 < speed.size(); ++i) {
    const double jerk =
        (speed[i + 1] - 2 * speed[i] + speed[i - 1]) / (dt * dt);
    integral += jerk * jerk * dt;
  }
  // duration n dt, as the reference code (closer to the continuous value
  // than (n - 1) dt, as the second differences miss the end intervals)
  const double duration = static_cast<double>(speed.size()) * dt;
  const double dimensionless = std::pow(duration, 3) / (peak * peak) * integral;
  return -std::log(dimensionless);
}

}  // namespace objik::exp
