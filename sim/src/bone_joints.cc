#include "objik/sim/bone_joints.h"

#include <glm/gtc/quaternion.hpp>

#include "objik/sim/errors.h"
#include "objik/sim/mj_math.h"

namespace objik::sim {
namespace {

int QposSize(int type) {
  switch (type) {
    case mjJNT_FREE:
      return 7;
    case mjJNT_BALL:
      return 4;
    default:
      return 1;
  }
}

std::string BodyName(const mjModel* m, int body) {
  const char* name = mj_id2name(m, mjOBJ_BODY, body);
  return name ? name : "#" + std::to_string(body);
}

}  // namespace

BoneJoints BoneJoints::ForBody(const mjModel* m, int body,
                               const std::string& scene) {
  BoneJoints joints;
  joints.first_joint = m->body_jntadr[body];
  joints.joint_count = m->body_jntnum[body];
  if (joints.joint_count == 0) return joints;
  const int first_type = m->jnt_type[joints.first_joint];
  auto fail = [&](const std::string& what) {
    throw SceneError("scene '" + scene + "': body '" + BodyName(m, body) +
                     "' " + what +
                     "; expected no joint, one free joint, one ball joint or "
                     "1-3 hinges");
  };
  if (first_type == mjJNT_FREE || first_type == mjJNT_BALL) {
    if (joints.joint_count != 1) fail("combines a free/ball joint with others");
    joints.kind =
        first_type == mjJNT_FREE ? JointKind::kFree : JointKind::kBall;
    return joints;
  }
  if (joints.joint_count > kMaxFitHinges) fail("has more than 3 joints");
  joints.kind = JointKind::kHinges;
  for (int j = joints.first_joint; j < joints.first_joint + joints.joint_count;
       ++j) {
    if (m->jnt_type[j] != mjJNT_HINGE) fail("has a slide joint");
    const int adr = m->jnt_qposadr[j];
    const double ref = m->qpos0[adr];
    Hinge hinge;
    hinge.axis = glm::normalize(ToVec3(m->jnt_axis + 3 * j));
    if (m->jnt_limited[j]) {
      hinge.lower = m->jnt_range[2 * j] - ref;
      hinge.upper = m->jnt_range[2 * j + 1] - ref;
    }
    joints.hinges.push_back(hinge);
    joints.hinge_qpos.push_back(adr);
    joints.hinge_ref.push_back(ref);
  }
  return joints;
}

void BoneJoints::Solve(const mjModel* m, int body, const ik::Vec3& p_PB,
                       const ik::Quat& R_PB, double* qpos) const {
  if (kind == JointKind::kFixed) return;
  const int adr = m->jnt_qposadr[first_joint];
  if (kind == JointKind::kFree) {
    FromVec3(p_PB, qpos + adr);
    FromQuat(glm::normalize(R_PB), qpos + adr + 3);
    return;
  }
  // joint rotation = body_quat^-1 * parent-local rotation
  const ik::Quat R_J =
      glm::normalize(glm::conjugate(ToQuat(m->body_quat + 4 * body)) * R_PB);
  if (kind == JointKind::kBall) {
    FromQuat(R_J, qpos + adr);
    return;
  }
  const size_t n = hinges.size();
  if (solved_ && R_J == solved_R_J_) {
    bool same = true;
    for (size_t k = 0; k < n; ++k)
      same &= qpos[hinge_qpos[k]] == solved_qpos_[k];
    if (same) return;  // the fit from here is what is there
  }
  std::vector<double> start(n);
  for (size_t k = 0; k < n; ++k) {
    start[k] = qpos[hinge_qpos[k]] - hinge_ref[k];
  }
  HingeFitResult fit = FitHinges(hinges, R_J, start);
  for (size_t k = 0; k < n; ++k) {
    qpos[hinge_qpos[k]] = fit.angles[k] + hinge_ref[k];
    solved_qpos_[k] = qpos[hinge_qpos[k]];
  }
  solved_R_J_ = R_J;
  solved_ = true;
}

void BoneJoints::Copy(const mjModel* m, const double* from, double* to) const {
  for (int j = first_joint; j < first_joint + joint_count; ++j) {
    const int adr = m->jnt_qposadr[j];
    for (int i = 0; i < QposSize(m->jnt_type[j]); ++i)
      to[adr + i] = from[adr + i];
  }
}

void BoneJoints::Blend(const mjModel* m, const double* a, const double* b,
                       double w, double* to) const {
  for (int j = first_joint; j < first_joint + joint_count; ++j) {
    const int adr = m->jnt_qposadr[j];
    const int type = m->jnt_type[j];
    const int linear = type == mjJNT_FREE ? 3 : (type == mjJNT_BALL ? 0 : 1);
    for (int i = 0; i < linear; ++i) {
      to[adr + i] = (1 - w) * a[adr + i] + w * b[adr + i];
    }
    if (type == mjJNT_FREE || type == mjJNT_BALL) {
      const int q = adr + linear;
      FromQuat(glm::slerp(ToQuat(a + q), ToQuat(b + q), w), to + q);
    }
  }
}

}  // namespace objik::sim
