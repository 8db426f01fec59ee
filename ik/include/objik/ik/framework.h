// The framework of SPEC §2: owns every running interaction (one solver per
// character–object–arm), addressed by an integer id. The host calls
// Update(dt) once per frame after its own animation and physics.
#ifndef OBJIK_IK_FRAMEWORK_H_
#define OBJIK_IK_FRAMEWORK_H_

#include <cmath>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "objik/ik/arm_ik.h"
#include "objik/ik/character.h"
#include "objik/ik/object.h"
#include "objik/ik/reach_motion.h"
#include "objik/ik/types.h"

namespace objik::ik {

// The actions of SPEC §2 (§5.4.1). Release is TerminateInteraction.
enum class Action { kGrab, kHold, kCarry, kCarrySteady, kCarryAsIs };

// Returns "grab", "hold", "carry", "carry_steady" or "carry_as_is".
const char* ActionName(Action action);

// When the arm solution is recomputed (SPEC §8).
enum class RecomputePolicy {
  kThesisRules,  // phase 1 never, phase 2 measure/threshold/counter, else on
                 // any change
  kEveryFrame,   // every frame of every phase (for comparisons)
};

// Severity of a log message.
enum class LogLevel { kInfo, kWarning, kError };

// Returns "info", "warning" or "error".
const char* LogLevelName(LogLevel level);

// Where the framework's messages go (the host may route them to stderr or a
// logging library); none by default. Each message starts with its level in
// brackets, e.g. "[warning] interaction 2: ...".
using LogSink = std::function<void(LogLevel level, const std::string& message)>;

// Phase 2 change measure = |Δp_object| + |Δp_shoulder| + kRotationToMeters ×
// (Δangle_object + Δangle_body) [m], against the state of the last solve.
inline constexpr double kRotationToMeters = 0.3;  // SPEC §8 (a lever arm)
// Above: recompute at once (SPEC §8 threshold).
inline constexpr double kRecomputeThreshold_m = 0.01;  // SPEC §8
// Below the threshold, a change recomputes after this many frames.
inline constexpr int kRecomputeFrames = 5;  // SPEC §8 frame counter
// Anything above this counts as a change (phase 3, HOLD, CARRY).
inline constexpr double kAnyChange_m = 1e-9;
// Fingers opening / closing again while holding [s] (SPEC §2 out of reach).
inline constexpr double kFingerChange_s = 0.2;
// Consecutive frames of bad input (NaN poses) after which an interaction is
// ended (STYLE.md tier 2: severe errors end it).
inline constexpr int kMaxBadFrames = 10;
// CARRY with BOTH: the object's contact midpoint sits this far in front of
// and below the shoulders' midpoint (× upper + forearm length).
inline constexpr double kBothCarryForward = 0.55;  // SPEC §2 "suitable"
inline constexpr double kBothCarryDown = 0.3;      // SPEC §2 "suitable"

// Where one arm of an interaction touches its object, and where its hand
// is now (for palm-vs-contact errors). World frame; NaN before the grasp
// was solved.
struct ContactInfo {
  Arm arm = Arm::kRight;
  Vec3 p_WC{std::nan("")};             // contact point on the object now [m]
  Vec3 hand_long_W{std::nan("")};      // hand long axis target, unit
  Vec3 hand_back_W{std::nan("")};      // back-of-hand axis target, unit
  Vec3 p_WT{std::nan("")};             // wrist target for the contact [m]
  Vec3 p_W_palm{std::nan("")};         // palm point now (HandPosition) [m]
  Vec3 p_WW{std::nan("")};             // wrist now [m]
  Quat R_WH{1, 0, 0, 0};               // hand rotation now
  double palm_error_m = std::nan("");  // |p_W_palm - p_WC|
  // Largest angle between the hand's long / back axes now (rest-pose hand
  // axes of the skeleton, turned by R_WH) and their targets [deg].
  double axis_error_deg = std::nan("");
  // The alternative grip taken (GraspJob::variant; a GRAB of an object that
  // turns may move to another to stay on the face it took), -1 = none yet.
  int grip_variant = -1;
};

// A snapshot of one interaction for hosts and experiments.
struct InteractionInfo {
  bool alive = false;
  Action action = Action::kGrab;
  ReachPhase phase = ReachPhase::kDone;  // GRAB only
  bool reached = false;                  // the last solve reached its target
  bool grabbed = false;                  // HasGrabbed
  bool places_object = false;         // this interaction sets the object's pose
  int recomputes = 0;                 // arm solutions computed (all arms)
  double elapsed_s = 0;               // since NewInteraction
  std::string last_error;             // last running error, "" if none
  std::vector<ContactInfo> contacts;  // one per arm, right first
};

// Owns the interactions. Not thread-safe; characters and objects are not
// owned and must outlive the interactions that use them.
class Framework {
 public:
  Framework();
  ~Framework();
  Framework(const Framework&) = delete;
  Framework& operator=(const Framework&) = delete;

  // Starts an interaction (SPEC §2). Returns its id (>= 0), or a negative id
  // when refused (null pointers, skeleton not identified, object without
  // primitives, non-finite poses); RefusalReason tells why. An invalid
  // primitive index falls back to 0; duration [s] is the GRAB's length.
  // `grip_variant` >= 0 takes that alternative grip (GraspJob::variant;
  // one out of range falls back to the choice) instead of choosing the
  // first the arm can take (GripChoiceJob): a catcher that planned its
  // grip at the catch pose keeps it.
  int NewInteraction(Character* character, Object* object,
                     double duration = 0.6, Arm arm = Arm::kRight,
                     Action action = Action::kGrab, int primitive_index = 0,
                     int direction = 0, int left_primitive_index = -1,
                     int grip_variant = -1);
  // Why a negative id was refused ("" for other ids).
  std::string RefusalReason(int id) const;
  // True once the hand closed on the object (stays true).
  bool HasGrabbed(int id) const;
  // Switches a running interaction; false for a dead id.
  bool SetAction(int id, Action action);
  // From the next solve on, the GRAB's arms take the alternative grip
  // (GraspJob::variant) whose hand axes lie nearest `long_O` and `back_O`
  // (unit, in the object frame; NearestGraspVariant) at every solve: a
  // catcher keeps the face and side of a box it planned to catch at, as
  // the box turns on its way there. False for a dead id, another action
  // or axes not unit.
  bool SetGripReference(int id, const Vec3& long_O, const Vec3& back_O);
  // Stops sending bones; the host blends back; IKStopCarrying when the
  // object is no longer placed. False for a dead id.
  bool TerminateInteraction(int id);
  // Object (its nearest primitive's wrist target) within reach of that
  // shoulder (BOTH: of both). False when the character cannot be identified.
  bool IsInReach(Character* character, Object* object, Arm arm);
  // Palm point of the (right, for BOTH) hand; the wrist when the hand has
  // no fingers; NaN for a dead id.
  Vec3 HandPosition(int id) const;
  // Advances every interaction by dt [s] and sends the bones. Never throws.
  void Update(double dt);

  // Recompute rules (SPEC §8).
  void SetRecomputePolicy(RecomputePolicy policy);
  // Arm solver used for every solve (analytic by default).
  void SetIkMethod(IkMethod method);
  // Sink for running errors and notes.
  void SetLogSink(LogSink sink);
  // State of an interaction (alive = false for a dead or refused id).
  InteractionInfo Info(int id) const;
  // Arm solutions computed by all interactions so far.
  int TotalRecomputes() const;

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace objik::ik

#endif  // OBJIK_IK_FRAMEWORK_H_
