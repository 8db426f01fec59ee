// `objik run reach` (issue 5 §1, CONTRACT.md "reach"): every grasp
// primitive of the scene, re-placed at seeded random poses over each arm's
// workspace, reached with GRAB by both arms in turn; one trial in
// kFarEvery is placed deliberately out of reach. Each trial resets the
// world, pins the object (ik_experiments.h), starts a GRAB and steps until
// HasGrabbed or the timeout; the final pose is then measured against the
// interaction's contact (Framework::Info).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include "ik_experiments.h"
#include "objik/exp/metrics.h"
#include "objik/ik/arm_ik.h"
#include "objik/ik/grasp_choice.h"
#include "reach_experiment_metrics.h"

namespace objik::exp {
namespace {

constexpr double kDegToRad = M_PI / 180.0;
// GRAB duration (the framework's default, SPEC §2) and the extra time a
// trial waits for HasGrabbed after it [s].
constexpr double kDuration_s = 0.6;
constexpr double kTimeoutExtra_s = 0.4;
// Every kFarEvery-th trial is placed out of reach (1 in 6, ~17 %).
constexpr int kFarEvery = 6;
// Workspace of the placements, relative to the shoulder: azimuth from the
// body's forward axis (+ outward, − across the body), elevation, and the
// primitive's distance: kWristToContact hand lengths (the wrist target's
// offset, SPEC §4) plus a multiple of upper arm + forearm.
constexpr double kAzimuthMinDeg = -45, kAzimuthMaxDeg = 80;
constexpr double kElevationMinDeg = -50, kElevationMaxDeg = 55;
constexpr double kWristToContact = 0.75;
constexpr double kNearMin = 0.4, kNearMax = 0.97;
constexpr double kFarMin = 1.3, kFarMax = 1.6;
// A placement must be this far in front of the shoulder or out to its side
// (clear of the torso) [m].
constexpr double kTorsoClear_m = 0.15;
// Object orientation (PresentObject): up to kYawDeg about the up axis and
// a tilt of up to kTiltDeg off the scene's presentation.
constexpr double kYawDeg = 30, kTiltDeg = 20;
// A placement within reach is redrawn (position and orientation) until the
// grip choice finds an allowed grip the arm's joints take from the rest
// pose (GripFitsFromRest), at most kPresentDraws times; the trial keeps its
// last draw when none does.
constexpr int kPresentDraws = 32;
// A wrist target within arm length minus this is reachable [m].
constexpr double kReachMargin_m = 1e-4;
// Timed repeats of the final arm solve per trial (solve_ns, summary only).
constexpr int kSolveRepeats = 9;

// One trial's set-up.
struct TrialSetup {
  PrimitiveRef ref;
  ik::Arm arm = ik::Arm::kRight;
  bool far = false;
  ik::Vec3 p_WP{0.0};  // where the primitive is placed
  ik::Quat R_WO{1, 0, 0, 0};
  int draws = 1;             // placements drawn for it
  bool presentable = false;  // the last draw passed GripFitsFromRest
};

// One trial's outcome.
struct TrialOutcome {
  bool reachable = false;
  bool grabbed = false;
  double time_to_grab_ms = std::nan("");
  ArmMeasure measure;
  int self_contacts = 0;
  double limit_excess_deg = 0;
  double finger_flex_deg = 0;
  double target_reach = std::nan("");  // |wrist target − shoulder| / length
  double solve_ns = std::nan("");
  double choice_ns = std::nan("");  // the grip choice (GripChoiceJob)
};

// Draws one placement over `arm`'s workspace (`far`: beyond its reach).
void DrawPlacement(const TrialWorld& tw, TrialRandom* random,
                   TrialSetup* setup_out) {
  TrialSetup& setup = *setup_out;
  const PrimitiveRef& ref = setup.ref;
  const ik::Arm arm = setup.arm;
  const bool far = setup.far;
  const ik::BodyAxes& axes = tw.skeleton().axes_rest;
  const ik::Vec3 outward = arm == ik::Arm::kLeft ? -axes.right : axes.right;
  const ik::Vec3 p_WS = tw.rest_shoulder(arm);
  const double length = tw.arm_length(arm);
  const double hand_len = tw.skeleton().arms[ik::ArmIndex(arm)].rig.hand_len;
  for (;;) {
    const double az = random->Uniform(kAzimuthMinDeg, kAzimuthMaxDeg);
    const double el = random->Uniform(kElevationMinDeg, kElevationMaxDeg);
    const double r = kWristToContact * hand_len +
                     length * (far ? random->Uniform(kFarMin, kFarMax)
                                   : random->Uniform(kNearMin, kNearMax));
    const double ca = std::cos(az * kDegToRad), sa = std::sin(az * kDegToRad);
    const ik::Vec3 dir =
        std::cos(el * kDegToRad) * (ca * axes.forward + sa * outward) +
        std::sin(el * kDegToRad) * axes.up;
    setup.p_WP = p_WS + r * dir;
    const ik::Vec3 rel = setup.p_WP - p_WS;
    if (glm::dot(rel, axes.forward) >= kTorsoClear_m ||
        glm::dot(rel, outward) >= kTorsoClear_m) {
      break;
    }
  }
  setup.R_WO =
      PresentObject(tw, ref, arm, setup.p_WP, kYawDeg, kTiltDeg, random);
}

// Draws a trial's placement: one draw when `far`, else redrawn until
// GripFitsFromRest (at most kPresentDraws draws).
TrialSetup DrawSetup(const TrialWorld& tw, const PrimitiveRef& ref, ik::Arm arm,
                     bool far, TrialRandom* random) {
  TrialSetup setup{ref, arm, far};
  for (setup.draws = 1;; ++setup.draws) {
    DrawPlacement(tw, random, &setup);
    if (far) return setup;
    setup.presentable = GripFitsFromRest(tw, ref, arm, setup.p_WP, setup.R_WO);
    if (setup.presentable || setup.draws == kPresentDraws) return setup;
  }
}

// Median wall-clock time of job.Run() over kSolveRepeats runs [ns]; the
// last result in `result` (which also keeps the runs from being optimised
// away).
template <typename Job, typename Result>
double MedianRunNs(const Job& job, Result* result) {
  std::vector<double> ns;
  for (int i = 0; i < kSolveRepeats; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    *result = job.Run();
    const auto t1 = std::chrono::steady_clock::now();
    ns.push_back(std::chrono::duration<double, std::nano>(t1 - t0).count());
  }
  return Percentile(ns, 50);
}

// Median wall-clock time of the arm solve for the trial's final target.
double TimeSolve(TrialWorld* tw, int id, ik::Arm arm, ik::IkMethod method) {
  const ik::InteractionInfo info = tw->framework().Info(id);
  const ik::ArmBones& bones = tw->skeleton().arms[ik::ArmIndex(arm)];
  for (const ik::ContactInfo& c : info.contacts) {
    if (c.arm != arm || !std::isfinite(c.p_WT.x)) continue;
    ik::ArmIkJob job;
    job.arm = arm;
    job.axes = ik::CurrentBodyAxes(tw->skeleton(), tw->character());
    job.p_WS = tw->Shoulder(arm);
    job.p_WT = c.p_WT;
    job.hand_long_W = c.hand_long_W;
    job.hand_back_W = c.hand_back_W;
    job.rig = bones.rig;
    job.method = method;
    job.start.R_WU = tw->character().BoneRotation(bones.upper_arm);
    job.start.R_WF = tw->character().BoneRotation(bones.forearm);
    job.start.R_WH = tw->character().BoneRotation(bones.hand);
    ik::ArmIkResult result;
    const double ns = MedianRunNs(job, &result);
    return std::isfinite(result.swivel_deg) ? ns : std::nan("");
  }
  return std::nan("");
}

// Median wall-clock time of the grip choice (GripChoiceJob, as the
// framework runs it once at the start of a GRAB) for the trial's primitive
// from the arm as it is now.
double TimeChoice(TrialWorld* tw, const TrialSetup& setup) {
  const ik::ArmBones& bones = tw->skeleton().arms[ik::ArmIndex(setup.arm)];
  sim::MujocoCharacter& ch = tw->character();
  const ik::GripChoiceJob job = GripChoiceFor(
      *tw, setup.ref, setup.arm, setup.ref.object->Position(),
      setup.ref.object->Rotation(), ik::CurrentBodyAxes(tw->skeleton(), ch),
      tw->Shoulder(setup.arm), ch.BoneRotation(ch.Parent(bones.upper_arm)));
  ik::GripChoiceResult result;
  const double ns = MedianRunNs(job, &result);
  return result.tried > 0 ? ns : std::nan("");  // refused
}

// Runs one trial: GRAB until HasGrabbed or the timeout, then measures.
TrialOutcome RunTrial(TrialWorld* tw, const TrialSetup& setup,
                      ik::IkMethod method, ResultSink* sink) {
  TrialOutcome out;
  tw->ResetTrial(setup.ref.object);
  tw->PlacePrimitive(setup.ref.object, setup.ref.index, setup.p_WP, setup.R_WO);
  double grabbed_at_s = 0;
  const int id =
      GrabAndWait(tw, setup.ref, setup.arm, kDuration_s,
                  kDuration_s + kTimeoutExtra_s, sink, nullptr, &grabbed_at_s);
  out.grabbed = std::isfinite(grabbed_at_s);
  out.time_to_grab_ms = 1e3 * grabbed_at_s;
  const ik::Framework& fw = tw->framework();
  out.measure = tw->Measure(id, setup.arm);
  for (const ik::ContactInfo& c : fw.Info(id).contacts) {
    if (c.arm != setup.arm || !std::isfinite(c.p_WT.x)) continue;
    const double d = glm::length(c.p_WT - tw->Shoulder(setup.arm));
    out.target_reach = d / tw->arm_length(setup.arm);
    out.reachable = d <= tw->arm_length(setup.arm) - kReachMargin_m;
  }
  out.limit_excess_deg = tw->WorstJointLimitDeg();
  out.finger_flex_deg = tw->FingerFlexDeg(setup.arm);
  out.self_contacts = tw->SelfContacts(setup.arm);
  out.solve_ns = TimeSolve(tw, id, setup.arm, method);
  out.choice_ns = TimeChoice(tw, setup);
  return out;
}

const char* ArmName(ik::Arm arm) {
  return arm == ik::Arm::kLeft ? "left" : "right";
}

class ReachExperiment final : public Experiment {
 public:
  std::string Name() const override { return "reach"; }
  int DefaultTrials() const override { return 120; }

