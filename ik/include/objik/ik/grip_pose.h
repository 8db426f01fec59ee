// Grip poses (SPEC §5): the six finger poses as data, their fit to a
// primitive's size value through a planar aperture model, and their
// application to any hand (0-5 fingers, 1-3 knuckles) from the thumb outward.
#ifndef OBJIK_IK_GRIP_POSE_H_
#define OBJIK_IK_GRIP_POSE_H_

#include <array>

#include "objik/ik/body_axes.h"
#include "objik/ik/types.h"

namespace objik::ik {

// The six grip poses: one per primitive plus the flat hand (SPEC §5).
enum class GripPoseType { kCylinder, kSphere, kBox, kEdge, kButton, kFlat };

// Returns "cylinder", "sphere", "box", "edge", "button" or "flat".
const char* GripPoseTypeName(GripPoseType type);

// Poses are authored for 5 fingers x 3 knuckles (SPEC §5), thumb first.
inline constexpr int kPoseFingers = 5;
// Knuckles per authored finger (SPEC §5).
inline constexpr int kPoseKnuckles = 3;

// Index-finger flexion of the pointing (button) pose, MCP/PIP/DIP [deg]. It
// sums to the 45° tilt of the button's long axis (SPEC §4 rule 5), so the
// last phalanx is parallel to the button normal.
inline constexpr std::array<double, 3> kPointingIndexFlexDeg{15, 20, 10};

// Pre-grasp opening (SPEC §5 "a scaled value ... a little wider"): the open
// pose wraps size × kPreGraspScale + kPreGraspMargin_m.
inline constexpr double kPreGraspScale = 1.2;      // SPEC §5
inline constexpr double kPreGraspMargin_m = 0.01;  // SPEC §5

// One finger of a pose [deg]. Flexion per knuckle, + = toward the palm (for
// the thumb: knuckle 0 is the CMC, flexing across the palm toward the little
// finger). abd_deg turns knuckle 0 sideways: fingers + = away from the middle
// finger (the middle finger: + = radial); thumb + = palmar abduction.
struct FingerAngles {
  std::array<double, kPoseKnuckles> flex_deg{0, 0, 0};
  double abd_deg = 0;
};

// A whole-hand pose, thumb first: (kPoseFingers).
using HandPose = std::array<FingerAngles, kPoseFingers>;

// One grip pose as authored data (SPEC §5).
struct GripPoseData {
  GripPoseType type = GripPoseType::kFlat;
  bool rigid = true;  // button and flat: one pose, no opening phase
  // The poses fit the primitive's size (cylinder, sphere, box). The edge's
  // are the same at every size (SPEC §4 rule 4), but it opens before it
  // pinches: only button and flat have no opening phase (SPEC §5).
  bool sized = false;
  HandPose closed;  // maximally closed (rigid: the pose; edge: the pinch)
  HandPose open;    // maximally open (rigid: equal to `closed`)
  // Apertures the two poses enclose on the reference hand
  // (HumanoidHandGeometry) [m]; 0 for unsized poses.
  double closed_aperture_m = 0;
  double open_aperture_m = 0;
};

// The authored data of a pose (static storage, never null).
const GripPoseData& GetGripPoseData(GripPoseType type);

// Per-knuckle linear interpolation a + t (b - a), t unclamped.
HandPose LerpHandPose(const HandPose& a, const HandPose& b, double t);

// One finger in its flexion plane, for the aperture model.
struct FingerGeometry {
  std::array<double, kPoseKnuckles> len_m{0, 0, 0};  // phalanges, base → tip
  std::array<double, kPoseKnuckles> pad_m{0, 0, 0};  // phalanx radii [m]
  // Contact point (SPEC §4: 75 % hand length from the wrist) along the hand
  // long axis, measured from this finger's base knuckle [m].
  double contact_from_base_m = 0;
};

// A hand for the aperture model. Finger bones lie on the palm mid-plane.
struct HandGeometry {
  std::array<FingerGeometry, kPoseFingers> fingers;  // thumb first
  double palm_half_thickness_m = 0;  // bone plane → palm surface [m]
};

// The hand of scenes/humanoid_body.xml (phalanx lengths and capsule radii,
// palm 0.03 m thick, hand length 0.189 m).
HandGeometry HumanoidHandGeometry();

// Aperture model (planar forward kinematics): the diameter [m] of the largest
// circle that touches the palm surface at the contact point, from the palm
// side, without cutting the finger's phalanx capsules. 1 m when the finger
// does not enclose anything. Not for the thumb.
double FingerAperture(const FingerGeometry& finger,
                      double palm_half_thickness_m, const FingerAngles& pose);

// Smallest gap [m] between the phalanx capsules and the circle of the given
// diameter touching the palm at the contact point; negative = sinking in.
double FingerClearance(const FingerGeometry& finger,
                       double palm_half_thickness_m, const FingerAngles& pose,
                       double diameter_m);

// Number of lerp samples per finger in a GripApertureTable.
inline constexpr int kApertureSamples = 33;

// Aperture of each non-rigid pose's lerp (closed → open) per finger, sampled
// at t = i / (kApertureSamples - 1). Built once per hand.
struct GripApertureTable {
  bool valid = false;
  // [pose: cylinder, sphere, box][finger][sample] [m]; the thumb row unused.
  std::array<std::array<std::array<double, kApertureSamples>, kPoseFingers>, 3>
      aperture_m{};
};

// Samples the aperture model of every non-rigid pose for `hand`.
GripApertureTable BuildGripApertureTable(const HandGeometry& hand);

// Result of GripPoseJob::Run.
struct GripPoseResult {
  IkStatus status = IkStatus::kInvalidInput;
  bool rigid = true;     // no opening phase (open == closed)
  bool in_range = true;  // size within every finger's aperture range
  HandPose closed;       // wraps the primitive (SPEC §5)
  HandPose open;         // pre-grasp opening, a little wider
};

// Fits a grip pose to a primitive's size value (SPEC §5).
struct GripPoseJob {
  GripPoseType type = GripPoseType::kCylinder;
  double size_m = 0;  // cylinder/sphere diameter, box shortest edge [m], >= 0
  // Per-hand apertures; nullptr = lerp by the authored reference apertures
  // (the thesis's method). With a table each finger gets the lerp parameter
  // at which its modelled aperture equals the size.
  const GripApertureTable* table = nullptr;

