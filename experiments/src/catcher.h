// The catcher of `objik run catch` (issue 6 §4): watches a thrown object
// only through an ObjectObserver, fits its flight, chooses the catch with
// ik::InterceptJob, and drives the arm through the framework by GRABbing a
// proxy object that it moves along the predicted path.
//
// Policy (catch-specific, beyond SPEC §8). A catch counts only when the
// palm is within 2 cm of the contact and moves with the object (< 1 m/s
// relative) when the fingers close, so the hand must run with the object:
//   * watch: no GRAB before the reaction time (kCatchReaction_s); each
//     decision plans the catch (ik::InterceptJob: corridor inside reach,
//     hand acceleration within ik::CatchLimits, a grip the wrist can take
//     with the palm toward the flight) and starts the GRAB only when it
//     cannot wait longer (the plan's t_start), so every decision sees more
//     of the flight;
//   * the proxy carries the real object's primitives (a sphere's turned by
//     ik::CatchGripOf so its palm faces the flight); its pose is the
//     predicted object pose at the virtual time σ(t) of the committed
//     ik::CatchSchedule. The GRAB's arm phase (the first 80 %, SPEC §7)
//     brings the hand to the ready point on the path; in its closing phase
//     the framework recomputes on any change and the arm records have
//     ended, so the hand follows the proxy frame by frame: it accelerates
//     along the path (the ramp), meets the object at t_match with the
//     object's velocity, moves with it while the fingers finish closing
//     (t_match .. t_catch), then rides down to rest and draws the object
//     in toward the shoulder;
//   * a box's grip stays on the face and side planned at the catch
//     (Framework::SetGripReference): the rules name its alternatives from
//     the shoulder, and a tumbling box swaps them on its way there;
//   * a box's or an edge's proxy keeps the rotation predicted at the catch
//     (the one the grip check passed) until half the ramp is left, then
//     turns to the object's own by the closing (turn_share);
//   * the hand also runs lateral_m off the path on its back-of-hand side
//     and closes in only once it moves with the object (over the match
//     window, or longer where lateral_accel_mps2 needs), so the
//     object enters the open hand palm first, at the hand's speed, rather
//     than running into the fingers along the path;
//   * every new observation refits the flight and moves the proxy; a plan
//     whose corridor leaves reach before the arm arrives is aborted.
// In dynamic mode the joint drive feeds the target's velocity and
// acceleration forward, so no lead is needed (lead_s = 0).
//
// When the fingers have closed (HasGrabbed) the host judges the contact and
// calls TakeOver() (a CARRY of the real object on the same arm, which calls
// IKStartCarrying) or LetGo() (nothing attached). While holding, the proxy
// keeps moving the arm (ride-down, draw-in).
#ifndef OBJIK_EXP_SRC_CATCHER_H_
#define OBJIK_EXP_SRC_CATCHER_H_

#include <memory>
#include <string>
#include <vector>

#include "objik/ik/arm_output.h"
#include "objik/ik/framework.h"
#include "objik/ik/intercept.h"
#include "objik/ik/skeleton.h"
#include "objik/ik/trajectory.h"
#include "objik/sim/throws.h"
#include "objik/sim/world.h"

namespace objik::exp {

// An object with the real object's primitives at a pose the catcher sets.
class ProxyObject final : public ik::Object {
 public:
  ProxyObject(std::string name, std::vector<ik::Primitive> primitives)
      : name_(std::move(name)), primitives_(std::move(primitives)) {}
  std::string Name() const override { return name_; }
  ik::Vec3 Position() const override { return p_WO_; }
  ik::Quat Rotation() const override { return R_WO_; }
  void SetPosition(const ik::Vec3& p_WO) override { p_WO_ = p_WO; }
  void SetRotation(const ik::Quat& R_WO) override { R_WO_ = R_WO; }
  const std::vector<ik::Primitive>& Primitives() const override {
    return primitives_;
  }
  // Replaces primitive i (the catch grip, catch_grip.h).
  void SetPrimitive(int i, const ik::Primitive& p) { primitives_[i] = p; }