  void Run(const RunConfig& config, ResultSink* sink) const override {
    TrialWorld tw(config);
    tw.ClearScenery();
    const ik::IkMethod method = ParseIkMethod(config.method);
    const std::vector<PrimitiveRef> refs = ScenePrimitives(tw.world());

    TrialRandom random(static_cast<std::uint64_t>(config.seed));
    CsvTable* table = sink->AddTable({"trial",
                                      "object",
                                      "primitive",
                                      "kind",
                                      "arm",
                                      "placed_far",
                                      "reachable",
                                      "grabbed",
                                      "time_to_grab_ms",
                                      "palm_err_mm",
                                      "wrist_err_mm",
                                      "axis_err_deg",
                                      "wrist_ext_deg",
                                      "wrist_ulnar_deg",
                                      "comfort_dev_deg",
                                      "want_ext_deg",
                                      "want_ulnar_deg",
                                      "want_twist_deg",
                                      "want_miss_deg",
                                      "in_range",
                                      "self_contacts",
                                      "joint_limit_excess_deg",
                                      "finger_flex_deg",
                                      "target_reach",
                                      "draws",
                                      "presentable",
                                      "x",
                                      "y",
                                      "z"});
    std::vector<double> solve_ns, choice_ns;
    std::vector<std::string> kinds;
    for (int trial = 0; trial < config.trials; ++trial) {
      // primitives in turn, both arms in turn, every kFarEvery-th far
      const size_t k = trial % refs.size();
      const PrimitiveRef& ref = refs[k];
      const ik::Arm arm =
          (trial / refs.size()) % 2 == 0 ? ik::Arm::kRight : ik::Arm::kLeft;
      const bool far = trial % kFarEvery == kFarEvery - 1;
      const TrialSetup setup = DrawSetup(tw, ref, arm, far, &random);
      const TrialOutcome o = RunTrial(&tw, setup, method, sink);
      const ArmMeasure& m = o.measure;
      table->AddRow({trial,
                     ref.object->Name(),
                     ref.index,
                     ik::PrimitiveTypeName(ref.type),
                     ArmName(arm),
                     far ? 1 : 0,
                     o.reachable ? 1 : 0,
                     o.grabbed ? 1 : 0,
                     o.time_to_grab_ms,
                     m.valid ? m.palm_err_mm : std::nan(""),
                     m.valid ? m.wrist_err_mm : std::nan(""),
                     m.valid ? m.axis_err_deg : std::nan(""),
                     m.wrist_ext_deg,
                     m.wrist_ulnar_deg,
                     m.comfort_dev_deg,
                     m.want_ext_deg,
                     m.want_ulnar_deg,
                     m.want_twist_deg,
                     m.want_miss_deg,
                     m.want_miss_deg <= kJointLimitSlackDeg ? 1 : 0,
                     o.self_contacts,
                     o.limit_excess_deg,
                     o.finger_flex_deg,
                     o.target_reach,
                     setup.draws,
                     far ? 0 : (setup.presentable ? 1 : 0),
                     setup.p_WP.x,
                     setup.p_WP.y,
                     setup.p_WP.z});
      if (o.grabbed) solve_ns.push_back(o.solve_ns);
      if (std::isfinite(o.choice_ns)) choice_ns.push_back(o.choice_ns);
      kinds.push_back(ik::PrimitiveTypeName(ref.type));
      sink->ReportProgress(trial + 1, config.trials);
    }
    sink->SetConfig("grab_duration_s", kDuration_s);
    const std::string warning = tw.ArmWarning();
    if (!warning.empty()) sink->SetConfig("arm_warning", warning);
    sink->SetConfig("far_share", 1.0 / kFarEvery);
    SetReachMetrics(*table, kinds, solve_ns, sink);
    // once per GRAB start, apart from the per-frame solve above
    sink->SetMetric("grip_choice_ns_p50", Percentile(choice_ns, 50));
    sink->AddPlot({"palm_err",
                   "palm error (reachable, grabbed)",
                   "",
                   "",
                   {"palm_err_mm"},
                   PlotKind::kCdf});
    sink->AddPlot({"axis_err",
                   "hand axes error",
                   "",
                   "",
                   {"axis_err_deg"},
                   PlotKind::kCdf});
  }
};

}  // namespace

std::unique_ptr<Experiment> MakeReachExperiment() {
  return std::make_unique<ReachExperiment>();
}

}  // namespace objik::exp
