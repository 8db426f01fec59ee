// `objik run jitter` (issue 5 §2, CONTRACT.md "jitter"):
//  - hold: the hand GRABs a pinned object in front of the shoulder, then
//    HOLDs it for kHold_s (4 s) while the idle breathing clip plays (and, in a
//    second run, a body sway clip); the palm-to-contact offset is sampled
//    every step: hold_jitter_mm_rms is the worst hold's RMS of its >5 Hz
//    part, hold_drift_mm_max the largest change of the offset from the
//    start of the hold;
//  - reach smoothness: SPARC and LDLJ of the palm speed of every GRAB,
//    sampled every step (500 Hz);
//  - swivel flips and the recompute comparison (jitter_experiment_sweep.cc).
// --trials is the number of placements (hold and reach each); --trials 1
// is the quick version (the regression test's): holds of kQuickHold_s and
// the sweeps for the right arm only.
#include <algorithm>
#include <cmath>

#include "jitter_experiment.h"
#include "objik/exp/metrics.h"
#include "objik/sim/errors.h"

namespace objik::exp {
namespace {

constexpr double kDuration_s = 0.6;   // GRAB duration (SPEC §2 default)
constexpr double kTimeout_s = 1.2;    // wait for HasGrabbed
constexpr double kSettle_s = 0.3;     // HOLD before recording
constexpr double kHold_s = 4.0;       // one breath of the idle clip
constexpr double kQuickHold_s = 2.0;  // --trials 1: half a breath

// A sway of the whole upper body (lumbar joints, 0.5 Hz) for the second
// hold run; skipped on scenes whose character lacks these joints.
constexpr const char* kSwayClip = R"(name: sway
loop: true
interp: smooth
units: deg
time  lumbar_x  lumbar_z
0.0    0.0       0.0
0.5    3.0       4.0
1.0    0.0       0.0
1.5   -3.0      -4.0
2.0    0.0       0.0
)";

// The figures of one hold run.
struct HoldFigures {
  double jitter_mm_rms = 0;
  double drift_mm_max = 0;
};

// GRAB, settle, then HOLD for hold_s under `clip` (may be null); one row
// per hold in `table`.
HoldFigures RunHold(TrialWorld* tw, const JitterPlacement& place,
                    const sim::AnimationClip* clip, const char* label,
                    int k, double hold_s, CsvTable* table, ResultSink* sink) {
  tw->ResetTrial(place.ref.object);
  tw->PlacePrimitive(place.ref.object, place.ref.index, place.p_WP,
                     place.R_WO);
  if (clip != nullptr) tw->world().player(0).Play(*clip, 0);
  double grabbed_at = 0;
  const int id = GrabAndWait(tw, place.ref, place.arm, kDuration_s,
                             kTimeout_s, sink, nullptr, &grabbed_at);
  StepFor(tw, kSettle_s, sink, nullptr);
  std::vector<std::array<double, 3>> offset;
  StepFor(tw, hold_s, sink, [&] {
    const ArmMeasure m = tw->Measure(id, place.arm);
    const ik::Vec3 d = 1e3 * (m.p_W_palm - m.p_WC);
    offset.push_back({d.x, d.y, d.z});
  });
  HoldFigures f;
  f.jitter_mm_rms = HighPassRms(offset, SampleRateHz(*tw));
  for (const auto& o : offset) {
    f.drift_mm_max = std::max(
        f.drift_mm_max, std::hypot(o[0] - offset[0][0], o[1] - offset[0][1],
                                   o[2] - offset[0][2]));
  }
  const double offset_mm =
      std::hypot(offset[0][0], offset[0][1], offset[0][2]);
  table->AddRow({label, k, place.ref.object->Name(),
                 ik::PrimitiveTypeName(place.ref.type),
                 place.arm == ik::Arm::kLeft ? "left" : "right",
                 std::isfinite(grabbed_at) ? 1 : 0, offset_mm, f.jitter_mm_rms,
                 f.drift_mm_max});
  return f;
}

// One GRAB from rest: the palm speed every step until HasGrabbed; SPARC
// and LDLJ of it; the profile goes into `speed`.
void RunReach(TrialWorld* tw, const JitterPlacement& place, int k,
              CsvTable* speed, std::vector<double>* sparc,
              std::vector<double>* ldlj, ResultSink* sink) {
  tw->ResetTrial(place.ref.object);
  tw->PlacePrimitive(place.ref.object, place.ref.index, place.p_WP,
                     place.R_WO);
  const double dt = tw->world().scene().timestep();
  std::vector<double> v;
  ik::Vec3 last = tw->Palm(place.arm);
  double grabbed_at = 0;
  GrabAndWait(tw, place.ref, place.arm, kDuration_s, kTimeout_s, sink,
              [&] {
                const ik::Vec3 p = tw->Palm(place.arm);
                v.push_back(glm::length(p - last) / dt);
                last = p;
              },
              &grabbed_at);
  for (size_t i = 0; i < v.size(); ++i) {
    speed->AddRow({k, static_cast<double>(i + 1) * dt, v[i]});
  }
  sparc->push_back(Sparc(v, SampleRateHz(*tw)));
  ldlj->push_back(Ldlj(v, SampleRateHz(*tw)));
}

// The sway clip for this world, or nullopt when its joints are missing.
std::unique_ptr<sim::AnimationClip> SwayClip(TrialWorld& tw) {
  try {
    return std::make_unique<sim::AnimationClip>(sim::AnimationClip::FromString(
        kSwayClip, "sway (jitter)", tw.world().scene().model()));
  } catch (const sim::SceneError&) {
    return nullptr;
  }
}

class JitterExperiment final : public Experiment {
 public:
  std::string Name() const override { return "jitter"; }
  int DefaultTrials() const override { return 4; }

