// ScenarioRunner (scenario.h): plays a script through the framework.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <glm/gtc/quaternion.hpp>

#include "objik/exp/scenario.h"
#include "objik/sim/errors.h"

namespace objik::exp {
namespace {

namespace fs = std::filesystem;

// Minimum-jerk-like easing of a path parameter in [0, 1].
double Ease(double s) {
  s = std::clamp(s, 0.0, 1.0);
  return s * s * s * (10 + s * (-15 + 6 * s));
}

// xyz Euler angles [deg] (as MJCF euler="..." with the default "xyz").
ik::Quat EulerXyz(const ik::Vec3& deg) {
  const ik::Vec3 rad = glm::radians(deg);
  return glm::angleAxis(rad.x, ik::Vec3(1, 0, 0)) *
         glm::angleAxis(rad.y, ik::Vec3(0, 1, 0)) *
         glm::angleAxis(rad.z, ik::Vec3(0, 0, 1));
}

// The first hinge joint of a body, or -1.
int HingeOf(const mjModel* m, int body) {
  for (int j = 0; j < m->body_jntnum[body]; ++j) {
    const int joint = m->body_jntadr[body] + j;
    if (m->jnt_type[joint] == mjJNT_HINGE) return joint;
  }
  return -1;
}

}  // namespace

std::string ClipDirFor(const std::string& scene_path) {
  const fs::path dir = fs::path(scene_path).parent_path();
  std::error_code ec;
  if (fs::is_directory(dir / "clips", ec)) return (dir / "clips").string();
  return (dir / ".." / "clips").lexically_normal().string();
}

std::unique_ptr<sim::World> LoadScenarioWorld(const std::string& scene_path,
                                              sim::DriveMode mode) {
  sim::WorldOptions options;
  options.mode = mode;
  options.clip_dir = ClipDirFor(scene_path);
  return sim::World::Load(scene_path, options);
}

// A moved object or a turned hinge, eased from a start to an end value.
struct ScenarioRunner::Drive {
  enum Kind { kPosition, kRotation, kHinge, kNoCollide } kind = kPosition;
  sim::MujocoObject* object = nullptr;
  double t0 = 0, t1 = 0;
  ik::Vec3 p0{0.0}, p1{0.0};
  ik::Quat R0{1, 0, 0, 0}, R1{1, 0, 0, 0};
  int qpos = -1, dof = -1;                // hinge addresses
  double a0 = 0, a1 = 0;                  // hinge angles [rad]
  std::vector<int> contype, conaffinity;  // kNoCollide: to restore

