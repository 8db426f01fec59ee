// The rules and thresholds of SPEC §4, each on both sides of its boundary,
// for both arms.
#include <gtest/gtest.h>

#include <cmath>

#include "ik/grasp_test_util.h"
#include "objik/ik/grasp.h"

namespace objik::ik {
namespace {

using grasp_test::AxisAngle;
using grasp_test::kHandLen;
using grasp_test::MakeJob;

constexpr double kEps = 1e-6;  // relative step across a threshold
const Quat kId(1, 0, 0, 0);
const double kCos15 = std::cos(15 * M_PI / 180);
const double kSin15 = std::sin(15 * M_PI / 180);

double AngleDeg(const Vec3& a, const Vec3& b) {
  return std::acos(std::clamp(glm::dot(glm::normalize(a), glm::normalize(b)),
                              -1.0, 1.0)) *
         180 / M_PI;
}

// ---- cylinder ------------------------------------------------------------

TEST(GraspCylinder, TouchesTheSideFacingTheHandWithThePalmTowardTheAxis) {
  for (Arm arm : {Arm::kRight, Arm::kLeft}) {
    const double y = arm == Arm::kRight ? -0.2 : 0.2;
    GraspJob job = MakeJob(PrimitiveType::kCylinder, {0.4, y, 1.0}, kId,
                           {0.04, 0.1, 0}, arm);
    const GraspResult r = job.Run();
    const Vec3 c = job.p_WO;
    // back of hand radially out: the palm faces the axis
    EXPECT_NEAR(glm::dot(c - r.p_WC, r.hand_back_W), -0.04, 1e-12);
    EXPECT_NEAR(std::abs(r.hand_back_W.z), 0, 1e-12);
    // the hand lies outside the cylinder, on the body's side of it
    const Vec3 w = r.p_WT - c;
    EXPECT_GT(std::hypot(w.x, w.y), 0.04);
    EXPECT_LT(r.p_WT.x, c.x);
    // the outer (shoulder) side: the back of the hand faces outward
    EXPECT_GT(glm::dot(r.hand_back_W,
                       arm == Arm::kRight ? job.axes.right : -job.axes.right),
              0);
    // 15° off the cross-section, fingers tilted toward the little finger
    EXPECT_NEAR(glm::dot(r.hand_long_W, Vec3(0, 0, 1)), -kSin15, 1e-12);
    EXPECT_NEAR(glm::dot(r.hand_thumb_W, Vec3(0, 0, 1)), kCos15, 1e-12);
    EXPECT_EQ(r.pose, GripPoseType::kCylinder);
    EXPECT_DOUBLE_EQ(r.size_m, 0.08);
  }
}

TEST(GraspCylinder, FlipsTheNormalToPointUpOnlyWhenItPointsDown) {
  for (Arm arm : {Arm::kRight, Arm::kLeft}) {
    for (double tilt : {-kEps, kEps}) {  // axis just above / below level
      const Quat R = AxisAngle(90 + tilt * 180 / M_PI, {1, 0, 0});
      const GraspResult r = MakeJob(PrimitiveType::kCylinder, {0.4, 0, 1.1}, R,
                                    {0.02, 0.1, 0}, arm)
                                .Run();
      const Vec3 axis = R * Vec3(0, 0, 1);
      const bool down = axis.z < 0;
      EXPECT_EQ(r.normal_flipped, down);
      EXPECT_NEAR(glm::dot(r.hand_thumb_W, axis), down ? -kCos15 : kCos15,
                  1e-9);
    }
  }
}

TEST(GraspCylinder, LevelAxisPutsTheThumbTowardTheBodyCentre) {
  for (Arm arm : {Arm::kRight, Arm::kLeft}) {
    const Quat R = AxisAngle(90, {1, 0, 0});  // axis along −y (body right)
    const GraspJob job = MakeJob(PrimitiveType::kCylinder, {0.4, 0, 1.1}, R,
                                 {0.02, 0.1, 0}, arm);
    const GraspResult r = job.Run();
    const Vec3 inward = arm == Arm::kRight ? -job.axes.right : job.axes.right;
    EXPECT_NEAR(glm::dot(r.hand_thumb_W, inward), kCos15, 1e-9);
  }
}

TEST(GraspCylinder, DirectionForcesTheThumbAlongOrAgainstTheNormal) {
  const Quat down = AxisAngle(180, {1, 0, 0});  // normal pointing down
  for (Arm arm : {Arm::kRight, Arm::kLeft}) {
    for (int direction : {1, -1}) {
      for (const Quat& R : {kId, down}) {
        GraspJob job = MakeJob(PrimitiveType::kCylinder, {0.4, 0, 1.1}, R,
                               {0.02, 0.1, 0}, arm);
        job.direction = direction;
        const GraspResult r = job.Run();
        EXPECT_FALSE(r.normal_flipped);
        EXPECT_NEAR(glm::dot(r.hand_thumb_W, R * Vec3(0, 0, 1)),
                    direction * kCos15, 1e-9);
      }
    }
  }
}

// ---- sphere --------------------------------------------------------------

TEST(GraspSphere, TiltsBackward15DegreesOnlyBelowShoulderHeight) {
  for (Arm arm : {Arm::kRight, Arm::kLeft}) {
    const GraspJob base =
        MakeJob(PrimitiveType::kSphere, {0.45, 0, 0}, kId, {0.04, 0, 0}, arm);
    for (double dz : {-kEps, kEps}) {
      GraspJob job = base;
      job.p_WO.z = job.p_WS.z + dz;
      const GraspResult r = job.Run();
      const Vec3 outward =
          arm == Arm::kRight ? job.axes.right : -job.axes.right;
      const Vec3 pivot = job.p_WS + 0.5 * job.upper_len * outward;
      EXPECT_EQ(r.below_shoulder, dz < 0);
      EXPECT_NEAR(AngleDeg(r.hand_long_W, job.p_WO - pivot), dz < 0 ? 15 : 0,
                  1e-6);
      // thumb toward the body centre, palm on top of the ball
      EXPECT_GT(glm::dot(r.hand_thumb_W, -outward), 0.7);
      EXPECT_GT(r.hand_back_W.z, 0.9);
      if (dz < 0) {  // backward = the fingers turn down, toward the body
        EXPECT_LT(r.hand_long_W.z, glm::normalize(job.p_WO - pivot).z);
      }
    }
  }
}

TEST(GraspSphere, DirectionPutsTheNormalThroughTheBackOfTheHand) {
  const Quat R = AxisAngle(70, {0.2, 1, 0.4});
  for (Arm arm : {Arm::kRight, Arm::kLeft}) {
    for (int direction : {1, -1}) {
      GraspJob job = MakeJob(PrimitiveType::kSphere, {0.4, -0.1, 1.0}, R,
                             {0.03, 0, 0}, arm);
      job.direction = direction;
      const GraspResult r = job.Run();
      EXPECT_NEAR(glm::length(r.hand_back_W - R * Vec3(0, 0, 1)), 0, 1e-12);
      EXPECT_NEAR(glm::length(r.p_WC - job.p_WO - 0.03 * r.hand_back_W), 0,
                  1e-12);
    }
  }
}

// ---- box -----------------------------------------------------------------

TEST(GraspBox, SwitchesToFlatHandsJustAboveTheHandSpan) {
  const double span = 1.5 * kHandLen;
  for (Arm arm : {Arm::kRight, Arm::kLeft}) {
    for (double f : {1 - kEps, 1 + kEps}) {
      const double half = 0.5 * span * f;  // the shortest edge
      const GraspResult r = MakeJob(PrimitiveType::kBox, {0.6, 0, 1.0}, kId,
                                    {half + 0.05, half + 0.1, half}, arm)
                                .Run();
      EXPECT_EQ(r.two_hands, f > 1);
      EXPECT_EQ(r.pose, f > 1 ? GripPoseType::kFlat : GripPoseType::kBox);
      EXPECT_NEAR(r.size_m, span * f, 1e-12);
    }
  }
}

TEST(GraspBox, OneHandGripsTheNearerFaceAlongTheLongestEdgeLikeABook) {
  // a book lying flat, spine along forward; the right hand takes its right
  // face, the left hand (mirrored) its left face
  for (Arm arm : {Arm::kRight, Arm::kLeft}) {
    const double y = arm == Arm::kRight ? -0.15 : 0.15;
    const GraspJob job = MakeJob(PrimitiveType::kBox, {0.45, y, 1.0}, kId,
                                 {0.12, 0.08, 0.015}, arm);
    const GraspResult r = job.Run();
    const Vec3 normal(0, arm == Arm::kRight ? -1 : 1,
                      0);  // toward the shoulder
    EXPECT_NEAR(glm::length(r.p_WC - (job.p_WO + 0.08 * normal)), 0, 1e-12);
    // initial frame: back = face normal, long = +forward, thumb up; then 40°
    // flexion and 15° ulnar abduction
    const double c40 = std::cos(40 * M_PI / 180);
    EXPECT_NEAR(glm::dot(r.hand_back_W, normal), c40, 1e-12);
    EXPECT_NEAR(glm::dot(r.hand_long_W, Vec3(1, 0, 0)), kCos15 * c40, 1e-12);
    EXPECT_NEAR(glm::dot(r.hand_long_W, Vec3(0, 0, 1)), -kSin15, 1e-12);
    EXPECT_NEAR(glm::dot(r.hand_thumb_W, Vec3(0, 0, 1)), kCos15, 1e-12);
    EXPECT_DOUBLE_EQ(r.size_m, 0.03);
  }
}

TEST(GraspBox, FlatHandsTakeTheFacesAlongBodyXNearerEachShoulder) {
  const Quat R = AxisAngle(20, {0, 0, 1});  // crate turned a little
  for (Arm arm : {Arm::kRight, Arm::kLeft}) {
    const GraspJob job =
        MakeJob(PrimitiveType::kBox, {0.5, 0, 1.0}, R, {0.2, 0.25, 0.2}, arm);
    const GraspResult r = job.Run();
    ASSERT_TRUE(r.two_hands);
    const Vec3 side = R * Vec3(0, arm == Arm::kRight ? -1 : 1, 0);
    EXPECT_NEAR(glm::length(r.hand_back_W - side), 0, 1e-12);
    EXPECT_NEAR(glm::length(r.p_WC - (job.p_WO + 0.25 * side)), 0, 1e-12);
    EXPECT_GT(glm::dot(r.hand_long_W, job.axes.forward), 0.9);  // away
    EXPECT_GT(glm::dot(r.hand_thumb_W, job.axes.up), 0.99);     // thumb up
    EXPECT_FALSE(r.depth_slid);
  }
}

TEST(GraspBox, DeepBoxesSlideTheFlatHandTo1Point5HandLengthsDeep) {
  for (Arm arm : {Arm::kRight, Arm::kLeft}) {
    for (double f : {1 - kEps, 1 + kEps, 2.0}) {
      const double depth = 3 * kHandLen * f;  // along the hand long axis (x)
      const GraspJob job = MakeJob(PrimitiveType::kBox, {0.3 + depth / 2, 0, 1},
                                   kId, {depth / 2, 0.3, 0.2}, arm);
      const GraspResult r = job.Run();
      ASSERT_TRUE(r.two_hands);
      EXPECT_EQ(r.depth_slid, f > 1);
      // contact depth from the body-side edge of the face
      const double reach = r.p_WC.x - (job.p_WO.x - depth / 2);
      EXPECT_NEAR(reach, f > 1 ? 1.5 * kHandLen : depth / 2, 1e-12);
    }
  }
}

// ---- edge and button -----------------------------------------------------

TEST(GraspEdge, RunsAlongTheEdgeAwayFromTheBodyTiltedAFewDegreesDown) {
  // a tray edge facing the body: edge along y, inside toward +x
  const Quat R = AxisAngle(90, {0, 0, 1});  // site x → world y, y → −x
  for (Arm arm : {Arm::kRight, Arm::kLeft}) {
    for (const Quat& flip : {kId, AxisAngle(180, {0, 0, 1})}) {
      const GraspJob job =
          MakeJob(PrimitiveType::kEdge, {0.4, 0, 1.0},
                  flip * R * AxisAngle(90, {1, 0, 0}), {0.1, 0, 0}, arm);
      const GraspResult r = job.Run();
      const Vec3 inside = job.R_WO * Vec3(0, 1, 0);
      EXPECT_NEAR(glm::length(r.hand_back_W + inside), 0, 1e-12);
      EXPECT_NEAR(glm::length(r.p_WC - job.p_WO), 0, 1e-12);
      EXPECT_NEAR(AngleDeg(r.hand_long_W, job.R_WO * Vec3(1, 0, 0)) < 90
                      ? AngleDeg(r.hand_long_W, job.R_WO * Vec3(1, 0, 0))
                      : 180 - AngleDeg(r.hand_long_W, job.R_WO * Vec3(1, 0, 0)),
                  kEdgeTiltDownDeg, 1e-9);
      EXPECT_EQ(r.pose, GripPoseType::kEdge);
    }
  }
}

TEST(GraspButton, PutsTheIndexTipOnThePointWithTheLastPhalanxAlongTheNormal) {
  const Quat wall = AxisAngle(-90, {0, 1, 0});  // normal −x: faces the body
  for (Arm arm : {Arm::kRight, Arm::kLeft}) {
    for (const Quat& R : {wall, kId, AxisAngle(30, {1, 1, 0}) * wall}) {
      const GraspJob job =
          MakeJob(PrimitiveType::kButton, {0.5, 0.05, 1.2}, R, {0, 0, 0}, arm);
      const GraspResult r = job.Run();
      const Vec3 n = R * Vec3(0, 0, 1);
      // forward check: wrist → MCP → phalanges with the pointing pose
      const IndexFinger& f = job.index;
      const Vec3 palm = -r.hand_back_W;
      Vec3 p = r.p_WT + f.mcp_long_m * r.hand_long_W +
               f.mcp_radial_m * r.hand_thumb_W;
      double psi = 0, turn = 0;
      for (int k = 0; k < 3; ++k) {
        psi += f.flex_deg[k] * M_PI / 180;
        turn = psi;
        p +=
            f.len_m[k] * (std::cos(psi) * r.hand_long_W + std::sin(psi) * palm);
      }
      EXPECT_NEAR(glm::length(p - job.p_WO), 0, 1e-9);
      const Vec3 last = std::cos(turn) * r.hand_long_W + std::sin(turn) * palm;
      EXPECT_NEAR(glm::length(last + n), 0, 1e-12);
      // long axis = normal turned 45° toward the shoulder (fingers → wrist)
      EXPECT_NEAR(AngleDeg(-r.hand_long_W, n), 45, 1e-9);
      EXPECT_GT(glm::dot(-r.hand_long_W, job.p_WS - job.p_WO), 0);
      EXPECT_EQ(r.pose, GripPoseType::kButton);
    }
  }
}

}  // namespace
}  // namespace objik::ik
