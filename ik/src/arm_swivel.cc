// ArmSwivelJob: the swivel of SPEC §6 step 4 moved within its range to
// where the arm's joints take the pose (SPEC §6 step 5).
#include "objik/ik/arm_swivel.h"

#include <algorithm>
#include <cmath>
#include <glm/gtc/quaternion.hpp>

#include "swivel.h"

namespace objik::ik {
namespace {

using internal::kMaxSwivelDeg;
using internal::kMinSwivelDeg;

constexpr double kDegToRad = M_PI / 180.0;
// A split this close to the limits is exact [rad] (as SplitWrist's).
constexpr double kExactRad = 1e-7;
// The search: samples this far apart [deg]; the boundary between a sample
// the joints take and one they do not is bisected this often (5° / 2^6 =
// 0.08°); from a hint, the boundary is looked for within this much of it
// [deg] and bisected this often (1° / 2^4 = 0.06°). The end kept is the
// one the joints take, so the bisection only decides how near the rule's
// swivel the elbow comes, not how exact the hand is.
constexpr double kSampleStepDeg = 5;
constexpr int kBisections = 6;
constexpr double kHintBracketDeg = 1;
constexpr int kHintBisections = 4;
// A degree beyond the shoulder's limits counts as this many beyond the
// wrist's: clamped there the whole arm, and the wrist with it, leaves its
// target, while clamped at the wrist only the hand turns.
constexpr double kShoulderWeight = 100;

// Degrees by which `deg` lies outside [lo, hi].
double Beyond(double deg, double lo, double hi) {
  return deg < lo ? lo - deg : (deg > hi ? deg - hi : 0);
}

// An excess [rad] in degrees, 0 within kExactRad of the limits; NaN kept.
double DegBeyond(double excess_rad) {
  return excess_rad < kExactRad ? 0 : excess_rad / kDegToRad;
}

// How far the upper arm lies beyond the shoulder's limits [deg]; NaN
// without them.
double ShoulderExcessDeg(const ArmOutputRig* output, const Quat& R_W_parent,
                         const ArmIkResult& ik) {
  if (output == nullptr || !output->shoulder.ok) return std::nan("");
  return DegBeyond(ShoulderLimitExcessRad(
      *output, glm::conjugate(R_W_parent) * ik.pose.R_WU));
}

// The solves of one search: the job at a given swivel and whether the
// joints take it (the wrist first, the shoulder only when the wrist does);
// the last few are kept, so the chosen one is not solved again.
class Solver {
 public:
  explicit Solver(const ArmSwivelJob& job) : job_(job), arm_(job.arm) {
    arm_.method = IkMethod::kAnalytic;
  }

  // Whether the joints take the pose of the solve at `swivel_deg`.
  bool Takes(double swivel_deg) { return At(swivel_deg).takes; }
  // The solve at `swivel_deg` (NaN: the rule's).
  const ArmIkResult& Solve(double swivel_deg) { return At(swivel_deg).ik; }
  int solves() const { return solves_; }

 private:
  static constexpr int kKept = 4;
  struct Probe {
    bool used = false;
    bool rule = false;  // solved at the rule's swivel (deg NaN)
    double deg = 0;
    ArmIkResult ik;
    bool takes = false;
  };

  const Probe& At(double swivel_deg) {
    const bool rule = std::isnan(swivel_deg);
    for (const Probe& p : kept_) {
      if (p.used && (rule ? p.rule : p.deg == swivel_deg)) return p;
    }
    Probe& p = kept_[next_];
    next_ = (next_ + 1) % kKept;
    arm_.swivel_deg = swivel_deg;
    p.used = true;
    p.rule = rule;
    p.deg = swivel_deg;
    p.ik = arm_.Run();
    p.takes = p.ik.status == IkStatus::kOk &&
              WristExcessDeg(job_.output, job_.ranges, p.ik) == 0 &&
              !(ShoulderExcessDeg(job_.output, job_.R_W_parent, p.ik) > 0);
    ++solves_;
    return p;
  }

