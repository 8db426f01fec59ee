// Interception choice for catching (SPEC §9; issue 6 §4), engine-free.
//
// Given a fitted flight (trajectory.h) and the two arms (reach sphere, palm
// now, grasp geometry), InterceptJob picks where and when to catch: a time
// t_c on the predicted path and an arm such that
//   * the whole catch corridor lies inside that arm's reach sphere and in
//     front of the body: the ready point where the hand waits, the catch
//     point, and the ride-down after it (see CatchSchedule);
//   * the GRAB can make it: started no earlier than now, its arm phase
//     brings the palm to the ready point (MinGrabDuration) and its closing
//     phase holds the ramp and the match (ClosingGrabDuration), the ramp
//     at the hand acceleration CatchLimits allow (MatchSchedule);
//   * the primitive's grip (GraspJob at the predicted pose at t_c, any of
//     its alternatives, GraspVariantCount; for a sphere the catch grip of
//     catch_grip.h) has the palm facing the incoming object (the hand's
//     approach side) and the arm can take it: the wrist angles at the
//     rule's swivel inside the wrist range, and with the arm's hinges
//     given, those hinges taking the hand at the swivel the framework
//     chooses. The plan names the alternative, and the catcher hands it to
//     NewInteraction, so the arm takes the grip that was checked.
// No feasible candidate = refuse the throw (no attempt). Of the feasible
// ones the best scores: a roomy corridor, then time to spare, less the
// shoulder rate the catch asks (InterceptOptions::shoulder_rate_weight_m).
//
// Why a corridor and not a point: a catch counts only when the hand moves
// with the object (relative speed < 1 m/s, issue 6 §4), so the hand waits
// on the path ahead of the object, accelerates along it so that it matches
// the object's velocity when they meet (t_match), moves with it while the
// fingers close (t_c), then rides the object down to rest. The hand's
// place on the path is the object's predicted place at a virtual time σ(t)
// (CatchSchedule). The same corridor test labels a throw catchable
// (MatchableJob, used by sim::Thrower), so the catcher refuses what no hand
// with these limits could catch.
#ifndef OBJIK_IK_INTERCEPT_H_
#define OBJIK_IK_INTERCEPT_H_

#include <array>
#include <vector>

#include "objik/ik/arm_ik.h"
#include "objik/ik/arm_output.h"
#include "objik/ik/body_axes.h"
#include "objik/ik/primitive.h"
#include "objik/ik/trajectory.h"
#include "objik/ik/types.h"

namespace objik::ik {

// Peak palm speed of a fast human reach [m/s] (catching reaches reach
// 3-5 m/s; we take the middle).
inline constexpr double kCatchPeakSpeed_mps = 6.0;
// Shortest GRAB the catcher starts [s] (human reaction-to-contact minimum).
inline constexpr double kMinCatchGrab_s = 0.2;
// Release to the earliest start of a catching motion [s]: human visual
// reaction time to a thrown object (the catcher may not start before it).
inline constexpr double kCatchReaction_s = 0.2;
// Palm path length over the straight distance (the pull-in of SPEC §7).
inline constexpr double kReachPathFactor = 1.25;
// Peak speed over mean speed of a minimum-jerk profile (15/8).
inline constexpr double kMinimumJerkPeakRatio = 1.875;
// Peak of a smoothstep ramp's derivative over its mean (3/2).
inline constexpr double kSmoothstepPeakRatio = 1.5;

// The virtual time σ(t) the hand follows along the predicted path: the
// hand (its contact point) is where the object will be at σ(t).
//   t <= t_arm:          σ = sigma_ready (the hand waits at the ready point)
//   t_arm .. t_match:    σ' rises 0 → 1 (smoothstep), σ(t_match) = t_match:
//                        the object reaches the palm with the hand's speed
//   t_match .. t_catch:  σ = t (hand and object move together while the
//                        fingers finish closing around it)
//   t_catch .. t_stop:   σ' falls 1 → 0 (smoothstep): ride-down
//   t >= t_stop:         σ = sigma_stop
// A smoothstep ramp has mean ½, so sigma_ready = t_match − ½ (t_match −
// t_arm) and sigma_stop = t_catch + ½ (t_stop − t_catch). t_match < 0
// means t_match = t_catch (no matched window).
struct CatchSchedule {
  double t_arm = 0;     // the hand has arrived at the ready point [s]
  double t_catch = 0;   // the fingers are closed (HasGrabbed) [s]
  double t_stop = 0;    // the hand is at rest again [s]
  double t_match = -1;  // hand and object meet, equal velocities [s]

