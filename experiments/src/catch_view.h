// The viewer's catch mode (`objik view --catch`, issue 6 §5): seeded
// throws at the character, one per key press, what the catcher knows of
// each drawn and its outcome printed.
#ifndef OBJIK_EXP_SRC_CATCH_VIEW_H_
#define OBJIK_EXP_SRC_CATCH_VIEW_H_

#include <cstdint>
#include <ostream>

#include "catch_trial.h"
#include "objik/sim/render/decor.h"
#include "objik/sim/world.h"

namespace objik::exp {

// Drives the throws of `objik run catch` (CatchTrials, analytic IK) on a
// world the viewer steps: Throw() on a key press, Step() once per timestep.
class CatchView {
 public:
  // Throws sim::SceneError when the world has no thrown objects.
  CatchView(sim::World* world, uint64_t seed, const CatcherOptions& catcher,
            std::ostream& err);

  // Starts the next throw (ending a running one, whose outcome is printed).
  void Throw();
  // One timestep: of the running throw (printing its outcome when it is
  // over), else of the world alone.
  void Step();
  // Ends a running throw and resets the world.
  void Reset();
  // What the running throw's catcher knows (AddCatchDecorations).
  void Decorate(sim::Decorations* decor) const;
  bool running() const { return trials_.running(); }

 private:
  void Report(const CatchTrialResult& r);

  sim::World* world_;
  CatchTrials trials_;
  std::ostream& err_;
};

}  // namespace objik::exp

#endif  // OBJIK_EXP_SRC_CATCH_VIEW_H_
