// `objik view` in a build configured with -DOBJIK_BUILD_VIEWER=OFF.
#include "commands.h"
#include "objik/exp/cli.h"

namespace objik::exp {

int RunView(const ViewArgs&, std::ostream&, std::ostream& err) {
  err << "objik view: this build has no viewer (configured with "
         "-DOBJIK_BUILD_VIEWER=OFF)\n";
  return kExitRuntimeError;
}

}  // namespace objik::exp
