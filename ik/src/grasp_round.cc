// The cylinder and sphere primitives (SPEC §4 rules 1 and 2).
#include <glm/geometric.hpp>

#include "grasp_internal.h"

namespace objik::ik::grasp_internal {
namespace {

// The thumb direction along the cylinder axis: `direction` forces it along
// (+) or against (−) the normal; 0 makes it point up for the character (ties:
// toward the body centre, then forward).
Vec3 CylinderThumb(const GraspJob& job, const GraspFrame& frame,
                   bool* flipped) {
  const Vec3& axis = frame.z;
  *flipped = false;
  if (job.direction > 0) return axis;
  if (job.direction < 0) return -axis;
  const double sign =
      SignOf(glm::dot(axis, job.axes.up), -glm::dot(axis, frame.outward),
             glm::dot(axis, job.axes.forward));
  *flipped = sign < 0;
  return sign * axis;
}

}  // namespace

void CylinderGrasp(const GraspJob& job, const GraspFrame& frame,
                   GraspResult* out) {
  const Vec3& centre = frame.p_WP;
  const Vec3& axis = frame.z;
  const double radius = job.primitive.size[0];

  // the alternative (GraspJob::variant): the tilt's side and the pivot drop
  const int tilt_side = job.variant % kCylinderTiltSides;
  const double drop = kCylinderPivotDrops[job.variant / kCylinderTiltSides];

  // pivot: half way to the elbow along the sideways arm, and down
  const Vec3 pivot = job.p_WS +
                     kCylinderPivotOutFactor * job.upper_len * frame.outward -
                     drop * job.upper_len * job.axes.up;
  // long axis: projected pivot → centre, in the plane ⟂ the axis
  const Vec3 projected = pivot - glm::dot(pivot - centre, axis) * axis;
  Vec3 hand_long = UnitOr(centre - projected, Vec3(0.0));
  if (glm::length(hand_long) == 0) {
    hand_long = PerpUnit(job.axes.forward, frame.outward, job.axes.up, axis);
  }

  // back of hand = long × normal (mirrored for the left hand): radially out
  // of the cylinder on the side the hand lies, so contact = centre + r back
  const Vec3 thumb = CylinderThumb(job, frame, &out->normal_flipped);
  const Vec3 back = BackFromLongThumb(job.arm, hand_long, thumb);
  out->p_WC = centre + radius * back;

  // tilt the long axis 15° about the back axis, toward the little finger:
  // in a power grip the cylinder lies obliquely across the palm, from the
  // index knuckle to the hypothenar near the wrist, so with the cylinder
  // upright the fingers point slightly down (thesis §5.3 gives the angle,
  // not the side; this side keeps the wrist near its functional ulnar
  // position instead of pushing it into radial deviation; the other side
  // is the alternative grip of tilt_side 1)
  const double toward = tilt_side == 0 ? -1 : 1;
  out->hand_long_W = Turn(hand_long, toward * thumb, kCylinderTiltDeg);
  out->hand_thumb_W = Turn(thumb, -toward * hand_long, kCylinderTiltDeg);
  out->hand_back_W = back;
  out->pose = GripPoseType::kCylinder;
  out->size_m = 2 * radius;
}

void SphereGrasp(const GraspJob& job, const GraspFrame& frame,
                 GraspResult* out) {
  const Vec3& centre = frame.p_WP;
  const double radius = job.primitive.size[0];

  // long axis: from the shoulder moved outward by half the upper arm
  const Vec3 pivot =
      job.p_WS + kSpherePivotOutFactor * job.upper_len * frame.outward;
  Vec3 hand_long = UnitOr(centre - pivot, frame.outward);
  // thumb toward the body centre (ties: up, then forward)
  const Vec3 thumb =
      PerpUnit(-frame.outward, job.axes.up, job.axes.forward, hand_long);
  Vec3 back = BackFromLongThumb(job.arm, hand_long, thumb);

  if (job.direction != 0) {
    // the normal goes out through the back of the hand (sign irrelevant)
    back = frame.z;
    hand_long = PerpUnit(hand_long, -frame.outward, job.axes.forward, back);
  } else if (glm::dot(centre - job.p_WS, job.axes.up) < 0) {
    // below shoulder height: 15° backward about the thumb axis
    out->below_shoulder = true;
    hand_long = Turn(hand_long, -back, kSphereBelowTiltDeg);
    back = BackFromLongThumb(job.arm, hand_long, thumb);
  }
  out->hand_long_W = hand_long;
  out->hand_back_W = back;
  out->hand_thumb_W = HandThumbAxis(job.arm, hand_long, back);
  out->p_WC = centre + radius * back;
  out->pose = GripPoseType::kSphere;
  out->size_m = 2 * radius;
}

}  // namespace objik::ik::grasp_internal
