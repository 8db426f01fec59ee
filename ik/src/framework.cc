// Framework: the interaction registry and the per-frame loop (SPEC §2, §8).
#include "objik/ik/framework.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <limits>
#include <map>
#include <set>
#include <vector>

#include "interaction.h"
#include "validate_util.h"

namespace objik::ik {

using internal::ArmSolver;
using internal::CharacterEntry;
using internal::Interaction;
using internal::Sensed;

const char* ActionName(Action action) {
  switch (action) {
    case Action::kGrab:
      return "grab";
    case Action::kHold:
      return "hold";
    case Action::kCarry:
      return "carry";
    case Action::kCarrySteady:
      return "carry_steady";
    case Action::kCarryAsIs:
      return "carry_as_is";
  }
  return "unknown";
}

const char* LogLevelName(LogLevel level) {
  switch (level) {
    case LogLevel::kInfo:
      return "info";
    case LogLevel::kWarning:
      return "warning";
    case LogLevel::kError:
      return "error";
  }
  return "unknown";
}

namespace {

bool IsCarry(Action a) {
  return a == Action::kCarry || a == Action::kCarrySteady ||
         a == Action::kCarryAsIs;
}

}  // namespace

struct Framework::Impl {
  std::map<const Character*, std::unique_ptr<CharacterEntry>> characters;
  std::vector<std::unique_ptr<Interaction>> interactions;  // by id
  std::vector<std::string> refusals;                       // by -id - 1
  std::set<Object*> carried;
  internal::Context ctx;
  LogSink sink;

