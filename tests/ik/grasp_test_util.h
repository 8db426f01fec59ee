// Shared scene helpers for the grasp primitive tests.
#ifndef OBJIK_TESTS_IK_GRASP_TEST_UTIL_H_
#define OBJIK_TESTS_IK_GRASP_TEST_UTIL_H_

#include <cmath>
#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/mat3x3.hpp>

#include "objik/ik/grasp.h"

namespace objik::ik::grasp_test {

// This project's humanoid: faces +x, left = +y, shoulders 0.4 m apart.
inline BodyAxes HumanoidAxes() {
  BodyAxes axes;
  axes.right = {0, -1, 0};
  axes.up = {0, 0, 1};
  axes.forward = {1, 0, 0};
  return axes;
}
inline const Vec3 kRightShoulder{0, -0.2, 1.4315};
inline const Vec3 kLeftShoulder{0, 0.2, 1.4315};
inline constexpr double kUpperLen = 0.3255;
inline constexpr double kHandLen = 0.189;
inline constexpr double kHandThickness = 0.03;

// A job for the humanoid's right (or left) arm on a primitive of `type` at
// p_WO, rotated by R_WO, with the given sizes.
inline GraspJob MakeJob(PrimitiveType type, const Vec3& p_WO, const Quat& R_WO,
                        std::array<double, 3> size, Arm arm = Arm::kRight) {
  GraspJob job;
  job.primitive.type = type;
  job.primitive.size = size;
  job.p_WO = p_WO;
  job.R_WO = R_WO;
  job.arm = arm;
  job.axes = HumanoidAxes();
  job.p_WS = arm == Arm::kLeft ? kLeftShoulder : kRightShoulder;
  job.upper_len = kUpperLen;
  job.hand_len = kHandLen;
  job.hand_thickness = kHandThickness;
  return job;
}

// Mirror of a point or direction across the body's sagittal plane.
inline Vec3 MirrorPoint(const GraspJob& job, const Vec3& p) {
  const Vec3& r = job.axes.right;
  const Vec3 centre = job.p_WS - (job.arm == Arm::kLeft ? -0.2 : 0.2) * r;
  return p - 2 * glm::dot(p - centre, r) * r;
}
inline Vec3 MirrorDir(const BodyAxes& axes, const Vec3& v) {
  return v - 2 * glm::dot(v, axes.right) * axes.right;
}

// The mirrored scene for the other arm: object and primitive frames
// reflected (site x flipped so the frame stays right-handed; y and z, which
// carry meaning for edge/cylinder/sphere/button, mirror exactly).
inline GraspJob MirrorJob(const GraspJob& job) {
  GraspJob m = job;
  m.arm = job.arm == Arm::kLeft ? Arm::kRight : Arm::kLeft;
  m.p_WS = MirrorPoint(job, job.p_WS);
  m.p_WO = MirrorPoint(job, job.p_WO);
  const Quat R = job.R_WO;
  const glm::dmat3 cols(-MirrorDir(job.axes, R * Vec3(1, 0, 0)),
                        MirrorDir(job.axes, R * Vec3(0, 1, 0)),
                        MirrorDir(job.axes, R * Vec3(0, 0, 1)));
  m.R_WO = glm::normalize(glm::quat_cast(cols));
  return m;
}

// A rigid motion of the whole scene (rotation Q, then translation t).
inline GraspJob MoveJob(const GraspJob& job, const Quat& Q, const Vec3& t) {
  GraspJob m = job;
  m.axes.right = Q * job.axes.right;
  m.axes.up = Q * job.axes.up;
  m.axes.forward = Q * job.axes.forward;
  m.p_WS = Q * job.p_WS + t;
  m.p_WO = Q * job.p_WO + t;
  m.R_WO = glm::normalize(Q * job.R_WO);
  return m;
}

// Rotation by `deg` about a (normalised) axis.
inline Quat AxisAngle(double deg, Vec3 axis) {
  return glm::angleAxis(deg * M_PI / 180, glm::normalize(axis));
}

}  // namespace objik::ik::grasp_test

#endif  // OBJIK_TESTS_IK_GRASP_TEST_UTIL_H_
