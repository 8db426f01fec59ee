// The six grip poses of SPEC §5 as data.
//
// Sources: the thesis's photo series and the Karlsruhe fluidic hand's key
// grips (thesis §4.3) give the pose families; the numbers are ours. The
// finger (index..little) flexions of the cylinder, sphere and box poses were
// fitted offline to this project's hand (scenes/humanoid_body.xml phalanx
// lengths and capsule radii, contact at 75 % hand length, SPEC §4) with the
// aperture model of grip_pose_aperture.cc: on a 2° grid within the joint
// ranges (MCP 0-90, PIP 0-110, DIP 0-80) each finger's pose touches the
// target circle with every phalanx (sum of clearances minimal, none
// negative), closed for the smallest and open for the largest supported
// size; the aperture then grows monotonically along the lerp. Thumb, spread
// and the unsized poses (edge pinch, pointing index, flat hand) are set by
// eye within the humanoid's joint ranges.
#include "objik/ik/grip_pose.h"

namespace objik::ik {
namespace {

// Shorthand for one finger: MCP/PIP/DIP flexion and knuckle-0 abduction.
constexpr FingerAngles F(double mcp, double pip, double dip, double abd = 0) {
  return FingerAngles{{mcp, pip, dip}, abd};
}

// Cylinder (power grip), 2 cm .. 10 cm diameter.
constexpr double kCylinderClosedAperture_m = 0.02;  // SPEC §5 closed
constexpr double kCylinderOpenAperture_m = 0.10;    // SPEC §5 open

// Sphere (spread power grip), 3 cm .. 10 cm diameter.
constexpr double kSphereClosedAperture_m = 0.03;  // SPEC §5 closed
constexpr double kSphereOpenAperture_m = 0.10;    // SPEC §5 open

// Box (C grip around the shortest edge), 1 cm .. 8 cm.
constexpr double kBoxClosedAperture_m = 0.01;  // SPEC §5 closed
constexpr double kBoxOpenAperture_m = 0.08;    // SPEC §5 open

GripPoseData MakeRigid(GripPoseType type, const HandPose& pose) {
  GripPoseData data;
  data.type = type;
  data.rigid = true;
  data.closed = pose;
  data.open = pose;
  return data;
}

// Opens to `open` before it closes to `closed`, at every size.
GripPoseData MakeUnsized(GripPoseType type, const HandPose& closed,
                         const HandPose& open) {
  GripPoseData data = MakeRigid(type, closed);
  data.rigid = false;
  data.open = open;
  return data;
}

GripPoseData MakeRange(GripPoseType type, const HandPose& closed,
                       const HandPose& open, double closed_m, double open_m) {
  GripPoseData data;
  data.type = type;
  data.rigid = false;
  data.sized = true;
  data.closed = closed;
  data.open = open;
  data.closed_aperture_m = closed_m;
  data.open_aperture_m = open_m;
  return data;
}

// The box grip's open pose (its widest edge, kBoxOpenAperture_m).
constexpr HandPose kBoxOpen = {F(0, 0, 0, 40), F(8, 0, 38), F(6, 12, 32),
                               F(8, 2, 32), F(74, 30, 22)};

// Index 0..5 follows GripPoseType.
const std::array<GripPoseData, 6>& AllPoses() {
  static const std::array<GripPoseData, 6> kPoses = {
      MakeRange(GripPoseType::kCylinder,
                {F(40, 30, 30, 30), F(6, 14, 80), F(4, 34, 78), F(6, 14, 80),
                 F(26, 44, 32)},
                {F(10, 5, 5, 45), F(8, 0, 28), F(6, 10, 26), F(8, 0, 28),
                 F(84, 30, 22)},
                kCylinderClosedAperture_m, kCylinderOpenAperture_m),
      MakeRange(GripPoseType::kSphere,
                {F(30, 20, 20, 45), F(8, 0, 80, 10), F(6, 22, 70, 0),
                 F(8, 4, 72, 8), F(28, 60, 42, 15)},
                {F(5, 0, 5, 60), F(8, 0, 28, 15), F(6, 10, 26, 0),
                 F(8, 0, 28, 12), F(84, 30, 22, 20)},
                kSphereClosedAperture_m, kSphereOpenAperture_m),
      MakeRange(GripPoseType::kBox,
                {F(20, 10, 20, 10), F(0, 42, 76), F(0, 54, 80), F(2, 34, 80),
                 F(18, 40, 28)},
                kBoxOpen, kBoxClosedAperture_m, kBoxOpenAperture_m),
      // edge: card pinched between the thumb pad and the side of the
      // index; it opens as the box grip does for its widest edge (thesis
      // §5.5: the card's fingers open before they close)
      MakeUnsized(GripPoseType::kEdge,
                  {F(20, 10, 15, 5), F(30, 40, 20), F(35, 45, 25),
                   F(40, 50, 30), F(45, 55, 35)},
                  kBoxOpen),
      // button: pointing index, the other fingers in a fist, thumb over them
      MakeRigid(GripPoseType::kButton,
                {F(30, 30, 40, 20),
                 F(kPointingIndexFlexDeg[0], kPointingIndexFlexDeg[1],
                   kPointingIndexFlexDeg[2]),
                 F(80, 100, 60), F(85, 100, 60), F(90, 100, 60)}),
      // flat hand: everything straight, fingers together
      MakeRigid(GripPoseType::kFlat,
                {F(0, 0, 0), F(0, 0, 0), F(0, 0, 0), F(0, 0, 0), F(0, 0, 0)}),
  };
  return kPoses;
}

}  // namespace

const char* GripPoseTypeName(GripPoseType type) {
  switch (type) {
    case GripPoseType::kCylinder:
      return "cylinder";
    case GripPoseType::kSphere:
      return "sphere";
    case GripPoseType::kBox:
      return "box";
    case GripPoseType::kEdge:
      return "edge";
    case GripPoseType::kButton:
      return "button";
    case GripPoseType::kFlat:
      return "flat";
  }
  return "unknown";
}

const GripPoseData& GetGripPoseData(GripPoseType type) {
  const int index = static_cast<int>(type);
  return AllPoses()[index >= 0 && index < 6 ? index : 5];
}

HandPose LerpHandPose(const HandPose& a, const HandPose& b, double t) {
  HandPose out;
  for (int f = 0; f < kPoseFingers; ++f) {
    for (int k = 0; k < kPoseKnuckles; ++k) {
      out[f].flex_deg[k] =
          a[f].flex_deg[k] + t * (b[f].flex_deg[k] - a[f].flex_deg[k]);
    }
    out[f].abd_deg = a[f].abd_deg + t * (b[f].abd_deg - a[f].abd_deg);
  }
  return out;
}

HandGeometry HumanoidHandGeometry() {
  // scenes/humanoid_body.xml: wrist → MCP along the long axis, phalanges
  // (last = DIP → tip site), capsule radii; the palm box is 0.03 m thick.
  constexpr double kHandLen = 0.189;
  constexpr double kContact = 0.75 * kHandLen;  // SPEC §4 wrist rule
  HandGeometry hand;
  hand.palm_half_thickness_m = 0.015;
  hand.fingers[0] = {{0.0460, 0.0320, 0.0270}, {0.0115, 0.010, 0.009}, 0};
  hand.fingers[1] = {
      {0.042, 0.025, 0.020}, {0.009, 0.008, 0.0072}, kContact - 0.097};
  hand.fingers[2] = {
      {0.044, 0.026, 0.019}, {0.009, 0.0082, 0.0074}, kContact - 0.100};
  hand.fingers[3] = {
      {0.041, 0.025, 0.019}, {0.0088, 0.0078, 0.007}, kContact - 0.097};
  hand.fingers[4] = {
      {0.033, 0.019, 0.017}, {0.0078, 0.007, 0.0064}, kContact - 0.090};
  return hand;
}

}  // namespace objik::ik
