// `objik view`: the viewer on a world (window or headless).
#include <GLFW/glfw3.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <sstream>

#include "catch_view.h"
#include "commands.h"
#include "grasp_decorations.h"
#include "objik/exp/cli.h"
#include "objik/exp/scenario.h"
#include "objik/sim/errors.h"
#include "objik/sim/render/viewer.h"
#include "objik/sim/world.h"

namespace objik::exp {
namespace {

// The interaction keys of the viewer (F1 lists them; scenes/demo/README.md).
constexpr const char* kKeyHelp = "G\nShift+G\nB\nH\nC\nS\nA\nN\nR\nT";
constexpr const char* kKeyActions =
    "grab the selected object (right arm)\ngrab with the left arm\n"
    "grab with both arms\nhold\ncarry (plays the carry clip)\n"
    "carry steady (upright)\ncarry as is\n"
    "re-grip on the next primitive\nrelease\nplay the throw clip";

// The script command a key stands for, on `object`; false if none.
bool KeyCommand(int key, int mods, const std::string& object,
                ScriptCommand* c) {
  c->target = object;
  c->kind = CommandKind::kAction;
  switch (key) {
    case GLFW_KEY_G:
      c->verb = "grab";
      if (mods & GLFW_MOD_SHIFT) c->arm = ik::Arm::kLeft;
      return true;
    case GLFW_KEY_B:
      c->verb = "grab";
      c->arm = ik::Arm::kBoth;
      return true;
    case GLFW_KEY_H:
      c->verb = "hold";
      c->action = ik::Action::kHold;
      return true;
    case GLFW_KEY_C:
      c->verb = "carry";
      c->action = ik::Action::kCarry;
      return true;
    case GLFW_KEY_S:
      c->verb = "carry_steady";
      c->action = ik::Action::kCarrySteady;
      return true;
    case GLFW_KEY_A:
      c->verb = "carry_as_is";
      c->action = ik::Action::kCarryAsIs;
      return true;
    case GLFW_KEY_R:
      c->verb = "release";
      c->kind = CommandKind::kRelease;
      return true;
    default:
      return false;
  }
}

// Applies a key on the selected body through the runner; true if handled.
bool HandleKey(ScenarioRunner* runner, int* primitive, int key, int mods,
               int body, std::ostream& err) {
  ScriptCommand c;
  if (key == GLFW_KEY_T) {
    c.kind = CommandKind::kPlay;
    c.verb = "play";
    c.target = "throw";
  } else {
    const sim::MujocoObject* object = runner->world().ObjectOfBody(body);
    if (!object) return false;
    if (key == GLFW_KEY_N) {
      // re-grip: end the interaction and grab the next primitive
      const int count = static_cast<int>(object->Primitives().size());
      *primitive = (*primitive + 1) % count;
      ScriptCommand release;
      release.kind = CommandKind::kRelease;
      release.verb = "release";
      release.target = object->Name();
      runner->Apply(release);
      c.verb = "grab";
      c.target = object->Name();
      c.primitive = *primitive;
    } else if (!KeyCommand(key, mods, object->Name(), &c)) {
      return false;
    }
    if (c.action == ik::Action::kCarry && runner->world().FindClip("carry")) {
      ScriptCommand play;
      play.kind = CommandKind::kPlay;
      play.target = "carry";
      play.fade = 0.5;
      runner->Apply(play);
    }
  }
  if (!runner->Apply(c))
    err << "objik view: " << c.verb << ": " << runner->last_note() << "\n";
  return true;
}

// Text for the selected body: which object it is and what physics does.
std::string ObjectState(const ScenarioRunner& runner, int body) {
  const sim::World& world = runner.world();
  const sim::MujocoObject* object = world.ObjectOfBody(body);
  if (!object) return "";
  std::ostringstream text;
  text << object->Name() << ": " << object->Primitives().size()
       << " primitive(s), ";
  if (!object->is_free()) {
    text << "jointed/fixed";
  } else if (object->carried()) {
    text << "carried (physics off)";
  } else {
    text << "free (physics on)";
  }
  text << "; interaction: " << runner.InteractionText(*object);
  return text.str();
}

void PlayClip(sim::World* world, const std::string& clip) {
  if (clip.empty()) return;
  const sim::AnimationClip* found = world->FindClip(clip);
  if (!found) return;
  for (int i = 0; i < static_cast<int>(world->characters().size()); ++i) {
    world->player(i).Play(*found, 0.0);
  }
}

constexpr const char* kCatchKeyHelp = "T";
constexpr const char* kCatchKeyActions = "throw the next object";

// Sets the hooks of the catch mode.
void UseCatchView(CatchView* view, sim::ViewerHooks* hooks) {
  hooks->step = [view] { view->Step(); };
  hooks->reset = [view] { view->Reset(); };
  hooks->key = [view](int key, int, int) {
    if (key != GLFW_KEY_T) return false;
    view->Throw();
    return true;
  };
  hooks->decorate = [view](sim::Decorations* decor) { view->Decorate(decor); };
  hooks->help_keys = kCatchKeyHelp;
  hooks->help_actions = kCatchKeyActions;
}

}  // namespace

int RunView(const ViewArgs& args, std::ostream& out, std::ostream& err) {
  sim::WorldOptions options;
  options.character = args.character;
  const bool dynamic =
      args.mode == "dynamic" || (args.catch_throws && !args.mode_given);
  options.mode =
      dynamic ? sim::DriveMode::kDynamic : sim::DriveMode::kKinematic;
  options.clip_dir = ClipDirFor(args.scene);
  options.air_drag = args.air_drag;
  std::unique_ptr<sim::World> world = sim::World::Load(args.scene, options);
  // the script (or none: the keys start interactions)
  Script script;
  if (!args.script.empty()) script = ReadScriptFile(args.script);
  ScenarioRunner runner(world.get(), std::move(script));
  int primitive = 0;
  for (const std::string& skipped : world->skipped_clips()) {
    err << "objik view: skipped " << skipped << "\n";
  }
  if (!args.clip.empty() && !world->FindClip(args.clip)) {
    err << "objik view: no clip '" << args.clip << "' fits scene '"
        << args.scene << "'; playing none\n";
  }
  // a script plays as `objik run demo` does: without the idle default
  const std::string clip =
      !args.script.empty() && args.clip == "idle" ? "" : args.clip;
  PlayClip(world.get(), clip);

  sim::ViewerOptions viewer;
  viewer.headless = args.headless;
  viewer.frames = args.frames;
  if (args.headless && args.frames == 0 && !args.script.empty()) {
    // the whole script
    viewer.frames =
        static_cast<int>(std::ceil(runner.script().end_s * sim::kViewerFps));
  }
  viewer.width = args.width;
  viewer.height = args.height;
  viewer.screenshot = args.screenshot;
  viewer.record = args.record;
  sim::ViewerHooks hooks;
  hooks.step = [&runner] { runner.Step(); };
  hooks.reset = [&runner, &world, clip] {
    runner.Restart();
    PlayClip(world.get(), clip);
  };
  hooks.object_state = [&runner](int body) {
    return ObjectState(runner, body);
  };
  hooks.key = [&runner, &primitive, &err](int key, int mods, int body) {
    return HandleKey(&runner, &primitive, key, mods, body, err);
  };
  hooks.help_keys = kKeyHelp;
  hooks.help_actions = kKeyActions;
  const std::vector<ik::Skeleton> skeletons = IdentifyAll(*world);
  for (size_t i = 0; i < skeletons.size(); ++i) {
    if (!skeletons[i].ok) {
      err << "objik view: character '" << world->characters()[i]->RootName()
          << "' not identified: " << skeletons[i].reason << "\n";
    }
  }
  hooks.decorate = [&world, &skeletons](sim::Decorations* decor) {
    AddGraspDecorations(*world, skeletons, decor);
  };
  std::unique_ptr<CatchView> catch_view;
  if (args.catch_throws) {
    try {
      CatcherOptions catcher;
      catcher.fit_drag = args.air_drag;
      catch_view = std::make_unique<CatchView>(
          world.get(), static_cast<uint64_t>(args.seed), catcher, err);
    } catch (const sim::SceneError& e) {
      err << "objik view: --catch needs the thrown objects (free bodies "
             "ball, bottle, book and card, as in scenes/catch.xml): "
          << e.what() << "\n";
      return kExitRuntimeError;
    }
    UseCatchView(catch_view.get(), &hooks);
    if (args.headless) catch_view->Throw();
  }
  const int code = sim::RunViewer(world->scene(), viewer, hooks);
  if (code == 0 && !args.screenshot.empty()) {
    out << "wrote " << args.screenshot << "\n";
  }
  if (code == 0 && !args.record.empty()) out << "wrote " << args.record << "\n";
  return code == 0 ? kExitOk : kExitRuntimeError;
}

}  // namespace objik::exp
