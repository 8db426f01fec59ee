// `objik identify`: skeleton identification (SPEC §3).
#include "commands.h"
#include "objik/exp/cli.h"
#include "objik/sim/scene.h"
#include "objik/sim/world.h"

namespace objik::exp {

int RunIdentify(const IdentifyArgs& args, std::ostream&, std::ostream& err) {
  // load first, so a bad scene is reported as such
  sim::Scene scene = sim::Scene::FromFile(args.scene);
  err << "objik identify: skeleton identification (SPEC §3) is not "
         "implemented yet (issue 3); scene '"
      << args.scene << "' loads, with "
      << sim::FindCharacterRoots(scene).size() << " candidate character(s)\n";
  return kExitRuntimeError;
}

}  // namespace objik::exp
