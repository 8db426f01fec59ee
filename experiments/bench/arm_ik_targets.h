// One fixed set of arm IK jobs for the BM_ArmIk benchmarks (issue 3): a
// typical rig in a T-pose rest, a character facing +x in a z-up world, and
// seeded random reachable wrist targets with plausible hand axes. Every
// method gets the same targets, so the figures compare.
#ifndef OBJIK_EXPERIMENTS_BENCH_ARM_IK_TARGETS_H_
#define OBJIK_EXPERIMENTS_BENCH_ARM_IK_TARGETS_H_

#include <cmath>
#include <glm/gtc/quaternion.hpp>
#include <random>
#include <vector>

#include "objik/ik/arm_ik.h"

namespace objik::bench {

// Body axes of a character facing +x in a z-up world (SPEC §3).
inline ik::BodyAxes BenchBodyAxes() {
  ik::BodyAxes axes;
  axes.right = {0, -1, 0};
  axes.up = {0, 0, 1};
  axes.forward = {1, 0, 0};  // up × right
  return axes;
}

// A typical right arm (upper 0.3255 m, forearm 0.2555 m, hand 0.189 m) whose
// bone frames are the world frame in its T-pose rest: arm along `right`,
// palm down, elbow straight, flexion about `up` (the forearm folds forward).
inline ik::ArmRig BenchArmRig() {
  const ik::BodyAxes axes = BenchBodyAxes();
  ik::ArmRig rig;
  rig.upper_dir_U = axes.right;
  rig.fore_dir_F = axes.right;
  rig.elbow_axis_F = axes.up;
  rig.hand_long_H = axes.right;
  rig.hand_back_H = axes.up;
  rig.upper_len = 0.3255;
  rig.fore_len = 0.2555;
  rig.hand_len = 0.189;
  rig.hand_thickness = 0.03;
  return rig;
}

// `count` right-arm jobs for `method`, each starting from the rest pose:
// targets uniformly distributed in direction around the shoulder, at
// distances between just past the elbow's 150° fold and 98 % of full reach;
// hand long axis within about 25° of the shoulder → target direction, back
// of the hand up-ish, turned by up to ±90° about the long axis. Seeded:
// the same jobs on every call.
inline std::vector<ik::ArmIkJob> MakeArmIkJobs(int count, ik::IkMethod method) {
  std::mt19937 rng(20070412);
  std::normal_distribution<double> gauss(0, 1);
  std::uniform_real_distribution<double> uniform(0, 1);
  const auto random_dir = [&] {
    return glm::normalize(ik::Vec3(gauss(rng), gauss(rng), gauss(rng)));
  };
  ik::ArmIkJob base;
  base.arm = ik::Arm::kRight;
  base.axes = BenchBodyAxes();
  base.p_WS = {0.0, -0.18, 1.43};
  base.rig = BenchArmRig();
  base.method = method;
  const double a = base.rig.upper_len;
  const double b = base.rig.fore_len;
  const double c_fold =
      std::sqrt(a * a + b * b - 2 * a * b * std::cos(M_PI / 6));
  std::vector<ik::ArmIkJob> jobs(count, base);
  for (ik::ArmIkJob& job : jobs) {
    const ik::Vec3 n = random_dir();
    const double c =
        c_fold * 1.05 + uniform(rng) * (0.98 * (a + b) - c_fold * 1.05);
    job.p_WT = job.p_WS + c * n;
    job.hand_long_W = glm::normalize(n + 0.45 * random_dir());
    ik::Vec3 back = base.axes.up -
                    glm::dot(base.axes.up, job.hand_long_W) * job.hand_long_W;
    if (glm::length(back) < 1e-3)
      back = glm::cross(job.hand_long_W, base.axes.right);
    back = glm::normalize(back);
    const double twist = (uniform(rng) - 0.5) * M_PI;
    job.hand_back_W = glm::angleAxis(twist, job.hand_long_W) * back;
  }
  return jobs;
}

}  // namespace objik::bench

#endif  // OBJIK_EXPERIMENTS_BENCH_ARM_IK_TARGETS_H_
