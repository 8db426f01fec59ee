#include "objik/sim/hinge_fit.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "objik/ik/arm_output.h"
#include "objik/ik/rotation.h"
#include "objik/ik/two_hinge_fit.h"

namespace objik::sim {
namespace {

constexpr int kMaxIterations = 100;
constexpr double kDamping = 1e-9;
// Converged when the error or the step is below this [rad]: a 1 m arm
// then moves by 1e-10 m (a tighter bound only costs iterations where a
// hinge chain cannot reach the rotation exactly and converges linearly).
constexpr double kTolerance = 1e-10;

double Clamp(double value, const Hinge& hinge) {
  return std::clamp(value, hinge.lower, hinge.upper);
}

// Closed form for one hinge: the twist of `target` about the axis.
HingeFitResult FitOne(const Hinge& hinge, const ik::Quat& target) {
  double along = glm::dot(ik::Vec3(target.x, target.y, target.z), hinge.axis);
  double angle = 2.0 * std::atan2(along, target.w);
  if (angle > M_PI) angle -= 2 * M_PI;
  if (angle < -M_PI) angle += 2 * M_PI;
  HingeFitResult result;
  result.angles = {Clamp(angle, hinge)};
  result.error_rad =
      RotationAngle(HingeRotation({hinge}, result.angles), target);
  return result;
}

// At most kMaxFitHinges hinges, so the Gauss-Newton step below has
// fixed-size storage: no allocation per step.
using Jacobian = Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, kMaxFitHinges>;
using Normal = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0,
                             kMaxFitHinges, kMaxFitHinges>;
using Step = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxFitHinges, 1>;

// Two hinges in closed form (the global optimum within the limits).
HingeFitResult FitTwo(const std::vector<Hinge>& hinges, const ik::Quat& target,
                      const std::vector<double>& start) {
  ik::TwoHinges two;
  double near[2] = {0, 0};
  for (int k = 0; k < 2; ++k) {
    two.axis[k] = hinges[k].axis;
    two.lower[k] = hinges[k].lower;
    two.upper[k] = hinges[k].upper;
    if (k < static_cast<int>(start.size())) near[k] = start[k];
  }
  const ik::TwoHingeAngles fit = ik::FitTwoHinges(two, target, near);
  return {{fit.angle[0], fit.angle[1]}, fit.error_rad};
}

// Three hinges in closed form (ik::ClosedFormHingeSplits): of the exact
// splits within the limits the one nearest `start`; false when neither is.
bool FitThreeExactly(const std::vector<Hinge>& hinges, const ik::Quat& target,
                     const std::vector<double>& start, HingeFitResult* out) {
  ik::WristHinges w;
  w.ok = true;
  w.twist_Z = hinges[0].axis;
  w.first_Z = hinges[1].axis;
  w.second_1 = hinges[2].axis;
  w.twist_lower_rad = hinges[0].lower, w.twist_upper_rad = hinges[0].upper;
  w.first_lower_rad = hinges[1].lower, w.first_upper_rad = hinges[1].upper;
  w.second_lower_rad = hinges[2].lower, w.second_upper_rad = hinges[2].upper;
  ik::HingeSplitCandidate split[2];
  if (!ik::ClosedFormHingeSplits(w, target, start[0], split)) return false;
  const ik::HingeSplitCandidate* best = nullptr;
  double best_move = 0;
  for (const ik::HingeSplitCandidate& c : split) {
    if (!c.split.exact) continue;
    const double move = std::abs(c.split.twist_rad - start[0]) +
                        std::abs(c.split.first_rad - start[1]) +
                        std::abs(c.split.second_rad - start[2]);
    if (best == nullptr || move < best_move) best = &c, best_move = move;
  }
  if (best == nullptr) return false;
  out->angles = {best->split.twist_rad, best->split.first_rad,
                 best->split.second_rad};
  out->error_rad = RotationAngle(HingeRotation(hinges, out->angles), target);
  return true;
}

}  // namespace

HingeFitResult RefineHinges(const std::vector<Hinge>& hinges,
                            const ik::Quat& target,
                            std::vector<double> angles) {
  const int n = static_cast<int>(hinges.size());
  for (int k = 0; k < n; ++k) angles[k] = Clamp(angles[k], hinges[k]);
  ik::Quat turns[kMaxFitHinges];  // each hinge's rotation at `angles`
  for (int iter = 0; iter < kMaxIterations; ++iter) {
    ik::Quat current(1, 0, 0, 0);
    for (int k = 0; k < n; ++k) {
      turns[k] = glm::angleAxis(angles[k], hinges[k].axis);
      current = current * turns[k];
    }
    const ik::Vec3 error = ik::RotationVector(glm::conjugate(current) * target);
    if (glm::dot(error, error) < kTolerance * kTolerance) break;
    // column k: axis k expressed in the final body frame
    Jacobian jacobian(3, n);
    ik::Quat after(1, 0, 0, 0);
    for (int k = n - 1; k >= 0; --k) {
      const ik::Vec3 column = glm::conjugate(after) * hinges[k].axis;
      jacobian.col(k) << column.x, column.y, column.z;
      after = turns[k] * after;
    }
    Normal normal = jacobian.transpose() * jacobian;
    normal.diagonal().array() += kDamping;
    const Step step = normal.ldlt().solve(
        jacobian.transpose() * Eigen::Vector3d(error.x, error.y, error.z));
    double moved = 0;
    for (int k = 0; k < n; ++k) {
      double next = Clamp(angles[k] + step[k], hinges[k]);
      moved += std::abs(next - angles[k]);
      angles[k] = next;
    }
    if (moved < kTolerance) break;
  }
  HingeFitResult result;
  result.error_rad = RotationAngle(HingeRotation(hinges, angles), target);
  result.angles = std::move(angles);
  return result;
}

ik::Quat HingeRotation(const std::vector<Hinge>& hinges,
                       const std::vector<double>& angles) {
  ik::Quat rotation(1, 0, 0, 0);
  for (size_t k = 0; k < hinges.size(); ++k) {
    rotation = rotation * glm::angleAxis(angles[k], hinges[k].axis);
  }
  return rotation;
}

HingeFitResult FitHinges(const std::vector<Hinge>& hinges,
                         const ik::Quat& target,
                         const std::vector<double>& start) {
  if (hinges.size() > kMaxFitHinges) {
    throw std::invalid_argument("FitHinges: more than 3 hinges in a chain");
  }
  if (hinges.empty()) return {{}, RotationAngle(ik::Quat(1, 0, 0, 0), target)};
  if (hinges.size() == 1) return FitOne(hinges[0], target);
  if (hinges.size() == 2) return FitTwo(hinges, target, start);
  std::vector<double> begin = start;
  begin.resize(hinges.size(), 0.0);
  HingeFitResult exact;
  if (FitThreeExactly(hinges, target, begin, &exact)) return exact;
  HingeFitResult best = RefineHinges(hinges, target, begin);
  if (best.error_rad > 1e-9) {
    HingeFitResult from_zero =
        RefineHinges(hinges, target, std::vector<double>(hinges.size(), 0.0));
    if (from_zero.error_rad < best.error_rad) best = std::move(from_zero);
  }
  return best;
}

}  // namespace objik::sim
