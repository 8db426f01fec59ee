// `objik identify`: skeleton identification (SPEC §3) of a scene's
// characters, as JSON (CONTRACT.md) or as a readable table.
#include <algorithm>
#include <cmath>
#include <exception>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "commands.h"
#include "objik/exp/cli.h"
#include "objik/ik/skeleton.h"
#include "objik/sim/errors.h"
#include "objik/sim/mujoco_character.h"
#include "objik/sim/scene.h"
#include "objik/sim/world.h"

namespace objik::exp {
namespace {

using json = nlohmann::ordered_json;  // keys in CONTRACT.md's order

constexpr double kLengthsPerMetre = 1e3;  // CONTRACT.md: lengths to 1e-3 m
constexpr double kAxisSteps = 1e4;        // axes to 1e-4

// One character root and what identification made of it.
struct Identified {
  std::string root;
  std::unique_ptr<sim::MujocoCharacter> character;  // null if it failed
  ik::Skeleton skeleton;
};

// Rounds to 1/steps as in decimal (0.3255 → 0.326, though its double is
// slightly below): first to 1e-9, then to the step; + 0.0 avoids "-0".
double Round(double value, double steps) {
  const double exact = std::round(value * 1e9) / 1e9;
  return std::round(exact * steps) / steps + 0.0;
}

json Bone(const ik::Character& c, ik::BoneId bone) {
  return bone == ik::kNoBone ? json(nullptr) : json(c.BoneName(bone));
}

json Bones(const ik::Character& c, const std::vector<ik::BoneId>& bones) {
  json out = json::array();
  for (ik::BoneId bone : bones) out.push_back(c.BoneName(bone));
  return out;
}

json Axis(const ik::Vec3& v) {
  return {Round(v.x, kAxisSteps), Round(v.y, kAxisSteps),
          Round(v.z, kAxisSteps)};
}

json ArmJson(const ik::Character& c, const ik::ArmBones& arm) {
  json fingers = json::array();
  for (const auto& finger : arm.fingers) fingers.push_back(Bones(c, finger));
  return {{"clavicles", Bones(c, arm.clavicles)},
          {"upper_arm", Bone(c, arm.upper_arm)},
          {"forearm", Bone(c, arm.forearm)},
          {"twist", Bones(c, arm.twist)},
          {"hand", Bone(c, arm.hand)},
          {"fingers", fingers},
          {"upper_len", Round(arm.rig.upper_len, kLengthsPerMetre)},
          {"fore_len", Round(arm.rig.fore_len, kLengthsPerMetre)},
          {"hand_len", Round(arm.rig.hand_len, kLengthsPerMetre)}};
}

json CharacterJson(const Identified& id) {
  const ik::Skeleton& sk = id.skeleton;
  json out = json::object();
  out["root"] = id.root;
  out["ok"] = sk.ok;
  out["reason"] = sk.reason;
  if (!id.character) return out;
  const ik::Character& c = *id.character;
  out["spine"] = Bones(c, sk.spine);
  out["legs_bone"] = Bone(c, sk.legs_bone);
  out["arms_bone"] = Bone(c, sk.arms_bone);
  if (!sk.ok) return out;  // arms are not told apart, axes unknown
  out["arms"] = {{"right", ArmJson(c, sk.arms[ik::ArmIndex(ik::Arm::kRight)])},
                 {"left", ArmJson(c, sk.arms[ik::ArmIndex(ik::Arm::kLeft)])}};
  out["axes"] = {{"x", Axis(sk.axes_rest.right)},
                 {"y", Axis(sk.axes_rest.up)},
                 {"z", Axis(sk.axes_rest.forward)},
                 {"up", Axis(sk.up_rest)}};
  return out;
}

std::string List(const ik::Character& c, const std::vector<ik::BoneId>& bones) {
  std::string out;
  for (ik::BoneId bone : bones) {
    if (bone == ik::kNoBone) continue;
    out += (out.empty() ? "" : " ") + c.BoneName(bone);
  }
  return out.empty() ? "-" : out;
}

std::string Metres(double value) {
  std::ostringstream out;
  out << Round(value, kLengthsPerMetre) << " m";
  return out.str();
}

std::string Vector(const ik::Vec3& v) {
  std::ostringstream out;
  out << "(" << Round(v.x, kAxisSteps) << ", " << Round(v.y, kAxisSteps) << ", "
      << Round(v.z, kAxisSteps) << ")";
  return out.str();
}

void PrintArm(const ik::Character& c, const char* side, const ik::ArmBones& arm,
              std::ostream& out) {
  out << "  " << side << " arm\n"
      << "    clavicles  " << List(c, arm.clavicles) << "\n"
      << "    upper arm  " << c.BoneName(arm.upper_arm) << "  "
      << Metres(arm.rig.upper_len) << "\n"
      << "    forearm    " << c.BoneName(arm.forearm) << "  "
      << Metres(arm.rig.fore_len) << "\n"
      << "    twist      " << List(c, arm.twist)
      << (arm.twist.empty()     ? ""
          : arm.twist_in_series ? "  (in series)"
                                : "  (parallel)")
      << "\n"
      << "    hand       " << c.BoneName(arm.hand) << "  "
      << Metres(arm.rig.hand_len) << "\n"
      << "    fingers    " << arm.fingers.size()
      << (arm.fingers.empty() ? "" : ":");
  const char* separator = "  ";
  for (const auto& finger : arm.fingers) {
    out << separator << List(c, finger);
    separator = ", ";
  }
  out << "\n";
}

void PrintText(const Identified& id, std::ostream& out) {
  const ik::Skeleton& sk = id.skeleton;
  out << "character '" << id.root
      << "': " << (sk.ok ? "identified" : "NOT identified: " + sk.reason)
      << "\n";
  if (!id.character) return;
  const ik::Character& c = *id.character;
  out << "  spine      " << List(c, sk.spine) << "\n"
      << "  legs bone  " << List(c, {sk.legs_bone}) << "\n"
      << "  arms bone  " << List(c, {sk.arms_bone}) << "\n";
  if (!sk.ok) return;
  PrintArm(c, "right", sk.arms[ik::ArmIndex(ik::Arm::kRight)], out);
  PrintArm(c, "left", sk.arms[ik::ArmIndex(ik::Arm::kLeft)], out);
  out << "  axes       x (right) " << Vector(sk.axes_rest.right) << "  y (up) "
      << Vector(sk.axes_rest.up) << "  z (forward) "
      << Vector(sk.axes_rest.forward) << "  up (rest) " << Vector(sk.up_rest)
      << "\n";
}

// The roots to identify: --character (a child of the world body), or every
// candidate of FindCharacterRoots.
std::vector<std::string> Roots(const sim::Scene& scene,
                               const std::string& character) {
  if (character.empty()) return sim::FindCharacterRoots(scene);
  const int body = scene.BodyId(character);  // throws for an unknown body
  if (scene.model()->body_parentid[body] != 0) {
    throw sim::SceneError("scene '" + scene.path() + "': body '" + character +
                          "' is not a child of the world body (--character "
                          "takes a character's root body)");
  }
  return {character};
}

}  // namespace

int RunIdentify(const IdentifyArgs& args, std::ostream& out,
                std::ostream& err) {
  sim::Scene scene = sim::Scene::FromFile(args.scene);
  std::vector<Identified> found;
  for (const std::string& root : Roots(scene, args.character)) {
    Identified id;
    id.root = root;
    try {
      id.character = std::make_unique<sim::MujocoCharacter>(&scene, root);
      id.skeleton = ik::IdentifySkeleton(*id.character);
    } catch (const std::exception& e) {
      id.character.reset();
      id.skeleton.reason = e.what();
    }
    found.push_back(std::move(id));
  }
  // print everything, then say what failed in one line
  if (args.json) {
    json characters = json::array();
    for (const Identified& id : found) characters.push_back(CharacterJson(id));
    out << json{{"characters", characters}}.dump(2) << "\n";
  } else {
    for (const Identified& id : found) PrintText(id, out);
  }
  if (found.empty()) {
    err << "objik identify: scene '" << args.scene
        << "': no character found (a child of the world body with at least "
        << sim::kMinCharacterBodies << " bodies and no grip site)\n";
    return kExitRuntimeError;
  }
  int failed = 0;
  const Identified* first = nullptr;
  for (const Identified& id : found) {
    if (id.skeleton.ok) continue;
    if (failed++ == 0) first = &id;
  }
  if (failed == 0) return kExitOk;
  std::string reason = first->skeleton.reason;
  std::replace(reason.begin(), reason.end(), '\n', ' ');  // one line
  err << "objik identify: scene '" << args.scene << "': character '"
      << first->root << "' not identified: " << reason;
  if (failed > 1) err << " (and " << failed - 1 << " more)";
  err << "\n";
  return kExitRuntimeError;
}

}  // namespace objik::exp
