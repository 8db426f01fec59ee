// The palm's path through a GRAB and the timing that makes its speed one
// minimum-jerk bell (reach_motion.h, beyond SPEC §7).
#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>
#include <utility>

#include "objik/ik/reach_motion.h"

namespace objik::ik {
namespace {

constexpr double kTinyPath_m = 1e-6;

Vec3 PalmOf(const ArmOutputRig& rig, const Vec3& p_WS, const Quat& R_W_parent,
            const SlotRotations& R) {
  Vec3 p_WW;
  Quat R_WH;
  ForwardSlots(rig, p_WS, R_W_parent, R, &p_WW, &R_WH);
  return PalmPoint(rig, p_WW, R_WH);
}

// Nominal phase ends from the palm's chords between the key poses (each
// phase at least kMinPhaseShare).
std::array<double, 3> NominalSplit(const ArmOutputRig& rig,
                                   const SlotRotations& current,
                                   const ReachKeys& keys, const Vec3& p_WS,
                                   const Quat& R_W_parent) {
  SlotRotations a = current, b = keys.pull_in, c = keys.extend;
  for (size_t i = 0; i < rig.slots.size(); ++i) {
    if (rig.slots[i].group & (kGroupTwist | kGroupHand)) {
      b[i] = c[i] = keys.hand_rough[i];
    }
  }
  const Vec3 p[4] = {PalmOf(rig, p_WS, R_W_parent, a),
                     PalmOf(rig, p_WS, R_W_parent, b),
                     PalmOf(rig, p_WS, R_W_parent, c),
                     PalmOf(rig, p_WS, R_W_parent, keys.final_pose)};
  double chord[3], sum = 0;
  for (int k = 0; k < 3; ++k) sum += chord[k] = glm::length(p[k + 1] - p[k]);
  double share[3], total = 0;
  for (int k = 0; k < 3; ++k) {
    share[k] =
        sum > kTinyPath_m ? std::max(chord[k] / sum, kMinPhaseShare) : 1.0 / 3;
    total += share[k];
  }
  return {share[0] / total, (share[0] + share[1]) / total, 1.0};
}

// dq/dλ at sample j of a path (both strictly increasing), monotone cubic
// Hermite (Fritsch–Butland): the weighted harmonic mean of the slopes on
// either side, one-sided at the ends.
double ProgressTangent(const PalmPath& path, size_t j) {
  const std::vector<double>& L = path.lambda;
  const std::vector<double>& Q = path.q;
  const auto slope = [&](size_t k) {  // on [k, k + 1]
    return (Q[k + 1] - Q[k]) / (L[k + 1] - L[k]);
  };
  if (j == 0) return slope(0);
  if (j + 1 == L.size()) return slope(j - 1);
  const double h0 = L[j] - L[j - 1], h1 = L[j + 1] - L[j];
  const double w0 = 2 * h1 + h0, w1 = h1 + 2 * h0;
  return (w0 + w1) / (w0 / slope(j - 1) + w1 / slope(j));
}

}  // namespace

double ProgressAt(const PalmPath& path, double s) {
  const std::vector<double>& L = path.lambda;
  const std::vector<double>& Q = path.q;
  if (L.size() < 2) return s;
  const size_t j = std::clamp<size_t>(
      std::upper_bound(L.begin(), L.end(), s) - L.begin(), 1, L.size() - 1);
  const double h = L[j] - L[j - 1];
  const double u = std::clamp((s - L[j - 1]) / h, 0.0, 1.0);
  // cubic Hermite on [j − 1, j]
  const double u2 = u * u, u3 = u2 * u;
  return (2 * u3 - 3 * u2 + 1) * Q[j - 1] +
         (u3 - 2 * u2 + u) * h * ProgressTangent(path, j - 1) +
         (-2 * u3 + 3 * u2) * Q[j] + (u3 - u2) * h * ProgressTangent(path, j);
}

void ReachMotion::StartAlongPalmPath(const ArmOutputRig& rig,
                                     const SlotRotations& current,
                                     const ReachKeys& keys, double duration,
                                     const Vec3& p_WS, const Quat& R_W_parent) {
  PalmPath path;
  path.q_end = NominalSplit(rig, current, keys, p_WS, R_W_parent);
  path_ = PalmPath();
  Layout(rig, current, path.q_end);
  SetTargets(keys);
  // samples: q = 0, then kPalmPathSamples per phase
  path.q.push_back(0);
  for (int k = 0; k < 3; ++k) {
    const double q0 = k == 0 ? 0.0 : path.q_end[k - 1];
    for (int m = 1; m <= kPalmPathSamples; ++m) {
      path.q.push_back(q0 + (path.q_end[k] - q0) * m / kPalmPathSamples);
    }
  }
  // palm positions and arc length
  std::vector<double> arc;
  for (double q : path.q) {
    path.p_W.push_back(PalmOf(rig, p_WS, R_W_parent, AtProgress(q)));
    arc.push_back(arc.empty() ? 0.0
                              : arc.back() + glm::length(path.p_W.back() -
                                                         path.p_W.end()[-2]));
  }
  path.length_m = arc.back();
  // progress: mostly arc length, a little nominal q (strictly increasing)
  const bool moves = path.length_m > kTinyPath_m;
  for (size_t j = 0; j < path.q.size(); ++j) {
    path.lambda.push_back(moves ? (1 - kEvenProgressShare) * arc[j] /
                                          path.length_m +
                                      kEvenProgressShare * path.q[j]
                                : path.q[j]);
  }
  path_ = std::move(path);
  ApplyTiming(PlanPalmPathTiming(duration, path_));
}

PalmPath SamplePalmPath(const ArmOutputRig& rig, const SlotRotations& current,
                        const ReachKeys& keys, const Vec3& p_WS,
                        const Quat& R_W_parent) {
  ReachMotion motion;
  motion.StartAlongPalmPath(rig, current, keys, 1.0, p_WS, R_W_parent);
  return motion.path();
}

ReachTiming PlanPalmPathTiming(double duration, const PalmPath& path) {
  ReachTiming t;
  t.total = std::max(duration, 0.0);
  t.arm_end = kArmEndFraction * t.total;
  double a = kDefaultPullEnd, b = kDefaultExtendEnd;
  if (path.lambda.size() == 3 * kPalmPathSamples + 1) {
    a = InverseMinimumJerk(path.lambda[kPalmPathSamples]);
    b = InverseMinimumJerk(path.lambda[2 * kPalmPathSamples]);
  }
  t.pull_end = a * t.arm_end;
  t.extend_end = std::max(a, b) * t.arm_end;
  t.open_start = std::min(t.extend_end, kOpenStartFraction * t.total);
  return t;
}

}  // namespace objik::ik
