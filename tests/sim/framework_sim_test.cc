// The framework inside MuJoCo on scenes/table.xml: GRAB of the mug handle
// (kinematic and dynamic), CARRY with the sim's pinning, and the release
// that hands the hand's velocity to physics (SPEC §1, §2).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <glm/geometric.hpp>
#include <memory>
#include <string>
#include <vector>

#include "mujoco_fixture.h"
#include "objik/ik/framework.h"
#include "objik/sim/mj_math.h"
#include "objik/sim/world.h"

namespace objik::sim {
namespace {

constexpr int kHandlePrimitive = 0;  // grip_handle (scenes/objects/mug.xml)

// The mug as the framework sees it: forwards to the sim object and keeps
// the last pose the framework set.
class RecordingObject final : public ik::Object {
 public:
  explicit RecordingObject(MujocoObject* o) : o_(o) {}
  std::string Name() const override { return o_->Name(); }
  ik::Vec3 Position() const override { return o_->Position(); }
  ik::Quat Rotation() const override { return o_->Rotation(); }
  void SetPosition(const ik::Vec3& p) override {
    set_p = p;
    o_->SetPosition(p);
  }
  void SetRotation(const ik::Quat& R) override { o_->SetRotation(R); }
  const std::vector<ik::Primitive>& Primitives() const override {
    return o_->Primitives();
  }
  void IKStartCarrying() override { o_->IKStartCarrying(); }
  void IKStopCarrying() override { o_->IKStopCarrying(); }
  ik::Vec3 set_p{std::nan("")};  // last SetPosition

 private:
  MujocoObject* o_;
};

// The table scene with its character, the mug and a framework whose Update
// is the stepper's IK hook.
class FrameworkSimTest : public ::testing::Test {
 protected:
  void Start(DriveMode mode = DriveMode::kKinematic) {
    WorldOptions options;
    options.mode = mode;
    world_ = World::Load(testing::SourcePath("scenes/table.xml"), options);
    ASSERT_FALSE(world_->characters().empty());
    character_ = world_->characters()[0].get();
    for (const auto& o : world_->objects()) {
      if (o->Name() == "mug") mug_ = o.get();
    }
    ASSERT_NE(mug_, nullptr);
    object_ = std::make_unique<RecordingObject>(mug_);
    world_->stepper().SetIkUpdate([this](double dt) {
      if (before_update_) before_update_();
      fw_.Update(dt);
    });
  }
  double dt() { return world_->scene().timestep(); }
  // Steps until the interaction has grabbed (at most `limit_s`); returns
  // the time taken.
  double GrabMug(int* id) {
    *id = fw_.NewInteraction(character_, object_.get(), 0.6, ik::Arm::kRight,
                             ik::Action::kGrab, kHandlePrimitive);
    EXPECT_GE(*id, 0) << fw_.RefusalReason(*id);
    double t = 0;
    while (*id >= 0 && !fw_.HasGrabbed(*id) && t < 1.0) {
      world_->stepper().Step();
      t += dt();
    }
    return t;
  }
  // Worst palm-to-contact distance [mm] and hand axis error [deg] over
  // `steps` steps.
  void MeasureHold(int id, int steps, double* palm_mm, double* axis_deg) {
    *palm_mm = *axis_deg = 0;
    for (int i = 0; i < steps; ++i) {
      world_->stepper().Step();
      const ik::ContactInfo k = Contact(id);
      *palm_mm = std::max(*palm_mm, 1e3 * k.palm_error_m);
      *axis_deg = std::max(*axis_deg, k.axis_error_deg);
    }
  }
  ik::ContactInfo Contact(int id) {
    const ik::InteractionInfo info = fw_.Info(id);
    return info.contacts.empty() ? ik::ContactInfo() : info.contacts[0];
  }
  // The mug's free-body velocity handed to physics: linear at its origin
  // and angular, world frame.
  void MugVelocity(ik::Vec3* v_W, ik::Vec3* w_W) {
    const mjModel* m = world_->scene().model();
    const mjtNum* qvel = world_->scene().data()->qvel +
                         m->jnt_dofadr[m->body_jntadr[mug_->body()]];
    *v_W = ToVec3(qvel);
    *w_W = mug_->Rotation() * ToVec3(qvel + 3);  // body → world
  }

