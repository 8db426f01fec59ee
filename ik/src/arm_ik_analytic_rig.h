// What the analytic arm IK derives from a rig alone (internal): the elbow
// hinge seen from the upper arm, and everything the elbow flexion moves —
// the wrist, the arm triangle, the forearm and the neutral hand — as linear
// forms in cos / sin of the flexion, so a solve evaluates them with a few
// multiply-adds. A rig changes rarely (IdentifySkeleton), a solve runs
// every frame, so the solver keeps these per thread for the last few rigs.
#ifndef OBJIK_IK_SRC_ARM_IK_ANALYTIC_RIG_H_
#define OBJIK_IK_SRC_ARM_IK_ANALYTIC_RIG_H_

#include <cstdint>
#include <cstring>
#include <glm/mat3x3.hpp>

#include "objik/ik/skeleton.h"
#include "objik/ik/types.h"

namespace objik::ik::internal {

// A vector that turns with the elbow: fixed + cos a · cos_part + sin a ·
// sin_part for the angle a its use names.
struct TurningVec {
  Vec3 fixed;
  Vec3 cos_part;
  Vec3 sin_part;
  Vec3 At(double cos_a, double sin_a) const {
    return fixed + cos_a * cos_part + sin_a * sin_part;
  }
};

// The constants of one rig (a trivial type: no initialisers, so a
// thread-local table of them needs no construction). β is the elbow
// flexion from straight, φ = φ0 + β the hinge turn from the rest place.
struct AnalyticRig {
  bool ok;       // the rig is valid (ArmIkJob::Validate) and its hinge can bend
                 // the arm
  Vec3 hinge_U;  // elbow axis, U
  // cos β = c² · beta_scale − beta_offset (law of cosines)
  double beta_scale;
  double beta_offset;
  // |shoulder → wrist|² = reach2_fixed + reach2_cos · cos β, and the part
  // of it along the hinge, (p_UW · hinge_U)², the same at every β
  double reach2_fixed;
  double reach2_cos;
  double wrist_along_hinge2;
  // cos, sin of φ0 / 2
  double half_c;
  double half_s;
  TurningVec wrist_U;        // shoulder → wrist, U; in β
  TurningVec wrist_x_hinge;  // (shoulder → wrist) × hinge_U; in β
  TurningVec bones_cross;    // upper_dir × forearm direction; in β
  // upper_dir · forearm direction = bones_dot_fixed + bones_dot_cos · cos β
  double bones_dot_fixed;
  double bones_dot_cos;
  // forearm in U: R_UF = cos(φ/2) · fore_c + sin(φ/2) · fore_s
  Quat fore_c;
  Quat fore_s;
  // the neutral hand's long, back and long × back axes in U; in φ
  TurningVec neutral_U[3];
  glm::dmat3 hand_frame_T;  // the rig's hand frame (long, back made ⟂
                            // long, long × back) in H, transposed
};

// The constants of `rig`, from this thread's table of the last few rigs
// (compared bit for bit), computed on a miss. Never allocates.
inline const AnalyticRig& AnalyticRigOf(const ArmRig& rig);

// What AnalyticRigOf does past its fast path (the rig that matched last):
// searches the table, computes the constants on a miss, and makes the
// result the one that matched last.
const AnalyticRig& LookUpAnalyticRig(const ArmRig& rig);

// The rig bits, as the table keeps them.
inline constexpr int kRigWords = sizeof(ArmRig) / sizeof(std::uint64_t);
static_assert(sizeof(ArmRig) == kRigWords * sizeof(std::uint64_t),
              "ArmRig is compared bit for bit: it must have no padding");
struct RigKey {
  std::uint64_t words[kRigWords];
};

// True when `rig` has exactly the bits of `key`.
inline bool SameRig(const RigKey& key, const ArmRig& rig) {
  const char* bytes = reinterpret_cast<const char*>(&rig);
  std::uint64_t differ = 0;
  for (int i = 0; i < kRigWords; ++i) {
    std::uint64_t word;
    std::memcpy(&word, bytes + i * sizeof word, sizeof word);
    differ |= word ^ key.words[i];
  }
  return differ == 0;
}

// This thread's rig that matched last (null before the first solve).
struct LastRig {
  const RigKey* key;
  const AnalyticRig* rig;
};
inline thread_local LastRig last_analytic_rig;  // zero-initialised

inline const AnalyticRig& AnalyticRigOf(const ArmRig& rig) {
  const LastRig& last = last_analytic_rig;
  if (last.key != nullptr && SameRig(*last.key, rig)) return *last.rig;
  return LookUpAnalyticRig(rig);
}

// The same, always computed (for tests).
AnalyticRig MakeAnalyticRig(const ArmRig& rig);

}  // namespace objik::ik::internal

#endif  // OBJIK_IK_SRC_ARM_IK_ANALYTIC_RIG_H_
