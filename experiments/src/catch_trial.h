// One throw of `objik run catch`: the world reset, the throw, the catcher,
// and the judge that decides from the simulator's ground truth whether the
// closing hand caught the object (issue 6 §4-5). The catcher never sees
// what the judge reads.
#ifndef OBJIK_EXP_SRC_CATCH_TRIAL_H_
#define OBJIK_EXP_SRC_CATCH_TRIAL_H_

#include <array>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "catcher.h"
#include "objik/ik/arm_ik.h"
#include "objik/sim/throws.h"
#include "objik/sim/world.h"

namespace objik::exp {

// A catch counts only within these at the closing (issue 6 §4): the palm
// on the object's contact point, and moving with it. The speed is the
// palm's relative to the object's material at that point (v_O + ω × r),
// the one the closing hand meets: a tumbling book's face moves up to
// |ω| × 85 mm off its centre's velocity (CatchTrialResult::rel_speed_mps).
inline constexpr double kCatchTolerance_m = 0.020;  // DLR's 2 cm
inline constexpr double kMaxRelativeSpeed_mps = 1.0;

// The speed of a palm moving at v_palm relative to the material point p_WC
// of an object at p_WO moving at v_WO and turning at w_W [m/s].
double RelativeSpeedAtContact(const ik::Vec3& v_palm, const ik::Vec3& v_WO,
                              const ik::Vec3& w_W, const ik::Vec3& p_WO,
                              const ik::Vec3& p_WC);

// Success: caught and held this long (CONTRACT.md success_rate).
inline constexpr double kHold_s = 0.5;
// prediction_err_mm_p95_at_300ms: observations captured in the first
// 300 ms (with latency, some of them are delivered later: the metric is
// after 0.3 s of observation, as the least-squares bound is).
inline constexpr double kPredictionAfter_s = 0.3;
// 95 % quantile of the norm of a 3D isotropic Gaussian, in σ per axis (the
// chi distribution with 3 degrees of freedom).
inline constexpr double kChi3Quantile95 = 2.7955;
// Rest before each launch, so the dynamic arm is settled [s].
inline constexpr double kSettle_s = 0.1;
// A throw not caught is followed this long past its target time [s].
inline constexpr double kMissTail_s = 0.2;
// Actual path samples kept for the plots, every this many steps.
inline constexpr int kPathEverySteps = 5;

// What happened in one throw (one CSV row).
struct CatchTrialResult {
  sim::Throw thrown;
  std::string object;
  double speed_mps = 0;        // object speed at its target time
  bool attempted = false;      // the arm went for it
  bool aborted = false;        // ... and gave up before the closing
  bool closed = false;         // fingers closed (HasGrabbed on the proxy)
  bool caught = false;         // within kCatchTolerance_m and the speed
  bool held = false;           // kept kHold_s after the catch
  double reaction_ms = NAN;    // release to the GRAB's start
  double catch_after_s = NAN;  // planned catch time after release
  double grab_s = NAN;         // GRAB duration
  int arm = -1;                // 0 right, 1 left
  int primitive = -1;
  double margin_mm = NAN;              // corridor margin of the committed plan
  double approach_cos = NAN;           // its palm normal vs the incoming object
  double palm_err_mm = NAN;            // palm vs object contact at the closing
  double rel_speed_mps = NAN;          // palm vs object centre at the closing
  double rel_speed_contact_mps = NAN;  // vs the contact point (judged)
  double deflection_mm = NAN;  // object off its free flight at the closing
                               // (it touched the hand or arm before)
  double proxy_err_mm = NAN;   // palm vs the proxy's contact at the closing
                               // (the arm's own tracking error)
  double axis_err_deg = NAN;   // hand axes vs the proxy's contact frame
  // Dynamic mode: how long a motor of the catching arm (the shoulder
  // girdle to the wrist) was at its torque limit during the GRAB, up to
  // the closing [ms] (NaN in kinematic mode or without an attempt).
  double saturated_ms = NAN;
  double touch_before_ms = NAN;    // the object first touched the character
                                   // this long before the closing (or the end)
  std::string touched;             // the character body it touched first
  double hold_err_mm_max = NAN;    // palm vs contact while holding
  bool hold_arm_reached = true;    // the arm reached its target all along
  double pred_err_300ms_mm = NAN;  // catch point predicted after 300 ms
  // The least-squares bound of that error: the 95 % quantile of the 3D
  // error of the fit's own observations for the assumed noise [mm]
  double pred_bound_300ms_mm = NAN;
  ik::BallisticPath fit300;  // the path fitted after 300 ms
  bool has_fit300 = false;
  std::string end_phase;
  std::string refused_by;  // CatchRefusalName: why it was not attempted
  // actual object positions (t, x, y, z) every kPathEverySteps in flight
  std::vector<std::array<double, 4>> path;
};

// Runs throws one after another on one world (reset before each).
class CatchTrials {
 public:
  // Throws sim::SceneError when the scene has no thrown objects.
  CatchTrials(sim::World* world, const sim::ThrowOptions& throws, uint64_t seed,
              const CatcherOptions& catcher, ik::IkMethod method);
  ~CatchTrials();

  // Runs the next throw; `step` advances the stepper once (the driver's
  // sink->Step, which records the timing).
  CatchTrialResult RunNext(const std::function<void(sim::Stepper*)>& step);

  // RunNext in pieces, for a viewer that steps the world itself: Begin()
  // resets the world and draws the next throw; each Advance() makes one
  // step through `step` (the settling rest first, then the flight, launched
  // on the first Advance after it) and returns false, without stepping,
  // once the throw is over; End() returns its record. RunNext is Begin(),
  // Advance() until false, End().
  void Begin();
  bool Advance(const std::function<void(sim::Stepper*)>& step);
  CatchTrialResult End();
  // Between Begin() and End().
  bool running() const { return stage_ != Stage::kIdle; }
  // The catcher of the running throw (nullptr before the first Begin()).
  const Catcher* catcher() const { return catcher_.get(); }

  sim::Thrower& thrower() { return thrower_; }

 private:
  struct Judge;
  enum class Stage { kIdle, kSettling, kFlying, kOver };
  void Launch();
  // Whether the flight is over at time t (the catcher refused, held, or
  // missed and the object flew past).
  bool Over(double t) const;
  void OnIk(double dt);
  void Close(Judge* judge, double t_release, CatchTrialResult* r);
  void Hold(Judge* judge, CatchTrialResult* r);
  // prediction_err_mm_p95_at_300ms of one throw (catch point or target);
  // t_touch: when the object first touched the character (NaN: never).
  void PredictionError(const Catcher& catcher, double t_release, double t_touch,
                       CatchTrialResult* r) const;
  // Where the thrown object is at time t in free flight: the thrower's
  // path, or in a medium (air drag) the recorded flight, interpolated; NaN
  // where the record has no free flight (after t_touch, in the hand).
  ik::Vec3 FreeFlightAt(const CatchTrialResult& r, double t_release, double t,
                        double t_touch) const;

  sim::World* world_;
  sim::Thrower thrower_;
  CatcherOptions options_;
  ik::IkMethod method_;
  std::unique_ptr<ik::Framework> framework_;
  std::unique_ptr<Catcher> catcher_;
  uint64_t seed_;
  // the running throw
  Stage stage_ = Stage::kIdle;
  CatchTrialResult result_;
  std::unique_ptr<Judge> judge_;
  double t_release_ = 0;
  double t_target_ = 0;
  double t_end_ = 0;
  int flight_steps_ = 0;
};

}  // namespace objik::exp

#endif  // OBJIK_EXP_SRC_CATCH_TRIAL_H_
