// GripChoiceJob: the alternative grips scored by the analytic arm IK's
// solve against the wrist's hinge limits or ranges (SPEC §4, §6).
#include "objik/ik/grasp_choice.h"

#include <algorithm>
#include <cmath>
#include <glm/gtc/quaternion.hpp>

#include "swivel.h"

namespace objik::ik {
namespace {

constexpr double kDegToRad = M_PI / 180.0;
// Two choices' scores compare within this [deg] (rounding, not a choice).
constexpr double kScoreTieDeg = 1e-6;

// One scored alternative.
struct Candidate {
  GraspResult grasp;
  ArmIkResult ik;
  double excess_deg = 0;
  double comfort_deg = 0;  // distance to the functional hand position
};

// The grip of `variant` and its analytic arm solve; false when either
// refuses its input.
bool Solve(const GripChoiceJob& job, int variant, Candidate* out) {
  GraspJob grasp = job.grasp;
  grasp.variant = variant;
  out->grasp = grasp.Run();
  if (out->grasp.status != IkStatus::kOk) return false;
  ArmSwivelJob arm;
  arm.arm = job.arm;
  arm.arm.p_WT = out->grasp.p_WT;
  arm.arm.hand_long_W = out->grasp.hand_long_W;
  arm.arm.hand_back_W = out->grasp.hand_back_W;
  arm.output = job.output;
  arm.ranges = job.ranges;
  arm.R_W_parent = job.R_W_parent;
  const ArmSwivelResult solved = arm.Run();
  out->ik = solved.ik;
  if (out->ik.status != IkStatus::kOk) return false;
  out->excess_deg = solved.excess_deg;
  out->comfort_deg =
      std::hypot(out->ik.wrist_ext_deg - internal::kFunctionalExtDeg,
                 out->ik.wrist_ulnar_deg - internal::kFunctionalUlnarDeg);
  return true;
}

// True when the arm reaches the candidate with the wrist within its ranges.
bool Takes(const Candidate& c) { return c.ik.reached && c.excess_deg == 0; }

// True when `a` is the better choice: reached, then less beyond the ranges,
// then nearer the functional hand position.
bool Better(const Candidate& a, const Candidate& b) {
  if (a.ik.reached != b.ik.reached) return a.ik.reached;
  if (std::abs(a.excess_deg - b.excess_deg) > kScoreTieDeg) {
    return a.excess_deg < b.excess_deg;
  }
  return a.comfort_deg < b.comfort_deg - kScoreTieDeg;
}

}  // namespace

double WristMissDeg(const ArmOutputRig& rig, const Quat& R_FH,
                    double near_twist_deg) {
  const WristHinges& w = rig.wrist;
  if (!w.ok) return std::nan("");
  const Quat R = glm::normalize(R_FH);
  const WristSplit split = SplitWrist(rig, R, near_twist_deg * kDegToRad);
  if (split.exact) return 0;
  // the rotation the hinges turn the hand to, against the one wanted
  const Quat fit = w.R_FZ * glm::angleAxis(split.twist_rad, w.twist_Z) *
                   glm::angleAxis(split.first_rad, w.first_Z) *
                   glm::angleAxis(split.second_rad, w.second_1);
  const double c = std::min(1.0, std::abs(glm::dot(glm::normalize(fit), R)));
  return 2 * std::acos(c) / kDegToRad;
}

bool GripChoiceJob::Validate() const {
  GraspJob usual = grasp;
  usual.variant = 0;
  if (!usual.Validate()) return false;
  const GraspResult g = usual.Run();
  ArmIkJob job = arm;
  job.method = IkMethod::kAnalytic;
  job.p_WT = g.p_WT;
  job.hand_long_W = g.hand_long_W;
  job.hand_back_W = g.hand_back_W;
  return job.Validate();
}

GripChoiceResult GripChoiceJob::Run() const {
  GripChoiceResult result;
  // the usual grip first, then the alternatives in order until one fits
  Candidate best;
  if (!Solve(*this, 0, &best)) return result;
  result.tried = 1;
  int best_variant = 0;
  const int count = GraspVariantCount(grasp);
  for (int v = 1; v < count && !Takes(best); ++v) {
    Candidate c;
    if (!Solve(*this, v, &c)) continue;
    ++result.tried;
    if (Better(c, best)) {
      best = c;
      best_variant = v;
    }
  }
  result.status = IkStatus::kOk;
  result.variant = best_variant;
  result.grasp = best.grasp;
  result.ik = best.ik;
  result.excess_deg = best.excess_deg;
  return result;
}

}  // namespace objik::ik
