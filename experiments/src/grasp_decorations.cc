#include "grasp_decorations.h"

#include <glm/geometric.hpp>

#include "objik/ik/grasp.h"

namespace objik::exp {
namespace {

constexpr double kFrameLength = 0.06;   // [m]
constexpr double kFrameWidth = 0.003;   // [m]
constexpr double kTargetRadius = 0.012; // [m]
constexpr sim::Rgba kWristTargetRgba = {1.0f, 0.2f, 0.7f, 0.8f};

// The arm whose shoulder is nearer the point.
ik::Arm NearerArm(const ik::Skeleton& skeleton, const ik::Character& character,
                  const ik::Vec3& p_W) {
  const ik::Vec3 right = character.BonePosition(skeleton.arms[0].upper_arm);
  const ik::Vec3 left = character.BonePosition(skeleton.arms[1].upper_arm);
  return glm::length(p_W - left) < glm::length(p_W - right) ? ik::Arm::kLeft
                                                             : ik::Arm::kRight;
}

void AddGrasp(const ik::GraspResult& grasp, sim::Decorations* decor) {
  sim::DecorFrame frame;
  frame.p_WF = grasp.p_WC;
  frame.R_WF = glm::dmat3(grasp.hand_long_W, grasp.hand_back_W,
                          grasp.hand_thumb_W);
  frame.length = kFrameLength;
  frame.width = kFrameWidth;
  decor->frames.push_back(frame);
  sim::DecorSphere target;
  target.p_W = grasp.p_WT;
  target.radius = kTargetRadius;
  target.rgba = kWristTargetRgba;
  decor->spheres.push_back(target);
}

}  // namespace

std::vector<ik::Skeleton> IdentifyAll(sim::World& world) {
  ik::IdentifyOptions options;
  options.hand_thickness = world.scene().Numeric("objik_hand_thickness", 0);
  std::vector<ik::Skeleton> skeletons;
  for (const auto& character : world.characters()) {
    skeletons.push_back(ik::IdentifySkeleton(*character, options));
  }
  return skeletons;
}

void AddGraspDecorations(const sim::World& world,
                         const std::vector<ik::Skeleton>& skeletons,
                         sim::Decorations* decor) {
  for (size_t c = 0; c < skeletons.size(); ++c) {
    const ik::Skeleton& skeleton = skeletons[c];
    if (!skeleton.ok) continue;
    const ik::Character& character = *world.characters()[c];
    const ik::BodyAxes axes = ik::CurrentBodyAxes(skeleton, character);
    for (const auto& object : world.objects()) {
      for (const ik::Primitive& primitive : object->Primitives()) {
        ik::GraspJob job;
        job.primitive = primitive;
        job.p_WO = object->Position();
        job.R_WO = object->Rotation();
        job.arm = NearerArm(skeleton, character, job.p_WO);
        const ik::ArmBones& arm = skeleton.arms[ik::ArmIndex(job.arm)];
        job.axes = axes;
        job.p_WS = character.BonePosition(arm.upper_arm);
        job.upper_len = arm.rig.upper_len;
        job.hand_len = arm.rig.hand_len;
        job.hand_thickness = arm.rig.hand_thickness;
        const ik::GraspResult grasp = job.Run();
        if (grasp.status == ik::IkStatus::kOk) AddGrasp(grasp, decor);
      }
    }
  }
}

}  // namespace objik::exp
