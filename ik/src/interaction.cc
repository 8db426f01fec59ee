// Interactions: grasp, arm solve, GRAB and HOLD (SPEC §2, §7, §8).
#include "interaction.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>

#include "objik/ik/grasp_choice.h"
#include "objik/ik/grip_pose.h"
#include "objik/ik/rotation.h"

namespace objik::ik::internal {
namespace {

bool Finite(const Vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

bool Finite(const Quat& q) {
  return std::isfinite(q.w) && std::isfinite(q.x) && std::isfinite(q.y) &&
         std::isfinite(q.z);
}

// Wrist target for a contact frame (SPEC §4).
Vec3 WristTarget(const ArmRig& rig, const Vec3& p_WC, const Vec3& long_W,
                 const Vec3& back_W) {
  return p_WC - kWristBackFactor * rig.hand_len * long_W +
         kWristOutFactor * rig.hand_thickness * back_W;
}

// Finger slots of `rig` filled with `pose`, others with the rest rotation.
SlotRotations FingerSlots(const ArmOutputRig& rig, const HandPose& pose,
                          const Vec3& long_H, const Vec3& back_H) {
  SlotRotations out(rig.slots.size());
  for (size_t i = 0; i < rig.slots.size(); ++i) out[i] = rig.slots[i].R_P_rest;
  if (rig.hand.fingers.finger_count == 0) return out;
  ApplyGripPoseJob job;
  job.pose = pose;
  job.hand_long_H = long_H;
  job.hand_back_H = back_H;
  job.fingers = rig.hand.fingers;
  const FingerRotations fr = job.Run();
  if (fr.status == IkStatus::kOk) FingerLocalFromGrip(rig, fr, &out);
  return out;
}

// Copies the slots of `groups` from `from` into `to`.
void CopyGroups(const ArmOutputRig& rig, const SlotRotations& from,
                unsigned groups, SlotRotations* to) {
  for (size_t i = 0; i < rig.slots.size(); ++i) {
    if (rig.slots[i].group & groups) (*to)[i] = from[i];
  }
}

// Angle between two unit vectors [rad].
double RotationAngleBetween(const Vec3& a, const Vec3& b) {
  return std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b));
}

// The pull-in via point stays at least this share of the arm's length
// (upper + forearm) in front of the shoulder: a wrist drawn in right in
// front of the shoulder folds the elbow back behind the trunk, and the
// forearm rising from the hanging pose then sweeps across the hip
// (self-contact in the demo scenarios; SPEC §7 "pulled toward the body").
constexpr double kMinViaAheadFraction = 0.1;

// The via point moved forward until it keeps that distance ahead.
Vec3 KeepViaAhead(const Vec3& via, const Vec3& p_WS, const Vec3& forward,
                  double arm_len) {
  const double ahead = glm::dot(via - p_WS, forward);
  const double min_ahead = kMinViaAheadFraction * arm_len;
  return ahead >= min_ahead ? via : via + (min_ahead - ahead) * forward;
}

// Iterations of SolveForPalm's fixed point on the wrist target.
constexpr int kPalmTargetIterations = 4;

// The arm solution that puts the palm at p_palm with the hand turned by
// R_FH relative to the forearm (the rough hand of the reach's early
// phases): the wrist target follows the forearm found. `fallback` is used
// when the IK refuses.
ArmIkResult SolveForPalm(const Context& ctx, const Interaction& in,
                         const Sensed& st, const ArmSolver& s,
                         const Vec3& p_palm, const Quat& R_FH,
                         const ArmIkResult& fallback) {
  const GraspResult& g = s.grasp;
  const Vec3& p_H_palm = s.rig->hand.p_H_palm;
  ArmIkResult ik = fallback;
  for (int i = 0; i < kPalmTargetIterations; ++i) {
    const Vec3 p_WT = p_palm - ik.pose.R_WF * R_FH * p_H_palm;
    const ArmIkResult next =
        SolveArm(ctx, in, st, s, p_WT, g.hand_long_W, g.hand_back_W);
    if (next.status != IkStatus::kOk) return fallback;
    ik = next;
  }
  return ik;
}

}  // namespace

void Log(const Context& ctx, LogLevel level, const std::string& message) {
  if (ctx.log == nullptr || !*ctx.log) return;
  (*ctx.log)(level, std::string("[") + LogLevelName(level) + "] " + message);
}

