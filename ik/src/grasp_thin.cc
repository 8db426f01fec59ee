// The 2-D primitives (SPEC §4 rules 4 and 5): edge (credit card) and button.
#include <glm/geometric.hpp>

#include "grasp_internal.h"

namespace objik::ik::grasp_internal {

void EdgeGrasp(const GraspJob& job, const GraspFrame& frame, GraspResult* out) {
  // contact = edge middle; long axis = the edge, away from the body;
  // back of hand = away from the object's inside (site +y)
  out->p_WC = frame.p_WP;
  const Vec3 reach = UnitOr(frame.p_WP - job.p_WS, job.axes.forward);
  const Vec3 hand_long = AwaySign(frame.x, job, reach, frame) * frame.x;
  const Vec3 back = -frame.y;
  const Vec3 thumb = HandThumbAxis(job.arm, hand_long, back);
  // tilt a few degrees down about the back axis (ties: ulnarly)
  const double down = glm::dot(thumb, job.axes.up) >= 0 ? -1 : 1;
  out->hand_long_W = Turn(hand_long, down * thumb, kEdgeTiltDownDeg);
  out->hand_thumb_W = Turn(thumb, -down * hand_long, kEdgeTiltDownDeg);
  out->hand_back_W = back;
  out->pose = GripPoseType::kEdge;
  out->size_m = 0;
}

void ButtonGrasp(const GraspJob& job, const GraspFrame& frame,
                 GraspResult* out) {
  // the finger points into the surface (−normal); `toward` = the in-surface
  // direction of the shoulder (ties: up, then toward the body)
  const Vec3& normal = frame.z;
  const Vec3 into = -normal;
  const Vec3 toward =
      PerpUnit(job.p_WS - frame.p_WP, job.axes.up, -job.axes.forward, normal);
  // the normal turned 45° toward the shoulder points fingers → wrist, so
  // the long axis is its opposite; the palm faces the finger's curl side
  const Vec3 hand_long = Turn(into, -toward, kButtonTiltDeg);
  const Vec3 palm = Turn(into, toward, kButtonTiltDeg);
  const Vec3 back = -palm;
  const Vec3 thumb = HandThumbAxis(job.arm, hand_long, back);

  // index chain back from the tip: last phalanx along −normal, each earlier
  // one turned back by the next knuckle's flexion (the MCP angle is what
  // remains of the 45° tilt)
  const IndexFinger& index = job.index;
  const double psi3 = kButtonTiltDeg;
  const double psi2 = psi3 - index.flex_deg[2];
  const double psi1 = psi2 - index.flex_deg[1];
  const Vec3 p_WMcp = frame.p_WP -
                      index.len_m[2] * Turn(hand_long, palm, psi3) -
                      index.len_m[1] * Turn(hand_long, palm, psi2) -
                      index.len_m[0] * Turn(hand_long, palm, psi1);
  const Vec3 p_WWrist = p_WMcp - index.mcp_long_m * hand_long -
                        index.mcp_radial_m * thumb - index.mcp_back_m * back;

  // the palm point that the common wrist rule maps back onto that wrist
  out->p_WC = p_WWrist + kWristBackFactor * job.hand_len * hand_long -
              kWristOutFactor * job.hand_thickness * back;
  out->p_WI = frame.p_WP;
  out->hand_long_W = hand_long;
  out->hand_back_W = back;
  out->hand_thumb_W = thumb;
  out->pose = GripPoseType::kButton;
  out->size_m = 0;
}

}  // namespace objik::ik::grasp_internal
