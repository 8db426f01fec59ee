// The box primitive (SPEC §4 rule 3): one hand around the shortest edge, or
// flat hands on the face pair along the body x axis.
#include <algorithm>
#include <array>
#include <cmath>
#include <glm/geometric.hpp>
#include <utility>

#include "grasp_internal.h"

namespace objik::ik::grasp_internal {
namespace {

// The box's axes and half extents, world.
struct BoxAxes {
  std::array<Vec3, 3> axis;
  std::array<double, 3> half;
};

// Edge indices sorted by length: [0] longest, [1] middle, [2] shortest
// (ties keep the primitive's axis order).
std::array<int, 3> ByLength(const BoxAxes& box) {
  std::array<int, 3> order{0, 1, 2};
  for (int i = 0; i < 3; ++i) {
    for (int j = i + 1; j < 3; ++j) {
      if (box.half[order[j]] > box.half[order[i]])
        std::swap(order[i], order[j]);
    }
  }
  return order;
}

// Of the two faces ⟂ axis i, the centre nearer the shoulder (`far`: the
// other one); *normal = the outward face normal (box centre → face centre).
Vec3 NearFace(const GraspJob& job, const GraspFrame& frame, const BoxAxes& box,
              int i, Vec3* normal, bool far = false) {
  const Vec3 plus = frame.p_WP + box.half[i] * box.axis[i];
  const Vec3 minus = frame.p_WP - box.half[i] * box.axis[i];
  const bool use_plus =
      (glm::length(plus - job.p_WS) <= glm::length(minus - job.p_WS)) != far;
  *normal = use_plus ? box.axis[i] : -box.axis[i];
  return use_plus ? plus : minus;
}

// One hand: palm on the face ⟂ the middle edge (it spans the longest and the
// shortest edge), long axis along the longest edge, the thumb along the
// shortest one; then flexion and ulnar abduction.
// The alternatives (GraspJob::variant, kBoxOneHandVariants): bit 0 = along
// the middle edge instead of the longest (the palm then on the face ⟂ the
// longest), bit 1 = the long axis flipped (the grip from the other side),
// bit 2 = the face farther from the shoulder (beyond SPEC §4 rule 3: only
// when no grip of the near face fits).
void OneHand(const GraspJob& job, const GraspFrame& frame, const BoxAxes& box,
             const std::array<int, 3>& order, GraspResult* out) {
  const bool along_middle = (job.variant & 1) != 0;
  const bool flipped = (job.variant & 2) != 0;
  const bool far_face = (job.variant & 4) != 0;
  const int longest = along_middle ? order[1] : order[0];
  const int middle = along_middle ? order[0] : order[1];
  const int shortest = order[2];
  Vec3 back;
  out->p_WC = NearFace(job, frame, box, middle, &back, far_face);

  // initial axes: back = box centre → contact, long = the longest edge
  // pointing away from the body; the thumb follows (up for the usual
  // placements, SPEC §4)
  const Vec3 reach = UnitOr(out->p_WC - job.p_WS, job.axes.forward);
  const Vec3& edge = box.axis[longest];
  const Vec3 hand_long =
      (flipped ? -1 : 1) * AwaySign(edge, job, reach, frame) * edge;
  const Vec3 thumb = HandThumbAxis(job.arm, hand_long, back);

  // 40° flexion (fingers toward the palm) about the thumb axis ...
  const Vec3 flexed_long = Turn(hand_long, -back, kBoxFlexionDeg);
  const Vec3 flexed_back = Turn(back, hand_long, kBoxFlexionDeg);
  // ... then 15° ulnar abduction (toward the little finger) about the back
  out->hand_long_W = Turn(flexed_long, -thumb, kBoxUlnarDeg);
  out->hand_thumb_W = Turn(thumb, flexed_long, kBoxUlnarDeg);
  out->hand_back_W = flexed_back;
  out->pose = GripPoseType::kBox;
  out->size_m = 2 * box.half[shortest];
}

// Flat hand on the face pair closest to body x; fingers away from the body;
// deep boxes slide the contact toward the body.
void FlatHand(const GraspJob& job, const GraspFrame& frame, const BoxAxes& box,
              GraspResult* out) {
  int side = 0;
  for (int i = 1; i < 3; ++i) {
    if (std::abs(glm::dot(box.axis[i], job.axes.right)) >
        std::abs(glm::dot(box.axis[side], job.axes.right))) {
      side = i;
    }
  }
  Vec3 back;
  out->p_WC = NearFace(job, frame, box, side, &back);
  // of the other two axes, the one closer to up carries the thumb; the
  // other the fingers, pointing away from the body
  const int a = (side + 1) % 3, b = (side + 2) % 3;
  const int along = std::abs(glm::dot(box.axis[a], job.axes.up)) >=
                            std::abs(glm::dot(box.axis[b], job.axes.up))
                        ? b
                        : a;
  const Vec3 reach = UnitOr(out->p_WC - job.p_WS, job.axes.forward);
  const Vec3 hand_long =
      AwaySign(box.axis[along], job, reach, frame) * box.axis[along];

  // depth rule: deeper than 3 hand lengths → reach in at most 1.5
  const double depth = 2 * box.half[along];
  if (depth > kBoxDeepFactor * job.hand_len) {
    out->depth_slid = true;
    out->p_WC -= (box.half[along] - kBoxReachFactor * job.hand_len) * hand_long;
  }
  out->hand_long_W = hand_long;
  out->hand_back_W = back;
  out->hand_thumb_W = HandThumbAxis(job.arm, hand_long, back);
  out->two_hands = true;
  out->pose = GripPoseType::kFlat;
  out->size_m = 2 * box.half[ByLength(box)[2]];
}

}  // namespace

bool BoxIsOneHand(const GraspJob& job) {
  const auto& size = job.primitive.size;
  const double shortest_edge = 2 * std::min({size[0], size[1], size[2]});
  return shortest_edge <= kHandSpanFactor * job.hand_len;
}

void BoxGrasp(const GraspJob& job, const GraspFrame& frame, GraspResult* out) {
  BoxAxes box;
  box.axis = {frame.x, frame.y, frame.z};
  box.half = {job.primitive.size[0], job.primitive.size[1],
              job.primitive.size[2]};
  const std::array<int, 3> order = ByLength(box);
  // hand span decides: one hand around the shortest edge, or flat hands
  if (BoxIsOneHand(job)) {
    OneHand(job, frame, box, order, out);
  } else {
    FlatHand(job, frame, box, out);
  }
}

}  // namespace objik::ik::grasp_internal
