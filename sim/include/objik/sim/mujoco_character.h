// The character interface of SPEC §1 over a MuJoCo body subtree.
#ifndef OBJIK_SIM_MUJOCO_CHARACTER_H_
#define OBJIK_SIM_MUJOCO_CHARACTER_H_

#include <string>
#include <vector>

#include "objik/ik/character.h"
#include "objik/sim/bone_joints.h"
#include "objik/sim/joint_controls.h"
#include "objik/sim/scene.h"

namespace objik::sim {

// How the character's joints follow their targets.
enum class DriveMode {
  kKinematic,  // qpos is written directly (mj_kinematics refreshes poses)
  kDynamic,    // joints track targets through their actuators (SPEC §1)
};

// Gains of the dynamic mode: computed-torque PD, so every joint behaves like
// a critically damped oscillator of this frequency, plus qfrc_bias.
struct TrackingGains {
  double frequency_hz = 6.0;   // natural frequency of the tracking error
  double damping_ratio = 1.0;  // 1 = critically damped
};

// Bones are the bodies of the subtree rooted at `root_body`, in model order
// (bone 0 is the root). The character reads poses from mjData and writes
// joint positions (kinematic) or joint targets (dynamic).
//
// Targets: the host's animation writes a pose into animation_pose(); bones the
// IK sets (SetBone) override it with weight 1 and fade back to the animation
// over `blend_out_s` once the IK stops sending them (SPEC §2 "host blends
// back").
class MujocoCharacter final : public ik::Character {
 public:
  // Throws SceneError when the body does not exist or a body of the subtree
  // has joints the adapter cannot drive (see BoneJoints).
  MujocoCharacter(Scene* scene, const std::string& root_body);

  // ik::Character.
  int BoneCount() const override { return static_cast<int>(bones_.size()); }
  std::string BoneName(ik::BoneId bone) const override;
  ik::Vec3 BonePosition(ik::BoneId bone) const override;
  ik::Quat BoneRotation(ik::BoneId bone) const override;
  double BoneLength(ik::BoneId bone) const override;
  ik::Vec3 Position() const override { return BonePosition(0); }
  ik::Quat Rotation() const override { return BoneRotation(0); }
  ik::BoneId RootBone() const override { return 0; }
  int ChildCount(ik::BoneId bone) const override;
  ik::BoneId Child(ik::BoneId bone, int index) const override;
  ik::BoneId Parent(ik::BoneId bone) const override;
  void SetBone(ik::BoneId bone, const ik::Vec3& translation_P,
               const ik::Quat& rotation_P, ik::BoneFlag flag,
               ik::Arm arm) override;
  // True for a body with exactly one hinge: its axis (the body frame).
  bool BoneHingeAxis(ik::BoneId bone, ik::Vec3* axis_B) const override;
  // True for a body with 1-3 hinges: body_quat, the joints' axes in order
  // and their ranges relative to the reference (MuJoCo: qpos - qpos0).
  bool BoneHinges(ik::BoneId bone, ik::HingeChain* chain) const override;

  // The MuJoCo body of a bone, and the bone of a body (kNoBone outside).
  int BodyOf(ik::BoneId bone) const { return bones_[bone].body; }
  ik::BoneId BoneOfBody(int body) const;
  // Name of the root body.
  std::string RootName() const { return BoneName(0); }

  DriveMode mode() const { return mode_; }
  void SetMode(DriveMode mode) { mode_ = mode; }
  TrackingGains& gains() { return gains_; }
  // Time the IK overrides take to fade back to the animation [s].
  void SetBlendOut(double seconds) { blend_out_s_ = seconds; }

  // The animation pose in qpos layout (nq); only this character's entries
  // are used. ResetAnimationPose() sets them to the model's qpos0.
  std::vector<double>* animation_pose() { return &animation_; }
  void ResetAnimationPose();
  // Forgets the IK overrides and the pose the joints were driven to, as
  // after construction: animation, overrides and target at the model's
  // qpos0 (World::Reset calls it after resetting the simulation, so the
  // first step does not drive the joints back to the last trial's pose).
  void Reset();
  // The pose the joints are driven to: the animation with the IK overrides.
  const std::vector<double>& target_pose() const { return target_; }

  // Per-step hooks for the Stepper (the order is documented there).
  // Before the IK update of a frame: fades every override by dt (bones the
  // IK sends in this frame are back at weight 1 through SetBone).
  void BeginIkFrame(double dt);
  void EndIkFrame();            // after it: the target composed again
  void PrepareStep(double dt);  // before mj_step1: kinematic pinning
  void ComputeControls();       // between mj_step1 and mj_step2
  void FinishStep();            // after mj_step2: kinematic re-pinning

 private:
  struct Bone {
    int body = -1;
    ik::BoneId parent = ik::kNoBone;
    std::vector<ik::BoneId> children;
    BoneJoints joints;
    double length = 0;
    double override_weight = 0;  // 1 while the IK sends the bone
  };
  void RefreshIfDirty() const;
  void ComposeTarget();
  void WriteTargetToQpos();

  Scene* scene_;
  std::vector<Bone> bones_;
  std::vector<int> bone_of_body_;  // (nbody) bone id or kNoBone
  DriveMode mode_ = DriveMode::kKinematic;
  TrackingGains gains_;
  double blend_out_s_ = 0.3;
  std::vector<double> animation_;        // (nq)
  std::vector<double> override_;         // (nq) IK values
  std::vector<double> target_;           // (nq) composed target
  std::vector<double> previous_target_;  // (nq) for kinematic velocities
  std::vector<double> scratch_;          // (nv)
  std::vector<double> torque_;           // (nv)
  JointControls controls_;
};

}  // namespace objik::sim

#endif  // OBJIK_SIM_MUJOCO_CHARACTER_H_
