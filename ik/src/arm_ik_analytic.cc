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
//    outward, away from the body: about −n for the right arm and about +n for
//    the left (mirror). For a target straight ahead, ψ = 90° puts the elbow
//    out to the side at shoulder height.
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
// plane through n — i.e. the arm plane through n and d0. UpperArmAtSwivel
// builds exactly that rotation from two frames (the arm triangle in U and the
// swivelled arm plane in world), which also holds for a hinge that is not
// exactly ⟂ the bones and needs no intermediate angles.
#include <algorithm>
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

// cos / sin of the two swivels the wrist angles are sampled at
const double kCosMin = std::cos(kMinSwivelDeg * kDegToRad);
const double kSinMin = std::sin(kMinSwivelDeg * kDegToRad);
const double kCosMax = std::cos(kMaxSwivelDeg * kDegToRad);
const double kSinMax = std::sin(kMaxSwivelDeg * kDegToRad);

// Step 2: the elbow, and the arm triangle it makes in the upper-arm frame.
struct Elbow {
  bool ok = false;        // false: the rig's hinge cannot bend the arm
  Quat R_UF{1, 0, 0, 0};  // forearm in the upper-arm frame
  // the arm triangle as an orthonormal frame in U: x = shoulder → wrist,
  // y = the elbow axis made ⟂ x, z = x × y (the side the elbow is on)
  Vec3 x_U{0.0}, y_U{0.0}, z_U{0.0};
};

// Step 4 geometry: the swivel circle of the elbow about n.
struct SwivelCircle {
  Vec3 n{0.0};     // shoulder → target, unit
  Vec3 down{0.0};  // elbow direction at ψ = 0 (d0), unit, ⟂ n
  Vec3 out{0.0};   // elbow direction at ψ = 90°, unit, ⟂ n and down
};

// Elbow by the law of cosines (SPEC §6 step 2). With u the upper-arm and
// v the forearm direction in U, c² = a² + b² + 2ab·u·v. Turning the forearm
// by φ about the hinge from its rest place gives u·v = k + A·cos φ + B·sin φ
// = k + r·cos β, β = φ − atan2(B, A) the flexion from straight (for a hinge
// ⟂ the bones: k = 0, r = 1, β = θ and cos β = −cos γ, γ the triangle's
// elbow angle). Solved in cosines and sines only, no angle.
Elbow SolveElbow(const ArmRig& rig, double c) {
  const double a = rig.upper_len;
  const double b = rig.fore_len;
  const Vec3& u = rig.upper_dir_U;
  const Vec3 e = rig.R_UF_rest * rig.elbow_axis_F;
  const Vec3 v_rest = rig.R_UF_rest * rig.fore_dir_F;
  const double k = glm::dot(u, e) * glm::dot(v_rest, e);
  const double A = glm::dot(u, v_rest) - k;
  const Vec3 e_x_v = glm::cross(e, v_rest);
  const double B = glm::dot(u, e_x_v);
  const double r = std::sqrt(A * A + B * B);
  Elbow elbow;
  if (r < kDegenerate) return elbow;
  // unreachable: stretched (β = 0); too close: folded to the limit
  const double cos_beta = std::clamp(
      ((c * c - a * a - b * b) / (2 * a * b) - k) / r, kCosMaxElbowFlex, 1.0);
  const double sin_beta = std::sqrt(std::max(0.0, 1 - cos_beta * cos_beta));
  // the hinge turn φ from the rest place, as a quaternion from (cos, sin)
  const double cos_phi = (A * cos_beta - B * sin_beta) / r;
  const double sin_phi = (B * cos_beta + A * sin_beta) / r;
  const double norm = 1 / std::sqrt(2 * (1 + cos_phi));  // cos φ > −1
  const Vec3 half = sin_phi * norm * rig.elbow_axis_F;
  const Quat hinge((1 + cos_phi) * norm, half.x, half.y, half.z);
  elbow.R_UF = rig.R_UF_rest * hinge;
  // the forearm direction v_rest turned by φ about e (Rodrigues)
  const Vec3 v = cos_phi * v_rest + sin_phi * e_x_v +
                 ((1 - cos_phi) * glm::dot(e, v_rest)) * e;
  const Vec3 p_UW = a * u + b * v;
  elbow.x_U = glm::normalize(p_UW);
  const Vec3 y = e - glm::dot(e, elbow.x_U) * elbow.x_U;
  const double y_len = glm::length(y);
  if (y_len < kDegenerate) return elbow;
  elbow.y_U = y / y_len;
  elbow.z_U = glm::cross(elbow.x_U, elbow.y_U);
  elbow.ok = true;
  return elbow;
}

