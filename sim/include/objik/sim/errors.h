// MuJoCo error and warning handling: errors become exceptions, never exit().
#ifndef OBJIK_SIM_ERRORS_H_
#define OBJIK_SIM_ERRORS_H_

#include <functional>
#include <stdexcept>
#include <string>

namespace objik::sim {

// A MuJoCo error (mju_error) turned into an exception.
class MujocoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A scene or object that cannot be used (bad file, bad grip site, ...). The
// message names the file, body or site and what was expected.
class SceneError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Receives every MuJoCo warning (mju_warning) as text.
using WarningSink = std::function<void(const std::string& message)>;

// Installs the MuJoCo error handler that throws MujocoError and the warning
// handler that forwards to the current sink. Idempotent; called by every
// Scene constructor, so users rarely need it.
void InstallMujocoHandlers();

// Replaces the warning sink (default: print "objik: MuJoCo warning: ..." to
// stderr). Returns the previous sink. Not thread-safe.
WarningSink SetWarningSink(WarningSink sink);

}  // namespace objik::sim

#endif  // OBJIK_SIM_ERRORS_H_
