#include "objik/sim/clip_player.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "objik/sim/animation_clip.h"
#include "sim/mujoco_fixture.h"

namespace objik::sim {
namespace {

constexpr double kDeg = mjPI / 180.0;
constexpr double kRest = 0.5;  // every qpos entry of the caller's rest pose

// Three hinges (qpos 0, 1, 2) and a slide (3).
constexpr char kModel[] = R"(
<mujoco model="player_test">
  <worldbody>
    <body name="a">
      <joint name="h0" axis="0 0 1"/><joint name="h1" axis="0 1 0"/>
      <joint name="h2" axis="1 0 0"/><joint name="s3" type="slide"/>
      <geom size="0.1"/>
    </body>
  </worldbody>
</mujoco>)";

class ClipPlayerTest : public testing::MujocoTest {
 protected:
  void SetUp() override {
    testing::MujocoTest::SetUp();
    model_ = Load(kModel).model();
    pose_a_ = Clip("name: a\ntime h0 s3\n0 10 0.2\n");
    pose_b_ = Clip("name: b\ntime h0 h1\n0 30 -20\n");
    ramp_ = Clip("name: ramp\ntime h2\n0 0\n1 90\n");
  }
  AnimationClip Clip(const std::string& text) {
    return AnimationClip::FromString(text, "player.clip", model_);
  }
  // Applies the player to the rest pose.
  std::vector<double> Blend() {
    std::vector<double> qpos(model_->nq, kRest);
    EXPECT_TRUE(player_.Apply(model_, &qpos));
    return qpos;
  }

