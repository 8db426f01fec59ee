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
// 0.08°). The end kept is the one the joints take, so the bisection only
// decides how near the rule's swivel the elbow comes, not how exact the
// hand is.
constexpr double kSampleStepDeg = 5;
constexpr int kBisections = 6;
// From a hint: the boundary is looked for within this much of it [deg]
// first, then within kHintReachDeg, that bracket bisected this often
// (15/16° / 2^4 = 0.06°).
constexpr double kHintBracketDeg = 1.0 / 16;
constexpr double kHintReachDeg = 1;
constexpr int kHintBisections = 4;
// The hint's last step is continued up to this much [deg].
constexpr double kMaxGuessStepDeg = 1;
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
  static constexpr int kKept = 8;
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

// Toward the swivel `to` from `from` by `step` [deg], not past `to` nor
// out of the swivel's range.
double StepToward(double from, double to, double step) {
  const double s =
      to > from ? std::min(from + step, to) : std::max(from - step, to);
  return std::clamp(s, kMinSwivelDeg, kMaxSwivelDeg);
}

// Where the boundary is looked for from the hint: the hint moved by its
// last step (up to kMaxGuessStepDeg), not past the rule's swivel.
double Guess(double hint, double step, double rule_deg) {
  if (std::isnan(step)) return hint;
  const double guess =
      std::clamp(hint + std::clamp(step, -kMaxGuessStepDeg, kMaxGuessStepDeg),
                 kMinSwivelDeg, kMaxSwivelDeg);
  return (guess - rule_deg) * (hint - rule_deg) > 0 ? guess : hint;
}

// The boundary next to `guess` (where the hint's last step continued puts
// it), on the rule's side when the joints take the guess, else on the
// other: within kHintBracketDeg of it (two solves), else within
// kHintReachDeg (bisected to kHintBracketDeg); returns the inside end, NaN
// when it is not that near.
double FromHint(Solver* solver, double guess, double rule_deg) {
  if (guess == rule_deg) return std::nan("");
  const bool takes = solver->Takes(guess);
  const double away =
      takes ? rule_deg : (rule_deg > guess ? -HUGE_VAL : HUGE_VAL);
  double from = guess;
  double to = StepToward(guess, away, kHintBracketDeg);
  if (to == from) return std::nan("");  // at the range's end
  int times = 0;
  if (solver->Takes(to) == takes) {
    from = to;
    to = StepToward(guess, away, kHintReachDeg);
    if (to == from || solver->Takes(to) == takes) return std::nan("");
    times = kHintBisections;
  }
  // the bracket [from, to] holds the boundary: bisected, its inside end
  return takes ? Bisect(solver, to, from, times)
               : Bisect(solver, from, to, times);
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
    chosen = std::nan("");
    if (hinted) {
      chosen =
          FromHint(&solver, Guess(hint_deg, hint_step_deg, rule_deg), rule_deg);
    }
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
