// The carry modes of SPEC §2: CARRY, CARRY_STEADY, CARRY_AS_IS and CARRY
// with BOTH arms.
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtx/quaternion.hpp>

#include "interaction.h"

namespace objik::ik::internal {
namespace {

constexpr double kTinyNorm = 1e-12;

// The rotation whose x, y columns are unit `a` and unit `b` (⟂ a).
Quat FrameRotation(const Vec3& a, const Vec3& b) {
  const glm::dmat3 m(a, b, glm::cross(a, b));
  return glm::normalize(glm::quat_cast(m));
}

// The part of q that turns about unit `axis` (swing–twist decomposition).
Quat TwistAbout(const Quat& q, const Vec3& axis) {
  const Vec3 v = glm::dot(Vec3(q.x, q.y, q.z), axis) * axis;
  const Quat t(q.w, v.x, v.y, v.z);
  const double n = glm::length(t);
  return n > kTinyNorm ? t / n : Quat(1, 0, 0, 0);
}

// The character's rest-pose up axis in world now (SPEC §2 CARRY_STEADY).
Vec3 UpNow(const Interaction& in) {
  return glm::normalize(in.ch->character->Rotation() *
                        in.ch->skeleton.up_in_character);
}

// The body frame (right, forward, up): right-handed, follows the shoulders.
Quat BodyFrame(const BodyAxes& axes) {
  return FrameRotation(axes.right, axes.forward);
}

// World rotation that puts the glued contact frame onto these hand axes.
Quat ObjectRotationFor(const Glue& g, const Vec3& long_W, const Vec3& back_W) {
  return glm::normalize(FrameRotation(long_W, back_W) *
                        glm::conjugate(FrameRotation(g.long_O, g.back_O)));
}

// Current wrist, hand rotation and palm of one arm.
void HandNow(const Interaction& in, const ArmSolver& s, Vec3* p_WW, Quat* R_WH,
             Vec3* p_palm) {
  const Character& c = *in.ch->character;
  *p_WW = c.BonePosition(s.rig->bones.hand);
  *R_WH = glm::normalize(c.BoneRotation(s.rig->bones.hand));
  *p_palm = PalmPoint(*s.rig, *p_WW, *R_WH);
}

// Places the object so that the arm's glued contact frame lies on the hand
// (SPEC §2 CARRY); `R_WO` given = keep that rotation instead.
void PlaceOnHand(Interaction* in, const ArmSolver& s, const Quat* R_WO) {
  Vec3 p_WW, palm;
  Quat R_WH;
  HandNow(*in, s, &p_WW, &R_WH, &palm);
  const ArmRig& a = s.rig->bones.rig;
  const Quat R = R_WO != nullptr
                     ? *R_WO
                     : ObjectRotationFor(s.glue, R_WH * a.hand_long_H,
                                         R_WH * a.hand_back_H);
  in->object->SetRotation(R);
  in->object->SetPosition(palm - R * s.glue.p_OC);
}

// Fingers closed on the primitive (CARRY: the only bones sent).
void CloseFingers(ArmSolver* s) {
  for (size_t i = 0; i < s->sent.size() && i < s->closed.size(); ++i) {
    if (s->rig->slots[i].group == kGroupFingers) s->sent[i] = s->closed[i];
  }
  s->fingers_shut = true;
  s->finger_t0 = -1;
}

// CARRY_STEADY: the hand turns so the object keeps its rotation except
// about the up axis; the yaw follows the hand's parent bone.
void StepSteady(Interaction* in, ArmSolver* s) {
  const Character& c = *in->ch->character;
  const BoneId hand = s->rig->bones.hand;
  const Quat R_WP = glm::normalize(c.BoneRotation(c.Parent(hand)));
  const Vec3 up = UpNow(*in);
  const Quat tilt = glm::rotation(in->up0, up);
  const Quat yaw = TwistAbout(R_WP * glm::conjugate(in->R_carry0), up);
  const Quat R_WO = glm::normalize(yaw * tilt * in->R_WO_steady0);
  const ArmRig& a = s->rig->bones.rig;
  const Quat R_WH = glm::normalize(
      FrameRotation(R_WO * s->glue.long_O, R_WO * s->glue.back_O) *
      glm::conjugate(FrameRotation(a.hand_long_H, a.hand_back_H)));
  s->sent[s->rig->hand_slot] = glm::normalize(glm::conjugate(R_WP) * R_WH);
  CloseFingers(s);
  SendSlots(in->ch->character, *s->rig, s->sent, kGroupHand | kGroupFingers);
  if (in->places) PlaceOnHand(in, *s, &R_WO);
}

// CARRY with BOTH: the object in front of the chest, the line between the
// contacts along the shoulder line; the hands hold on (SPEC §2).
void StepBoth(const Context& ctx, Interaction* in,
              const std::vector<Sensed>& st) {
  ArmSolver& r = in->arms[0];
  ArmSolver& l = in->arms[1];
  Sensed now_r = st[0], now_l = st[1];
  if (in->places) {
    const BodyAxes& axes = st[0].axes;
    const Quat R0 = BodyFrame(axes) * in->R_BO;
    const Vec3 d_O = r.glue.p_OC - l.glue.p_OC;
    const Vec3 s_W = st[0].p_WS - st[1].p_WS;
    Quat R_WO = R0;
    if (glm::length(d_O) > kTinyNorm && glm::length(s_W) > kTinyNorm) {
      R_WO = glm::rotation(glm::normalize(R0 * d_O), glm::normalize(s_W)) * R0;
    }
    const ArmRig& a = r.rig->bones.rig;
    const double L = a.upper_len + a.fore_len;
    const Vec3 p_mid = 0.5 * (st[0].p_WS + st[1].p_WS) +
                       kBothCarryForward * L * axes.forward -
                       kBothCarryDown * L * axes.up;
    const Vec3 m_O = 0.5 * (r.glue.p_OC + l.glue.p_OC);
    R_WO = glm::normalize(R_WO);
    in->object->SetRotation(R_WO);
    in->object->SetPosition(p_mid - R_WO * m_O);
    now_r.p_WO = now_l.p_WO = in->object->Position();
    now_r.R_WO = now_l.R_WO = in->object->Rotation();
  }
  StepHold(ctx, in, &r, now_r, false);
  StepHold(ctx, in, &l, now_l, false);
}

// Re-glues the contact frame to where the hand actually holds the object now
// (palm point and hand axes in the object frame), so the placement of CARRY
// continues from the grip as it is: the fingers closed on the object with
// the palm a few mm off the planned contact, and gluing the planned contact
// onto the palm would make the object jump by that much.
void GlueToHand(const Interaction& in, const Sensed& st, ArmSolver* s) {
  Vec3 p_WW, palm;
  Quat R_WH;
  HandNow(in, *s, &p_WW, &R_WH, &palm);
  const ArmRig& a = s->rig->bones.rig;
  const Quat R_OW = glm::conjugate(st.R_WO);
  s->glue.p_OC = R_OW * (palm - st.p_WO);
  s->glue.long_O = R_OW * (R_WH * a.hand_long_H);
  s->glue.back_O = R_OW * (R_WH * a.hand_back_H);
}

}  // namespace

void EnterAction(Interaction* in, Action action,
                 const std::vector<Sensed>& st) {
  const Character& c = *in->ch->character;
  ArmSolver& s = in->arms[0];
  if (action == Action::kCarry || action == Action::kCarrySteady) {
    for (size_t i = 0; i < in->arms.size() && i < st.size(); ++i) {
      if (in->arms[i].fingers_shut) GlueToHand(*in, st[i], &in->arms[i]);
    }
  }
  if (action == Action::kCarrySteady) {
    in->R_WO_steady0 = st[0].R_WO;
    in->up0 = UpNow(*in);
    in->R_carry0 = glm::normalize(c.BoneRotation(c.Parent(s.rig->bones.hand)));
  } else if (action == Action::kCarryAsIs) {
    for (ArmSolver& a : in->arms) {
      a.frozen = ReadSlotRotations(c, *a.rig);
      Vec3 p_WW, palm;
      Quat R_WH;
      HandNow(*in, a, &p_WW, &R_WH, &palm);
      a.R_HO = glm::conjugate(R_WH) * st[0].R_WO;
      a.p_HO = glm::conjugate(R_WH) * (st[0].p_WO - p_WW);
    }
  } else if (action == Action::kCarry && in->both) {
    in->R_BO = glm::conjugate(BodyFrame(st[0].axes)) * st[0].R_WO;
  }
  for (ArmSolver& a : in->arms) a.force_solve = true;
  in->action = action;
}

void StepCarry(const Context& ctx, Interaction* in,
               const std::vector<Sensed>& st) {
  if (in->action == Action::kCarry && in->both) {
    StepBoth(ctx, in, st);
    return;
  }
  ArmSolver& s = in->arms[0];
  switch (in->action) {
    case Action::kCarrySteady:
      StepSteady(in, &s);
      break;
    case Action::kCarryAsIs: {
      for (ArmSolver& a : in->arms) {
        SendSlots(in->ch->character, *a.rig, a.frozen, kGroupAll);
      }
      if (!in->places) break;
      Vec3 p_WW, palm;
      Quat R_WH;
      HandNow(*in, s, &p_WW, &R_WH, &palm);
      in->object->SetRotation(glm::normalize(R_WH * s.R_HO));
      in->object->SetPosition(p_WW + R_WH * s.p_HO);
      break;
    }
    default:
      for (ArmSolver& a : in->arms) {
        CloseFingers(&a);
        SendSlots(in->ch->character, *a.rig, a.sent, kGroupFingers);
      }
      if (in->places) PlaceOnHand(in, s, nullptr);
  }
}

void PlaceAtFrameEnd(Interaction* in) {
  if (in->alive && in->places && in->action == Action::kCarry && !in->both) {
    PlaceOnHand(in, in->arms[0], nullptr);
  }
}

}  // namespace objik::ik::internal
