// The swivel sweeps and the recompute comparison of `objik run jitter`
// (jitter_experiment.h).
#include <algorithm>
#include <cmath>

#include "jitter_experiment.h"
#include "objik/exp/metrics.h"

namespace objik::exp {
namespace {

constexpr double kDuration_s = 0.6;    // GRAB duration (SPEC §2 default)
constexpr double kTimeout_s = 1.2;     // wait for HasGrabbed
constexpr double kSettle_s = 0.2;      // HOLD before a sweep starts
constexpr double kSweepSpeed_mps = 0.2;  // "slowly" (issue 5 §2): 0.4 mm/step

// A straight path relative to the shoulder, in body axes (forward,
// outward, up) [m].
struct SweepPath {
  const char* name;
  double from[3];
  double to[3];
};
constexpr SweepPath kPaths[] = {
    {"near_shoulder", {0.30, 0.05, -0.15}, {0.15, -0.05, 0.05}},
    {"across_body", {0.40, 0.10, -0.20}, {0.30, -0.45, -0.10}},
    {"overhead", {0.35, 0.10, 0.15}, {0.05, 0.10, 0.55}},
    {"behind", {0.25, 0.40, -0.25}, {-0.25, 0.35, -0.25}},
};

// The point of `path` (end 0 or 1) for `arm`, world [m].
ik::Vec3 PathPoint(const TrialWorld& tw, ik::Arm arm, const double* v) {
  const ik::BodyAxes& axes = tw.skeleton().axes_rest;
  const ik::Vec3 outward = arm == ik::Arm::kLeft ? -axes.right : axes.right;
  return tw.rest_shoulder(arm) + v[0] * axes.forward + v[1] * outward +
         v[2] * axes.up;
}

// The sphere primitive of the scene (round objects are held the same way
// from any side), else the first primitive.
PrimitiveRef SweepPrimitive(sim::World& world) {
  const std::vector<PrimitiveRef> refs = ScenePrimitives(world);
  for (const PrimitiveRef& ref : refs) {
    if (ref.type == ik::PrimitiveType::kSphere && ref.object->is_free()) {
      return ref;
    }
  }
  return refs.front();
}

}  // namespace

int RunSwivelSweeps(TrialWorld* tw, bool both_arms, ResultSink* sink) {
  CsvTable* table = sink->AddTable(
      {"arm", "path", "grabbed", "steps", "swivel_step_deg_max", "flips",
       "palm_err_mm_max"},
      "sweep");
  const PrimitiveRef ref = SweepPrimitive(tw->world());
  const double dt = tw->world().scene().timestep();
  int total = 0;
  for (ik::Arm arm : {ik::Arm::kRight, ik::Arm::kLeft}) {
    if (arm == ik::Arm::kLeft && !both_arms) break;
    for (const SweepPath& path : kPaths) {
      const ik::Vec3 p0 = PathPoint(*tw, arm, path.from);
      const ik::Vec3 p1 = PathPoint(*tw, arm, path.to);
      TrialRandom random(1);
      const ik::Quat R_WO = PresentObject(*tw, ref, arm, p0, 0, 0, &random);
      tw->ResetTrial(ref.object);
      tw->PlacePrimitive(ref.object, ref.index, p0, R_WO);
      double grabbed_at = 0;
      const int id = GrabAndWait(tw, ref, arm, kDuration_s, kTimeout_s, sink,
                                 nullptr, &grabbed_at);
      StepFor(tw, kSettle_s, sink, nullptr);
      tw->SwivelStepDeg(arm);  // the reference for the first step
      const int steps = static_cast<int>(
          std::ceil(glm::length(p1 - p0) / (kSweepSpeed_mps * dt)));
      int flips = 0;
      double worst = 0, palm_max = 0;
      for (int i = 1; i <= steps; ++i) {
        const double s = static_cast<double>(i) / steps;
        tw->PlacePrimitive(ref.object, ref.index, p0 + s * (p1 - p0), R_WO);
        sink->Step(&tw->world().stepper());
        const double step = tw->SwivelStepDeg(arm);
        worst = std::max(worst, step);
        if (step > kSwivelFlipDeg) ++flips;
        palm_max = std::max(palm_max, tw->Measure(id, arm).palm_err_mm);
      }
      total += flips;
      table->AddRow({arm == ik::Arm::kLeft ? "left" : "right", path.name,
                     std::isfinite(grabbed_at) ? 1 : 0, steps, worst, flips,
                     palm_max});
    }
  }
  return total;
}

RecomputeFigures RunRecomputeComparison(TrialWorld* tw, int placements,
                                        std::uint64_t seed,
                                        ResultSink* sink) {
  CsvTable* table = sink->AddTable(
      {"policy", "placement", "frames", "recomputes", "palm_err_mm"},
      "recompute");
  const sim::AnimationClip* idle = tw->world().FindClip("idle");
  RecomputeFigures out;
  for (ik::RecomputePolicy policy : {ik::RecomputePolicy::kThesisRules,
                                     ik::RecomputePolicy::kEveryFrame}) {
    const bool thesis = policy == ik::RecomputePolicy::kThesisRules;
    TrialRandom random(seed + 17);  // the same placements for both
    double frames = 0, recomputes = 0;
    std::vector<double> palm;
    for (int k = 0; k < placements; ++k) {
      const JitterPlacement place = DrawJitterPlacement(*tw, k, &random);
      tw->ResetTrial(place.ref.object, policy);
      tw->PlacePrimitive(place.ref.object, place.ref.index, place.p_WP,
                         place.R_WO);
      if (idle != nullptr) tw->world().player(0).Play(*idle, 0);
      const int before = tw->framework().TotalRecomputes();
      int steps = 0;
      double grabbed_at = 0;
      const int id = GrabAndWait(tw, place.ref, place.arm, kDuration_s,
                                 kTimeout_s, sink, [&steps] { ++steps; },
                                 &grabbed_at);
      const int count = tw->framework().TotalRecomputes() - before;
      const double err = tw->Measure(id, place.arm).palm_err_mm;
      frames += steps;
      recomputes += count;
      palm.push_back(err);
      table->AddRow({thesis ? "thesis" : "every_frame", k, steps, count, err});
    }
    const double per_frame = frames > 0 ? recomputes / frames : std::nan("");
    (thesis ? out.per_frame_thesis : out.per_frame_every) = per_frame;
    (thesis ? out.palm_err_mm_thesis : out.palm_err_mm_every) =
        Percentile(palm, 95);
  }
  return out;
}

}  // namespace objik::exp
