// The object interface of SPEC §1 over a MuJoCo body with grip sites.
#ifndef OBJIK_SIM_MUJOCO_OBJECT_H_
#define OBJIK_SIM_MUJOCO_OBJECT_H_

#include <memory>
#include <string>
#include <vector>

#include "objik/ik/object.h"
#include "objik/sim/scene.h"

namespace objik::sim {

// Reads the grip sites of `body` (CONTRACT.md "Grasp primitives"), in model
// order. Throws SceneError naming the scene, site and field when a site's
// size does not fit its primitive (e.g. a radius of 0).
std::vector<ik::Primitive> GripPrimitives(const Scene& scene, int body);

// An object: a body carrying grip sites. A free body (free joint) can be
// placed and carried; a hinged or fixed one moves only as its joints allow,
// so SetPosition/SetRotation and carrying do nothing for it.
//
// Carrying (SPEC §1, §9): IKStartCarrying() takes the body out of free-body
// physics: from then on it stays exactly at the pose last set (starting at
// its current pose, so there is no snap) and it does not collide. Its
// velocity is the rate of change of that pose over the last step (also when
// it was set again after that step began). IKStopCarrying() hands it back
// to physics with that linear and angular velocity: a release at speed is
// a throw.
class MujocoObject final : public ik::Object {
 public:
  // Throws SceneError when the body does not exist or a grip site is bad.
  MujocoObject(Scene* scene, const std::string& body);

  // Every body of the scene that carries grip sites, in model order.
  static std::vector<std::unique_ptr<MujocoObject>> FindAll(Scene* scene);

  // ik::Object.
  std::string Name() const override { return name_; }
  ik::Vec3 Position() const override;
  ik::Quat Rotation() const override;
  void SetPosition(const ik::Vec3& p_WO) override;
  void SetRotation(const ik::Quat& R_WO) override;
  const std::vector<ik::Primitive>& Primitives() const override {
    return primitives_;
  }
  void IKStartCarrying() override;
  void IKStopCarrying() override;

  int body() const { return body_; }
  bool is_free() const { return free_qpos_ >= 0; }
  bool carried() const { return carried_; }
  // World linear [m/s] and angular [rad/s] velocity of the carried pose.
  const ik::Vec3& carried_velocity() const { return v_W_; }
  const ik::Vec3& carried_angular_velocity() const { return w_W_; }

  // Per-step hooks for the Stepper: pin a carried object before and after
  // the physics step.
  void PrepareStep(double dt);
  void FinishStep();

 private:
  void Pin();
  void SetCollisions(bool on);
  // v_W_, w_W_ from the carried pose now and at the last step (dt_ > 0).
  void CarriedVelocity();

  Scene* scene_;
  int body_;
  std::string name_;
  std::vector<ik::Primitive> primitives_;
  int free_qpos_ = -1;  // qpos address of the free joint, or -1
  int free_dof_ = -1;   // dof address of the free joint
  bool carried_ = false;
  ik::Vec3 p_WO_{0.0};  // carried pose
  ik::Quat R_WO_{1, 0, 0, 0};
  ik::Vec3 p_prev_{0.0};  // carried pose at the previous step
  ik::Quat R_prev_{1, 0, 0, 0};
  ik::Vec3 v_W_{0.0};
  ik::Vec3 w_W_{0.0};
  double dt_ = 0;                   // timestep of the last PrepareStep [s]
  bool placed_since_step_ = false;  // pose set while carried since then
  std::vector<int> saved_contype_, saved_conaffinity_;
};

}  // namespace objik::sim

#endif  // OBJIK_SIM_MUJOCO_OBJECT_H_
