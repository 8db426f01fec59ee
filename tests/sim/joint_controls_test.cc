// The computed-torque drive (joint_controls.h): a moving target is followed
// without the PD's velocity lag 2ζ/ω, thanks to the feed-forward of the
// target's velocity and acceleration, also at a catching arm's speed; a gap
// in time drops the history; a motor at its limit slows its subtree.
#include "objik/sim/joint_controls.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "mujoco_fixture.h"

namespace objik::sim {
namespace {

using testing::MujocoTest;

// One hinge arm with a plain motor, no gravity torque about the axis.
constexpr char kHinge[] = R"(
<mujoco>
  <compiler autolimits="true"/>
  <option timestep="0.002"/>
  <worldbody>
    <body name="arm">
      <joint name="h" type="hinge" axis="0 0 1" damping="0.5"/>
      <geom type="capsule" fromto="0 0 0 0.3 0 0" size="0.03" mass="1"/>
    </body>
  </worldbody>
  <actuator><motor name="h" joint="h" gear="1" ctrlrange="-100 100"/></actuator>
</mujoco>)";

constexpr double kOmega = 2 * M_PI * 6;  // the humanoid's 6 Hz drive
constexpr double kSpeed_radps = 2;       // the target's speed
// A shoulder matching a thrown ball's speed (`objik run catch`) [rad/s].
constexpr double kCatchSpeed_radps = 35;

// Tracks a target ramping at `speed` for `seconds`; returns the final lag
// of the joint behind the target [s].
double RampLag(const mjModel* m, mjData* d, JointControls* controls,
               double seconds, double speed = kSpeed_radps) {
  std::vector<double> target(m->nq), scratch(m->nv), acc(m->nv);
  while (d->time < seconds) {
    target[0] = speed * (d->time + m->opt.timestep);
    mj_step1(m, d);
    controls->TrackTarget(m, d, target.data(), kOmega * kOmega, 2 * kOmega,
                          scratch.data(), acc.data());
    mj_step2(m, d);
  }
  return (speed * d->time - d->qpos[0]) / speed;
}

TEST_F(MujocoTest, FollowsAMovingTargetWithoutThePdLag) {
  Scene& scene = Load(kHinge);
  JointControls controls(scene.model(), 1, 1);
  const double lag = RampLag(scene.model(), scene.data(), &controls, 0.5);
  // a PD alone lags 2ζ/ω = 53 ms; with the feed-forward under 2 steps
  EXPECT_LT(std::abs(lag), 2 * scene.timestep()) << lag;
  EXPECT_NEAR(scene.data()->qvel[0], kSpeed_radps, 1e-3);
}

TEST_F(MujocoTest, FollowsAFastCatchingMotionAtItsSpeed) {
  // the feed-forward's speed bound must not cut a real fast motion: with
  // the bound below it, the drive held the joint back (issue 6)
  Scene& scene = Load(kHinge);
  JointControls controls(scene.model(), 1, 1);
  const double lag =
      RampLag(scene.model(), scene.data(), &controls, 0.5, kCatchSpeed_radps);
  EXPECT_LT(std::abs(lag), 2 * scene.timestep()) << lag;
  EXPECT_NEAR(scene.data()->qvel[0], kCatchSpeed_radps,
              1e-3 * kCatchSpeed_radps);
}

TEST_F(MujocoTest, ForgetsTheTargetHistoryAfterAReset) {
  Scene& scene = Load(kHinge);
  const mjModel* m = scene.model();
  mjData* d = scene.data();
  JointControls controls(m, 1, 1);
  RampLag(m, d, &controls, 0.2);
  // after a reset the first step has no feed-forward: with the joint and
  // the target at rest at 0 the drive asks for nothing
  mj_resetData(m, d);
  std::vector<double> target(m->nq, 0.0), scratch(m->nv), acc(m->nv);
  mj_step1(m, d);
  controls.TrackTarget(m, d, target.data(), kOmega * kOmega, 2 * kOmega,
                       scratch.data(), acc.data());
  EXPECT_EQ(acc[0], 0.0);
  EXPECT_EQ(d->ctrl[0], 0.0);
}

// Two hinges in series (a shoulder and an elbow) without gravity; the
// motors' ranges are the test's parameters.
std::string TwoHinges(double shoulder_limit, double elbow_limit) {
  return R"(
<mujoco>
  <compiler autolimits="true"/>
  <option timestep="0.002" gravity="0 0 0"/>
  <worldbody>
    <body name="upper">
      <joint name="s" type="hinge" axis="0 0 1"/>
      <geom type="capsule" fromto="0 0 0 0.3 0 0" size="0.03" mass="2"/>
      <body name="fore" pos="0.3 0 0">
        <joint name="e" type="hinge" axis="0 0 1"/>
        <geom type="capsule" fromto="0 0 0 0.25 0 0" size="0.025" mass="1"/>
      </body>
    </body>
  </worldbody>
  <actuator>
    <motor name="s" joint="s" ctrlrange="-)" +
         std::to_string(shoulder_limit) + " " + std::to_string(shoulder_limit) +
         R"("/>
    <motor name="e" joint="e" ctrlrange="-)" +
         std::to_string(elbow_limit) + " " + std::to_string(elbow_limit) +
         R"("/>
  </actuator>
</mujoco>)";
}

// One drive step of the two hinges from rest toward (1, 0.5) rad, where
// the PD asks kp · (1, 0.5): the accelerations asked and the controls.
class SaturationTest : public MujocoTest {
 protected:
  void StepToward(double shoulder_limit, double elbow_limit) {
    const std::string xml = TwoHinges(shoulder_limit, elbow_limit);
    Scene& scene = Load(xml);
    const mjModel* m = scene.model();
    mjData* d = scene.data();
    JointControls controls(m, 1, 2);
    std::vector<double> target{1.0, 0.5}, scratch(m->nv);
    acc_.assign(m->nv, 0.0);
    mj_step1(m, d);
    controls.TrackTarget(m, d, target.data(), kp_, 2 * kOmega, scratch.data(),
                         acc_.data());
    ctrl_.assign(d->ctrl, d->ctrl + m->nu);
  }

  const double kp_ = kOmega * kOmega;
  std::vector<double> acc_, ctrl_;
};

TEST_F(SaturationTest, ASaturatingShoulderSlowsTheArmBelowItAlongItsPath) {
  StepToward(1, 1000);
  // both joints slowed by one factor: the arm keeps its joint-space path
  EXPECT_LT(acc_[0], kp_);
  EXPECT_GT(acc_[0], 0);
  EXPECT_NEAR(acc_[1] / acc_[0], 0.5, 1e-12);
  // the shoulder's motor at its limit, not beyond
  EXPECT_NEAR(ctrl_[0], 1, 1e-9);
}

TEST_F(SaturationTest, ASaturatingElbowSlowsOnlyItself) {
  StepToward(1000, 0.01);
  EXPECT_DOUBLE_EQ(acc_[0], kp_);  // the shoulder as asked
  EXPECT_LT(acc_[1], 0.5 * kp_);
  EXPECT_NEAR(ctrl_[1], 0.01, 1e-9);
}

}  // namespace
}  // namespace objik::sim
