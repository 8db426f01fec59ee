// The object interface of SPEC §1 (the thesis's IKObjBase).
#ifndef OBJIK_IK_OBJECT_H_
#define OBJIK_IK_OBJECT_H_

#include <string>
#include <vector>

#include "objik/ik/primitive.h"
#include "objik/ik/types.h"

namespace objik::ik {

// An object the IK layer can grasp, hold and carry.
class Object {
 public:
  virtual ~Object() = default;

  // Name for reports.
  virtual std::string Name() const = 0;

  // World pose of the object frame O.
  virtual Vec3 Position() const = 0;
  virtual Quat Rotation() const = 0;
  // Places the object (used by the carry modes of SPEC §2).
  virtual void SetPosition(const Vec3& p_WO) = 0;
  virtual void SetRotation(const Quat& R_WO) = 0;

  // The object's grasp primitives, in primitiveIndex order.
  virtual const std::vector<Primitive>& Primitives() const = 0;

  // The framework starts / stops setting the object's pose (SPEC §1).
  virtual void IKStartCarrying() {}
  virtual void IKStopCarrying() {}
};

}  // namespace objik::ik

#endif  // OBJIK_IK_OBJECT_H_