 private:
  std::string name_;
  std::vector<ik::Primitive> primitives_;
  ik::Vec3 p_WO_{0.0};
  ik::Quat R_WO_{1, 0, 0, 0};
};

// How the catcher works.
struct CatcherOptions {
  sim::ObserverOptions observer;  // what it sees (CONTRACT.md --obs-*)
  ik::InterceptOptions intercept;
  // Position noise the catcher assumes (its sensor's spec) [m]: a plan must
  // clear the corridor by confidence_sigmas × the predicted σ at t_catch.
  // The re-checks abort a plan whose corridor leaves reach as the fit
  // sharpens, so a small factor is enough: with 5 mm noise at 50 Hz and
  // 100 ms latency (seeds 1-3, 120 throws each) the dynamic catcher held
  // 52 / 57 / 63 / 64 of 252 catchable throws at 2.5 / 1.5 / 0.5 / 0, with
  // no false attempt at any; at 0e493a2, 89 / 91 / 93 at 1 / 0.5 / 0. The
  // half σ stays as a guard.
  double sigma_m = 0;
  double confidence_sigmas = 0.5;
  int min_observations = 3;      // before the first decision
  double min_span_s = 0;         // observations must span this [s]
  double decide_every_s = 0.01;  // decisions (and re-checks) at most this often
  // A committed plan whose corridor is now this far outside is aborted [m].
  double abort_margin_m = 0.03;
  double lead_s = 0;  // proxy ahead of the schedule [s]
  // The flight has air drag (--air-drag): the fit adds a constant
  // acceleration (ik::FitOptions::fit_drag).
  bool fit_drag = false;
  // After the ride-down the hand draws the caught object in toward its
  // shoulder, to this share of the reach radius, within draw_in_s (a
  // catcher brings the ball to the body; the held grip stays reachable).
  double draw_in_share = 0.7;
  // The hand approaches the object sideways: it runs this far off the
  // path on its back-of-hand side and closes in on the object only once it
  // moves with it (the match window, longer where lateral_accel_mps2
  // needs), so the object is not run into the fingers along the path but
  // enters the open hand palm first [m].
  double lateral_m = 0.05;
  // Peak acceleration of that closing-in [m/s²] (its span is at least
  // √(6 lateral_m / this)). It comes on top of the ramp's along the path,
  // so it is gentler than ik::CatchLimits' 150: at 150 (45 ms) the dynamic
  // arm caught 64 of 252 catchable throws (seeds 1-3, 120 each), at 100
  // (55 ms) 69, at 60 (71 ms) 69; kinematic 84 and 83.
  double lateral_accel_mps2 = 100;
  double draw_in_s = 0.25;
  // A box's or an edge's grip turns with the object, and the wrist takes it
  // at the catch (the plan checks it there), not always earlier: a hand
  // that turns with a tumbling object all the way waits at its wrist's
  // limits and swings onto the grip late. The proxy holds the object's
  // predicted rotation at the catch until this share of the ramp
  // (t_arm .. t_match) is left, then turns to the object's rotation by the
  // closing (slerp, smoothstep). Over seeds 1-3 (120 throws each, dynamic)
  // with cylinders turning alike: 101 / 105 / 106 / 105 / 101 of 252 held
  // at 0 / 0.25 / 0.5 / 0.75 / 1 (97 turning all the way); 0.5 without
  // cylinders, 108. (A cylinder's grip turns about its axis with the
  // shoulder, not with the object.)
  double turn_share = 0.5;
  double give_up_s = 1.5;  // after release: stop watching [s]
  // No GRAB starts earlier after the release (the human reaction time the
  // catchable label assumes, sim::ThrowOptions::reaction_s) [s].
  double reaction_s = ik::kCatchReaction_s;
};

// The wrist range of one arm from the scene's joints <prefix>wrist_flex
// (+ = flexion), <prefix>wrist_dev (+ = ulnar) and <prefix>forearm_twist
// (±, the smaller side); a missing or unlimited joint is unlimited.
ik::WristRange WristRangeOf(const sim::Scene& scene, const std::string& prefix);

// Where the catcher is in one throw.
enum class CatchPhase {
  kIdle,      // no throw
  kWatching,  // observing, no attempt yet
  kReaching,  // GRAB of the proxy running
  kClosed,    // fingers closed; the host must TakeOver() or LetGo()
  kHolding,   // CARRY of the real object
  kMissed,    // let go at the closing, or aborted
  kRefused,   // gave up watching: no feasible catch
};

// Returns "idle", "watching", ... (for notes).
const char* CatchPhaseName(CatchPhase phase);

// Why a throw was not attempted: the furthest the catcher's decisions got
// (ik::InterceptFailure's order, then the prediction's uncertainty).
enum class CatchRefusal {
  kUnseen,     // no decision: too few observations before giving up
  kTime,       // no GRAB could still start in time
  kReach,      // every catch corridor leaves the arms' reach
  kGrip,       // no grip the arm takes where the corridor fits
  kApproach,   // only grips that turn the palm from the flight
  kUncertain,  // a catch fits, but not by the prediction's uncertainty
  kNone,       // attempted
};

// Returns "unseen", "time", "reach", "grip", "approach", "uncertain" or
// "none" (catch.csv's refused_by).
const char* CatchRefusalName(CatchRefusal refusal);

// One catcher on character 0 of a world. Register BeforeIk / AfterIk
// around the framework's Update in the stepper's IK hook.
class Catcher {
 public:
  // Identifies the character (call with the world in its rest pose).
  // Throws sim::SceneError when the skeleton cannot be identified.
  Catcher(sim::World* world, ik::Framework* framework,
          const CatcherOptions& options);

