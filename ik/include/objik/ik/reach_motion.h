// The GRAB motion of SPEC §7: per-bone animation records over three arm
// phases (pull in, extend, final approach), the hand twisting first and
// bending last, the fingers opening late and closing at the end. Beyond the
// thesis: the palm's path through the key poses is sampled by forward
// kinematics and the records are timed so that the palm's arc length
// follows one minimum-jerk profile, so the hand's speed is one bell (human
// reaches), not three.
#ifndef OBJIK_IK_REACH_MOTION_H_
#define OBJIK_IK_REACH_MOTION_H_

#include <array>
#include <vector>

#include "objik/ik/arm_output.h"
#include "objik/ik/types.h"

namespace objik::ik {

// Pull-in amount = kPullInFactor × start–target distance, at most
// kMaxPullIn_m (SPEC §7: grows with the distance; values chosen by eye).
inline constexpr double kPullInFactor = 0.3;  // SPEC §7
inline constexpr double kMaxPullIn_m = 0.12;  // SPEC §7
// The via point stays at least this fraction of the arm length from the
// shoulder (the hand is not pulled into the chest).
inline constexpr double kMinViaReachFraction = 0.45;
// Final approach: the wrist comes in along the hand long axis from this far
// back (at most kApproachFraction of the start–target distance).
inline constexpr double kApproach_m = 0.05;  // SPEC §7 "final approach"
inline constexpr double kApproachFraction = 0.3;
// Time split of a GRAB of duration D (SPEC §7, thesis fig. 50 by eye): the
// arm arrives at kArmEndFraction × D, the fingers start opening no later
// than kOpenStartFraction × D and close from arrival until D.
inline constexpr double kArmEndFraction = 0.8;
inline constexpr double kOpenStartFraction = 0.5;
// Phase ends when the wrist path is degenerate (fractions of arm time).
inline constexpr double kDefaultPullEnd = 0.3;
inline constexpr double kDefaultExtendEnd = 0.7;

// Minimum-jerk time profile s(τ) = 10τ³ − 15τ⁴ + 6τ⁵, τ clamped to [0, 1].
double MinimumJerk(double tau);
// Inverse of MinimumJerk on [0, 1] (bisection).
double InverseMinimumJerk(double s);

// The arm phases of SPEC §7 (kHold: after the motion).
enum class ReachPhase { kPullIn, kExtend, kApproach, kClosing, kDone };

// Target rotations of a reach, each a full SlotRotations (only the slots of
// the named groups are used).
struct ReachKeys {
  SlotRotations pull_in;     // arm slots at the via point
  SlotRotations extend;      // arm slots at the approach point
  SlotRotations final_pose;  // arm, twist, hand slots at the target
  SlotRotations hand_rough;  // twist, hand slots: the final twist only
  SlotRotations open;        // finger slots, pre-grasp opening
  SlotRotations closed;      // finger slots around the primitive
  bool close = true;         // false: out of reach, fingers stay open
};

// Times of a reach [s] from its start.
struct ReachTiming {
  double pull_end = 0;
  double extend_end = 0;
  double arm_end = 0;
  double open_start = 0;
  double total = 0;
};

// Phase ends for a GRAB of `duration` whose wrist travels `path_m` (pull
// in, extend, approach lengths [m]): each phase gets the share of the
// minimum-jerk progress its path length needs.
ReachTiming PlanReachTiming(double duration,
                            const std::array<double, 3>& path_m);

// Share of a reach's progress spread evenly over the nominal schedule
// rather than by palm travel, so that rotations that hardly move the palm
// (a wrist twist at the end) still take time.
inline constexpr double kEvenProgressShare = 0.05;
// Samples of the palm path per phase.
inline constexpr int kPalmPathSamples = 96;
// No phase gets less than this share of the nominal progress.
inline constexpr double kMinPhaseShare = 0.1;

// The palm's path through a reach (beyond the thesis). The records are laid
// out on a nominal progress q in [0, 1]: arm phase k spans [q_end[k-1],
// q_end[k]] (q_end[-1] = 0), the twist and hand slots turn to their rough
// target over [0, q_end[1]] and to the final angles over [q_end[1], 1].
// `lambda` is the palm's normalized arc length along q (plus
// kEvenProgressShare of q), so a minimum-jerk lambda(t) is a minimum-jerk
// palm: one bell of speed.
struct PalmPath {
  std::array<double, 3> q_end{1.0 / 3, 2.0 / 3, 1.0};
  std::vector<double> q;       // samples, strictly increasing 0 .. 1
  std::vector<double> lambda;  // progress at q, strictly increasing 0 .. 1
  std::vector<Vec3> p_W;       // palm at q, world [m]
  double length_m = 0;         // palm arc length [m]
};

// Samples the palm through the three phases by forward kinematics of the
// records (ForwardSlots) from `current` through `keys`; the upper arm's
// origin at p_WS, its parent turned by R_W_parent. (What
// ReachMotion::StartAlongPalmPath plans with.)
PalmPath SamplePalmPath(const ArmOutputRig& rig, const SlotRotations& current,
                        const ReachKeys& keys, const Vec3& p_WS,
                        const Quat& R_W_parent);

// The nominal progress q at palm progress s ∈ [0, 1] along `path`: the
// inverse of its lambda(q) by monotone cubic Hermite interpolation of the
// samples (continuous in slope, so the palm's speed has no kink at a
// sample; increasing, so the palm never turns back).
double ProgressAt(const PalmPath& path, double s);

// Phase ends for a GRAB of `duration` along `path`: the times at which the
// minimum-jerk progress over the arm's time reaches each phase's lambda.
ReachTiming PlanPalmPathTiming(double duration, const PalmPath& path);

// The via point of the pull-in phase: the midpoint of start and target,
// pulled toward the shoulder by kPullInFactor × distance (SPEC §7).
Vec3 PullInPoint(const Vec3& p_start, const Vec3& p_target,
                 const Vec3& p_shoulder, double arm_len);
// As above, but pulled toward the body's vertical line through the
// shoulder (horizontally, `up` unit): a hanging hand is drawn in toward the
// trunk rather than lifted toward the shoulder.
Vec3 PullInPoint(const Vec3& p_start, const Vec3& p_target,
                 const Vec3& p_shoulder, double arm_len, const Vec3& up);
// The start of the final approach: back from the target along the hand
// long axis.
Vec3 ApproachPoint(const Vec3& p_start, const Vec3& p_target,
                   const Vec3& hand_long_W);

// One bone's animation record for one phase (SPEC §7). Records on the
// arm's progress curve run from `start` to `target` on a cubic Bézier
// through the controls c1, c2 (built from the neighbouring phases' keys,
// so the bone turns without a kink where one phase hands over to the next;
// a plain slerp when there is only one phase).
struct BoneRecord {
  Quat start{1, 0, 0, 0};   // rotation when the record began (or restarted)
  Quat target{1, 0, 0, 0};  // rotation at t1
  double t0 = 0;            // scheduled start [s]
  double t1 = 0;            // end [s]
  double begun = -1;        // time `start` was taken; < 0: not begun
  bool arm_profile = true;  // progress on the arm's curve, else its own
  Quat c1{1, 0, 0, 0};      // Bézier controls (arm_profile records)
  Quat c2{1, 0, 0, 0};
  double q0 = 0;  // nominal progress at `start` (arm_profile)
  double q1 = 1;  // nominal progress at `target` (arm_profile)
};

// Evaluates the records of every slot of one arm.
class ReachMotion {
 public:
  // Plans the records with the given phase times; `current` holds every
  // slot's rotation now. The arm's progress is MinimumJerk(t / arm_end).
  void Start(const ArmOutputRig& rig, const SlotRotations& current,
             const ReachKeys& keys, const ReachTiming& timing);
  // Plans a GRAB of `duration` along the palm's path (beyond the thesis):
  // samples the palm through the records by forward kinematics (the upper
  // arm's origin at p_WS, its parent turned by R_W_parent), then times the
  // phases with PlanPalmPathTiming and follows the nominal progress
  // q(t) = lambda^-1(MinimumJerk(t / arm_end)), so the palm's arc length
  // follows one minimum-jerk profile: one bell of speed.
  void StartAlongPalmPath(const ArmOutputRig& rig, const SlotRotations& current,
                          const ReachKeys& keys, double duration,
                          const Vec3& p_WS, const Quat& R_W_parent);
  // New targets from `now` on: every running record restarts from the
  // bone's current rotation (SPEC §8), keeping its end time and the bone's
  // current rate of turn (no jump, no kink).
  void Retarget(const ReachKeys& keys, double now);
  // Rotations of every slot at time t (t non-decreasing between calls).
  const SlotRotations& Evaluate(double t);
  // The arm, twist and hand slots at nominal progress q in [0, 1] as the
  // records stand (fingers: their current value). Does not change state.
  SlotRotations AtProgress(double q) const;
  // The arm phase at time t.
  ReachPhase PhaseAt(double t) const;
  const ReachTiming& timing() const { return timing_; }
  // The palm path of the last StartAlongPalmPath (empty after Start).
  const PalmPath& path() const { return path_; }
  bool closing() const { return keys_close_; }

 private:
  double ArmProgress(double t) const;
  void Layout(const ArmOutputRig& rig, const SlotRotations& current,
              const std::array<double, 3>& q_end);
  void ApplyTiming(const ReachTiming& timing);
  void SetTargets(const ReachKeys& keys);
  void FitControls();

  std::vector<std::vector<BoneRecord>> records_;  // per slot, in time order
  std::vector<SlotGroup> groups_;
  SlotRotations value_;
  double last_t_ = 0;  // time of the last Evaluate
  ReachTiming timing_;
  PalmPath path_;
  bool keys_close_ = true;
};

}  // namespace objik::ik

#endif  // OBJIK_IK_REACH_MOTION_H_
