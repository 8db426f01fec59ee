// The planar aperture model of SPEC §5 and the grip-pose size fit.
//
// In the finger's flexion plane: u along the hand long axis from the base
// knuckle, v toward the palm side. The finger bones lie on v = 0, the palm
// surface on v = h. A primitive of diameter D touches the palm surface at the
// contact point (u0, h) from the palm side: its circle has centre
// (u0, h + D/2). The aperture is the largest D whose circle no phalanx
// capsule cuts (these circles are nested, so the fit is monotone in D).
#include <algorithm>
#include <cmath>

#include "objik/ik/grip_pose.h"

namespace objik::ik {
namespace {

constexpr double kDegToRad = M_PI / 180.0;
constexpr double kMaxAperture_m = 1.0;  // "encloses nothing"
constexpr int kBisectionSteps = 48;     // 1 m / 2^48: far below 1 µm

// 2-D point.
struct P2 {
  double u, v;
};

// Distance from point c to segment ab.
double SegmentDistance(P2 c, P2 a, P2 b) {
  const double du = b.u - a.u, dv = b.v - a.v;
  const double len2 = du * du + dv * dv;
  double t = len2 > 0 ? ((c.u - a.u) * du + (c.v - a.v) * dv) / len2 : 0;
  t = std::clamp(t, 0.0, 1.0);
  return std::hypot(a.u + t * du - c.u, a.v + t * dv - c.v);
}

// Joint points of the finger: base, PIP, DIP, tip.
std::array<P2, 4> FingerChain(const FingerGeometry& finger,
                              const FingerAngles& pose) {
  std::array<P2, 4> points{};
  double phi = 0;
  for (int k = 0; k < kPoseKnuckles; ++k) {
    phi += pose.flex_deg[k] * kDegToRad;
    points[k + 1] = {points[k].u + finger.len_m[k] * std::cos(phi),
                     points[k].v + finger.len_m[k] * std::sin(phi)};
  }
  return points;
}

}  // namespace

double FingerClearance(const FingerGeometry& finger,
                       double palm_half_thickness_m, const FingerAngles& pose,
                       double diameter_m) {
  const double radius = 0.5 * diameter_m;
  const P2 centre{finger.contact_from_base_m, palm_half_thickness_m + radius};
  const std::array<P2, 4> chain = FingerChain(finger, pose);
  double clearance = kMaxAperture_m;
  for (int k = 0; k < kPoseKnuckles; ++k) {
    const double gap = SegmentDistance(centre, chain[k], chain[k + 1]) -
                       radius - finger.pad_m[k];
    clearance = std::min(clearance, gap);
  }
  return clearance;
}

double FingerAperture(const FingerGeometry& finger,
                      double palm_half_thickness_m, const FingerAngles& pose) {
  const auto fits = [&](double d) {
    return FingerClearance(finger, palm_half_thickness_m, pose, d) >= 0;
  };
  if (fits(kMaxAperture_m)) return kMaxAperture_m;
  if (!fits(0)) return 0;
  // bisection on the nested circles
  double lo = 0, hi = kMaxAperture_m;
  for (int i = 0; i < kBisectionSteps; ++i) {
    const double mid = 0.5 * (lo + hi);
    (fits(mid) ? lo : hi) = mid;
  }
  return lo;
}

GripApertureTable BuildGripApertureTable(const HandGeometry& hand) {
  GripApertureTable table;
  const GripPoseType kRanged[3] = {GripPoseType::kCylinder,
                                   GripPoseType::kSphere, GripPoseType::kBox};
  for (int p = 0; p < 3; ++p) {
    const GripPoseData& data = GetGripPoseData(kRanged[p]);
    for (int i = 0; i < kApertureSamples; ++i) {
      const double t = static_cast<double>(i) / (kApertureSamples - 1);
      const HandPose pose = LerpHandPose(data.closed, data.open, t);
      for (int f = 1; f < kPoseFingers; ++f) {
        table.aperture_m[p][f][i] = FingerAperture(
            hand.fingers[f], hand.palm_half_thickness_m, pose[f]);
      }
    }
  }
  table.valid = true;
  return table;
}

}  // namespace objik::ik
