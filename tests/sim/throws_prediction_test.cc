// The predictor against real MuJoCo flights in scenes/catch.xml (issue 6 §3).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "objik/ik/rotation.h"
#include "objik/ik/trajectory.h"
#include "objik/sim/mj_math.h"
#include "objik/sim/throws.h"
#include "sim/mujoco_fixture.h"

namespace objik::sim {
namespace {

using testing::MujocoTest;

// A throw high above the scene: nothing to touch for 1 s.
Throw HighThrow(const Scene& scene, const std::string& object,
                const ik::Vec3& w_W) {
  Throw t;
  t.object = 0;
  t.body = scene.BodyId(object);
  t.p_WO = ik::Vec3(3, 0.5, 3);
  t.q_WO = glm::normalize(ik::Quat(0.9, 0.2, -0.3, 0.25));
  t.v_WO = ik::Vec3(-2, 0.5, 4);
  t.w_W = w_W;
  return t;
}

// Launches `t` (its object only) and observes it every step for `steps`.
void FlyAndObserve(Scene* scene, const std::string& object, const Throw& t,
                   int steps, const ObserverOptions& observer_options,
                   ik::ObservationWindow* window) {
  ThrowOptions options;
  options.objects = {object};
  Thrower thrower(scene, options, 1);
  thrower.Launch(t);
  ObjectObserver observer(scene, object, observer_options);
  observer.Update(window);
  for (int n = 0; n < steps; ++n) {
    mj_step(scene->model(), scene->data());
    observer.Update(window);
  }
}

// Ball and bottle (spinning): fit on every step of 1 s, and on the first
// 0.3 s extrapolated to 1 s; both exact to 1e-9 m.
TEST_F(MujocoTest, PredictorIsExactOnNoiseFreeMujocoFlights) {
  Scene& scene = LoadFile("scenes/catch.xml");
  for (const char* object : {"ball", "bottle"}) {
    scene.Reset();
    ik::ObservationWindow window(501);
    const Throw t = HighThrow(scene, object, ik::Vec3(4, -6, 9));
    FlyAndObserve(&scene, object, t, 500, {}, &window);
    ASSERT_EQ(window.size(), 501);
    const ik::TrajectoryFit all = ik::Fit(window);
    ASSERT_TRUE(all.ok());
    double max_err = 0;
    for (int i = 0; i < window.size(); ++i) {
      max_err = std::max(
          max_err, glm::length(all.Predict(window[i].t).p_WO - window[i].p_WO));
    }
    EXPECT_LT(max_err, 1e-9) << object;
    ik::ObservationWindow early(151);
    for (int i = 0; i <= 150; ++i) early.Push(window[i]);
    const ik::TrajectoryFit fit = ik::Fit(early);
    const double err =
        glm::length(fit.Predict(window.newest().t).p_WO - window.newest().p_WO);
    EXPECT_LT(err, 1e-9) << object;
    std::printf("[ predictor ] %s: max fit error %.2e m, 0.3 s -> 1 s %.2e m\n",
                object, max_err, err);
  }
}

// The χ distribution with 3 degrees of freedom: CDF.
double Chi3Cdf(double x) {
  return std::erf(x / std::sqrt(2.0)) -
         std::sqrt(2.0 / M_PI) * x * std::exp(-0.5 * x * x);
}

// p95 of |e| when throw i's error is σ_i χ₃ (a mixture over the throws).
double MixtureP95(const std::vector<double>& sigma) {
  double lo = 0, hi = 10 * *std::max_element(sigma.begin(), sigma.end());
  for (int k = 0; k < 100; ++k) {
    const double mid = 0.5 * (lo + hi);
    double cdf = 0;
    for (double s : sigma) cdf += Chi3Cdf(mid / s);
    (cdf / sigma.size() < 0.95 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

double P95(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[static_cast<size_t>(std::ceil(0.95 * v.size())) - 1];
}

// 5 mm noise at 50 Hz, 0.3 s of observation, prediction of the catch point
// (the throw's target, inside the envelope) over 200 seeded throws: the p95
// error is within 1.2x of the least-squares bound, the noise covariance
// propagated to the catch time.
TEST_F(MujocoTest, NoisyPredictionIsWithinTheLeastSquaresBound) {
  Scene& scene = LoadFile("scenes/catch.xml");
  ThrowOptions options;
  options.catchable_share = 1.0;
  Thrower thrower(&scene, options, 7);
  ObserverOptions noisy;
  noisy.noise_mm = 5;
  noisy.rate_hz = 50;
  std::vector<double> err_mm, sigma_mm;
  ik::ObservationWindow window(64);
  for (int k = 0; k < 200; ++k) {
    const Throw t = thrower.Next();
    const double t_release = thrower.Launch(t);
    noisy.seed = 1000 + k;
    ObjectObserver observer(&scene, options.objects[t.object], noisy);
    window.Clear();
    observer.Update(&window);
    for (int n = 0; n < 150; ++n) {  // 0.3 s: samples at 0, 20, ..., 300 ms
      mj_step(scene.model(), scene.data());
      observer.Update(&window);
    }
    const ik::TrajectoryFit fit = ik::Fit(window);
    ASSERT_TRUE(fit.ok());
    const double t_catch = t_release + t.flight_s;
    err_mm.push_back(1e3 *
                     glm::length(fit.Predict(t_catch).p_WO - t.p_W_target));
    sigma_mm.push_back(1e3 * fit.PositionStdDev(t_catch, 0.005));
  }
  const double measured = P95(err_mm), bound = MixtureP95(sigma_mm);
  std::printf(
      "[ predictor ] prediction_err_mm_p95_at_300ms %.1f, LS bound "
      "%.1f (ratio %.2f); horizon 0.2 s bound %.1f mm\n",
      measured, bound, measured / bound,
      2.796 * *std::min_element(sigma_mm.begin(), sigma_mm.end()));
  RecordProperty("prediction_err_mm_p95_at_300ms", std::to_string(measured));
  RecordProperty("ls_bound_mm_p95", std::to_string(bound));
  EXPECT_LT(measured, 1.2 * bound);
  EXPECT_GT(measured, 0.8 * bound);  // the bound is the right yardstick
}

// Orientation prediction over 1 s at 10 rad/s about an oblique axis, fitted
// on the first 0.1 s (noise-free). Constant ω is exact for the ball
// (isotropic inertia) only: MuJoCo integrates Euler's equations, so the
// others precess or tumble, and the error is printed. The rigid model with
// the object's inertia, fed ω from the last step, follows MuJoCo exactly.
double SpinErrorDeg(const ik::ObservationWindow& window, int last,
                    const ik::FitOptions& options) {
  ik::ObservationWindow early(last + 1);
  for (int i = 0; i <= last; ++i) early.Push(window[i]);
  const ik::TrajectoryFit fit = ik::Fit(early, options);
  EXPECT_TRUE(fit.has_spin);
  return ik::RotationAngle(fit.Predict(window.newest().t).q_WO,
                           window.newest().q_WO) *
         180 / M_PI;
}

TEST_F(MujocoTest, SpinPredictionIsExactWithTheRigidModel) {
  Scene& scene = LoadFile("scenes/catch.xml");
  const ik::Vec3 w_W = 10.0 * glm::normalize(ik::Vec3(1, 2, 3));
  for (const char* object : {"ball", "bottle", "book", "card"}) {
    scene.Reset();
    ik::ObservationWindow window(501);
    const Throw t = HighThrow(scene, object, w_W);
    FlyAndObserve(&scene, object, t, 500, {}, &window);
    const double constant_deg = SpinErrorDeg(window, 50, {});
    ik::FitOptions rigid;
    rigid.inertia = InertiaOf(scene, scene.BodyId(object));
    rigid.spin_window_s = 0.002;
    const double rigid_deg = SpinErrorDeg(window, 50, rigid);
    // 50 Hz: ω from the last 40 ms
    ik::ObservationWindow sparse(51);
    for (int i = 0; i < window.size(); i += 10) sparse.Push(window[i]);
    rigid.spin_window_s = 0.04;
    const double rigid_50hz_deg = SpinErrorDeg(sparse, 5, rigid);
    std::printf(
        "[ predictor ] %s: orientation error 0.1 s -> 1 s: constant "
        "w %.3g deg, rigid %.3g deg, rigid at 50 Hz %.3g deg\n",
        object, constant_deg, rigid_deg, rigid_50hz_deg);
    EXPECT_LT(rigid_deg, 1e-6) << object;
    EXPECT_LT(rigid_50hz_deg, 2.0) << object;
    if (std::string(object) == "ball") {
      EXPECT_LT(constant_deg, 1e-7);
    }
  }
}

// With MuJoCo's fluid forces on (air), the drag-free model fitted on 0.3 s
// of a 12 m/s throw is off at 0.8 s by the amounts printed (not modelled).
TEST_F(MujocoTest, AirDragErrorOfTheDragFreeModelIsReported) {
  Scene& scene = LoadFile("scenes/catch.xml");
  SetAirDrag(&scene, true);
  for (const char* object : {"ball", "bottle", "book", "card"}) {
    scene.Reset();
    ik::ObservationWindow window(401);
    Throw t = HighThrow(scene, object, ik::Vec3(0, 0, 8));
    t.p_WO = ik::Vec3(5, 0, 2.5);
    t.v_WO = ik::Vec3(-11, 0, 4.5);
    FlyAndObserve(&scene, object, t, 400, {}, &window);
    ik::ObservationWindow early(151);
    for (int i = 0; i <= 150; ++i) early.Push(window[i]);
    const double err_mm = 1e3 * glm::length(ik::Fit(early).Predict(0.8).p_WO -
                                            window.newest().p_WO);
    std::printf(
        "[ predictor ] %s: drag-free prediction 0.3 s -> 0.8 s with "
        "air drag: %.1f mm\n",
        object, err_mm);
    EXPECT_GT(err_mm, 0.0);
  }
  SetAirDrag(&scene, false);
}

}  // namespace
}  // namespace objik::sim
