// The quaternion of a rotation matrix without a data-dependent branch
// (internal; for the arm IK's inner loop).
#ifndef OBJIK_IK_SRC_QUAT_FROM_FRAME_H_
#define OBJIK_IK_SRC_QUAT_FROM_FRAME_H_

#include <cmath>
#include <cstdint>
#include <glm/mat3x3.hpp>

#include "fast_atan2.h"
#include "lanes.h"
#include "objik/ik/types.h"

namespace objik::ik::internal {

// The unit quaternion of the rotation matrix m (columns: the images of the
// x, y, z axes; orthonormal, det +1), as glm::quat_cast computes it — from
// the largest of 4w², 4x², 4y², 4z² (ties to the first), which is then
// positive — but choosing that case by arithmetic instead of a branch (the
// case changes from one rotation to the next, so a branch would often
// mispredict). Equal to glm::quat_cast up to rounding.
inline Quat QuatFromFrame(const glm::dmat3& m);

// QuatFromFrame of two matrices, their square roots and divisions in the
// two lanes of one register; each equal to QuatFromFrame bit for bit.
inline void QuatsFromFrames(const glm::dmat3& a, const glm::dmat3& b, Quat* q_a,
                            Quat* q_b);

namespace quat_from_frame_detail {

// Which component is the largest (k: 0 w, 1 x, 2 y, 3 z) and 4q² − 1 of it.
struct LargestComponent {
  int k = 0;
  double big = 0;
};

inline LargestComponent FindLargest(const glm::dmat3& m) {
  // 4q² − 1 for q = w, x, y, z
  const double t[4] = {m[0][0] + m[1][1] + m[2][2], m[0][0] - m[1][1] - m[2][2],
                       m[1][1] - m[0][0] - m[2][2],
                       m[2][2] - m[0][0] - m[1][1]};
  LargestComponent largest;
  largest.big = t[0];
  for (int i = 1; i < 4; ++i) {
    const int larger = t[i] > largest.big;
    largest.k += larger * (i - largest.k);
    largest.big = BranchFreeMax(t[i], largest.big);
  }
  return largest;
}

// The quaternion from the largest component q_big = √(big + 1) / 2 and
// mult = 1 / (4 q_big).
inline Quat Assemble(const glm::dmat3& m, int k, double q_big, double mult) {
  // the largest component, then 4·w·x, 4·w·y, 4·w·z, 4·x·y, 4·x·z, 4·y·z
  // scaled by 1 / (4·q_big)
  const double values[7] = {q_big,
                            (m[1][2] - m[2][1]) * mult,
                            (m[2][0] - m[0][2]) * mult,
                            (m[0][1] - m[1][0]) * mult,
                            (m[0][1] + m[1][0]) * mult,
                            (m[2][0] + m[0][2]) * mult,
                            (m[1][2] + m[2][1]) * mult};
  // which value is w, x, y, z in case k
  static constexpr std::uint8_t kPick[4][4] = {
      {0, 1, 2, 3}, {1, 0, 4, 5}, {2, 4, 0, 6}, {3, 5, 6, 0}};
  const std::uint8_t* pick = kPick[k];
  return Quat(values[pick[0]], values[pick[1]], values[pick[2]],
              values[pick[3]]);
}

}  // namespace quat_from_frame_detail

inline Quat QuatFromFrame(const glm::dmat3& m) {
  const quat_from_frame_detail::LargestComponent largest =
      quat_from_frame_detail::FindLargest(m);
  const double q_big = std::sqrt(largest.big + 1) * 0.5;
  return quat_from_frame_detail::Assemble(m, largest.k, q_big, 0.25 / q_big);
}

inline void QuatsFromFrames(const glm::dmat3& a, const glm::dmat3& b, Quat* q_a,
                            Quat* q_b) {
  using quat_from_frame_detail::Assemble;
  using quat_from_frame_detail::FindLargest;
  const quat_from_frame_detail::LargestComponent largest_a = FindLargest(a);
  const quat_from_frame_detail::LargestComponent largest_b = FindLargest(b);
  Double2 root;
  SqrtOf(Double2{largest_a.big, largest_b.big} + 1, &root);
  const Double2 q_big = root * 0.5;
  const Double2 mult = 0.25 / q_big;
  *q_a = Assemble(a, largest_a.k, q_big[0], mult[0]);
  *q_b = Assemble(b, largest_b.k, q_big[1], mult[1]);
}

}  // namespace objik::ik::internal

#endif  // OBJIK_IK_SRC_QUAT_FROM_FRAME_H_