  // σ(t) [s]; `rate` (σ') and `accel` (σ'' [1/s]) when not null.
  double Sigma(double t, double* rate = nullptr, double* accel = nullptr) const;
  double match() const { return t_match < 0 ? t_catch : t_match; }
  double sigma_ready() const { return match() - 0.5 * (match() - t_arm); }
  double sigma_stop() const { return t_catch + 0.5 * (t_stop - t_catch); }
};

// Shortest GRAB [s] that carries the palm `distance_m` (straight line) to a
// point: the arm phase (kArmEndFraction of the GRAB, SPEC §7) follows a
// minimum-jerk profile along a path kReachPathFactor longer, whose peak
// speed may not exceed `peak_speed_mps`; at least `min_s`.
double MinGrabDuration(double distance_m,
                       double peak_speed_mps = kCatchPeakSpeed_mps,
                       double min_s = kMinCatchGrab_s);

// What a catching hand can do (catch-specific, beyond the thesis): the
// bounds of the velocity-matching corridor. A catch counts only when the
// hand moves with the object (issue 6 §4: < 1 m/s relative), so the hand
// must reach the object's speed and stop again inside its reach. Human
// hands peak near 100-200 m/s² in the fastest arm motions (throwing,
// striking); we allow the upper end, as the velocity match asks
// more of a catcher than human catching (which absorbs the impact).
struct CatchLimits {
  double max_accel_mps2 = 150;   // peak hand acceleration, speeding up
  double stop_accel_mps2 = 150;  // peak deceleration of the ride-down
  double min_stop_s = 0.05;      // shortest ride-down [s]
  double match_s = 0.03;   // hand moves with the object before the closing [s]
  double margin_m = 0.01;  // corridor this far inside the reach sphere
  double min_forward_m = 0.10;    // corridor this far in front of the shoulder
  double corridor_step_s = 0.01;  // corridor sampling in σ [s]
};

// The schedule of a catch closing at t_catch on an object moving at
// `speed_mps`: the shortest ramp and ride-down the limits allow.
CatchSchedule MatchSchedule(double t_catch, double speed_mps,
                            const CatchLimits& limits);

// The shortest GRAB whose closing phase (the last 1 − kArmEndFraction of
// it, SPEC §7, where the hand follows its target frame by frame) covers the
// schedule's ramp and match: (t_catch − t_arm) / (1 − kArmEndFraction) [s].
double ClosingGrabDuration(const CatchSchedule& schedule);

// Smallest clearance of the corridor (the path from σ_ready to σ_stop) from
// the limits of one arm's reach: `margin_m` inside `reach` and
// `min_forward_m` in front of the shoulder p_WS along `forward_W` (unit)
// [m] (< 0: some of it is out of reach).
double CorridorMargin(const BallisticPath& path, const CatchSchedule& schedule,
                      const Sphere& reach, const Vec3& p_WS,
                      const Vec3& forward_W, const CatchLimits& limits);

// Whether a flight can be caught by a hand with `limits` on either arm
// (shoulders at the sphere centres, body facing forward_W): some catch time
// in [t_begin, t_end] has a corridor inside that arm's reach, and a GRAB
// started at or after t_earliest_start makes it (its closing phase covers
// the ramp and match; with palms given, its arm phase also brings that
// palm to the ready point, MinGrabDuration).
struct MatchableJob {
  const BallisticPath* path = nullptr;  // not owned
  std::array<Sphere, 2> arms;           // right, left reach spheres
  Vec3 forward_W{1, 0, 0};              // body forward (unit)
  bool has_palms = false;               // p_W_palm given
  std::array<Vec3, 2> p_W_palm{Vec3(0.0), Vec3(0.0)};  // palms at rest [m]
  double t_earliest_start = 0;                         // [s]
  double t_begin = 0, t_end = 0;  // catch times searched [s]
  CatchLimits limits;
  double peak_speed_mps = kCatchPeakSpeed_mps;  // MinGrabDuration
  double min_grab_s = kMinCatchGrab_s;
  double step_s = 0.01;  // catch time spacing [s]

