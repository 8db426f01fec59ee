// The alternative grips the SPEC §4 rules leave open (GraspJob::variant):
// how many each primitive has, and that each keeps the rules it must keep.
#include <gtest/gtest.h>

#include <cmath>

#include "ik/grasp_test_util.h"
#include "objik/ik/grasp.h"

namespace objik::ik {
namespace {

using grasp_test::AxisAngle;
using grasp_test::MakeJob;

const Quat kId(1, 0, 0, 0);
const double kCos15 = std::cos(15 * M_PI / 180);
const double kSin15 = std::sin(15 * M_PI / 180);
const double kCos40 = std::cos(40 * M_PI / 180);

TEST(GraspVariantCount, LeavesFreedomOnlyToCylindersAndOneHandBoxes) {
  const Vec3 p(0.4, -0.2, 1.1);
  EXPECT_EQ(GraspVariantCount(
                MakeJob(PrimitiveType::kCylinder, p, kId, {0.02, 0.1, 0})),
            6);
  EXPECT_EQ(GraspVariantCount(
                MakeJob(PrimitiveType::kBox, p, kId, {0.12, 0.08, 0.015})),
            8);
  EXPECT_EQ(GraspVariantCount(
                MakeJob(PrimitiveType::kBox, p, kId, {0.2, 0.35, 0.25})),
            1);  // flat hands
  for (PrimitiveType type :
       {PrimitiveType::kSphere, PrimitiveType::kEdge, PrimitiveType::kButton}) {
    EXPECT_EQ(GraspVariantCount(MakeJob(type, p, kId, {0.04, 0.04, 0.04})), 1);
  }
}

TEST(GraspCylinder, AlternativesTiltTowardTheThumbAndDropThePivot) {
  for (Arm arm : {Arm::kRight, Arm::kLeft}) {
    const double y = arm == Arm::kRight ? -0.2 : 0.2;
    // a level cylinder across the body, below the shoulder: the pivot's
    // drop changes where round the axis the hand takes it
    const Quat level = AxisAngle(90, {1, 0, 0});
    GraspJob job = MakeJob(PrimitiveType::kCylinder, {0.4, y, 1.0}, level,
                           {0.03, 0.1, 0}, arm);
    const GraspResult usual = job.Run();
    const Vec3 axis = level * Vec3(0, 0, 1);
    const Vec3 thumb_side = usual.hand_thumb_W;
    for (int v = 0; v < GraspVariantCount(job); v += 2) {
      job.variant = v;
      const GraspResult little = job.Run();
      job.variant = v + 1;
      const GraspResult thumb = job.Run();
      ASSERT_EQ(thumb.status, IkStatus::kOk);
      // same contact and back of the hand; the tilt turns to the other side
      EXPECT_NEAR(glm::length(thumb.p_WC - little.p_WC), 0, 1e-12);
      EXPECT_NEAR(glm::length(thumb.hand_back_W - little.hand_back_W), 0,
                  1e-12);
      EXPECT_NEAR(glm::dot(little.hand_long_W, axis),
                  -kSin15 * glm::dot(thumb_side, axis) / kCos15, 1e-9);
      EXPECT_NEAR(glm::dot(thumb.hand_long_W, axis),
                  kSin15 * glm::dot(thumb_side, axis) / kCos15, 1e-9);
      // the thumb keeps the rule's side of the axis (SPEC §4)
      EXPECT_GT(glm::dot(thumb.hand_thumb_W, axis) * glm::dot(thumb_side, axis),
                0);
      // before the tilt the long axis runs from the pivot, dropped by
      // 0.5, 0 or 1 upper arm, projected into the cross-section, to the
      // centre
      const double drop = kCylinderPivotDrops[v / 2];
      const Vec3 outward =
          arm == Arm::kRight ? job.axes.right : -job.axes.right;
      const Vec3 pivot = job.p_WS + 0.5 * job.upper_len * outward -
                         drop * job.upper_len * job.axes.up;
      const Vec3 projected = pivot - glm::dot(pivot - job.p_WO, axis) * axis;
      const Vec3 expected = glm::normalize(job.p_WO - projected);
      const Vec3 in_plane =
          little.hand_long_W - glm::dot(little.hand_long_W, axis) * axis;
      EXPECT_NEAR(glm::length(glm::normalize(in_plane) - expected), 0, 1e-9)
          << v;
    }
  }
}

TEST(GraspBox, AlternativesGripAlongTheMiddleEdgeOrFromTheOtherSide) {
  // the book of OneHandGripsTheNearerFaceAlongTheLongestEdgeLikeABook
  for (Arm arm : {Arm::kRight, Arm::kLeft}) {
    const double y = arm == Arm::kRight ? -0.15 : 0.15;
    GraspJob job = MakeJob(PrimitiveType::kBox, {0.45, y, 1.0}, kId,
                           {0.12, 0.08, 0.015}, arm);
    const Vec3 side(0, arm == Arm::kRight ? -1 : 1, 0);  // toward the shoulder
    const Vec3 back_face(-1, 0, 0);  // the face ⟂ the longest edge, near
    for (int v = 0; v < 4; ++v) {
      job.variant = v;
      const GraspResult r = job.Run();
      ASSERT_EQ(r.status, IkStatus::kOk);
      const bool middle = (v & 1) != 0, flipped = (v & 2) != 0;
      const Vec3 normal = middle ? back_face : side;
      const double half = middle ? 0.12 : 0.08;
      EXPECT_NEAR(glm::length(r.p_WC - (job.p_WO + half * normal)), 0, 1e-12)
          << v;
      EXPECT_NEAR(glm::dot(r.hand_back_W, normal), kCos40, 1e-12) << v;
      // the long axis along that edge before the flexion, away or flipped
      const Vec3 edge =
          middle ? Vec3(0, arm == Arm::kRight ? -1 : 1, 0) : Vec3(1, 0, 0);
      const double away = glm::dot(r.hand_long_W, edge) /
                          std::abs(glm::dot(r.hand_long_W, edge));
      EXPECT_NEAR(std::abs(glm::dot(r.hand_long_W, edge)), kCos15 * kCos40,
                  1e-12)
          << v;
      if (!middle) {
        EXPECT_EQ(away, flipped ? -1 : 1) << v;
      }
      // the fingers still close around the shortest edge
      EXPECT_EQ(r.pose, GripPoseType::kBox);
      EXPECT_DOUBLE_EQ(r.size_m, 0.03);
    }
  }
}

TEST(GraspBox, TheLastAlternativesGripTheFarFace) {
  for (Arm arm : {Arm::kRight, Arm::kLeft}) {
    const double y = arm == Arm::kRight ? -0.15 : 0.15;
    GraspJob job = MakeJob(PrimitiveType::kBox, {0.45, y, 1.0}, kId,
                           {0.12, 0.08, 0.015}, arm);
    for (int v = 0; v < 4; ++v) {
      job.variant = v;
      const GraspResult near = job.Run();
      job.variant = v + 4;
      const GraspResult far = job.Run();
      ASSERT_EQ(far.status, IkStatus::kOk);
      // the contact mirrored through the box centre, the palm facing in
      EXPECT_NEAR(glm::length(far.p_WC - job.p_WO + (near.p_WC - job.p_WO)), 0,
                  1e-12)
          << v;
      EXPECT_GT(glm::length(far.p_WC - job.p_WS),
                glm::length(near.p_WC - job.p_WS));
      EXPECT_LT(glm::dot(far.hand_back_W, near.hand_back_W), 0) << v;
      EXPECT_EQ(far.pose, GripPoseType::kBox);
    }
  }
}

// Each grip of a one-hand box, turned with the object half a turn about
// its up axis (so the face nearer the shoulder and the fingers' away side
// swap), is found again on the same face and side among the alternatives;
// unturned, it is its own variant.
TEST(NearestGraspVariant, KeepsTheGripOnTheFaceAndSideOfATurnedBox) {
  const Quat tilted = AxisAngle(25, {1, 2, 3});
  GraspJob job = MakeJob(PrimitiveType::kBox, {0.4, -0.25, 1.1}, tilted,
                         {0.12, 0.08, 0.015});
  GraspJob turned = job;
  turned.R_WO = AxisAngle(180, {0, 0, 1}) * tilted;
  int moved = 0;
  for (int v = 0; v < GraspVariantCount(job); ++v) {
    job.variant = v;
    const GraspResult g = job.Run();
    ASSERT_EQ(g.status, IkStatus::kOk);
    const Quat R_OW = glm::conjugate(job.R_WO);
    const Vec3 long_O = R_OW * g.hand_long_W, back_O = R_OW * g.hand_back_W;
    EXPECT_EQ(NearestGraspVariant(job, long_O, back_O), v);
    turned.variant = NearestGraspVariant(turned, long_O, back_O);
    const GraspResult kept = turned.Run();
    const Quat R_OW_turned = glm::conjugate(turned.R_WO);
    EXPECT_NEAR(glm::length(R_OW_turned * kept.hand_long_W - long_O), 0, 1e-9)
        << v;
    EXPECT_NEAR(glm::length(R_OW_turned * kept.hand_back_W - back_O), 0, 1e-9)
        << v;
    EXPECT_NEAR(glm::length(R_OW_turned * (kept.p_WC - turned.p_WO) -
                            R_OW * (g.p_WC - job.p_WO)),
                0, 1e-9)
        << v;
    if (turned.variant != v) ++moved;
  }
  EXPECT_EQ(moved, GraspVariantCount(job));  // the same index would jump
}

}  // namespace
}  // namespace objik::ik
