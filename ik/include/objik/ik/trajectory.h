// Trajectory prediction for thrown objects (SPEC §9 catching; issue 6 §3).
//
// A thrown object is seen only through timestamped pose observations
// (Observation, collected in an ObservationWindow by a perception model).
// Fit() estimates its flight by linear least squares on the *discrete* model
// of the integrator that moves it: MuJoCo's default Euler step is
// semi-implicit (v += dt g, then x += dt v), so after n steps
//
//   x_n = x_0 + v_0 t + ½ g t (t + dt),   t = n dt,
//
// which departs from the parabola x_0 + v_0 t + ½ g t² by ½ g dt t
// (7.8 mm after 0.8 s at dt = 2 ms). BallisticModel::dt = 0 gives the
// parabola (a position-only fit of the parabola absorbs the bias into v0,
// so its positions agree, but its velocity is off by ½ g dt). Orientation is
// predicted at a constant angular velocity, or, given the object's inertia,
// as torque-free rigid rotation stepped like MuJoCo (exact for every object).
// Paths are polynomials in t, so crossing a reach sphere and the closest
// approach to a point are solved exactly (cubic roots, then bisection).
//
// Nothing here allocates after construction of the ObservationWindow.
#ifndef OBJIK_IK_TRAJECTORY_H_
#define OBJIK_IK_TRAJECTORY_H_

#include <vector>

#include "objik/ik/types.h"

namespace objik::ik {

// Standard gravity [m/s²] (MuJoCo's default opt.gravity is (0, 0, -9.81)).
inline constexpr double kGravity = 9.81;

// One observation of an object's pose, as a perception model delivers it.
struct Observation {
  double t = 0;                 // capture time on the simulation clock [s]
  Vec3 p_WO{0.0};               // object origin O in world W [m]
  Quat q_WO{1, 0, 0, 0};        // object orientation in W
  bool has_orientation = true;  // false: q_WO is not measured
  double weight = 1;            // relative least-squares weight, > 0
};

// Fixed-capacity ring buffer of observations, oldest first. The storage is
// allocated once by the constructor; Push() overwrites the oldest
// observation when the window is full. Times must not decrease.
class ObservationWindow {
 public:
  // `capacity` > 0 observations (clamped to at least 1).
  explicit ObservationWindow(int capacity = 128);

  // Appends an observation (drops the oldest when full).
  void Push(const Observation& observation);
  // Forgets every observation (e.g. at a new throw).
  void Clear();
  // Number of observations held, in [0, capacity()].
  int size() const { return size_; }
  int capacity() const { return static_cast<int>(buffer_.size()); }
  bool empty() const { return size_ == 0; }
  // Observation i, 0 = oldest; precondition 0 <= i < size().
  const Observation& operator[](int i) const;
  // The latest observation; precondition !empty().
  const Observation& newest() const { return (*this)[size_ - 1]; }

 private:
  std::vector<Observation> buffer_;
  int head_ = 0;  // index of the oldest observation in buffer_
  int size_ = 0;
};

// The integration scheme a free flight follows (no drag).
struct BallisticModel {
  Vec3 g_W{0, 0, -kGravity};  // gravity in W [m/s²]
  // Step of the semi-implicit Euler integrator [s] (MuJoCo: opt.timestep),
  // or 0 for the continuous parabola. >= 0.
  double dt = 0.002;
};

// A flight under a constant acceleration g (gravity; with a drag fit,
// FitOptions::fit_drag, gravity plus the fitted drag) anchored at time t0:
//   p(t) = p0 + v0 τ + ½ g τ (τ + dt),   v(t) = v0 + g τ,   τ = t − t0.
// At the integrator's step times p and v are exactly MuJoCo's qpos and qvel
// (v is the velocity state, not dp/dt of the interpolating polynomial).
struct BallisticPath {
  double t0 = 0;   // anchor time [s]
  Vec3 p0_W{0.0};  // position at t0, world [m]
  Vec3 v0_W{0.0};  // velocity state at t0, world [m/s]
  BallisticModel model;

  // Position at time t [m].
  Vec3 PositionAt(double t) const;
  // Velocity state at time t [m/s].
  Vec3 VelocityAt(double t) const;
  // The same path anchored at time t (same positions at every time).
  BallisticPath AnchoredAt(double t) const;
};

// Principal inertia of a rigid object, for the torque-free rotation model.
struct RigidInertia {
  Vec3 principal{0.0};    // principal moments [kg m²]; all 0 = not given
  Quat q_OI{1, 0, 0, 0};  // principal axes I in the object frame O
                          // (MuJoCo: body_inertia and body_iquat)
  // True when every principal moment is > 0.
  bool valid() const;
};

// Rotation of a free flight from its state at t0. Without an inertia: a
// constant world angular velocity, q(t) = exp(½ w τ) q0 (exact for a ball).
// With one: torque-free rigid rotation stepped as MuJoCo's Euler does
// (body-frame ω += dt I⁻¹(−ω × Iω), then q ← q ⊗ exp(½ ω dt)) for t > t0,
// which a constant ω misses badly for a bottle, a book or a card (precession,
// tumbling). Cost: one step per dt of the horizon.
struct SpinPath {
  double t0 = 0;           // anchor time [s]
  Quat q0_WO{1, 0, 0, 0};  // orientation at t0
  Vec3 w_W{0.0};           // angular velocity in W at t0 [rad/s]
  RigidInertia inertia;    // optional (see above)
  double dt = 0.002;       // integrator step of the rigid model [s], > 0

