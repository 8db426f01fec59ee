#include "objik/sim/world.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>

#include "objik/sim/errors.h"

namespace objik::sim {
namespace {

namespace fs = std::filesystem;

bool IsGripSite(const Scene& scene, int site) {
  return scene.SiteName(site).rfind("grip", 0) == 0;
}

// The drive gains of the scene's characters (kDriveHzNumeric).
TrackingGains GainsOf(const Scene& scene) {
  TrackingGains gains;
  const double hz = scene.Numeric(kDriveHzNumeric, gains.frequency_hz);
  if (!(hz > 0) || !std::isfinite(hz)) {
    throw SceneError("scene '" + scene.path() + "': numeric '" +
                     kDriveHzNumeric + "' must be a frequency > 0 [Hz], got " +
                     std::to_string(hz));
  }
  gains.frequency_hz = hz;
  return gains;
}

}  // namespace

std::vector<std::string> FindCharacterRoots(const Scene& scene) {
  const mjModel* m = scene.model();
  // count bodies and grip sites per top-level subtree
  std::vector<int> bodies(m->nbody, 0), grips(m->nbody, 0);
  for (int body = 1; body < m->nbody; ++body) ++bodies[m->body_rootid[body]];
  for (int site = 0; site < m->nsite; ++site) {
    if (IsGripSite(scene, site)) ++grips[m->body_rootid[m->site_bodyid[site]]];
  }
  std::vector<std::string> roots;
  for (int body = 1; body < m->nbody; ++body) {
    if (m->body_parentid[body] != 0) continue;
    if (bodies[body] >= kMinCharacterBodies && grips[body] == 0) {
      roots.push_back(scene.BodyName(body));
    }
  }
  return roots;
}

std::unique_ptr<World> World::Load(const std::string& path,
                                   const WorldOptions& options) {
  WorldOptions resolved = options;
  if (resolved.clip_dir.empty()) {
    resolved.clip_dir = (fs::path(path).parent_path() / "clips").string();
  }
  return std::make_unique<World>(Scene::FromFile(path), resolved);
}

World::World(Scene scene, const WorldOptions& options)
    : scene_(std::move(scene)), stepper_(&scene_) {
  if (options.air_drag) {
    scene_.model()->opt.density = kAirDensity_kgpm3;
    scene_.model()->opt.viscosity = kAirViscosity_Pas;
  }
  std::vector<std::string> roots = FindCharacterRoots(scene_);
  if (!options.character.empty()) {
    if (std::find(roots.begin(), roots.end(), options.character) ==
        roots.end()) {
      scene_.BodyId(options.character);  // throws for an unknown body
      throw SceneError("scene '" + scene_.path() + "': body '" +
                       options.character + "' is not a character root");
    }
    roots = {options.character};
  }
  const TrackingGains gains = GainsOf(scene_);
  for (const std::string& root : roots) {
    characters_.push_back(std::make_unique<MujocoCharacter>(&scene_, root));
    characters_.back()->SetMode(options.mode);
    characters_.back()->gains() = gains;
    players_.push_back(std::make_unique<ClipPlayer>());
    stepper_.AddCharacter(characters_.back().get(), players_.back().get());
  }
  objects_ = MujocoObject::FindAll(&scene_);
  for (auto& object : objects_) stepper_.AddObject(object.get());
  if (!options.clip_dir.empty()) LoadClips(options.clip_dir);
}

void World::LoadClips(const std::string& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return;
  std::vector<fs::path> files;
  for (const fs::directory_entry& entry : fs::directory_iterator(dir)) {
    if (entry.path().extension() == ".clip") files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());  // deterministic order
  for (const fs::path& file : files) {
    // a clip written for another character does not fit this scene
    try {
      clips_.push_back(AnimationClip::FromFile(file.string(), scene_.model()));
    } catch (const SceneError& e) {
      skipped_.push_back(e.what());
    }
  }
}

const AnimationClip* World::FindClip(const std::string& name) const {
  for (const AnimationClip& clip : clips_) {
    if (clip.name() == name) return &clip;
  }
  return nullptr;
}

MujocoObject* World::ObjectOfBody(int body) const {
  for (const auto& object : objects_) {
    if (object->body() == body) return object.get();
  }
  return nullptr;
}

void World::Reset() {
  scene_.Reset();
  for (auto& character : characters_) character->Reset();
  for (auto& player : players_) player->StopAll(0);
}

}  // namespace objik::sim
