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
#include <cmath>
#include <glm/gtc/quaternion.hpp>
#include <glm/mat3x3.hpp>

#include "arm_ik_solvers.h"
#include "fast_atan2.h"
#include "swivel.h"

namespace objik::ik::internal {
namespace {

constexpr double kDegToRad = M_PI / 180.0;
constexpr double kRadToDeg = 180.0 / M_PI;
// Human elbow: a 1-DOF hinge from straight to 150° flexion (SPEC §6 step 5).
constexpr double kMaxElbowFlexDeg = 150;
const double kCosMaxElbowFlex = std::cos(kMaxElbowFlexDeg * kDegToRad);
// Below this |d0| (the sine of n's angle to the vertical) d0 falls back to
// its limit for a target nudged forward.
constexpr double kVerticalSine = 1e-9;
// A hinge whose axis (nearly) lies along a bone cannot bend the arm.
constexpr double kDegenerate = 1e-9;
// `reached`: the wrist within this of the target (FinishArmIkResult) [m].
constexpr double kReachedTolerance = 1e-9;

// cos / sin of the two swivels the wrist angles are sampled at
const double kCosMin = std::cos(kMinSwivelDeg * kDegToRad);
const double kSinMin = std::sin(kMinSwivelDeg * kDegToRad);
const double kCosMax = std::cos(kMaxSwivelDeg * kDegToRad);
const double kSinMax = std::sin(kMaxSwivelDeg * kDegToRad);
// the middle of the swivel range, about which HalfSwivelCosSin expands
constexpr double kCentreHalfSwivelRad =
    (kMinSwivelDeg + kMaxSwivelDeg) / 4 * kDegToRad;
const double kCosCentreHalf = std::cos(kCentreHalfSwivelRad);
const double kSinCentreHalf = std::sin(kCentreHalfSwivelRad);

// The rig's hinge seen from U (depends on the rig only). With β the flexion
// from straight, the forearm direction is v = v_axial + cos β·v1 + sin β·v2
// and u·v = k + r·cos β (u the upper-arm direction).
struct Hinge {
  Vec3 e{0.0};        // hinge axis, U
  Vec3 v_axial{0.0};  // the part of v along e (it does not turn)
  Vec3 v1{0.0};       // the rest of v when straight (β = 0)
  Vec3 v2{0.0};       // e × v1
  double k = 0;
  double r = 0;  // < kDegenerate: the hinge cannot bend the arm
  // cos β = c² · beta_scale − beta_offset (law of cosines)
  double beta_scale = 0, beta_offset = 0;
  // cos, sin of half the hinge turn from the rest place to straight
  double half_c = 1, half_s = 0;
};

// Turning the forearm by φ about the hinge from its rest place gives
// u·v = k + A·cos φ + B·sin φ = k + r·cos β, β = φ − φ0, φ0 = atan2(B, A).
Hinge MakeHinge(const ArmRig& rig) {
  const Vec3& u = rig.upper_dir_U;
  Hinge h;
  h.e = rig.R_UF_rest * rig.elbow_axis_F;
  const Vec3 v_rest = rig.R_UF_rest * rig.fore_dir_F;
  const double e_v = glm::dot(v_rest, h.e);
  h.v_axial = e_v * h.e;
  const Vec3 v_perp = v_rest - h.v_axial;
  const Vec3 e_x_v = glm::cross(h.e, v_rest);
  h.k = glm::dot(u, h.e) * e_v;
  const double A = glm::dot(u, v_rest) - h.k;
  const double B = glm::dot(u, e_x_v);
  h.r = std::sqrt(A * A + B * B);
  if (h.r < kDegenerate) return h;
  const double cos_phi0 = A / h.r;
  const double sin_phi0 = B / h.r;
  h.v1 = cos_phi0 * v_perp + sin_phi0 * e_x_v;
  h.v2 = cos_phi0 * e_x_v - sin_phi0 * v_perp;
  const double a = rig.upper_len;
  const double b = rig.fore_len;
  // cos β = ((c² − a² − b²) / (2ab) − k) / r
  h.beta_scale = 1 / (2 * a * b * h.r);
  h.beta_offset = (a * a + b * b + 2 * a * b * h.k) * h.beta_scale;
  const double norm = 1 / std::sqrt(2 * (1 + cos_phi0));  // cos φ0 > −1
  h.half_c = (1 + cos_phi0) * norm;
  h.half_s = sin_phi0 * norm;
  return h;
}

// Step 2: the elbow, and the arm triangle it makes in the upper-arm frame.
struct Elbow {
  bool ok = false;        // false: the rig's hinge cannot bend the arm
  Quat R_UF{1, 0, 0, 0};  // forearm in the upper-arm frame
  // the arm triangle as an orthonormal frame in U: x = shoulder → wrist,
  // y = the elbow axis made ⟂ x, z = x × y (the side the elbow is on)
  Vec3 x_U{0.0}, y_U{0.0}, z_U{0.0};
  double reach = 0;     // |shoulder → wrist| [m]
  double flex_deg = 0;  // the angle between the bones (FinishArmIkResult)
};

// Elbow by the law of cosines (SPEC §6 step 2), in cosines and sines of
// half angles only: the hinge quaternion needs half the turn, and
// sin β = 2 sin(β/2) cos(β/2).
Elbow SolveElbow(const ArmRig& rig, const Hinge& hinge, double c2) {
  Elbow elbow;
  if (hinge.r < kDegenerate) return elbow;
  // unreachable: stretched (β = 0); too close: folded to the limit
  const double cos_beta = BranchFreeClamp(
      c2 * hinge.beta_scale - hinge.beta_offset, kCosMaxElbowFlex, 1.0);
  const double half_c = std::sqrt(0.5 + 0.5 * cos_beta);
  const double half_s = std::sqrt(0.5 - 0.5 * cos_beta);
  const double sin_beta = 2 * half_c * half_s;
  const Vec3 v = hinge.v_axial + cos_beta * hinge.v1 + sin_beta * hinge.v2;
  const Vec3& u = rig.upper_dir_U;
  const Vec3 p_UW = rig.upper_len * u + rig.fore_len * v;
  // the hinge turn φ = φ0 + β from the rest place, as a quaternion
  const double turn_c = hinge.half_c * half_c - hinge.half_s * half_s;
  const double turn_s = hinge.half_s * half_c + hinge.half_c * half_s;
  const Vec3 axis = turn_s * rig.elbow_axis_F;
  elbow.R_UF = rig.R_UF_rest * Quat(turn_c, axis.x, axis.y, axis.z);
  // the triangle: x along the wrist, z = x × e made unit (⟂ x and e)
  const double reach2 = glm::dot(p_UW, p_UW);
  const Vec3 side = glm::cross(p_UW, hinge.e);
  const double side2 = glm::dot(side, side);
  // e within kDegenerate of x: |x × e| = |side| / reach
  if (!(side2 >= kDegenerate * kDegenerate * reach2)) return elbow;
  elbow.reach = std::sqrt(reach2);
  elbow.x_U = p_UW * (1 / elbow.reach);
  elbow.z_U = side * (1 / std::sqrt(side2));
  elbow.y_U = glm::cross(elbow.z_U, elbow.x_U);
  // (atan2 of |cross| and dot: accurate also near straight)
  const Vec3 u_x_v = glm::cross(u, v);
  elbow.flex_deg =
      FastAtan2(std::sqrt(glm::dot(u_x_v, u_x_v)), glm::dot(u, v)) * kRadToDeg;
  elbow.ok = true;
  return elbow;
}

// Step 4 geometry: the swivel circle of the elbow about n.
struct SwivelCircle {
  Vec3 n{0.0};      // shoulder → target, unit
  Vec3 down{0.0};   // elbow direction at ψ = 0 (d0), unit, ⟂ n
  Vec3 out{0.0};    // elbow direction at ψ = 90°, unit, ⟂ n and down
  double side = 1;  // +1 right arm, −1 left: down × n = side · out
};

// The elbow's circle about n: ψ = 0 below the line, ψ = 90° outward. From
// p_ST = c·n and c² directly: (up · p_ST) p_ST − c² up = c² (−up made ⟂ n).
SwivelCircle MakeSwivelCircle(const ArmIkJob& job, const Vec3& p_ST,
                              double c2) {
  SwivelCircle circle;
  circle.n = p_ST * (1 / std::sqrt(c2));
  const Vec3& up = job.axes.up;
  Vec3 down = glm::dot(up, p_ST) * p_ST - c2 * up;
  double down2 = glm::dot(down, down);
  if (down2 < kVerticalSine * kVerticalSine * c2 * c2) {
    // straight above or below: the limit for a target nudged forward
    down = glm::dot(up, circle.n) * job.axes.forward;
    down -= glm::dot(down, circle.n) * circle.n;
    down2 = glm::dot(down, down);
  }
  circle.down = down * (1 / std::sqrt(down2));
  circle.side = job.arm == Arm::kLeft ? -1.0 : 1.0;
  // about −n for the right arm, +n for the left
  circle.out = circle.side * glm::cross(circle.down, circle.n);
  return circle;
}

// The wrist angles as the arm swivels. A world vector w seen in the arm
// plane at ψ is (w·n, side·(cos ψ·w_out − sin ψ·w_down), cos ψ·w_down +
// sin ψ·w_out), and the neutral hand's axes are fixed in the arm-triangle
// frame; so the desired hand axes seen from the neutral hand are a 3 × 3
// product away at any ψ.
struct InPlane {
  double n = 0, down = 0, out = 0;  // w · n, w · down, w · out
};

struct WristOnCircle {
  InPlane h;                  // the desired hand long axis (unit)
  InPlane b;                  // the desired back-of-hand axis (unit, ⟂ h)
  double side = 1;            // as SwivelCircle::side
  glm::dmat3 neutral_T{1.0};  // rows: neutral long, back, ulnar axis in the
                              // triangle frame (as in ComputeWristAngles)
};

InPlane SeenInPlane(const SwivelCircle& circle, const Vec3& w) {
  return {glm::dot(w, circle.n), glm::dot(w, circle.down),
          glm::dot(w, circle.out)};
}

WristOnCircle MakeWristOnCircle(const ArmIkJob& job, const Elbow& elbow,
                                const SwivelCircle& circle, const Quat& R_UH,
                                const glm::dmat3& hand_W) {
  const ArmRig& rig = job.rig;
  WristOnCircle w;
  w.h = SeenInPlane(circle, hand_W[0]);
  w.b = SeenInPlane(circle, hand_W[1]);
  w.side = circle.side;
  // the neutral hand R_WF · R_FH_rest, seen from the arm triangle
  const Vec3 long_U = R_UH * rig.hand_long_H;
  const Vec3 back_U = R_UH * rig.hand_back_H;
  const Vec3 ulnar_U = circle.side * glm::cross(long_U, back_U);
  const glm::dmat3 triangle_U(elbow.x_U, elbow.y_U, elbow.z_U);
  w.neutral_T = glm::transpose(glm::transpose(triangle_U) *
                               glm::dmat3(long_U, back_U, ulnar_U));
  return w;
}

// A desired hand axis along the neutral long, back, ulnar axes at ψ.
Vec3 NeutralAt(const WristOnCircle& w, const InPlane& v, double cos_psi,
               double sin_psi) {
  const Vec3 v_T(v.n, w.side * (cos_psi * v.out - sin_psi * v.down),
                 cos_psi * v.down + sin_psi * v.out);
  return w.neutral_T * v_T;
}

// Wrist extension and ulnar deviation [deg] from the hand long axis l seen
// from the neutral hand (the formulas of ComputeWristAngles).
void WristAngles(const Vec3& l, double* ext, double* ulnar) {
  *ext = FastAtan2(l.y, l.x) * kRadToDeg;
  *ulnar = FastAtan2(l.z, std::sqrt(l.x * l.x + l.y * l.y)) * kRadToDeg;
}

// Hand twist about its long axis [deg] (ComputeWristAngles: what is left of
// the hand relative to the neutral hand after the shortest swing S taking
// the long axis L onto l), from l and the back axis b seen from the neutral
// hand. In the right-handed axes (L, B, L × B): S·B = (−l2, l1 + l3²/(1 +
// l1), −l2·l3/(1 + l1)), S·(L × B) = (−l3, −l2·l3/(1 + l1), l1 + l2²/(1 +
// l1)), and b = cos θ·S·B + sin θ·S·(L × B); both scaled by 1 + l1 here.
double TwistDeg(double side, const Vec3& l, const Vec3& b) {
  const double l3 = side * l.z;  // (the ulnar axis is side · L × B)
  const double b3 = side * b.z;
  const double k = 1 + l.x;
  const double cos_t = k * (l.x * b.y - l.y * b.x) + l3 * (l3 * b.y - l.y * b3);
  const double sin_t = k * (l.x * b3 - l3 * b.x) + l.y * (l.y * b3 - l3 * b.y);
  return FastAtan2(sin_t, cos_t) * kRadToDeg;
}

// The self-collision swivel from how far the target lies across the
// shoulder's sagittal plane.
double AcrossSwivel(const ArmIkJob& job, const SwivelCircle& circle) {
  const Vec3 inward = -circle.side * job.axes.right;  // −right: right arm
  const double across_sin =
      BranchFreeClamp(glm::dot(circle.n, inward), -1.0, 1.0);
  const double across_deg =
      FastAtan2(across_sin, std::sqrt(1 - across_sin * across_sin)) * kRadToDeg;
  return AcrossBodySwivelDeg(across_deg);
}

// Step 4: the swivel from the wrist angles and the across-the-body measure.
// Far enough across the body the elbow goes to the top of its range
// whatever the wrist says, and the wrist samples are skipped.
double ChooseSwivel(const ArmIkJob& job, const SwivelCircle& circle,
                    const WristOnCircle& wrist) {
  const double across_swivel_deg = AcrossSwivel(job, circle);
  if (across_swivel_deg >= kMaxSwivelDeg) return kMaxSwivelDeg;
  WristSamples samples;
  WristAngles(NeutralAt(wrist, wrist.h, kCosMin, kSinMin), &samples.ext_at_min,
              &samples.ulnar_at_min);
  WristAngles(NeutralAt(wrist, wrist.h, kCosMax, kSinMax), &samples.ext_at_max,
              &samples.ulnar_at_max);
  return ChooseSwivelDeg(WristSwivelDeg(samples), across_swivel_deg);
}

// An orthonormal frame from a unit axis and a second one within 1e-6 of ⟂
// it (Validate): the first exactly, the second made ⟂ it first.
glm::dmat3 Frame(const Vec3& a, const Vec3& b) {
  const Vec3 x = a * (1 / std::sqrt(glm::dot(a, a)));
  const Vec3 y_raw = b - glm::dot(x, b) * x;
  const Vec3 y = y_raw * (1 / std::sqrt(glm::dot(y_raw, y_raw)));
  return glm::dmat3(x, y, glm::cross(x, y));
}

// cos and sin of ψ/2 for a swivel ψ in [kMinSwivelDeg, kMaxSwivelDeg] [deg],
// within a few ulp of std::cos / std::sin: about the middle of the range,
// ψ/2 = centre + x with |x| < 19°, the Taylor series of cos x and sin x to
// x^12 and x^13 (the next terms are below 1e-17), by Estrin's scheme in x².
void HalfSwivelCosSin(double swivel_deg, double* cos_half, double* sin_half) {
  const double x = swivel_deg * (kDegToRad / 2) - kCentreHalfSwivelRad;
  const double z = x * x;
  const double z2 = z * z;
  const double z4 = z2 * z2;
  // cos x = Σ (−z)^k / (2k)!, sin x = x Σ (−z)^k / (2k + 1)!, k = 0 … 6
  const double cos_x =
      ((1 - z * (1.0 / 2)) + z2 * (1.0 / 24 - z * (1.0 / 720))) +
      z4 * ((1.0 / 40320 - z * (1.0 / 3628800)) + z2 * (1.0 / 479001600));
  const double sin_x =
      x *
      (((1 - z * (1.0 / 6)) + z2 * (1.0 / 120 - z * (1.0 / 5040))) +
       z4 * ((1.0 / 362880 - z * (1.0 / 39916800)) + z2 * (1.0 / 6227020800)));
  *cos_half = kCosCentreHalf * cos_x - kSinCentreHalf * sin_x;
  *sin_half = kSinCentreHalf * cos_x + kCosCentreHalf * sin_x;
}

// The upper arm as a linear form in (cos ψ/2, sin ψ/2): with q_m = (cos ψ/2,
// sin ψ/2 · m) the turn about m, q_WU = q_m ⊗ q0 = cos ψ/2 · q0 + sin ψ/2 ·
// (0, m) ⊗ q0. R0 takes the arm triangle of U onto the arm plane at ψ = 0
// (x = n: the wrist on the line toward the target, z = d0, y = d0 × n).
struct UpperArmForm {
  Quat q0{1, 0, 0, 0};    // the upper arm at ψ = 0
  Quat m_q0{0, 0, 0, 0};  // (0, m) ⊗ q0
};

UpperArmForm MakeUpperArmForm(const Elbow& elbow, const SwivelCircle& circle) {
  const glm::dmat3 plane_W(circle.n, circle.side * circle.out, circle.down);
  const glm::dmat3 triangle_U(elbow.x_U, elbow.y_U, elbow.z_U);
  UpperArmForm f;
  f.q0 = glm::quat_cast(plane_W * glm::transpose(triangle_U));
  const Vec3 m = -circle.side * circle.n;
  f.m_q0 = Quat(0, m.x, m.y, m.z) * f.q0;
  return f;
}

// Steps 1 + 3 + swivel, and the result: the pose at ψ, positions and angles
// as FinishArmIkResult has them.
void FillResult(const ArmIkJob& job, const Elbow& elbow,
                const SwivelCircle& circle, const WristOnCircle& wrist,
                const UpperArmForm& upper, double swivel_deg,
                ArmIkResult* result) {
  double ch, sh;
  HalfSwivelCosSin(swivel_deg, &ch, &sh);
  ArmPose& pose = result->pose;
  pose.R_WU = ch * upper.q0 + sh * upper.m_q0;
  pose.R_WF = pose.R_WU * elbow.R_UF;
  // positions (ArmForward); the wrist lies on the line toward the target
  result->p_WE =
      job.p_WS + pose.R_WU * (job.rig.upper_len * job.rig.upper_dir_U);
  result->p_WW = job.p_WS + elbow.reach * circle.n;
  const Vec3 miss = result->p_WW - job.p_WT;
  result->reached =
      glm::dot(miss, miss) <= kReachedTolerance * kReachedTolerance;
  result->status = IkStatus::kOk;
  result->swivel_deg = swivel_deg;
  result->elbow_flex_deg = elbow.flex_deg;
  // final wrist angles (ComputeWristAngles) at the chosen swivel
  const double cos_psi = (ch - sh) * (ch + sh);
  const double sin_psi = 2 * ch * sh;
  const Vec3 l = NeutralAt(wrist, wrist.h, cos_psi, sin_psi);
  const Vec3 b = NeutralAt(wrist, wrist.b, cos_psi, sin_psi);
  WristAngles(l, &result->wrist_ext_deg, &result->wrist_ulnar_deg);
  result->wrist_twist_deg = TwistDeg(wrist.side, l, b);
}

}  // namespace

ArmIkResult SolveAnalytic(const ArmIkJob& job) {
  ArmIkResult result;
  const Vec3 p_ST = job.p_WT - job.p_WS;
  const double c2 = glm::dot(p_ST, p_ST);  // > 0 (Validate)
  // step 2: elbow flexion and the arm triangle
  const Elbow elbow = SolveElbow(job.rig, MakeHinge(job.rig), c2);
  if (!elbow.ok) return result;  // kInvalidInput
  // steps 1 + 3: the swivel circle (ψ = 0 is where the thesis's steps end)
  const SwivelCircle circle = MakeSwivelCircle(job, p_ST, c2);
  // step 4: the swivel, then the pose; the hand lies on the contact frame
  // (the rotation taking the rig's hand axes onto the desired ones)
  const glm::dmat3 hand_W = Frame(job.hand_long_W, job.hand_back_W);
  const glm::dmat3 hand_H = Frame(job.rig.hand_long_H, job.rig.hand_back_H);
  result.pose.R_WH = glm::quat_cast(hand_W * glm::transpose(hand_H));
  const Quat R_UH = elbow.R_UF * job.rig.R_FH_rest;
  const WristOnCircle wrist =
      MakeWristOnCircle(job, elbow, circle, R_UH, hand_W);
  const double swivel_deg = ChooseSwivel(job, circle, wrist);
  FillResult(job, elbow, circle, wrist, MakeUpperArmForm(elbow, circle),
             swivel_deg, &result);
  return result;
}

}  // namespace objik::ik::internal
