// ApplyGripPoseJob: a grip pose onto any hand (SPEC §5).
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>

#include "objik/ik/grip_pose.h"

#include "validate_util.h"

namespace objik::ik {
namespace {

constexpr double kDegToRad = M_PI / 180.0;
constexpr double kTinyNorm = 1e-9;       // below: direction undefined

using internal::IsFinite;
using internal::IsUnit;
using internal::kUnitTolerance;

// Unit part of v orthogonal to unit d, or zero when v is (nearly) along d.
Vec3 PerpTo(const Vec3& v, const Vec3& d) {
  const Vec3 p = v - glm::dot(v, d) * d;
  const double n = glm::length(p);
  return n > kTinyNorm ? p / n : Vec3(0.0);
}

// Axis about which a positive rotation turns unit `dir` toward `toward`;
// `fallback` when undefined.
Vec3 TurnAxis(const Vec3& dir, const Vec3& toward, const Vec3& fallback) {
  const Vec3 axis = glm::cross(dir, PerpTo(toward, dir));
  const double n = glm::length(axis);
  return n > kTinyNorm ? axis / n : fallback;
}

// Authored angles for finger f of an n-finger hand (from the thumb outward,
// the last finger merging the rest); *source = authored finger or -1.
FingerAngles SourceAngles(const HandPose& pose, int f, int n, int* source) {
  if (n >= kPoseFingers || f < n - 1 || n == 1) {
    *source = f;
    return pose[f];
  }
  FingerAngles merged;
  merged.flex_deg = {0, 0, 0};
  for (int s = f; s < kPoseFingers; ++s) {
    for (int k = 0; k < kPoseKnuckles; ++k) {
      merged.flex_deg[k] += pose[s].flex_deg[k];
    }
    merged.abd_deg += pose[s].abd_deg;
  }
  const double count = kPoseFingers - f;
  for (double& flex : merged.flex_deg) flex /= count;
  merged.abd_deg /= count;
  *source = -1;
  return merged;
}

}  // namespace

bool ApplyGripPoseJob::Validate() const {
  if (!IsUnit(hand_long_H) || !IsUnit(hand_back_H)) return false;
  if (std::abs(glm::dot(hand_long_H, hand_back_H)) > kUnitTolerance) {
    return false;
  }
  if (fingers.finger_count < 0 || fingers.finger_count > kPoseFingers) {
    return false;
  }
  for (int f = 0; f < fingers.finger_count; ++f) {
    const int knuckles = fingers.knuckle_count[f];
    if (knuckles < 0 || knuckles > kPoseKnuckles) return false;
    for (int k = 0; k < knuckles; ++k) {
      if (!IsUnit(fingers.bones[f][k].dir_H)) return false;
      if (!IsUnit(fingers.bones[f][k].R_HB)) return false;
    }
  }
  for (const FingerAngles& finger : pose) {
    for (double flex : finger.flex_deg) {
      if (!std::isfinite(flex)) return false;
    }
    if (!std::isfinite(finger.abd_deg)) return false;
  }
  return true;
}

FingerRotations ApplyGripPoseJob::Run() const {
  FingerRotations out;
  for (auto& finger : out.q_B) finger.fill(Quat(1, 0, 0, 0));
  out.source_finger.fill(-1);
  if (!Validate()) return out;
  out.status = IkStatus::kOk;
  const int n = fingers.finger_count;
  out.finger_count = n;
  out.knuckle_count = fingers.knuckle_count;
  if (n == 0) return out;  // no fingers: the pose does nothing

  // hand directions: palm side, radial (thumb) side from the thumb's rest
  const Vec3 palm = -hand_back_H;
  const Vec3 thumb_dir =
      fingers.knuckle_count[0] > 0 ? fingers.bones[0][0].dir_H : hand_long_H;
  const Vec3 radial = PerpTo(PerpTo(thumb_dir, hand_long_H), hand_back_H);
  const Vec3 default_axis = glm::normalize(glm::cross(hand_long_H, palm));

  for (int f = 0; f < n; ++f) {
    if (fingers.knuckle_count[f] == 0) continue;
    int source = 0;
    const FingerAngles angles = SourceAngles(pose, f, n, &source);
    out.source_finger[f] = source;
    const Vec3 dir = fingers.bones[f][0].dir_H;
    Vec3 flex_axis, abd_axis;
    if (source == 0) {
      // thumb: curls across the palm toward the little finger; abducts
      // away from the palm plane
      flex_axis = TurnAxis(dir, palm - radial, default_axis);
      abd_axis = TurnAxis(dir, palm, default_axis);
    } else {
      // fingers curl toward the palm; spread away from the middle finger
      // (index and middle radially, ring, little and a merged rest ulnarly)
      const Vec3 side = (source == 1 || source == 2) ? radial : -radial;
      flex_axis = TurnAxis(dir, palm, default_axis);
      abd_axis = TurnAxis(dir, side, Vec3(0.0));
    }
    for (int k = 0; k < fingers.knuckle_count[f]; ++k) {
      Quat delta_H = glm::angleAxis(angles.flex_deg[k] * kDegToRad, flex_axis);
      if (k == 0 && glm::length(abd_axis) > 0) {
        delta_H =
            glm::angleAxis(angles.abd_deg * kDegToRad, abd_axis) * delta_H;
      }
      const Quat& R_HB = fingers.bones[f][k].R_HB;
      out.q_B[f][k] = glm::normalize(glm::conjugate(R_HB) * delta_H * R_HB);
    }
  }
  return out;
}

}  // namespace objik::ik