// The elbow's circle about n: ψ = 0 below the line, ψ = 90° outward.
SwivelCircle MakeSwivelCircle(const ArmIkJob& job, const Vec3& n) {
  SwivelCircle circle;
  circle.n = n;
  const Vec3& up = job.axes.up;
  const double up_n = glm::dot(up, n);
  Vec3 down = up_n * n - up;  // −up made ⟂ n
  double down_len = glm::length(down);
  if (down_len < kVerticalSine) {
    // straight above or below: the limit for a target nudged forward
    down = up_n * job.axes.forward;
    down -= glm::dot(down, n) * n;
    down_len = glm::length(down);
  }
  circle.down = down / down_len;
  const Vec3 axis = job.arm == Arm::kLeft ? n : -n;
  circle.out = glm::cross(axis, circle.down);
  return circle;
}

// Steps 1 + 3 + swivel: the upper arm that takes the arm triangle of U onto
// the world arm plane at ψ (x = n: wrist on the line toward the target,
// z = the elbow's side on the swivel circle, y = z × x the elbow axis).
Quat UpperArmAtSwivel(const Elbow& elbow, const SwivelCircle& circle,
                      double swivel_deg) {
  const double psi = swivel_deg * kDegToRad;
  const Vec3 z = std::cos(psi) * circle.down + std::sin(psi) * circle.out;
  const glm::dmat3 plane_W(circle.n, glm::cross(z, circle.n), z);
  const glm::dmat3 triangle_U(elbow.x_U, elbow.y_U, elbow.z_U);
  return glm::quat_cast(plane_W * glm::transpose(triangle_U));
}

// The wrist angles as the arm swivels, from a few numbers fixed per solve:
// the desired hand long axis h seen in the arm plane is linear in (cos ψ,
// sin ψ), and the neutral hand's axes are fixed in the arm-triangle frame.
struct WristOnCircle {
  double h_x = 0;                   // h · n
  double h_y_cos = 0, h_y_sin = 0;  // h · y(ψ) = h_y_cos cos ψ + h_y_sin sin ψ
  double h_z_cos = 0, h_z_sin = 0;  // h · z(ψ), likewise
  glm::dmat3 neutral_T{1.0};  // rows: neutral long, back, ulnar axis in the
                              // triangle frame (as in ComputeWristAngles)
};

WristOnCircle MakeWristOnCircle(const ArmIkJob& job, const Elbow& elbow,
                                const SwivelCircle& circle) {
  const ArmRig& rig = job.rig;
  const Vec3& h = job.hand_long_W;
  WristOnCircle w;
  w.h_x = glm::dot(h, circle.n);
  w.h_y_cos = glm::dot(h, glm::cross(circle.down, circle.n));
  w.h_y_sin = glm::dot(h, glm::cross(circle.out, circle.n));
  w.h_z_cos = glm::dot(h, circle.down);
  w.h_z_sin = glm::dot(h, circle.out);
  // the neutral hand R_WF · R_FH_rest, seen from the arm triangle
  const Quat R_UH = elbow.R_UF * rig.R_FH_rest;
  const double side = job.arm == Arm::kLeft ? -1.0 : 1.0;
  const Vec3 ulnar_H = side * glm::cross(rig.hand_long_H, rig.hand_back_H);
  const glm::dmat3 triangle_U(elbow.x_U, elbow.y_U, elbow.z_U);
  w.neutral_T =
      glm::transpose(glm::transpose(triangle_U) *
                     glm::dmat3(R_UH * rig.hand_long_H, R_UH * rig.hand_back_H,
                                R_UH * ulnar_H));
  return w;
}

