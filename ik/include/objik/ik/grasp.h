// The five grasp primitives (SPEC §4): for one arm, where the palm touches
// the primitive (contact point), the hand axes there, the grip pose with its
// size value, and the wrist target for the arm IK.
#ifndef OBJIK_IK_GRASP_H_
#define OBJIK_IK_GRASP_H_

#include <array>

#include "objik/ik/body_axes.h"
#include "objik/ik/grip_pose.h"
#include "objik/ik/primitive.h"
#include "objik/ik/types.h"

namespace objik::ik {

// Wrist target = contact − kWristBackFactor × hand_len × long
//                + kWristOutFactor × hand_thickness × back.
inline constexpr double kWristBackFactor = 0.75;  // SPEC §4
inline constexpr double kWristOutFactor = 0.5;    // SPEC §4

// Cylinder: pivot half way toward the elbow along the sideways-stretched arm
// and downward (the SPEC gives no amount down: we use the same half upper
// arm), then the long axis tilted 15° about the back-of-hand axis.
inline constexpr double kCylinderPivotOutFactor = 0.5;   // SPEC §4 (× upper)
inline constexpr double kCylinderPivotDownFactor = 0.5;  // SPEC §4 (× upper)
inline constexpr double kCylinderTiltDeg = 15;           // SPEC §4

// Sphere: pivot moved outward by half the upper arm; below shoulder height
// the long axis turns 15° backward about the thumb axis.
inline constexpr double kSpherePivotOutFactor = 0.5;  // SPEC §4 (× upper)
inline constexpr double kSphereBelowTiltDeg = 15;     // SPEC §4

// Box: hand span = 1.5 × hand length decides one hand or flat hands; one
// hand flexes 40° and abducts 15° ulnarly; flat hands slide toward the body
// when the box is deeper than 3 × hand length, to 1.5 × hand length deep.
inline constexpr double kHandSpanFactor = 1.5;  // SPEC §4
inline constexpr double kBoxFlexionDeg = 40;    // SPEC §4
inline constexpr double kBoxUlnarDeg = 15;      // SPEC §4
inline constexpr double kBoxDeepFactor = 3.0;   // SPEC §4 (× hand length)
inline constexpr double kBoxReachFactor = 1.5;  // SPEC §4 (× hand length)

// Edge: "a few degrees down" about the back-of-hand axis.
inline constexpr double kEdgeTiltDownDeg = 10;  // SPEC §4

// Button: the long axis is the normal turned 45° toward the shoulder.
inline constexpr double kButtonTiltDeg = 45;  // SPEC §4

// Validate: a primitive closer than this to the shoulder is refused [m].
inline constexpr double kMinShoulderDistance_m = 0.01;

// The index finger as the button primitive needs it (SPEC §4 rule 5), in the
// hand frame; defaults are the hand of scenes/humanoid_body.xml.
struct IndexFinger {
  std::array<double, 3> len_m{0.042, 0.025, 0.020};  // MCP→PIP→DIP→tip [m]
  std::array<double, 3> flex_deg =
      kPointingIndexFlexDeg;    // pointing pose;
                                // only PIP and DIP are used: the MCP angle
                                // follows from the 45° tilt
  double mcp_long_m = 0.097;    // wrist → MCP along the long axis [m]
  double mcp_radial_m = 0.021;  // wrist → MCP toward the thumb side [m]
  double mcp_back_m = 0;        // wrist → MCP toward the back of the hand [m]
};

// Result of GraspJob::Run. All vectors are world-frame unit vectors.
struct GraspResult {
  IkStatus status = IkStatus::kInvalidInput;
  GripPoseType pose = GripPoseType::kFlat;  // grip pose the primitive picks
  double size_m = 0;  // grip size value: cylinder/sphere diameter, box
                      // shortest edge; 0 for the unsized edge/button poses
  Vec3 p_WC{0.0};     // contact point (palm meets object), world [m]
  Vec3 hand_long_W{1, 0, 0};    // wrist → fingers
  Vec3 hand_back_W{0, 1, 0};    // out of the back of the hand, ⟂ long
  Vec3 hand_thumb_W{0, 0, 1};   // toward the thumb (radial), ⟂ both
  Vec3 p_WT{0.0};               // wrist target for the arm IK, world [m]
  Vec3 p_WI{0.0};               // button: index fingertip (= the button point);
                                // other primitives: = p_WC
  bool two_hands = false;       // box: flat-hand rule (shortest edge > span)
  bool depth_slid = false;      // box flat: contact slid toward the body
  bool normal_flipped = false;  // cylinder: axis flipped to point up
  bool below_shoulder = false;  // sphere: 15° tilt applied
};

// Computes how one arm grasps one primitive (SPEC §4).
struct GraspJob {
  Primitive primitive;        // in its object's frame O (sizes > 0)
  Vec3 p_WO{0.0};             // object position, world [m]
  Quat R_WO{1, 0, 0, 0};      // object rotation, world, unit
  Arm arm = Arm::kRight;      // kRight or kLeft
  BodyAxes axes;              // current body axes, world, unit, orthogonal
  Vec3 p_WS{0.0};             // this arm's shoulder, world [m]
  double upper_len = 0;       // shoulder → elbow [m], > 0
  double hand_len = 0;        // wrist → longest fingertip [m], > 0
  double hand_thickness = 0;  // palm thickness [m], >= 0
  // Cylinder: 0 = thumb up for the character, > 0 / < 0 = thumb along /
  // against the primitive's normal. Sphere: != 0 = the normal goes out
  // through the back of the hand. Ignored by the other primitives.
  int direction = 0;
  IndexFinger index;  // button only
  // Which of the alternative grips the SPEC §4 rules leave open
  // (GraspVariantCount): 0 = the rule's usual grip (the thesis's default),
  // in [0, GraspVariantCount(*this)). GripChoiceJob picks one the arm can
  // take (grasp_choice.h).
  int variant = 0;

