// `objik run track` (issue 5 §3, CONTRACT.md "track"): a pinned object is
// driven kinematically (its pose set before every step) on a line at
// 0.1 / 0.5 / 1.0 / 1.5 m/s (back and forth, constant speed with smooth
// half-cosine reversals; the object turns as the direction from the
// shoulder to it turns, so it is presented to the hand alike), on a circle
// (a turning wheel, the object turning with it) and on a pendulum; the hand
// GRABs it while it moves, then HOLDs it for kHold_s. A line is redrawn
// until the arm can grip the object from rest all along it
// (GrippableAlong). The tracking error is |palm − contact|
// during the HOLD, one sample per step; the lag is LagSeconds of the object's
// and the palm's velocities along the motion's main direction. Trials cycle
// through the kinds (right arm, then left arm), each with a seeded centre
// and line direction.
#include <algorithm>
#include <cmath>

#include "ik_experiments.h"
#include "objik/exp/metrics.h"

namespace objik::exp {
namespace {

constexpr double kDuration_s = 0.6;   // GRAB duration (SPEC §2 default)
constexpr double kTimeout_s = 2.0;    // wait for HasGrabbed
constexpr double kHold_s = 1.5;       // HOLD while it keeps moving
constexpr double kLineHalf_m = 0.2;   // half the line's length
constexpr double kReversal_s = 0.25;  // half-cosine reversal at each end
constexpr double kWheelRadius_m = 0.12;
constexpr double kWheelSpeed_mps = 0.5;
constexpr double kPendulumLength_m = 0.45;
constexpr double kPendulumAmplitudeDeg = 25;
constexpr double kGravity = 9.81;
constexpr double kMaxLag_s = 0.3;  // lag search window
constexpr int kSeriesEvery = 5;
// A line is redrawn (centre and direction) until the arm can grip the
// object from rest at kLineChecks + 1 points along it, at most kLineDraws
// times: the lines then measure tracking, not where the joint limits cut
// a line off.
constexpr int kLineChecks = 8;
constexpr int kLineDraws = 32;
// The lag is measured only when the object's velocity spans this much of
// its speed during the HOLD.
constexpr double kMinVelocitySpan = 0.5;  // every 5th step into the series CSV

enum class Kind { kLine, kCircle, kPendulum };

// One configuration of the motion.
struct Motion {
  Kind kind = Kind::kLine;
  double speed_mps = 0;      // line speed; circle rim speed
  ik::Vec3 centre{0.0};      // line / circle centre; pendulum bottom
  ik::Vec3 dir{1, 0, 0};     // line direction; circle / swing in-plane axis
  ik::Vec3 normal{0, 0, 1};  // circle / pendulum rotation axis
  ik::Vec3 up{0, 0, 1};
  ik::Quat R0{1, 0, 0, 0};  // object rotation at phase 0
  ik::Vec3 shoulder{0.0};   // line: the object turns as its direction
                            // from this point turns (PresentedAlong)
  std::string Name() const;
};

std::string Motion::Name() const {
  switch (kind) {
    case Kind::kLine:
      return "line";
    case Kind::kCircle:
      return "circle";
    case Kind::kPendulum:
      return "pendulum";
  }
  return "";
}

// Position along a back-and-forth line of half length A at speed v with
// half-cosine reversals [m], and its rate [m/s].
void LineProfile(double t, double v, double* x, double* xdot) {
  const double tr = std::min(kReversal_s, M_PI * kLineHalf_m / v);
  const double x_e = kLineHalf_m - v * tr / M_PI;  // cruise ends here
  const double tc = 2 * x_e / v;                   // cruise time
  const double period = 2 * (tc + tr);
  double u = std::fmod(t, period);
  if (u < tc) {
    *x = -x_e + v * u, *xdot = v;
  } else if ((u -= tc) < tr) {
    *x = x_e + v * tr / M_PI * std::sin(M_PI * u / tr);
    *xdot = v * std::cos(M_PI * u / tr);
  } else if ((u -= tr) < tc) {
    *x = x_e - v * u, *xdot = -v;
  } else {
    u -= tc;
    *x = -x_e - v * tr / M_PI * std::sin(M_PI * u / tr);
    *xdot = -v * std::cos(M_PI * u / tr);
  }
}

// A line's object rotation at p: turned from R0 as the direction from the
// shoulder turns from the centre's to p's (presented to the hand alike).
ik::Quat PresentedAlong(const Motion& m, const ik::Vec3& p) {
  return glm::normalize(RotationBetween(glm::normalize(m.centre - m.shoulder),
                                        glm::normalize(p - m.shoulder)) *
                        m.R0);
}

// The primitive's pose and velocity at time t.
void MotionAt(const Motion& m, double t, ik::Vec3* p, ik::Quat* R,
              ik::Vec3* v) {
  switch (m.kind) {
    case Kind::kLine: {
      double x = 0, xdot = 0;
      LineProfile(t, m.speed_mps, &x, &xdot);
      *p = m.centre + x * m.dir;
      *v = xdot * m.dir;
      *R = PresentedAlong(m, *p);
      return;
    }
    case Kind::kCircle: {
      const double w = m.speed_mps / kWheelRadius_m;
      const ik::Quat turn = glm::angleAxis(w * t, m.normal);
      *p = m.centre + kWheelRadius_m * (turn * m.dir);
      *v = w * glm::cross(m.normal, *p - m.centre);
      *R = turn * m.R0;
      return;
    }
    case Kind::kPendulum: {
      const double w = std::sqrt(kGravity / kPendulumLength_m);
      const double a0 = kPendulumAmplitudeDeg * M_PI / 180;
      const double a = a0 * std::cos(w * t);
      const double adot = -a0 * w * std::sin(w * t);
      const ik::Vec3 pivot = m.centre + kPendulumLength_m * m.up;
      const ik::Quat swing = glm::angleAxis(a, m.normal);
      *p = pivot + swing * (-kPendulumLength_m * m.up);
      *v = adot * glm::cross(m.normal, *p - pivot);
      *R = swing * m.R0;
      return;
    }
  }
}

// Trial k's motion (seeded centre and line direction) for `arm`.
Motion DrawMotion(const TrialWorld& tw, const PrimitiveRef& ref, int k,
                  ik::Arm arm, TrialRandom* random) {
  static constexpr double kLineSpeeds[] = {0.1, 0.5, 1.0, 1.5};
  const ik::BodyAxes& axes = tw.skeleton().axes_rest;
  const ik::Vec3 outward = arm == ik::Arm::kLeft ? -axes.right : axes.right;
  Motion m;
  const int slot = k % 6;
  m.kind = slot < 4 ? Kind::kLine : slot == 4 ? Kind::kCircle : Kind::kPendulum;
  m.speed_mps = slot < 4 ? kLineSpeeds[slot] : kWheelSpeed_mps;
  m.up = axes.up;
  m.centre = tw.rest_shoulder(arm) +
             random->Uniform(0.36, 0.42) * axes.forward +
             random->Uniform(0.05, 0.12) * outward +
             random->Uniform(-0.25, -0.15) * axes.up;
  if (m.kind == Kind::kLine) {
    // mostly sideways, a little forward and up
    m.dir = glm::normalize(outward + random->Uniform(-0.4, 0.4) * axes.forward +
                           random->Uniform(-0.3, 0.3) * axes.up);
  } else {
    m.dir = m.kind == Kind::kCircle ? axes.up : outward;
    m.normal = axes.forward;
  }
  TrialRandom fixed(7);
  m.R0 = PresentObject(tw, ref, arm, m.centre, 0, 0, &fixed);
  m.shoulder = tw.rest_shoulder(arm);
  return m;
}

// True when a line's every kLineChecks-th point (ends included) lets the
// arm grip the object from rest (GripFitsFromRest); other motions: true.
bool GrippableAlong(const TrialWorld& tw, const PrimitiveRef& ref,
                    const Motion& m, ik::Arm arm) {
  if (m.kind != Kind::kLine) return true;
  for (int i = 0; i <= kLineChecks; ++i) {
    const double x = kLineHalf_m * (2.0 * i / kLineChecks - 1);
    const ik::Vec3 p = m.centre + x * m.dir;
    if (!GripFitsFromRest(tw, ref, arm, p, PresentedAlong(m, p))) return false;
  }
  return true;
}

// DrawMotion, a line redrawn until GrippableAlong (at most kLineDraws
// draws; the last is kept). *draws = the draws made.
Motion DrawGrippableMotion(const TrialWorld& tw, const PrimitiveRef& ref, int k,
                           ik::Arm arm, TrialRandom* random, int* draws) {
  for (*draws = 1;; ++*draws) {
    const Motion m = DrawMotion(tw, ref, k, arm, random);
    if (*draws == kLineDraws || GrippableAlong(tw, ref, m, arm)) return m;
  }
}

// One trial's figures.
struct TrackOutcome {
  bool grabbed = false;
  std::vector<double> err_mm;  // |palm − contact| per HOLD step
  double lag_s = std::nan("");
};

TrackOutcome RunTrack(TrialWorld* tw, const PrimitiveRef& ref, const Motion& m,
                      ik::Arm arm, int k, CsvTable* series, ResultSink* sink) {
  TrackOutcome out;
  tw->ResetTrial(ref.object);
  const double dt = tw->world().scene().timestep();
  const double t0 = tw->time();
  ik::Vec3 p, v;
  ik::Quat R;
  // the object's pose for the end of the coming step
  const auto drive = [&] {
    MotionAt(m, tw->time() + dt - t0, &p, &R, &v);
    tw->PlacePrimitive(ref.object, ref.index, p, R);
  };
  MotionAt(m, 0, &p, &R, &v);
  tw->PlacePrimitive(ref.object, ref.index, p, R);
  drive();
  double grabbed_at = 0;
  const int id = GrabAndWait(tw, ref, arm, kDuration_s, kTimeout_s, sink, drive,
                             &grabbed_at);
  out.grabbed = std::isfinite(grabbed_at);
  if (!out.grabbed) return out;
  std::vector<double> v_object, v_palm;
  ik::Vec3 last_palm = tw->Palm(arm);
  int step = 0;
  StepFor(tw, kHold_s, sink, [&] {
    const ArmMeasure a = tw->Measure(id, arm);
    const ik::Vec3 palm = tw->Palm(arm);
    out.err_mm.push_back(a.palm_err_mm);
    v_object.push_back(glm::dot(v, m.dir));
    v_palm.push_back(glm::dot(palm - last_palm, m.dir) / dt);
    last_palm = palm;
    if (step++ % kSeriesEvery == 0) {
      series->AddRow({k, tw->time() - t0, a.palm_err_mm});
    }
    drive();
  });
  // a constant velocity (a slow line between reversals) has no lag to find
  const auto [lo, hi] = std::minmax_element(v_object.begin(), v_object.end());
  if (!v_object.empty() && *hi - *lo > kMinVelocitySpan * m.speed_mps) {
    out.lag_s = LagSeconds(v_object, v_palm, 1.0 / dt, kMaxLag_s);
  }
  return out;
}

// The sphere primitive (held alike from every side), else the first.
PrimitiveRef TrackPrimitive(sim::World& world) {
  const std::vector<PrimitiveRef> refs = ScenePrimitives(world);
  for (const PrimitiveRef& ref : refs) {
    if (ref.type == ik::PrimitiveType::kSphere && ref.object->is_free()) {
      return ref;
    }
  }
  for (const PrimitiveRef& ref : refs) {
    if (ref.object->is_free()) return ref;
  }
  return refs.front();
}

class TrackExperiment final : public Experiment {
 public:
  std::string Name() const override { return "track"; }
  int DefaultTrials() const override { return 6; }