  // True when size_m is finite and >= 0 and `table` (if given) is valid.
  bool Validate() const;
  // Never throws, never allocates.
  GripPoseResult Run() const;
};

// Rest data of one finger bone, in the hand frame H.
struct FingerBoneRest {
  Vec3 dir_H{0, 0, -1};   // bone origin → next bone (or tip), unit
  Quat R_HB{1, 0, 0, 0};  // bone frame in the hand frame, rest pose
};

// The fingers of a hand (ArmBones::fingers order: thumb first).
struct HandFingerRig {
  int finger_count = 0;  // fingers in use, 0..kPoseFingers (more: host drops)
  std::array<int, kPoseFingers> knuckle_count{};  // 0..kPoseKnuckles each
  std::array<std::array<FingerBoneRest, kPoseKnuckles>, kPoseFingers> bones;
};

// Result of ApplyGripPoseJob::Run.
struct FingerRotations {
  IkStatus status = IkStatus::kInvalidInput;
  int finger_count = 0;                           // as the rig
  std::array<int, kPoseFingers> knuckle_count{};  // as the rig
  std::array<int, kPoseFingers> source_finger{};  // authored finger used
                                                  // (-1 = merged rest)
  // Rotation per bone, in the bone's own frame, to compose onto its rest
  // rotation: R_PB = R_PB_rest * q_B[f][k]. Identity where unused.
  std::array<std::array<Quat, kPoseKnuckles>, kPoseFingers> q_B;
};

// Maps a pose onto a hand (SPEC §5): flexion about each knuckle's axis
// derived from the hand frame (fingers curl away from the back of the hand).
// A hand with n < 5 fingers takes the authored fingers from the thumb outward
// and its last finger gets the mean of the remaining ones (3 fingers: thumb,
// index, merged rest); missing knuckles are skipped; no fingers: nothing.
struct ApplyGripPoseJob {
  HandPose pose;              // e.g. GripPoseResult::closed
  Vec3 hand_long_H{1, 0, 0};  // ArmRig::hand_long_H, unit
  Vec3 hand_back_H{0, 1, 0};  // ArmRig::hand_back_H, unit, ⟂ long
  HandFingerRig fingers;

  // True when the axes are unit and orthogonal, the counts are in range and
  // every used rest direction and rotation is finite and unit.
  bool Validate() const;
  // Never throws, never allocates.
  FingerRotations Run() const;
};

}  // namespace objik::ik

#endif  // OBJIK_IK_GRIP_POSE_H_