  double S(double t) const {
    return t1 > t0 ? Ease((t - t0) / (t1 - t0)) : 1.0;
  }
};

ScenarioRunner::ScenarioRunner(sim::World* world, Script script)
    : world_(world), script_(std::move(script)) {
  world_->Reset();  // identify in the rest pose
  ik::IdentifyOptions options;
  options.hand_thickness = world_->scene().Numeric("objik_hand_thickness", 0);
  for (const auto& character : world_->characters()) {
    skeletons_.push_back(ik::IdentifySkeleton(*character, options));
    for (ik::Arm arm : {ik::Arm::kRight, ik::Arm::kLeft}) {
      rigs_.push_back(
          ik::BuildArmOutputRig(*character, skeletons_.back(), arm));
    }
  }
  Validate();
  Restart();
}

ScenarioRunner::~ScenarioRunner() { world_->stepper().SetIkUpdate(nullptr); }

void ScenarioRunner::Validate() const {
  const int characters = static_cast<int>(world_->characters().size());
  for (const ScriptCommand& c : script_.commands) {
    auto fail = [&](const std::string& what) {
      throw ScriptError("script '" + script_.path + "' line " +
                        std::to_string(c.line) + ": " + what);
    };
    if (c.character >= characters) {
      fail("character " + std::to_string(c.character) + ": the scene has " +
           std::to_string(characters));
    }
    const bool on_object =
        c.kind == CommandKind::kAction || c.kind == CommandKind::kMove ||
        c.kind == CommandKind::kRotate || c.kind == CommandKind::kUnpin ||
        c.kind == CommandKind::kPin || c.kind == CommandKind::kTurn;
    sim::MujocoObject* object = FindObject(c.target);
    if (on_object && !object) {
      fail("no object '" + c.target + "' (a body with grip sites) in scene '" +
           world_->scene().path() + "'");
    }
    if ((c.kind == CommandKind::kMove || c.kind == CommandKind::kRotate ||
         c.kind == CommandKind::kPin) &&
        !object->is_free()) {
      fail("object '" + c.target + "' has no free joint; use 'turn'");
    }
    if (c.kind == CommandKind::kTurn &&
        HingeOf(world_->scene().model(), object->body()) < 0) {
      fail("object '" + c.target + "' has no hinge joint to turn");
    }
    if ((c.kind == CommandKind::kPlay || c.kind == CommandKind::kStop) &&
        !world_->FindClip(c.target)) {
      fail("no clip '" + c.target + "' fits scene '" + world_->scene().path() +
           "'");
    }
  }
}

void ScenarioRunner::Restart() {
  // hand every pinned or carried object back before the reset
  for (const Drive& drive : drives_) {
    if (drive.kind == Drive::kNoCollide) RestoreCollisions(drive);
  }
  for (const auto& object : world_->objects()) object->IKStopCarrying();
  world_->Reset();
  framework_ = std::make_unique<ik::Framework>();
  world_->stepper().SetIkUpdate([this](double dt) { framework_->Update(dt); });
  ids_.clear();
  drives_.clear();
  next_ = 0;
  note_.clear();
  unstable_ = false;
}

double ScenarioRunner::time() const { return world_->stepper().time(); }

bool ScenarioRunner::Done() const { return time() >= script_.end_s - 1e-9; }

void ScenarioRunner::Step() {
  const double half_step = 0.5 * world_->scene().timestep();
  while (next_ < script_.commands.size() &&
         script_.commands[next_].t <= time() + half_step) {
    Apply(script_.commands[next_++]);
  }
  DriveObjects();
  const double before = time();
  world_->stepper().Step();
  // MuJoCo resets the data when the simulation diverges
  if (time() < before) unstable_ = true;
  if (after_) after_();
}

void ScenarioRunner::RunUntil(double t, const std::function<void()>& each) {
  const double half_step = 0.5 * world_->scene().timestep();
  while (time() < t - half_step) {
    Step();
    if (each) each();
  }
}

sim::MujocoObject* ScenarioRunner::FindObject(const std::string& name) const {
  for (const auto& object : world_->objects()) {
    if (object->Name() == name) return object.get();
  }
  return nullptr;
}

int ScenarioRunner::InteractionId(const std::string& name) const {
  const auto it = ids_.find(name);
  return it == ids_.end() ? -1 : it->second;
}

std::string ScenarioRunner::InteractionText(
    const sim::MujocoObject& object) const {
  std::string text;
  for (const auto& [name, id] : ids_) {
    const ik::InteractionInfo info = framework_->Info(id);
    if (!info.alive) continue;
    if (name != object.Name() && name.rfind(object.Name(), 0) != 0) continue;
    if (!text.empty()) text += ", ";
    text += name + " #" + std::to_string(id) + " " +
            ik::ActionName(info.action) + (info.grabbed ? " (closed)" : "");
  }
  return text.empty() ? "none" : text;
}

bool ScenarioRunner::Apply(const ScriptCommand& c) {
  note_.clear();
  if (c.character >= static_cast<int>(world_->characters().size())) {
    note_ = "no character " + std::to_string(c.character);
    return false;
  }
  switch (c.kind) {
    case CommandKind::kAction:
      ApplyAction(c);
      break;
    case CommandKind::kRelease:
      ApplyRelease(c);
      break;
    case CommandKind::kPlay:
    case CommandKind::kStop:
      ApplyClip(c);
      break;
    case CommandKind::kMove:
    case CommandKind::kRotate:
    case CommandKind::kPin:
    case CommandKind::kUnpin:
      ApplyPose(c);
      break;
    case CommandKind::kTurn:
      ApplyTurn(c);
      break;
    case CommandKind::kEnd:
      break;
  }
  return note_.empty();
}

void ScenarioRunner::ApplyAction(const ScriptCommand& c) {
  const std::string name = InteractionName(c);
  const int running = InteractionId(name);
  if (running >= 0 && framework_->Info(running).alive) {
    framework_->SetAction(running, c.action);
    return;
  }
  sim::MujocoObject* object = FindObject(c.target);
  if (!object) {
    note_ = "no object '" + c.target + "'";
    return;
  }
  const int id = framework_->NewInteraction(
      world_->characters()[c.character].get(), object, c.duration, c.arm,
      c.action, c.primitive, c.direction, c.left_primitive);
  if (id < 0) note_ = "refused: " + framework_->RefusalReason(id);
  ids_[name] = id;
}

void ScenarioRunner::ApplyRelease(const ScriptCommand& c) {
  const int id = InteractionId(c.target);
  if (id < 0 || !framework_->TerminateInteraction(id)) {
    note_ = "no running interaction '" + c.target + "'";
  }
  ids_.erase(c.target);
  sim::MujocoObject* object = id >= 0 ? FindObject(c.target) : nullptr;
  if (!object || c.clear <= 0) return;
  // the object collides with nothing for a moment
  mjModel* m = world_->scene().model();
  Drive drive;
  drive.kind = Drive::kNoCollide;
  drive.object = object;
  drive.t0 = time();
  drive.t1 = time() + c.clear;
  for (int g = m->body_geomadr[object->body()],
           end = g + m->body_geomnum[object->body()];
       g < end; ++g) {
    drive.contype.push_back(m->geom_contype[g]);
    drive.conaffinity.push_back(m->geom_conaffinity[g]);
    m->geom_contype[g] = m->geom_conaffinity[g] = 0;
  }
  drives_.push_back(drive);
}

void ScenarioRunner::ApplyClip(const ScriptCommand& c) {
  sim::ClipPlayer& player = world_->player(c.character);
  if (c.kind == CommandKind::kStop) {
    if (!player.Stop(c.target, c.fade)) note_ = "clip not playing";
    return;
  }
  const sim::AnimationClip* clip = world_->FindClip(c.target);
  if (!clip || !player.Play(*clip, c.fade, c.weight)) {
    note_ = "cannot play clip '" + c.target + "'";
  }
}

void ScenarioRunner::ApplyPose(const ScriptCommand& c) {
  sim::MujocoObject* object = FindObject(c.target);
  if (!object || !object->is_free()) {
    note_ = "no free object '" + c.target + "'";
    return;
  }
  const Drive::Kind kind =
      c.kind == CommandKind::kRotate ? Drive::kRotation : Drive::kPosition;
  drives_.erase(
      std::remove_if(drives_.begin(), drives_.end(),
                     [&](const Drive& d) {
                       return d.object == object &&
                              (d.kind == kind || c.kind == CommandKind::kUnpin);
                     }),
      drives_.end());
  if (c.kind == CommandKind::kUnpin) {
    object->IKStopCarrying();
    return;
  }
  object->IKStartCarrying();  // pinned: physics off until unpin
  if (c.kind == CommandKind::kPin) return;
  Drive drive;
  drive.kind = kind;
  drive.object = object;
  drive.t0 = time();
  drive.t1 = time() + c.over;
  drive.p0 = object->Position();
  drive.p1 = c.value;
  drive.R0 = object->Rotation();
  drive.R1 = EulerXyz(c.value);
  drives_.push_back(drive);
}

void ScenarioRunner::ApplyTurn(const ScriptCommand& c) {
  sim::MujocoObject* object = FindObject(c.target);
  const mjModel* m = world_->scene().model();
  const int joint = object ? HingeOf(m, object->body()) : -1;
  if (joint < 0) {
    note_ = "object '" + c.target + "' has no hinge";
    return;
  }
  drives_.erase(std::remove_if(drives_.begin(), drives_.end(),
                               [&](const Drive& d) {
                                 return d.object == object &&
                                        d.kind == Drive::kHinge;
                               }),
                drives_.end());
  Drive drive;
  drive.kind = Drive::kHinge;
  drive.object = object;
  drive.t0 = time();
  drive.t1 = time() + c.over;
  drive.qpos = m->jnt_qposadr[joint];
  drive.dof = m->jnt_dofadr[joint];
  drive.a0 = world_->scene().data()->qpos[drive.qpos];
  drive.a1 = glm::radians(c.value.x);
  drives_.push_back(drive);
}

void ScenarioRunner::RestoreCollisions(const Drive& drive) {
  mjModel* m = world_->scene().model();
  const int first = m->body_geomadr[drive.object->body()];
  for (size_t i = 0; i < drive.contype.size(); ++i) {
    m->geom_contype[first + i] = drive.contype[i];
    m->geom_conaffinity[first + i] = drive.conaffinity[i];
  }
}

void ScenarioRunner::DriveObjects() {
  const double t = time();
  const double dt = world_->scene().timestep();
  mjData* d = world_->scene().data();
  for (const Drive& drive : drives_) {
    const double s = drive.S(t + dt);
    switch (drive.kind) {
      case Drive::kPosition:
        drive.object->SetPosition(drive.p0 + s * (drive.p1 - drive.p0));
        break;
      case Drive::kRotation:
        drive.object->SetRotation(glm::slerp(drive.R0, drive.R1, s));
        break;
      case Drive::kNoCollide:
        if (t + dt >= drive.t1) RestoreCollisions(drive);
        break;
      case Drive::kHinge: {
        // angle now, and the rate that reaches the next one in one step
        const double now = drive.a0 + drive.S(t) * (drive.a1 - drive.a0);
        const double next = drive.a0 + s * (drive.a1 - drive.a0);
        d->qpos[drive.qpos] = now;
        d->qvel[drive.dof] = (next - now) / dt;
        world_->scene().InvalidatePoses();
        break;
      }
    }
  }
  drives_.erase(std::remove_if(drives_.begin(), drives_.end(),
                               [&](const Drive& d) {
                                 return d.kind == Drive::kNoCollide &&
                                        t + dt >= d.t1;
                               }),
                drives_.end());
}

}  // namespace objik::exp
