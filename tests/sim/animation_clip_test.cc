#include "objik/sim/animation_clip.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "objik/sim/errors.h"
#include "sim/mujoco_fixture.h"

namespace objik::sim {
namespace {

constexpr double kDeg = mjPI / 180.0;

// A hinge (qpos 0), a slide (1), a ball (2..5) and a free body (6..12).
constexpr char kModel[] = R"(
<mujoco model="clip_test">
  <compiler angle="degree" autolimits="true"/>
  <worldbody>
    <body name="a">
      <joint name="hinge_a" axis="0 0 1" range="-90 90"/>
      <geom size="0.1"/>
      <body name="b" pos="0 0 0.5">
        <joint name="slide_b" type="slide" axis="1 0 0" range="-1 1"/>
        <geom size="0.1"/>
        <body name="c" pos="0 0 0.5">
          <joint name="ball_c" type="ball"/>
          <geom size="0.1"/>
        </body>
      </body>
    </body>
    <body name="free" pos="2 0 0"><freejoint name="root"/><geom size="0.1"/></body>
  </worldbody>
</mujoco>)";

constexpr char kLinear[] = R"(# a test clip
name: wave
loop: false
interp: linear
units: deg
time hinge_a slide_b
0.0   0   0.0
1.0  30   0.5   # peak
2.0 -10  -0.5
)";

class AnimationClipTest : public testing::MujocoTest {
 protected:
  const mjModel* Model() { return Load(kModel).model(); }
  AnimationClip Clip(const std::string& text) {
    return AnimationClip::FromString(text, "test.clip", Model());
  }
};

TEST_F(AnimationClipTest, ParsesHeaderJointsAndKeysInRadiansAndMetres) {
  AnimationClip clip = Clip(kLinear);
  EXPECT_EQ(clip.name(), "wave");
  EXPECT_FALSE(clip.loop());
  EXPECT_EQ(clip.interp(), ClipInterp::kLinear);
  EXPECT_EQ(clip.num_keys(), 3);
  EXPECT_EQ(clip.num_joints(), 2);
  EXPECT_EQ(clip.nq(), 13);
  EXPECT_DOUBLE_EQ(clip.Duration(), 2.0);
  EXPECT_EQ(clip.qpos_addresses(), (std::vector<int>{0, 1}));
  EXPECT_DOUBLE_EQ(clip.KeyValue(1, 0), 30 * kDeg);
  EXPECT_DOUBLE_EQ(clip.KeyValue(1, 1), 0.5);  // slide: metres, not scaled
}

TEST_F(AnimationClipTest, NameDefaultsToTheFileStemAndUnitsRadKeepValues) {
  AnimationClip clip = AnimationClip::FromString(
      "units: rad\r\ntime hinge_a\r\n0 0.25\r\n", "dir/pose.clip", Model());
  EXPECT_EQ(clip.name(), "pose");
  EXPECT_DOUBLE_EQ(clip.KeyValue(0, 0), 0.25);
}

TEST_F(AnimationClipTest, LinearSamplesHitKeysAndInterpolateBetween) {
  AnimationClip clip = Clip(kLinear);
  std::vector<double> qpos(13, 0.0);
  for (int k = 0; k < clip.num_keys(); ++k) {
    ASSERT_TRUE(clip.Sample(clip.KeyTime(k), &qpos));
    EXPECT_DOUBLE_EQ(qpos[0], clip.KeyValue(k, 0));
    EXPECT_DOUBLE_EQ(qpos[1], clip.KeyValue(k, 1));
  }
  ASSERT_TRUE(clip.Sample(0.5, &qpos));
  EXPECT_NEAR(qpos[0], 15 * kDeg, 1e-12);
  EXPECT_NEAR(qpos[1], 0.25, 1e-12);
  ASSERT_TRUE(clip.Sample(1.25, &qpos));
  EXPECT_NEAR(qpos[0], 20 * kDeg, 1e-12);
}

