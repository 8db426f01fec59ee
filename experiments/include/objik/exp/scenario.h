// The demo scenarios (issue 4 §4, CONTRACT.md `objik run demo`): a scene,
// a script of timed interaction commands played through the framework
// (ScenarioRunner), and per-scenario checks of what makes the interaction
// right (hand on the contact point, fingers closed, no self-contact, the
// object where it should be).
#ifndef OBJIK_EXP_SCENARIO_H_
#define OBJIK_EXP_SCENARIO_H_

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "objik/exp/script_file.h"
#include "objik/ik/arm_output.h"
#include "objik/ik/framework.h"
#include "objik/ik/skeleton.h"
#include "objik/sim/world.h"

namespace objik::exp {

// The clip folder for a scene: `clips` beside it when that exists, else
// `../clips` (scenes/demo/*.xml use scenes/clips).
std::string ClipDirFor(const std::string& scene_path);

// Loads a scene for a scenario (kinematic unless `mode` says otherwise,
// clips from ClipDirFor). Throws sim::SceneError.
std::unique_ptr<sim::World> LoadScenarioWorld(
    const std::string& scene_path,
    sim::DriveMode mode = sim::DriveMode::kKinematic);

// Plays a script on a world: installs framework.Update(dt) as the stepper's
// IK update, applies each command when its time comes and drives moved
// objects and turned hinges before each step. The world must outlive it.
class ScenarioRunner {
 public:
  // Checks the script against the world (objects, clips, characters);
  // throws ScriptError naming the script line at fault.
  ScenarioRunner(sim::World* world, Script script);
  ~ScenarioRunner();
  ScenarioRunner(const ScenarioRunner&) = delete;
  ScenarioRunner& operator=(const ScenarioRunner&) = delete;

  // Applies the commands that are due, then steps the world once.
  void Step();
  // Called after every step (e.g. to record the step's timing).
  void SetAfterStep(std::function<void()> after) { after_ = std::move(after); }
  // Steps until sim time reaches t [s]; calls `each` after every step.
  void RunUntil(double t, const std::function<void()>& each = {});
  // True once the script's end time is reached.
  bool Done() const;
  // Applies one command now (its time is ignored): the viewer's keys.
  // Returns false, with the reason in last_note(), when it cannot apply.
  bool Apply(const ScriptCommand& command);
  // Forgets every interaction and drive (after World::Reset): the script
  // starts again from the beginning.
  void Restart();

  double time() const;
  // The scene's model and data (read-only, for checks).
  const mjModel* model() const { return world_->scene().model(); }
  const mjData* data() const { return world_->scene().data(); }
  sim::World& world() { return *world_; }
  const sim::World& world() const { return *world_; }
  ik::Framework& framework() { return *framework_; }
  const ik::Framework& framework() const { return *framework_; }
  const Script& script() const { return script_; }
  // The identified skeleton of character i.
  const ik::Skeleton& skeleton(int i) const { return skeletons_[i]; }
  // The output rig of character i's right or left arm (palm points).
  const ik::ArmOutputRig& rig(int i, ik::Arm arm) const {
    return rigs_[2 * i + ik::ArmIndex(arm)];
  }
  // Id of the interaction called `name` (last started), or -1.
  int InteractionId(const std::string& name) const;
  // The object called `name`, or nullptr.
  sim::MujocoObject* FindObject(const std::string& name) const;
  // True once MuJoCo reset the simulation because it diverged.
  bool unstable() const { return unstable_; }
  // What the last applied command did ("" if nothing to note).
  const std::string& last_note() const { return note_; }
  // Names of the running interactions on the object (viewer overlay).
  std::string InteractionText(const sim::MujocoObject& object) const;

 private:
  struct Drive;
  void ApplyAction(const ScriptCommand& c);
  void ApplyRelease(const ScriptCommand& c);
  void ApplyClip(const ScriptCommand& c);
  void ApplyPose(const ScriptCommand& c);
  void ApplyTurn(const ScriptCommand& c);
  void Validate() const;
  void DriveObjects();
  void RestoreCollisions(const Drive& drive);

  sim::World* world_;
  Script script_;
  std::unique_ptr<ik::Framework> framework_;
  std::vector<ik::Skeleton> skeletons_;
  std::vector<ik::ArmOutputRig> rigs_;  // (2 x characters) right, left
  std::map<std::string, int> ids_;
  std::vector<Drive> drives_;
  size_t next_ = 0;
  std::string note_;
  std::function<void()> after_;
  bool unstable_ = false;
};

// What a scenario's check found.
struct ScenarioResult {
  std::string name;
  bool pass = false;
  // measurements, in the order set (units in the key: _mm, _deg, _s)
  std::vector<std::pair<std::string, double>> measurements;
  std::string note;  // what failed, "" when it passed
  double sim_s = 0;  // simulated time

  // Sets (or replaces) a measurement.
  void Set(const std::string& key, double value);
  // A measurement, NaN when absent.
  double Get(const std::string& key) const;
  // Adds a check: `ok` false fails the scenario and appends `what` to note.
  void Require(bool ok, const std::string& what);
};

// One demo scenario: a scene, its script and its check.
struct Scenario {
  std::string name;    // e.g. "book_pickup"
  std::string scene;   // scene path relative to the source tree
  std::string script;  // script path relative to the source tree
  std::string what;    // one line for `objik list`
  // Runs the loaded script to its end and checks it.
  std::function<void(ScenarioRunner* runner, ScenarioResult* result)> check;
};

// The scenarios of issue 4 §4 that are implemented, in run order.
const std::vector<Scenario>& DemoScenarios();
// The scenario called `name`, or nullptr.
const Scenario* FindScenario(const std::string& name);

// Runs one scenario: loads its scene and script from `source_dir`, plays
// and checks it. A scene or script that does not load throws
// (sim::SceneError, ScriptError); a failed check is a result with pass =
// false. `on_step` (optional) is called after every step (timing).
ScenarioResult RunScenario(
    const Scenario& scenario, const std::string& source_dir,
    const std::function<void(sim::Stepper*)>& on_step = {});

// The `demo` experiment driver (demo_experiment.cc), for
// ExperimentRegistry::BuiltIn().
class Experiment;
std::unique_ptr<Experiment> MakeDemoExperiment();

}  // namespace objik::exp

#endif  // OBJIK_EXP_SCENARIO_H_