ContactInfo ContactNow(const Interaction& in, const ArmSolver& s) {
  ContactInfo info;
  info.arm = s.arm;
  const Character& c = *in.ch->character;
  info.p_WW = c.BonePosition(s.rig->bones.hand);
  info.R_WH = glm::normalize(c.BoneRotation(s.rig->bones.hand));
  info.p_W_palm = s.rig->hand.fingers.finger_count == 0
                      ? info.p_WW
                      : PalmPoint(*s.rig, info.p_WW, info.R_WH);
  if (s.grasp.status != IkStatus::kOk) return info;
  info.grip_variant = s.grip_variant;
  Sensed st;
  st.p_WO = in.object->Position();
  st.R_WO = glm::normalize(in.object->Rotation());
  GluedWorld(st, s.glue, &info.p_WC, &info.hand_long_W, &info.hand_back_W);
  info.p_WT = WristTarget(s.rig->bones.rig, info.p_WC, info.hand_long_W,
                          info.hand_back_W);
  info.palm_error_m = glm::length(info.p_W_palm - info.p_WC);
  const ArmRig& a = s.rig->bones.rig;
  info.axis_error_deg =
      std::max(
          RotationAngleBetween(info.R_WH * a.hand_long_H, info.hand_long_W),
          RotationAngleBetween(info.R_WH * a.hand_back_H, info.hand_back_W)) *
      180 / M_PI;
  return info;
}

bool Sense(const Interaction& in, const ArmSolver& s, Sensed* out,
           std::string* why) {
  const Character& c = *in.ch->character;
  const ArmBones& b = s.rig->bones;
  out->p_WO = in.object->Position();
  out->R_WO = in.object->Rotation();
  out->p_WS = c.BonePosition(b.upper_arm);
  out->R_WA = c.BoneRotation(in.ch->skeleton.arms_bone);
  out->R_W_parent = c.BoneRotation(c.Parent(b.upper_arm));
  if (!Finite(out->p_WO) || !Finite(out->R_WO)) {
    *why = "object '" + in.object->Name() + "' has a non-finite pose";
    return false;
  }
  if (!Finite(out->p_WS) || !Finite(out->R_WA) || !Finite(out->R_W_parent)) {
    *why = "character has a non-finite shoulder or body pose";
    return false;
  }
  out->axes = CurrentBodyAxes(in.ch->skeleton, c);
  out->R_WO = glm::normalize(out->R_WO);
  return true;
}

namespace {

// A held target where no swivel fitted has its swivels searched on every
// this many solves (in between, the rule's and the hint's bracket only: a
// fitting stretch that appears is taken up to 7 solves late, 14 ms at
// 500 Hz).
constexpr int kMissedSearchEvery = 8;

// The arm IK job of one arm for the current pose (target and hand axes
// left to the caller).
ArmIkJob ArmJob(const Context& ctx, const Interaction& in, const Sensed& st,
                const ArmSolver& s) {
  const Character& c = *in.ch->character;
  const ArmBones& b = s.rig->bones;
  ArmIkJob job;
  job.arm = s.arm;
  job.axes = st.axes;
  job.p_WS = st.p_WS;
  job.rig = b.rig;
  job.method = ctx.method;
  job.start = {c.BoneRotation(b.upper_arm), c.BoneRotation(b.forearm),
               c.BoneRotation(b.hand)};
  return job;
}

// Angle [deg] by which a re-solved grip's hand axis may leave the glued one
// (in the object frame) before it counts as a jump to another face or side:
// far beyond what one frame of a tracked object turns the grip.
constexpr double kGripJumpDeg = 30;

// Whether the grip `g` of the object at R_WO left the glued hand axes.
bool Jumped(const GraspResult& g, const Quat& R_WO, const Glue& glue) {
  const Quat R_OW = glm::conjugate(R_WO);
  const double cos = std::cos(kGripJumpDeg * M_PI / 180);
  return glm::dot(R_OW * g.hand_long_W, glue.long_O) < cos ||
         glm::dot(R_OW * g.hand_back_W, glue.back_O) < cos;
}

}  // namespace

