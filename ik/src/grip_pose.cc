// GripPoseJob: fits a grip pose to a primitive's size value (SPEC §5).
#include "objik/ik/grip_pose.h"

#include <algorithm>
#include <cmath>

namespace objik::ik {
namespace {

// Row of a sized pose in GripApertureTable, -1 for the others.
int TableRow(GripPoseType type) {
  switch (type) {
    case GripPoseType::kCylinder:
      return 0;
    case GripPoseType::kSphere:
      return 1;
    case GripPoseType::kBox:
      return 2;
    default:
      return -1;
  }
}

// Lerp parameter at which a monotone sampled aperture curve reaches size;
// clamped to [0, 1] (sets *in_range = false when clamped).
double InvertSamples(const std::array<double, kApertureSamples>& aperture_m,
                     double size_m, bool* in_range) {
  if (size_m < aperture_m.front()) {
    *in_range = false;
    return 0;
  }
  for (int i = 0; i + 1 < kApertureSamples; ++i) {
    const double a = aperture_m[i], b = aperture_m[i + 1];
    if (size_m <= b) {
      const double s = b > a ? (size_m - a) / (b - a) : 0;
      return (i + s) / (kApertureSamples - 1);
    }
  }
  *in_range = size_m <= aperture_m.back();
  return 1;
}

// The pose wrapping size_m: one lerp parameter per finger (table) or one for
// the whole hand (authored reference apertures).
HandPose FitPose(const GripPoseData& data, const GripApertureTable* table,
                 int row, double size_m, bool* in_range) {
  std::array<double, kPoseFingers> t{};
  if (table == nullptr) {
    const double span = data.open_aperture_m - data.closed_aperture_m;
    const double raw = (size_m - data.closed_aperture_m) / span;
    *in_range = raw >= 0 && raw <= 1;
    t.fill(std::clamp(raw, 0.0, 1.0));
  } else {
    double sum = 0;
    for (int f = 1; f < kPoseFingers; ++f) {
      t[f] = InvertSamples(table->aperture_m[row][f], size_m, in_range);
      sum += t[f];
    }
    t[0] = sum / (kPoseFingers - 1);  // the thumb follows the fingers' mean
  }
  HandPose pose;
  for (int f = 0; f < kPoseFingers; ++f) {
    pose[f] = LerpHandPose(data.closed, data.open, t[f])[f];
  }
  return pose;
}

}  // namespace

bool GripPoseJob::Validate() const {
  const int index = static_cast<int>(type);
  if (index < 0 || index > static_cast<int>(GripPoseType::kFlat)) return false;
  if (!std::isfinite(size_m) || size_m < 0) return false;
  return table == nullptr || table->valid;
}

GripPoseResult GripPoseJob::Run() const {
  GripPoseResult result;
  if (!Validate()) return result;
  const GripPoseData& data = GetGripPoseData(type);
  result.status = IkStatus::kOk;
  result.rigid = data.rigid;
  if (data.rigid) {
    result.closed = data.closed;
    result.open = data.closed;
    return result;
  }
  if (!data.sized) {
    result.closed = data.closed;
    result.open = data.open;
    return result;
  }
  const int row = TableRow(type);
  bool in_range = true;
  result.closed = FitPose(data, table, row, size_m, &in_range);
  result.in_range = in_range;
  // pre-grasp: a little wider than the object (range clamping is expected)
  const double open_size = size_m * kPreGraspScale + kPreGraspMargin_m;
  bool open_in_range = true;
  result.open = FitPose(data, table, row, open_size, &open_in_range);
  return result;
}

}  // namespace objik::ik