// Wrist extension and ulnar deviation [deg] at one swivel (the formulas of
// ComputeWristAngles).
void WristAt(const WristOnCircle& w, double cos_psi, double sin_psi,
             double* ext, double* ulnar) {
  const Vec3 h_T(w.h_x, w.h_y_cos * cos_psi + w.h_y_sin * sin_psi,
                 w.h_z_cos * cos_psi + w.h_z_sin * sin_psi);
  const Vec3 l = w.neutral_T * h_T;  // along neutral long, back, ulnar
  *ext = FastAtan2(l.y, l.x) * kRadToDeg;
  *ulnar = FastAtan2(l.z, std::sqrt(l.x * l.x + l.y * l.y)) * kRadToDeg;
}

// Step 4: the swivel from the wrist angles and the across-the-body measure.
double ChooseSwivel(const ArmIkJob& job, const Elbow& elbow,
                    const SwivelCircle& circle) {
  const WristOnCircle wrist = MakeWristOnCircle(job, elbow, circle);
  WristSamples samples;
  WristAt(wrist, kCosMin, kSinMin, &samples.ext_at_min, &samples.ulnar_at_min);
  WristAt(wrist, kCosMax, kSinMax, &samples.ext_at_max, &samples.ulnar_at_max);
  // how far the target lies across the shoulder's sagittal plane
  const Vec3 inward = job.arm == Arm::kLeft ? job.axes.right : -job.axes.right;
  const double across_sin = std::clamp(glm::dot(circle.n, inward), -1.0, 1.0);
  const double across_deg =
      FastAtan2(across_sin, std::sqrt(1 - across_sin * across_sin)) * kRadToDeg;
  return ChooseSwivelDeg(WristSwivelDeg(samples),
                         AcrossBodySwivelDeg(across_deg));
}

// The hand on the contact frame: the rotation taking (hand_long_H,
// hand_back_H) onto (hand_long_W, hand_back_W) — the long axes exactly, the
// back axes made ⟂ them first (they are within 1e-6 of it, Validate).
Quat HandOnContactFrame(const ArmIkJob& job) {
  const auto frame = [](const Vec3& a, const Vec3& b) {
    const Vec3 x = a / glm::length(a);
    const Vec3 y_raw = b - glm::dot(x, b) * x;
    const Vec3 y = y_raw / glm::length(y_raw);
    return glm::dmat3(x, y, glm::cross(x, y));
  };
  const glm::dmat3 hand_H = frame(job.rig.hand_long_H, job.rig.hand_back_H);
  const glm::dmat3 hand_W = frame(job.hand_long_W, job.hand_back_W);
  return glm::quat_cast(hand_W * glm::transpose(hand_H));
}

}  // namespace

ArmIkResult SolveAnalytic(const ArmIkJob& job) {
  ArmIkResult result;
  const Vec3 p_ST = job.p_WT - job.p_WS;
  const double c = glm::length(p_ST);  // > 0 (Validate)
  // step 2: elbow flexion and the arm triangle
  const Elbow elbow = SolveElbow(job.rig, c);
  if (!elbow.ok) return result;  // kInvalidInput
  // steps 1 + 3: the swivel circle (ψ = 0 is where the thesis's steps end)
  const SwivelCircle circle = MakeSwivelCircle(job, p_ST / c);
  // step 4: the swivel, then the pose; the hand lies on the contact frame
  const double swivel_deg = ChooseSwivel(job, elbow, circle);
  ArmPose pose;
  pose.R_WU = UpperArmAtSwivel(elbow, circle, swivel_deg);
  pose.R_WF = pose.R_WU * elbow.R_UF;
  pose.R_WH = HandOnContactFrame(job);
  // final wrist angles, positions and `reached` from the pose itself
  FinishArmIkResult(job, pose, &result);
  result.swivel_deg = swivel_deg;
  return result;
}

}  // namespace objik::ik::internal