bool SolveGrasp(const Interaction& in, const Sensed& st, ArmSolver* s) {
  const ArmRig& rig = s->rig->bones.rig;
  GraspJob job;
  job.primitive = in.object->Primitives()[s->primitive];
  job.p_WO = st.p_WO;
  job.R_WO = st.R_WO;
  job.arm = s->arm;
  job.axes = st.axes;
  job.p_WS = st.p_WS;
  job.upper_len = rig.upper_len;
  job.hand_len = rig.hand_len;
  job.hand_thickness = rig.hand_thickness;
  job.direction = s->direction;
  if (s->grip_variant < 0) {
    // choose among the alternative grips the one the arm can take
    GripChoiceJob choice;
    choice.grasp = job;
    choice.arm = ArmJob(Context(), in, st, *s);
    if (s->rig->use_wrist_hinges) choice.output = s->rig;
    choice.R_W_parent = st.R_W_parent;
    const GripChoiceResult chosen = choice.Run();
    if (chosen.status != IkStatus::kOk) return false;
    s->grip_variant = chosen.variant;
    s->grasp = chosen.grasp;
    return true;
  }
  job.variant = s->grip_variant;
  if (job.variant >= GraspVariantCount(job)) {
    s->grip_variant = s->fixed_variant = -1;  // out of range: choose
    return SolveGrasp(in, st, s);
  }
  if (s->has_grip_ref) {
    job.variant = s->grip_variant =
        NearestGraspVariant(job, s->ref_long_O, s->ref_back_O);
  }
  GraspResult g = job.Run();
  if (g.status != IkStatus::kOk) return false;
  if (s->glued && !s->has_grip_ref && Jumped(g, st.R_WO, s->glue)) {
    // the object has turned so that the rules' choices swapped (another
    // face nearer the shoulder, the fingers' away side): stay on the face
    // and side gripped so far
    job.variant = s->grip_variant =
        NearestGraspVariant(job, s->glue.long_O, s->glue.back_O);
    g = job.Run();
    if (g.status != IkStatus::kOk) return false;
  }
  s->grasp = g;
  return true;
}

SwivelOptions SwivelHint(const ArmSolver& s) {
  SwivelOptions options;
  options.hint_deg = s.swivel_hint_deg;
  options.hint_step_deg = s.swivel_step_deg;
  return options;
}

void KeepSwivel(double swivel_deg, ArmSolver* s) {
  s->swivel_step_deg = swivel_deg - s->swivel_hint_deg;  // NaN for a new one
  s->swivel_hint_deg = swivel_deg;
}

ArmIkResult SolveArm(const Context& ctx, const Interaction& in,
                     const Sensed& st, const ArmSolver& s, const Vec3& p_WT,
                     const Vec3& long_W, const Vec3& back_W,
                     const SwivelOptions& options, double* excess_deg) {
  ArmIkJob job = ArmJob(ctx, in, st, s);
  job.p_WT = p_WT;
  job.hand_long_W = long_W;
  job.hand_back_W = back_W;
  if (excess_deg != nullptr) *excess_deg = 0;
  if (ctx.method != IkMethod::kAnalytic) return job.Run();
  // the analytic swivel moved to where the arm's joints take the pose
  ArmSwivelJob swivel;
  swivel.arm = job;
  if (s.rig->use_wrist_hinges) swivel.output = s.rig;
  swivel.R_W_parent = st.R_W_parent;
  swivel.hint_deg = options.hint_deg;
  swivel.hint_step_deg = options.hint_step_deg;
  swivel.max_step_deg = options.max_step_deg;
  swivel.search = options.search;
  const ArmSwivelResult r = swivel.Run();
  if (excess_deg != nullptr) *excess_deg = r.excess_deg;
  return r.ik;
}

void PlanFingers(ArmSolver* s) {
  const ArmRig& a = s->rig->bones.rig;
  GripPoseJob job;
  job.type = s->grasp.pose;
  job.size_m = s->grasp.size_m;
  const GripPoseResult grip = job.Run();
  if (grip.status != IkStatus::kOk) return;
  s->closed = FingerSlots(*s->rig, grip.closed, a.hand_long_H, a.hand_back_H);
  s->open = FingerSlots(*s->rig, grip.open, a.hand_long_H, a.hand_back_H);
}

void GlueGrasp(const Sensed& st, ArmSolver* s) {
  const Quat R_OW = glm::conjugate(st.R_WO);
  s->glue.p_OC = R_OW * (s->grasp.p_WC - st.p_WO);
  s->glue.long_O = R_OW * s->grasp.hand_long_W;
  s->glue.back_O = R_OW * s->grasp.hand_back_W;
}

void GluedWorld(const Sensed& st, const Glue& g, Vec3* p_WC, Vec3* long_W,
                Vec3* back_W) {
  *p_WC = st.p_WO + st.R_WO * g.p_OC;
  *long_W = glm::normalize(st.R_WO * g.long_O);
  const Vec3 b = st.R_WO * g.back_O;
  *back_W = glm::normalize(b - glm::dot(b, *long_W) * *long_W);
}

double ChangeMeasure(const Sensed& a, const Sensed& b) {
  return glm::length(a.p_WO - b.p_WO) + glm::length(a.p_WS - b.p_WS) +
         kRotationToMeters *
             (RotationAngle(a.R_WO, b.R_WO) + RotationAngle(a.R_WA, b.R_WA));
}

