// Interception choice (intercept.h).
#include "objik/ik/intercept.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

#include "intercept_internal.h"
#include "objik/ik/reach_motion.h"

namespace objik::ik {
namespace {

// A score that prefers roomy corridors, then time to spare (later catches
// see more of the flight); capped so one criterion cannot dominate.
constexpr double kMarginCap_m = 0.05;
constexpr double kSlackCap_s = 0.2;
constexpr double kSlackWeight_mps = 0.1;  // [m/s]: slack to metres

double Score(const InterceptPlan& p, const InterceptOptions& o) {
  return std::min(p.margin_m, kMarginCap_m) +
         kSlackWeight_mps * std::min(p.time_slack_s, kSlackCap_s) -
         o.shoulder_rate_weight_m * p.shoulder_rate_radps;
}

// Smoothstep ramp s(u) = 3u² − 2u³ and its integral and derivative.
double Ramp(double u) { return u * u * (3 - 2 * u); }
double RampIntegral(double u) { return u * u * u * (1 - 0.5 * u); }
double RampSlope(double u) { return 6 * u * (1 - u); }

bool Finite(const Vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

// Angular rate of the line from p_WS to p_W for a point moving at v_W
// [rad/s] (0 at the shoulder itself).
double TurnRate(const Vec3& p_WS, const Vec3& p_W, const Vec3& v_W) {
  const Vec3 d = p_W - p_WS;
  const double r = glm::length(d);
  if (!(r > 1e-9)) return 0;
  const Vec3 u = d / r;
  return glm::length(v_W - glm::dot(v_W, u) * u) / r;
}

// Clearance of a point from one arm's reach limits (< 0 outside) [m].
double Clearance(const InterceptArm& a, const CatchLimits& l, const Vec3& p_W) {
  const double inside =
      a.reach.radius - l.margin_m - glm::length(p_W - a.reach.centre_W);
  const double ahead = glm::dot(p_W - a.p_WS, a.axes.forward) - l.min_forward_m;
  return std::min(inside, ahead);
}

}  // namespace

ArmOutputRig NarrowedHinges(const ArmOutputRig& rig, double margin_deg) {
  ArmOutputRig narrowed = rig;
  const double m = margin_deg * M_PI / 180;
  const auto narrow = [m](double* lo, double* hi) {
    const double mid = 0.5 * (*lo + *hi);
    *lo = std::min(*lo + m, mid);
    *hi = std::max(*hi - m, mid);
  };
  for (WristHinges* w : {&narrowed.wrist, &narrowed.shoulder}) {
    if (!w->ok) continue;
    narrow(&w->twist_lower_rad, &w->twist_upper_rad);
    narrow(&w->first_lower_rad, &w->first_upper_rad);
    narrow(&w->second_lower_rad, &w->second_upper_rad);
  }
  return narrowed;
}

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
  const double t_m = match();
  const double up = t_m - t_arm, down = t_stop - t_catch;
  if (t <= t_arm || (up <= 0 && t <= t_m)) {
    s = t <= t_arm ? sigma_ready() : t_m;
  } else if (t <= t_m) {
    const double u = (t - t_arm) / up;
    s = sigma_ready() + up * RampIntegral(u);
    r = Ramp(u);
    a = RampSlope(u) / up;
  } else if (t <= t_catch) {
    s = t;
    r = 1;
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

double MinGrabDuration(double distance_m, double peak_speed_mps, double min_s) {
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
  const CatchLimits& l = o.limits;
  return o.step_s > 0 && l.corridor_step_s > 0 && o.peak_speed_mps > 0 &&
         l.match_s >= 0 && l.min_stop_s >= 0 && l.stop_accel_mps2 > 0 &&
         l.max_accel_mps2 > 0 && o.horizon_s > 0 &&
         o.shoulder_rate_weight_m >= 0 && std::isfinite(t_now);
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
  const TrajectoryState s = fit->Predict(t_catch);
  const double speed = glm::length(s.v_WO);
  // the schedule: the shortest ramp and ride-down the hand can do; the
  // GRAB must bring the palm to the ready point in its arm phase and leave
  // the ramp and the match to its closing phase
  CatchSchedule& c = plan.schedule;
  c = MatchSchedule(t_catch, speed, o.limits);
  plan.p_WO_catch = s.p_WO;
  plan.v_WO_catch = s.v_WO;
  plan.peak_accel_mps2 =
      kSmoothstepPeakRatio * speed / std::max(c.match() - c.t_arm, 1e-6);
  plan.p_WC_catch = s.p_WO;
  const Vec3 ready = fit->path.PositionAt(c.sigma_ready());
  plan.grab_s = std::max(MinGrabDuration(glm::length(ready - a.p_W_palm),
                                         o.peak_speed_mps, o.min_grab_s),
                         ClosingGrabDuration(c));
  plan.t_start = t_catch - plan.grab_s;
  plan.time_slack_s = plan.t_start - t_now;
  // cheap checks first: time, corridor; then the grip
  plan.margin_m =
      CorridorMargin(fit->path, c, a.reach, a.p_WS, a.axes.forward, o.limits);
  if (plan.time_slack_s < 0) return plan;
  plan.failure = InterceptFailure::kReach;
  if (plan.margin_m < 0) return plan;
  if (!internal::BestGrip(*this, a, s, &plan)) {
    plan.approach_cos = -2;
    plan.failure = InterceptFailure::kGrip;
    return plan;
  }
  plan.shoulder_rate_radps = TurnRate(a.p_WS, plan.p_WC_catch, s.v_WO);
  plan.margin_m =
      std::min(plan.margin_m, Clearance(a, o.limits, plan.p_WC_catch));
  // the contact itself out of reach counts with the corridor
  if (plan.margin_m < 0) return plan;
  plan.failure = InterceptFailure::kApproach;
  if (plan.approach_cos >= o.min_approach_cos) {
    plan.failure = InterceptFailure::kNone;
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
  const double first = t_now + options.min_grab_s;  // the shortest GRAB
  const double last = t_now + options.horizon_s;
  // every candidate predicts from one table of the tumbling rotation
  TrajectoryFit tabulated = *fit;
  if (tabulated.has_spin) tabulated.spin.Tabulate(last + options.step_s);
  InterceptJob job = *this;
  job.fit = &tabulated;
  InterceptFailure furthest = InterceptFailure::kTime;
  for (int arm = 0; arm < arm_count; ++arm) {
    for (double t = first; t <= last + 1e-9; t += options.step_s) {
      const InterceptPlan p = job.Evaluate(arm, t);
      furthest = std::max(furthest, p.failure);
      const bool better =
          !have_best || (p.ok() && !best.ok()) ||
          (p.ok() == best.ok() && Score(p, options) > Score(best, options));
      if (better) {
        best = p;
        have_best = true;
      }
    }
  }
  if (!best.ok()) best.failure = furthest;
  return best;
}

}  // namespace objik::ik
