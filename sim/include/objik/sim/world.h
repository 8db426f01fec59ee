// A scene with its characters, objects, clips and stepper, ready to run.
#ifndef OBJIK_SIM_WORLD_H_
#define OBJIK_SIM_WORLD_H_

#include <memory>
#include <string>
#include <vector>

#include "objik/sim/animation_clip.h"
#include "objik/sim/clip_player.h"
#include "objik/sim/mujoco_character.h"
#include "objik/sim/mujoco_object.h"
#include "objik/sim/scene.h"
#include "objik/sim/stepper.h"

namespace objik::sim {

// How to set a world up.
// Air at 20 °C (issue 6 §1's optional drag: MuJoCo's fluid forces, its
// inertia-box model, act on every body when the medium has a density or a
// viscosity).
inline constexpr double kAirDensity_kgpm3 = 1.204;
inline constexpr double kAirViscosity_Pas = 1.81e-5;

struct WorldOptions {
  std::string character;  // root body name; "" = every character found
  DriveMode mode = DriveMode::kKinematic;
  // Folder of *.clip files; "" = the `clips` folder beside the scene file.
  std::string clip_dir;
  // Fill the scene with air (kAirDensity_kgpm3, kAirViscosity_Pas),
  // overriding its <option density viscosity>.
  bool air_drag = false;
};

// Root bodies of the characters of a scene: children of the world body whose
// subtree has at least kMinCharacterBodies bodies and no grip site. (Issue 3
// replaces this with skeleton identification, SPEC §3.)
inline constexpr int kMinCharacterBodies = 8;
std::vector<std::string> FindCharacterRoots(const Scene& scene);

// Custom numeric of a scene: the natural frequency of its characters'
// dynamic drive (TrackingGains::frequency_hz) [Hz], > 0; without it the
// default.
inline constexpr char kDriveHzNumeric[] = "objik_drive_hz";

// Owns the scene and everything that runs on it. Not movable (adapters keep
// pointers into it); use through std::unique_ptr.
class World {
 public:
  // Loads a scene file. Throws SceneError (bad file, unknown --character,
  // bad grip site, bad clip file, bad objik_drive_hz: the message names
  // it).
  static std::unique_ptr<World> Load(const std::string& path,
                                     const WorldOptions& options = {});
  // Builds on an already loaded scene.
  World(Scene scene, const WorldOptions& options);
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  Scene& scene() { return scene_; }
  Stepper& stepper() { return stepper_; }
  const std::vector<std::unique_ptr<MujocoCharacter>>& characters() const {
    return characters_;
  }
  const std::vector<std::unique_ptr<MujocoObject>>& objects() const {
    return objects_;
  }
  // The clip player of character i.
  ClipPlayer& player(int i) { return *players_[i]; }
  // The clips that fit this scene's joints, by name (nullptr if none).
  const AnimationClip* FindClip(const std::string& name) const;
  const std::vector<AnimationClip>& clips() const { return clips_; }
  // Clip files in the clip folder that do not fit this scene, each with
  // the reason (e.g. a joint this scene does not have).
  const std::vector<std::string>& skipped_clips() const { return skipped_; }
  // The object whose body is `body`, or nullptr.
  MujocoObject* ObjectOfBody(int body) const;

  // Resets the simulation and the players (the viewer's backspace).
  void Reset();

 private:
  void LoadClips(const std::string& dir);

  Scene scene_;
  Stepper stepper_;
  std::vector<std::unique_ptr<MujocoCharacter>> characters_;
  std::vector<std::unique_ptr<ClipPlayer>> players_;
  std::vector<std::unique_ptr<MujocoObject>> objects_;
  std::vector<AnimationClip> clips_;
  std::vector<std::string> skipped_;
};

}  // namespace objik::sim

#endif  // OBJIK_SIM_WORLD_H_
