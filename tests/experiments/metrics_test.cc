// Metric functions against analytic cases (issue 5 "What must be shown").
#include "objik/exp/metrics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <limits>
#include <vector>

namespace objik::exp {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kRate = 500;  // Hz, the jitter experiment's sampling

// Speed of a minimum-jerk reach of `distance` [m] in `duration` [s]:
// v = 30 D/T tau^2 (1 - tau)^2, sampled at `rate` from t = 0 to T.
std::vector<double> MinimumJerkSpeed(double distance, double duration,
                                     double rate) {
  const int n = static_cast<int>(std::round(duration * rate)) + 1;
  std::vector<double> v(n);
  for (int i = 0; i < n; ++i) {
    const double tau = i / (rate * duration);
    v[i] = 30 * distance / duration * tau * tau * (1 - tau) * (1 - tau);
  }
  return v;
}

// offset + amplitude sin(2 pi f t) over `seconds`.
std::vector<double> Sine(double amplitude, double hz, double seconds,
                         double offset = 0, double phase = 0) {
  std::vector<double> x(static_cast<size_t>(seconds * kRate));
  for (size_t i = 0; i < x.size(); ++i) {
    x[i] = offset + amplitude * std::sin(2 * kPi * hz * i / kRate + phase);
  }
  return x;
}

TEST(Percentile, InterpolatesLinearlyBetweenOrderStatistics) {
  const std::vector<double> values = {5, 1, 4, 2, 3};  // sorted 1..5
  EXPECT_DOUBLE_EQ(Percentile(values, 0), 1);
  EXPECT_DOUBLE_EQ(Percentile(values, 50), 3);
  EXPECT_DOUBLE_EQ(Percentile(values, 100), 5);
  EXPECT_DOUBLE_EQ(Percentile(values, 95), 4.8);  // numpy: 4.8
  EXPECT_DOUBLE_EQ(Percentile({1, 2, 3, 4}, 50), 2.5);
}

TEST(Percentile, OfOneToHundredMatchesNumpy) {
  std::vector<double> values;
  for (int i = 100; i >= 1; --i) values.push_back(i);
  const Percentiles p = SummarizePercentiles(values);
  EXPECT_DOUBLE_EQ(p.p50, 50.5);
  EXPECT_DOUBLE_EQ(p.p95, 95.05);
  EXPECT_DOUBLE_EQ(p.max, 100);
}

TEST(Percentile, SkipsNaNAndIsNaNWhenEmpty) {
  EXPECT_DOUBLE_EQ(Percentile({kNaN, 2, kNaN, 4}, 50), 3);
  EXPECT_TRUE(std::isnan(Percentile({}, 50)));
  EXPECT_TRUE(std::isnan(SummarizePercentiles({kNaN}).max));
  EXPECT_THROW(Percentile({1}, 101), std::invalid_argument);
}

TEST(Rms, OfKnownData) {
  EXPECT_DOUBLE_EQ(Rms({3, -4, 3, -4}), std::sqrt(12.5));
  EXPECT_DOUBLE_EQ(Mean({1, 2, kNaN, 6}), 3);
  EXPECT_DOUBLE_EQ(Max({1, kNaN, -2}), 1);
  EXPECT_DOUBLE_EQ(Fraction({true, false, false, true}), 0.5);
  EXPECT_TRUE(std::isnan(Rms({})));
}

TEST(Fft, MatchesADirectDft) {
  std::vector<std::complex<double>> x(16);
  for (size_t i = 0; i < x.size(); ++i) x[i] = {std::cos(0.7 * i * i), 0.1 * i};
  std::vector<std::complex<double>> fft = x;
  Fft(&fft);
  for (size_t k = 0; k < x.size(); ++k) {
    std::complex<double> sum = 0;
    for (size_t i = 0; i < x.size(); ++i) {
      sum += x[i] * std::polar(1.0, -2 * kPi * k * i / x.size());
    }
    EXPECT_NEAR(std::abs(fft[k] - sum), 0, 1e-9) << k;
  }
  std::vector<std::complex<double>> bad(12);
  EXPECT_THROW(Fft(&bad), std::invalid_argument);
}

TEST(HighPassRms, OfA12HzWobbleIsItsRms) {
  for (double amplitude : {0.0001, 0.5, 3.0}) {
    // on an offset and a slow drift, as the palm-to-contact offset has
    std::vector<double> x = Sine(amplitude, 12, 4, 0.02);
    for (size_t i = 0; i < x.size(); ++i) x[i] += 0.01 * i / kRate;
    EXPECT_NEAR(HighPassRms(x, kRate) / (amplitude / std::sqrt(2)), 1, 0.02)
        << amplitude;
  }
}

TEST(HighPassRms, OfA1HzSignalIsAboutZero) {
  const std::vector<double> x = Sine(1.0, 1, 4, 0.3, 0.4);
  EXPECT_LT(HighPassRms(x, kRate), 0.005);  // 1 % of the 1 Hz amplitude
  EXPECT_NEAR(HighPassRms(Sine(0, 1, 1, 2.5), kRate), 0, 1e-12);  // constant
}

TEST(HighPassRms, IsHalfPowerAtTheCutOff) {
  // filtfilt of a Butterworth: |H|^2 = 1/2 at the cut-off
  const double rms = HighPassRms(Sine(1.0, kJitterCutoffHz, 20), kRate);
  EXPECT_NEAR(rms, 0.5 / std::sqrt(2), 0.01);
}

TEST(HighPassRms, OfAVectorSignalAddsTheAxes) {
  std::vector<std::array<double, 3>> xyz;
  const std::vector<double> x = Sine(3, 12, 4), y = Sine(4, 20, 4, 1, 0.5);
  for (size_t i = 0; i < x.size(); ++i) xyz.push_back({x[i], y[i], 0.5});
  EXPECT_NEAR(HighPassRms(xyz, kRate), 5 / std::sqrt(2),
              0.02 * 5 / std::sqrt(2));
}

TEST(HighPass, RejectsACutOffAboveNyquist) {
  EXPECT_THROW(HighPass({1, 2, 3}, 8, 5), std::invalid_argument);
  EXPECT_THROW(HighPass({1, 2, 3}, 0, 5), std::invalid_argument);
}

TEST(Sparc, OfAMinimumJerkReachIsMinus1_40) {
  for (double duration : {0.5, 1.0, 2.0}) {
    for (double distance : {0.1, 0.4}) {
      const double sparc =
          Sparc(MinimumJerkSpeed(distance, duration, kRate), kRate);
      EXPECT_NEAR(sparc, -1.40, 0.02) << duration << " s, " << distance;
    }
  }
}

TEST(Sparc, IsLowerForAJerkierMovement) {
  std::vector<double> v = MinimumJerkSpeed(0.3, 1.0, kRate);
  const double smooth = Sparc(v, kRate);
  for (size_t i = 0; i < v.size(); ++i) {
    v[i] *= 1 + 0.3 * std::sin(2 * kPi * 4 * i / kRate);  // 4 Hz tremor
  }
  EXPECT_LT(Sparc(v, kRate), smooth - 0.2);
  EXPECT_TRUE(std::isnan(Sparc({0, 0, 0}, kRate)));
}

TEST(Ldlj, OfAMinimumJerkReachIsMinus5_3) {
  // speed-based variant: -ln(T^3 / v_peak^2 * 720 D^2 / T^5) = -ln(204.8)
  for (double duration : {0.5, 1.0, 2.0}) {
    const double ldlj = Ldlj(MinimumJerkSpeed(0.3, duration, kRate), kRate);
    EXPECT_NEAR(ldlj, -std::log(204.8), 0.02) << duration;
    EXPECT_NEAR(ldlj, -5.3, 0.1);
  }
}

TEST(Ldlj, IsLowerForAJerkierMovement) {
  std::vector<double> v = MinimumJerkSpeed(0.3, 1.0, kRate);
  const double smooth = Ldlj(v, kRate);
  for (size_t i = 0; i < v.size(); ++i) {
    v[i] *= 1 + 0.1 * std::sin(2 * kPi * 6 * i / kRate);
  }
  EXPECT_LT(Ldlj(v, kRate), smooth - 1);
  EXPECT_TRUE(std::isnan(Ldlj({1, 2}, kRate)));
}

TEST(LagSeconds, OfAShiftedSignalIsTheShift) {
  // a band-limited, non-periodic signal, shifted by 37.4 samples
  const auto signal = [](double t) {
    return std::sin(2 * kPi * 1.3 * t) + 0.6 * std::sin(2 * kPi * 3.1 * t + 1) +
           0.3 * std::sin(2 * kPi * 0.37 * t + 2);
  };
  const double lag = 37.4 / kRate;
  std::vector<double> reference, delayed;
  for (int i = 0; i < 2000; ++i) {
    reference.push_back(signal(i / kRate));
    delayed.push_back(5 + 2 * signal(i / kRate - lag));  // offset and gain
  }
  EXPECT_NEAR(LagSeconds(reference, delayed, kRate, 0.2), lag, 0.2 / kRate);
  EXPECT_NEAR(LagSeconds(delayed, reference, kRate, 0.2), -lag, 0.2 / kRate);
  EXPECT_NEAR(LagSeconds(reference, reference, kRate, 0.2), 0, 1e-9);
}

TEST(LagSeconds, IsNaNForAConstantSignal) {
  EXPECT_TRUE(std::isnan(LagSeconds({1, 1, 1, 1}, {1, 2, 3, 4}, kRate, 1)));
  EXPECT_THROW(LagSeconds({1, 2, 3}, {1, 2, 3}, kRate, -1),
               std::invalid_argument);
}

}  // namespace
}  // namespace objik::exp