  bool Run() const;
};

// The wrist angles an arm's joints allow, in ComputeWristAngles'
// conventions (arm_ik.h) [deg]. Default: unlimited.
struct WristRange {
  double ext_min_deg = -180, ext_max_deg = 180;      // extension (+)
  double ulnar_min_deg = -180, ulnar_max_deg = 180;  // ulnar deviation (+)
  double twist_max_deg = 180;                        // |twist|
};

// A copy of `rig` whose wrist and shoulder hinge limits (where described)
// are narrowed by `margin_deg` at each end (to their middle at most): the
// hinges InterceptArm::output checks a grip against with a margin.
ArmOutputRig NarrowedHinges(const ArmOutputRig& rig, double margin_deg);

// How far wrist angles lie outside a range (0 inside) [deg].
double WristExcessDeg(const WristRange& range, double ext_deg, double ulnar_deg,
                      double twist_deg);

// One arm as the interception sees it (world frame).
struct InterceptArm {
  Arm arm = Arm::kRight;      // kRight or kLeft
  Sphere reach;               // reach envelope of this arm (shoulder centre)
  Vec3 p_WS{0.0};             // shoulder (upper arm origin) [m]
  Vec3 p_W_palm{0.0};         // palm point now [m]
  BodyAxes axes;              // body axes now
  double upper_len = 0;       // [m] > 0 (GraspJob)
  double hand_len = 0;        // [m] > 0
  double hand_thickness = 0;  // [m] >= 0
  // With rig.fore_len > 0, a grip counts only when the arm IK (analytic)
  // reaches its wrist target with wrist angles inside `wrist` (a grip the
  // joints cannot take puts the palm far off the contact).
  ArmRig rig;
  WristRange wrist;
  // Optional (with rig): the arm's hinges as the framework drives them. A
  // grip then counts only when the arm reaches it with the hinges taking
  // the hand's pose at the swivel the framework would choose
  // (ArmSwivelJob, ArmExcessDeg 0), so a planned grip is one the arm can
  // follow; give them narrowed (NarrowedHinges) for a margin. Not owned.
  const ArmOutputRig* output = nullptr;
  Quat R_W_parent{1, 0, 0, 0};  // the upper arm's parent bone, world
};

// Tuning of the interception choice.
struct InterceptOptions {
  double peak_speed_mps = kCatchPeakSpeed_mps;  // MinGrabDuration
  double min_grab_s = kMinCatchGrab_s;          // MinGrabDuration
  CatchLimits limits;                           // the corridor
  // Least cos(palm normal, −incoming direction). The hand moves with the
  // object and closes in on it palm first from the side (the catcher's
  // lateral gap), so the palm may turn well away from the flight: over
  // seeds 1-3 (120 throws each) the dynamic catcher held 73 / 75 / 70 of
  // 252 catchable throws at −0.3 / −0.6 / −1, the kinematic 85 / 94 at
  // −0.3 / −0.6, with noise 63 / 65 at −0.3 / −0.6.
  double min_approach_cos = -0.6;
  // Wrist angles this far inside WristRange (the catcher narrows the hinges
  // by it too) [deg]. A margin refuses grips the arm takes at its limits:
  // over seeds 1-3 (120 throws each) the dynamic catcher held 64 / 69 /
  // 71 / 72 / 73 of 252 catchable throws at 8 / 5 / 2.5 / 1 / 0, the
  // kinematic 83 at 5 and 85 at 0, with noise 50 at 5 and 52 at 0.
  double wrist_margin_deg = 0;
  // Score cost per rad/s of InterceptPlan::shoulder_rate_radps [m]. A hand
  // that moves with the object near the shoulder must turn the arm fast
  // (a dynamic arm saturates and lags): over seeds 1-3 (120 throws each)
  // the dynamic catcher held 75 / 79 / 80 / 80 / 77 of 252 catchable
  // throws at 0 / 0.002 / 0.005 / 0.01 / 0.02, the kinematic 94 / 98 at
  // 0 / 0.005, with noise 65 / 68 at 0 / 0.005.
  double shoulder_rate_weight_m = 0.005;
  double step_s = 0.01;    // spacing of the candidate catch times [s]
  double horizon_s = 1.5;  // candidates up to now + horizon [s]
};

// Why a plan has no catch.
enum class InterceptStatus {
  kOk,
  kNoFeasiblePoint,  // no time/arm/grip satisfies every condition
  kInvalidInput,     // bad fit, arms or options (Validate)
};

// The first condition a candidate fails, in the order they are checked:
// the GRAB's start (time), the corridor inside reach, a grip the arm takes,
// the palm facing the flight. Later values got further.
enum class InterceptFailure {
  kTime,      // the GRAB would have had to start before now
  kReach,     // the corridor leaves the arm's reach (or the body's front)
  kGrip,      // no grip of the object the arm takes at the catch
  kApproach,  // the grips the arm takes turn the palm from the flight
  kNone,      // every condition holds
};

// One evaluated (arm, catch time) pair.
struct InterceptPlan {
  InterceptStatus status = InterceptStatus::kNoFeasiblePoint;
  // Evaluate: the first condition this plan fails. Run without a catch:
  // the furthest any candidate got (why the throw is refused).
  InterceptFailure failure = InterceptFailure::kTime;
  int arm = -1;           // index into InterceptJob::arms
  int primitive = 0;      // primitive index of the grip
  int direction = 0;      // its catch grip's direction (catch_grip.h)
  int variant = 0;        // its GraspJob::variant
  Vec3 back_W{0.0};       // ... and back-of-hand direction (spheres)
  Vec3 hand_back_W{0.0};  // the grip's back-of-hand axis at t_catch
  Vec3 hand_long_W{0.0};  // ... and its hand long axis
  CatchSchedule schedule;
  double grab_s = 0;         // GRAB duration = t_catch − t_start [s]
  double t_start = 0;        // latest GRAB start that makes it [s]
  Vec3 p_WO_catch{0.0};      // object at t_catch [m]
  Vec3 v_WO_catch{0.0};      // object velocity at t_catch [m/s]
  Vec3 p_WC_catch{0.0};      // contact point at t_catch [m]
  double margin_m = -1;      // smallest corridor clearance (>= 0 feasible) [m]
  double approach_cos = -1;  // palm normal vs incoming direction
  double wrist_excess_deg = 0;  // grip's wrist angles beyond the range
  double time_slack_s = -1;     // t_start − t_now (>= 0 feasible) [s]
  double peak_accel_mps2 = 0;   // along the corridor's ramp
  // How fast the line from the shoulder to the contact turns when the hand
  // moves with the object there: |v_WO_catch ⟂ that line| / its length
  // [rad/s].
  double shoulder_rate_radps = 0;

  // True when every condition holds (margin, time, acceleration, grip).
  bool ok() const { return status == InterceptStatus::kOk; }
};

// Chooses the catch (see the file comment).
struct InterceptJob {
  const TrajectoryFit* fit = nullptr;  // ok() fit of the flight, not owned
  const std::vector<Primitive>* primitives = nullptr;  // object's, not owned
  std::array<InterceptArm, 2> arms;                    // right, left
  int arm_count = 2;                                   // 1 = only arms[0]
  double t_now = 0;                                    // [s]
  InterceptOptions options;

  // Non-null fit with ok(), at least one primitive, 1 <= arm_count <= 2,
  // positive lengths and radii, positive steps, a weight >= 0.
  bool Validate() const;
  // The best feasible candidate over every arm and catch time (the best
  // score, see the file comment); kNoFeasiblePoint with the least bad one
  // otherwise.
  InterceptPlan Run() const;
  // Evaluates one arm at one catch time (the committed plan, re-checked
  // as the fit sharpens). `status` is kOk when every condition holds.
  InterceptPlan Evaluate(int arm, double t_catch) const;
};

}  // namespace objik::ik

#endif  // OBJIK_IK_INTERCEPT_H_
