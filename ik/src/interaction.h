// Internal state of the framework's interactions (SPEC §2, §7, §8).
#ifndef OBJIK_IK_SRC_INTERACTION_H_
#define OBJIK_IK_SRC_INTERACTION_H_

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "objik/ik/arm_output.h"
#include "objik/ik/framework.h"
#include "objik/ik/grasp.h"
#include "objik/ik/reach_motion.h"
#include "objik/ik/skeleton.h"

namespace objik::ik::internal {

// A registered character: identified once (SPEC §3).
struct CharacterEntry {
  Character* character = nullptr;
  Skeleton skeleton;
  ArmOutputRig arms[2];  // by ArmIndex
};

// What the solver reads each frame.
struct Sensed {
  Vec3 p_WO{0.0};
  Quat R_WO{1, 0, 0, 0};
  Vec3 p_WS{0.0};               // shoulder
  Quat R_WA{1, 0, 0, 0};        // arms bone (body rotation)
  Quat R_W_parent{1, 0, 0, 0};  // upper arm's parent
  BodyAxes axes;
};

// The contact frame glued to the object (object frame O).
struct Glue {
  Vec3 p_OC{0.0};
  Vec3 long_O{1, 0, 0};
  Vec3 back_O{0, 1, 0};
};

// One arm of an interaction.
struct ArmSolver {
  Arm arm = Arm::kRight;
  int primitive = 0;
  int direction = 0;
  int grip_variant = -1;   // GraspJob::variant chosen at the GRAB's start
                           // (GripChoiceJob); -1 = choose on the next solve
  int fixed_variant = -1;  // the variant NewInteraction was given, or -1
  bool glued = false;      // `glue` holds this GRAB's grip: a later solve
                           // whose grip jumped takes the alternative
                           // nearest it (NearestGraspVariant)
  // Framework::SetGripReference: every solve takes the alternative nearest
  // these hand axes (object frame).
  bool has_grip_ref = false;
  Vec3 ref_long_O{0.0};
  Vec3 ref_back_O{0.0};
  const ArmOutputRig* rig = nullptr;
  double swivel_hint_deg = std::nan("");  // the last target's swivel
                                          // (ArmSwivelJob::hint_deg)
  double swivel_step_deg = std::nan("");  // and its change on that solve
                                          // (ArmSwivelJob::hint_step_deg)
  int swivel_misses = 0;       // HOLD solves in a row where no swivel fitted
  GraspResult grasp;           // latest, world
  Glue glue;                   // contact frame in the object frame
  SlotRotations open, closed;  // finger slots of the grip pose
  ReachMotion motion;
  SlotRotations sent;  // last values sent (all slots)
  bool reached = false;
  Vec3 p_start_wrist{0.0};  // wrist when the GRAB began
  Vec3 p_start_palm{0.0};   // palm when the GRAB began
  Sensed snap;              // state of the last solve (change measure)
  bool moved_in_pull = false;
  bool force_solve = false;  // HOLD: solve on the next frame whatever moved
  int counter = 0;           // frames since a small change (phase 2)
  // finger change while holding (SPEC §2 out of reach)
  bool fingers_shut = false;
  SlotRotations finger_from, finger_to;
  double finger_t0 = -1;
  // CARRY_AS_IS: frozen slots and the object in the hand frame
  SlotRotations frozen;
  Quat R_HO{1, 0, 0, 0};
  Vec3 p_HO{0.0};
};

// One interaction (1 or 2 arms under one id).
struct Interaction {
  int id = 0;
  CharacterEntry* ch = nullptr;
  Object* object = nullptr;
  double duration = 0.6;
  Action action = Action::kGrab;
  bool both = false;
  std::vector<ArmSolver> arms;
  double t = 0;
  bool alive = true;
  bool grabbed = false;
  bool places = false;  // set by the framework each frame
  int recomputes = 0;
  int bad_frames = 0;
  std::string last_error;
  // CARRY_STEADY: the object at the switch and the placement then
  Quat R_WO_steady0{1, 0, 0, 0};
  Quat R_carry0{1, 0, 0, 0};  // the hand's parent bone at the switch
  Vec3 up0{0, 0, 1};
  // CARRY with BOTH: the object relative to the body frame
  Quat R_BO{1, 0, 0, 0};
};

// Shared context of one Update.
struct Context {
  RecomputePolicy policy = RecomputePolicy::kThesisRules;
  IkMethod method = IkMethod::kAnalytic;
  const LogSink* log = nullptr;
};

// Logs through the sink (if any).
void Log(const Context& ctx, LogLevel level, const std::string& message);

// The contact of one arm now (glued contact on the object as it is now).
ContactInfo ContactNow(const Interaction& in, const ArmSolver& s);
// Reads the state; false (with *why) for non-finite values.
bool Sense(const Interaction& in, const ArmSolver& s, Sensed* out,
           std::string* why);
// Computes the grasp of the solver's primitive; false on failure. With
// s->grip_variant < 0 the grip is chosen first (GripChoiceJob) and kept.
bool SolveGrasp(const Interaction& in, const Sensed& st, ArmSolver* s);
// How SolveArm moves an analytic swivel (ArmSwivelJob): `hint_deg` the same
// target's last swivel (NaN for a new target) and `hint_step_deg` its
// change on that solve (SwivelHint), `max_step_deg` the bound on
// a return to the rule's swivel from it (< 0: none), `search` false to try
// only the rule's swivel and the hint's bracket.
struct SwivelOptions {
  double hint_deg = std::nan("");
  double hint_step_deg = std::nan("");
  double max_step_deg = -1;
  bool search = true;
};
// The options of a re-solve of the target s solved last (its swivel and
// that swivel's step as the hint).
SwivelOptions SwivelHint(const ArmSolver& s);
// Keeps `swivel_deg`, the swivel of a solve, as the next solve's hint.
void KeepSwivel(double swivel_deg, ArmSolver* s);
// Solves the arm for a wrist target with the given hand axes; analytic
// solves move the swivel to where the joints take the pose (ArmSwivelJob),
// its ArmExcessDeg in *excess_deg when given (0 for the other methods).
ArmIkResult SolveArm(const Context& ctx, const Interaction& in,
                     const Sensed& st, const ArmSolver& s, const Vec3& p_WT,
                     const Vec3& long_W, const Vec3& back_W,
                     const SwivelOptions& swivel = {},
                     double* excess_deg = nullptr);
// The hand rotation the wrist's hinges can take for an arm solution: the
// best fit within their limits (SplitWrist), the solution's own when the
// split is exact or the hinges are unknown (interaction_press.cc).
Quat ReachableHand(const ArmOutputRig& rig, const ArmIkResult& ik);
// Button grasps: moves s->grasp's wrist target (and contact) so that the
// index fingertip of the hand the wrist can actually take lands on the
// button point p_WI (the thesis's wrist rule assumes the full rotation).
void AimFingertip(const Context& ctx, const Interaction& in, const Sensed& st,
                  ArmSolver* s);
// Fills the grip's open / closed finger slots from s->grasp.
void PlanFingers(ArmSolver* s);
// Stores the grasp's contact frame in the object frame.
void GlueGrasp(const Sensed& st, ArmSolver* s);
// The glued contact frame in world: contact, long, back.
void GluedWorld(const Sensed& st, const Glue& g, Vec3* p_WC, Vec3* long_W,
                Vec3* back_W);

// Plans (start = true) or re-plans the GRAB of one arm.
bool PlanGrab(const Context& ctx, Interaction* in, const Sensed& st,
              ArmSolver* s, bool start);
// One frame of GRAB for one arm; true once its fingers are closed.
bool StepGrab(const Context& ctx, Interaction* in, ArmSolver* s,
              const Sensed& st);
// One frame of HOLD for one arm (glued to the object).
void StepHold(const Context& ctx, Interaction* in, ArmSolver* s,
              const Sensed& st, bool force);
// One frame of CARRY / CARRY_STEADY / CARRY_AS_IS / BOTH carry.
void StepCarry(const Context& ctx, Interaction* in,
               const std::vector<Sensed>& st);
// At the end of a frame: a one-arm CARRY that places its object puts it on
// the hand again, where another interaction (a HOLD of the same arm, later
// in the frame) may have moved that hand since (kinematic mode: the arm
// moves at once). Nothing changes when the hand did not move.
void PlaceAtFrameEnd(Interaction* in);
// Prepares the carry state when an interaction switches to `action`.
void EnterAction(Interaction* in, Action action, const std::vector<Sensed>& st);

// Change measure of SPEC §8 between two states [m].
double ChangeMeasure(const Sensed& a, const Sensed& b);

}  // namespace objik::ik::internal

#endif  // OBJIK_IK_SRC_INTERACTION_H_
