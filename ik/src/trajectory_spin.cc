// Constant angular velocity fit from quaternion observations (issue 6 §3).
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "objik/ik/rotation.h"
#include "trajectory_internal.h"

namespace objik::ik::internal {
namespace {

// Gauss-Newton refinements after the first estimate.
constexpr int kSpinIterations = 3;
// Step of the rigid model when the ballistic model is continuous [s].
constexpr double kContinuousSpinStep = 0.001;

// The first observation within the spin fit's time window (the window's
// times do not decrease, so the rest are within it too); those with an
// orientation take part in the fit.
int FirstSpinIndex(const ObservationWindow& window, const FitOptions& options) {
  if (options.spin_window_s <= 0) return 0;
  const double from = window.newest().t - options.spin_window_s - 1e-9;
  int first = window.size();
  while (first > 0 && window[first - 1].t >= from) --first;
  return first;
}

// First estimate: the unwrapped total rotation over the window's span,
// the sum of the successive relative rotations, divided by the span.
bool InitialRate(const ObservationWindow& window, int from, Vec3* w_W,
                 int* last) {
  Vec3 sum(0.0);
  int first = -1;
  int prev = -1;
  for (int i = from; i < window.size(); ++i) {
    if (!window[i].has_orientation) continue;
    if (prev >= 0) {
      sum += RotationVector(window[i].q_WO * glm::conjugate(window[prev].q_WO));
    } else {
      first = i;
    }
    prev = i;
  }
  if (first < 0 || prev == first) return false;
  const double span = window[prev].t - window[first].t;
  if (!(span > 0)) return false;
  *w_W = sum / span;
  *last = prev;
  return true;
}

// Weighted mean time of the observations in the spin fit [s].
double MeanTime(const ObservationWindow& window, const FitOptions& options,
                int from) {
  double sum_w = 0, sum_wt = 0;
  for (int i = from; i < window.size(); ++i) {
    if (!window[i].has_orientation) continue;
    const double w = options.use_weights ? window[i].weight : 1.0;
    sum_w += w;
    sum_wt += w * window[i].t;
  }
  return sum_wt / sum_w;
}

// One Gauss-Newton step: residual rotations r_i of the observations against
// the current path, r_i ≈ θ + δw τ_i, solved by 2x2 least squares.
void RefineSpin(const ObservationWindow& window, const FitOptions& options,
                int from, SpinPath* spin) {
  Eigen::Matrix2d normal = Eigen::Matrix2d::Zero();
  Eigen::Matrix<double, 2, 3> rhs = Eigen::Matrix<double, 2, 3>::Zero();
  for (int i = from; i < window.size(); ++i) {
    const Observation& o = window[i];
    if (!o.has_orientation) continue;
    const double w = options.use_weights ? o.weight : 1.0;
    const double tau = o.t - spin->t0;
    const Vec3 r =
        RotationVector(o.q_WO * glm::conjugate(spin->RotationAt(o.t)));
    const Eigen::Vector2d a(1.0, tau);
    normal += w * a * a.transpose();
    rhs += w * a * Eigen::RowVector3d(r.x, r.y, r.z);
  }
  const Eigen::Matrix<double, 2, 3> x = normal.inverse() * rhs;
  spin->q0_WO = glm::normalize(ExpRotation(Vec3(x(0, 0), x(0, 1), x(0, 2))) *
                               spin->q0_WO);
  spin->w_W += Vec3(x(1, 0), x(1, 1), x(1, 2));
}

}  // namespace

Quat ExpRotation(const Vec3& r) {
  const double angle = glm::length(r);
  if (angle < 1e-12) {
    return glm::normalize(Quat(1.0, 0.5 * r.x, 0.5 * r.y, 0.5 * r.z));
  }
  const double s = std::sin(0.5 * angle) / angle;
  return Quat(std::cos(0.5 * angle), s * r.x, s * r.y, s * r.z);
}

void RigidStep(const Vec3& inertia_I, double dt, Quat* q_WI, Vec3* w_I) {
  *w_I -= dt * glm::cross(*w_I, inertia_I * *w_I) / inertia_I;
  *q_WI = glm::normalize(*q_WI * ExpRotation(dt * *w_I));
}

bool FitSpin(const ObservationWindow& window, const FitOptions& options,
             SpinPath* spin) {
  Vec3 w_W(0.0);
  int last = -1;
  const int from = FirstSpinIndex(window, options);
  if (!InitialRate(window, from, &w_W, &last)) return false;
  // anchor at the newest observation's time, as the position fit; the fit
  // itself is constant-ω (the window lies before t0)
  spin->t0 = window.newest().t;
  spin->w_W = w_W;
  spin->inertia = RigidInertia{};
  spin->q0_WO =
      ExpRotation((spin->t0 - window[last].t) * w_W) * window[last].q_WO;
  for (int k = 0; k < kSpinIterations; ++k) {
    RefineSpin(window, options, from, spin);
  }
  // a constant-ω fit is the velocity state of the window's mean time + ½ dt
  // (each interval's rotation is made by the states at its steps' ends): the
  // rigid model starts there, so ω changing along the window is a
  // second-order error (none for two observations one step apart)
  const double dt = options.model.dt > 0 ? options.model.dt : 0.0;
  if (options.inertia.valid()) {
    const double t_rate =
        std::min(spin->t0, MeanTime(window, options, from) + 0.5 * dt);
    spin->q0_WO = spin->RotationAt(t_rate);
    spin->t0 = t_rate;
  }
  spin->inertia = options.inertia;
  spin->dt = options.model.dt > 0 ? options.model.dt : kContinuousSpinStep;
  return true;
}

}  // namespace objik::ik::internal

