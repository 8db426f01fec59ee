// The demo scenarios of issue 4 §4 and their checks (scenario.h). Each
// plays scenes/demo/NAME.script on scenes/demo/NAME.xml and checks what
// makes the interaction right, not merely that it ran.
#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <string>

#include "objik/exp/scenario.h"
#include "scenario_checks.h"

namespace objik::exp {
namespace {

// Pass limits of the scenario-specific measurements.
constexpr double kMinLift_m = 0.08;          // a picked-up object is lifted
constexpr double kMaxTiltDeg = 2;            // issue 4: teapot tilt < 2°
constexpr double kButtonTolMm = 3;           // issue 4: fingertip within 3 mm
constexpr double kMaxLineDeg = 10;           // BOTH carry: palms vs shoulders
constexpr double kMinTurnDeg = 30;           // lever_pull: the lever turned
constexpr double kMinBend_m = 0.15;          // trunk_pickup: the shoulder drops
constexpr double kMinTrunkLift_m = 0.25;     // trunk_pickup: out of the trunk
constexpr double kMaxHandoverDrop_m = 0.01;  // book_handover: held on

std::string Mm(double m) { return std::to_string(1e3 * m) + " mm"; }

// Runs to the end sampling the probe.
void RunSampling(ScenarioRunner* r, GripProbe* probe) {
  r->RunUntil(r->script().end_s, [&] { probe->Sample(*r); });
}

// book_pickup: one-hand box grip, then CARRY lifts the book.
void CheckBookPickup(ScenarioRunner* r, ScenarioResult* result) {
  GripProbe grip("book", "book", ik::Arm::kRight);
  const sim::MujocoObject* book = r->FindObject("book");
  const double z0 = book->Position().z;
  RunSampling(r, &grip);
  grip.Report(result, "", kPalmTolMm, kDriftTolMm);
  const double lift = book->Position().z - z0;
  result->Set("lift_m", lift);
  result->Require(lift >= kMinLift_m, "book lifted only " + Mm(lift));
  RequireNoSelfContact(grip, result);
}

// trunk_pickup: the character bends (its shoulder drops) while grabbing
// the parcel, then stands up with it out of the trunk.
void CheckTrunkPickup(ScenarioRunner* r, ScenarioResult* result) {
  GripProbe grip("parcel", "parcel", ik::Arm::kRight);
  const sim::MujocoObject* parcel = r->FindObject("parcel");
  const ik::Character& c = *r->world().characters()[0];
  const ik::BoneId shoulder = r->skeleton(0).arms[0].upper_arm;
  const double z0 = parcel->Position().z;
  const double shoulder_z0 = c.BonePosition(shoulder).z;
  double shoulder_z_min = shoulder_z0;
  r->RunUntil(r->script().end_s, [&] {
    grip.Sample(*r);
    shoulder_z_min = std::min(shoulder_z_min, c.BonePosition(shoulder).z);
  });
  grip.Report(result, "", kPalmTolMm, kDriftTolMm);
  const double bend = shoulder_z0 - shoulder_z_min;
  const double lift = parcel->Position().z - z0;
  result->Set("shoulder_drop_m", bend);
  result->Set("lift_m", lift);
  result->Require(bend >= kMinBend_m,
                  "the character bent only " + Mm(bend) + " down");
  result->Require(lift >= kMinTrunkLift_m, "parcel lifted only " + Mm(lift));
  RequireNoSelfContact(grip, result);
}

// book_handover: the second character takes the book out of the first
// one's hand and holds it on its own after the first let go.
void CheckBookHandover(ScenarioRunner* r, ScenarioResult* result) {
  GripProbe giver("book", "book", ik::Arm::kRight);
  GripProbe taker("taker", "book", ik::Arm::kRight, 0, 0, 1);
  const sim::MujocoObject* book = r->FindObject("book");
  double released_z = NAN, lowest_after = NAN;
  r->RunUntil(r->script().end_s, [&] {
    giver.Sample(*r);
    taker.Sample(*r);
    if (r->InteractionId("book") >= 0 || !giver.grabbed()) return;
    // after the giver let go: the book stays up, in the taker's hand
    const double z = book->Position().z;
    if (std::isnan(released_z)) released_z = z;
    lowest_after = std::isnan(lowest_after) ? z : std::min(lowest_after, z);
  });
  giver.Report(result, "giver_", kPalmTolMm, kDriftTolMm);
  taker.Report(result, "taker_", kPalmTolMm, kDriftTolMm);
  const double drop = released_z - lowest_after;
  result->Set("drop_after_release_m", drop);
  result->Require(!std::isnan(drop), "the giver never let go of the book");
  result->Require(drop <= kMaxHandoverDrop_m,
                  "the book dropped " + Mm(drop) + " after the release");
  result->Require(r->framework().Info(r->InteractionId("taker")).places_object,
                  "the taker does not carry the book");
  const int contacts =
      std::max(giver.self_contacts_max(), taker.self_contacts_max());
  result->Set("self_contacts_max", contacts);
  result->Require(contacts == 0, "an arm touched its body (" +
                                     giver.first_self_contact() + " " +
                                     taker.first_self_contact() + ")");
}

// button_press: the index fingertip on the button within 3 mm while held.
void CheckButtonPress(ScenarioRunner* r, ScenarioResult* result) {
  // the index fingertip is the button's contact (SPEC §4 rule 5)
  GripProbe grip("panel", "panel", ik::Arm::kRight, 0, 0, 0, "r_index_tip");
  const sim::MujocoObject* panel = r->FindObject("panel");
  const ik::Primitive& button = panel->Primitives()[0];
  double tip_max = 0;
  int held_steps = 0;
  r->RunUntil(r->script().end_s, [&] {
    grip.Sample(*r);
    const int id = r->InteractionId("panel");
    if (id < 0 || !r->framework().HasGrabbed(id)) return;
    const ik::Vec3 p_WB = panel->Position() + panel->Rotation() * button.p_OP;
    tip_max = std::max(tip_max, SiteDistance(*r, "r_index_tip", p_WB));
    ++held_steps;
  });
  grip.Report(result, "", kButtonTolMm, kDriftTolMm);
  result->Set("fingertip_err_mm_max", held_steps ? 1e3 * tip_max : NAN);
  result->Require(held_steps > 0 && 1e3 * tip_max <= kButtonTolMm,
                  "index fingertip " + Mm(tip_max) + " from the button");
  RequireNoSelfContact(grip, result);
}

// teapot_steady: CARRY_STEADY keeps the pot upright (tilt < 2°).
void CheckTeapotSteady(ScenarioRunner* r, ScenarioResult* result) {
  GripProbe grip("teapot", "teapot", ik::Arm::kRight);
  const sim::MujocoObject* pot = r->FindObject("teapot");
  const ik::Vec3 z0 = pot->Rotation() * ik::Vec3(0, 0, 1);
  const ik::Vec3 p0 = pot->Position();
  double tilt_max = 0;
  r->RunUntil(r->script().end_s, [&] {
    grip.Sample(*r);
    tilt_max = std::max(tilt_max, TiltDeg(*pot, z0));
  });
  grip.Report(result, "", kPalmTolMm, kDriftTolMm);
  // the carry takes it off the shelf (down into the carry pose)
  const double moved = glm::length(pot->Position() - p0);
  result->Set("tilt_deg_max", tilt_max);
  result->Set("moved_m", moved);
  result->Require(tilt_max < kMaxTiltDeg,
                  "teapot tilted " + std::to_string(tilt_max) + " deg");
  result->Require(moved >= kMinLift_m, "teapot moved only " + Mm(moved));
  RequireNoSelfContact(grip, result);
}

// crate_two_hand: both flat hands on the crate, CARRY with BOTH.
void CheckCrateTwoHand(ScenarioRunner* r, ScenarioResult* result) {
  GripProbe right("crate", "crate", ik::Arm::kRight);
  GripProbe left("crate", "crate", ik::Arm::kLeft);
  const sim::MujocoObject* crate = r->FindObject("crate");
  const double height0 = crate->Position().z;
  r->RunUntil(r->script().end_s, [&] {
    right.Sample(*r);
    left.Sample(*r);
  });
  right.Report(result, "right_", kPalmTolMm, kDriftTolMm);
  left.Report(result, "left_", kPalmTolMm, kDriftTolMm);
  // the line between the palms against the shoulder line
  const ik::Skeleton& skeleton = r->skeleton(0);
  const ik::Character& c = *r->world().characters()[0];
  const ik::Vec3 shoulders = c.BonePosition(skeleton.arms[1].upper_arm) -
                             c.BonePosition(skeleton.arms[0].upper_arm);
  const ik::Vec3 palms =
      PalmOf(*r, 0, ik::Arm::kLeft) - PalmOf(*r, 0, ik::Arm::kRight);
  const double line_deg = glm::degrees(std::acos(std::clamp(
      glm::dot(glm::normalize(shoulders), glm::normalize(palms)), -1.0, 1.0)));
  const double lift = crate->Position().z - height0;
  result->Set("contact_line_deg", line_deg);
  result->Set("lift_m", lift);
  result->Require(
      line_deg <= kMaxLineDeg,
      "palm line " + std::to_string(line_deg) + " deg off the shoulder line");
  result->Require(lift >= kMinLift_m, "crate lifted only " + Mm(lift));
  RequireNoSelfContact(right, result);
}

// lever_pull: HOLD on the knob while the lever turns on its hinge.
void CheckLeverPull(ScenarioRunner* r, ScenarioResult* result) {
  GripProbe grip("lever", "lever", ik::Arm::kRight, 0, 1);
  const mjModel* m = r->model();
  const int qpos = m->jnt_qposadr[mj_name2id(m, mjOBJ_JOINT, "lever_hinge")];
  double turned_deg = 0;
  r->RunUntil(r->script().end_s, [&] {
    grip.Sample(*r);
    turned_deg =
        std::max(turned_deg, std::fabs(glm::degrees(r->data()->qpos[qpos])));
  });
  grip.Report(result, "", kPalmTolMm, kDriftTolMm);
  result->Set("turned_deg_max", turned_deg);
  result->Require(turned_deg >= kMinTurnDeg,
                  "lever turned only " + std::to_string(turned_deg) + " deg");
  result->Require(StillHolding(*r, "lever"), "the hand let go of the lever");
  RequireNoSelfContact(grip, result);
}

}  // namespace

const std::vector<Scenario>& DemoScenarios() {
  static const std::vector<Scenario> scenarios = {
      {"book_pickup", "scenes/demo/book_pickup.xml",
       "scenes/demo/book_pickup.script",
       "one-hand box grip on a book, lifted with the carry clip",
       CheckBookPickup},
      {"button_press", "scenes/demo/button_press.xml",
       "scenes/demo/button_press.script",
       "index fingertip onto a panel button (button primitive)",
       CheckButtonPress},
      {"teapot_steady", "scenes/demo/teapot_steady.xml",
       "scenes/demo/teapot_steady.script",
       "teapot by its handle, carried upright with CARRY_STEADY",
       CheckTeapotSteady},
      {"throw", "scenes/demo/throw.xml", "scenes/demo/throw.script",
       "pick up, carry, throw: the ball lands where its release says",
       CheckThrow},
      {"crate_two_hand", "scenes/demo/crate_two_hand.xml",
       "scenes/demo/crate_two_hand.script",
       "two flat hands on a crate, CARRY with BOTH arms", CheckCrateTwoHand},
      {"lever_pull", "scenes/demo/lever_pull.xml",
       "scenes/demo/lever_pull.script",
       "HOLD a lever's knob (sphere with normal) while it turns",
       CheckLeverPull},
      {"keycard_swipe", "scenes/demo/keycard_swipe.xml",
       "scenes/demo/keycard_swipe.script",
       "HOLD a key card by its edge while it is swiped through a reader",
       CheckKeycardSwipe},
      {"sword_draw", "scenes/demo/sword_draw.xml",
       "scenes/demo/sword_draw.script",
       "grab a sword's hilt thumb toward the blade (direction), draw it",
       CheckSwordDraw},
      {"wheel_regrip", "scenes/demo/wheel_regrip.xml",
       "scenes/demo/wheel_regrip.script",
       "steering wheel turned; HOLD ended and GRAB on the next primitive",
       CheckWheelRegrip},
      {"trunk_pickup", "scenes/demo/trunk_pickup.xml",
       "scenes/demo/trunk_pickup.script",
       "bend into a car trunk, grab a parcel, stand up carrying it",
       CheckTrunkPickup},
      {"book_handover", "scenes/demo/book_handover.xml",
       "scenes/demo/book_handover.script",
       "one character hands a book to a second character", CheckBookHandover},
  };
  return scenarios;
}

}  // namespace objik::exp
