// The catcher (catcher.h).
#include "catcher.h"

#include <algorithm>
#include <cmath>
#include <glm/gtc/quaternion.hpp>

#include "objik/ik/catch_grip.h"
#include "objik/sim/errors.h"

namespace objik::exp {
namespace {

// The catcher's refusal for a plan failing at `failure`.
CatchRefusal RefusalOf(ik::InterceptFailure failure) {
  switch (failure) {
    case ik::InterceptFailure::kTime:
      return CatchRefusal::kTime;
    case ik::InterceptFailure::kReach:
      return CatchRefusal::kReach;
    case ik::InterceptFailure::kGrip:
      return CatchRefusal::kGrip;
    case ik::InterceptFailure::kApproach:
      return CatchRefusal::kApproach;
    case ik::InterceptFailure::kNone:
      break;
  }
  return CatchRefusal::kUnseen;  // a catch: not a refusal
}

// Peak acceleration of a smoothstep over a distance d in a time T, in
// units of d / T² (s'' = 6 − 12 u peaks at u = 0).
constexpr double kSmoothstepAccelFactor = 6;

}  // namespace

const char* CatchPhaseName(CatchPhase phase) {
  switch (phase) {
    case CatchPhase::kIdle:
      return "idle";
    case CatchPhase::kWatching:
      return "watching";
    case CatchPhase::kReaching:
      return "reaching";
    case CatchPhase::kClosed:
      return "closed";
    case CatchPhase::kHolding:
      return "holding";
    case CatchPhase::kMissed:
      return "missed";
    case CatchPhase::kRefused:
      return "refused";
  }
  return "?";
}

const char* CatchRefusalName(CatchRefusal refusal) {
  switch (refusal) {
    case CatchRefusal::kUnseen:
      return "unseen";
    case CatchRefusal::kTime:
      return "time";
    case CatchRefusal::kReach:
      return "reach";
    case CatchRefusal::kGrip:
      return "grip";
    case CatchRefusal::kApproach:
      return "approach";
    case CatchRefusal::kUncertain:
      return "uncertain";
    case CatchRefusal::kNone:
      return "none";
  }
  return "?";
}

ik::WristRange WristRangeOf(const sim::Scene& scene,
                            const std::string& prefix) {
  const mjModel* m = scene.model();
  ik::WristRange w;
  const auto range = [m](const std::string& name, double* lo, double* hi) {
    const int j = mj_name2id(m, mjOBJ_JOINT, name.c_str());
    if (j < 0 || !m->jnt_limited[j]) return false;
    *lo = m->jnt_range[2 * j] * 180 / M_PI;
    *hi = m->jnt_range[2 * j + 1] * 180 / M_PI;
    return true;
  };
  double lo = 0, hi = 0;
  // extension is negative flexion
  if (range(prefix + "wrist_flex", &lo, &hi)) {
    w.ext_min_deg = -hi;
    w.ext_max_deg = -lo;
  }
  if (range(prefix + "wrist_dev", &lo, &hi)) {
    w.ulnar_min_deg = lo;
    w.ulnar_max_deg = hi;
  }
  if (range(prefix + "forearm_twist", &lo, &hi)) {
    w.twist_max_deg = std::min(-lo, hi);
  }
  return w;
}

Catcher::Catcher(sim::World* world, ik::Framework* framework,
                 const CatcherOptions& options)
    : world_(world), framework_(framework), options_(options) {
  if (world_->characters().empty()) {
    throw sim::SceneError("scene '" + world_->scene().path() +
                          "': the catcher needs a character");
  }
  character_ = world_->characters()[0].get();
  ik::IdentifyOptions identify;
  identify.hand_thickness = world_->scene().Numeric("objik_hand_thickness", 0);
  skeleton_ = ik::IdentifySkeleton(*character_, identify);
  if (!skeleton_.ok) {
    throw sim::SceneError(
        "scene '" + world_->scene().path() +
        "': catcher skeleton not identified: " + skeleton_.reason);
  }
  for (ik::Arm arm : {ik::Arm::kRight, ik::Arm::kLeft}) {
    rigs_[ik::ArmIndex(arm)] =
        ik::BuildArmOutputRig(*character_, skeleton_, arm);
    checked_[ik::ArmIndex(arm)] = ik::NarrowedHinges(
        rigs_[ik::ArmIndex(arm)], options_.intercept.wrist_margin_deg);
  }
  envelope_ = sim::ShoulderEnvelope(world_->scene());
  wrist_[0] = WristRangeOf(world_->scene(), "r_");
  wrist_[1] = WristRangeOf(world_->scene(), "l_");
  log_.reserve(1024);
}

void Catcher::BeginThrow(sim::MujocoObject* object, double t_release) {
  object_ = object;
  t_release_ = t_release;
  observer_ = std::make_unique<sim::ObjectObserver>(
      &world_->scene(), object->Name(), options_.observer);
  proxy_ = std::make_unique<ProxyObject>(object->Name() + "_proxy",
                                         object->Primitives());
  window_.Clear();
  log_.clear();
  fit_options_ = {};
  fit_options_.model.dt = world_->scene().timestep();
  fit_options_.fit_drag = options_.fit_drag;
  fit_options_.inertia = sim::InertiaOf(world_->scene(), object->body());
  // ω from the last two samples (ω changes along a tumbling flight)
  const double period = options_.observer.rate_hz > 0
                            ? 1.0 / options_.observer.rate_hz
                            : world_->scene().timestep();
  fit_options_.spin_window_s = 2.5 * period;
  fit_ = {};
  phase_ = CatchPhase::kWatching;
  plan_ = {};
  commit_t_ = -1;
  last_decision_t_ = -1e9;
  proxy_id_ = carry_id_ = -1;
  aborted_ = false;
  refusal_ = CatchRefusal::kUnseen;
}

ik::Vec3 Catcher::Palm(int arm) const {
  const ik::ArmOutputRig& rig = rigs_[arm];
  return ik::PalmPoint(rig, character_->BonePosition(rig.bones.hand),
                       character_->BoneRotation(rig.bones.hand));
}

ik::InterceptJob Catcher::Job(double t_now) const {
  ik::InterceptJob job;
  job.fit = &fit_;
  job.primitives = &object_->Primitives();
  job.t_now = t_now;
  job.options = options_.intercept;
  const ik::BodyAxes axes = ik::CurrentBodyAxes(skeleton_, *character_);
  for (int i = 0; i < 2; ++i) {
    const ik::ArmOutputRig& rig = rigs_[i];
    ik::InterceptArm& a = job.arms[i];
    a.arm = i == 0 ? ik::Arm::kRight : ik::Arm::kLeft;
    a.reach = envelope_.arms[i];
    a.p_WS = character_->BonePosition(rig.bones.upper_arm);
    a.p_W_palm = Palm(i);
    a.axes = axes;
    a.upper_len = rig.bones.rig.upper_len;
    a.hand_len = rig.bones.rig.hand_len;
    a.hand_thickness = rig.bones.rig.hand_thickness;
    a.rig = rig.bones.rig;
    a.wrist = wrist_[i];
    if (rig.use_wrist_hinges && rig.wrist.ok) {
      a.output = &checked_[i];
      a.R_W_parent =
          character_->BoneRotation(character_->Parent(rig.bones.upper_arm));
    }
  }
  return job;
}

void Catcher::BeforeIk(double t) {
  if (phase_ == CatchPhase::kIdle || observer_ == nullptr) return;
  const int arrived = observer_->Update(&window_);
  // the window is a ring: copy what arrived into the log
  for (int i = std::max(0, window_.size() - arrived); i < window_.size(); ++i) {
    log_.push_back(window_[i]);
  }
  // once the hand has closed, what is observed is the object in the hand,
  // not its flight: the prediction the hand follows is kept as it was
  const bool flying =
      phase_ != CatchPhase::kClosed && phase_ != CatchPhase::kHolding;
  if (flying && arrived > 0 && window_.size() >= options_.min_observations) {
    fit_ = ik::Fit(window_, fit_options_);
  }
  const bool due = t - last_decision_t_ >= options_.decide_every_s - 1e-9;
  const bool reacted = t >= t_release_ + options_.reaction_s - 1e-9;
  if (phase_ == CatchPhase::kWatching && fit_.ok() && due && reacted) {
    Decide(t);
  }
  if (phase_ == CatchPhase::kReaching && fit_.ok() && due) Recheck(t);
  if (phase_ == CatchPhase::kWatching && t - t_release_ > options_.give_up_s) {
    phase_ = CatchPhase::kRefused;
  }
  if (phase_ == CatchPhase::kReaching || phase_ == CatchPhase::kHolding) {
    MoveProxy(t);
  }
}

void Catcher::Decide(double t) {
  last_decision_t_ = t;
  const ik::ObservationWindow& w = window_;
  if (w.newest().t - w[0].t < options_.min_span_s - 1e-9) return;
  const ik::InterceptJob job = Job(t);
  ik::InterceptPlan plan = job.Run();
  if (!plan.ok()) {
    Refused(RefusalOf(plan.failure));
    return;
  }
  // the plan must hold with the prediction's uncertainty too
  const double sigma =
      fit_.PositionStdDev(plan.schedule.t_catch, options_.sigma_m);
  if (plan.margin_m < options_.confidence_sigmas * sigma) {
    Refused(CatchRefusal::kUncertain);
    return;
  }
  // wait (and watch) while the GRAB can still start later
  if (plan.time_slack_s > options_.decide_every_s) return;
  plan_ = plan;
  commit_t_ = t;
  plan_.grab_s = plan.schedule.t_catch - t;
  MoveProxy(t);
  // the framework advances a new interaction by dt in this frame's Update:
  // one step more makes the fingers close at the catch time
  const double dt = world_->scene().timestep();
  const ik::Arm arm = job.arms[plan.arm].arm;
  proxy_id_ = framework_->NewInteraction(
      character_, proxy_.get(), plan_.grab_s + dt, arm, ik::Action::kGrab,
      plan.primitive, plan.direction, -1, plan.variant);
  phase_ = proxy_id_ >= 0 ? CatchPhase::kReaching : CatchPhase::kRefused;
  if (proxy_id_ >= 0) refusal_ = CatchRefusal::kNone;
  KeepPlannedFace();
}

bool Catcher::GripTurnsWithObject() const {
  // a cylinder's grip turns about its axis with the shoulder, not with the
  // object, and a sphere's catch grip faces the flight
  const ik::PrimitiveType type = object_->Primitives()[plan_.primitive].type;
  return type == ik::PrimitiveType::kBox || type == ik::PrimitiveType::kEdge;
}

ik::Quat Catcher::CatchRotation() const {
  return glm::normalize(fit_.Predict(plan_.schedule.t_catch).q_WO);
}

void Catcher::KeepPlannedFace() {
  // a box's alternatives are named from the shoulder, and a tumbling box
  // swaps them on its way: the GRAB keeps the face and side checked at the
  // catch (an edge has one alternative: it keeps it)
  if (proxy_id_ < 0 || !GripTurnsWithObject()) return;
  const ik::Quat R_OW = glm::conjugate(CatchRotation());
  framework_->SetGripReference(proxy_id_,
                               glm::normalize(R_OW * plan_.hand_long_W),
                               glm::normalize(R_OW * plan_.hand_back_W));
}

void Catcher::Refused(CatchRefusal why) { refusal_ = std::max(refusal_, why); }

void Catcher::Recheck(double t) {
  last_decision_t_ = t;
  if (t >= plan_.schedule.t_arm) return;  // the hand is committed now
  const ik::InterceptJob job = Job(commit_t_);
  const ik::InterceptPlan now = job.Evaluate(plan_.arm, plan_.schedule.t_catch);
  if (now.margin_m < -options_.abort_margin_m) {
    framework_->TerminateInteraction(proxy_id_);
    aborted_ = true;
    phase_ = CatchPhase::kMissed;
  }
}

ik::Vec3 Catcher::DrawIn(double t, const ik::Vec3& p_WO) const {
  const ik::CatchSchedule& c = plan_.schedule;
  if (t <= c.t_stop || !(options_.draw_in_s > 0)) return ik::Vec3(0.0);
  const ik::Sphere& reach = envelope_.arms[plan_.arm];
  const ik::Vec3 out = p_WO - reach.centre_W;
  const double dist = glm::length(out);
  const double goal = options_.draw_in_share * reach.radius;
  if (dist <= goal) return ik::Vec3(0.0);
  // smoothstep from the ride-down's end to the drawn-in point
  const double u = std::min(1.0, (t - c.t_stop) / options_.draw_in_s);
  const double s = u * u * (3 - 2 * u);
  return -s * (dist - goal) * (out / dist);
}

ik::Vec3 Catcher::Lateral(double t, double sigma) const {
  const ik::CatchSchedule& c = plan_.schedule;
  if (t >= c.t_catch) return ik::Vec3(0.0);
  // the open hand's clearance shrinks to 0 (smoothstep) once the hand
  // moves with the object, over the match window, or longer where its
  // acceleration bound needs it (a smoothstep over d in T peaks at
  // 6 d / T²); a palm turned away from the flight (approach cos < 0) also
  // stays clear of the path's part the object still has to cover, σ − t
  const double span =
      std::max(c.t_catch - c.match(),
               std::sqrt(kSmoothstepAccelFactor * options_.lateral_m /
                         options_.lateral_accel_mps2));
  const double t0 = c.t_catch - span;
  const double u = span > 0 ? std::clamp((t - t0) / span, 0.0, 1.0) : 1;
  const double speed = glm::length(plan_.v_WO_catch);
  const double ahead =
      std::max(0.0, -plan_.approach_cos) * speed * std::max(0.0, sigma - t);
  const double d = options_.lateral_m * (1 - u * u * (3 - 2 * u)) + ahead;
  return d * plan_.hand_back_W;
}

void Catcher::MoveProxy(double t) {
  const double sigma = plan_.schedule.Sigma(t + options_.lead_s);
  const ik::TrajectoryState s = fit_.Predict(sigma);
  proxy_->SetPosition(s.p_WO + DrawIn(t, s.p_WO) + Lateral(t, sigma));
  proxy_->SetRotation(ProxyRotation(t, s.q_WO));
  // the catch grip keeps facing the flight direction at the catch
  if (plan_.direction != 0) {
    proxy_->SetPrimitive(plan_.primitive,
                         ik::CatchGripOf(object_->Primitives()[plan_.primitive],
                                         proxy_->Rotation(), plan_.back_W)
                             .primitive);
  }
}

ik::Quat Catcher::ProxyRotation(double t, const ik::Quat& q_WO) const {
  const ik::Quat R_WO = glm::normalize(q_WO);
  const ik::CatchSchedule& c = plan_.schedule;
  if (!GripTurnsWithObject() || t >= c.t_catch) return R_WO;
  ik::Quat R_catch = CatchRotation();
  if (glm::dot(R_catch, R_WO) < 0) R_catch = -R_catch;  // the shorter way
  const double t0 = c.match() - options_.turn_share * (c.match() - c.t_arm);
  const double span = c.t_catch - t0;
  const double u = span > 0 ? std::clamp((t - t0) / span, 0.0, 1.0) : 1;
  return glm::normalize(glm::slerp(R_catch, R_WO, u * u * (3 - 2 * u)));
}

void Catcher::AfterIk(double t) {
  (void)t;
  if (phase_ == CatchPhase::kReaching && framework_->HasGrabbed(proxy_id_)) {
    phase_ = CatchPhase::kClosed;
  }
}

int Catcher::CarryDirection() const {
  // a cylinder keeps the caught thumb direction; the sphere's catch normal
  // is the proxy's own (the carried ball keeps its orientation: 0)
  const ik::Primitive& p = object_->Primitives()[plan_.primitive];
  return p.type == ik::PrimitiveType::kCylinder ? plan_.direction : 0;
}

void Catcher::TakeOver() {
  if (phase_ != CatchPhase::kClosed) return;
  const ik::Arm arm = plan_.arm == 0 ? ik::Arm::kRight : ik::Arm::kLeft;
  // the grip the GRAB closed with (it may have moved to another alternative
  // to stay on its face as the object turned)
  const ik::InteractionInfo grab = framework_->Info(proxy_id_);
  const int variant =
      grab.contacts.empty() ? plan_.variant : grab.contacts[0].grip_variant;
  carry_id_ = framework_->NewInteraction(character_, object_, 0.0, arm,
                                         ik::Action::kCarry, plan_.primitive,
                                         CarryDirection(), -1, variant);
  phase_ = carry_id_ >= 0 ? CatchPhase::kHolding : CatchPhase::kMissed;
}

void Catcher::LetGo() {
  if (phase_ != CatchPhase::kClosed) return;
  framework_->TerminateInteraction(proxy_id_);
  phase_ = CatchPhase::kMissed;
}

void Catcher::EndThrow() {
  if (carry_id_ >= 0) framework_->TerminateInteraction(carry_id_);
  if (proxy_id_ >= 0) framework_->TerminateInteraction(proxy_id_);
  phase_ = CatchPhase::kIdle;
  observer_.reset();
}

}  // namespace objik::exp
