// Thrown objects over MuJoCo: the thrower and the perception model
// (issue 6 §1-2; SPEC §9 catching).
//
// A catcher learns about a flying object only through an ObjectObserver: the
// observer reads the simulator, adds the configured noise, sampling and
// latency, and hands out engine-free ik::Observation values in an
// ik::ObservationWindow. The interception code (objik::ik) takes that window
// and nothing else, so it cannot peek at the simulator state.
#ifndef OBJIK_SIM_THROWS_H_
#define OBJIK_SIM_THROWS_H_

#include <array>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "objik/ik/intercept.h"
#include "objik/ik/trajectory.h"
#include "objik/sim/scene.h"

namespace objik::sim {

// How an ObjectObserver sees the object (CONTRACT.md --obs-* options).
struct ObserverOptions {
  double rate_hz = 0;   // samples per second; 0 = every physics step
  double noise_mm = 0;  // σ of Gaussian position noise per axis [mm]
  double orientation_noise_deg = 0;  // σ of the noise rotation per axis [°]
  double latency_ms = 0;  // delay from capture to delivery [ms], >= 0
  uint64_t seed = 1;      // noise seed (same seed = same noise)
};

// Samples one body's pose (origin and orientation in W) at rate_hz, adds
// seeded noise, and delivers each sample latency_ms after its capture time
// (Observation::t is the capture time). Ground truth by default. For a free
// body the pose is read from its free joint's qpos (current right after
// mj_step); otherwise from xpos/xquat (current after the Stepper's step or
// mj_forward). Allocation-free after construction.
class ObjectObserver {
 public:
  // Throws SceneError for an unknown body or options out of range.
  ObjectObserver(const Scene* scene, const std::string& body,
                 const ObserverOptions& options = {});

  // Call after every physics step (and once right after a launch): takes a
  // sample when one is due, then appends to `out` every sample whose delay
  // has passed. Returns how many were delivered.
  int Update(ik::ObservationWindow* out);
  // Drops undelivered samples and samples again at the next Update().
  void Reset();

  const ObserverOptions& options() const { return options_; }
  // Name of the observed body.
  const std::string& body_name() const { return name_; }

 private:
  ik::Observation Sample();

  const Scene* scene_;
  int body_;
  int qpos_ = -1;  // free joint qpos address, or -1
  std::string name_;
  ObserverOptions options_;
  double period_s_;
  double next_sample_s_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  std::vector<ik::Observation> pending_;  // ring buffer, capacity fixed
  int pending_head_ = 0;
  int pending_size_ = 0;
};

// Default radius of one arm's reach sphere [m]: upper arm 0.3255 + forearm
// 0.2555 + wrist to palm point ~0.09 (scenes/README.md measurements).
inline constexpr double kDefaultReachRadius = 0.67;

// The reach envelope of a character: a sphere around each shoulder.
struct ReachEnvelope {
  std::array<ik::Sphere, 2> arms;  // [0] right, [1] left
  ik::Vec3 forward_W{1, 0, 0};     // the body's forward (up × right) [1]

