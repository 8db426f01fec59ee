// The parts of `objik run jitter` (issue 5 §2), each filling the sink's
// tables and returning its figures; the driver is jitter_experiment.cc.
#ifndef OBJIK_EXP_SRC_JITTER_EXPERIMENT_H_
#define OBJIK_EXP_SRC_JITTER_EXPERIMENT_H_

#include "ik_experiments.h"

namespace objik::exp {

// The control rate every signal is sampled at: one sample per simulation
// step (0.002 s in the project's scenes = 500 Hz).
double SampleRateHz(TrialWorld& tw);

// A comfortable placement in front of `arm`'s shoulder for trial `k`
// (seeded), and the primitive used for it.
struct JitterPlacement {
  PrimitiveRef ref;
  ik::Arm arm = ik::Arm::kRight;
  ik::Vec3 p_WP{0.0};
  ik::Quat R_WO{1, 0, 0, 0};
};
JitterPlacement DrawJitterPlacement(TrialWorld& tw, int k,
                                    TrialRandom* random);

// Swivel sweeps: the held object moves slowly along paths through awkward
// regions (near the shoulder, across the body, overhead, behind) for both
// arms (only the right one when `both_arms` is false, for quick runs).
// Adds the "sweep" table; returns the number of one-step swivel jumps over
// kSwivelFlipDeg.
inline constexpr double kSwivelFlipDeg = 10;  // issue 5 §2
int RunSwivelSweeps(TrialWorld* tw, bool both_arms, ResultSink* sink);

// Recompute cost (SPEC §8): the same reaches under the idle animation with
// the thesis rules and with a recompute every frame.
struct RecomputeFigures {
  double per_frame_thesis = 0;    // arm solutions per frame
  double per_frame_every = 0;
  double palm_err_mm_thesis = 0;  // p95 of the palm error at the grab
  double palm_err_mm_every = 0;
};
RecomputeFigures RunRecomputeComparison(TrialWorld* tw, int placements,
                                        std::uint64_t seed, ResultSink* sink);

}  // namespace objik::exp

#endif  // OBJIK_EXP_SRC_JITTER_EXPERIMENT_H_