  // Orientation at time t.
  Quat RotationAt(double t) const;
  // Orientation and world angular velocity at time t.
  void StateAt(double t, Quat* q_WO, Vec3* w_W_at_t) const;
  // Keeps the rigid model's state after every integrator step up to t_end,
  // so StateAt need not step from t0 on each call (a search over many
  // times); StateAt gives the same bits with or without it. The table is
  // of the fields as they are: Tabulate again after changing them.
  // Allocates.
  void Tabulate(double t_end);

 private:
  // state in the principal frame after k steps, k = 0 .. size − 1
  std::vector<Quat> table_q_WI_;
  std::vector<Vec3> table_w_I_;
};

// Predicted state of the object at one time.
struct TrajectoryState {
  double t = 0;           // [s]
  Vec3 p_WO{0.0};         // position [m]
  Vec3 v_WO{0.0};         // velocity state [m/s]
  Quat q_WO{1, 0, 0, 0};  // orientation (identity without a spin fit)
  Vec3 w_W{0.0};          // angular velocity [rad/s]
};

// Why a fit has no result.
enum class FitStatus {
  kOk,
  kTooFewObservations,  // fewer than FitOptions::min_observations
  kDegenerate,          // all observations at (nearly) one time
  kInvalidInput,        // NaN, weight <= 0, decreasing times, dt < 0
};

// How Fit() works.
struct FitOptions {
  BallisticModel model;
  int min_observations = 3;     // >= 2 (two unknowns per axis)
  bool fit_orientation = true;  // also fit a SpinPath from q_WO
  bool use_weights = false;     // use Observation::weight (else all 1)
  // Inertia of the object: predicts torque-free rigid rotation (SpinPath).
  RigidInertia inertia;
  // Orientations used for the spin fit: those within this span of the
  // newest one [s]; 0 = all. With an inertia, a short span keeps ω current
  // (ω changes along the flight); the span 1 step (e.g. 0.002) recovers it
  // exactly from noise-free observations taken every step.
  double spin_window_s = 0;
  // Air drag to first order: also fit a constant acceleration besides
  // gravity (three unknowns per axis); the path's model.g_W is then gravity
  // plus it. Without three distinct observation times, the drag-free fit.
  bool fit_drag = false;
};

// The least-squares estimate of a flight from an ObservationWindow.
struct TrajectoryFit {
  FitStatus status = FitStatus::kTooFewObservations;
  BallisticPath path;  // anchored at the newest observation's time
  SpinPath spin;       // valid when has_spin
  bool has_spin = false;
  int observations = 0;       // observations used
  double rms_residual_m = 0;  // RMS position residual (3D) [m]
  // Unit-noise covariance of (p0, v0) on each axis: for independent
  // position noise of standard deviation σ per axis (σ²/weight with
  // weights), Cov(p0, v0) = σ² [cov_pp cov_pv; cov_pv cov_vv].
  double cov_pp = 0;  // [1]
  double cov_pv = 0;  // [1/s]
  double cov_vv = 0;  // [1/s²]
  // With FitOptions::fit_drag, the fitted acceleration a (model.g_W minus
  // gravity) and its covariance with p0 and v0 (0 without).
  Vec3 drag_W{0.0};   // [m/s²]
  double cov_pa = 0;  // [1/s²]
  double cov_va = 0;  // [1/s³]
  double cov_aa = 0;  // [1/s⁴]

  bool ok() const { return status == FitStatus::kOk; }
  // Predicted position, velocity and orientation at time t.
  TrajectoryState Predict(double t) const;
  // Standard deviation of the predicted position on each axis at time t for
  // position noise σ = sigma_m per axis [m] (the least-squares bound).
  double PositionStdDev(double t, double sigma_m) const;
};

// Fits a BallisticPath (and a SpinPath) to the window by linear least
// squares on the discrete model (closed form, 2×2 normal equations shared by
// the three axes). Never throws; the status says why there is no result.
TrajectoryFit Fit(const ObservationWindow& window,
                  const FitOptions& options = {});

// A sphere, e.g. one arm's reach envelope (centre at the shoulder).
struct Sphere {
  Vec3 centre_W{0.0};  // [m]
  double radius = 0;   // [m], >= 0
};

// Where a path is inside a sphere during [t_begin, t_end].
struct SphereCrossing {
  bool enters = false;         // some point of the interval is inside
  bool starts_inside = false;  // inside already at t_begin
  double t_enter = 0;          // first time inside [s] (t_begin if inside)
  double t_exit = 0;           // first time outside after t_enter (or t_end)
  Vec3 p_enter_W{0.0};         // position at t_enter [m]
};

// The first stay of `path` inside `sphere` during [t_begin, t_end]
// (exact up to 1e-12 s). Precondition t_begin <= t_end.
SphereCrossing CrossSphere(const BallisticPath& path, const Sphere& sphere,
                           double t_begin, double t_end);

// The point of a path closest to a point.
struct ClosestApproach {
  double t = 0;         // [s]
  Vec3 p_W{0.0};        // path position at t [m]
  double distance = 0;  // |p_W − point| [m]
};

// The closest approach of `path` to `p_W` during [t_begin, t_end] (exact).
ClosestApproach ClosestApproachTo(const BallisticPath& path, const Vec3& p_W,
                                  double t_begin, double t_end);

}  // namespace objik::ik

#endif  // OBJIK_IK_TRAJECTORY_H_