  const mjModel* model_ = nullptr;
  ClipPlayer player_;
  std::optional<AnimationClip> pose_a_, pose_b_, ramp_;
};

TEST_F(ClipPlayerTest, WithoutClipsTheRestPoseIsKept) {
  EXPECT_EQ(Blend(), std::vector<double>(4, kRest));
}

TEST_F(ClipPlayerTest, AFullWeightClipSetsOnlyItsJoints) {
  ASSERT_TRUE(player_.Play(*pose_a_, 0.0));
  std::vector<double> q = Blend();
  EXPECT_DOUBLE_EQ(q[0], 10 * kDeg);
  EXPECT_DOUBLE_EQ(q[1], kRest);
  EXPECT_DOUBLE_EQ(q[2], kRest);
  EXPECT_DOUBLE_EQ(q[3], 0.2);
}

TEST_F(ClipPlayerTest, HalfwayThroughAFadeInTheValueIsTheMeanWithTheRestPose) {
  player_.Play(*pose_a_, 1.0);
  player_.Advance(0.5);
  EXPECT_DOUBLE_EQ(player_.Weight("a"), 0.5);
  std::vector<double> q = Blend();
  EXPECT_NEAR(q[0], 0.5 * kRest + 0.5 * 10 * kDeg, 1e-12);
  EXPECT_NEAR(q[3], 0.5 * kRest + 0.5 * 0.2, 1e-12);
  player_.Advance(0.5);
  EXPECT_NEAR(Blend()[0], 10 * kDeg, 1e-12);
}

TEST_F(ClipPlayerTest, HalfwayThroughACrossFadeTheValueIsTheWeightedMean) {
  player_.Play(*pose_a_, 0.0);
  player_.Play(*pose_b_, 1.0);
  player_.Stop("a", 1.0);
  player_.Advance(0.5);
  std::vector<double> q = Blend();
  EXPECT_NEAR(q[0], (10 + 30) / 2.0 * kDeg, 1e-12);          // both animate h0
  EXPECT_NEAR(q[1], 0.5 * kRest + 0.5 * -20 * kDeg, 1e-12);  // only b
  EXPECT_NEAR(q[3], 0.5 * kRest + 0.5 * 0.2, 1e-12);         // only a
  player_.Advance(0.6);
  EXPECT_FALSE(player_.IsPlaying("a"));
  EXPECT_EQ(player_.num_layers(), 1);
  q = Blend();
  EXPECT_NEAR(q[0], 30 * kDeg, 1e-12);
  EXPECT_DOUBLE_EQ(q[3], kRest);
}

TEST_F(ClipPlayerTest, WeightsAreNormalisedPerJointWhenTheySumAboveOne) {
  player_.Play(*pose_a_, 0.0, 1.0);
  player_.Play(*pose_b_, 0.0, 3.0);
  std::vector<double> q = Blend();
  EXPECT_NEAR(q[0], (1 * 10 + 3 * 30) / 4.0 * kDeg, 1e-12);
  EXPECT_NEAR(q[1], -20 * kDeg, 1e-12);  // b alone, weight 3: full
  EXPECT_NEAR(q[3], 0.2, 1e-12);         // a alone, weight 1: full
}

TEST_F(ClipPlayerTest, FadeToChangesTheWeightWithoutRestarting) {
  player_.Play(*ramp_, 0.0);
  player_.Advance(0.5);
  ASSERT_TRUE(player_.FadeTo("ramp", 0.0, 0.5));
  player_.Advance(0.25);
  EXPECT_DOUBLE_EQ(player_.Weight("ramp"), 0.5);
  EXPECT_DOUBLE_EQ(player_.Time("ramp"), 0.75);
  EXPECT_FALSE(player_.FadeTo("nope", 1.0, 0.1));
}

TEST_F(ClipPlayerTest, StopFadesOutAndThenDropsTheClip) {
  player_.Play(*pose_a_, 0.0);
  EXPECT_TRUE(player_.Stop("a", 0.4));
  player_.Advance(0.2);
  EXPECT_DOUBLE_EQ(player_.Weight("a"), 0.5);
  player_.Advance(0.2);
  EXPECT_FALSE(player_.IsPlaying("a"));
  EXPECT_EQ(Blend(), std::vector<double>(4, kRest));
  EXPECT_FALSE(player_.Stop("a", 0.1));
  player_.Play(*pose_a_, 0.0);
  player_.Play(*pose_b_, 0.0);
  player_.StopAll(0.0);
  EXPECT_EQ(player_.num_layers(), 0);
}

TEST_F(ClipPlayerTest, AdvanceMovesClipTimeAndNonLoopingClipsHoldTheirEnd) {
  player_.Play(*ramp_, 0.0);
  player_.Advance(0.25);
  player_.Advance(0.25);
  EXPECT_DOUBLE_EQ(player_.Time("ramp"), 0.5);
  EXPECT_NEAR(Blend()[2], 45 * kDeg, 1e-12);
  EXPECT_FALSE(player_.Finished("ramp"));
  player_.Advance(2.0);
  EXPECT_TRUE(player_.Finished("ramp"));
  EXPECT_NEAR(Blend()[2], 90 * kDeg, 1e-12);
}

TEST_F(ClipPlayerTest, LoopingClipsWrapInThePlayer) {
  AnimationClip loop =
      Clip("name: loop\nloop: true\ntime h2\n0 0\n1 90\n2 0\n");
  player_.Play(loop, 0.0);
  player_.Advance(2.5);
  EXPECT_NEAR(Blend()[2], 45 * kDeg, 1e-12);
  EXPECT_FALSE(player_.Finished("loop"));
}

TEST_F(ClipPlayerTest, PlayingAPlayingClipAgainRestartsItWithACrossFade) {
  player_.Play(*ramp_, 0.0);
  player_.Advance(0.5);
  player_.Play(*ramp_, 0.2);
  EXPECT_EQ(player_.num_layers(), 2);
  EXPECT_DOUBLE_EQ(player_.Time("ramp"), 0.0);
  player_.Advance(0.1);  // old at 0.6 s weight 0.5, new at 0.1 s weight 0.5
  EXPECT_NEAR(Blend()[2], (54 + 9) / 2.0 * kDeg, 1e-12);
  player_.Advance(0.1);
  EXPECT_EQ(player_.num_layers(), 1);
}

TEST_F(ClipPlayerTest, InvalidInputIsRefusedAndChangesNothing) {
  EXPECT_FALSE(player_.Play(*pose_a_, 0.1, std::nan("")));
  EXPECT_FALSE(player_.Play(*pose_a_, 0.1, -1.0));
  EXPECT_FALSE(
      player_.Play(*pose_a_, std::numeric_limits<double>::infinity(), 1.0));
  EXPECT_EQ(player_.num_layers(), 0);
  player_.Play(*ramp_, 0.0);
  player_.Advance(std::nan(""));
  player_.Advance(-1.0);
  EXPECT_DOUBLE_EQ(player_.Time("ramp"), 0.0);
  std::vector<double> wrong(3, kRest);
  EXPECT_FALSE(player_.Apply(model_, &wrong));
  EXPECT_EQ(wrong, std::vector<double>(3, kRest));
  EXPECT_FALSE(player_.Apply(nullptr, &wrong));
  EXPECT_FALSE(player_.Apply(model_, nullptr));
}

TEST_F(ClipPlayerTest, ClipsOfAnotherModelAreRefusedByApply) {
  const mjModel* other = Load(R"(<mujoco><worldbody><body>
      <joint name="h0"/><geom size="0.1"/></body></worldbody></mujoco>)")
                             .model();
  player_.Play(AnimationClip::FromString("time h0\n0 1\n", "o.clip", other));
  std::vector<double> qpos(model_->nq, kRest);
  EXPECT_FALSE(player_.Apply(model_, &qpos));
  EXPECT_EQ(qpos, std::vector<double>(4, kRest));
}

TEST_F(ClipPlayerTest, TheSameCallsGiveBitIdenticalPoses) {
  ClipPlayer other;
  std::vector<double> mine(4, kRest), theirs(4, kRest);
  for (ClipPlayer* p : {&player_, &other}) {
    p->Play(*ramp_, 0.3);
    p->Play(*pose_b_, 0.7, 0.6);
  }
  for (int step = 0; step < 200; ++step) {
    player_.Advance(0.01);
    other.Advance(0.01);
    if (step == 50) {
      player_.Stop("b", 0.5);
      other.Stop("b", 0.5);
    }
    ASSERT_TRUE(player_.Apply(model_, &mine));
    ASSERT_TRUE(other.Apply(model_, &theirs));
    ASSERT_EQ(mine, theirs) << "step " << step;
  }
}

TEST_F(ClipPlayerTest, IdleAndCarryBlendOnTheHumanoid) {
  const std::string humanoid = "scenes/humanoid.xml";
  if (!std::filesystem::exists(testing::SourcePath(humanoid))) {
    GTEST_SKIP() << humanoid << " is not there yet";
  }
  const mjModel* m = LoadFile(humanoid).model();
  auto clip = [&](const std::string& name) {
    return AnimationClip::FromFile(
        testing::SourcePath("scenes/clips/" + name + ".clip"), m);
  };
  player_.Play(clip("idle"), 0.0);
  player_.Play(clip("carry"), 0.5);
  player_.Advance(2.0);
  std::vector<double> rest(m->qpos0, m->qpos0 + m->nq), q = rest;
  ASSERT_TRUE(player_.Apply(m, &q));
  auto at = [&](const char* joint) {
    return q[m->jnt_qposadr[mj_name2id(m, mjOBJ_JOINT, joint)]];
  };
  EXPECT_NEAR(at("r_elbow"), 85 * kDeg, 1e-9);  // carry, faded in
  EXPECT_LT(at("chest_y"), -1.0 * kDeg);        // idle in-breath at 2 s
  EXPECT_DOUBLE_EQ(at("l_elbow"), 0.0);         // animated by neither
  EXPECT_DOUBLE_EQ(at("r_knee"), 0.0);
}

}  // namespace
}  // namespace objik::sim
