// Grip poses (SPEC §5): the size fit through the aperture model, the
// pre-grasp opening, the rigid poses, and the mapping onto hands.
#include "objik/ik/grip_pose.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "objik/ik/grasp.h"

namespace objik::ik {
namespace {

constexpr double kApertureTol_m = 0.002;  // issue 3: within 2 mm
const GripPoseType kRanged[3] = {GripPoseType::kCylinder, GripPoseType::kSphere,
                                 GripPoseType::kBox};

const HandGeometry& Hand() {
  static const HandGeometry hand = HumanoidHandGeometry();
  return hand;
}
const GripApertureTable& Table() {
  static const GripApertureTable table = BuildGripApertureTable(Hand());
  return table;
}

double Aperture(const HandPose& pose, int f) {
  return FingerAperture(Hand().fingers[f], Hand().palm_half_thickness_m,
                        pose[f]);
}

// [largest closed, smallest open] aperture over the four fingers.
std::pair<double, double> SupportedRange(GripPoseType type) {
  const GripPoseData& data = GetGripPoseData(type);
  double lo = 0, hi = 1;
  for (int f = 1; f < kPoseFingers; ++f) {
    lo = std::max(lo, Aperture(data.closed, f));
    hi = std::min(hi, Aperture(data.open, f));
  }
  return {lo, hi};
}

TEST(GripPose, AuthoredRangesHoldOnTheProjectsHand) {
  for (GripPoseType type : kRanged) {
    const GripPoseData& data = GetGripPoseData(type);
    const auto [lo, hi] = SupportedRange(type);
    EXPECT_NEAR(lo, data.closed_aperture_m, kApertureTol_m)
        << GripPoseTypeName(type);
    EXPECT_NEAR(hi, data.open_aperture_m, kApertureTol_m)
        << GripPoseTypeName(type);
  }
}

TEST(GripPose, ClosedApertureMatchesThePrimitiveSizeWithin2mm) {
  for (GripPoseType type : kRanged) {
    const auto [lo, hi] = SupportedRange(type);
    for (double size = lo; size <= hi; size += 0.0005) {
      const GripPoseResult r = GripPoseJob{type, size, &Table()}.Run();
      ASSERT_EQ(r.status, IkStatus::kOk);
      EXPECT_TRUE(r.in_range);
      for (int f = 1; f < kPoseFingers; ++f) {
        EXPECT_NEAR(Aperture(r.closed, f), size, kApertureTol_m)
            << GripPoseTypeName(type) << " finger " << f << " size " << size;
      }
    }
  }
}

TEST(GripPose, ClosedFingersWrapWithoutSinkingIntoThePrimitive) {
  for (GripPoseType type : kRanged) {
    const auto [lo, hi] = SupportedRange(type);
    for (double size = lo; size <= hi; size += 0.001) {
      const GripPoseResult r = GripPoseJob{type, size, &Table()}.Run();
      for (int f = 1; f < kPoseFingers; ++f) {
        const double gap = FingerClearance(
            Hand().fingers[f], Hand().palm_half_thickness_m, r.closed[f], size);
        EXPECT_GT(gap, -kApertureTol_m / 2)
            << GripPoseTypeName(type);  // ≤ 1 mm in
        EXPECT_LT(gap, kApertureTol_m) << GripPoseTypeName(type);  // touching
      }
    }
  }
}

TEST(GripPose, PreGraspPoseOpensWiderThanTheObject) {
  for (GripPoseType type : kRanged) {
    const double size = 0.04;
    const GripPoseResult r = GripPoseJob{type, size, &Table()}.Run();
    for (int f = 1; f < kPoseFingers; ++f) {
      EXPECT_GT(Aperture(r.open, f), Aperture(r.closed, f) + 0.005);
    }
  }
}

TEST(GripPose, SizesOutsideTheRangeClampToTheAuthoredPoses) {
  for (GripPoseType type : kRanged) {
    const GripPoseData& data = GetGripPoseData(type);
    const GripPoseResult small = GripPoseJob{type, 0.001, &Table()}.Run();
    const GripPoseResult big = GripPoseJob{type, 0.5, &Table()}.Run();
    EXPECT_FALSE(small.in_range);
    EXPECT_FALSE(big.in_range);
    EXPECT_EQ(small.closed[2].flex_deg, data.closed[2].flex_deg);
    EXPECT_EQ(big.closed[2].flex_deg, data.open[2].flex_deg);
  }
}

TEST(GripPose, WithoutATableLerpsByTheAuthoredApertures) {
  const GripPoseData& data = GetGripPoseData(GripPoseType::kCylinder);
  const double mid = 0.5 * (data.closed_aperture_m + data.open_aperture_m);
  const GripPoseResult r = GripPoseJob{GripPoseType::kCylinder, mid}.Run();
  const HandPose half = LerpHandPose(data.closed, data.open, 0.5);
  for (int f = 0; f < kPoseFingers; ++f) {
    for (int k = 0; k < kPoseKnuckles; ++k) {
      EXPECT_NEAR(r.closed[f].flex_deg[k], half[f].flex_deg[k], 1e-9);
    }
  }
}

TEST(GripPose, ButtonAndFlatAreRigidWithNoOpeningPhase) {
  for (GripPoseType type : {GripPoseType::kButton, GripPoseType::kFlat}) {
    const GripPoseResult r = GripPoseJob{type, 0.05, &Table()}.Run();
    EXPECT_TRUE(r.rigid);
    for (int f = 0; f < kPoseFingers; ++f) {
      EXPECT_EQ(r.open[f].flex_deg, r.closed[f].flex_deg);
    }
  }
  const HandPose& point = GetGripPoseData(GripPoseType::kButton).closed;
  EXPECT_EQ(point[1].flex_deg, kPointingIndexFlexDeg);
  EXPECT_DOUBLE_EQ(
      point[1].flex_deg[0] + point[1].flex_deg[1] + point[1].flex_deg[2],
      kButtonTiltDeg);
}

// SPEC §5: only button and flat have no opening phase; the edge's pinch
// and its opening are the same at every size (SPEC §4 rule 4).
TEST(GripPose, TheEdgeOpensBeforeItPinchesAtEverySize) {
  const GripPoseData& data = GetGripPoseData(GripPoseType::kEdge);
  for (double size : {0.0, 0.0008, 0.05}) {
    const GripPoseResult r = GripPoseJob{GripPoseType::kEdge, size}.Run();
    ASSERT_EQ(r.status, IkStatus::kOk);
    EXPECT_FALSE(r.rigid);
    for (int f = 0; f < kPoseFingers; ++f) {
      EXPECT_EQ(r.closed[f].flex_deg, data.closed[f].flex_deg);
      EXPECT_EQ(r.open[f].flex_deg, data.open[f].flex_deg);
    }
  }
  // open: the thumb swung off the index (more palmar abduction) and the
  // index less flexed than in the pinch
  EXPECT_GT(data.open[0].abd_deg, data.closed[0].abd_deg + 20);
  EXPECT_LT(data.open[1].flex_deg[1], data.closed[1].flex_deg[1]);
}

TEST(GripPose, ValidateRefusesNegativeOrNaNSizes) {
  EXPECT_FALSE((GripPoseJob{GripPoseType::kSphere, -0.01}.Validate()));
  EXPECT_FALSE((GripPoseJob{GripPoseType::kSphere,
                            std::numeric_limits<double>::quiet_NaN()}
                    .Validate()));
  GripApertureTable empty;
  EXPECT_FALSE((GripPoseJob{GripPoseType::kSphere, 0.05, &empty}.Validate()));
  EXPECT_EQ((GripPoseJob{GripPoseType::kSphere, -1}.Run().status),
            IkStatus::kInvalidInput);
}

TEST(GripPose, StraightFingersEncloseNothing) {
  FingerAngles straight;
  EXPECT_DOUBLE_EQ(FingerAperture(Hand().fingers[2], 0.015, straight), 1.0);
}

}  // namespace
}  // namespace objik::ik
