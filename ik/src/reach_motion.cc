// ReachMotion: the three-phase GRAB motion of SPEC §7.
#include "objik/ik/reach_motion.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>
#include <utility>

#include "objik/ik/rotation.h"

namespace objik::ik {
namespace {

constexpr double kTinyPath_m = 1e-6;
constexpr double kTinyTime_s = 1e-9;
constexpr double kTinySpan = 1e-9;  // of nominal progress
constexpr double kRateStep = 1e-4;  // finite-difference step in u
constexpr int kBisectionSteps = 50;

// exp of a rotation vector.
Quat Exp(const Vec3& v) {
  const double angle = glm::length(v);
  if (angle < 1e-12) return Quat(1, 0, 0, 0);
  return glm::angleAxis(angle, v / angle);
}

// v shortened to length at most `limit`.
Vec3 Cap(const Vec3& v, double limit) {
  const double n = glm::length(v);
  return n > limit && n > 0 ? v * (limit / n) : v;
}

// The record's cubic Bézier at u (De Casteljau with slerps).
Quat Curve(const BoneRecord& r, double u) {
  const Quat a = glm::slerp(r.start, r.c1, u);
  const Quat b = glm::slerp(r.c1, r.c2, u);
  const Quat c = glm::slerp(r.c2, r.target, u);
  return glm::normalize(
      glm::slerp(glm::slerp(a, b, u), glm::slerp(b, c, u), u));
}

// Body-frame rate of turn of the record's curve per unit u [rad].
Vec3 CurveRate(const BoneRecord& r, double u) {
  const double h = u + kRateStep <= 1 ? kRateStep : -kRateStep;
  return RotationVector(glm::conjugate(Curve(r, u)) * Curve(r, u + h)) / h;
}

}  // namespace

double MinimumJerk(double tau) {
  const double t = std::clamp(tau, 0.0, 1.0);
  return t * t * t * (10 - 15 * t + 6 * t * t);
}

double InverseMinimumJerk(double s) {
  double lo = 0, hi = 1;
  const double target = std::clamp(s, 0.0, 1.0);
  for (int i = 0; i < kBisectionSteps; ++i) {
    const double mid = 0.5 * (lo + hi);
    (MinimumJerk(mid) < target ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

ReachTiming PlanReachTiming(double duration,
                            const std::array<double, 3>& path_m) {
  ReachTiming t;
  t.total = std::max(duration, 0.0);
  t.arm_end = kArmEndFraction * t.total;
  const double total = path_m[0] + path_m[1] + path_m[2];
  double a = kDefaultPullEnd, b = kDefaultExtendEnd;
  if (total > kTinyPath_m) {
    a = InverseMinimumJerk(path_m[0] / total);
    b = InverseMinimumJerk((path_m[0] + path_m[1]) / total);
  }
  t.pull_end = a * t.arm_end;
  t.extend_end = std::max(b, a) * t.arm_end;
  t.open_start = std::min(t.extend_end, kOpenStartFraction * t.total);
  return t;
}

Vec3 PullInPoint(const Vec3& p_start, const Vec3& p_target,
                 const Vec3& p_shoulder, double arm_len) {
  const Vec3 mid = 0.5 * (p_start + p_target);
  const double pull =
      std::min(kPullInFactor * glm::length(p_target - p_start), kMaxPullIn_m);
  const Vec3 to_shoulder = p_shoulder - mid;
  const double room = glm::length(to_shoulder) - kMinViaReachFraction * arm_len;
  if (room <= 0 || pull <= 0) return mid;
  return mid + glm::normalize(to_shoulder) * std::min(pull, room);
}

Vec3 PullInPoint(const Vec3& p_start, const Vec3& p_target,
                 const Vec3& p_shoulder, double arm_len, const Vec3& up) {
  const Vec3 mid = 0.5 * (p_start + p_target);
  const double pull =
      std::min(kPullInFactor * glm::length(p_target - p_start), kMaxPullIn_m);
  Vec3 to_axis = p_shoulder - mid;
  to_axis -= glm::dot(to_axis, up) * up;
  // not into the chest: the via point keeps its reach from the shoulder
  const double room =
      glm::length(p_shoulder - mid) - kMinViaReachFraction * arm_len;
  const double n = glm::length(to_axis);
  if (room <= 0 || pull <= 0 || n < kTinyPath_m) return mid;
  return mid + to_axis / n * std::min({pull, room, n});
}

Vec3 ApproachPoint(const Vec3& p_start, const Vec3& p_target,
                   const Vec3& hand_long_W) {
  const double back = std::min(
      kApproach_m, kApproachFraction * glm::length(p_target - p_start));
  return p_target - back * hand_long_W;
}

void ReachMotion::Start(const ArmOutputRig& rig, const SlotRotations& current,
                        const ReachKeys& keys, const ReachTiming& timing) {
  std::array<double, 3> q_end{1.0 / 3, 2.0 / 3, 1.0};
  if (timing.arm_end > kTinyTime_s) {
    q_end = {MinimumJerk(timing.pull_end / timing.arm_end),
             MinimumJerk(timing.extend_end / timing.arm_end), 1.0};
  }
  path_ = PalmPath();
  Layout(rig, current, q_end);
  ApplyTiming(timing);
  SetTargets(keys);
}

void ReachMotion::Layout(const ArmOutputRig& rig, const SlotRotations& current,
                         const std::array<double, 3>& q) {
  value_ = current;
  last_t_ = 0;
  const size_t n = rig.slots.size();
  records_.assign(n, {});
  groups_.assign(n, kGroupArm);
  for (size_t i = 0; i < n; ++i) {
    const SlotGroup g = rig.slots[i].group;
    groups_[i] = g;
    auto& r = records_[i];
    BoneRecord rec;
    if (g == kGroupArm) {
      for (double q1 : q) {
        rec.q1 = q1;
        r.push_back(rec);
        rec.q0 = q1;
      }
    } else if (g == kGroupTwist || g == kGroupHand) {
      rec.q1 = q[1];
      r.push_back(rec);
      rec.q0 = q[1];
      rec.q1 = 1;
      r.push_back(rec);
    } else {
      rec.arm_profile = false;
      r.assign(2, rec);
    }
    r[0].start = current[i];
  }
}

void ReachMotion::ApplyTiming(const ReachTiming& timing) {
  timing_ = timing;
  const ReachTiming& T = timing_;
  for (size_t i = 0; i < records_.size(); ++i) {
    auto& r = records_[i];
    const SlotGroup g = groups_[i];
    if (g == kGroupArm) {
      const double ends[3] = {T.pull_end, T.extend_end, T.arm_end};
      for (int k = 0; k < 3; ++k) {
        r[k].t0 = k == 0 ? 0.0 : ends[k - 1];
        r[k].t1 = ends[k];
      }
    } else if (g == kGroupTwist || g == kGroupHand) {
      r[0].t0 = 0;
      r[0].t1 = r[1].t0 = T.extend_end;
      r[1].t1 = T.arm_end;
    } else {
      r[0].t0 = T.open_start;
      r[0].t1 = r[1].t0 = T.arm_end;
      r[1].t1 = T.total;
    }
  }
}

void ReachMotion::SetTargets(const ReachKeys& keys) {
  keys_close_ = keys.close;
  for (size_t i = 0; i < records_.size(); ++i) {
    auto& r = records_[i];
    // a key set too short for the rig keeps the slot where it is
    const auto key = [&](const SlotRotations& k) {
      return i < k.size() ? k[i] : value_[i];
    };
    switch (groups_[i]) {
      case kGroupArm:
        r[0].target = key(keys.pull_in);
        r[1].target = key(keys.extend);
        r[2].target = key(keys.final_pose);
        break;
      case kGroupTwist:
      case kGroupHand:
        r[0].target = key(keys.hand_rough);
        r[1].target = key(keys.final_pose);
        break;
      default:
        r[0].target = key(keys.open);
        r[1].target = key(keys.close ? keys.closed : keys.open);
    }
    // a record not begun yet starts where the one before it ends
    for (size_t k = 1; k < r.size(); ++k) {
      if (r[k].begun < 0) r[k].start = r[k - 1].target;
    }
  }
  FitControls();
}

// Bézier controls: at each join the bone turns at one rate for both phases
// (the progress-weighted blend of their chord rates, as non-uniform
// Catmull–Rom), so every bone, and with them the palm, turns the corner
// between phases smoothly. The twist and hand slots limit that rate to 3 ×
// the slower phase's (Fritsch–Carlson), so the hand keeps its rough
// alignment until the final phase bends it (SPEC §7).
void ReachMotion::FitControls() {
  for (size_t i = 0; i < records_.size(); ++i) {
    auto& r = records_[i];
    if (r.empty() || !r[0].arm_profile) continue;
    const bool arm = groups_[i] == kGroupArm;
    const size_t n = r.size();
    std::vector<Vec3> d(n);  // chord rates per unit progress, body frame
    std::vector<double> h(n);
    for (size_t k = 0; k < n; ++k) {
      h[k] = std::max(r[k].q1 - r[k].q0, kTinySpan);
      d[k] = RotationVector(glm::conjugate(r[k].start) * r[k].target) / h[k];
    }
    std::vector<Vec3> m(n + 1);  // rates at the knots
    m[0] = d[0];
    m[n] = d[n - 1];
    for (size_t k = 1; k < n; ++k) {
      const Vec3 blend =
          (h[k] * d[k - 1] + h[k - 1] * d[k]) / (h[k - 1] + h[k]);
      const double a = glm::length(d[k - 1]), b = glm::length(d[k]);
      m[k] = Cap(blend, 3 * (arm ? std::max(a, b) : std::min(a, b)));
    }
    for (size_t k = 0; k < n; ++k) {
      r[k].c1 = r[k].start * Exp(m[k] * h[k] / 3.0);
      r[k].c2 = r[k].target * Exp(-m[k + 1] * h[k] / 3.0);
    }
  }
}

void ReachMotion::Retarget(const ReachKeys& keys, double now) {
  // the running records restart from the bones' current rotation (at the
  // last evaluation), keeping their current rate of turn
  const double q_now = ArmProgress(last_t_);
  std::vector<std::pair<BoneRecord*, Vec3>> running;
  for (size_t i = 0; i < records_.size(); ++i) {
    for (BoneRecord& rec : records_[i]) {
      if (rec.begun < 0 || now >= rec.t1) continue;
      Vec3 rate(0.0);
      if (rec.arm_profile) {
        const double span = std::max(rec.q1 - rec.q0, kTinySpan);
        rate = CurveRate(rec, std::clamp((q_now - rec.q0) / span, 0.0, 1.0)) /
               span;
        rec.q0 = std::min(q_now, rec.q1);
      }
      rec.start = value_[i];
      rec.begun = last_t_;
      running.push_back({&rec, rate});
    }
  }
  SetTargets(keys);
  for (auto& [rec, rate] : running) {
    if (!rec->arm_profile) continue;
    const double span = rec->q1 - rec->q0;
    const double chord = RotationAngle(rec->start, rec->target);
    rec->c1 = rec->start * Exp(Cap(rate * span / 3.0, chord));
  }
}

double ReachMotion::ArmProgress(double t) const {
  if (timing_.arm_end < kTinyTime_s) return 1;
  const double s = MinimumJerk(t / timing_.arm_end);
  if (path_.q.empty()) return s;
  return ProgressAt(path_, s);
}

const SlotRotations& ReachMotion::Evaluate(double t) {
  const double q = ArmProgress(t);
  for (size_t i = 0; i < records_.size(); ++i) {
    for (BoneRecord& rec : records_[i]) {
      if (t < rec.t0) break;  // later records have not begun either
      if (rec.begun < 0) {
        rec.start = value_[i];
        rec.begun = rec.t0;
      }
      double u = 1;
      if (t < rec.t1) {
        if (rec.arm_profile) {
          const double span = rec.q1 - rec.q0;
          u = span > kTinySpan ? std::clamp((q - rec.q0) / span, 0.0, 1.0) : 1;
        } else {
          const double span = rec.t1 - rec.begun;
          u = span > kTinyTime_s ? MinimumJerk((t - rec.begun) / span) : 1;
        }
      }
      value_[i] = rec.arm_profile
                      ? Curve(rec, u)
                      : glm::normalize(glm::slerp(rec.start, rec.target, u));
      if (t < rec.t1) break;
    }
  }
  last_t_ = t;
  return value_;
}

SlotRotations ReachMotion::AtProgress(double q) const {
  SlotRotations out = value_;
  for (size_t i = 0; i < records_.size(); ++i) {
    const auto& r = records_[i];
    if (r.empty() || !r[0].arm_profile) continue;
    size_t k = 0;
    while (k + 1 < r.size() && q > r[k].q1) ++k;
    const double span = r[k].q1 - r[k].q0;
    const double u =
        span > kTinySpan ? std::clamp((q - r[k].q0) / span, 0.0, 1.0) : 1;
    out[i] = Curve(r[k], u);
  }
  return out;
}

ReachPhase ReachMotion::PhaseAt(double t) const {
  if (t < timing_.pull_end) return ReachPhase::kPullIn;
  if (t < timing_.extend_end) return ReachPhase::kExtend;
  if (t < timing_.arm_end) return ReachPhase::kApproach;
  if (t < timing_.total) return ReachPhase::kClosing;
  return ReachPhase::kDone;
}

}  // namespace objik::ik
