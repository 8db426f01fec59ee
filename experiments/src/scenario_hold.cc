// The demo scenarios that HOLD an object while it moves (scenario_checks.h):
// a key card swiped through a reader.
#include <cmath>
#include <glm/geometric.hpp>
#include <string>

#include "scenario_checks.h"

namespace objik::exp {
namespace {

// keycard_swipe: the card travels at least this far through the slot [m].
constexpr double kMinSwipe_m = 0.1;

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

void FingersOpenWhileHeld::Report(ScenarioResult* result) const {
  result->Set("fingers_open_frames", frames_);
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

}  // namespace objik::exp