TEST_F(AnimationClipTest, SmoothHitsKeysFollowsCatmullRomAndNeverOvershoots) {
  AnimationClip clip = Clip(
      "interp: smooth\ntime hinge_a slide_b\n"
      "0 0 0\n1 10 0.4\n2 20 0.1\n3 30 0.3\n");
  EXPECT_EQ(clip.interp(), ClipInterp::kSmooth);
  std::vector<double> qpos(13, 0.0);
  for (int k = 0; k < clip.num_keys(); ++k) {
    ASSERT_TRUE(clip.Sample(clip.KeyTime(k), &qpos));
    EXPECT_NEAR(qpos[0], clip.KeyValue(k, 0), 1e-12);
  }
  // evenly spaced ramp: Catmull-Rom keeps the middle segment straight
  clip.Sample(1.5, &qpos);
  EXPECT_NEAR(qpos[0], 15 * kDeg, 1e-12);
  // the zig-zag slide stays between the keys of each segment
  for (double t = 0; t <= 3; t += 0.01) {
    clip.Sample(t, &qpos);
    int k = std::min(static_cast<int>(t), 2);
    double lo = std::min(clip.KeyValue(k, 1), clip.KeyValue(k + 1, 1));
    double hi = std::max(clip.KeyValue(k, 1), clip.KeyValue(k + 1, 1));
    EXPECT_GE(qpos[1], lo - 1e-12) << "t = " << t;
    EXPECT_LE(qpos[1], hi + 1e-12) << "t = " << t;
  }
  // the slope is continuous through an interior key
  const double h = 1e-6;
  double v[3];
  for (int i = 0; i < 3; ++i) {
    clip.Sample(1.0 + (i - 1) * h, &qpos);
    v[i] = qpos[0];
  }
  EXPECT_NEAR((v[1] - v[0]) / h, (v[2] - v[1]) / h, 1e-3);
}

TEST_F(AnimationClipTest, LoopingClipWrapsTime) {
  AnimationClip clip =
      Clip("loop: true\ninterp: smooth\ntime hinge_a\n0 0\n1 20\n2 -20\n4 0\n");
  EXPECT_TRUE(clip.loop());
  std::vector<double> a(13), b(13), c(13);
  for (double t : {0.3, 1.0, 2.7}) {
    clip.Sample(t, &a);
    clip.Sample(t + 4.0, &b);
    clip.Sample(t - 8.0, &c);
    EXPECT_NEAR(a[0], b[0], 1e-12) << "t = " << t;
    EXPECT_NEAR(a[0], c[0], 1e-12) << "t = " << t;
  }
  EXPECT_DOUBLE_EQ(clip.ClipTime(4.0), 0.0);
  EXPECT_DOUBLE_EQ(clip.ClipTime(5.5), 1.5);
  EXPECT_DOUBLE_EQ(clip.ClipTime(-1.0), 3.0);
}

TEST_F(AnimationClipTest, NonLoopingClipHoldsTheLastKeyAndTheFirstBeforeZero) {
  AnimationClip clip = Clip(kLinear);
  std::vector<double> qpos(13, 0.0);
  clip.Sample(100.0, &qpos);
  EXPECT_DOUBLE_EQ(qpos[0], -10 * kDeg);
  EXPECT_DOUBLE_EQ(qpos[1], -0.5);
  clip.Sample(-3.0, &qpos);
  EXPECT_DOUBLE_EQ(qpos[0], 0.0);
}

TEST_F(AnimationClipTest, SampleWritesOnlyTheClipJoints) {
  AnimationClip clip = Clip("time slide_b\n0 0.3\n");
  std::vector<double> qpos(13, 7.0);
  ASSERT_TRUE(clip.Sample(0.0, &qpos));
  for (int i = 0; i < 13; ++i) EXPECT_DOUBLE_EQ(qpos[i], i == 1 ? 0.3 : 7.0);
}

