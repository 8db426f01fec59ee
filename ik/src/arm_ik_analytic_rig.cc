#include "arm_ik_analytic_rig.h"

#include <cmath>
#include <cstring>
#include <glm/gtc/quaternion.hpp>
#include <glm/mat3x3.hpp>
#include <type_traits>

#include "arm_ik_solvers.h"
#include "arm_ik_validate.h"

namespace objik::ik::internal {
namespace {

// A hinge whose axis (nearly) lies along a bone cannot bend the arm.
constexpr double kDegenerate = 1e-9;
// Rigs whose constants each thread keeps (two arms of two characters).
constexpr int kRigsKept = 4;

// v = fixed + cos a · cos_part + sin a · sin_part turned about the unit
// axis a_F by a (Rodrigues), as a TurningVec.
TurningVec TurningAbout(const Vec3& axis, const Vec3& v) {
  const Vec3 along = glm::dot(v, axis) * axis;
  return {along, v - along, glm::cross(axis, v)};
}

// The TurningVec seen through the rotation q.
TurningVec Rotated(const Quat& q, const TurningVec& t) {
  return {q * t.fixed, q * t.cos_part, q * t.sin_part};
}

TurningVec Scaled(double s, const TurningVec& t) {
  return {s * t.fixed, s * t.cos_part, s * t.sin_part};
}

TurningVec Crossed(const TurningVec& t, const Vec3& w) {
  return {glm::cross(t.fixed, w), glm::cross(t.cos_part, w),
          glm::cross(t.sin_part, w)};
}

TurningVec CrossedBy(const Vec3& w, const TurningVec& t) {
  return {glm::cross(w, t.fixed), glm::cross(w, t.cos_part),
          glm::cross(w, t.sin_part)};
}

// The elbow hinge seen from U (SPEC §6 step 2). Turning the forearm by φ
// about the hinge from its rest place gives u·v = k + A·cos φ + B·sin φ =
// k + r·cos β, β = φ − φ0, φ0 = atan2(B, A); with v1, v2 the forearm
// direction is v = v_axial + cos β·v1 + sin β·v2.
void MakeHinge(const ArmRig& rig, AnalyticRig* out) {
  const Vec3& u = rig.upper_dir_U;
  const Vec3 e = rig.R_UF_rest * rig.elbow_axis_F;
  out->hinge_U = e;
  const Vec3 v_rest = rig.R_UF_rest * rig.fore_dir_F;
  const double e_v = glm::dot(v_rest, e);
  const Vec3 v_axial = e_v * e;
  const Vec3 v_perp = v_rest - v_axial;
  const Vec3 e_x_v = glm::cross(e, v_rest);
  const double k = glm::dot(u, e) * e_v;
  const double A = glm::dot(u, v_rest) - k;
  const double B = glm::dot(u, e_x_v);
  const double r = std::sqrt(A * A + B * B);
  out->ok &= r >= kDegenerate;
  if (!out->ok) return;
  const double cos_phi0 = A / r;
  const double sin_phi0 = B / r;
  const TurningVec v{v_axial, cos_phi0 * v_perp + sin_phi0 * e_x_v,
                     cos_phi0 * e_x_v - sin_phi0 * v_perp};
  const double a = rig.upper_len;
  const double b = rig.fore_len;
  // cos β = ((c² − a² − b²) / (2ab) − k) / r
  out->beta_scale = 1 / (2 * a * b * r);
  out->beta_offset = (a * a + b * b + 2 * a * b * k) * out->beta_scale;
  // |a·u + b·v|² = a² + b² + 2ab·u·v; turning about the unit e keeps v · e
  out->reach2_fixed = a * a + b * b + 2 * a * b * k;
  out->reach2_cos = 2 * a * b * r;
  const double along = a * glm::dot(u, e) + b * e_v;
  out->wrist_along_hinge2 = along * along;
  const double norm = 1 / std::sqrt(2 * (1 + cos_phi0));  // cos φ0 > −1
  out->half_c = (1 + cos_phi0) * norm;
  out->half_s = sin_phi0 * norm;
  out->wrist_U = Scaled(b, v);
  out->wrist_U.fixed += a * u;
  out->wrist_x_hinge = Crossed(out->wrist_U, e);
  out->bones_cross = CrossedBy(u, v);
  out->bones_dot_fixed = k;
  out->bones_dot_cos = r;
}

// The forearm and the neutral hand R_UF · R_FH_rest in U as they turn by
// φ about the hinge from the rest place.
void MakeForearm(const ArmRig& rig, AnalyticRig* out) {
  const Vec3& a_F = rig.elbow_axis_F;
  out->fore_c = rig.R_UF_rest;
  out->fore_s = rig.R_UF_rest * Quat(0, a_F.x, a_F.y, a_F.z);
  const Vec3 long_F = rig.R_FH_rest * rig.hand_long_H;
  const Vec3 back_F = rig.R_FH_rest * rig.hand_back_H;
  const Vec3 side_F = glm::cross(long_F, back_F);
  const Vec3* axes_F[3] = {&long_F, &back_F, &side_F};
  for (int i = 0; i < 3; ++i)
    out->neutral_U[i] = Rotated(rig.R_UF_rest, TurningAbout(a_F, *axes_F[i]));
}

// The rig's hand frame (long, back made ⟂ long, long × back).
void MakeHandFrame(const ArmRig& rig, AnalyticRig* out) {
  const Vec3 x = glm::normalize(rig.hand_long_H);
  const Vec3 y =
      glm::normalize(rig.hand_back_H - glm::dot(x, rig.hand_back_H) * x);
  out->hand_frame_T = glm::transpose(glm::dmat3(x, y, glm::cross(x, y)));
}

// This thread's rigs: the rig bits as the key, round-robin replacement.
struct RigTable {
  RigKey keys[kRigsKept];
  AnalyticRig rigs[kRigsKept];
  bool filled[kRigsKept];
  int next;  // the entry a miss replaces
};
static_assert(std::is_trivial_v<RigTable>,
              "a thread_local RigTable must need no construction");

}  // namespace

AnalyticRig MakeAnalyticRig(const ArmRig& rig) {
  AnalyticRig out{};
  out.ok = ValidArmRig(rig);
  if (!out.ok) return out;
  MakeHinge(rig, &out);
  MakeForearm(rig, &out);
  MakeHandFrame(rig, &out);
  return out;
}

const AnalyticRig& LookUpAnalyticRig(const ArmRig& rig) {
  thread_local RigTable table;  // zero-initialised: nothing filled
  int i = 0;
  while (i < kRigsKept && !(table.filled[i] && SameRig(table.keys[i], rig)))
    ++i;
  if (i == kRigsKept) {  // a miss
    i = table.next;
    table.next = (i + 1) % kRigsKept;
    std::memcpy(table.keys[i].words, &rig, sizeof rig);
    table.rigs[i] = MakeAnalyticRig(rig);
    table.filled[i] = true;
  }
  last_analytic_rig = {&table.keys[i], &table.rigs[i]};
  return table.rigs[i];
}

}  // namespace objik::ik::internal
