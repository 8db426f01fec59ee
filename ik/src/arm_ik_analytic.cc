// The analytic two-bone arm IK of the thesis (SPEC §6; thesis §2.3, §5.6).
//
// Conventions (all vectors in world unless a name ends in _U, the upper-arm
// bone frame of ArmRig):
//  - n = unit(p_WT − p_WS), the shoulder → target axis; c = |p_WT − p_WS|.
//  - Elbow flexion θ is the rig's hinge angle: the forearm is the upper arm
//    turned by R_UF_rest · Rot(elbow_axis_F, θ − elbow_rest_rad); 0 =
//    straight, + = flexion, clamped to [0°, kMaxElbowFlexDeg]. (For a hinge
//    not quite ⟂ the bones, 0 is the hinge angle of the longest reach.)
//  - Swivel ψ [deg]: the turn of the arm plane about n. ψ = 0 puts the elbow
//    below the shoulder → target line, toward d0 = −up made ⟂ n (where the
//    thesis's three upper-arm steps leave it). Positive ψ moves the elbow
//    outward, away from the body: about m = −n for the right arm and about
//    m = +n for the left (mirror). For a target straight ahead, ψ = 90° puts
//    the elbow out to the side at shoulder height.
//  - Branch: d0 is undefined when n is vertical. Within ~1 cm of the vertical
//    through the shoulder, d0 turns quickly with the target (half a turn as
//    the target passes under or over the shoulder, the elbow staying at the
//    lowest point of its circle); exactly on the vertical d0 is the limit
//    for a target nudged forward (elbow back when below, front when above).
//
// The thesis composes its steps onto a base pose (arm stretched sideways
// along x, palm down, elbow axis = up), folds the upper arm down about z,
// twists it about y toward the target and lifts it about its twisted x axis.
// Those steps end in the unique upper-arm rotation that puts the wrist on
// the line toward the target and the elbow axis horizontal, ⟂ the vertical
// plane through n — i.e. the arm plane through n and d0. The solver builds
// exactly that rotation R0 from two frames (the arm triangle in U and the
// arm plane at ψ = 0 in world), which also holds for a hinge that is not
// exactly ⟂ the bones and needs no intermediate angles; the upper arm at ψ
// is R_WU = Rot(m, ψ) · R0.
//
// Everything the swivel changes is linear in (cos ψ, sin ψ) or, for the
// quaternions, in (cos ψ/2, sin ψ/2), with coefficients fixed before ψ is
// known: the hand seen from the arm triangle (the wrist angles, sampled at
// the ends of the swivel range and read off again at the chosen ψ), the
// upper-arm quaternion and the hand twist. So the swivel costs a few
// multiply-adds after the rule has chosen it, and the result is filled from
// the quantities the solve already has rather than by FinishArmIkResult
// (same definitions: ArmForward, ComputeWristAngles).
// The same holds for the elbow: what the flexion moves is linear in its
// cosine and sine (or of half the hinge turn) with coefficients that depend
// on the rig alone, kept per rig (arm_ik_analytic_rig.h). Pairs of
// independent angles are taken in the two lanes of one register.
#include <cmath>
#include <glm/gtc/quaternion.hpp>
#include <glm/mat3x3.hpp>

#include "arm_ik_analytic_rig.h"
#include "arm_ik_solvers.h"
#include "arm_ik_validate.h"
#include "fast_atan2.h"
#include "lanes.h"
#include "quat_from_frame.h"
#include "swivel.h"

