// The free helpers the IK experiments share (ik_experiments.h): seeded
// numbers, object presentation, the GRAB-and-wait loop.
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "ik_experiments.h"

namespace objik::exp {
namespace {

constexpr double kRadToDeg = 180.0 / M_PI;

}  // namespace

double TrialRandom::Uniform() {
  // splitmix64
  std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  z ^= z >> 31;
  return static_cast<double>(z >> 11) * 0x1.0p-53;
}

ik::Quat RandomTilt(TrialRandom* random, double max_deg) {
  const double z = random->Uniform(-1, 1);
  const double phi = random->Uniform(0, 2 * M_PI);
  const double r = std::sqrt(std::max(0.0, 1 - z * z));
  const ik::Vec3 axis(r * std::cos(phi), r * std::sin(phi), z);
  return glm::angleAxis(random->Uniform(0, max_deg) / kRadToDeg, axis);
}

// The shortest rotation taking unit vector a to unit vector b.
ik::Quat RotationBetween(const ik::Vec3& a, const ik::Vec3& b) {
  const ik::Vec3 axis = glm::cross(a, b);
  if (glm::length(axis) < 1e-12) {
    if (glm::dot(a, b) > 0) return ik::Quat(1, 0, 0, 0);
    // opposite: about any perpendicular axis
    ik::Vec3 p = glm::cross(a, ik::Vec3(1, 0, 0));
    if (glm::length(p) < 1e-6) p = glm::cross(a, ik::Vec3(0, 1, 0));
    return glm::angleAxis(M_PI, glm::normalize(p));
  }
  return glm::angleAxis(std::atan2(glm::length(axis), glm::dot(a, b)),
                        glm::normalize(axis));
}

// Azimuth of `v` about the up axis [rad], 0 = forward, + toward right.
double Azimuth(const ik::BodyAxes& axes, const ik::Vec3& v) {
  return std::atan2(glm::dot(v, axes.right), glm::dot(v, axes.forward));
}

ik::Quat PresentObject(const TrialWorld& tw, const PrimitiveRef& ref,
                       ik::Arm arm, const ik::Vec3& p_WP, double yaw_deg,
                       double tilt_deg, TrialRandom* random) {
  const ik::BodyAxes& axes = tw.skeleton().axes_rest;
  const ik::Vec3 p_WS = tw.rest_shoulder(arm);
  if (ref.type == ik::PrimitiveType::kButton) {
    const ik::Primitive& p = ref.object->Primitives()[ref.index];
    const ik::Vec3 n_O = p.R_OP * ik::Vec3(0, 0, 1);
    return glm::normalize(RandomTilt(random, tilt_deg) *
                          RotationBetween(n_O, glm::normalize(p_WS - p_WP)));
  }
  const ScenePose& scene = tw.scene_pose(ref.object);
  // Azimuth counts toward the right, a positive turn about up toward the
  // left: the placement's azimuth past the scene's is a negative turn
  const double yaw =
      Azimuth(axes, scene.p_WO - tw.rest_shoulder(ik::Arm::kRight)) -
      Azimuth(axes, p_WP - p_WS) + (arm == ik::Arm::kLeft ? M_PI : 0) +
      random->Uniform(-yaw_deg, yaw_deg) / kRadToDeg;
  return glm::normalize(RandomTilt(random, tilt_deg) *
                        glm::angleAxis(yaw, axes.up) * scene.R_WO);
}

ik::GripChoiceJob GripChoiceFor(const TrialWorld& tw, const PrimitiveRef& ref,
                                ik::Arm arm, const ik::Vec3& p_WO,
                                const ik::Quat& R_WO, const ik::BodyAxes& axes,
                                const ik::Vec3& p_WS,
                                const ik::Quat& R_W_parent) {
  const ik::ArmOutputRig& rig = tw.rig(arm);
  const ik::ArmRig& a = rig.bones.rig;
  ik::GripChoiceJob job;
  job.grasp.primitive = ref.object->Primitives()[ref.index];
  job.grasp.p_WO = p_WO;
  job.grasp.R_WO = R_WO;
  job.grasp.arm = arm;
  job.grasp.axes = axes;
  job.grasp.p_WS = p_WS;
  job.grasp.upper_len = a.upper_len;
  job.grasp.hand_len = a.hand_len;
  job.grasp.hand_thickness = a.hand_thickness;
  job.arm.arm = arm;
  job.arm.axes = axes;
  job.arm.p_WS = p_WS;
  job.arm.rig = a;
  if (rig.use_wrist_hinges) job.output = &rig;
  job.R_W_parent = R_W_parent;
  return job;
}

bool GripFitsFromRest(const TrialWorld& tw, const PrimitiveRef& ref,
                      ik::Arm arm, const ik::Vec3& p_WP, const ik::Quat& R_WO) {
  const ik::Vec3& p_OP = ref.object->Primitives()[ref.index].p_OP;
  const ik::GripChoiceResult chosen =
      GripChoiceFor(tw, ref, arm, p_WP - R_WO * p_OP, R_WO,
                    tw.skeleton().axes_rest, tw.rest_shoulder(arm),
                    tw.rest_parent_rotation(arm))
          .Run();
  return chosen.status == ik::IkStatus::kOk && chosen.ik.reached &&
         chosen.excess_deg == 0;
}

ik::IkMethod ParseIkMethod(const std::string& method) {
  if (method == "analytic") return ik::IkMethod::kAnalytic;
  if (method == "ccd") return ik::IkMethod::kCcd;
  if (method == "fabrik") return ik::IkMethod::kFabrik;
  if (method == "dls") return ik::IkMethod::kDls;
  throw std::invalid_argument("--method '" + method +
                              "': expected analytic, ccd, fabrik or dls");
}

std::vector<PrimitiveRef> ScenePrimitives(sim::World& world) {
  std::vector<PrimitiveRef> refs;
  for (const auto& object : world.objects()) {
    const auto& primitives = object->Primitives();
    for (size_t i = 0; i < primitives.size(); ++i) {
      refs.push_back({object.get(), static_cast<int>(i), primitives[i].type});
    }
  }
  return refs;
}

int GrabAndWait(TrialWorld* tw, const PrimitiveRef& ref, ik::Arm arm,
                double duration_s, double timeout_s, ResultSink* sink,
                const std::function<void()>& each, double* grabbed_at_s) {
  ik::Framework& fw = tw->framework();
  const int id = fw.NewInteraction(&tw->character(), ref.object, duration_s,
                                   arm, ik::Action::kGrab, ref.index);
  if (id < 0) {
    throw std::runtime_error("interaction with '" + ref.object->Name() +
                             "' refused: " + fw.RefusalReason(id));
  }
  *grabbed_at_s = std::nan("");
  const double t0 = tw->time();
  const double half_step = 0.5 * tw->world().scene().timestep();
  while (tw->time() - t0 < timeout_s - half_step) {
    sink->Step(&tw->world().stepper());
    if (each) each();
    if (fw.HasGrabbed(id)) {
      *grabbed_at_s = tw->time() - t0;
      break;
    }
  }
  return id;
}

void StepFor(TrialWorld* tw, double seconds, ResultSink* sink,
             const std::function<void()>& each) {
  const double end = tw->time() + seconds;
  const double half_step = 0.5 * tw->world().scene().timestep();
  while (tw->time() < end - half_step) {
    sink->Step(&tw->world().stepper());
    if (each) each();
  }
}

}  // namespace objik::exp
