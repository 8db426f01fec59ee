// `objik run catch` (issue 6 §4-5): a throw in dynamic mode end to end, and
// the seeded regression check against results/baseline/catch.summary.json.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <glm/geometric.hpp>
#include <sstream>
#include <string>

#include "../../experiments/src/catch_decorations.h"
#include "../../experiments/src/catch_trial.h"
#include "../../experiments/src/catch_view.h"
#include "objik/exp/experiment.h"
#include "objik/exp/results_io.h"

namespace objik::exp {
namespace {

namespace fs = std::filesystem;

std::unique_ptr<sim::World> DynamicCatchWorld() {
  sim::WorldOptions options;
  options.mode = sim::DriveMode::kDynamic;
  return sim::World::Load(std::string(OBJIK_SOURCE_DIR) + "/scenes/catch.xml",
                          options);
}

std::unique_ptr<sim::World> KinematicCatchWorld() {
  sim::WorldOptions options;
  options.mode = sim::DriveMode::kKinematic;
  return sim::World::Load(std::string(OBJIK_SOURCE_DIR) + "/scenes/catch.xml",
                          options);
}

// A stepper callback that steps, then calls f(catcher, time) while the
// catcher reaches.
template <typename F>
std::function<void(sim::Stepper*)> WhileReaching(const CatchTrials& trials,
                                                 F f) {
  return [&trials, f](sim::Stepper* s) mutable {
    s->Step();
    const Catcher& c = *trials.catcher();
    if (c.phase() == CatchPhase::kReaching) f(c, s->time());
  };
}

// The run's catcher (catch_experiment.cc): no lead, the joint drive's
// feed-forward follows the moving target.
CatcherOptions DynamicCatcher(sim::World* world) {
  (void)world;
  return CatcherOptions{};
}

// Seed 1's throws 0-1 (as in the baseline): 0 is a catchable ball, 1 an
// uncatchable throw. The ball is caught in dynamic mode within the issue's
// tolerances (palm within 20 mm of the contact, under 1 m/s relative to
// the ball at the closing) and held for 0.5 s; the miss is not gone for.
TEST(CatchTrials, CatchesAndHoldsABallInDynamicMode) {
  std::unique_ptr<sim::World> world = DynamicCatchWorld();
  CatchTrials trials(world.get(), sim::ThrowOptions{}, 1,
                     DynamicCatcher(world.get()), ik::IkMethod::kAnalytic);
  const auto step = [](sim::Stepper* s) { s->Step(); };
  const CatchTrialResult r = trials.RunNext(step);
  EXPECT_EQ(r.object, "ball");
  ASSERT_TRUE(r.thrown.catchable);
  ASSERT_TRUE(r.attempted);
  EXPECT_FALSE(r.aborted);
  EXPECT_TRUE(r.closed);
  EXPECT_GE(r.grab_s, ik::kMinCatchGrab_s);
  EXPECT_GE(r.reaction_ms, 1e3 * ik::kCatchReaction_s - 1e-6);
  EXPECT_GE(r.margin_mm, 0);
  EXPECT_GT(r.approach_cos, 0);          // the palm toward the incoming ball
  EXPECT_LT(r.pred_err_300ms_mm, 1e-6);  // ground truth: exact
  // a catch is counted only within the tolerances
  EXPECT_EQ(r.caught, r.palm_err_mm <= 20 && r.rel_speed_mps < 1);
  EXPECT_TRUE(r.caught) << "palm " << r.palm_err_mm << " mm, rel speed "
                        << r.rel_speed_mps << " m/s";
  EXPECT_TRUE(r.held);
  // the ramp to the ball's speed asks the shoulder for more than its
  // motors give for a few steps (catch.csv's saturated_ms)
  EXPECT_GT(r.saturated_ms, 0);
  EXPECT_LT(r.saturated_ms, 1e3 * r.grab_s);
  const CatchTrialResult miss = trials.RunNext(step);
  EXPECT_FALSE(miss.thrown.catchable);
  EXPECT_FALSE(miss.attempted);  // no false attempt
  // catch.csv's refused_by: why (here: its corridor leaves the reach)
  EXPECT_EQ(r.refused_by, "none");
  EXPECT_EQ(miss.refused_by, "reach");
}

// Kinematic mode too: the caught ball stays in the closed hand, and the
// hand on its path. (Before, the catcher went on fitting the observations
// of the ball in the hand as a flight: the proxy turned with that fit, the
// held arm jumped 73 mm in a step and the carried ball left the palm.)
// The judged speed is the palm's relative to the object's material at the
// contact: a palm riding with the face of a spinning book (10 rad/s, the
// face 85 mm off the centre) moves with it, though 0.85 m/s off the
// centre's velocity.
TEST(CatchJudge, MeasuresTheSpeedAtTheContactOfASpinningObject) {
  const ik::Vec3 v_WO(-5, 0, 1), w_W(0, 0, 10);
  const ik::Vec3 p_WO(0.4, -0.2, 1.3), p_WC = p_WO + ik::Vec3(0.085, 0, 0);
  const ik::Vec3 v_face = v_WO + ik::Vec3(0, 0.85, 0);
  EXPECT_NEAR(RelativeSpeedAtContact(v_face, v_WO, w_W, p_WO, p_WC), 0, 1e-12);
  EXPECT_NEAR(RelativeSpeedAtContact(v_WO, v_WO, w_W, p_WO, p_WC), 0.85, 1e-12);
  // without spin the contact moves with the centre
  EXPECT_NEAR(RelativeSpeedAtContact(v_WO + ik::Vec3(0.3, 0.4, 0), v_WO,
                                     ik::Vec3(0.0), p_WO, p_WC),
              0.5, 1e-12);
}

TEST(CatchTrials, HoldsTheCaughtBallInKinematicModeToo) {
  std::unique_ptr<sim::World> world = KinematicCatchWorld();
  CatchTrials trials(world.get(), sim::ThrowOptions{}, 1, CatcherOptions{},
                     ik::IkMethod::kAnalytic);
  const CatchTrialResult r = trials.RunNext([](sim::Stepper* s) { s->Step(); });
  EXPECT_EQ(r.object, "ball");
  ASSERT_TRUE(r.caught) << "palm " << r.palm_err_mm << " mm";
  EXPECT_LT(r.palm_err_mm, 1e-6);           // kinematic: exact
  EXPECT_TRUE(std::isnan(r.saturated_ms));  // no motors drive the arm
  EXPECT_TRUE(r.held) << "hold error " << r.hold_err_mm_max << " mm";
  EXPECT_LT(r.hold_err_mm_max, 1e-6);
  EXPECT_TRUE(r.hold_arm_reached);
}

// The open hand keeps its side gap (lateral_m on its back-of-hand side)
// through the ramp and closes it only once it moves with the ball, over
// the last max(match window, √(6 lateral_m / max accel)) before the
// closing: the ball is not run into the fingers along the path. (Before,
// the gap closed over the ramp, while the ball still caught up with the
// hand at up to 0.6 m/s; kinematic catches of bottles and books touched a
// finger 40-80 ms early and were knocked away.)
TEST(CatchTrials, ClosesTheSideGapOnlyOnceTheHandMovesWithTheBall) {
  std::unique_ptr<sim::World> world = KinematicCatchWorld();
  const CatcherOptions catcher;
  CatchTrials trials(world.get(), sim::ThrowOptions{}, 1, catcher,
                     ik::IkMethod::kAnalytic);
  double ramp_gap_min = INFINITY, ramp_gap_max = 0, last_gap = INFINITY;
  int ramp_samples = 0;
  // the proxy as each step's IK update placed it
  const auto step = WhileReaching(trials, [&](const Catcher& c, double t) {
    const ik::CatchSchedule& plan = c.plan().schedule;
    const ik::Vec3 on_path = c.fit().Predict(plan.Sigma(t)).p_WO;
    const double gap = glm::length(c.proxy()->Position() - on_path);
    const double span =
        std::sqrt(6 * catcher.lateral_m / catcher.lateral_accel_mps2);
    if (t > plan.t_arm && t < plan.t_catch - span - 1e-3) {
      ramp_gap_min = std::min(ramp_gap_min, gap);
      ramp_gap_max = std::max(ramp_gap_max, gap);
      ++ramp_samples;
    }
    last_gap = gap;
  });
  const CatchTrialResult r = trials.RunNext(step);
  EXPECT_EQ(r.object, "ball");
  ASSERT_GT(r.approach_cos, 0);  // no extra clearance ahead of the ball
  EXPECT_GT(ramp_samples, 10);
  EXPECT_NEAR(ramp_gap_min, catcher.lateral_m, 1e-3);
  EXPECT_NEAR(ramp_gap_max, catcher.lateral_m, 1e-3);
  EXPECT_LT(last_gap, 1e-3);  // closed by the closing
  EXPECT_TRUE(r.held);
}

// A box's proxy holds the rotation predicted at the catch (the one the grip
// check passed) until half the ramp is left, then turns to the book's own
// smoothly and has it at the closing. Seed 1's throw 3 is a book.
TEST(CatchTrials, TurnsABoxWithTheObjectOnlyLate) {
  std::unique_ptr<sim::World> world = KinematicCatchWorld();
  const CatcherOptions catcher;
  CatchTrials trials(world.get(), sim::ThrowOptions{}, 1, catcher,
                     ik::IkMethod::kAnalytic);
  const auto plain = [](sim::Stepper* s) { s->Step(); };
  for (int i = 0; i < 3; ++i) trials.RunNext(plain);
  const auto angle_deg = [](const ik::Quat& a, const ik::Quat& b) {
    return 2 * std::acos(std::min(1.0, std::abs(glm::dot(a, b)))) * 180 / M_PI;
  };
  double early_max = -1, last_off = -1, step_max = 0;
  double turned_max = 0;  // the object's own turn while the proxy held
  ik::Quat prev(0, 0, 0, 0);
  const auto step = WhileReaching(trials, [&](const Catcher& c, double t) {
    const ik::CatchSchedule& plan = c.plan().schedule;
    const ik::Quat R = c.proxy()->Rotation();
    const ik::Quat at_catch =
        glm::normalize(c.fit().Predict(plan.t_catch).q_WO);
    const ik::Quat own = glm::normalize(c.fit().Predict(plan.Sigma(t)).q_WO);
    const double t0 =
        plan.match() - catcher.turn_share * (plan.match() - plan.t_arm);
    if (t < t0) {
      early_max = std::max(early_max, angle_deg(R, at_catch));
      turned_max = std::max(turned_max, angle_deg(own, at_catch));
    }
    if (prev.w != 0 || prev.x != 0) {
      step_max = std::max(step_max, angle_deg(R, prev));
    }
    prev = R;
    last_off = angle_deg(R, own);
  });
  const CatchTrialResult r = trials.RunNext(step);
  ASSERT_EQ(r.object, "book");
  ASSERT_TRUE(r.attempted);
  EXPECT_GE(early_max, 0);
  EXPECT_LT(early_max, 1e-3);
  EXPECT_GT(turned_max, 10);  // the book does turn meanwhile
  EXPECT_LT(last_off, 5);     // nearly its own rotation by the last step
  EXPECT_LT(step_max, 5);     // and no jump on the way
}

// A throw run in pieces (Begin, Advance, End: the viewer's way) is the
// throw RunNext runs: the same record, step for step.
TEST(CatchTrials, AThrowInPiecesIsTheThrowRunNextRuns) {
  std::unique_ptr<sim::World> whole = DynamicCatchWorld();
  std::unique_ptr<sim::World> pieces = DynamicCatchWorld();
  CatchTrials a(whole.get(), sim::ThrowOptions{}, 1, CatcherOptions{},
                ik::IkMethod::kAnalytic);
  CatchTrials b(pieces.get(), sim::ThrowOptions{}, 1, CatcherOptions{},
                ik::IkMethod::kAnalytic);
  int steps = 0;
  const auto step = [&steps](sim::Stepper* s) {
    s->Step();
    ++steps;
  };
  const CatchTrialResult r = a.RunNext(step);
  const int whole_steps = steps;
  steps = 0;
  EXPECT_FALSE(b.running());
  b.Begin();
  EXPECT_TRUE(b.running());
  while (b.Advance(step)) {
  }
  EXPECT_FALSE(b.Advance(step));  // over: no more steps
  const CatchTrialResult p = b.End();
  EXPECT_FALSE(b.running());
  EXPECT_EQ(steps, whole_steps);
  EXPECT_EQ(p.object, r.object);
  EXPECT_EQ(p.held, r.held);
  EXPECT_EQ(p.palm_err_mm, r.palm_err_mm);
  EXPECT_EQ(p.rel_speed_mps, r.rel_speed_mps);
  EXPECT_EQ(p.reaction_ms, r.reaction_ms);
  EXPECT_EQ(p.path.size(), r.path.size());
  EXPECT_EQ(p.end_phase, r.end_phase);
}

// What the viewer draws of a throw: the catcher's observations, its
// prediction along the flight (exact with ground truth: the drawn path
// is where the object then is), the catch and ready points once it goes.
TEST(CatchDecorations, DrawTheObservationsThePredictionAndThePlan) {
  std::unique_ptr<sim::World> world = DynamicCatchWorld();
  CatchTrials trials(world.get(), sim::ThrowOptions{}, 1, CatcherOptions{},
                     ik::IkMethod::kAnalytic);
  const auto step = [](sim::Stepper* s) { s->Step(); };
  trials.Begin();
  sim::Decorations before;
  AddCatchDecorations(*trials.catcher(), 0, &before);
  EXPECT_TRUE(before.spheres.empty());  // nothing seen yet
  EXPECT_TRUE(before.segments.empty());
  // to 0.1 s after the release (the settling rest is 0.1 s)
  const sim::Stepper& stepper = world->stepper();
  while (stepper.time() < 0.2 && trials.Advance(step)) {
  }
  const double t = stepper.time();
  sim::Decorations now;
  AddCatchDecorations(*trials.catcher(), t, &now);
  ASSERT_TRUE(trials.catcher()->fit().ok());
  EXPECT_EQ(now.spheres.size(), static_cast<size_t>(kDrawnObservations));
  ASSERT_EQ(now.segments.size(),
            static_cast<size_t>(kDrawnPrediction_s / kDrawnPredictionStep_s));
  const ik::Vec3 drawn = now.segments[5].to;  // 0.12 s ahead
  const sim::MujocoObject* ball =
      world->ObjectOfBody(world->scene().BodyId("ball"));
  while (stepper.time() < t + 6 * kDrawnPredictionStep_s - 1e-9) {
    ASSERT_TRUE(trials.Advance(step));
  }
  EXPECT_LT(glm::length(ball->Position() - drawn), 1e-6);
  while (!trials.catcher()->attempted() && trials.Advance(step)) {
  }
  sim::Decorations going;
  AddCatchDecorations(*trials.catcher(), stepper.time(), &going);
  ASSERT_GE(going.spheres.size(), 2u);
  EXPECT_EQ(going.spheres[going.spheres.size() - 2].label, "catch");
  EXPECT_EQ(going.spheres.back().label, "ready");
  EXPECT_EQ(going.spheres[going.spheres.size() - 2].p_W,
            trials.catcher()->plan().p_WC_catch);
  trials.End();
}

// The viewer's catch mode: a key press throws, the steps carry the throw
// to its end, and its outcome is printed (seed 1's first throw, a ball,
// is caught and held); between throws the world steps on its own.
TEST(CatchView, ThrowsStepsAndReportsTheOutcome) {
  std::unique_ptr<sim::World> world = DynamicCatchWorld();
  std::ostringstream err;
  CatchView view(world.get(), 1, CatcherOptions{}, err);
  EXPECT_FALSE(view.running());
  view.Throw();
  ASSERT_TRUE(view.running());
  int steps = 0;
  while (view.running() && steps < 2000) {
    view.Step();
    ++steps;
  }
  EXPECT_FALSE(view.running());
  EXPECT_EQ(err.str(),
            "objik view: throw 0 (ball, catchable): caught and held\n");
  const double t = world->stepper().time();
  view.Step();
  EXPECT_GT(world->stepper().time(), t);
}

// Higher is better for the success figures and the diagnostic fractions.
BaselineRule CatchRule(const std::string& metric) {
  BaselineRule rule = DefaultBaselineRule(metric);
  const std::string suffix = "_fraction";
  if (metric.size() > suffix.size() &&
      metric.compare(metric.size() - suffix.size(), suffix.size(), suffix) ==
          0) {
    rule.better = Better::kHigher;
  }
  return rule;
}

// `objik run catch --seed 1 --trials N [--air-drag]` into a fresh
// temporary `folder`; its summary.
Summary RunCatch(const std::string& folder, int trials, bool air_drag) {
  const fs::path out = fs::temp_directory_path() / folder;
  fs::remove_all(out);
  RunConfig config;
  config.experiment = "catch";
  config.scene = std::string(OBJIK_SOURCE_DIR) + "/scenes/catch.xml";
  config.seed = 1;
  config.trials = trials;
  config.air_drag = air_drag;
  config.out_dir = out.string();
  std::ostringstream ignored;
  EXPECT_EQ(RunExperiments(ExperimentRegistry::BuiltIn(), config,
                           OBJIK_SOURCE_DIR, ignored, ignored),
            0);
  return ReadSummary(out / "catch.summary.json");
}

// `objik run catch --trials 10 --seed 1` against the committed baseline.
TEST(CatchExperiment, MatchesTheBaselineSummary) {
  const Summary current = RunCatch("objik_catch_regression", 10, false);
  const Summary baseline = ReadSummary(fs::path(OBJIK_SOURCE_DIR) /
                                       "results/baseline/catch.summary.json");
  ASSERT_NE(current.config.Find("mode"), nullptr);
  EXPECT_EQ(current.config.Find("mode")->Csv(), "dynamic");
  for (const Regression& r :
       CompareWithBaseline(current, baseline, CatchRule)) {
    ADD_FAILURE() << Describe("catch", r);
  }
  // every catchable throw is attempted or refused for one reason
  double shares = 0;
  for (const char* key :
       {"attempt_fraction", "refused_unseen_fraction", "refused_time_fraction",
        "refused_reach_fraction", "refused_grip_fraction",
        "refused_approach_fraction", "refused_uncertain_fraction"}) {
    const double* share = current.metrics.Find(key);
    ASSERT_NE(share, nullptr) << key;
    shares += *share;
  }
  EXPECT_NEAR(shares, 1, 1e-9);
}

// --air-drag: the run's world is filled with air and the summary says so.
// (The drag term of the fit:
// Fit.WithDragFitsAConstantExtraAccelerationExactly.)
TEST(CatchExperiment, AirDragFillsTheWorldAndIsRecorded) {
  const Summary summary = RunCatch("objik_catch_air_drag", 2, true);
  ASSERT_NE(summary.config.Find("air_drag"), nullptr);
  EXPECT_EQ(summary.config.Find("air_drag")->Csv(), "1");
  RunConfig config;  // the run's world
  config.scene = std::string(OBJIK_SOURCE_DIR) + "/scenes/catch.xml";
  config.air_drag = true;
  EXPECT_EQ(config.LoadWorld()->scene().model()->opt.density,
            sim::kAirDensity_kgpm3);
}

TEST(CatchExperiment, FailsCleanlyOnABadScene) {
  RunConfig config;
  config.experiment = "catch";
  config.scene = "no/such/scene.xml";
  config.trials = 1;
  config.out_dir = (fs::temp_directory_path() / "objik_catch_bad").string();
  std::ostringstream out, err;
  EXPECT_ANY_THROW(RunExperiments(ExperimentRegistry::BuiltIn(), config,
                                  OBJIK_SOURCE_DIR, out, err));
}

}  // namespace
}  // namespace objik::exp
