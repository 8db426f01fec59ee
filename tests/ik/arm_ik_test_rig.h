// Hand-built arm rigs, root transforms and checks for the arm IK tests.
// Canonical body frame: a character facing +x in a z-up world (as MuJoCo).
#ifndef OBJIK_TESTS_IK_ARM_IK_TEST_RIG_H_
#define OBJIK_TESTS_IK_ARM_IK_TEST_RIG_H_

#include <cmath>
#include <glm/gtc/quaternion.hpp>
#include <random>

#include "objik/ik/arm_ik.h"

namespace objik::ik::testing {

inline constexpr double kDeg = M_PI / 180;
inline constexpr double kUpperLen = 0.3255;  // [m]
inline constexpr double kForeLen = 0.2555;   // [m]
inline constexpr double kHandLen = 0.189;    // [m]
inline constexpr double kMaxFlexDeg = 150;   // elbow range of the solver

inline BodyAxes CanonicalAxes() {
  BodyAxes axes;
  axes.right = {0, -1, 0};
  axes.up = {0, 0, 1};
  axes.forward = {1, 0, 0};  // up × right
  return axes;
}

inline Vec3 RightShoulder() { return {0.0, -0.18, 1.43}; }

// Reflection of world through the sagittal plane (x_body = 0) of the
// canonical frame: v ↦ v − 2 (v · right) right.
inline Vec3 Mirror(const Vec3& v) {
  const Vec3 r = CanonicalAxes().right;
  return v - 2 * glm::dot(v, r) * r;
}
// A rotation seen in the mirror: M R M, i.e. (w, −M v).
inline Quat Mirror(const Quat& q) {
  const Vec3 v = -Mirror(Vec3(q.x, q.y, q.z));
  return Quat(q.w, v.x, v.y, v.z);
}

// A right arm whose rest pose is a T-pose with the elbow flexed forward by
// `rest_flex_deg` (0 = straight), palm down, elbow axis = up. The bones'
// own frames are turned away from world by fixed, unrelated rotations so
// that no rig vector is a world axis.
inline ArmRig RightArmRig(double rest_flex_deg) {
  const BodyAxes axes = CanonicalAxes();
  const Quat R_WU = glm::angleAxis(0.7, glm::normalize(Vec3(1, 2, 3)));
  const Quat R_WF = glm::angleAxis(-1.9, glm::normalize(Vec3(-2, 1, 0.5)));
  const Quat R_WH = glm::angleAxis(2.6, glm::normalize(Vec3(0.3, -1, 2)));
  const Vec3 fore_W =
      glm::angleAxis(rest_flex_deg * kDeg, axes.up) * axes.right;
  ArmRig rig;
  rig.upper_dir_U = glm::conjugate(R_WU) * axes.right;
  rig.fore_dir_F = glm::conjugate(R_WF) * fore_W;
  rig.elbow_axis_F = glm::conjugate(R_WF) * axes.up;
  rig.R_UF_rest = glm::conjugate(R_WU) * R_WF;
  rig.elbow_rest_rad = rest_flex_deg * kDeg;
  rig.R_FH_rest = glm::conjugate(R_WF) * R_WH;
  rig.hand_long_H = glm::conjugate(R_WH) * fore_W;
  rig.hand_back_H = glm::conjugate(R_WH) * axes.up;
  rig.upper_len = kUpperLen;
  rig.fore_len = kForeLen;
  rig.hand_len = kHandLen;
  rig.hand_thickness = 0.03;
  return rig;
}

// The mirror image of a rig (a left arm from a right one and back): bone
// frames M R M, so directions map by M and rotation axes by −M.
inline ArmRig MirrorRig(const ArmRig& rig) {
  ArmRig m = rig;
  m.upper_dir_U = Mirror(rig.upper_dir_U);
  m.fore_dir_F = Mirror(rig.fore_dir_F);
  m.elbow_axis_F = -Mirror(rig.elbow_axis_F);
  m.R_UF_rest = Mirror(rig.R_UF_rest);
  m.R_FH_rest = Mirror(rig.R_FH_rest);
  m.hand_long_H = Mirror(rig.hand_long_H);
  m.hand_back_H = Mirror(rig.hand_back_H);
  return m;
}

inline Arm OtherArm(Arm arm) {
  return arm == Arm::kRight ? Arm::kLeft : Arm::kRight;
}

// A job in the canonical frame for one arm: the left arm is the mirror
// image of the right one (mirrored shoulder and rig).
inline ArmIkJob CanonicalJob(Arm arm, double rest_flex_deg = 10) {
  ArmIkJob job;
  job.arm = arm;
  job.axes = CanonicalAxes();
  job.rig = RightArmRig(rest_flex_deg);
  job.p_WS = RightShoulder();
  if (arm == Arm::kLeft) {
    job.rig = MirrorRig(job.rig);
    job.p_WS = Mirror(job.p_WS);
  }
  job.p_WT = job.p_WS + Vec3(0.4, 0, -0.1);
  job.hand_long_W = job.axes.forward;
  job.hand_back_W = job.axes.up;
  return job;
}

// The whole job seen in the mirror: the other arm, on the mirrored rig.
inline ArmIkJob MirrorJob(const ArmIkJob& job) {
  ArmIkJob m = job;
  m.arm = OtherArm(job.arm);
  m.rig = MirrorRig(job.rig);
  m.p_WS = Mirror(job.p_WS);
  m.p_WT = Mirror(job.p_WT);
  m.hand_long_W = Mirror(job.hand_long_W);
  m.hand_back_W = Mirror(job.hand_back_W);
  // the mirrored character has the same body axes
  return m;
}

// A rigid root transform applied to a whole job (body axes included).
struct RootTransform {
  const char* name;
  Quat R{1, 0, 0, 0};
  Vec3 t{0.0};
  bool mirror = false;  // MirrorJob first
};

inline RootTransform Roots(int i) {
  switch (i) {
    case 0:
      return {"identity"};
    case 1:
      return {"translated", Quat(1, 0, 0, 0), Vec3(3.5, -120.25, 0.75)};
    case 2:
      return {"rotated",
              glm::angleAxis(2.2, glm::normalize(Vec3(0.4, -1, 0.8))),
              Vec3(-1, 2, 0.5)};
    default:
      return {"mirrored", Quat(1, 0, 0, 0), Vec3(0.0), true};
  }
}
inline constexpr int kRootCount = 4;

inline ArmIkJob Apply(const RootTransform& root, const ArmIkJob& job) {
  ArmIkJob m = root.mirror ? MirrorJob(job) : job;
  m.p_WS = root.R * m.p_WS + root.t;
  m.p_WT = root.R * m.p_WT + root.t;
  m.hand_long_W = root.R * m.hand_long_W;
  m.hand_back_W = root.R * m.hand_back_W;
  m.axes.right = root.R * m.axes.right;
  m.axes.up = root.R * m.axes.up;
  m.axes.forward = root.R * m.axes.forward;
  return m;
}

// Closest reach of the solver's elbow (150° flexion) [m].
inline double FoldedReach() {
  return std::sqrt(kUpperLen * kUpperLen + kForeLen * kForeLen -
                   2 * kUpperLen * kForeLen *
                       std::cos((180 - kMaxFlexDeg) * kDeg));
}

inline Vec3 RandomDirection(std::mt19937* rng) {
  std::normal_distribution<double> gauss(0, 1);
  return glm::normalize(Vec3(gauss(*rng), gauss(*rng), gauss(*rng)));
}

// A random reachable target and random (unit, orthogonal) hand axes.
inline void RandomizeTarget(std::mt19937* rng, ArmIkJob* job) {
  std::uniform_real_distribution<double> uniform(0, 1);
  const double near = FoldedReach() + 1e-4;
  const double far = kUpperLen + kForeLen - 1e-4;
  job->p_WT =
      job->p_WS + (near + uniform(*rng) * (far - near)) * RandomDirection(rng);
  job->hand_long_W = RandomDirection(rng);
  const Vec3 other = RandomDirection(rng);
  job->hand_back_W = glm::normalize(other - glm::dot(other, job->hand_long_W) *
                                                job->hand_long_W);
}

}  // namespace objik::ik::testing

#endif  // OBJIK_TESTS_IK_ARM_IK_TEST_RIG_H_