  // Identification cached per character (SPEC §3: once per character).
  CharacterEntry* Register(Character* c) {
    auto it = characters.find(c);
    if (it != characters.end()) return it->second.get();
    auto entry = std::make_unique<CharacterEntry>();
    entry->character = c;
    entry->skeleton = IdentifySkeleton(*c);
    if (entry->skeleton.ok) {
      for (Arm arm : {Arm::kRight, Arm::kLeft}) {
        entry->arms[ArmIndex(arm)] =
            BuildArmOutputRig(*c, entry->skeleton, arm);
      }
    }
    return (characters[c] = std::move(entry)).get();
  }
  int Refuse(const std::string& why) {
    refusals.push_back(why);
    internal::Log(ctx, LogLevel::kWarning, "NewInteraction refused: " + why);
    return -static_cast<int>(refusals.size());
  }
  Interaction* Live(int id) const {
    if (id < 0 || id >= static_cast<int>(interactions.size())) return nullptr;
    Interaction* in = interactions[id].get();
    return in->alive ? in : nullptr;
  }
  // Senses every arm; false (with the reason) when any input is bad.
  bool SenseAll(const Interaction& in, std::vector<Sensed>* st,
                std::string* why) const {
    st->resize(in.arms.size());
    for (size_t i = 0; i < in.arms.size(); ++i) {
      if (!internal::Sense(in, in.arms[i], &(*st)[i], why)) return false;
    }
    return true;
  }
  void RefreshCarrying();
  bool Begin(Interaction* in, Action action, const std::vector<Sensed>& st);
  void StepOne(Interaction* in);
  void End(Interaction* in) {
    in->alive = false;
    RefreshCarrying();
  }
};

// The most recent interaction in a carry mode places its object (SPEC §2);
// IKStartCarrying / IKStopCarrying when that starts or stops (SPEC §1).
void Framework::Impl::RefreshCarrying() {
  std::map<Object*, Interaction*> placer;
  for (auto& p : interactions) {
    p->places = false;
    if (p->alive && IsCarry(p->action)) placer[p->object] = p.get();
  }
  for (auto& [object, in] : placer) {
    in->places = true;
    if (carried.insert(object).second) object->IKStartCarrying();
  }
  for (auto it = carried.begin(); it != carried.end();) {
    if (placer.count(*it) == 0) {
      (*it)->IKStopCarrying();
      it = carried.erase(it);
    } else {
      ++it;
    }
  }
}

// Plans the first frame of `action` for every arm; false on failure.
bool Framework::Impl::Begin(Interaction* in, Action action,
                            const std::vector<Sensed>& st) {
  in->action = action;
  for (size_t i = 0; i < in->arms.size(); ++i) {
    ArmSolver& s = in->arms[i];
    if (action == Action::kGrab) {
      in->t = 0;
      if (!internal::PlanGrab(ctx, in, st[i], &s, true)) return false;
      continue;
    }
    if (s.grasp.status != IkStatus::kOk) {
      if (!internal::SolveGrasp(*in, st[i], &s)) {
        in->last_error = "grasp failed";
        return false;
      }
      internal::GlueGrasp(st[i], &s);
      internal::PlanFingers(&s);
    }
    s.force_solve = true;
  }
  if (IsCarry(action)) internal::EnterAction(in, action, st);
  RefreshCarrying();
  return true;
}

void Framework::Impl::StepOne(Interaction* in) {
  std::vector<Sensed> st;
  std::string why;
  if (!SenseAll(*in, &st, &why)) {
    in->last_error = why;
    internal::Log(ctx, LogLevel::kWarning,
                  "interaction " + std::to_string(in->id) + ": " + why);
    // keep the arm where it was (no jump) while the input is bad
    for (ArmSolver& s : in->arms) {
      SendSlots(in->ch->character, *s.rig, s.sent, kGroupAll);
    }
    if (++in->bad_frames >= kMaxBadFrames) {
      internal::Log(ctx, LogLevel::kError,
                    "interaction " + std::to_string(in->id) +
                        " ended after repeated bad input: " + why);
      End(in);
    }
    return;
  }
  in->bad_frames = 0;
  switch (in->action) {
    case Action::kGrab: {
      bool closed = true;
      for (size_t i = 0; i < in->arms.size(); ++i) {
        closed = internal::StepGrab(ctx, in, &in->arms[i], st[i]) && closed;
      }
      if (closed) {
        in->grabbed = true;
        in->action = Action::kHold;
      }
      break;
    }
    case Action::kHold:
      for (size_t i = 0; i < in->arms.size(); ++i) {
        internal::StepHold(ctx, in, &in->arms[i], st[i], false);
      }
      break;
    default:
      internal::StepCarry(ctx, in, st);
  }
}

Framework::Framework() : impl_(std::make_unique<Impl>()) {
  impl_->ctx.log = &impl_->sink;
}

Framework::~Framework() = default;

int Framework::NewInteraction(Character* character, Object* object,
                              double duration, Arm arm, Action action,
                              int primitive_index, int direction,
                              int left_primitive_index, int grip_variant) {
  Impl& m = *impl_;
  if (character == nullptr) return m.Refuse("no character given");
  if (object == nullptr) return m.Refuse("no object given");
  CharacterEntry* ch = m.Register(character);
  if (!ch->skeleton.ok) {
    return m.Refuse("skeleton not identified: " + ch->skeleton.reason);
  }
  const int count = static_cast<int>(object->Primitives().size());
  if (count == 0) {
    return m.Refuse("object '" + object->Name() + "' has no primitive");
  }
  if (!(duration >= 0) || !std::isfinite(duration)) {
    return m.Refuse("duration must be finite and >= 0");
  }
  if (primitive_index < 0 || primitive_index >= count) {
    internal::Log(m.ctx, LogLevel::kInfo, "primitive index falls back to 0");
    primitive_index = 0;
  }
  auto in = std::make_unique<Interaction>();
  in->id = static_cast<int>(m.interactions.size());
  in->ch = ch;
  in->object = object;
  in->duration = duration;
  in->both = arm == Arm::kBoth;
  for (Arm a : {Arm::kRight, Arm::kLeft}) {
    if (!in->both && a != arm) continue;
    const ArmOutputRig& rig = ch->arms[ArmIndex(a)];
    if (!rig.ok) return m.Refuse("arm not usable: " + rig.reason);
    ArmSolver s;
    s.arm = a;
    s.rig = &rig;
    s.primitive = primitive_index;
    s.direction = direction;
    s.fixed_variant = s.grip_variant = std::max(grip_variant, -1);
    if (a == Arm::kLeft && in->both) {
      const bool own =
          left_primitive_index >= 0 && left_primitive_index < count;
      s.primitive = own ? left_primitive_index : primitive_index;
      s.direction = own ? direction : -direction;
    }
    s.sent = ReadSlotRotations(*character, rig);
    in->arms.push_back(std::move(s));
  }
  std::vector<Sensed> st;
  std::string why;
  if (!m.SenseAll(*in, &st, &why)) return m.Refuse(why);
  Interaction* raw = in.get();
  m.interactions.push_back(std::move(in));
  if (!m.Begin(raw, action, st)) {
    raw->alive = false;
    m.RefreshCarrying();
    return m.Refuse(raw->last_error);
  }
  return raw->id;
}

std::string Framework::RefusalReason(int id) const {
  const int i = -id - 1;
  if (id >= 0 || i >= static_cast<int>(impl_->refusals.size())) return "";
  return impl_->refusals[i];
}

bool Framework::HasGrabbed(int id) const {
  const Interaction* in = impl_->Live(id);
  return in != nullptr && in->grabbed;
}

bool Framework::SetAction(int id, Action action) {
  Interaction* in = impl_->Live(id);
  if (in == nullptr) return false;
  if (in->action == action) return true;
  std::vector<Sensed> st;
  std::string why;
  if (!impl_->SenseAll(*in, &st, &why)) {
    in->last_error = why;
    return false;
  }
  if (!impl_->Begin(in, action, st)) {
    internal::Log(impl_->ctx, LogLevel::kWarning, in->last_error);
    return false;
  }
  return true;
}

bool Framework::SetGripReference(int id, const Vec3& long_O,
                                 const Vec3& back_O) {
  Interaction* in = impl_->Live(id);
  if (in == nullptr || in->action != Action::kGrab ||
      !internal::IsUnit(long_O) || !internal::IsUnit(back_O)) {
    return false;
  }
  for (internal::ArmSolver& a : in->arms) {
    a.has_grip_ref = true;
    a.ref_long_O = long_O;
    a.ref_back_O = back_O;
  }
  return true;
}

bool Framework::TerminateInteraction(int id) {
  Interaction* in = impl_->Live(id);
  if (in == nullptr) return false;
  impl_->End(in);
  return true;
}

bool Framework::IsInReach(Character* character, Object* object, Arm arm) {
  if (character == nullptr || object == nullptr) return false;
  CharacterEntry* ch = impl_->Register(character);
  if (!ch->skeleton.ok || object->Primitives().empty()) return false;
  Interaction probe;
  probe.ch = ch;
  probe.object = object;
  for (Arm a : {Arm::kRight, Arm::kLeft}) {
    if (arm != Arm::kBoth && a != arm) continue;
    ArmSolver s;
    s.arm = a;
    s.rig = &ch->arms[ArmIndex(a)];
    if (!s.rig->ok) return false;
    Sensed st;
    std::string why;
    if (!internal::Sense(probe, s, &st, &why)) return false;
    const ArmRig& r = s.rig->bones.rig;
    bool any = false;
    for (size_t p = 0; p < object->Primitives().size() && !any; ++p) {
      s.primitive = static_cast<int>(p);
      any = internal::SolveGrasp(probe, st, &s) &&
            glm::length(s.grasp.p_WT - st.p_WS) <= r.upper_len + r.fore_len;
    }
    if (!any) return false;
  }
  return true;
}

Vec3 Framework::HandPosition(int id) const {
  const Interaction* in = impl_->Live(id);
  if (in == nullptr) return Vec3(std::numeric_limits<double>::quiet_NaN());
  const ArmSolver& s = in->arms[0];
  const Character& c = *in->ch->character;
  const Vec3 p_WW = c.BonePosition(s.rig->bones.hand);
  if (s.rig->hand.fingers.finger_count == 0) return p_WW;
  return PalmPoint(*s.rig, p_WW, c.BoneRotation(s.rig->bones.hand));
}

void Framework::Update(double dt) {
  Impl& m = *impl_;
  if (!(dt >= 0) || !std::isfinite(dt)) {
    internal::Log(m.ctx, LogLevel::kWarning, "Update: bad dt ignored");
    return;
  }
  m.RefreshCarrying();
  std::vector<Interaction*> order;
  std::set<Character*> started;
  for (auto& p : m.interactions) {
    if (!p->alive) continue;
    p->t += dt;
    order.push_back(p.get());
    if (started.insert(p->ch->character).second) p->ch->character->StartFrame();
  }
  // the interactions that place objects go first, so holds see the new pose
  std::stable_partition(order.begin(), order.end(),
                        [](const Interaction* in) { return in->places; });
  for (Interaction* in : order) {
    if (in->alive) m.StepOne(in);
  }
  for (Interaction* in : order) internal::PlaceAtFrameEnd(in);
}

void Framework::SetRecomputePolicy(RecomputePolicy policy) {
  impl_->ctx.policy = policy;
}

void Framework::SetIkMethod(IkMethod method) { impl_->ctx.method = method; }

void Framework::SetLogSink(LogSink sink) { impl_->sink = std::move(sink); }

InteractionInfo Framework::Info(int id) const {
  InteractionInfo info;
  if (id < 0 || id >= static_cast<int>(impl_->interactions.size())) return info;
  const Interaction& in = *impl_->interactions[id];
  info.alive = in.alive;
  info.action = in.action;
  info.phase = in.arms[0].motion.PhaseAt(in.t);
  info.reached = true;
  for (const ArmSolver& s : in.arms) info.reached = info.reached && s.reached;
  info.grabbed = in.grabbed;
  info.places_object = in.places;
  info.recomputes = in.recomputes;
  info.elapsed_s = in.t;
  info.last_error = in.last_error;
  for (const ArmSolver& s : in.arms) {
    info.contacts.push_back(internal::ContactNow(in, s));
  }
  return info;
}

int Framework::TotalRecomputes() const {
  int total = 0;
  for (const auto& p : impl_->interactions) total += p->recomputes;
  return total;
}

}  // namespace objik::ik
