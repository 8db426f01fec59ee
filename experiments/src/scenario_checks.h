// Measurements the demo scenarios check (scenario_list.cc): palm against
// contact point, fingers closed, self-contact, tilt, fingertips, landings.
#ifndef OBJIK_EXP_SRC_SCENARIO_CHECKS_H_
#define OBJIK_EXP_SRC_SCENARIO_CHECKS_H_

#include <string>
#include <utility>

#include "objik/exp/scenario.h"
#include "objik/ik/grasp.h"

namespace objik::exp {

// Palm point of one arm of character `character` now (SPEC §4).
ik::Vec3 PalmOf(const ScenarioRunner& r, int character, ik::Arm arm);

// Hand axes of one arm now, world: long (wrist → fingers), back, thumb.
struct HandAxes {
  ik::Vec3 long_W{1, 0, 0};
  ik::Vec3 back_W{0, 1, 0};
  ik::Vec3 thumb_W{0, 0, 1};
};
HandAxes HandAxesOf(const ScenarioRunner& r, int character, ik::Arm arm);

// The grasp SPEC §4 gives one arm on an object's primitive in the current
// pose (what the framework glues when the fingers close).
ik::GraspResult GraspNow(const ScenarioRunner& r, int character,
                         const sim::MujocoObject& object, ik::Arm arm,
                         int primitive, int direction);

// Contacts between an arm (upper arm to fingertips) of the character and
// any other of its bodies outside that arm (trunk, legs, head, other arm).
// `first` (optional) gets the body names of the first such contact
// ("r_hand-thorax").
int SelfContacts(const ScenarioRunner& r, int character,
                 std::string* first = nullptr);

// Angle between the object's current z axis and `z0_W` [deg].
double TiltDeg(const sim::MujocoObject& object, const ik::Vec3& z0_W);

// Position of a site, world [m]; NaN when the site does not exist.
ik::Vec3 SitePosition(const ScenarioRunner& r, const std::string& site);

// Distance from a site to a point [m]; NaN when the site does not exist.
double SiteDistance(const ScenarioRunner& r, const std::string& site,
                    const ik::Vec3& p_W);

// Follows one arm of an interaction: when its fingers close, compares the
// palm with a fresh SPEC §4 contact point and remembers the palm in the
// object frame; afterwards, while the interaction runs, measures how far
// the palm drifts from that glued point. Also the worst self-contact.
// With a `tip_site` (button primitives, SPEC §4 rule 5: the index
// fingertip is what touches) that site stands for the palm and the
// grasp's fingertip point p_WI for the contact point.
class GripProbe {
 public:
  GripProbe(std::string interaction, std::string object, ik::Arm arm,
            int primitive = 0, int direction = 0, int character = 0,
            std::string tip_site = "");
  // Call after every step.
  void Sample(const ScenarioRunner& r);
  // Writes PREFIXgrabbed, PREFIXgrab_s, PREFIXpalm_err_mm (with a tip
  // site: PREFIXtip_err_mm),
  // PREFIXdrift_mm_max (and self_contacts once per scenario via
  // ReportSelfContacts) and requires grabbed, palm error <= palm_tol_mm and
  // drift <= drift_tol_mm.
  void Report(ScenarioResult* result, const std::string& prefix,
              double palm_tol_mm, double drift_tol_mm) const;

  bool grabbed() const { return grabbed_; }
  double grab_s() const { return grab_s_; }
  double palm_err_mm() const { return palm_err_mm_; }
  double drift_mm_max() const { return drift_mm_max_; }
  int self_contacts_max() const { return self_contacts_max_; }
  // The bodies of the first self-contact and when ("" if none).
  const std::string& first_self_contact() const { return first_contact_; }

 private:
  std::string interaction_, object_, tip_site_;
  ik::Arm arm_;
  int primitive_, direction_, character_;
  bool grabbed_ = false;
  bool ended_ = false;
  int id_ = -1;
  double grab_s_ = -1;
  double palm_err_mm_ = -1;
  double drift_mm_max_ = 0;
  int self_contacts_max_ = 0;
  std::string first_contact_;
  ik::Vec3 p_OH_{0.0};  // the palm in the object frame at the grab
};

// Sets self_contacts_max from the probe and requires it to be 0 (the
// note names the first contact's bodies).
void RequireNoSelfContact(const GripProbe& probe, ScenarioResult* result);

// True while the interaction called `name` runs and HOLDs its object.
bool StillHolding(const ScenarioRunner& r, const std::string& name);

// Counts the frames in which a grabbed interaction's hand did not reach
// its glued contact (so its fingers are open, SPEC §2 out of reach).
class FingersOpenWhileHeld {
 public:
  explicit FingersOpenWhileHeld(std::string name) : name_(std::move(name)) {}
  // Call after every step.
  void Sample(const ScenarioRunner& r);
  // Writes PREFIXfingers_open_frames and requires it to be 0.
  void Report(ScenarioResult* result, const std::string& prefix = "") const;

 private:
  std::string name_;
  int frames_ = 0;
};

// The throw scenario's check (scenario_throw.cc).
void CheckThrow(ScenarioRunner* r, ScenarioResult* result);
// The HOLD scenarios' checks (scenario_hold.cc).
void CheckKeycardSwipe(ScenarioRunner* r, ScenarioResult* result);
void CheckSwordDraw(ScenarioRunner* r, ScenarioResult* result);
void CheckWheelRegrip(ScenarioRunner* r, ScenarioResult* result);

// Standard tolerances of the checks.
inline constexpr double kPalmTolMm = 10;  // palm vs contact at the grab
inline constexpr double kDriftTolMm = 5;  // palm vs glued point afterwards

}  // namespace objik::exp

#endif  // OBJIK_EXP_SRC_SCENARIO_CHECKS_H_
