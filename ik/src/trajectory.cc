// Ballistic least-squares fit on the discrete integrator model (issue 6 §3).
#include "objik/ik/trajectory.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "trajectory_internal.h"

namespace objik::ik {
namespace {

// Relative time span below which a fit is degenerate [s].
constexpr double kMinSpan = 1e-9;
// The drag fit's normal equations count as singular below this
// determinant (their entries are sums of w, wτ .. wτ⁴ [s⁴]).
constexpr double kMinDeterminant = 1e-24;

bool Finite(const Vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

// Checks the window and the options; kOk when a fit can be attempted.
FitStatus ValidateWindow(const ObservationWindow& window,
                         const FitOptions& options) {
  const BallisticModel& m = options.model;
  if (!(m.dt >= 0) || !Finite(m.g_W) || options.min_observations < 2) {
    return FitStatus::kInvalidInput;
  }
  if (window.size() < options.min_observations) {
    return FitStatus::kTooFewObservations;
  }
  for (int i = 0; i < window.size(); ++i) {
    const Observation& o = window[i];
    if (!std::isfinite(o.t) || !Finite(o.p_WO) || !(o.weight > 0)) {
      return FitStatus::kInvalidInput;
    }
    if (i > 0 && o.t < window[i - 1].t) return FitStatus::kInvalidInput;
  }
  if (window.newest().t - window[0].t < kMinSpan) return FitStatus::kDegenerate;
  return FitStatus::kOk;
}

// The residual of the path's positions at the window's observations.
double RmsResidual(const ObservationWindow& window, const BallisticPath& path) {
  double sum_sq = 0;
  for (int i = 0; i < window.size(); ++i) {
    const Vec3 r = window[i].p_WO - path.PositionAt(window[i].t);
    sum_sq += glm::dot(r, r);
  }
  return std::sqrt(sum_sq / window.size());
}

// With drag: fits p0, v0 and a constant acceleration a besides gravity:
// minimises Σ w (y − p0 − v0 τ − a ½ τ (τ + dt))²; false (nothing set)
// when the 3×3 normal equations are singular (fewer than three times).
bool FitPositionWithDrag(const ObservationWindow& window,
                         const FitOptions& options, TrajectoryFit* fit) {
  const BallisticModel& m = options.model;
  const double t0 = window.newest().t;
  Eigen::Matrix3d normal = Eigen::Matrix3d::Zero();
  Eigen::Matrix3d rhs = Eigen::Matrix3d::Zero();
  for (int i = 0; i < window.size(); ++i) {
    const Observation& o = window[i];
    const double w = options.use_weights ? o.weight : 1.0;
    const double tau = o.t - t0;
    const double q = 0.5 * tau * (tau + m.dt);
    const Vec3 y = o.p_WO - q * m.g_W;
    const Eigen::Vector3d a(1.0, tau, q);
    normal += w * a * a.transpose();
    rhs += w * a * Eigen::RowVector3d(y.x, y.y, y.z);
  }
  Eigen::Matrix3d cov;
  bool invertible = false;
  double det = 0;
  normal.computeInverseAndDetWithCheck(cov, det, invertible, kMinDeterminant);
  if (!invertible) return false;
  const Eigen::Matrix3d x = cov * rhs;
  fit->path.t0 = t0;
  fit->path.p0_W = Vec3(x(0, 0), x(0, 1), x(0, 2));
  fit->path.v0_W = Vec3(x(1, 0), x(1, 1), x(1, 2));
  fit->drag_W = Vec3(x(2, 0), x(2, 1), x(2, 2));
  fit->path.model = m;
  fit->path.model.g_W = m.g_W + fit->drag_W;
  fit->cov_pp = cov(0, 0);
  fit->cov_pv = cov(0, 1);
  fit->cov_vv = cov(1, 1);
  fit->cov_pa = cov(0, 2);
  fit->cov_va = cov(1, 2);
  fit->cov_aa = cov(2, 2);
  fit->rms_residual_m = RmsResidual(window, fit->path);
  return true;
}

// Fits p0, v0 at the anchor time t0: minimises Σ w (y − p0 − v0 τ)² with
// y = x − ½ g τ (τ + dt), the known gravity part of the discrete model.
void FitPosition(const ObservationWindow& window, const FitOptions& options,
                 TrajectoryFit* fit) {
  const BallisticModel& m = options.model;
  const double t0 = window.newest().t;
  Eigen::Matrix2d normal = Eigen::Matrix2d::Zero();
  Eigen::Matrix<double, 2, 3> rhs = Eigen::Matrix<double, 2, 3>::Zero();
  // accumulate the normal equations (the same 2x2 for all three axes)
  for (int i = 0; i < window.size(); ++i) {
    const Observation& o = window[i];
    const double w = options.use_weights ? o.weight : 1.0;
    const double tau = o.t - t0;
    const Vec3 y = o.p_WO - 0.5 * tau * (tau + m.dt) * m.g_W;
    const Eigen::Vector2d a(1.0, tau);
    normal += w * a * a.transpose();
    rhs += w * a * Eigen::RowVector3d(y.x, y.y, y.z);
  }
  // solve; the inverse is also the unit-noise covariance
  const Eigen::Matrix2d cov = normal.inverse();
  const Eigen::Matrix<double, 2, 3> x = cov * rhs;
  fit->path.t0 = t0;
  fit->path.p0_W = Vec3(x(0, 0), x(0, 1), x(0, 2));
  fit->path.v0_W = Vec3(x(1, 0), x(1, 1), x(1, 2));
  fit->path.model = m;
  fit->cov_pp = cov(0, 0);
  fit->cov_pv = cov(0, 1);
  fit->cov_vv = cov(1, 1);
  fit->rms_residual_m = RmsResidual(window, fit->path);
}

}  // namespace

ObservationWindow::ObservationWindow(int capacity)
    : buffer_(static_cast<size_t>(std::max(capacity, 1))) {}

void ObservationWindow::Push(const Observation& observation) {
  const int cap = capacity();
  if (size_ < cap) {
    buffer_[(head_ + size_) % cap] = observation;
    ++size_;
  } else {
    buffer_[head_] = observation;
    head_ = (head_ + 1) % cap;
  }
}

void ObservationWindow::Clear() {
  head_ = 0;
  size_ = 0;
}

const Observation& ObservationWindow::operator[](int i) const {
  const int at = head_ + i;  // i < capacity: at most one wrap
  return buffer_[at < capacity() ? at : at - capacity()];
}

Vec3 BallisticPath::PositionAt(double t) const {
  const double tau = t - t0;
  return p0_W + tau * v0_W + 0.5 * tau * (tau + model.dt) * model.g_W;
}

Vec3 BallisticPath::VelocityAt(double t) const {
  return v0_W + (t - t0) * model.g_W;
}

BallisticPath BallisticPath::AnchoredAt(double t) const {
  BallisticPath moved = *this;
  moved.t0 = t;
  moved.p0_W = PositionAt(t);
  moved.v0_W = VelocityAt(t);
  return moved;
}

TrajectoryState TrajectoryFit::Predict(double t) const {
  TrajectoryState s;
  s.t = t;
  s.p_WO = path.PositionAt(t);
  s.v_WO = path.VelocityAt(t);
  if (has_spin) spin.StateAt(t, &s.q_WO, &s.w_W);
  return s;
}

double TrajectoryFit::PositionStdDev(double t, double sigma_m) const {
  const double tau = t - path.t0;
  // (1, τ, ½ τ (τ + dt)) Cov (1, τ, ½ τ (τ + dt))ᵀ; the last terms are 0
  // without a drag fit
  const double q = 0.5 * tau * (tau + path.model.dt);
  const double var = cov_pp + 2.0 * tau * cov_pv + tau * tau * cov_vv +
                     2.0 * q * (cov_pa + tau * cov_va) + q * q * cov_aa;
  return sigma_m * std::sqrt(std::max(var, 0.0));
}

TrajectoryFit Fit(const ObservationWindow& window, const FitOptions& options) {
  TrajectoryFit fit;
  fit.status = ValidateWindow(window, options);
  if (fit.status != FitStatus::kOk) return fit;
  fit.observations = window.size();
  if (!options.fit_drag || !FitPositionWithDrag(window, options, &fit)) {
    FitPosition(window, options, &fit);
  }
  if (options.fit_orientation) {
    fit.has_spin = internal::FitSpin(window, options, &fit.spin);
  }
  return fit;
}

}  // namespace objik::ik
