// Shared by the framework tests (framework_test.cc, framework_grip_test.cc):
// a fake object, primitives, the right arm's grasp and a frame loop.
#ifndef OBJIK_TESTS_IK_FRAMEWORK_TEST_UTIL_H_
#define OBJIK_TESTS_IK_FRAMEWORK_TEST_UTIL_H_

#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "fake_character.h"
#include "objik/ik/framework.h"
#include "objik/ik/grasp.h"

namespace objik::ik::testing {

inline constexpr double kDt = 1.0 / 60;

// An object with a pose, primitives and carry counters.
class FakeObject final : public Object {
 public:
  explicit FakeObject(Vec3 p, std::vector<Primitive> prims = {})
      : p_(p), prims_(std::move(prims)) {}
  std::string Name() const override { return "fake"; }
  Vec3 Position() const override { return p_; }
  Quat Rotation() const override { return R_; }
  void SetPosition(const Vec3& p) override { p_ = p; }
  void SetRotation(const Quat& R) override { R_ = R; }
  const std::vector<Primitive>& Primitives() const override { return prims_; }
  void IKStartCarrying() override { ++starts; }
  void IKStopCarrying() override { ++stops; }
  int starts = 0, stops = 0;

 private:
  Vec3 p_;
  Quat R_{1, 0, 0, 0};
  std::vector<Primitive> prims_;
};

inline Primitive Sphere(double r) {
  Primitive p;
  p.type = PrimitiveType::kSphere;
  p.size = {r, 0, 0};
  return p;
}

// The ball ahead of the right shoulder (0, -0.2, 1.4715) of the rig.
inline FakeObject Ball(Vec3 p = {0.33, -0.25, 1.2}) {
  return FakeObject(p, {Sphere(0.04)});
}

// A one-hand box (a small book).
inline Primitive SmallBook() {
  Primitive p;
  p.type = PrimitiveType::kBox;
  p.size = {0.1, 0.07, 0.015};
  return p;
}

// The right arm's grasp of `primitive` on `object` as the rig stands now.
inline GraspJob RightGrasp(const FakeCharacter& rig, const Skeleton& sk,
                           const Primitive& primitive,
                           const FakeObject& object) {
  const ArmBones& arm = sk.arms[ArmIndex(Arm::kRight)];
  GraspJob g;
  g.primitive = primitive;
  g.p_WO = object.Position();
  g.R_WO = object.Rotation();
  g.arm = Arm::kRight;
  g.axes = CurrentBodyAxes(sk, rig);
  g.p_WS = rig.BonePosition(arm.upper_arm);
  g.upper_len = arm.rig.upper_len;
  g.hand_len = arm.rig.hand_len;
  g.hand_thickness = arm.rig.hand_thickness;
  return g;
}

inline void RunFor(Framework* fw, double seconds) {
  for (int i = 0; i < std::lround(seconds / kDt); ++i) fw->Update(kDt);
}

}  // namespace objik::ik::testing

#endif  // OBJIK_TESTS_IK_FRAMEWORK_TEST_UTIL_H_