namespace {

// The key poses of a GRAB toward the final solution `fin` (SPEC §7).
ReachKeys GrabKeys(const Context& ctx, const Interaction& in, const Sensed& st,
                   const ArmSolver& s, const ArmIkResult& fin) {
  const GraspResult& g = s.grasp;
  const ArmOutputRig& rig = *s.rig;
  const ArmRig& a = rig.bones.rig;
  const double twist = fin.wrist_twist_deg;
  // the hand relative to the forearm, roughly aligned (twist only): turned
  // with the twist bones by the final pose's twist (about their axis when
  // the wrist's hinges are known), so the last phase bends the other wrist
  // angles only (SPEC §7)
  const double twist_rad = OutputTwistDeg(rig, fin.pose, twist) * M_PI / 180;
  const Quat R_FH_rough =
      rig.wrist.ok && rig.use_wrist_hinges
          ? glm::angleAxis(twist_rad, rig.twist_axis_F.back()) * a.R_FH_rest
          : a.R_FH_rest * glm::angleAxis(twist_rad, a.hand_long_H);
  // the via point pulls the wrist toward the body (SPEC §7); the final
  // approach is planned for the palm with the hand still roughly aligned,
  // so the wrist bend of the last phase does not swing the palm about
  const Vec3 palm_fin = PalmPoint(rig, fin.p_WW, fin.pose.R_WH);
  const double arm_len = a.upper_len + a.fore_len;
  const Vec3 via = KeepViaAhead(
      PullInPoint(s.p_start_wrist, g.p_WT, st.p_WS, arm_len, st.axes.up),
      st.p_WS, st.axes.forward, arm_len);
  const Vec3 pre = ApproachPoint(s.p_start_palm, palm_fin, g.hand_long_W);
  ArmIkResult ik_via =
      SolveArm(ctx, in, st, s, via, g.hand_long_W, g.hand_back_W);
  if (ik_via.status != IkStatus::kOk) ik_via = fin;
  const ArmIkResult ik_pre = SolveForPalm(ctx, in, st, s, pre, R_FH_rough, fin);
  ReachKeys keys;
  ArmLocalFromWorld(rig, ik_via.pose, twist, st.R_W_parent, &keys.pull_in);
  ArmLocalFromWorld(rig, ik_pre.pose, twist, st.R_W_parent, &keys.extend);
  ArmLocalFromWorld(rig, fin.pose, twist, st.R_W_parent, &keys.final_pose);
  ArmPose rough = fin.pose;
  rough.R_WH = fin.pose.R_WF * R_FH_rough;
  ArmLocalFromWorld(rig, rough, twist, st.R_W_parent, &keys.hand_rough);
  keys.open = s.open.empty() ? keys.final_pose : s.open;
  keys.closed = s.closed.empty() ? keys.final_pose : s.closed;
  keys.close = s.reached;
  return keys;
}

}  // namespace

bool PlanGrab(const Context& ctx, Interaction* in, const Sensed& st,
              ArmSolver* s, bool start) {
  if (start) {
    // a new GRAB chooses its grip anew, unless NewInteraction fixed it
    s->grip_variant = s->fixed_variant;
    s->swivel_hint_deg = std::nan("");
    s->swivel_step_deg = std::nan("");
    s->swivel_misses = 0;
    s->glued = false;
  }
  if (!SolveGrasp(*in, st, s)) {
    in->last_error = "grasp of primitive " + std::to_string(s->primitive) +
                     " failed (primitive at the shoulder or bad input)";
    return false;
  }
  PlanFingers(s);
  if (s->grasp.pose == GripPoseType::kButton) AimFingertip(ctx, *in, st, s);
  GlueGrasp(st, s);
  s->glued = true;
  const GraspResult& g = s->grasp;
  const ArmIkResult fin = SolveArm(ctx, *in, st, *s, g.p_WT, g.hand_long_W,
                                   g.hand_back_W, SwivelHint(*s));
  if (fin.status != IkStatus::kOk) {
    in->last_error = "arm IK refused its input";
    return false;
  }
  s->reached = fin.reached;
  KeepSwivel(fin.swivel_deg, s);
  const Character& c = *in->ch->character;
  const ArmOutputRig& rig = *s->rig;
  if (start) {
    s->p_start_wrist = c.BonePosition(rig.bones.hand);
    s->p_start_palm =
        PalmPoint(rig, s->p_start_wrist, c.BoneRotation(rig.bones.hand));
  }
  const ReachKeys keys = GrabKeys(ctx, *in, st, *s, fin);
  if (start) {
    // time the records along the palm's actual path (one speed bell)
    s->sent = ReadSlotRotations(c, rig);
    s->motion.StartAlongPalmPath(rig, s->sent, keys, in->duration, st.p_WS,
                                 st.R_W_parent);
  } else {
    s->motion.Retarget(keys, in->t);
  }
  s->snap = st;
  s->moved_in_pull = false;
  s->counter = 0;
  ++in->recomputes;
  return true;
}