TEST_F(AnimationClipTest, SampleRefusesWrongSizeNullAndNonFiniteTime) {
  AnimationClip clip = Clip(kLinear);
  std::vector<double> short_qpos(12, 7.0);
  EXPECT_FALSE(clip.Sample(0.5, &short_qpos));
  EXPECT_EQ(short_qpos, std::vector<double>(12, 7.0));
  EXPECT_FALSE(clip.Sample(0.5, nullptr));
  std::vector<double> qpos(13, 7.0);
  EXPECT_FALSE(clip.Sample(std::nan(""), &qpos));
  EXPECT_EQ(qpos, std::vector<double>(13, 7.0));
}

TEST_F(AnimationClipTest, SingleKeyClipIsAHeldPose) {
  AnimationClip clip = Clip("interp: smooth\ntime hinge_a\n0 45\n");
  EXPECT_DOUBLE_EQ(clip.Duration(), 0.0);
  std::vector<double> qpos(13, 0.0);
  for (double t : {0.0, 0.5, 10.0}) {
    clip.Sample(t, &qpos);
    EXPECT_DOUBLE_EQ(qpos[0], 45 * kDeg);
  }
}

// A broken clip text, the line the error must name and a phrase it must say.
struct BadClip {
  const char* text;
  int line;
  const char* says;
};

TEST_F(AnimationClipTest, EveryParseErrorNamesFileLineAndWhatWasExpected) {
  const BadClip cases[] = {
      {"speed: 2\ntime hinge_a\n0 0\n", 1, "unknown header 'speed'"},
      {"loop: yes\ntime hinge_a\n0 0\n", 1, "expected 'loop: true|false'"},
      {"interp: cubic\n", 1, "expected 'interp: linear|smooth'"},
      {"units: grad\n", 1, "expected 'units: deg|rad'"},
      {"name: a b\n", 1, "one word each"},
      {"# only\nname: x\n", 2, "expected a 'time <joint> ...' row"},
      {"time\n0\n", 1, "expected 'time <joint> ...'"},
      {"hinge_a 0\n", 1, "expected a header 'key: value'"},
      {"time hinge_a hinge_a\n", 1, "'hinge_a' twice"},
      {"time hinge_a slide_b\n0 0 0\n1 5\n", 3,
       "expected 3 columns (time + 2 joints), got 2"},
      {"time hinge_a slide_b\n0 0 abc\n", 2,
       "expected a finite number as a value for joint 'slide_b', got 'abc'"},
      {"time hinge_a\n0 nan\n", 2, "expected a finite number"},
      {"time hinge_a\nzero 0\n", 2, "expected a finite number as the time"},
      {"time hinge_a\n0.5 0\n", 2, "expected the first key at time 0"},
      {"time hinge_a\n0 0\n1 1\n1 2\n", 4,
       "not after the previous key; expected increasing times"},
      {"time hinge_a\n0 0\n0.5 0\n0.2 0\n", 4, "expected increasing times"},
      {"time hinge_a\n\n# nothing\n", 3, "expected at least one key row"},
      {"time hinge_a\n0 0\nloop: true\n", 3, "headers come before"},
      {"name: x\n\ntime elbow hinge_a\n0 0 0\n", 3,
       "no joint 'elbow' in model 'clip_test'"},
      {"time hinge_a ball_c\n0 0 0\n", 1,
       "joint 'ball_c' is ball (unsupported)"},
      {"time root\n0 0\n", 1, "joint 'root' is free (unsupported)"},
  };
  const mjModel* model = Model();
  for (const BadClip& bad : cases) {
    SCOPED_TRACE(bad.text);
    try {
      AnimationClip::FromString(bad.text, "bad.clip", model);
      ADD_FAILURE() << "expected SceneError";
    } catch (const SceneError& e) {
      std::string message = e.what();
      std::string where = "clip 'bad.clip' line " + std::to_string(bad.line);
      EXPECT_EQ(message.rfind(where + ": ", 0), 0u) << message;
      EXPECT_NE(message.find(bad.says), std::string::npos) << message;
    }
  }
}

