// Internal: measuring the wrist's hinges for ArmOutputRig::wrist.
#ifndef OBJIK_IK_SRC_ARM_OUTPUT_WRIST_H_
#define OBJIK_IK_SRC_ARM_OUTPUT_WRIST_H_

#include "objik/ik/arm_output.h"
#include "objik/ik/character.h"

namespace objik::ik::internal {

// The wrist's hinges of `rig` (its twist bones, shares, twist axes and
// slots already filled) as the character describes them: ok = false unless
// the twist bones are in series, each turns about one hinge along the twist
// axis (twist_axis_F), their rest rotations are such a turn, and the hand
// turns about exactly two hinges.
WristHinges MeasureWristHinges(const Character& character,
                               const ArmOutputRig& rig);

// The upper arm's three hinges (ArmOutputRig::shoulder) as the character
// describes them: ok = false unless it turns about exactly three, no two
// consecutive ones along one line.
WristHinges MeasureShoulderHinges(const Character& character,
                                  const ArmOutputRig& rig);

}  // namespace objik::ik::internal

#endif  // OBJIK_IK_SRC_ARM_OUTPUT_WRIST_H_
