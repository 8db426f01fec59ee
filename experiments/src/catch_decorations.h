// What the catch viewer draws of a throw (issue 6 §5: "a viewer mode throws
// on a key press and draws the prediction").
#ifndef OBJIK_EXP_SRC_CATCH_DECORATIONS_H_
#define OBJIK_EXP_SRC_CATCH_DECORATIONS_H_

#include "catcher.h"
#include "objik/sim/render/decor.h"

namespace objik::exp {

// The prediction is drawn this far ahead of now [s], in segments this long.
inline constexpr double kDrawnPrediction_s = 1.0;
inline constexpr double kDrawnPredictionStep_s = 0.02;
// The newest observations drawn.
inline constexpr int kDrawnObservations = 25;

// Appends to `decor` what `catcher` knows at time t_now: its newest
// observations (small blue spheres), the path its fit predicts from t_now
// on (a green line; none before the fit is ok), and once it has gone for
// the throw, the planned catch point (red, "catch") and the point where the
// hand waits on the path (orange, "ready"). Uses only the catcher's own
// view of the throw, never the simulator's.
void AddCatchDecorations(const Catcher& catcher, double t_now,
                         sim::Decorations* decor);

}  // namespace objik::exp

#endif  // OBJIK_EXP_SRC_CATCH_DECORATIONS_H_