TEST_F(AnimationClipTest, MissingFileIsASceneErrorNamingIt) {
  try {
    AnimationClip::FromFile("/no/such/dir/x.clip", Model());
    FAIL() << "expected SceneError";
  } catch (const SceneError& e) {
    EXPECT_STREQ(e.what(), "clip '/no/such/dir/x.clip': file not found");
  }
}

TEST_F(AnimationClipTest, ResolveRejectsAnInconsistentSpec) {
  ClipSpec spec = ParseClip(kLinear, "spec.clip");
  EXPECT_EQ(spec.joints_line, 6);
  spec.values.pop_back();
  EXPECT_THROW(AnimationClip::Resolve(spec, Model()), SceneError);
  EXPECT_THROW(AnimationClip::Resolve(ParseClip(kLinear, "x"), nullptr),
               SceneError);
}

constexpr char kKeyModel[] = R"(
<mujoco model="keys">
  <compiler angle="radian"/>
  <worldbody>
    <body name="a">
      <joint name="j0" axis="0 0 1"/>
      <geom size="0.1"/>
      <body name="b" pos="0 0 0.5">
        <joint name="j1" type="slide" axis="1 0 0"/><geom size="0.1"/>
      </body>
    </body>
  </worldbody>
  <keyframe>
    <key name="home" qpos="0 0"/>
    <key name="clip:wave:0:loop" time="1.0" qpos="0 0"/>
    <key name="clip:nod:a" time="0" qpos="0.2 0"/>
    <key name="clip:wave:1:smooth" time="1.5" qpos="0.5 0.1"/>
    <key name="clip:wave:2" time="2.0" qpos="0 0"/>
  </keyframe>
</mujoco>)";

TEST_F(AnimationClipTest, ModelKeysNamedClipFormClipsOverAllHingesAndSlides) {
  Scene& scene = Load(kKeyModel);
  std::vector<AnimationClip> clips = AnimationClip::FromModelKeys(scene);
  ASSERT_EQ(clips.size(), 2u);
  const AnimationClip& wave = clips[0];
  EXPECT_EQ(wave.name(), "wave");
  EXPECT_TRUE(wave.loop());
  EXPECT_EQ(wave.interp(), ClipInterp::kSmooth);
  EXPECT_EQ(wave.num_joints(), 2);
  EXPECT_EQ(wave.num_keys(), 3);
  EXPECT_DOUBLE_EQ(wave.KeyTime(1), 0.5);  // shifted: first key at 0
  EXPECT_DOUBLE_EQ(wave.Duration(), 1.0);
  EXPECT_DOUBLE_EQ(wave.KeyValue(1, 0), 0.5);  // radians as stored
  EXPECT_DOUBLE_EQ(wave.KeyValue(1, 1), 0.1);
  EXPECT_EQ(clips[1].name(), "nod");
  EXPECT_FALSE(clips[1].loop());
  EXPECT_EQ(clips[1].num_keys(), 1);
}

TEST_F(AnimationClipTest, ModelWithoutKeysGivesNoClips) {
  EXPECT_TRUE(AnimationClip::FromModelKeys(Model(), "inline.xml").empty());
}

TEST_F(AnimationClipTest, ModelKeysOutOfOrderNameTheKey) {
  std::string xml = kKeyModel;
  xml.replace(xml.find("time=\"2.0\""), 10, "time=\"1.2\"");
  Scene& scene = Load(xml);
  try {
    AnimationClip::FromModelKeys(scene);
    FAIL() << "expected SceneError";
  } catch (const SceneError& e) {
    std::string message = e.what();
    EXPECT_NE(message.find("scene 'inline.xml': key 'clip:wave:2'"),
              std::string::npos)
        << message;
    EXPECT_NE(message.find("expected increasing times"), std::string::npos);
  }
}