  void Run(const RunConfig& config, ResultSink* sink) const override {
    TrialWorld tw(config);
    tw.ClearScenery();
    CsvTable* holds = sink->AddTable(
        {"run", "placement", "object", "kind", "arm", "grabbed",
         "offset_mm", "jitter_mm_rms", "drift_mm_max"});
    CsvTable* speed = sink->AddTable({"reach", "t", "palm_speed_mps"},
                                     "speed");
    const sim::AnimationClip* idle = tw.world().FindClip("idle");
    const std::unique_ptr<sim::AnimationClip> sway = SwayClip(tw);
    TrialRandom random(static_cast<std::uint64_t>(config.seed));
    HoldFigures worst, worst_sway;
    std::vector<double> sparc, ldlj;
    const int n = std::max(1, config.trials);
    const double hold_s = n >= 2 ? kHold_s : kQuickHold_s;
    for (int k = 0; k < n; ++k) {
      const JitterPlacement place = DrawJitterPlacement(tw, k, &random);
      const HoldFigures f = RunHold(&tw, place, idle, "idle", k, hold_s, holds, sink);
      worst.jitter_mm_rms = std::max(worst.jitter_mm_rms, f.jitter_mm_rms);
      worst.drift_mm_max = std::max(worst.drift_mm_max, f.drift_mm_max);
      if (sway != nullptr) {
        const HoldFigures s =
            RunHold(&tw, place, sway.get(), "sway", k, hold_s, holds, sink);
        worst_sway.jitter_mm_rms =
            std::max(worst_sway.jitter_mm_rms, s.jitter_mm_rms);
        worst_sway.drift_mm_max =
            std::max(worst_sway.drift_mm_max, s.drift_mm_max);
      }
      RunReach(&tw, place, k, speed, &sparc, &ldlj, sink);
      sink->ReportProgress(k + 1, n + 1);
    }
    const int flips = RunSwivelSweeps(&tw, n >= 2, sink);
    const RecomputeFigures rc = RunRecomputeComparison(
        &tw, n, static_cast<std::uint64_t>(config.seed), sink);
    sink->ReportProgress(n + 1, n + 1);
    sink->SetConfig("idle_clip", idle != nullptr ? "idle" : "missing");
    sink->SetConfig("hold_s", hold_s);
    sink->SetMetric("hold_jitter_mm_rms", worst.jitter_mm_rms);
    sink->SetMetric("hold_drift_mm_max", worst.drift_mm_max);
    sink->SetMetric("reach_sparc_p50", Percentile(sparc, 50));
    sink->SetMetric("reach_ldlj_p50", Percentile(ldlj, 50));
    sink->SetMetric("swivel_flips", flips);
    sink->SetMetric("recomputes_per_frame", rc.per_frame_thesis);
    sink->SetMetric("recomputes_per_frame_every_frame", rc.per_frame_every);
    sink->SetMetric("recompute_palm_err_mm_p95_thesis", rc.palm_err_mm_thesis);
    sink->SetMetric("recompute_palm_err_mm_p95_every_frame",
                    rc.palm_err_mm_every);
    if (sway != nullptr) {
      sink->SetMetric("sway_hold_jitter_mm_rms", worst_sway.jitter_mm_rms);
      sink->SetMetric("sway_hold_drift_mm_max", worst_sway.drift_mm_max);
    }
    sink->AddPlot({"speed", "palm speed of the reaches", "speed", "t",
                   {"palm_speed_mps"}, PlotKind::kPoints});
  }
};

}  // namespace

double SampleRateHz(TrialWorld& tw) {
  return 1.0 / tw.world().scene().timestep();
}

JitterPlacement DrawJitterPlacement(TrialWorld& tw, int k,
                                    TrialRandom* random) {
  const std::vector<PrimitiveRef> refs = ScenePrimitives(tw.world());
  JitterPlacement place;
  place.ref = refs[k % refs.size()];
  place.arm = k % 2 == 0 ? ik::Arm::kRight : ik::Arm::kLeft;
  const ik::BodyAxes& axes = tw.skeleton().axes_rest;
  const ik::Vec3 outward =
      place.arm == ik::Arm::kLeft ? -axes.right : axes.right;
  place.p_WP = tw.rest_shoulder(place.arm) +
               random->Uniform(0.35, 0.45) * axes.forward +
               random->Uniform(0.0, 0.12) * outward +
               random->Uniform(-0.3, -0.15) * axes.up;
  place.R_WO = PresentObject(tw, place.ref, place.arm, place.p_WP, 15, 10,
                             random);
  return place;
}

std::unique_ptr<Experiment> MakeJitterExperiment() {
  return std::make_unique<JitterExperiment>();
}

}  // namespace objik::exp
