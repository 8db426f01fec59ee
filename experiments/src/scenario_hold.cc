// The demo scenarios that HOLD an object while it moves (scenario_checks.h):
// a key card swiped through a reader, a sword drawn from its rack,
// a steering wheel turned and re-gripped.
#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <string>

#include "scenario_checks.h"

namespace objik::exp {
namespace {

// keycard_swipe: the card travels at least this far through the slot [m].
constexpr double kMinSwipe_m = 0.1;
// sword_draw: the thumb points toward the blade within this [deg] (the
// cylinder grip tilts the hand 15° off the axis, SPEC §4 rule 1).
constexpr double kMaxThumbBladeDeg = 30;
// wheel_regrip: the wheel turns at least this far over both holds [deg].
constexpr double kMinWheelTurnDeg = 110;

// sword_draw: the sword rises at least this far out of its rack [m].
constexpr double kMinDraw_m = 0.15;

}  // namespace

bool StillHolding(const ScenarioRunner& r, const std::string& name) {
  const int id = r.InteractionId(name);
  if (id < 0) return false;
  const ik::InteractionInfo info = r.framework().Info(id);
  return info.alive && info.action == ik::Action::kHold;
}

void FingersOpenWhileHeld::Sample(const ScenarioRunner& r) {
  const int id = r.InteractionId(name_);
  if (id < 0 || !r.framework().HasGrabbed(id)) return;
  if (!r.framework().Info(id).reached) ++frames_;
}

void FingersOpenWhileHeld::Report(ScenarioResult* result,
                                  const std::string& prefix) const {
  result->Set(prefix + "fingers_open_frames", frames_);
  result->Require(frames_ == 0, "the fingers opened for " +
                                    std::to_string(frames_) +
                                    " frames while holding " + name_);
}

void CheckKeycardSwipe(ScenarioRunner* r, ScenarioResult* result) {
  GripProbe grip("card", "card", ik::Arm::kRight);
  FingersOpenWhileHeld open("card");
  const sim::MujocoObject* card = r->FindObject("card");
  const ik::Vec3 p0 = card->Position();
  r->RunUntil(r->script().end_s, [&] {
    grip.Sample(*r);
    open.Sample(*r);
  });
  grip.Report(result, "", kPalmTolMm, kDriftTolMm);
  open.Report(result);
  const double swiped = card->Position().x - p0.x;
  result->Set("swipe_m", swiped);
  result->Require(swiped >= kMinSwipe_m,
                  "card swiped only " + std::to_string(swiped) + " m");
  result->Require(StillHolding(*r, "card"), "the hand let go of the card");
  RequireNoSelfContact(grip, result);
}

void CheckSwordDraw(ScenarioRunner* r, ScenarioResult* result) {
  GripProbe grip("sword", "sword", ik::Arm::kRight, 0, 1);
  FingersOpenWhileHeld open("sword");
  const sim::MujocoObject* sword = r->FindObject("sword");
  const double z0 = sword->Position().z;
  double thumb_deg_max = 0;
  r->RunUntil(r->script().end_s, [&] {
    grip.Sample(*r);
    open.Sample(*r);
    const int id = r->InteractionId("sword");
    if (id < 0 || !r->framework().HasGrabbed(id)) return;
    // the thumb against the direction from the hilt to the blade
    const ik::Vec3 blade = sword->Rotation() * ik::Vec3(0, 0, 1);
    const ik::Vec3 thumb = HandAxesOf(*r, 0, ik::Arm::kRight).thumb_W;
    const double cosine = std::clamp(glm::dot(blade, thumb), -1.0, 1.0);
    thumb_deg_max = std::max(thumb_deg_max, glm::degrees(std::acos(cosine)));
  });
  grip.Report(result, "", kPalmTolMm, kDriftTolMm);
  open.Report(result);
  result->Set("thumb_blade_deg_max", thumb_deg_max);
  result->Require(grip.grabbed() && thumb_deg_max <= kMaxThumbBladeDeg,
                  "thumb " + std::to_string(thumb_deg_max) +
                      " deg off the blade direction");
  const double drawn = sword->Position().z - z0;
  result->Set("drawn_m", drawn);
  result->Require(drawn >= kMinDraw_m,
                  "sword drawn only " + std::to_string(drawn) + " m");
  result->Require(StillHolding(*r, "sword"), "the hand let go of the sword");
  RequireNoSelfContact(grip, result);
}

void CheckWheelRegrip(ScenarioRunner* r, ScenarioResult* result) {
  // the first HOLD on primitive 0, the re-grip on primitive 1
  GripProbe first("first", "wheel", ik::Arm::kRight, 0);
  GripProbe second("second", "wheel", ik::Arm::kRight, 1);
  FingersOpenWhileHeld open_first("first"), open_second("second");
  const mjModel* m = r->model();
  const int qpos = m->jnt_qposadr[mj_name2id(m, mjOBJ_JOINT, "wheel_hinge")];
  double turned_deg = 0;
  r->RunUntil(r->script().end_s, [&] {
    first.Sample(*r);
    second.Sample(*r);
    open_first.Sample(*r);
    open_second.Sample(*r);
    turned_deg =
        std::max(turned_deg, std::fabs(glm::degrees(r->data()->qpos[qpos])));
  });
  first.Report(result, "first_", kPalmTolMm, kDriftTolMm);
  second.Report(result, "second_", kPalmTolMm, kDriftTolMm);
  open_first.Report(result, "first_");
  open_second.Report(result, "second_");
  result->Set("turned_deg_max", turned_deg);
  result->Require(turned_deg >= kMinWheelTurnDeg,
                  "wheel turned only " + std::to_string(turned_deg) + " deg");
  // the re-grip came after the first hold ended (its grab later)
  result->Require(second.grab_s() > first.grab_s() && first.grab_s() > 0,
                  "the second grip did not follow the first");
  result->Require(!StillHolding(*r, "first") && StillHolding(*r, "second"),
                  "the first HOLD did not end or the second does not hold");
  RequireNoSelfContact(second, result);
}

}  // namespace objik::exp
