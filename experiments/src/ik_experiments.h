// The IK experiments of issue 5 §1–§3 (`objik run reach | jitter | track`)
// and what they share: a world prepared for one trial at a time
// (TrialWorld) and the measurements of one arm's pose (ArmMeasure).
//
// Trial objects are held still by pinning (MujocoObject::IKStartCarrying:
// free-body physics off, no collisions, the pose stays where it is set), not
// by switching gravity off: a pinned object cannot be knocked away by the
// hand, so every trial measures the IK against exactly the pose it was
// given. Objects without a free joint (the button panel) are re-placed by
// moving their body frame in the model (mjModel::body_pos / body_quat).
// Every other object of the scene is parked (pinned) far from the
// character, so only the trial object is in the workspace.
#ifndef OBJIK_EXP_SRC_IK_EXPERIMENTS_H_
#define OBJIK_EXP_SRC_IK_EXPERIMENTS_H_

#include <cmath>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "objik/exp/experiment.h"
#include "objik/ik/arm_output.h"
#include "objik/ik/framework.h"
#include "objik/ik/grasp_choice.h"
#include "objik/ik/skeleton.h"
#include "objik/sim/world.h"

namespace objik::exp {

// The drivers (registered in experiment_registry.cc).
std::unique_ptr<Experiment> MakeReachExperiment();
std::unique_ptr<Experiment> MakeJitterExperiment();
std::unique_ptr<Experiment> MakeTrackExperiment();

// The functional hand position of SPEC §6 step 4 [deg].
inline constexpr double kFunctionalExtDeg = 20;
inline constexpr double kFunctionalUlnarDeg = 10;
// A hinge further than this outside its range is a violation [deg].
inline constexpr double kJointLimitSlackDeg = 0.5;

// The object and primitive index of every primitive of the scene whose
// object can be placed (free, or fixed/hinged), in model order.
struct PrimitiveRef {
  sim::MujocoObject* object = nullptr;
  int index = 0;
  ik::PrimitiveType type = ik::PrimitiveType::kSphere;
};
std::vector<PrimitiveRef> ScenePrimitives(sim::World& world);

// Seeded uniform numbers that give the same sequence on every platform
// (the std:: distributions are implementation-defined).
class TrialRandom {
 public:
  explicit TrialRandom(std::uint64_t seed) : state_(seed) {}
  // Uniform in [0, 1).
  double Uniform();
  // Uniform in [lo, hi).
  double Uniform(double lo, double hi) { return lo + (hi - lo) * Uniform(); }

 private:
  std::uint64_t state_;
};

// The shortest rotation taking unit vector a to unit vector b.
ik::Quat RotationBetween(const ik::Vec3& a, const ik::Vec3& b);

// A rotation of `angle_deg` about a random axis, with angle_deg uniform in
// [0, max_deg].
ik::Quat RandomTilt(TrialRandom* random, double max_deg);

// One arm's pose against the interaction's contact (Framework::Info).
struct ArmMeasure {
  bool valid = false;          // the contact was solved
  double palm_err_mm = 0;      // palm point vs contact point
  double wrist_err_mm = 0;     // wrist vs the contact's wrist target
  double axis_err_deg = 0;     // larger of the long / back axis angles
  double wrist_ext_deg = 0;    // wrist extension (+) / flexion (−)
  double wrist_ulnar_deg = 0;  // ulnar (+) / radial (−) deviation
  double comfort_dev_deg = 0;  // |(ext, ulnar) − (20°, 10°)|
  // The wrist angles the contact frame asks for, relative to the forearm
  // as it is now (beyond the joint ranges, the hand cannot match it).
  double want_ext_deg = std::nan("");
  double want_ulnar_deg = std::nan("");
  double want_twist_deg = std::nan("");
  // How far [deg] the wrist's joints, with the forearm where it is, leave
  // the hand from the contact frame at best (ik::WristMissDeg; without
  // described wrist hinges the wanted angles' excess over ik::WristRanges):
  // > 0 = no arm solve puts this forearm's hand on the contact frame.
  double want_miss_deg = std::nan("");
  ik::Vec3 p_W_palm{0.0};  // palm point now
  ik::Vec3 p_WC{0.0};      // contact point now
};

// An object's pose as the scene places it (world).
struct ScenePose {
  ik::Vec3 p_WO{0.0};
  ik::Quat R_WO{1, 0, 0, 0};
};

// An experiment's world: loaded once, reset for every trial.
class TrialWorld {
 public:
  // Loads config.scene in config's mode (RunConfig::LoadWorld: throws
  // sim::SceneError naming the file) and identifies character 0 in its
  // rest pose. Throws std::runtime_error when the skeleton or an arm is not
  // identified.
  explicit TrialWorld(const RunConfig& config);
  ~TrialWorld();
  TrialWorld(const TrialWorld&) = delete;
  TrialWorld& operator=(const TrialWorld&) = delete;

