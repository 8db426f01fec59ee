// ReachMotion: the three-phase GRAB motion of SPEC §7.
#include "objik/ik/reach_motion.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>

namespace objik::ik {
namespace {

constexpr double kTinyPath_m = 1e-6;
constexpr double kTinyTime_s = 1e-9;
constexpr int kBisectionSteps = 50;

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
  const double room =
      glm::length(to_shoulder) - kMinViaReachFraction * arm_len;
  if (room <= 0 || pull <= 0) return mid;
  return mid + glm::normalize(to_shoulder) * std::min(pull, room);
}

Vec3 ApproachPoint(const Vec3& p_start, const Vec3& p_target,
                   const Vec3& hand_long_W) {
  const double back = std::min(
      kApproach_m, kApproachFraction * glm::length(p_target - p_start));
  return p_target - back * hand_long_W;
}

void ReachMotion::Start(const ArmOutputRig& rig, const SlotRotations& current,
                        const ReachKeys& keys, const ReachTiming& timing) {
  timing_ = timing;
  value_ = current;
  const size_t n = rig.slots.size();
  records_.assign(n, {});
  groups_.assign(n, kGroupArm);
  const ReachTiming& T = timing_;
  for (size_t i = 0; i < n; ++i) {
    const SlotGroup g = rig.slots[i].group;
    groups_[i] = g;
    auto& r = records_[i];
    if (g == kGroupArm) {
      r.push_back({{}, {}, 0, T.pull_end, -1, true});
      r.push_back({{}, {}, T.pull_end, T.extend_end, -1, true});
      r.push_back({{}, {}, T.extend_end, T.arm_end, -1, true});
    } else if (g == kGroupTwist || g == kGroupHand) {
      r.push_back({{}, {}, 0, T.extend_end, -1, true});
      r.push_back({{}, {}, T.extend_end, T.arm_end, -1, true});
    } else {
      r.push_back({{}, {}, T.open_start, T.arm_end, -1, false});
      r.push_back({{}, {}, T.arm_end, T.total, -1, false});
    }
  }
  SetTargets(keys);
}

void ReachMotion::SetTargets(const ReachKeys& keys) {
  keys_close_ = keys.close;
  for (size_t i = 0; i < records_.size(); ++i) {
    auto& r = records_[i];
    switch (groups_[i]) {
      case kGroupArm:
        r[0].target = keys.pull_in[i];
        r[1].target = keys.extend[i];
        r[2].target = keys.final_pose[i];
        break;
      case kGroupTwist:
      case kGroupHand:
        r[0].target = keys.hand_rough[i];
        r[1].target = keys.final_pose[i];
        break;
      default:
        r[0].target = keys.open[i];
        r[1].target = keys.close ? keys.closed[i] : keys.open[i];
    }
  }
}

void ReachMotion::Retarget(const ReachKeys& keys, double now) {
  SetTargets(keys);
  for (size_t i = 0; i < records_.size(); ++i) {
    for (BoneRecord& rec : records_[i]) {
      if (rec.begun >= 0 && now < rec.t1) {
        rec.start = value_[i];
        rec.begun = now;
      }
    }
  }
}

double ReachMotion::ArmProgress(double t) const {
  if (timing_.arm_end < kTinyTime_s) return 1;
  return MinimumJerk(t / timing_.arm_end);
}

const SlotRotations& ReachMotion::Evaluate(double t) {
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
          const double p0 = ArmProgress(rec.begun);
          const double span = ArmProgress(rec.t1) - p0;
          u = span > kTinyTime_s ? (ArmProgress(t) - p0) / span : 1;
        } else {
          const double span = rec.t1 - rec.begun;
          u = span > kTinyTime_s ? MinimumJerk((t - rec.begun) / span) : 1;
        }
      }
      value_[i] = glm::normalize(glm::slerp(rec.start, rec.target, u));
      if (t < rec.t1) break;
    }
  }
  return value_;
}

ReachPhase ReachMotion::PhaseAt(double t) const {
  if (t < timing_.pull_end) return ReachPhase::kPullIn;
  if (t < timing_.extend_end) return ReachPhase::kExtend;
  if (t < timing_.arm_end) return ReachPhase::kApproach;
  if (t < timing_.total) return ReachPhase::kClosing;
  return ReachPhase::kDone;
}

}  // namespace objik::ik