  // True when every input is finite, the quaternions unit, the body axes
  // unit and orthogonal, the lengths positive, the primitive's sizes > 0,
  // the primitive not at the shoulder (kMinShoulderDistance_m), the
  // shoulder not inside the primitive and `variant` in range.
  bool Validate() const;
  // Never throws, never allocates. kInvalidInput when Validate() fails.
  GraspResult Run() const;
};

// Cylinder alternatives (thesis §5.3.1 gives the 15° tilt's angle, not its
// side, and moves the pivot "downward" by no stated amount): the tilt toward
// the little finger or the thumb, times these pivot drops (× upper arm; the
// first is the usual one).
inline constexpr int kCylinderTiltSides = 2;
inline constexpr std::array<double, 3> kCylinderPivotDrops{
    kCylinderPivotDownFactor, 0.0, 2 * kCylinderPivotDownFactor};

// Box one-hand alternatives (thesis §5.3.3: "in most cases" along the
// longest edge, and "whether the hand grips from above or from below" —
// usually thumb up): the long axis along the longest or the middle edge,
// pointing away from the body or flipped (the grip from the other side);
// then the same four on the face farther from the shoulder, which SPEC §4
// rule 3 does not allow, for when no grip of the near face fits.
inline constexpr int kBoxOneHandVariants = 8;

// How many alternative grips the SPEC §4 rules allow for this job's
// primitive (1 when they leave no freedom: sphere, edge, button, flat box).
int GraspVariantCount(const GraspJob& job);

// The alternative (GraspJob::variant) whose hand axes, in the object frame,
// lie nearest `long_O` and `back_O` (an earlier grip's, R_WO⁻¹ · world):
// the variant that keeps a grip on the same face and side of an object that
// has turned, where the rules' choices (the face nearer the shoulder, the
// fingers away from the body) would jump to another. `job.variant` when it
// is as near as any (to rounding) or no alternative is valid (Validate).
int NearestGraspVariant(const GraspJob& job, const Vec3& long_O,
                        const Vec3& back_O);

// The thumb (radial) axis of a hand with these long and back axes: right
// hand back × long, left hand long × back (mirror images).
Vec3 HandThumbAxis(Arm arm, const Vec3& hand_long, const Vec3& hand_back);

}  // namespace objik::ik

#endif  // OBJIK_IK_GRASP_H_