  // Unpins every object, restores moved fixed bodies, resets the
  // simulation and starts a fresh framework (config's method and `policy`)
  // hooked into the stepper. Every free object but `keep` is parked.
  void ResetTrial(
      const sim::MujocoObject* keep,
      ik::RecomputePolicy policy = ik::RecomputePolicy::kThesisRules);
  // Switches collisions off for the static scenery (every body outside the
  // character and the objects, except the world body with the floor), so
  // placements inside the table are reached through it (reach, track).
  void ClearScenery();
  // Pins `object` at pose (p_WO, R_WO); a fixed body is moved in the model
  // and, as a pinned one, stops colliding (until ResetTrial), so the hand
  // is not pushed off the pose it was given.
  void Place(sim::MujocoObject* object, const ik::Vec3& p_WO,
             const ik::Quat& R_WO);
  // Pins `object` so that its primitive `primitive` lies at p_WP with the
  // object turned by R_WO.
  void PlacePrimitive(sim::MujocoObject* object, int primitive,
                      const ik::Vec3& p_WP, const ik::Quat& R_WO);

  sim::World& world() { return *world_; }
  sim::MujocoCharacter& character() { return *world_->characters()[0]; }
  ik::Framework& framework() { return *framework_; }
  const ik::Skeleton& skeleton() const { return skeleton_; }
  const ik::ArmOutputRig& rig(ik::Arm arm) const {
    return rigs_[ik::ArmIndex(arm)];
  }
  // Shoulder (upper-arm origin) of `arm` in the rest pose, world [m].
  const ik::Vec3& rest_shoulder(ik::Arm arm) const {
    return rest_shoulder_[ik::ArmIndex(arm)];
  }
  // World rotation of the bone `arm`'s upper arm hangs from, rest pose.
  const ik::Quat& rest_parent_rotation(ik::Arm arm) const {
    return rest_parent_[ik::ArmIndex(arm)];
  }
  // The pose `object` has in the scene file (before any trial moved it).
  const ScenePose& scene_pose(const sim::MujocoObject* object) const;
  // Upper arm + forearm length of `arm` [m].
  double arm_length(ik::Arm arm) const;
  // "" when both arms have the joints the arm IK's poses need (3 DOF at
  // the shoulder, 3 from the elbow down to the hand: twist and wrist, SPEC
  // §6 step 5); else one line naming the character, arm, bodies and DOF
  // counts (the host then best-fits what the joints cannot take, so the
  // errors measure the rig, not the IK).
  std::string ArmWarning() const;
  // The shoulder of `arm` now, world [m].
  ik::Vec3 Shoulder(ik::Arm arm) const;
  // The palm point of `arm` now (PalmPoint of its rig), world [m].
  ik::Vec3 Palm(ik::Arm arm) const;
  // Simulation time [s].
  double time() const { return world_->stepper().time(); }

  // The pose of `arm` against its contact in interaction `id`.
  ArmMeasure Measure(int id, ik::Arm arm) const;
  // Contacts between `arm` (upper arm and below) and the rest of the
  // character, not counting pairs that touch in the rest pose. Runs the
  // collision stage on the current pose (mj_fwdPosition).
  int SelfContacts(ik::Arm arm);
  // Largest excess of a character hinge over its range [deg] (0 inside).
  double WorstJointLimitDeg() const;
  // Mean |angle| of the finger hinges of `arm` [deg] (how closed).
  double FingerFlexDeg(ik::Arm arm) const;
  // The elbow's swivel change since the previous call for `arm` [deg]:
  // the angle between the elbow's offsets from the shoulder–wrist axis now
  // and at the last call (0 on the first call after ResetTrial).
  double SwivelStepDeg(ik::Arm arm);

