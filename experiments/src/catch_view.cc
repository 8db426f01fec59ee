// The viewer's catch mode (catch_view.h).
#include "catch_view.h"

#include "catch_decorations.h"

namespace objik::exp {

CatchView::CatchView(sim::World* world, uint64_t seed,
                     const CatcherOptions& catcher, std::ostream& err)
    : world_(world),
      trials_(world, sim::ThrowOptions{}, seed, catcher,
              ik::IkMethod::kAnalytic),
      err_(err) {}

void CatchView::Throw() {
  if (trials_.running()) Report(trials_.End());
  trials_.Begin();
}

void CatchView::Step() {
  if (!trials_.running()) {
    world_->stepper().Step();
  } else if (!trials_.Advance([](sim::Stepper* s) { s->Step(); })) {
    Report(trials_.End());
  }
}

void CatchView::Reset() {
  if (trials_.running()) trials_.End();
  world_->Reset();
}

void CatchView::Decorate(sim::Decorations* decor) const {
  if (trials_.running() && trials_.catcher() != nullptr) {
    AddCatchDecorations(*trials_.catcher(), world_->stepper().time(), decor);
  }
}

void CatchView::Report(const CatchTrialResult& r) {
  err_ << "objik view: throw " << r.thrown.index << " (" << r.object << ", "
       << (r.thrown.catchable ? "catchable" : "not catchable") << "): "
       << (r.held        ? "caught and held"
           : r.attempted ? "missed (" + r.end_phase + ")"
                         : "not attempted")
       << "\n";
}

}  // namespace objik::exp
