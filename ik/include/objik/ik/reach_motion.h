// The GRAB motion of SPEC §7: per-bone animation records over three arm
// phases (pull in, extend, final approach), the hand twisting first and
// bending last, the fingers opening late and closing at the end. Beyond the
// thesis: one minimum-jerk progress curve spans the whole arm motion and the
// phase boundaries sit where the wrist path splits, so the hand's speed is
// one bell (human reaches), not three.
#ifndef OBJIK_IK_REACH_MOTION_H_
#define OBJIK_IK_REACH_MOTION_H_

#include <array>
#include <vector>

#include "objik/ik/arm_output.h"
#include "objik/ik/types.h"

namespace objik::ik {

// Pull-in amount = kPullInFactor × start–target distance, at most
// kMaxPullIn_m (SPEC §7: grows with the distance; values chosen by eye).
inline constexpr double kPullInFactor = 0.3;   // SPEC §7
inline constexpr double kMaxPullIn_m = 0.12;   // SPEC §7
// The via point stays at least this fraction of the arm length from the
// shoulder (the hand is not pulled into the chest).
inline constexpr double kMinViaReachFraction = 0.45;
// Final approach: the wrist comes in along the hand long axis from this far
// back (at most kApproachFraction of the start–target distance).
inline constexpr double kApproach_m = 0.05;     // SPEC §7 "final approach"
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
ReachTiming PlanReachTiming(double duration, const std::array<double, 3>& path_m);

// The via point of the pull-in phase: the midpoint of start and target,
// pulled toward the shoulder by kPullInFactor × distance (SPEC §7).
Vec3 PullInPoint(const Vec3& p_start, const Vec3& p_target,
                 const Vec3& p_shoulder, double arm_len);
// The start of the final approach: back from the target along the hand
// long axis.
Vec3 ApproachPoint(const Vec3& p_start, const Vec3& p_target,
                   const Vec3& hand_long_W);

// One bone's animation record for one phase (SPEC §7).
struct BoneRecord {
  Quat start{1, 0, 0, 0};   // rotation when the record began (or restarted)
  Quat target{1, 0, 0, 0};  // rotation at t1
  double t0 = 0;            // scheduled start [s]
  double t1 = 0;            // end [s]
  double begun = -1;        // time `start` was taken; < 0: not begun
  bool arm_profile = true;  // progress on the arm's curve, else its own
};

// Evaluates the records of every slot of one arm.
class ReachMotion {
 public:
  // Plans the records; `current` holds every slot's rotation now.
  void Start(const ArmOutputRig& rig, const SlotRotations& current,
             const ReachKeys& keys, const ReachTiming& timing);
  // New targets from `now` on: every running record restarts from the
  // bone's current rotation (SPEC §8), keeping its end time.
  void Retarget(const ReachKeys& keys, double now);
  // Rotations of every slot at time t (t non-decreasing between calls).
  const SlotRotations& Evaluate(double t);
  // The arm phase at time t.
  ReachPhase PhaseAt(double t) const;
  const ReachTiming& timing() const { return timing_; }
  bool closing() const { return keys_close_; }

 private:
  double ArmProgress(double t) const;
  void SetTargets(const ReachKeys& keys);

  std::vector<std::vector<BoneRecord>> records_;  // per slot, in time order
  std::vector<SlotGroup> groups_;
  SlotRotations value_;
  ReachTiming timing_;
  bool keys_close_ = true;
};

}  // namespace objik::ik

#endif  // OBJIK_IK_REACH_MOTION_H_
