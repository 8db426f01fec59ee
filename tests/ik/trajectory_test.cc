#include "objik/ik/trajectory.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "objik/ik/rotation.h"

namespace objik::ik {
namespace {

constexpr double kDt = 0.002;

// Steps a flight exactly as MuJoCo's Euler does: v += dt g, x += dt v
// (with `extra`, a constant acceleration besides gravity).
ObservationWindow SemiImplicitFlight(Vec3 p, Vec3 v, int steps, int every,
                                     double t_start = 0.0,
                                     Vec3 extra = Vec3(0.0)) {
  ObservationWindow window(steps / every + 2);
  const Vec3 g = Vec3(0, 0, -kGravity) + extra;
  for (int n = 0; n <= steps; ++n) {
    if (n % every == 0) {
      Observation o;
      o.t = t_start + n * kDt;
      o.p_WO = p;
      window.Push(o);
    }
    v += kDt * g;
    p += kDt * v;
  }
  return window;
}

TEST(ObservationWindow, KeepsTheNewestObservationsOldestFirst) {
  ObservationWindow window(3);
  for (int i = 0; i < 5; ++i) {
    Observation o;
    o.t = i;
    window.Push(o);
  }
  ASSERT_EQ(window.size(), 3);
  EXPECT_EQ(window[0].t, 2);
  EXPECT_EQ(window[2].t, 4);
  EXPECT_EQ(window.newest().t, 4);
  window.Clear();
  EXPECT_TRUE(window.empty());
}

TEST(BallisticPath, DiscreteModelDepartsFromTheParabolaByHalfGDtT) {
  BallisticPath discrete;
  discrete.v0_W = Vec3(3, 0, 4);
  BallisticPath parabola = discrete;
  parabola.model.dt = 0;
  const double t = 0.8;
  const double bias =
      glm::length(discrete.PositionAt(t) - parabola.PositionAt(t));
  EXPECT_NEAR(bias, 0.5 * kGravity * kDt * t, 1e-12);
  EXPECT_NEAR(bias * 1000, 7.848, 1e-3);
}

TEST(BallisticPath, ReAnchoringKeepsEveryPosition) {
  BallisticPath path;
  path.t0 = 0.3;
  path.p0_W = Vec3(1, 2, 3);
  path.v0_W = Vec3(-4, 0.5, 6);
  const BallisticPath moved = path.AnchoredAt(1.1);
  for (double t : {0.0, 0.5, 1.7}) {
    EXPECT_NEAR(glm::length(moved.PositionAt(t) - path.PositionAt(t)), 0,
                1e-12);
    EXPECT_NEAR(glm::length(moved.VelocityAt(t) - path.VelocityAt(t)), 0,
                1e-12);
  }
}

TEST(Fit, IsExactOnASemiImplicitEulerFlight) {
  // observe 0.3 s at 50 Hz, predict 0.7 s ahead
  const Vec3 p0(4, -0.5, 1.5), v0(-6, 0.8, 3.5);
  const ObservationWindow window = SemiImplicitFlight(p0, v0, 150, 10);
  const TrajectoryFit fit = Fit(window);
  ASSERT_TRUE(fit.ok());
  EXPECT_LT(fit.rms_residual_m, 1e-12);
  const ObservationWindow truth = SemiImplicitFlight(p0, v0, 500, 500);
  EXPECT_LT(glm::length(fit.Predict(1.0).p_WO - truth.newest().p_WO), 1e-9);
}

// --air-drag's first order: a constant acceleration besides gravity is
// fitted exactly, and the prediction follows it; without fit_drag the same
// flight is mispredicted. Two observation times leave the drag-free fit.
TEST(Fit, WithDragFitsAConstantExtraAccelerationExactly) {
  const Vec3 p0(4, -0.5, 1.5), v0(-6, 0.8, 3.5), drag(1.2, -0.1, 0.4);
  const ObservationWindow window =
      SemiImplicitFlight(p0, v0, 150, 10, 0.0, drag);
  FitOptions options;
  options.fit_drag = true;
  const TrajectoryFit fit = Fit(window, options);
  ASSERT_TRUE(fit.ok());
  EXPECT_LT(glm::length(fit.drag_W - drag), 1e-9);
  EXPECT_LT(fit.rms_residual_m, 1e-12);
  const Vec3 truth =
      SemiImplicitFlight(p0, v0, 500, 500, 0.0, drag).newest().p_WO;
  EXPECT_LT(glm::length(fit.Predict(1.0).p_WO - truth), 1e-9);
  EXPECT_GT(glm::length(Fit(window).Predict(1.0).p_WO - truth), 0.1);
  // the third unknown widens the bound
  EXPECT_GT(fit.PositionStdDev(1.0, 0.005),
            Fit(window).PositionStdDev(1.0, 0.005));
  ObservationWindow two(4);
  two.Push(window[0]);
  two.Push(window[1]);
  FitOptions two_options = options;
  two_options.min_observations = 2;
  const TrajectoryFit fallback = Fit(two, two_options);
  ASSERT_TRUE(fallback.ok());
  EXPECT_EQ(fallback.drag_W, Vec3(0.0));
  EXPECT_EQ(fallback.path.model.g_W, Vec3(0, 0, -kGravity));
}

// The bias ½ g dt τ is linear in τ: a position fit of the textbook parabola
// absorbs it into the velocity (v + ½ g dt), so its positions agree, but its
// velocity is off by ½ g dt and a parabola started from the true state
// (qpos, qvel) is off by ½ g dt t.
TEST(Fit, TheParabolaModelAbsorbsTheBiasIntoItsVelocity) {
  const Vec3 p0(4, -0.5, 1.5), v0(-6, 0.8, 3.5);
  const ObservationWindow window = SemiImplicitFlight(p0, v0, 400, 1);
  FitOptions parabola;
  parabola.model.dt = 0;
  const TrajectoryFit textbook = Fit(window, parabola);
  const TrajectoryFit discrete = Fit(window);
  ASSERT_TRUE(textbook.ok() && discrete.ok());
  EXPECT_LT(
      glm::length(textbook.Predict(1.2).p_WO - discrete.Predict(1.2).p_WO),
      1e-9);
  const Vec3 v_err = textbook.Predict(0.8).v_WO - discrete.Predict(0.8).v_WO;
  EXPECT_NEAR(v_err.z, -0.5 * kGravity * kDt, 1e-9);
  // the discrete fit recovers the integrator's velocity state exactly
  EXPECT_LT(glm::length(discrete.Predict(0).v_WO - v0), 1e-9);
}

TEST(Fit, ReportsWhyItHasNoResult) {
  ObservationWindow window(8);
  EXPECT_EQ(Fit(window).status, FitStatus::kTooFewObservations);
  Observation o;
  for (int i = 0; i < 3; ++i) window.Push(o);
  EXPECT_EQ(Fit(window).status, FitStatus::kDegenerate);
  o.t = 1;
  o.p_WO.x = std::numeric_limits<double>::quiet_NaN();
  window.Push(o);
  EXPECT_EQ(Fit(window).status, FitStatus::kInvalidInput);
  window.Clear();
  for (double t : {0.0, 0.2, 0.1}) {
    o.t = t;
    o.p_WO = Vec3(0.0);
    window.Push(o);
  }
  EXPECT_EQ(Fit(window).status, FitStatus::kInvalidInput);
}

TEST(Fit, PositionStdDevMatchesMonteCarlo) {
  // 5 mm noise at 50 Hz for 0.3 s, prediction 0.2 s after the last sample
  constexpr double kSigma = 0.005;
  std::mt19937_64 rng(7);
  std::normal_distribution<double> noise(0.0, kSigma);
  const Vec3 p0(4, 0, 1.5), v0(-6, 0, 3);
  const ObservationWindow clean = SemiImplicitFlight(p0, v0, 140, 10);
  const double t_pred = clean.newest().t + 0.2;
  const Vec3 truth = Fit(clean).Predict(t_pred).p_WO;
  double sum_sq = 0;
  constexpr int kTrials = 4000;
  double std_dev = 0;
  for (int k = 0; k < kTrials; ++k) {
    ObservationWindow noisy(clean.capacity());
    for (int i = 0; i < clean.size(); ++i) {
      Observation o = clean[i];
      o.p_WO.x += noise(rng);
      noisy.Push(o);
    }
    const TrajectoryFit fit = Fit(noisy);
    sum_sq += std::pow(fit.Predict(t_pred).p_WO.x - truth.x, 2);
    std_dev = fit.PositionStdDev(t_pred, kSigma);
  }
  EXPECT_NEAR(std::sqrt(sum_sq / kTrials), std_dev, 0.05 * std_dev);
  // the "about 15 mm" p95 (3D): 2.80 σ_axis
  EXPECT_NEAR(2.796 * std_dev * 1000, 15.5, 1.0);
}

TEST(Fit, SpinIsExactForAConstantAngularVelocity) {
  // 12 rad/s for 0.3 s: more than half a turn, unwrapped step by step
  const Vec3 w_W(3, -8, 8.5);
  const Quat q0 = glm::normalize(Quat(0.3, 0.5, -0.2, 0.8));
  ObservationWindow window(32);
  SpinPath truth;
  truth.q0_WO = q0;
  truth.w_W = w_W;
  for (int i = 0; i <= 15; ++i) {
    Observation o;
    o.t = 0.02 * i;
    o.q_WO = truth.RotationAt(o.t);
    if (i % 2) o.q_WO = -o.q_WO;  // either sign of the quaternion
    window.Push(o);
  }
  const TrajectoryFit fit = Fit(window);
  ASSERT_TRUE(fit.has_spin);
  EXPECT_LT(glm::length(fit.spin.w_W - w_W), 1e-9);
  EXPECT_LT(RotationAngle(fit.Predict(1.0).q_WO, truth.RotationAt(1.0)), 1e-9);
}

// A tabulated rigid rotation gives the same bits as one stepped from t0,
// before, at and beyond the table's end (a book-like tumble, 0.5 s table).
TEST(SpinPath, ATabulatedTumbleIsTheSteppedOne) {
  SpinPath spin;
  spin.t0 = 0.1;
  spin.q0_WO = glm::normalize(Quat(0.3, 0.5, -0.2, 0.8));
  spin.w_W = Vec3(3, -8, 8.5);
  spin.inertia.principal = Vec3(1.5e-3, 3.0e-3, 4.3e-3);
  spin.inertia.q_OI = glm::normalize(Quat(0.9, 0.1, 0.3, -0.2));
  SpinPath table = spin;
  table.Tabulate(0.6);
  for (double t : {0.05, 0.1, 0.1011, 0.37, 0.6, 0.6013, 0.9}) {
    Quat q, q_table;
    Vec3 w, w_table;
    spin.StateAt(t, &q, &w);
    table.StateAt(t, &q_table, &w_table);
    EXPECT_EQ(q_table, q) << t;
    EXPECT_EQ(w_table, w) << t;
  }
  // the tumble is not a constant ω (the table is of something)
  SpinPath constant = spin;
  constant.inertia = RigidInertia{};
  EXPECT_GT(RotationAngle(constant.RotationAt(0.6), spin.RotationAt(0.6)), 0.1);
}

}  // namespace
}  // namespace objik::ik
