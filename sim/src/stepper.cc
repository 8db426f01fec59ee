#include "objik/sim/stepper.h"

#include <chrono>

namespace objik::sim {
namespace {

using Clock = std::chrono::steady_clock;

double MicrosSince(Clock::time_point start) {
  return std::chrono::duration<double, std::micro>(Clock::now() - start)
      .count();
}

}  // namespace

void Stepper::AddCharacter(MujocoCharacter* character, ClipPlayer* player) {
  characters_.push_back({character, player});
}

void Stepper::AddObject(MujocoObject* object) { objects_.push_back(object); }

void Stepper::Animate(double dt) {
  for (Driven& driven : characters_) {
    driven.character->ResetAnimationPose();
    if (!driven.player) continue;
    driven.player->Advance(dt);
    driven.player->Apply(scene_->model(), driven.character->animation_pose());
  }
}

void Stepper::Physics(double dt) {
  const mjModel* m = scene_->model();
  mjData* d = scene_->data();
  for (MujocoObject* object : objects_) object->PrepareStep(dt);
  for (Driven& driven : characters_) driven.character->PrepareStep(dt);
  mj_step1(m, d);
  for (Driven& driven : characters_) driven.character->ComputeControls();
  mj_step2(m, d);
  for (MujocoObject* object : objects_) object->FinishStep();
  for (Driven& driven : characters_) driven.character->FinishStep();
  scene_->InvalidatePoses();  // integration moved the free bodies
  scene_->RefreshPoses();
}

void Stepper::UpdateIk(double dt) {
  for (Driven& driven : characters_) driven.character->BeginIkFrame(dt);
  if (ik_update_) ik_update_(dt);
  for (Driven& driven : characters_) driven.character->EndIkFrame();
}

void Stepper::Step() {
  const double dt = scene_->timestep();
  const Clock::time_point start = Clock::now();
  Animate(dt);
  timing_.animation_us = MicrosSince(start);
  const Clock::time_point physics = Clock::now();
  Physics(dt);
  timing_.physics_us = MicrosSince(physics);
  const Clock::time_point ik = Clock::now();
  // MuJoCo's forward kinematics run for the IK's reads (kinematic mode:
  // after the IK frame's first qpos write) is MuJoCo's time, not the IK's
  const double refresh_before = scene_->refresh_us();
  UpdateIk(dt);
  const double refresh_in_ik = scene_->refresh_us() - refresh_before;
  timing_.ik_us = MicrosSince(ik) - refresh_in_ik;
  const Clock::time_point kinematics = Clock::now();
  scene_->RefreshPoses();  // the final pose, as readers of mjData expect
  timing_.kinematics_us = MicrosSince(kinematics) + refresh_in_ik;
  timing_.total_us = MicrosSince(start);
}

}  // namespace objik::sim