  // The first entry of `path` into either sphere during [t_begin, t_end];
  // `arm` (optional) receives 0 (right), 1 (left) or -1 (none).
  ik::SphereCrossing Cross(const ik::BallisticPath& path, double t_begin,
                           double t_end, int* arm = nullptr) const;
  // Distance from p_W to the nearer sphere's surface (< 0 inside) [m].
  double Clearance(const ik::Vec3& p_W) const;
};

// Spheres of radius `radius_m` around the bodies r_upper_arm and
// l_upper_arm at their current pose; radius_m <= 0 takes the scene's
// <numeric name="objik_reach_radius"> (default kDefaultReachRadius). Throws
// SceneError when a shoulder body is missing.
ReachEnvelope ShoulderEnvelope(const Scene& scene, double radius_m = 0);

// The principal inertia of a body (body_inertia, body_iquat): what a catcher
// may know of an object's model, for the rigid spin predictor.
ik::RigidInertia InertiaOf(const Scene& scene, int body);

// Switches MuJoCo's fluid forces on (air: density 1.204 kg/m³, viscosity
// 1.81e-5 Pa·s) or off (0, 0) for the whole scene.
void SetAirDrag(Scene* scene, bool on);

// Throws per shuffled bag of catchable / uncatchable labels.
inline constexpr int kThrowBag = 20;

// What throws a Thrower draws (issue 6 §1).
struct ThrowOptions {
  // Objects to throw (free bodies with grip sites), drawn uniformly.
  std::vector<std::string> objects = {"ball", "bottle", "book", "card"};
  double min_distance_m = 2;    // horizontal distance of the release point
  double max_distance_m = 5;    //   from the world origin (the character)
  double max_azimuth_deg = 20;  // release direction off +x
  double min_release_z = 1.0;   // release height [m]
  double max_release_z = 2.0;
  double min_flight_s = 0.5;  // release to arrival at the target point
  double max_flight_s = 1.2;
  // Share of catchable throws: each bag of kThrowBag consecutive throws
  // holds round(kThrowBag × share) catchable ones in a seeded random order.
  double catchable_share = 0.7;
  double max_spin_radps = 15;   // spin magnitude, uniform in [0, max]
  double reach_radius_m = 0;    // envelope radius; <= 0: the scene's
  double miss_margin_m = 0.05;  // uncatchable paths stay this far outside
  double label_tail_s = 0.2;    // the label looks this long past arrival
  // What a catching hand can do. A throw is catchable only if its path
  // passes through the envelope at a speed the hand can match there
  // (ik::MatchableJob): some catch time has a velocity-matching corridor
  // (ready point, ramp to the object's speed at the limits' acceleration,
  // the match, the ride-down to rest) inside one arm's sphere and in front
  // of its shoulder, reachable by a GRAB started after reaction_s (with the
  // palms given: from the palm at rest). Throws that enter the sphere too
  // fast are neither catchable nor a clear miss: they are not drawn.
  ik::CatchLimits limits;
  double reaction_s = ik::kCatchReaction_s;
  // The catcher's palms before a throw (right, left) [m], when known: the
  // hand must also get from there to the corridor in time.
  bool has_palms = false;
  std::array<ik::Vec3, 2> p_W_palm{ik::Vec3(0.0), ik::Vec3(0.0)};
};

// One drawn throw: the release state and its label.
struct Throw {
  int index = 0;              // 0, 1, ... in drawing order
  int object = 0;             // index into ThrowOptions::objects
  int body = -1;              // MuJoCo body id of that object
  ik::Vec3 p_WO{0.0};         // release position [m]
  ik::Quat q_WO{1, 0, 0, 0};  // release orientation
  ik::Vec3 v_WO{0.0};         // release velocity [m/s]
  ik::Vec3 w_W{0.0};          // release angular velocity, world [rad/s]
  double flight_s = 0;        // release to arrival at p_W_target [s]
  ik::Vec3 p_W_target{0.0};   // where the path is at flight_s [m]
  // The path passes through the reach envelope within flight_s +
  // label_tail_s at a speed a hand can match there (ThrowOptions::limits).
  bool catchable = false;
  bool enters = false;     // the path enters the envelope at all
  int arm = -1;            // first sphere entered: 0 right, 1 left, -1 none
  double enter_s = 0;      // entry time after release [s] (catchable only)
  double clearance_m = 0;  // closest approach to the envelope (< 0: inside)
};

// Draws seeded random throws toward a character and launches them by
// teleporting the object to the release pose (free joint qpos) and setting
// its velocity (qvel). Same scene + options + seed = the same throws.
class Thrower {
 public:
  // Throws SceneError naming the object when it is missing, not a free
  // body, or its centre of mass is not at its body origin (the observed
  // point would not fly ballistically), or when options are out of range.
  Thrower(Scene* scene, const ThrowOptions& options, uint64_t seed);

  // Draws the next throw (does not touch the simulation).
  Throw Next();
  // Parks every thrown object, then puts the throw's object at its release
  // state and runs mj_forward. Returns the release time (sim clock) [s].
  double Launch(const Throw& t);
  // Puts every thrown object back at rest where the scene placed it.
  void ParkAll();
  // The drag-free path of a throw released at time t_release.
  ik::BallisticPath PathOf(const Throw& t, double t_release) const;

  const ReachEnvelope& envelope() const { return envelope_; }
  const ThrowOptions& options() const { return options_; }
  // Name of object i of ThrowOptions::objects.
  const std::string& object_name(int i) const { return options_.objects[i]; }

 private:
  struct Thrown {
    int body, qpos, dof;
  };
  void Validate() const;
  ik::Vec3 DrawRelease();
  ik::Vec3 DrawTarget(bool catchable);
  void Label(Throw* t) const;
  bool DrawLabel();
  void Park(const Thrown& o);

  Scene* scene_;
  ThrowOptions options_;
  std::mt19937_64 rng_;
  ReachEnvelope envelope_;
  std::vector<Thrown> thrown_;
  int count_ = 0;
  std::array<bool, kThrowBag> bag_{};  // catchable labels still to draw
  int bag_next_ = kThrowBag;           // next label in bag_
};

}  // namespace objik::sim

#endif  // OBJIK_SIM_THROWS_H_