bool StepGrab(const Context& ctx, Interaction* in, ArmSolver* s,
              const Sensed& st) {
  const ReachPhase phase = s->motion.PhaseAt(in->t);
  if (phase == ReachPhase::kDone && in->t >= in->duration && !s->reached) {
    // out of reach after the motion: keep tracking like HOLD, fingers open
    StepHold(ctx, in, s, st, false);
    return s->fingers_shut && s->finger_t0 < 0;
  }
  const double m = ChangeMeasure(s->snap, st);
  bool recompute = false;
  if (ctx.policy == RecomputePolicy::kEveryFrame) {
    recompute = true;
  } else if (phase == ReachPhase::kPullIn) {
    if (m > kAnyChange_m) s->moved_in_pull = true;  // solved after phase 1
  } else if (phase == ReachPhase::kExtend) {
    if (s->moved_in_pull || m > kRecomputeThreshold_m) {
      recompute = true;
    } else if (m > kAnyChange_m && ++s->counter >= kRecomputeFrames) {
      recompute = true;
    }
  } else {
    recompute = m > kAnyChange_m;
  }
  if (recompute && !PlanGrab(ctx, in, st, s, false)) {
    Log(ctx, LogLevel::kWarning, in->last_error);
  }
  s->sent = s->motion.Evaluate(in->t);
  SendSlots(in->ch->character, *s->rig, s->sent, kGroupAll);
  if (in->t < in->duration) return false;
  s->fingers_shut = s->reached;
  s->finger_t0 = -1;
  return s->reached;
}

void StepHold(const Context& ctx, Interaction* in, ArmSolver* s,
              const Sensed& st, bool force) {
  const bool every = ctx.policy == RecomputePolicy::kEveryFrame;
  if (force || every || s->force_solve ||
      ChangeMeasure(s->snap, st) > kAnyChange_m) {
    s->force_solve = false;
    Vec3 p_WC, long_W, back_W;
    GluedWorld(st, s->glue, &p_WC, &long_W, &back_W);
    const ArmRig& a = s->rig->bones.rig;
    const Vec3 p_WT = WristTarget(a, p_WC, long_W, back_W);
    // where nothing fitted, the swivels are searched every few solves only
    SwivelOptions held = SwivelHint(*s);
    held.max_step_deg = kHeldSwivelStepDeg;
    held.search = s->swivel_misses % kMissedSearchEvery == 0;
    double excess_deg = 0;
    const ArmIkResult ik =
        SolveArm(ctx, *in, st, *s, p_WT, long_W, back_W, held, &excess_deg);
    s->swivel_misses = excess_deg > 0 ? s->swivel_misses + 1 : 0;
    if (ik.status == IkStatus::kOk) {
      SlotRotations R = s->sent;
      ArmLocalFromWorld(*s->rig, ik.pose, ik.wrist_twist_deg, st.R_W_parent,
                        &R);
      CopyGroups(*s->rig, R, kGroupArm | kGroupTwist | kGroupHand, &s->sent);
      s->reached = ik.reached;
      KeepSwivel(ik.swivel_deg, s);
      s->snap = st;
      ++in->recomputes;
    } else {
      in->last_error = "arm IK refused its input while holding";
      Log(ctx, LogLevel::kWarning, in->last_error);
    }
  }
  // fingers open when the object is out of reach, close when back (SPEC §2)
  if (s->reached != s->fingers_shut && !s->closed.empty()) {
    s->finger_from = s->sent;
    s->finger_to = s->reached ? s->closed : s->open;
    s->finger_t0 = in->t;
    s->fingers_shut = s->reached;
  }
  if (s->finger_t0 >= 0) {
    const double u = MinimumJerk((in->t - s->finger_t0) / kFingerChange_s);
    for (size_t i = 0; i < s->sent.size(); ++i) {
      if (s->rig->slots[i].group != kGroupFingers) continue;
      s->sent[i] = glm::slerp(s->finger_from[i], s->finger_to[i], u);
    }
    if (u >= 1) s->finger_t0 = -1;
  }
  SendSlots(in->ch->character, *s->rig, s->sent, kGroupAll);
}

}  // namespace objik::ik::internal
