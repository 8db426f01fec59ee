// The catch grip of an interception plan (intercept_internal.h).
#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

#include "intercept_internal.h"
#include "objik/ik/arm_swivel.h"
#include "objik/ik/catch_grip.h"
#include "objik/ik/grasp.h"

namespace objik::ik::internal {
namespace {

// GraspJob::variant is below this for every primitive (GraspVariantCount).
constexpr int kMaxCatchVariants = kBoxOneHandVariants;
// Excess of a grip the grasp refuses [deg].
constexpr double kRefused_deg = 1e9;
// Excess of a grip whose wrist target the arm cannot reach [deg].
constexpr double kUnreached_deg = 180;

// The analytic arm job of one arm for a grip (its wrist target and axes).
ArmIkJob ArmJobFor(const InterceptArm& a, const GraspResult& g) {
  ArmIkJob job;
  job.arm = a.arm;
  job.axes = a.axes;
  job.p_WS = a.p_WS;
  job.p_WT = g.p_WT;
  job.hand_long_W = g.hand_long_W;
  job.hand_back_W = g.hand_back_W;
  job.rig = a.rig;
  return job;
}

// Wrist angles of the grip at the rule's swivel beyond the arm's range
// shrunk by `margin_deg` [deg].
double RangeExcess(const InterceptArm& a, double margin_deg,
                   const GraspResult& g) {
  WristRange range = a.wrist;
  range.ext_min_deg += margin_deg;
  range.ext_max_deg -= margin_deg;
  range.ulnar_min_deg += margin_deg;
  range.ulnar_max_deg -= margin_deg;
  range.twist_max_deg -= margin_deg;
  const ArmIkResult r = ArmJobFor(a, g).Run();
  if (r.status != IkStatus::kOk || !r.reached) return kUnreached_deg;
  return WristExcessDeg(range, r.wrist_ext_deg, r.wrist_ulnar_deg,
                        r.wrist_twist_deg);
}

// How far the arm is from taking the grip [deg] (0 without a rig): the
// wrist range at the rule's swivel, and with the arm's hinges given, the
// hinges at the framework's swivel too.
double GripExcess(const InterceptArm& a, double margin_deg,
                  const GraspResult& g) {
  if (!(a.rig.fore_len > 0)) return 0;
  const double range = RangeExcess(a, margin_deg, g);
  if (range > 0 || a.output == nullptr) return range;
  return HingeExcess(a, g);
}

// One catch grip (CatchGraspJob's arguments).
struct Candidate {
  int primitive = 0;
  Vec3 normal{0.0};
  int direction = 0;
  int variant = 0;
};

// The candidate's grasp of the object in state `s` and its excess.
GraspResult Grasp(const InterceptJob& job, const InterceptArm& a,
                  const Candidate& c, const TrajectoryState& s,
                  double* excess) {
  const GraspJob g =
      CatchGraspJob(job, a, c.primitive, c.normal, c.direction, c.variant, s);
  *excess = kRefused_deg;
  if (c.variant >= GraspVariantCount(g)) return GraspResult{};
  const GraspResult r = g.Run();
  if (r.status == IkStatus::kOk) {
    *excess = GripExcess(a, job.options.wrist_margin_deg, r);
  }
  return r;
}

}  // namespace

GraspJob CatchGraspJob(const InterceptJob& job, const InterceptArm& a,
                       int primitive, const Vec3& normal, int direction,
                       int variant, const TrajectoryState& s) {
  const Primitive& p = (*job.primitives)[primitive];
  CatchGrip grip = CatchGripOf(p, glm::normalize(s.q_WO), normal);
  if (p.type == PrimitiveType::kCylinder) grip.direction = direction;
  GraspJob g;
  g.primitive = grip.primitive;
  g.direction = grip.direction;
  g.p_WO = s.p_WO;
  g.R_WO = glm::normalize(s.q_WO);
  g.arm = a.arm;
  g.axes = a.axes;
  g.p_WS = a.p_WS;
  g.upper_len = a.upper_len;
  g.hand_len = a.hand_len;
  g.hand_thickness = a.hand_thickness;
  g.variant = variant;
  return g;
}

double HingeExcess(const InterceptArm& a, const GraspResult& g) {
  ArmSwivelJob job;
  job.arm = ArmJobFor(a, g);
  job.output = a.output;
  job.R_W_parent = a.R_W_parent;
  const ArmSwivelResult r = job.Run();
  if (r.ik.status != IkStatus::kOk || !r.ik.reached) return kUnreached_deg;
  return r.excess_deg;
}

bool BestGrip(const InterceptJob& job, const InterceptArm& a,
              const TrajectoryState& s, InterceptPlan* plan) {
  const double speed = glm::length(s.v_WO);
  const Vec3 incoming = speed > 1e-9 ? s.v_WO / speed : -a.axes.forward;
  bool found = false;
  plan->wrist_excess_deg = kRefused_deg;
  for (size_t i = 0; i < job.primitives->size(); ++i) {
    const PrimitiveType type = (*job.primitives)[i].type;
    // spheres: the candidate normals; cylinders: the thumb along or
    // against the axis (SPEC §2 direction); others: their one grip
    const int count = type == PrimitiveType::kSphere     ? kCatchNormals
                      : type == PrimitiveType::kCylinder ? 2
                                                         : 1;
    for (int k = 0; k < count; ++k) {
      Candidate c;
      c.primitive = static_cast<int>(i);
      c.normal = CatchNormal(incoming, k);
      c.direction = type == PrimitiveType::kCylinder ? (k == 0 ? 1 : -1) : 0;
      for (c.variant = 0; c.variant < kMaxCatchVariants; ++c.variant) {
        double excess = 0;
        const GraspResult r = Grasp(job, a, c, s, &excess);
        if (excess >= kRefused_deg && c.variant > 0) break;  // no such one
        plan->wrist_excess_deg = std::min(plan->wrist_excess_deg, excess);
        // the palm normal is −back; the object comes from −incoming
        const double cos = glm::dot(r.hand_back_W, incoming);
        if (excess > 0 || (found && cos <= plan->approach_cos)) continue;
        plan->approach_cos = cos;
        plan->primitive = c.primitive;
        plan->direction = type == PrimitiveType::kSphere ? 1 : c.direction;
        plan->variant = c.variant;
        plan->back_W = c.normal;
        plan->p_WC_catch = r.p_WC;
        plan->hand_back_W = r.hand_back_W;
        plan->hand_long_W = r.hand_long_W;
        found = true;
      }
    }
  }
  return found;
}

}  // namespace objik::ik::internal
