// The joints of one body and how a bone rotation maps onto them.
#ifndef OBJIK_SIM_BONE_JOINTS_H_
#define OBJIK_SIM_BONE_JOINTS_H_

#include <mujoco/mujoco.h>

#include <string>
#include <vector>

#include "objik/ik/types.h"
#include "objik/sim/hinge_fit.h"

namespace objik::sim {

// What drives a bone's rotation.
enum class JointKind {
  kFixed,   // no joint: SetBone cannot change it
  kFree,    // free joint (a floating root): position and rotation
  kBall,    // one ball joint: exact
  kHinges,  // 1-3 hinge joints: best fit, clamped to their ranges
};

// The joints of one body (MuJoCo applies them in order after body_quat).
struct BoneJoints {
  JointKind kind = JointKind::kFixed;
  int first_joint = -1;  // model joint id of the first joint
  int joint_count = 0;
  std::vector<Hinge> hinges;      // kHinges: axes and limits
  std::vector<int> hinge_qpos;    // kHinges: qpos address per hinge
  std::vector<double> hinge_ref;  // kHinges: qpos0 per hinge (MuJoCo's ref)

  // Classifies the joints of `body`; throws SceneError naming the scene file
  // and the body when the combination is not supported.
  static BoneJoints ForBody(const mjModel* m, int body,
                            const std::string& scene);

  // Writes into `qpos` (nq) the joint values that give the body the
  // parent-local rotation `R_PB` (and, for a free joint, the position
  // `p_PB`); `qpos` also provides the current values (continuity). Hinges
  // are not refitted when the rotation and the current values are those of
  // the previous Solve (its result: the fit from there).
  void Solve(const mjModel* m, int body, const ik::Vec3& p_PB,
             const ik::Quat& R_PB, double* qpos) const;

  // Copies this bone's joint values from `from` into `to` (both nq).
  void Copy(const mjModel* m, const double* from, double* to) const;
  // to = blend of a (weight 1-w) and b (weight w), per joint kind.
  void Blend(const mjModel* m, const double* a, const double* b, double w,
             double* to) const;

 private:
  // kHinges: the previous Solve's joint rotation and the values it wrote
  mutable bool solved_ = false;
  mutable ik::Quat solved_R_J_{1, 0, 0, 0};
  mutable double solved_qpos_[kMaxFitHinges] = {0, 0, 0};
};

}  // namespace objik::sim

#endif  // OBJIK_SIM_BONE_JOINTS_H_
