// Best-fitting angles of a chain of 1-3 hinges for a target rotation.
#ifndef OBJIK_SIM_HINGE_FIT_H_
#define OBJIK_SIM_HINGE_FIT_H_

#include <vector>

#include "objik/ik/rotation.h"
#include "objik/ik/types.h"

namespace objik::sim {

// The longest hinge chain FitHinges solves (a body's joints in MuJoCo).
inline constexpr int kMaxFitHinges = 3;

// One hinge of a body's joint chain, applied in order (MuJoCo semantics: the
// body rotation is R = Rot(a_0, θ_0) · Rot(a_1, θ_1) · ..., each axis in the
// frame left by the previous hinges).
struct Hinge {
  ik::Vec3 axis{0, 0, 1};  // unit axis
  double lower = -1e9;     // angle limits [rad]
  double upper = 1e9;
};

// Result of FitHinges.
struct HingeFitResult {
  std::vector<double> angles;  // one per hinge [rad], within the limits
  double error_rad = 0;        // angle of R(angles)^-1 · target
};

// Finds the angles whose rotation is closest (geodesic angle) to `target`,
// clamped to each hinge's limits. One hinge is solved in closed form (the
// twist of `target` about the axis, clamped), two in closed form too (the
// global optimum within the limits, ik::FitTwoHinges; of equal optima the
// one nearest `start`), three in closed form when an exact split lies
// within the limits (ik::ClosedFormHingeSplits; of two, the one nearest
// `start`), else by RefineHinges starting from `start` (the current
// angles, for continuity), and also from zero when that does not reach the
// target.
// Throws std::invalid_argument for more than kMaxFitHinges hinges. Allocates
// only the result.
HingeFitResult FitHinges(const std::vector<Hinge>& hinges,
                         const ik::Quat& target,
                         const std::vector<double>& start);

// Projected damped Gauss-Newton on the body-frame rotation error from
// `start` (one angle per hinge, clamped to the limits first): a local
// optimum within the limits.
HingeFitResult RefineHinges(const std::vector<Hinge>& hinges,
                            const ik::Quat& target, std::vector<double> start);

// Rotation of a hinge chain at the given angles.
ik::Quat HingeRotation(const std::vector<Hinge>& hinges,
                       const std::vector<double>& angles);

using ik::RotationAngle;

}  // namespace objik::sim

#endif  // OBJIK_SIM_HINGE_FIT_H_