  const ArmSwivelJob& job_;
  ArmIkJob arm_;
  Probe kept_[kKept];
  int next_ = 0;
  int solves_ = 0;
};

// The boundary between `outside` (the joints do not take the pose) and
// `inside` (they do), bisected `times`; returns the inside end.
double Bisect(Solver* solver, double outside, double inside, int times) {
  for (int i = 0; i < times; ++i) {
    const double mid = 0.5 * (outside + inside);
    (solver->Takes(mid) ? inside : outside) = mid;
  }
  return inside;
}

// The swivel nearest rule_deg (where the joints do not take the pose) at
// which they do, sampled every kSampleStepDeg and bisected; rule_deg when
// they take it nowhere.
double Search(Solver* solver, double rule_deg) {
  constexpr int kSamples =
      static_cast<int>((kMaxSwivelDeg - kMinSwivelDeg) / kSampleStepDeg) + 1;
  int nearest = -1;
  for (int k = 0; k < kSamples; ++k) {
    const double deg = kMinSwivelDeg + k * kSampleStepDeg;
    if (solver->Takes(deg) &&
        (nearest < 0 ||
         std::abs(deg - rule_deg) <
             std::abs(kMinSwivelDeg + nearest * kSampleStepDeg - rule_deg))) {
      nearest = k;
    }
  }
  if (nearest < 0) return rule_deg;
  // every sample between it and the rule's swivel lies outside
  const double inside = kMinSwivelDeg + nearest * kSampleStepDeg;
  const double outside =
      std::abs(inside - rule_deg) < kSampleStepDeg
          ? rule_deg
          : inside + (inside > rule_deg ? -kSampleStepDeg : kSampleStepDeg);
  return Bisect(solver, outside, inside, kBisections);
}

// From the last solve's boundary `hint`: the boundary within
// kHintBracketDeg of it (bisected), NaN when it is not bracketed there.
double FromHint(Solver* solver, double hint, double rule_deg) {
  if (hint == rule_deg) return std::nan("");
  const double toward = rule_deg > hint ? 1 : -1;
  if (solver->Takes(hint)) {
    // the boundary moved toward the rule's swivel, less than the bracket
    const double step = std::min(kHintBracketDeg, std::abs(rule_deg - hint));
    const double outside = hint + toward * step;
    if (solver->Takes(outside)) return std::nan("");
    return Bisect(solver, outside, hint, kHintBisections);
  }
  // it moved away
  const double inside =
      std::clamp(hint - toward * kHintBracketDeg, kMinSwivelDeg, kMaxSwivelDeg);
  if (!solver->Takes(inside)) return std::nan("");
  return Bisect(solver, hint, inside, kHintBisections);
}

}  // namespace

double WristRangeExcessDeg(const WristAngles& a, const WristRanges& r) {
  return Beyond(a.ext_deg, r.ext_min_deg, r.ext_max_deg) +
         Beyond(a.ulnar_deg, r.ulnar_min_deg, r.ulnar_max_deg) +
         Beyond(a.twist_deg, r.twist_min_deg, r.twist_max_deg);
}

double WristRangeExcessDeg(const ArmIkResult& ik, const WristRanges& r) {
  return WristRangeExcessDeg(
      WristAngles{ik.wrist_ext_deg, ik.wrist_ulnar_deg, ik.wrist_twist_deg}, r);
}

double WristExcessDeg(const ArmOutputRig* output, const WristRanges& ranges,
                      const ArmIkResult& ik) {
  if (output == nullptr || !output->wrist.ok) {
    return WristRangeExcessDeg(ik, ranges);
  }
  const Quat R_FH = glm::conjugate(ik.pose.R_WF) * ik.pose.R_WH;
  const double excess = DegBeyond(
      WristLimitExcessRad(*output, R_FH, ik.wrist_twist_deg * kDegToRad));
  return std::isnan(excess) ? WristRangeExcessDeg(ik, ranges) : excess;
}

double ArmExcessDeg(const ArmOutputRig* output, const WristRanges& ranges,
                    const Quat& R_W_parent, const ArmIkResult& ik) {
  const double wrist = WristExcessDeg(output, ranges, ik);
  const double shoulder = ShoulderExcessDeg(output, R_W_parent, ik);
  return std::isnan(shoulder) ? wrist : wrist + kShoulderWeight * shoulder;
}

bool ArmSwivelJob::Validate() const {
  ArmIkJob job = arm;
  job.method = IkMethod::kAnalytic;
  job.swivel_deg = std::nan("");
  return job.Validate();
}

ArmSwivelResult ArmSwivelJob::Run() const {
  Solver solver(*this);
  ArmSwivelResult result;
  result.ik = solver.Solve(std::nan(""));
  result.solves = 1;
  if (result.ik.status != IkStatus::kOk) return result;
  const double rule_deg = result.ik.swivel_deg;
  result.rule_swivel_deg = rule_deg;
  const bool hinted = hint_deg >= kMinSwivelDeg && hint_deg <= kMaxSwivelDeg;
  double chosen = rule_deg;
  if (!solver.Takes(std::nan(""))) {
    chosen = hinted ? FromHint(&solver, hint_deg, rule_deg) : std::nan("");
    if (std::isnan(chosen))
      chosen = search ? Search(&solver, rule_deg) : rule_deg;
  }
  if (hinted && max_step_deg >= 0 && chosen == rule_deg) {
    // back to the rule's swivel by at most max_step_deg per solve (a held
    // elbow does not jump where a fitting stretch vanishes)
    chosen =
        std::clamp(chosen, hint_deg - max_step_deg, hint_deg + max_step_deg);
  }
  const double key = chosen == rule_deg ? std::nan("") : chosen;
  result.ik = solver.Solve(key);
  result.excess_deg = solver.Takes(key)
                          ? 0
                          : ArmExcessDeg(output, ranges, R_W_parent, result.ik);
  result.solves = solver.solves();
  return result;
}

}  // namespace objik::ik
