// One throw of `objik run catch` (catch_trial.h).
#include "catch_trial.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <vector>

#include "objik/sim/mj_math.h"

namespace objik::exp {

// What the judge keeps between frames of one throw.
struct CatchTrials::Judge {
  ik::Vec3 palm_prev{NAN};  // palm at the previous frame
  ik::Vec3 palm{NAN};       // palm now
  double dt = 0.002;
  double t_caught = -1;
  bool hold_failed = false;
  double hold_err_max_m = 0;
  double t_touch = NAN;   // first contact of the object with the character
  double t_closed = NAN;  // the closing
  std::vector<int> arm_motors;  // the catching arm's (once it reaches)
  int saturated_steps = 0;      // steps with one of them at its limit
};

namespace {

// A control this close to an end of its range (share of the range) is at
// its limit (TrackTarget clamps to the range).
constexpr double kAtLimit = 1e-6;

// World linear velocity of a free body's origin and its angular velocity.
void FreeVelocity(const sim::Scene& scene, int body, ik::Vec3* v_W,
                  ik::Vec3* w_W) {
  const mjModel* m = scene.model();
  const mjData* d = scene.data();
  const int dof = m->jnt_dofadr[m->body_jntadr[body]];
  *v_W = ik::Vec3(d->qvel[dof], d->qvel[dof + 1], d->qvel[dof + 2]);
  const ik::Quat q = sim::ToQuat(d->xquat + 4 * body);
  *w_W = q * ik::Vec3(d->qvel[dof + 3], d->qvel[dof + 4], d->qvel[dof + 5]);
}

// The first character body (of character 0) in contact with `body`, or -1.
int TouchingCharacterBody(sim::World& world, int body) {
  const mjModel* m = world.scene().model();
  const mjData* d = world.scene().data();
  const sim::MujocoCharacter& c = *world.characters()[0];
  for (int i = 0; i < d->ncon; ++i) {
    const int b1 = m->geom_bodyid[d->contact[i].geom1];
    const int b2 = m->geom_bodyid[d->contact[i].geom2];
    const int other = b1 == body ? b2 : (b2 == body ? b1 : -1);
    if (other >= 0 && c.BoneOfBody(other) != ik::kNoBone) return other;
  }
  return -1;
}

// The throws labelled for this catcher's hand: its corridor limits, its
// reaction time, and its palms at rest (the world's rest pose).
sim::ThrowOptions LabelledFor(sim::World* world, sim::ThrowOptions throws,
                              const CatcherOptions& catcher) {
  world->Reset();
  ik::Framework framework;
  const Catcher probe(world, &framework, catcher);
  throws.limits = catcher.intercept.limits;
  throws.reaction_s = catcher.reaction_s;
  throws.has_palms = true;
  throws.p_W_palm = {probe.Palm(0), probe.Palm(1)};
  return throws;
}

// The motors driving an arm's joints from its upper arm's parent (the
// shoulder girdle) to its hand, fingers excluded.
std::vector<int> ArmMotors(sim::World& world, const ik::ArmOutputRig& rig) {
  const mjModel* m = world.scene().model();
  const sim::MujocoCharacter& c = *world.characters()[0];
  std::vector<int> bodies{c.BodyOf(c.Parent(rig.bones.upper_arm))};
  for (const ik::ArmSlot& slot : rig.slots) {
    if (slot.group != ik::kGroupFingers) bodies.push_back(c.BodyOf(slot.bone));
  }
  std::vector<int> motors;
  for (int a = 0; a < m->nu; ++a) {
    if (m->actuator_trntype[a] != mjTRN_JOINT || !m->actuator_ctrllimited[a]) {
      continue;
    }
    const int body = m->jnt_bodyid[m->actuator_trnid[2 * a]];
    if (std::find(bodies.begin(), bodies.end(), body) != bodies.end()) {
      motors.push_back(a);
    }
  }
  return motors;
}

// Whether one of `motors` is at its control limit.
bool AnySaturated(const sim::Scene& scene, const std::vector<int>& motors) {
  const mjModel* m = scene.model();
  const mjData* d = scene.data();
  for (int a : motors) {
    const double lo = m->actuator_ctrlrange[2 * a];
    const double hi = m->actuator_ctrlrange[2 * a + 1];
    if (d->ctrl[a] <= lo + kAtLimit * (hi - lo) ||
        d->ctrl[a] >= hi - kAtLimit * (hi - lo)) {
      return true;
    }
  }
  return false;
}

}  // namespace

double RelativeSpeedAtContact(const ik::Vec3& v_palm, const ik::Vec3& v_WO,
                              const ik::Vec3& w_W, const ik::Vec3& p_WO,
                              const ik::Vec3& p_WC) {
  return glm::length(v_palm - (v_WO + glm::cross(w_W, p_WC - p_WO)));
}

CatchTrials::CatchTrials(sim::World* world, const sim::ThrowOptions& throws,
                         uint64_t seed, const CatcherOptions& catcher,
                         ik::IkMethod method)
    : world_(world),
      thrower_(&world->scene(), LabelledFor(world, throws, catcher), seed),
      options_(catcher),
      method_(method),
      seed_(seed) {}

CatchTrials::~CatchTrials() { world_->stepper().SetIkUpdate(nullptr); }

void CatchTrials::Close(Judge* judge, double t_release, CatchTrialResult* r) {
  const ik::InteractionInfo info = framework_->Info(catcher_->proxy_id());
  r->closed = true;
  if (info.contacts.empty()) {
    catcher_->LetGo();
    return;
  }
  const ik::ContactInfo& c = info.contacts[0];
  // the contact point in the object frame, from the proxy's grasp
  const ProxyObject& proxy = *catcher_->proxy();
  const ik::Vec3 p_OC =
      glm::conjugate(proxy.Rotation()) * (c.p_WC - proxy.Position());
  const sim::MujocoObject* object = world_->ObjectOfBody(r->thrown.body);
  const ik::Vec3 p_WO = object->Position();
  const ik::Vec3 p_WC = p_WO + object->Rotation() * p_OC;
  ik::Vec3 v_WO, w_W;
  FreeVelocity(world_->scene(), r->thrown.body, &v_WO, &w_W);
  const ik::Vec3 v_palm = (judge->palm - judge->palm_prev) / judge->dt;
  r->palm_err_mm = 1e3 * glm::length(c.p_W_palm - p_WC);
  r->proxy_err_mm = 1e3 * c.palm_error_m;
  r->axis_err_deg = c.axis_error_deg;
  const double t = world_->stepper().time();
  r->deflection_mm =
      1e3 *
      glm::length(p_WO - thrower_.PathOf(r->thrown, t_release).PositionAt(t));
  r->rel_speed_mps = glm::length(v_palm - v_WO);
  r->rel_speed_contact_mps =
      RelativeSpeedAtContact(v_palm, v_WO, w_W, p_WO, p_WC);
  r->caught = r->palm_err_mm <= 1e3 * kCatchTolerance_m &&
              r->rel_speed_contact_mps < kMaxRelativeSpeed_mps;
  if (r->caught) {
    catcher_->TakeOver();
    judge->t_caught = world_->stepper().time();
    r->caught = catcher_->phase() == CatchPhase::kHolding;
  } else {
    catcher_->LetGo();
  }
}

void CatchTrials::Hold(Judge* judge, CatchTrialResult* r) {
  const ik::InteractionInfo carry = framework_->Info(catcher_->carry_id());
  const ik::InteractionInfo proxy = framework_->Info(catcher_->proxy_id());
  const double err =
      carry.contacts.empty() ? INFINITY : carry.contacts[0].palm_error_m;
  judge->hold_err_max_m = std::max(judge->hold_err_max_m, err);
  // held: the carry keeps the object in the closed hand (its contact
  // within the catch tolerance of the palm). The proxy's HOLD only moves
  // the arm; when it cannot reach its target the hand stays stretched
  // toward it and the carry's fingers keep the grip (recorded apart)
  const bool ok =
      carry.alive && carry.places_object && err <= kCatchTolerance_m;
  if (!ok) judge->hold_failed = true;
  if (!(proxy.alive && proxy.reached)) r->hold_arm_reached = false;
}

ik::Vec3 CatchTrials::FreeFlightAt(const CatchTrialResult& r, double t_release,
                                   double t, double t_touch) const {
  const mjModel* m = world_->scene().model();
  if (!(m->opt.density > 0) && !(m->opt.viscosity > 0)) {
    return thrower_.PathOf(r.thrown, t_release).PositionAt(t);
  }
  const ik::Vec3 none(NAN);
  if (t >= t_touch) return none;
  for (size_t i = 1; i < r.path.size(); ++i) {
    const std::array<double, 4>& a = r.path[i - 1];
    const std::array<double, 4>& b = r.path[i];
    if (t < a[0] || t > b[0]) continue;
    const double u = (t - a[0]) / (b[0] - a[0]);
    return ik::Vec3(a[1], a[2], a[3]) +
           u * ik::Vec3(b[1] - a[1], b[2] - a[2], b[3] - a[3]);
  }
  return none;
}

void CatchTrials::PredictionError(const Catcher& catcher, double t_release,
                                  double t_touch, CatchTrialResult* r) const {
  const std::vector<ik::Observation>& log = catcher.observations();
  ik::ObservationWindow early(static_cast<int>(log.size()) + 1);
  for (const ik::Observation& o : log) {
    if (o.t <= t_release + kPredictionAfter_s + 1e-9) early.Push(o);
  }
  const ik::TrajectoryFit fit = ik::Fit(early, catcher.fit_options());
  if (!fit.ok()) return;
  const double t_ref =
      t_release +
      (std::isnan(r->catch_after_s) ? r->thrown.flight_s : r->catch_after_s);
  const ik::Vec3 truth = FreeFlightAt(*r, t_release, t_ref, t_touch);
  r->pred_err_300ms_mm = 1e3 * glm::length(fit.Predict(t_ref).p_WO - truth);
  r->pred_bound_300ms_mm =
      1e3 * kChi3Quantile95 * fit.PositionStdDev(t_ref, options_.sigma_m);
  r->fit300 = fit.path;
  r->has_fit300 = true;
}

CatchTrialResult CatchTrials::RunNext(
    const std::function<void(sim::Stepper*)>& step) {
  Begin();
  while (Advance(step)) {
  }
  return End();
}

void CatchTrials::Begin() {
  // a fresh world, framework and catcher for every throw
  for (const auto& object : world_->objects()) object->IKStopCarrying();
  world_->Reset();
  framework_ = std::make_unique<ik::Framework>();
  framework_->SetIkMethod(method_);
  CatcherOptions options = options_;
  result_ = CatchTrialResult();
  result_.thrown = thrower_.Next();
  options.observer.seed = seed_ * 100003 + result_.thrown.index;
  catcher_ = std::make_unique<Catcher>(world_, framework_.get(), options);
  judge_ = std::make_unique<Judge>();
  judge_->dt = world_->scene().timestep();
  t_release_ = 0;
  flight_steps_ = 0;
  world_->stepper().SetIkUpdate([this](double dt) { OnIk(dt); });
  stage_ = Stage::kSettling;
}

void CatchTrials::OnIk(double dt) {
  Judge& judge = *judge_;
  CatchTrialResult& r = result_;
  const double t = world_->stepper().time();
  catcher_->BeforeIk(t);
  framework_->Update(dt);
  catcher_->AfterIk(t);
  const CatchPhase phase = catcher_->phase();
  if (phase == CatchPhase::kReaching || phase == CatchPhase::kClosed) {
    const ik::InteractionInfo info = framework_->Info(catcher_->proxy_id());
    judge.palm_prev = judge.palm;
    if (!info.contacts.empty()) judge.palm = info.contacts[0].p_W_palm;
  }
  if (phase == CatchPhase::kReaching &&
      world_->characters()[0]->mode() == sim::DriveMode::kDynamic) {
    if (judge.arm_motors.empty()) {
      judge.arm_motors =
          ArmMotors(*world_, catcher_->rig(catcher_->plan().arm));
    }
    if (AnySaturated(world_->scene(), judge.arm_motors)) {
      ++judge.saturated_steps;
    }
  }
  if (std::isnan(judge.t_touch) &&
      (phase == CatchPhase::kReaching || phase == CatchPhase::kClosed ||
       phase == CatchPhase::kWatching)) {
    const int touched = TouchingCharacterBody(*world_, r.thrown.body);
    if (touched >= 0) {
      judge.t_touch = t;
      r.touched = world_->scene().BodyName(touched);
    }
  }
  if (phase == CatchPhase::kClosed) {
    judge.t_closed = t;
    Close(&judge, t_release_, &r);
  }
  if (catcher_->phase() == CatchPhase::kHolding && t > judge.t_caught) {
    Hold(&judge, &r);
  }
}

void CatchTrials::Launch() {
  CatchTrialResult& r = result_;
  r.object = thrower_.object_name(r.thrown.object);
  t_release_ = thrower_.Launch(r.thrown);
  const ik::BallisticPath truth = thrower_.PathOf(r.thrown, t_release_);
  t_target_ = t_release_ + r.thrown.flight_s;
  r.speed_mps = glm::length(truth.VelocityAt(t_target_));
  catcher_->BeginThrow(world_->ObjectOfBody(r.thrown.body), t_release_);
  catcher_->BeforeIk(t_release_);
  t_end_ = t_release_ + options_.give_up_s;
}

bool CatchTrials::Over(double t) const {
  const CatchPhase phase = catcher_->phase();
  if (phase == CatchPhase::kRefused || t > t_end_ + kHold_s) return true;
  if (phase == CatchPhase::kHolding &&
      (t >= judge_->t_caught + kHold_s || judge_->hold_failed)) {
    return true;
  }
  return (phase == CatchPhase::kMissed || phase == CatchPhase::kWatching) &&
         t > t_target_ + kMissTail_s;
}

bool CatchTrials::Advance(const std::function<void(sim::Stepper*)>& step) {
  sim::Stepper& stepper = world_->stepper();
  if (stage_ == Stage::kIdle || stage_ == Stage::kOver) return false;
  if (stage_ == Stage::kSettling) {
    if (stepper.time() < kSettle_s - 1e-9) {
      step(&stepper);
      return true;
    }
    Launch();
    stage_ = Stage::kFlying;
  }
  const double t = stepper.time();
  const sim::MujocoObject* object = world_->ObjectOfBody(result_.thrown.body);
  if (flight_steps_++ % kPathEverySteps == 0 && !object->carried() &&
      t <= t_target_ + kMissTail_s) {
    const ik::Vec3 p = object->Position();
    result_.path.push_back({t, p.x, p.y, p.z});
  }
  if (Over(t)) {
    stage_ = Stage::kOver;
    return false;
  }
  step(&stepper);
  return true;
}

CatchTrialResult CatchTrials::End() {
  if (stage_ == Stage::kIdle) return {};
  sim::Stepper& stepper = world_->stepper();
  CatchTrialResult& r = result_;
  const Judge& judge = *judge_;
  r.end_phase = CatchPhaseName(catcher_->phase());
  r.attempted = catcher_->attempted();
  r.refused_by = CatchRefusalName(catcher_->refusal());
  r.aborted = catcher_->aborted();
  r.held = r.caught && !judge.hold_failed &&
           stepper.time() >= judge.t_caught + kHold_s - 1e-9;
  if (r.caught) r.hold_err_mm_max = 1e3 * judge.hold_err_max_m;
  if (!std::isnan(judge.t_touch)) {
    const double t_ref =
        std::isnan(judge.t_closed) ? stepper.time() : judge.t_closed;
    r.touch_before_ms = 1e3 * (t_ref - judge.t_touch);
  }
  if (r.attempted) {
    if (world_->characters()[0]->mode() == sim::DriveMode::kDynamic) {
      r.saturated_ms = 1e3 * judge.saturated_steps * judge.dt;
    }
    const ik::InterceptPlan& plan = catcher_->plan();
    r.reaction_ms = 1e3 * (catcher_->commit_time() - t_release_);
    r.catch_after_s = plan.schedule.t_catch - t_release_;
    r.grab_s = plan.grab_s;
    r.arm = plan.arm;
    r.primitive = plan.primitive;
    r.margin_mm = 1e3 * plan.margin_m;
    r.approach_cos = plan.approach_cos;
  }
  if (stage_ != Stage::kSettling) {
    PredictionError(*catcher_, t_release_, judge.t_touch, &r);
  }
  catcher_->EndThrow();
  stepper.SetIkUpdate(nullptr);
  stage_ = Stage::kIdle;
  return std::move(result_);
}

}  // namespace objik::exp