 private:
  struct MovedBody {
    int body;
    double pos[3];
    double quat[4];
  };
  struct MutedGeom {
    int geom;
    int contype;
    int conaffinity;
  };
  std::vector<int> ArmBodies(ik::Arm arm) const;
  void RecordRestContacts();

  std::unique_ptr<sim::World> world_;
  ik::IkMethod method_ = ik::IkMethod::kAnalytic;
  std::unique_ptr<ik::Framework> framework_;
  ik::Skeleton skeleton_;
  ik::ArmOutputRig rigs_[2];
  ik::Vec3 rest_shoulder_[2];
  ik::Quat rest_parent_[2];
  std::vector<bool> in_arm_[2];     // (nbody) body belongs to the arm
  std::vector<bool> in_character_;  // (nbody)
  std::vector<std::pair<int, int>> rest_pairs_[2];  // (body, body) at rest
  std::vector<MovedBody> moved_;
  std::vector<MutedGeom> muted_;        // geoms of moved bodies, collisions off
  std::vector<ScenePose> scene_poses_;  // by object index
  bool have_elbow_[2] = {false, false};
  ik::Vec3 last_elbow_dir_[2];
};

// Starts a GRAB (duration_s) of `ref` by `arm` and steps (through `sink`,
// for the timing metrics) until HasGrabbed or `timeout_s` after the start;
// `each` (if set) runs after every step. Returns the interaction id and
// sets *grabbed_at_s to the time from the start to HasGrabbed (NaN when
// it never came). Throws std::runtime_error when the framework refuses.
int GrabAndWait(TrialWorld* tw, const PrimitiveRef& ref, ik::Arm arm,
                double duration_s, double timeout_s, ResultSink* sink,
                const std::function<void()>& each, double* grabbed_at_s);
// Steps `seconds` (through `sink`), running `each` after every step.
void StepFor(TrialWorld* tw, double seconds, ResultSink* sink,
             const std::function<void()>& each);

// An orientation for `ref`'s object placed with its primitive at p_WP for
// `arm`: the scene's presentation to the right shoulder, turned about the
// up axis as the placement is turned about the shoulder (turned round for
// the left arm), then up to yaw_deg about the up axis and a tilt of up to
// tilt_deg about a random axis. A button instead faces the shoulder
// (tilted up to tilt_deg).
ik::Quat PresentObject(const TrialWorld& tw, const PrimitiveRef& ref,
                       ik::Arm arm, const ik::Vec3& p_WP, double yaw_deg,
                       double tilt_deg, TrialRandom* random);

// The grip choice (ik::GripChoiceJob, as the framework runs it at the
// start of a GRAB) of `arm` on `ref` with its object at (p_WO, R_WO) and
// the body at (axes, p_WS; R_W_parent: the upper arm's parent bone).
ik::GripChoiceJob GripChoiceFor(const TrialWorld& tw, const PrimitiveRef& ref,
                                ik::Arm arm, const ik::Vec3& p_WO,
                                const ik::Quat& R_WO, const ik::BodyAxes& axes,
                                const ik::Vec3& p_WS,
                                const ik::Quat& R_W_parent);
// True when, from the rest pose, the grip choice reaches an allowed grip
// on `ref` placed with its primitive at p_WP (object turned by R_WO) with
// the arm's joints within their limits.
bool GripFitsFromRest(const TrialWorld& tw, const PrimitiveRef& ref,
                      ik::Arm arm, const ik::Vec3& p_WP, const ik::Quat& R_WO);

// The IK method of --method. Throws std::invalid_argument naming the
// option otherwise.
ik::IkMethod ParseIkMethod(const std::string& method);

}  // namespace objik::exp

#endif  // OBJIK_EXP_SRC_IK_EXPERIMENTS_H_
