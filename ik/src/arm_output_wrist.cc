// Arm output: the hand's rotation split exactly over the wrist's hinges
// (forearm twist, then the hand's two), so what is sent is what the joints
// can take (SPEC §6 step 5: forearm twist carried by the twist bones, wrist
// 2 DOF).
#include "arm_output_wrist.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>
#include <limits>

#include "objik/ik/rotation.h"
#include "objik/ik/two_hinge_fit.h"

namespace objik::ik {
namespace {

constexpr double kDegToRad = M_PI / 180.0;
constexpr double kInf = std::numeric_limits<double>::infinity();
// Axes closer than this (1 - |cos|) count as the same line.
constexpr double kSameAxis = 1e-9;
// A split whose rotation is this close to the target is exact [rad].
constexpr double kExactRad = 1e-7;

// The angle [rad] of q's turn about unit `axis` (q assumed to be one).
double AngleAbout(const Quat& q, const Vec3& axis) {
  return std::remainder(
      2 * std::atan2(glm::dot(Vec3(q.x, q.y, q.z), axis), q.w), 2 * M_PI);
}

// How far x lies outside [lower, upper].
double Excess(double x, double lower, double upper) {
  return std::max({0.0, lower - x, x - upper});
}

// x moved by whole turns to lie nearest `near`, then into [lower, upper]
// by one more turn if that gets it there.
double WrapInto(double x, double lower, double upper, double near) {
  x += 2 * M_PI * std::round((near - x) / (2 * M_PI));
  if (Excess(x, lower, upper) == 0) return x;
  for (const double y : {x - 2 * M_PI, x + 2 * M_PI}) {
    if (Excess(y, lower, upper) == 0) return y;
  }
  return x;
}

// One solution of M = Rot(a, τ) Rot(b, θ1) Rot(c, θ2) for a given θ1.
struct Candidate {
  WristSplit split;
  double residual_rad = kInf;  // angle between its rotation and M
  double excess_rad = kInf;    // summed distance outside the limits
  bool optimum = true;         // a local optimum within the limits
};

Candidate SolveFor(const WristHinges& w, const Quat& M, double first,
                   double near_twist) {
  const Vec3& a = w.twist_Z;
  const Vec3& b = w.first_Z;
  const Vec3& c = w.second_1;
  Candidate out;
  WristSplit& s = out.split;
  s.first_rad = WrapInto(first, w.first_lower_rad, w.first_upper_rad, 0);
  // τ turns u = Rot(b, θ1) c onto v = M c about a (Rot(c, θ2) keeps c)
  const Quat turn1 = glm::angleAxis(s.first_rad, b);
  const Vec3 u = turn1 * c;
  const Vec3 v = M * c;
  const Vec3 u_perp = u - glm::dot(u, a) * a;
  const Vec3 v_perp = v - glm::dot(v, a) * a;
  double twist = near_twist;  // c along a: τ and θ2 turn alike
  if (glm::length(u_perp) > 1e-9 && glm::length(v_perp) > 1e-9) {
    twist = std::atan2(glm::dot(a, glm::cross(u_perp, v_perp)),
                       glm::dot(u_perp, v_perp));
  }
  s.twist_rad =
      WrapInto(twist, w.twist_lower_rad, w.twist_upper_rad, near_twist);
  // θ2: what is left, a turn about c
  const Quat turn0 = glm::angleAxis(s.twist_rad, a);
  const Quat rest = glm::conjugate(turn0 * turn1) * M;
  s.second_rad =
      WrapInto(AngleAbout(rest, c), w.second_lower_rad, w.second_upper_rad, 0);
  const Quat R = turn0 * turn1 * glm::angleAxis(s.second_rad, c);
  out.residual_rad = RotationAngle(R, M);
  out.excess_rad = Excess(s.twist_rad, w.twist_lower_rad, w.twist_upper_rad) +
                   Excess(s.first_rad, w.first_lower_rad, w.first_upper_rad) +
                   Excess(s.second_rad, w.second_lower_rad, w.second_upper_rad);
  return out;
}

// The two closed-form splits of the hand rotation R_FH (in F) over the
// wrist's hinges, as Candidates, and M, R_FH seen from the hinges' zero;
// false when the wrist cannot be split (no hinges, or c along b).
bool ClosedFormSplits(const WristHinges& w, const Quat& R_FH,
                      double near_twist_rad, Quat* M, Candidate* one,
                      Candidate* two) {
  if (!w.ok) return false;
  *M = glm::normalize(glm::conjugate(w.R_FZ) * R_FH);
  const Vec3& a = w.twist_Z;
  const Vec3& b = w.first_Z;
  const Vec3& c = w.second_1;
  // a · M c = a · Rot(a, τ) Rot(b, θ1) c = a · Rot(b, θ1) c
  //         = P cos θ1 + Q sin θ1 + (a·b)(b·c)
  const double ab_bc = glm::dot(a, b) * glm::dot(b, c);
  const double P = glm::dot(a, c) - ab_bc;
  const double Q = glm::dot(a, glm::cross(b, c));
  const double amp = std::hypot(P, Q);
  if (amp < 1e-12) return false;  // c along b: θ1 cannot move a·Mc
  const double phi = std::atan2(Q, P);
  const double ratio = (glm::dot(a, *M * c) - ab_bc) / amp;
  const double delta = std::acos(std::clamp(ratio, -1.0, 1.0));
  *one = SolveFor(w, *M, phi + delta, near_twist_rad);
  *two = SolveFor(w, *M, phi - delta, near_twist_rad);
  return true;
}

// Residual [rad] one radian of twist away from the arm IK's twist is worth
// when choosing between local optima of the constrained fit.
constexpr double kTwistWeight = 0.1;

// Inward gradients of the residual this small [rad/rad] count as none.
constexpr double kFlatGradient = 1e-9;

// Whether every angle x at a limit of R = Π Rot(axes[k], x[k]) would only
// move the rotation closer to M outward (a local optimum within the limits,
// as a projected descent ends at, once the free angles are at their best).
bool HeldOnlyOutward(const Vec3 axes[3], const double lower[3],
                     const double upper[3], const double x[3], const Quat& R,
                     const Quat& M) {
  const Vec3 e = RotationVector(glm::conjugate(R) * M);
  Quat after(1, 0, 0, 0);  // the turns after hinge k
  for (int k = 2; k >= 0; --k) {
    // d(residual)/dx_k descends along the axis in the final frame
    const double pull = glm::dot(glm::conjugate(after) * axes[k], e);
    if ((x[k] <= lower[k] && pull > kFlatGradient) ||
        (x[k] >= upper[k] && pull < -kFlatGradient)) {
      return false;
    }
    after = glm::angleAxis(x[k], axes[k]) * after;
  }
  return true;
}

// The best split within the limits when none is exact. Not exact, so the
// optimum within the limits has an angle at a limit (inside them the
// Jacobian has full rank away from gimbal lock, so a stationary point is
// exact); with that angle held the other two form a two-hinge chain, fitted
// in closed form (FitTwoHinges). One candidate per angle and limit (infinite
// residual when the limit is infinite), `near` their continuity reference.
void FitOnLimitFaces(const WristHinges& w, const Quat& M,
                     const WristSplit& near, Candidate out[6]) {
  const Vec3 axes[3] = {w.twist_Z, w.first_Z, w.second_1};
  const double lower[3] = {w.twist_lower_rad, w.first_lower_rad,
                           w.second_lower_rad};
  const double upper[3] = {w.twist_upper_rad, w.first_upper_rad,
                           w.second_upper_rad};
  const double start[3] = {near.twist_rad, near.first_rad, near.second_rad};
  for (int held = 0; held < 3; ++held) {
    for (int side = 0; side < 2; ++side) {
      Candidate& c = out[2 * held + side];
      const double value = side == 0 ? lower[held] : upper[held];
      if (!std::isfinite(value)) continue;
      const Quat turn = glm::angleAxis(value, axes[held]);
      // the two free angles, in chain order, and the target they must meet
      const int i = held == 0 ? 1 : 0;
      const int j = held == 2 ? 1 : 2;
      TwoHinges two;
      two.axis[0] = axes[i];
      two.axis[1] = held == 1 ? glm::normalize(turn * axes[2]) : axes[j];
      two.lower[0] = lower[i];
      two.upper[0] = upper[i];
      two.lower[1] = lower[j];
      two.upper[1] = upper[j];
      const Quat target =
          held == 0 ? glm::conjugate(turn) * M : M * glm::conjugate(turn);
      const double from[2] = {start[i], start[j]};
      const TwoHingeAngles fit = FitTwoHinges(two, target, from);
      double x[3];
      x[held] = value;
      x[i] = fit.angle[0];
      x[j] = fit.angle[1];
      c.split.twist_rad = x[0];
      c.split.first_rad = x[1];
      c.split.second_rad = x[2];
      const Quat R = glm::angleAxis(x[0], axes[0]) *
                     glm::angleAxis(x[1], axes[1]) *
                     glm::angleAxis(x[2], axes[2]);
      c.residual_rad = RotationAngle(R, M);
      c.excess_rad = 0;
      c.optimum = HeldOnlyOutward(axes, lower, upper, x, R, M);
    }
  }
}

}  // namespace

namespace internal {

WristHinges MeasureWristHinges(const Character& c, const ArmOutputRig& rig) {
  WristHinges w;
  const int n = rig.twist_count;
  if (!rig.bones.twist_in_series || n == 0) return w;
  const Vec3 axis_F = rig.twist_axis_F.back();
  double lower = -kInf, upper = kInf;
  double share_before = 0;
  for (int i = 0; i < n; ++i) {
    HingeChain chain;
    if (!c.BoneHinges(rig.bones.twist[i], &chain) || chain.count != 1) {
      return w;
    }
    // its hinge lies along the common twist axis
    const Vec3 hinge_F = glm::normalize(rig.R_FT_rest[i] * chain.axis[0]);
    const double along = glm::dot(hinge_F, axis_F);
    if (1 - std::abs(along) > kSameAxis ||
        1 - std::abs(glm::dot(hinge_F, rig.twist_axis_F[i])) > kSameAxis) {
      return w;
    }
    // its rest rotation is a turn about the hinge by `rest`
    const Quat from_zero = glm::normalize(glm::conjugate(chain.R_P_zero) *
                                          rig.slots[2 + i].R_P_rest);
    const Vec3 axis = glm::normalize(chain.axis[0]);
    const double rest = AngleAbout(from_zero, axis);
    if (RotationAngle(from_zero, glm::angleAxis(rest, axis)) > kExactRad) {
      return w;
    }
    // the hinge turns by sign · step · τ from there
    const double step =
        (along > 0 ? 1 : -1) * (rig.twist_share[i] - share_before);
    share_before = rig.twist_share[i];
    if (std::abs(step) < 1e-12) continue;
    double lo = (chain.lower_rad[0] - rest) / step;
    double hi = (chain.upper_rad[0] - rest) / step;
    if (lo > hi) std::swap(lo, hi);
    lower = std::max(lower, lo);
    upper = std::min(upper, hi);
  }
  HingeChain hand;
  if (!c.BoneHinges(rig.bones.hand, &hand) || hand.count != 2) return w;
  w.R_FZ = glm::normalize(rig.R_FT_rest.back() * hand.R_P_zero);
  w.twist_Z = glm::normalize(glm::conjugate(w.R_FZ) * axis_F);
  w.first_Z = glm::normalize(hand.axis[0]);
  w.second_1 = glm::normalize(hand.axis[1]);
  w.twist_lower_rad = lower;
  w.twist_upper_rad = upper;
  w.first_lower_rad = hand.lower_rad[0];
  w.first_upper_rad = hand.upper_rad[0];
  w.second_lower_rad = hand.lower_rad[1];
  w.second_upper_rad = hand.upper_rad[1];
  // twist and first hinge along one line leave a rotation the chain lacks
  w.ok = 1 - std::abs(glm::dot(w.twist_Z, w.first_Z)) > kSameAxis &&
         lower <= upper;
  return w;
}

WristHinges MeasureShoulderHinges(const Character& c, const ArmOutputRig& rig) {
  WristHinges w;
  HingeChain chain;
  if (!c.BoneHinges(rig.bones.upper_arm, &chain) || chain.count != 3) {
    return w;
  }
  w.R_FZ = glm::normalize(chain.R_P_zero);
  w.twist_Z = glm::normalize(chain.axis[0]);
  w.first_Z = glm::normalize(chain.axis[1]);
  w.second_1 = glm::normalize(chain.axis[2]);
  w.twist_lower_rad = chain.lower_rad[0];
  w.twist_upper_rad = chain.upper_rad[0];
  w.first_lower_rad = chain.lower_rad[1];
  w.first_upper_rad = chain.upper_rad[1];
  w.second_lower_rad = chain.lower_rad[2];
  w.second_upper_rad = chain.upper_rad[2];
  w.ok = 1 - std::abs(glm::dot(w.twist_Z, w.first_Z)) > kSameAxis &&
         1 - std::abs(glm::dot(w.first_Z, w.second_1)) > kSameAxis;
  return w;
}

}  // namespace internal

WristSplit SplitWrist(const ArmOutputRig& rig, const Quat& R_FH,
                      double near_twist_rad) {
  const WristHinges& w = rig.wrist;
  Quat M;
  Candidate one, two;
  if (!ClosedFormSplits(w, R_FH, near_twist_rad, &M, &one, &two)) return {};
  // prefer an exact split within the limits, then the twist nearest `near`
  auto fits = [](const Candidate& k) {
    return k.residual_rad < kExactRad && k.excess_rad == 0;
  };
  auto closer = [&](const Candidate& x, const Candidate& y) {
    return std::abs(x.split.twist_rad - near_twist_rad) <=
           std::abs(y.split.twist_rad - near_twist_rad);
  };
  const Candidate* best = nullptr;
  if (fits(one) && fits(two)) {
    best = closer(one, two) ? &one : &two;
  } else if (fits(one) || fits(two)) {
    best = fits(one) ? &one : &two;
  }
  if (best != nullptr) {
    WristSplit split = best->split;
    split.exact = true;
    return split;
  }
  // no exact split within the limits: the best fit within them, from
  // either split and from the arm IK's twist; of the local optima the one
  // that weighs residual and distance from that twist best (the arm IK's
  // twist moves smoothly, so the choice does not jump between optima)
  WristSplit from_near = one.split;
  from_near.twist_rad = near_twist_rad;
  Candidate fits_found[6];
  FitOnLimitFaces(w, M, from_near, fits_found);
  auto cost = [&](const Candidate& k) {
    return k.residual_rad +
           kTwistWeight * std::abs(k.split.twist_rad - near_twist_rad);
  };
  // of the local optima (the global one is among them) the cheapest
  const Candidate* pick = nullptr;
  for (const Candidate& k : fits_found) {
    if (k.optimum && (pick == nullptr || cost(k) < cost(*pick))) pick = &k;
  }
  for (const Candidate& k : fits_found) {  // none by rounding: the best
    if (pick == nullptr || (!pick->optimum && cost(k) < cost(*pick))) {
      pick = &k;
    }
  }
  WristSplit split = pick->split;
  split.exact = false;
  return split;
}

bool ClosedFormHingeSplits(const WristHinges& w, const Quat& R,
                           double near_twist_rad, HingeSplitCandidate out[2]) {
  Quat M;
  Candidate one, two;
  if (!ClosedFormSplits(w, R, near_twist_rad, &M, &one, &two)) return false;
  const Candidate* both[2] = {&one, &two};
  for (int i = 0; i < 2; ++i) {
    out[i].split = both[i]->split;
    out[i].excess_rad = both[i]->excess_rad;
    out[i].residual_rad = both[i]->residual_rad;
    out[i].split.exact =
        out[i].residual_rad < kExactRad && out[i].excess_rad == 0;
  }
  return true;
}

double HingeLimitExcessRad(const WristHinges& w, const Quat& R,
                           double near_twist_rad) {
  HingeSplitCandidate c[2];
  if (!ClosedFormHingeSplits(w, R, near_twist_rad, c)) return std::nan("");
  return std::min(c[0].excess_rad + c[0].residual_rad,
                  c[1].excess_rad + c[1].residual_rad);
}

double WristLimitExcessRad(const ArmOutputRig& rig, const Quat& R_FH,
                           double near_twist_rad) {
  return HingeLimitExcessRad(rig.wrist, R_FH, near_twist_rad);
}

double ShoulderLimitExcessRad(const ArmOutputRig& rig, const Quat& R_PU) {
  HingeSplitCandidate c[2];
  if (!ClosedFormHingeSplits(rig.shoulder, R_PU, 0, c)) return std::nan("");
  // the principal split (middle hinge within ±90°); its twin is not counted
  const HingeSplitCandidate& principal =
      std::abs(c[0].split.first_rad) <= std::abs(c[1].split.first_rad) ? c[0]
                                                                       : c[1];
  return principal.excess_rad + principal.residual_rad;
}

double OutputTwistDeg(const ArmOutputRig& rig, const ArmPose& pose,
                      double ik_twist_deg) {
  if (!rig.wrist.ok || !rig.use_wrist_hinges) return ik_twist_deg;
  const Quat R_FH = glm::normalize(glm::conjugate(pose.R_WF) * pose.R_WH);
  const WristSplit split = SplitWrist(rig, R_FH, ik_twist_deg * kDegToRad);
  return split.twist_rad / kDegToRad;
}

}  // namespace objik::ik
