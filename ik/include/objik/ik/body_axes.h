// The body axes every IK computation works in (SPEC §3).
#ifndef OBJIK_IK_BODY_AXES_H_
#define OBJIK_IK_BODY_AXES_H_

#include "objik/ik/types.h"

namespace objik::ik {

// SPEC §3's axes, as world-frame unit vectors: x = `right` (left shoulder →
// right shoulder), y = `up` (the direction of the spine bone that carries the
// arms, made orthogonal to x), z = `forward` = up × right. Note that (right,
// up, forward) is a LEFT-handed triple (as in the thesis's engine); code
// should use the named vectors, never build a rotation from them directly.
struct BodyAxes {
  Vec3 right{1, 0, 0};
  Vec3 up{0, 1, 0};
  Vec3 forward{0, 0, 1};
};

// Status of an IK job (STYLE.md: results carry a status, not a bool).
enum class IkStatus {
  kOk,            // solved (possibly unreachable: see `reached`)
  kInvalidInput,  // Validate() failed; outputs are untouched defaults
};

}  // namespace objik::ik

#endif  // OBJIK_IK_BODY_AXES_H_
