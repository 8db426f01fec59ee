// Interception choice (intercept.h).
#include "objik/ik/intercept.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

#include "objik/ik/grasp.h"
#include "objik/ik/reach_motion.h"

namespace objik::ik {
namespace {

// A score that prefers roomy corridors, then time to spare (later catches
// see more of the flight); capped so one criterion cannot dominate.
constexpr double kMarginCap_m = 0.05;
constexpr double kSlackCap_s = 0.2;
constexpr double kSlackWeight_mps = 0.1;  // [m/s]: slack to metres

double Score(const InterceptPlan& p) {
  return std::min(p.margin_m, kMarginCap_m) +
         kSlackWeight_mps * std::min(p.time_slack_s, kSlackCap_s);
}

// Smoothstep ramp s(u) = 3u² − 2u³ and its integral and derivative.
double Ramp(double u) { return u * u * (3 - 2 * u); }
double RampIntegral(double u) { return u * u * u * (1 - 0.5 * u); }
double RampSlope(double u) { return 6 * u * (1 - u); }

bool Finite(const Vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

// Clearance of a point from the corridor's limits (< 0 outside) [m].
double Clearance(const InterceptArm& a, const InterceptOptions& o,
                 const Vec3& p_W) {
  const double inside =
      a.reach.radius - o.margin_m - glm::length(p_W - a.reach.centre_W);
  const double ahead = glm::dot(p_W - a.p_WS, a.axes.forward) - o.min_forward_m;
  return std::min(inside, ahead);
}

// Wrist angles of the grip beyond the arm's range shrunk by `margin_deg`
// [deg] (0 without a rig; 180 when the arm cannot reach the wrist target).
double GripWristExcess(const InterceptArm& a, double margin_deg,
                       const GraspResult& g) {
  if (!(a.rig.fore_len > 0)) return 0;
  WristRange range = a.wrist;
  range.ext_min_deg += margin_deg;
  range.ext_max_deg -= margin_deg;
  range.ulnar_min_deg += margin_deg;
  range.ulnar_max_deg -= margin_deg;
  range.twist_max_deg -= margin_deg;
  ArmIkJob ik;
  ik.arm = a.arm;
  ik.axes = a.axes;
  ik.p_WS = a.p_WS;
  ik.p_WT = g.p_WT;
  ik.hand_long_W = g.hand_long_W;
  ik.hand_back_W = g.hand_back_W;
  ik.rig = a.rig;
  const ArmIkResult r = ik.Run();
  if (r.status != IkStatus::kOk || !r.reached) return 180;
  return WristExcessDeg(range, r.wrist_ext_deg, r.wrist_ulnar_deg,
                        r.wrist_twist_deg);
}

// The grip with the palm facing the incoming object best among those the
// wrist can take, at the predicted state; false when no primitive can be
// grasped (plan->wrist_excess_deg: the smallest excess seen).
bool BestGrip(const InterceptJob& job, const InterceptArm& a,
              const TrajectoryState& s, InterceptPlan* plan) {
  const double speed = glm::length(s.v_WO);
  const Vec3 incoming = speed > 1e-9 ? s.v_WO / speed : -a.axes.forward;
  bool found = false;
  plan->wrist_excess_deg = 1e9;
  for (size_t i = 0; i < job.primitives->size(); ++i) {
    GraspJob g;
    g.primitive = (*job.primitives)[i];
    g.p_WO = s.p_WO;
    g.R_WO = glm::normalize(s.q_WO);
    g.arm = a.arm;
    g.axes = a.axes;
    g.p_WS = a.p_WS;
    g.upper_len = a.upper_len;
    g.hand_len = a.hand_len;
    g.hand_thickness = a.hand_thickness;
    const GraspResult r = g.Run();
    if (r.status != IkStatus::kOk) continue;
    const double excess = GripWristExcess(a, job.options.wrist_margin_deg, r);
    plan->wrist_excess_deg = std::min(plan->wrist_excess_deg, excess);
    if (excess > 0) continue;
    // the palm normal is −back; the object comes from −incoming
    const double cos = glm::dot(r.hand_back_W, incoming);
    if (!found || cos > plan->approach_cos) {
      plan->approach_cos = cos;
      plan->primitive = static_cast<int>(i);
      plan->p_WC_catch = r.p_WC;
      found = true;
    }
  }
  return found;
}

}  // namespace

double WristExcessDeg(const WristRange& range, double ext_deg, double ulnar_deg,
                      double twist_deg) {
  const auto outside = [](double v, double lo, double hi) {
    return std::max({lo - v, v - hi, 0.0});
  };
  return std::max({outside(ext_deg, range.ext_min_deg, range.ext_max_deg),
                   outside(ulnar_deg, range.ulnar_min_deg, range.ulnar_max_deg),
                   outside(std::abs(twist_deg), -1, range.twist_max_deg)});
}

double CatchSchedule::Sigma(double t, double* rate, double* accel) const {
  double s = 0, r = 0, a = 0;
  const double up = t_catch - t_arm, down = t_stop - t_catch;
  if (t <= t_arm || up <= 0) {
    s = t <= t_arm ? sigma_ready() : t_catch;
  } else if (t <= t_catch) {
    const double u = (t - t_arm) / up;
    s = sigma_ready() + up * RampIntegral(u);
    r = Ramp(u);
    a = RampSlope(u) / up;
  } else if (t < t_stop && down > 0) {
    // σ' = 1 − s(u): the mirrored ramp
    const double u = (t - t_catch) / down;
    s = t_catch + down * (u - RampIntegral(u));
    r = 1 - Ramp(u);
    a = -RampSlope(u) / down;
  } else {
    s = sigma_stop();
  }
  if (rate != nullptr) *rate = r;
  if (accel != nullptr) *accel = a;
  return s;
}

double MinGrabDuration(double distance_m, double peak_speed_mps,
                       double min_s) {
  const double arm_s = kMinimumJerkPeakRatio * kReachPathFactor *
                       std::max(distance_m, 0.0) / peak_speed_mps;
  return std::max(min_s, arm_s / kArmEndFraction);
}

bool InterceptJob::Validate() const {
  if (fit == nullptr || !fit->ok() || primitives == nullptr ||
      primitives->empty() || arm_count < 1 || arm_count > 2) {
    return false;
  }
  for (int i = 0; i < arm_count; ++i) {
    const InterceptArm& a = arms[i];
    if (!(a.reach.radius > 0) || !(a.upper_len > 0) || !(a.hand_len > 0) ||
        !(a.hand_thickness >= 0) || !Finite(a.p_W_palm) || !Finite(a.p_WS) ||
        !Finite(a.reach.centre_W) || a.arm == Arm::kBoth) {
      return false;
    }
  }
  const InterceptOptions& o = options;
  return o.step_s > 0 && o.corridor_step_s > 0 && o.peak_speed_mps > 0 &&
         o.stop_accel_mps2 > 0 && o.max_accel_mps2 > 0 && o.horizon_s > 0 &&
         std::isfinite(t_now);
}

InterceptPlan InterceptJob::Evaluate(int arm, double t_catch) const {
  InterceptPlan plan;
  if (!Validate() || arm < 0 || arm >= arm_count) {
    plan.status = InterceptStatus::kInvalidInput;
    return plan;
  }
  const InterceptArm& a = arms[arm];
  const InterceptOptions& o = options;
  plan.arm = arm;
  plan.grab_s = t_catch - t_now;
  const TrajectoryState s = fit->Predict(t_catch);
  const double speed = glm::length(s.v_WO);
  // the schedule: arm arrives at kArmEndFraction of the GRAB, the closing
  // phase accelerates along the path, the ride-down stops within bounds
  CatchSchedule& c = plan.schedule;
  c.t_catch = t_catch;
  c.t_arm = t_now + kArmEndFraction * plan.grab_s;
  c.t_stop = t_catch + std::max(o.min_stop_s, speed / o.stop_accel_mps2);
  plan.p_WO_catch = s.p_WO;
  plan.v_WO_catch = s.v_WO;
  const double ramp_s = std::max(c.t_catch - c.t_arm, 1e-6);
  plan.peak_accel_mps2 =
      kSmoothstepPeakRatio * speed / std::min(ramp_s, c.t_stop - c.t_catch);
  // cheap checks first: time, acceleration, corridor; then the grip
  plan.p_WC_catch = s.p_WO;
  const Vec3 ready = fit->path.PositionAt(c.sigma_ready());
  plan.time_slack_s =
      plan.grab_s -
      MinGrabDuration(glm::length(ready - a.p_W_palm), o.peak_speed_mps,
                      o.min_grab_s);
  plan.margin_m = 1e9;
  const double end = c.sigma_stop();
  for (double sigma = c.sigma_ready();; sigma += o.corridor_step_s) {
    sigma = std::min(sigma, end);
    plan.margin_m = std::min(
        plan.margin_m, Clearance(a, o, fit->path.PositionAt(sigma)));
    if (sigma >= end) break;
  }
  if (plan.time_slack_s < 0 || plan.margin_m < 0 ||
      plan.peak_accel_mps2 > o.max_accel_mps2) {
    return plan;
  }
  if (!BestGrip(*this, a, s, &plan)) {
    plan.approach_cos = -2;
    return plan;
  }
  plan.margin_m = std::min(plan.margin_m, Clearance(a, o, plan.p_WC_catch));
  if (plan.margin_m >= 0 && plan.approach_cos >= o.min_approach_cos) {
    plan.status = InterceptStatus::kOk;
  }
  return plan;
}

InterceptPlan InterceptJob::Run() const {
  InterceptPlan best;
  if (!Validate()) {
    best.status = InterceptStatus::kInvalidInput;
    return best;
  }
  bool have_best = false;
  const double first = t_now + options.min_grab_s;
  const double last = t_now + options.horizon_s;
  for (int arm = 0; arm < arm_count; ++arm) {
    for (double t = first; t <= last + 1e-9; t += options.step_s) {
      const InterceptPlan p = Evaluate(arm, t);
      const bool better =
          !have_best || (p.ok() && !best.ok()) ||
          (p.ok() == best.ok() && Score(p) > Score(best));
      if (better) {
        best = p;
        have_best = true;
      }
    }
  }
  return best;
}

}  // namespace objik::ik