namespace objik::ik {

bool RigidInertia::valid() const {
  return principal.x > 0 && principal.y > 0 && principal.z > 0;
}

void SpinPath::StateAt(double t, Quat* q_WO, Vec3* w_W_at_t) const {
  const double tau = t - t0;
  if (!inertia.valid() || tau <= 0 || !(dt > 0)) {
    *q_WO = internal::ExpRotation(tau * w_W) * q0_WO;
    *w_W_at_t = w_W;
    return;
  }
  // torque-free rotation in the principal frame I, as MuJoCo's Euler step:
  // ω += dt I⁻¹ (−ω × Iω), then q ← q ⊗ exp(½ ω dt)
  const Vec3& inertia_I = inertia.principal;
  const int steps = static_cast<int>(std::floor(tau / dt + 1e-9));
  // from the last tabulated step at or before `steps` (else from t0)
  const int from = std::min(steps, static_cast<int>(table_q_WI_.size()) - 1);
  Quat q_WI = from >= 0 ? table_q_WI_[from] : q0_WO * inertia.q_OI;
  Vec3 w_I = from >= 0 ? table_w_I_[from] : glm::conjugate(q_WI) * w_W;
  for (int k = std::max(from, 0); k < steps; ++k) {
    internal::RigidStep(inertia_I, dt, &q_WI, &w_I);
  }
  // the remainder of a step at the current ω
  q_WI = q_WI * internal::ExpRotation((tau - steps * dt) * w_I);
  *q_WO = q_WI * glm::conjugate(inertia.q_OI);
  *w_W_at_t = q_WI * w_I;
}

void SpinPath::Tabulate(double t_end) {
  table_q_WI_.clear();
  table_w_I_.clear();
  if (!inertia.valid() || !(dt > 0) || !(t_end > t0)) return;
  const int steps = static_cast<int>(std::floor((t_end - t0) / dt + 1e-9));
  const Vec3& inertia_I = inertia.principal;
  Quat q_WI = q0_WO * inertia.q_OI;
  Vec3 w_I = glm::conjugate(q_WI) * w_W;
  table_q_WI_.reserve(steps + 1);
  table_w_I_.reserve(steps + 1);
  table_q_WI_.push_back(q_WI);
  table_w_I_.push_back(w_I);
  for (int k = 0; k < steps; ++k) {
    internal::RigidStep(inertia_I, dt, &q_WI, &w_I);
    table_q_WI_.push_back(q_WI);
    table_w_I_.push_back(w_I);
  }
}

Quat SpinPath::RotationAt(double t) const {
  Quat q;
  Vec3 w;
  StateAt(t, &q, &w);
  return q;
}

}  // namespace objik::ik