// The clips shipped in scenes/clips against the project humanoid.
class AnimationClipShippedTest : public testing::MujocoTest {
 protected:
  void SetUp() override {
    testing::MujocoTest::SetUp();
    if (!std::filesystem::exists(testing::SourcePath(kHumanoid))) {
      GTEST_SKIP() << kHumanoid << " is not there yet; shipped clips untested";
    }
    model_ = LoadFile(kHumanoid).model();
  }
  AnimationClip Shipped(const std::string& name) {
    return AnimationClip::FromFile(
        testing::SourcePath("scenes/clips/" + name + ".clip"), model_);
  }
  static constexpr char kHumanoid[] = "scenes/humanoid.xml";
  const mjModel* model_ = nullptr;
};

TEST_F(AnimationClipShippedTest, EveryKeyOfEveryClipIsWithinTheJointRange) {
  int checked = 0;
  std::filesystem::path dir = testing::SourcePath("scenes/clips");
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".clip") continue;
    AnimationClip clip = AnimationClip::FromFile(entry.path(), model_);
    for (int j = 0; j < clip.num_joints(); ++j) {
      int id = clip.joint_ids()[j];
      ASSERT_TRUE(model_->jnt_limited[id]) << clip.name();
      const double lo = model_->jnt_range[2 * id];
      const double hi = model_->jnt_range[2 * id + 1];
      for (int k = 0; k < clip.num_keys(); ++k) {
        EXPECT_GE(clip.KeyValue(k, j), lo - 1e-12)
            << clip.source() << ": joint "
            << mj_id2name(model_, mjOBJ_JOINT, id)
            << " at t = " << clip.KeyTime(k);
        EXPECT_LE(clip.KeyValue(k, j), hi + 1e-12)
            << clip.source() << ": joint "
            << mj_id2name(model_, mjOBJ_JOINT, id)
            << " at t = " << clip.KeyTime(k);
      }
    }
    ++checked;
  }
  EXPECT_GE(checked, 5);
}

TEST_F(AnimationClipShippedTest, IdleBreathesChestAndClaviclesAtQuarterHertz) {
  AnimationClip idle = Shipped("idle");
  EXPECT_TRUE(idle.loop());
  const char* breathing[] = {"chest_y", "thorax_y", "r_clavicle_elev",
                             "l_clavicle_elev"};
  std::vector<double> qpos(model_->nq, 0.0);
  for (const char* joint : breathing) {
    int adr = model_->jnt_qposadr[mj_name2id(model_, mjOBJ_JOINT, joint)];
    double lo = 1e9, hi = -1e9;
    for (double t = 0; t < 4.0; t += 0.05) {  // one 4 s breathing period
      idle.Sample(t, &qpos);
      lo = std::min(lo, qpos[adr]);
      hi = std::max(hi, qpos[adr]);
    }
    EXPECT_GT(hi - lo, 1.0 * kDeg) << joint;  // visibly moves
    EXPECT_LT(hi - lo, 5.0 * kDeg) << joint;  // but small
    idle.Sample(0.0, &qpos);
    double start = qpos[adr];
    idle.Sample(4.0, &qpos);
    EXPECT_NEAR(qpos[adr], start, 1e-12) << joint << ": period is not 4 s";
  }
}

TEST_F(AnimationClipShippedTest, ActionClipsHaveTheirLengthsAndLoops) {
  AnimationClip carry = Shipped("carry"), swing = Shipped("swing");
  AnimationClip throw_clip = Shipped("throw"), bend = Shipped("bend_down");
  std::vector<double> qpos(model_->nq, 0.0);
  carry.Sample(10.0, &qpos);
  int elbow = model_->jnt_qposadr[mj_name2id(model_, mjOBJ_JOINT, "r_elbow")];
  EXPECT_NEAR(qpos[elbow], 90 * kDeg, 10 * kDeg);
  EXPECT_TRUE(swing.loop());
  EXPECT_NEAR(swing.Duration(), 1.0, 1e-12);
  EXPECT_FALSE(throw_clip.loop());
  EXPECT_NEAR(throw_clip.Duration(), 0.8, 1e-12);
  EXPECT_FALSE(bend.loop());
  EXPECT_NEAR(bend.Duration(), 1.5, 1e-12);
}

}  // namespace
}  // namespace objik::sim