  void Run(const RunConfig& config, ResultSink* sink) const override {
    TrialWorld tw(config);
    tw.ClearScenery();
    const PrimitiveRef ref = TrackPrimitive(tw.world());
    CsvTable* table =
        sink->AddTable({"trial", "motion", "speed_mps", "arm", "grabbed",
                        "err_mm_rms", "err_mm_max", "lag_ms", "draws"});
    CsvTable* series = sink->AddTable({"trial", "t", "err_mm"}, "series");
    TrialRandom random(static_cast<std::uint64_t>(config.seed));
    std::vector<bool> grabbed;
    std::vector<double> all, at_1mps, lags;
    for (int k = 0; k < config.trials; ++k) {
      const ik::Arm arm = (k / 6) % 2 == 0 ? ik::Arm::kRight : ik::Arm::kLeft;
      int draws = 0;
      const Motion m = DrawGrippableMotion(tw, ref, k, arm, &random, &draws);
      const TrackOutcome o = RunTrack(&tw, ref, m, arm, k, series, sink);
      grabbed.push_back(o.grabbed);
      all.insert(all.end(), o.err_mm.begin(), o.err_mm.end());
      if (m.kind == Kind::kLine && m.speed_mps == 1.0) {
        at_1mps.insert(at_1mps.end(), o.err_mm.begin(), o.err_mm.end());
      }
      if (std::isfinite(o.lag_s)) lags.push_back(o.lag_s);
      table->AddRow({k, m.Name(), m.speed_mps,
                     arm == ik::Arm::kLeft ? "left" : "right",
                     o.grabbed ? 1 : 0, Rms(o.err_mm), Max(o.err_mm),
                     1e3 * o.lag_s, draws});
      sink->ReportProgress(k + 1, config.trials);
    }
    sink->SetConfig("object", ref.object->Name());
    sink->SetConfig("hold_s", kHold_s);
    sink->SetMetric("grab_success_fraction", Fraction(grabbed));
    sink->SetMetric("track_err_mm_rms", Rms(all));
    sink->SetMetric("track_err_mm_max", Max(all));
    sink->SetMetric("track_err_mm_rms_at_1mps", Rms(at_1mps));
    sink->SetMetric("lag_ms", 1e3 * Percentile(lags, 50));
    SetPerMotionMetrics(*table, sink);
    sink->AddPlot({"err",
                   "tracking error over time",
                   "series",
                   "t",
                   {"err_mm"},
                   PlotKind::kPoints});
  }

 private:
  // track_err_mm_rms_MOTION (lines by speed, e.g. line_1000mmps): the RMS
  // of the trials' RMS values of that motion.
  static void SetPerMotionMetrics(const CsvTable& table, ResultSink* sink) {
    const std::vector<double> speed = table.Column("speed_mps");
    const std::vector<double> rms = table.Column("err_mm_rms");
    const std::vector<CsvRow>& rows = table.rows();
    OrderedMap<std::vector<double>> groups;
    for (size_t i = 0; i < rows.size(); ++i) {
      std::string name = rows[i][1].Csv();
      if (name == "line") {
        name += "_" + std::to_string(std::lround(1e3 * speed[i])) + "mmps";
      }
      const std::vector<double>* found = groups.Find(name);
      std::vector<double> values = found ? *found : std::vector<double>{};
      if (std::isfinite(rms[i])) values.push_back(rms[i]);
      groups.Set(name, values);
    }
    for (const auto& [name, values] : groups.entries()) {
      sink->SetMetric("track_err_mm_rms_" + name, Rms(values));
    }
  }
};

}  // namespace

std::unique_ptr<Experiment> MakeTrackExperiment() {
  return std::make_unique<TrackExperiment>();
}

}  // namespace objik::exp