namespace objik::ik::internal {
namespace {

constexpr double kDegToRad = M_PI / 180.0;
// Human elbow: a 1-DOF hinge from straight to 150° flexion (SPEC §6 step 5).
constexpr double kMaxElbowFlexDeg = 150;
const double kCosMaxElbowFlex = std::cos(kMaxElbowFlexDeg * kDegToRad);
// Below this |d0| (the sine of n's angle to the vertical) d0 falls back to
// its limit for a target nudged forward.
constexpr double kVerticalSine = 1e-9;
// A hinge whose axis (nearly) lies along the shoulder → wrist line cannot
// make an arm plane.
constexpr double kDegenerate = 1e-9;
// `reached`: the wrist within this of the target (FinishArmIkResult) [m].
constexpr double kReachedTolerance = 1e-9;

// cos / sin of the two swivels the wrist angles are sampled at, one per lane
const Double2 kCosSampled = {std::cos(kMinSwivelDeg * kDegToRad),
                             std::cos(kMaxSwivelDeg* kDegToRad)};
const Double2 kSinSampled = {std::sin(kMinSwivelDeg * kDegToRad),
                             std::sin(kMaxSwivelDeg* kDegToRad)};
// the middle of the swivel range, about which SwivelCosSin expands: cos and
// sin of half of it (lane 0) and of it (lane 1)
constexpr double kCentreHalfSwivelRad =
    (kMinSwivelDeg + kMaxSwivelDeg) / 4 * kDegToRad;
const Double2 kCosCentre = {std::cos(kCentreHalfSwivelRad),
                            std::cos(2 * kCentreHalfSwivelRad)};
const Double2 kSinCentre = {std::sin(kCentreHalfSwivelRad),
                            std::sin(2 * kCentreHalfSwivelRad)};

// 1 / |v| for a v with |v|² = 1 + ε, |ε| ≤ 2e-6 (the unit tolerance of
// Validate): 1 − ε/2 + 3ε²/8, off by under 5ε³/16 < 3e-18.
double NearUnitInvLength(const Vec3& v) {
  const double eps = glm::dot(v, v) - 1;
  return 1 + eps * (-0.5 + 0.375 * eps);
}

// Step 2: the elbow, and the arm triangle it makes in the upper-arm frame.
struct Elbow {
  bool ok = false;  // false: the shoulder → wrist line lies along the hinge
  double cos_beta = 1, sin_beta = 0;  // the flexion β from straight
  double turn_c = 1, turn_s = 0;      // cos, sin of half the hinge turn φ
  // the arm triangle as an orthonormal frame in U: x = shoulder → wrist,
  // y = the elbow axis made ⟂ x, z = x × y (the side the elbow is on)
  Vec3 x_U{0.0}, y_U{0.0}, z_U{0.0};
  double reach = 0;  // |shoulder → wrist| [m]
};

// Elbow by the law of cosines (SPEC §6 step 2), in cosines and sines of
// half angles only: the hinge quaternion needs half the turn, and
// sin β = 2 sin(β/2) cos(β/2). x_U and z_U are left at the wrist and at
// x × e, not yet unit (UnitFrames); their squared lengths are returned,
// from cos β alone (so the roots that make them unit need not wait on the
// half angles).
Elbow SolveElbow(const AnalyticRig& rig, double c2, double* reach2,
                 double* side2) {
  Elbow elbow;
  // unreachable: stretched (β = 0); too close: folded to the limit
  elbow.cos_beta = BranchFreeClamp(c2 * rig.beta_scale - rig.beta_offset,
                                   kCosMaxElbowFlex, 1.0);
  *reach2 = rig.reach2_fixed + rig.reach2_cos * elbow.cos_beta;
  *side2 = *reach2 - rig.wrist_along_hinge2;  // |x × e|², e unit
  Double2 half;                               // cos, sin of β/2
  SqrtOf(0.5 + Double2{0.5, -0.5} * elbow.cos_beta, &half);
  elbow.sin_beta = 2 * half[0] * half[1];
  // the hinge turn φ = φ0 + β from the rest place, halved
  elbow.turn_c = rig.half_c * half[0] - rig.half_s * half[1];
  elbow.turn_s = rig.half_s * half[0] + rig.half_c * half[1];
  elbow.x_U = rig.wrist_U.At(elbow.cos_beta, elbow.sin_beta);
  elbow.z_U = rig.wrist_x_hinge.At(elbow.cos_beta, elbow.sin_beta);
  // e within kDegenerate of x: |x × e| = |side| / reach (checked on the
  // vector itself, which the rounding of the difference above could hide)
  elbow.ok = glm::dot(elbow.z_U, elbow.z_U) >=
             kDegenerate * kDegenerate * glm::dot(elbow.x_U, elbow.x_U);
  return elbow;
}

// Step 4 geometry: the swivel circle of the elbow about n.
struct SwivelCircle {
  Vec3 n{0.0};      // shoulder → target, unit
  Vec3 down{0.0};   // elbow direction at ψ = 0 (d0), unit, ⟂ n
  Vec3 out{0.0};    // elbow direction at ψ = 90°, unit, ⟂ n and down
  double side = 1;  // +1 right arm, −1 left: down × n = side · out
  double inv_c = 0, inv_down = 0;  // 1 / the lengths n, down were made unit by
};

// The elbow's circle about n: ψ = 0 below the line, ψ = 90° outward. From
// p_ST = c·n and c² directly: (up · p_ST) p_ST − c² up = c² (−up made ⟂ n).
// n and down are left at p_ST and c² d0 (or the fallback's length), not
// yet unit (UnitFrames); the squared length of down is returned.
SwivelCircle MakeSwivelCircle(const ArmIkJob& job, const Vec3& p_ST, double c2,
                              double* down2) {
  SwivelCircle circle;
  circle.n = p_ST;
  const Vec3& up = job.axes.up;
  circle.down = glm::dot(up, p_ST) * p_ST - c2 * up;
  *down2 = glm::dot(circle.down, circle.down);
  if (*down2 < kVerticalSine * kVerticalSine * c2 * c2) {
    // straight above or below: the limit for a target nudged forward
    circle.down = glm::dot(up, p_ST) * job.axes.forward;
    circle.down -= (glm::dot(circle.down, p_ST) / c2) * p_ST;
    *down2 = glm::dot(circle.down, circle.down);
  }
  circle.side = job.arm == Arm::kLeft ? -1.0 : 1.0;
  return circle;
}

// The arm triangle's and the circle's axes made unit: one square root and
// one division for the four lengths (|shoulder → wrist|, |x × e|, c, |d0|).
void UnitFrames(double reach2, double side2, double c2, double down2,
                Elbow* elbow, SwivelCircle* circle) {
  Double4 length;
  SqrtOf(Double4{reach2, side2, c2, down2}, &length);
  const Double4 inv = 1 / length;
  elbow->reach = length[0];
  elbow->x_U *= inv[0];
  elbow->z_U *= inv[1];
  elbow->y_U = glm::cross(elbow->z_U, elbow->x_U);
  circle->inv_c = inv[2];
  circle->inv_down = inv[3];
  circle->n *= inv[2];
  circle->down *= inv[3];
  // about −n for the right arm, +n for the left
  circle->out = circle->side * glm::cross(circle->down, circle->n);
}

// The wrist angles as the arm swivels. A world vector w seen in the arm
// plane at ψ is (w·n, side·(cos ψ·w_out − sin ψ·w_down), cos ψ·w_down +
// sin ψ·w_out), and the neutral hand's axes are fixed in the arm-triangle
// frame; so the desired hand axes seen from the neutral hand are a 3 × 3
// product away at any ψ. Two vectors or two swivels go in the two lanes.
struct InPlane {
  Double2 n, down, out;  // w · n, w · down, w · out, per lane
};

struct WristOnCircle {
  InPlane h;                  // the desired hand long axis (unit), both lanes
  InPlane hb;                 // lane 0: long axis, lane 1: back-of-hand axis
  double side = 1;            // as SwivelCircle::side
  glm::dmat3 neutral_T{1.0};  // rows: neutral long, back, ulnar axis in the
                              // triangle frame (as in ComputeWristAngles)
};

// The desired hand frame (long, back made ⟂ long, long × back), world.
glm::dmat3 HandFrame(const ArmIkJob& job) {
  const Vec3 x = job.hand_long_W * NearUnitInvLength(job.hand_long_W);
  const Vec3 y_raw = job.hand_back_W - glm::dot(x, job.hand_back_W) * x;
  const Vec3 y = y_raw * NearUnitInvLength(y_raw);
  return glm::dmat3(x, y, glm::cross(x, y));
}

// The desired long (lane 0) and back (lane 1) axes along n, down and out
// times c, |down| and c·|down|, from the circle before it is made unit (so
// they need not wait on the roots): with n = p_ST / c and down = d / |d|,
// w · out = side · w · (down × n) = side · d · (p_ST × w) / (c |d|).
InPlane HandOnCircleUnscaled(const SwivelCircle& unscaled,
                             const glm::dmat3& hand_W) {
  const Vec3& h = hand_W[0];
  const Vec3& b = hand_W[1];
  const Vec3& p = unscaled.n;
  const Vec3& d = unscaled.down;
  return {Double2{glm::dot(h, p), glm::dot(b, p)},
          Double2{glm::dot(h, d), glm::dot(b, d)},
          unscaled.side * Double2{glm::dot(d, glm::cross(p, h)),
                                  glm::dot(d, glm::cross(p, b))}};
}

WristOnCircle MakeWristOnCircle(const AnalyticRig& rig, const Elbow& elbow,
                                const SwivelCircle& circle,
                                const InPlane& hand_unscaled) {
  WristOnCircle w;
  w.hb = {hand_unscaled.n * circle.inv_c, hand_unscaled.down * circle.inv_down,
          hand_unscaled.out * (circle.inv_c * circle.inv_down)};
  w.h = {Splat(w.hb.n[0]), Splat(w.hb.down[0]), Splat(w.hb.out[0])};
  w.side = circle.side;
  // the neutral hand R_WF · R_FH_rest, seen from the arm triangle
  const double cos_phi =
      (elbow.turn_c - elbow.turn_s) * (elbow.turn_c + elbow.turn_s);
  const double sin_phi = 2 * elbow.turn_c * elbow.turn_s;
  const Vec3 long_U = rig.neutral_U[0].At(cos_phi, sin_phi);
  const Vec3 back_U = rig.neutral_U[1].At(cos_phi, sin_phi);
  const Vec3 ulnar_U = circle.side * rig.neutral_U[2].At(cos_phi, sin_phi);
  const glm::dmat3 triangle_U(elbow.x_U, elbow.y_U, elbow.z_U);
  w.neutral_T = glm::transpose(glm::transpose(triangle_U) *
                               glm::dmat3(long_U, back_U, ulnar_U));
  return w;
}

// Lane-wise: the desired axes v along the neutral long, back, ulnar axes
// at the swivels (cos_psi, sin_psi).
struct Lanes3 {
  Double2 x, y, z;
};

Lanes3 NeutralAt(const WristOnCircle& w, const InPlane& v, Double2 cos_psi,
                 Double2 sin_psi) {
  const Double2 t_x = v.n;
  const Double2 t_y = w.side * (cos_psi * v.out - sin_psi * v.down);
  const Double2 t_z = cos_psi * v.down + sin_psi * v.out;
  const glm::dmat3& m = w.neutral_T;
  return {m[0][0] * t_x + m[1][0] * t_y + m[2][0] * t_z,
          m[0][1] * t_x + m[1][1] * t_y + m[2][1] * t_z,
          m[0][2] * t_x + m[1][2] * t_y + m[2][2] * t_z};
}

// The same as a function of the swivel, l(ψ) = fixed + cos ψ·at_cos +
// sin ψ·at_sin, its coefficients found before ψ is: the final wrist angles
// then wait on the chosen ψ for two multiply-adds only.
struct LinearInSwivel {
  Lanes3 fixed, at_cos, at_sin;
};

LinearInSwivel NeutralInSwivel(const WristOnCircle& w, const InPlane& v) {
  const glm::dmat3& m = w.neutral_T;
  LinearInSwivel f;
  // t = (v.n, side (cos ψ v.out − sin ψ v.down), cos ψ v.down + sin ψ v.out)
  const Double2 out_y = w.side * v.out, down_y = -w.side * v.down;
  f.fixed = {m[0][0] * v.n, m[0][1] * v.n, m[0][2] * v.n};
  f.at_cos = {m[1][0] * out_y + m[2][0] * v.down,
              m[1][1] * out_y + m[2][1] * v.down,
              m[1][2] * out_y + m[2][2] * v.down};
  f.at_sin = {m[1][0] * down_y + m[2][0] * v.out,
              m[1][1] * down_y + m[2][1] * v.out,
              m[1][2] * down_y + m[2][2] * v.out};
  return f;
}

Lanes3 At(const LinearInSwivel& f, double cos_psi, double sin_psi) {
  return {f.fixed.x + cos_psi * f.at_cos.x + sin_psi * f.at_sin.x,
          f.fixed.y + cos_psi * f.at_cos.y + sin_psi * f.at_sin.y,
          f.fixed.z + cos_psi * f.at_cos.z + sin_psi * f.at_sin.z};
}

// Hand twist about its long axis (ComputeWristAngles: what is left of the
// hand relative to the neutral hand after the shortest swing S taking the
// long axis L onto l), from l and the back axis b seen from the neutral
// hand, as the (sin, cos) pair of an atan2. In the right-handed axes (L, B,
// L × B): S·B = (−l2, l1 + l3²/(1 + l1), −l2·l3/(1 + l1)), S·(L × B) =
// (−l3, −l2·l3/(1 + l1), l1 + l2²/(1 + l1)), and b = cos θ·S·B + sin θ·
// S·(L × B); both scaled by 1 + l1 here.
void TwistSinCos(double side, const Vec3& l, const Vec3& b, double* sin_t,
                 double* cos_t) {
  const double l3 = side * l.z;  // (the ulnar axis is side · L × B)
  const double b3 = side * b.z;
  const double k = 1 + l.x;
  *cos_t = k * (l.x * b.y - l.y * b.x) + l3 * (l3 * b.y - l.y * b3);
  *sin_t = k * (l.x * b3 - l3 * b.x) + l.y * (l.y * b3 - l3 * b.y);
}

// The angle between the bones [deg] and the self-collision swivel from how
// far the target lies across the shoulder's sagittal plane, in one pair.
// (atan2 of |cross| and dot for the bones: accurate also near straight.)
void FlexAndAcross(const ArmIkJob& job, const AnalyticRig& rig,
                   const Elbow& elbow, const SwivelCircle& circle,
                   double* flex_deg, double* across_swivel_deg) {
  const Vec3 u_x_v = rig.bones_cross.At(elbow.cos_beta, elbow.sin_beta);
  const double u_v = rig.bones_dot_fixed + rig.bones_dot_cos * elbow.cos_beta;
  const Vec3 inward = -circle.side * job.axes.right;  // −right: right arm
  const double across_sin =
      BranchFreeClamp(glm::dot(circle.n, inward), -1.0, 1.0);
  const double across_sin2 = across_sin * across_sin;
  // (from the squares: |u × v| ≥ 0 and √(1 − sin²) ≥ 0 need no root)
  Double2 deg;
  FastAtan2DegFromSquares(Double2{glm::dot(u_x_v, u_x_v), across_sin2},
                          Double2{u_v * u_v, 1 - across_sin2},
                          Double2{1, across_sin}, Double2{u_v, 1}, &deg);
  *flex_deg = deg[0];
  *across_swivel_deg = AcrossBodySwivelDeg(deg[1]);
}

// Step 4: the swivel from the wrist angles (sampled at both ends of the
// range, all four angles at once) and the across-the-body swivel.
double ChooseSwivel(const WristOnCircle& wrist, double across_swivel_deg) {
  const Lanes3 l = NeutralAt(wrist, wrist.h, kCosSampled, kSinSampled);
  const Double2 xx = l.x * l.x, xy2 = xx + l.y * l.y;
  // extension at min, max; ulnar deviation at min, max (atan2 of l.z and
  // |(l.x, l.y)|, from its square)
  const Double4 y = {l.y[0], l.y[1], l.z[0], l.z[1]};
  const Double4 x2 = {xx[0], xx[1], xy2[0], xy2[1]};
  Double4 deg;
  FastAtan2DegFromSquares(y * y, x2, y, Double4{l.x[0], l.x[1], 1, 1}, &deg);
  WristSamples samples;
  samples.ext_at_min = deg[0];
  samples.ext_at_max = deg[1];
  samples.ulnar_at_min = deg[2];
  samples.ulnar_at_max = deg[3];
  return ChooseSwivelDeg(WristSwivelDeg(samples), across_swivel_deg);
}

// cos and sin of ψ/2 (lane 0) and of ψ (lane 1) for a swivel ψ in
// [kMinSwivelDeg, kMaxSwivelDeg] [deg], within a few ulp of std::cos /
// std::sin: about the middle of the range, ψ/2 = centre + x with |x| < 19°
// (and ψ = 2 centre + 2x), the Taylor series of cos and sin to the 14th and
// 15th power (the next terms are below 6e-17 and 2e-18: half an ulp), by
// Estrin's scheme in x².
void SwivelCosSin(double swivel_deg, Double2* cos_out, Double2* sin_out) {
  const double x = swivel_deg * (kDegToRad / 2) - kCentreHalfSwivelRad;
  const Double2 X = {x, 2 * x};
  const Double2 z = X * X;
  const Double2 z2 = z * z;
  const Double2 z4 = z2 * z2;
  // cos X = Σ (−z)^k / (2k)!, sin X = X Σ (−z)^k / (2k + 1)!, k = 0 … 7
  const Double2 cos_X =
      ((1 - z * (1.0 / 2)) + z2 * (1.0 / 24 - z * (1.0 / 720))) +
      z4 * ((1.0 / 40320 - z * (1.0 / 3628800)) +
            z2 * (1.0 / 479001600 - z * (1.0 / 87178291200)));
  const Double2 sin_X =
      X * (((1 - z * (1.0 / 6)) + z2 * (1.0 / 120 - z * (1.0 / 5040))) +
           z4 * ((1.0 / 362880 - z * (1.0 / 39916800)) +
                 z2 * (1.0 / 6227020800 - z * (1.0 / 1307674368000))));
  *cos_out = kCosCentre * cos_X - kSinCentre * sin_X;
  *sin_out = kSinCentre * cos_X + kCosCentre * sin_X;
}

// The upper arm at ψ = 0: R0 takes the arm triangle of U onto the arm plane
// (x = n: the wrist on the line toward the target, z = d0, y = d0 × n).
glm::dmat3 UpperArmAtZero(const Elbow& elbow, const SwivelCircle& circle) {
  const glm::dmat3 plane_W(circle.n, circle.side * circle.out, circle.down);
  const glm::dmat3 triangle_U(elbow.x_U, elbow.y_U, elbow.z_U);
  return plane_W * glm::transpose(triangle_U);
}

// Steps 1 + 3 + swivel, and the result: the pose at ψ (the upper arm turned
// from R0 about m = −side · n), positions and angles as FinishArmIkResult
// has them.
void FillResult(const ArmIkJob& job, const AnalyticRig& rig, const Elbow& elbow,
                const SwivelCircle& circle, const glm::dmat3& hand_W,
                const WristOnCircle& wrist, const LinearInSwivel& hand_axes,
                double swivel_deg, ArmIkResult* result) {
  Double2 cos_swivel, sin_swivel;  // of ψ/2, of ψ
  SwivelCosSin(swivel_deg, &cos_swivel, &sin_swivel);
  const double ch = cos_swivel[0], sh = sin_swivel[0];
  const Vec3 m = (-circle.side * sh) * circle.n;
  ArmPose& pose = result->pose;
  // R0 and the hand (the rotation taking the rig's hand axes onto the
  // desired ones) in one pair
  Quat upper_at_zero;
  QuatsFromFrames(UpperArmAtZero(elbow, circle), hand_W * rig.hand_frame_T,
                  &upper_at_zero, &pose.R_WH);
  pose.R_WU = Quat(ch, m.x, m.y, m.z) * upper_at_zero;
  pose.R_WF =
      pose.R_WU * (elbow.turn_c * rig.fore_c + elbow.turn_s * rig.fore_s);
  // positions (ArmForward); the wrist lies on the line toward the target
  result->p_WE =
      job.p_WS + pose.R_WU * (job.rig.upper_len * job.rig.upper_dir_U);
  result->p_WW = job.p_WS + elbow.reach * circle.n;
  const Vec3 miss = result->p_WW - job.p_WT;
  result->reached =
      glm::dot(miss, miss) <= kReachedTolerance * kReachedTolerance;
  result->status = IkStatus::kOk;
  result->swivel_deg = swivel_deg;
  // final wrist angles (ComputeWristAngles) at the chosen swivel: the long
  // axis in lane 0, the back-of-hand axis in lane 1
  const double cos_psi = cos_swivel[1], sin_psi = sin_swivel[1];
  const Lanes3 hb = At(hand_axes, cos_psi, sin_psi);
  const Vec3 l(hb.x[0], hb.y[0], hb.z[0]);
  const Vec3 b(hb.x[1], hb.y[1], hb.z[1]);
  double sin_t, cos_t;
  TwistSinCos(wrist.side, l, b, &sin_t, &cos_t);
  // extension, ulnar deviation, twist
  const Double4 y = {l.y, l.z, sin_t, 0};
  const Double4 x2 = {l.x * l.x, l.x * l.x + l.y * l.y, cos_t * cos_t, 1};
  Double4 deg;
  FastAtan2DegFromSquares(y * y, x2, y, Double4{l.x, 1, cos_t, 1}, &deg);
  result->wrist_ext_deg = deg[0];
  result->wrist_ulnar_deg = deg[1];
  result->wrist_twist_deg = deg[2];
}

}  // namespace

// Compiled three times, chosen when the program loads: for x86-64-v4
// (AVX-512: twice the vector registers, so about half the spills), for
// FMA (with AVX: a Double4 in one register, a·b + c in one rounding) and
// for the baseline instruction set. The FMA builds agree with the baseline
// to a few ulp (and gave the same bits as each other over objik_bench's
// targets); a given build on a given CPU kind always gives the same bits
// (as glibc's libm, which also picks FMA variants at load time). All run
// under valgrind, which hides AVX-512 and so runs the FMA build (checked
// with callgrind over objik_bench's BM_ArmIk).
__attribute__((target_clones("arch=x86-64-v4", "fma", "default"), flatten))
ArmIkResult
SolveAnalytic(const ArmIkJob& job) {
  ArmIkResult result;
  const AnalyticRig& rig = AnalyticRigOf(job.rig);
  if (!(rig.ok & ValidArmIkJobExceptRig(job))) return result;  // invalid
  const Vec3 p_ST = job.p_WT - job.p_WS;
  const double c2 = glm::dot(p_ST, p_ST);  // > 0 (validated)
  // step 2: elbow flexion and the arm triangle
  double reach2, side2, down2;
  Elbow elbow = SolveElbow(rig, c2, &reach2, &side2);
  if (!elbow.ok) return result;  // kInvalidInput
  // steps 1 + 3: the swivel circle (ψ = 0 is where the thesis's steps end)
  SwivelCircle circle = MakeSwivelCircle(job, p_ST, c2, &down2);
  // step 4: the swivel, then the pose; the hand lies on the contact frame
  const glm::dmat3 hand_W = HandFrame(job);
  const InPlane hand_unscaled = HandOnCircleUnscaled(circle, hand_W);
  UnitFrames(reach2, side2, c2, down2, &elbow, &circle);
  const WristOnCircle wrist =
      MakeWristOnCircle(rig, elbow, circle, hand_unscaled);
  double across_swivel_deg;
  FlexAndAcross(job, rig, elbow, circle, &result.elbow_flex_deg,
                &across_swivel_deg);
  const LinearInSwivel hand_axes = NeutralInSwivel(wrist, wrist.hb);
  // the job's swivel when it gives one (NaN compares unequal)
  const double rule_deg = ChooseSwivel(wrist, across_swivel_deg);
  const double swivel_deg =
      job.swivel_deg == job.swivel_deg ? job.swivel_deg : rule_deg;
  FillResult(job, rig, elbow, circle, hand_W, wrist, hand_axes, swivel_deg,
             &result);
  result.rule_swivel_deg = rule_deg;
  return result;
}

}  // namespace objik::ik::internal