  std::unique_ptr<World> world_;
  MujocoCharacter* character_ = nullptr;
  MujocoObject* mug_ = nullptr;
  std::unique_ptr<RecordingObject> object_;
  ik::Framework fw_;
  std::function<void()> before_update_;
};

TEST_F(FrameworkSimTest, GrabsTheMugHandleInTime) {
  Start();
  int id = -1;
  const double t = GrabMug(&id);
  EXPECT_LT(t, 0.7);
  ASSERT_TRUE(fw_.HasGrabbed(id));
  EXPECT_TRUE(fw_.Info(id).reached);
  double palm_mm = 0, axis_deg = 0;
  MeasureHold(id, 10, &palm_mm, &axis_deg);
  // measured here, bounded in PalmLiesOnTheMugHandleContact
  std::printf("grab %.3f s, palm error %.1f mm, hand axis error %.1f deg\n", t,
              palm_mm, axis_deg);
  RecordProperty("palm_error_mm", std::to_string(palm_mm));
  RecordProperty("hand_axis_error_deg", std::to_string(axis_deg));
}

// The palm on the handle's contact and the hand on its axes right after the
// grab. Axis bound 2 deg: the forearm-twist hinge now takes the twist
// exactly (ArmOutputRig::twist_axis_F), but the hand's two hinges
// (r_wrist_flex, r_wrist_dev) cannot take an arbitrary rotation; for this
// grasp their best fit leaves ~0.9 deg (static solve on the untouched mug:
// palm 0.3 mm, axis 0.9 deg; here 0.1 mm, 0.3 deg). 2 deg keeps margin over
// that fit residual while still catching a twist or Euler-branch error
// (those were 2-60 deg).
TEST_F(FrameworkSimTest, PalmLiesOnTheMugHandleContact) {
  Start();
  int id = -1;
  GrabMug(&id);
  ASSERT_TRUE(fw_.HasGrabbed(id));
  double palm_mm = 0, axis_deg = 0;
  MeasureHold(id, 10, &palm_mm, &axis_deg);
  EXPECT_LT(palm_mm, 1.0);
  EXPECT_LT(axis_deg, 2.0);
  std::printf("hold: palm error %.2f mm, hand axis error %.2f deg\n", palm_mm,
              axis_deg);
}

// KNOWN GAP (enable with --gtest_also_run_disabled_tests): the mug is not
// carried during GRAB / HOLD (free body), and the kinematically closed
// fingers penetrate it (index / middle tips ~4-10 mm into mug_cup and
// mug_handle_top: the closed grip pose curls them past the 12 mm bar into
// the cup wall), so MuJoCo pushes it away; HOLD follows the glued contact
// (SPEC §2) and pushes again. The mug drifts ~6 cm by the end of the grab
// and ~0.34 m within 1 s of HOLD until it is out of reach (palm ~276 mm,
// fingers open). The fix belongs in the grip pose (fingers stopping at the
// surface) or in the host (finger-object contacts while gripping), not in
// the arm IK. Measured after 1 s of HOLD.
TEST_F(FrameworkSimTest, DISABLED_HeldMugStaysWhereItWasGrabbed) {
  Start();
  int id = -1;
  GrabMug(&id);
  ASSERT_TRUE(fw_.HasGrabbed(id));
  const ik::Vec3 p0 = mug_->Position();
  double palm_mm = 0, axis_deg = 0;
  MeasureHold(id, static_cast<int>(std::lround(1.0 / dt())), &palm_mm,
              &axis_deg);
  const double drift_mm = 1e3 * glm::length(mug_->Position() - p0);
  EXPECT_LT(drift_mm, 5.0);
  EXPECT_LT(palm_mm, 1.0);
  std::printf(
      "1 s hold: mug drift %.1f mm, palm error %.1f mm, axis %.1f deg\n",
      drift_mm, palm_mm, axis_deg);
}

TEST_F(FrameworkSimTest, CarriedMugFollowsTheAnimatedHand) {
  Start();
  int id = -1;
  GrabMug(&id);
  ASSERT_TRUE(fw_.SetAction(id, ik::Action::kCarry));
  const AnimationClip* carry = world_->FindClip("carry");
  ASSERT_NE(carry, nullptr);
  constexpr double kFade_s = 0.3;  // = the IK overrides' blend-out
  world_->player(0).Play(*carry, kFade_s);
  double follow = 0, blending = 0, still = 0, moved = 0;
  const ik::Vec3 p0 = mug_->Position();
  for (int i = 0; i < 250; ++i) {
    world_->stepper().Step();
    EXPECT_TRUE(mug_->carried());
    // the sim keeps the mug exactly where the framework set it
    follow = std::max(follow, glm::length(mug_->Position() - object_->set_p));
    // the palm on the contact, also while the arm blends from the IK's
    // grip into the clip (the stepper fades the overrides before the IK
    // places the mug, so the hand does not move on after it)
    double& worst = i * dt() < kFade_s + 0.05 ? blending : still;
    worst = std::max(worst, Contact(id).palm_error_m);
    moved = std::max(moved, glm::length(mug_->Position() - p0));
  }
  EXPECT_LT(follow, 1e-6);
  EXPECT_LT(blending, 1e-6);
  EXPECT_LT(still, 1e-6);
  EXPECT_GT(moved, 0.05);  // the carry pose lifted it off the table
  std::printf(
      "carry: follows the set pose within %.1e m; palm-contact %.1e "
      "m (arm at rest), %.1e m (arm blending), mug moved %.3f m\n",
      follow, still, blending, moved);
  RecordProperty("carry_follow_error_m", std::to_string(follow));
}

// What a release measured: the mug's velocity at the contact point as
// handed to physics, and the palm's velocity over the last and the
// second-to-last step before the release (backward differences) [m/s].
struct Release {
  ik::Vec3 v_contact{0.0};
  ik::Vec3 v_palm_last{0.0};
  ik::Vec3 v_palm_before{0.0};
  double Error(const ik::Vec3& v_palm) const {
    return glm::length(v_contact - v_palm) / glm::length(v_palm);
  }
};

// Picks the mug up, throws it (clip `throw`) and releases it at the clip's
// release point (0.6 s). `in_hook`: TerminateInteraction inside the IK
// stage, just before the framework's Update of that step; else between two
// steps, as a script would.
class FrameworkRelease : public FrameworkSimTest {
 protected:
  Release Run(bool in_hook) {
    Start();
    int id = -1;
    GrabMug(&id);
    EXPECT_TRUE(fw_.SetAction(id, ik::Action::kCarry));
    const AnimationClip* clip = world_->FindClip("throw");
    EXPECT_NE(clip, nullptr);
    if (clip == nullptr) return {};
    world_->player(0).Play(*clip, 0.05);
    std::vector<ik::Vec3> palm;
    while (world_->player(0).Time("throw") < 0.6 - 1e-9) {
      world_->stepper().Step();
      palm.push_back(fw_.HandPosition(id));
    }
    Release r;
    const size_t n = palm.size();
    r.v_palm_last = (palm[n - 1] - palm[n - 2]) / dt();
    r.v_palm_before = (palm[n - 2] - palm[n - 3]) / dt();
    const auto release = [&] {
      const ik::Vec3 p_WC = Contact(id).p_WC;
      EXPECT_TRUE(fw_.TerminateInteraction(id));
      EXPECT_FALSE(mug_->carried());
      ik::Vec3 v_W, w_W;
      MugVelocity(&v_W, &w_W);
      r.v_contact = v_W + glm::cross(w_W, p_WC - mug_->Position());
    };
    if (in_hook) {
      bool done = false;
      before_update_ = [&] {
        if (!done) release();
        done = true;
      };
      world_->stepper().Step();
    } else {
      release();
    }
    return r;
  }
};

TEST_F(FrameworkRelease, MugReleasedInTheIkStageLeavesWithThePalmsVelocity) {
  // released inside the IK stage, the mug leaves from the pose the hand
  // had at the end of the last step, with the velocity the sim derived from
  // that last step: compare with the palm's velocity over the same step
  const Release r = Run(true);
  const double err = r.Error(r.v_palm_last);
  EXPECT_LT(err, 0.01);
  std::printf("release in the IK stage: palm %.2f m/s, error %.3f %%\n",
              glm::length(r.v_palm_last), 100 * err);
  RecordProperty("release_velocity_error", std::to_string(err));
}

// Released between steps (as a script does), the mug leaves from the pose
// of the last step with the velocity of that last step: MujocoObject
// differences the pose set after the step began (it used to hand over the
// velocity it derived one step earlier, ~13 % off at the throw's release).
TEST_F(FrameworkRelease, MugReleasedBetweenStepsLeavesWithThePalmsVelocity) {
  const Release r = Run(false);
  const double latest = r.Error(r.v_palm_last);
  EXPECT_LT(latest, 0.01);
  std::printf(
      "release between steps: palm %.2f m/s, error %.2f %% vs the last "
      "step, %.2f %% vs the step before\n",
      glm::length(r.v_palm_last), 100 * latest, 100 * r.Error(r.v_palm_before));
  RecordProperty("release_velocity_error", std::to_string(latest));
}

// KNOWN GAP (enable with --gtest_also_run_disabled_tests): with the arm
// simulated the joints do not reach the IK targets: at the end of the grab
// the palm is ~65 mm and the hand ~32 deg off (r_wrist_dev ~30 deg against
// ~-3 deg kinematic, forearm twist ~-7 deg against ~-21 deg), and it is the
// same with the hand-mug contacts switched off (so it is tracking, not the
// mug being pushed; see DISABLED_HeldMugStaysWhereItWasGrabbed for that).
TEST_F(FrameworkSimTest, DISABLED_DynamicArmGrabsTheMugHandle) {
  Start(DriveMode::kDynamic);
  int id = -1;
  const double t = GrabMug(&id);
  ASSERT_TRUE(fw_.HasGrabbed(id));
  double palm_mm = 0, axis_deg = 0;
  MeasureHold(id, 25, &palm_mm, &axis_deg);
  EXPECT_LT(palm_mm, 5.0);
  std::printf("dynamic grab %.3f s, palm error %.1f mm\n", t, palm_mm);
}

}  // namespace
}  // namespace objik::sim
