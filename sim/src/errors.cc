#include "objik/sim/errors.h"

#include <mujoco/mujoco.h>

#include <cstdio>
#include <utility>

namespace objik::sim {
namespace {

void PrintWarning(const std::string& message) {
  std::fprintf(stderr, "objik: MuJoCo warning: %s\n", message.c_str());
}

WarningSink& CurrentSink() {
  static WarningSink sink = PrintWarning;
  return sink;
}

void ThrowOnError(const char* message) {
  throw MujocoError(std::string("MuJoCo error: ") + message);
}

void ForwardWarning(const char* message) {
  if (CurrentSink()) CurrentSink()(message);
}

}  // namespace

void InstallMujocoHandlers() {
  mju_user_error = ThrowOnError;
  mju_user_warning = ForwardWarning;
}

WarningSink SetWarningSink(WarningSink sink) {
  InstallMujocoHandlers();
  return std::exchange(CurrentSink(), std::move(sink));
}

}  // namespace objik::sim
