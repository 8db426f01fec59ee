// One simulation step, in the order SPEC §1 requires. This is the one place
// that order is defined:
//
//   1. animation      each character's clip player advances by dt and writes
//                     its pose (over the rest pose) as the animation target;
//   2. physics        carried objects are pinned to their carried pose;
//                     kinematic characters are pinned to their target (with
//                     its velocity), dynamic ones get computed-torque
//                     controls between mj_step1 and mj_step2; pins are
//                     re-applied after the step and mj_kinematics makes every
//                     pose current;
//   3. IK update      the IK overrides fade back to the animation as though
//                     no bone were sent (kinematic: written to qpos); then
//                     the hook (the IK framework's Update(dt)) reads the
//                     current bones and objects and sends bones (SetBone:
//                     back at weight 1; kinematic: written to qpos at once)
//                     and object poses;
//   4. bones applied  the target is composed from the animation and the
//                     overrides; kinematic: qpos already holds it; dynamic:
//                     tracked from the next step on; mj_kinematics makes
//                     the final pose current (timed apart from the IK).
//
// Nothing moves a kinematic character between stage 3's reads and the end of
// the step, so an object the IK places in a hand (CARRY) is where that hand
// ends the step, also while the arm blends back to the animation.
#ifndef OBJIK_SIM_STEPPER_H_
#define OBJIK_SIM_STEPPER_H_

#include <functional>
#include <vector>

#include "objik/sim/clip_player.h"
#include "objik/sim/mujoco_character.h"
#include "objik/sim/mujoco_object.h"
#include "objik/sim/scene.h"

namespace objik::sim {

// Wall-clock cost of the last step [µs] (for metrics, never for logic).
struct StepTiming {
  double animation_us = 0;
  double physics_us = 0;
  double ik_us = 0;          // the IK update and writing its bones to qpos
                             // (without the mj_kinematics it asked for)
  double kinematics_us = 0;  // forward kinematics (mj_kinematics): of the
                             // step's final pose, for whoever reads the
                             // poses, and any the IK's reads asked for
  double total_us = 0;
};

// Advances a scene by one MuJoCo timestep per Step().
class Stepper {
 public:
  explicit Stepper(Scene* scene) : scene_(scene) {}

  // Registers a character and, optionally, the clip player animating it.
  // Neither is owned; both must outlive the stepper.
  void AddCharacter(MujocoCharacter* character, ClipPlayer* player = nullptr);
  // Registers an object (not owned).
  void AddObject(MujocoObject* object);
  // The IK update of stage 3, called with the timestep.
  void SetIkUpdate(std::function<void(double dt)> update) {
    ik_update_ = std::move(update);
  }

  // One step of the four stages above.
  void Step();
  // Simulation time [s].
  double time() const { return scene_->data()->time; }
  const StepTiming& timing() const { return timing_; }

 private:
  struct Driven {
    MujocoCharacter* character;
    ClipPlayer* player;
  };
  void Animate(double dt);
  void Physics(double dt);
  void UpdateIk(double dt);

  Scene* scene_;
  std::vector<Driven> characters_;
  std::vector<MujocoObject*> objects_;
  std::function<void(double)> ik_update_;
  StepTiming timing_;
};

}  // namespace objik::sim

#endif  // OBJIK_SIM_STEPPER_H_
