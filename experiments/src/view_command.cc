// `objik view`: the viewer on a world (window or headless).
#include <cstdio>
#include <sstream>

#include "commands.h"
#include "grasp_decorations.h"
#include "objik/exp/cli.h"
#include "objik/sim/errors.h"
#include "objik/sim/render/viewer.h"
#include "objik/sim/world.h"

namespace objik::exp {
namespace {

// Text for the selected body: which object it is and what physics does.
std::string ObjectState(const sim::World& world, int body) {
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
  text << "; interaction: none (issue 4)";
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

}  // namespace

int RunView(const ViewArgs& args, std::ostream& out, std::ostream& err) {
  if (!args.script.empty()) {
    err << "objik view: --script needs the interaction framework, which is "
           "not implemented yet (issue 4)\n";
    return kExitRuntimeError;
  }
  sim::WorldOptions options;
  options.character = args.character;
  options.mode = args.mode == "dynamic" ? sim::DriveMode::kDynamic
                                        : sim::DriveMode::kKinematic;
  std::unique_ptr<sim::World> world = sim::World::Load(args.scene, options);
  for (const std::string& skipped : world->skipped_clips()) {
    err << "objik view: skipped " << skipped << "\n";
  }
  if (!args.clip.empty() && !world->FindClip(args.clip)) {
    err << "objik view: no clip '" << args.clip << "' fits scene '"
        << args.scene << "'; playing none\n";
  }
  PlayClip(world.get(), args.clip);

  sim::ViewerOptions viewer;
  viewer.headless = args.headless;
  viewer.frames = args.frames;
  viewer.width = args.width;
  viewer.height = args.height;
  viewer.screenshot = args.screenshot;
  viewer.record = args.record;
  sim::ViewerHooks hooks;
  hooks.step = [&world] { world->stepper().Step(); };
  hooks.reset = [&world, &args] {
    world->Reset();
    PlayClip(world.get(), args.clip);
  };
  hooks.object_state = [&world](int body) { return ObjectState(*world, body); };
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
  const int code = sim::RunViewer(world->scene(), viewer, hooks);
  if (code == 0 && !args.screenshot.empty()) {
    out << "wrote " << args.screenshot << "\n";
  }
  if (code == 0 && !args.record.empty()) out << "wrote " << args.record << "\n";
  return code == 0 ? kExitOk : kExitRuntimeError;
}

}  // namespace objik::exp