  // Starts watching `object` released at t_release.
  void BeginThrow(sim::MujocoObject* object, double t_release);
  // Observes, decides and moves the proxy (before the framework's Update).
  void BeforeIk(double t);
  // Detects the closing (after the framework's Update): phase kClosed.
  void AfterIk(double t);
  // At kClosed: carries the real object (kHolding).
  void TakeOver();
  // At kClosed: attaches nothing (kMissed).
  void LetGo();
  // Ends every interaction of this throw (the object is handed back).
  void EndThrow();

  // The palm point of arm 0 (right) or 1 (left) now [m].
  ik::Vec3 Palm(int arm) const;
  // The output rig of arm 0 (right) or 1 (left).
  const ik::ArmOutputRig& rig(int arm) const { return rigs_[arm]; }

  CatchPhase phase() const { return phase_; }
  bool attempted() const { return proxy_id_ >= 0; }
  bool aborted() const { return aborted_; }
  // Why this throw is not attempted (so far); kNone once it is.
  CatchRefusal refusal() const { return refusal_; }
  const ik::InterceptPlan& plan() const { return plan_; }
  double commit_time() const { return commit_t_; }
  int proxy_id() const { return proxy_id_; }
  int carry_id() const { return carry_id_; }
  const ProxyObject* proxy() const { return proxy_.get(); }
  // Every observation delivered this throw, in order.
  const std::vector<ik::Observation>& observations() const { return log_; }
  // The fit options the catcher uses for this throw's object.
  const ik::FitOptions& fit_options() const { return fit_options_; }
  // The latest fit of the observations (not ok() before enough arrived).
  const ik::TrajectoryFit& fit() const { return fit_; }

 private:
  void Decide(double t);
  // Keeps the furthest reason a decision refused the throw for.
  void Refused(CatchRefusal why);
  void Recheck(double t);
  // Whether the committed grip turns with the object (box, edge).
  bool GripTurnsWithObject() const;
  // The object's predicted rotation at the committed catch.
  ik::Quat CatchRotation() const;
  // Has the GRAB keep the grip planned at the catch on a box's face.
  void KeepPlannedFace();
  void MoveProxy(double t);
  // The proxy's rotation at t for the object's predicted q_WO at σ(t).
  ik::Quat ProxyRotation(double t, const ik::Quat& q_WO) const;
  // The proxy's offset toward the shoulder after the ride-down [m].
  ik::Vec3 DrawIn(double t, const ik::Vec3& p_WO) const;
  // The proxy's offset off the path before the match [m].
  ik::Vec3 Lateral(double t, double sigma) const;
  ik::InterceptJob Job(double t_now) const;
  // The direction of the take-over CARRY.
  int CarryDirection() const;

  sim::World* world_;
  ik::Framework* framework_;
  CatcherOptions options_;
  ik::Character* character_;
  ik::Skeleton skeleton_;
  ik::ArmOutputRig rigs_[2];
  ik::ArmOutputRig checked_[2];  // rigs_ with the grip check's margin
  sim::ReachEnvelope envelope_;
  ik::WristRange wrist_[2];  // right, left
  std::unique_ptr<sim::ObjectObserver> observer_;
  std::unique_ptr<ProxyObject> proxy_;
  sim::MujocoObject* object_ = nullptr;
  ik::ObservationWindow window_{256};
  std::vector<ik::Observation> log_;
  ik::FitOptions fit_options_;
  ik::TrajectoryFit fit_;
  CatchPhase phase_ = CatchPhase::kIdle;
  ik::InterceptPlan plan_;
  double t_release_ = 0;
  double commit_t_ = -1;
  double last_decision_t_ = -1e9;
  int proxy_id_ = -1;
  int carry_id_ = -1;
  bool aborted_ = false;
  CatchRefusal refusal_ = CatchRefusal::kUnseen;
};

}  // namespace objik::exp

#endif  // OBJIK_EXP_SRC_CATCHER_H_
