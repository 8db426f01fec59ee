// The integrator finding, the perception model and the thrower (issue 6).
#include "objik/sim/throws.h"

#include <gtest/gtest.h>

#include <cmath>

#include "objik/sim/errors.h"
#include "objik/sim/mj_math.h"
#include "objik/sim/world.h"
#include "sim/mujoco_fixture.h"

namespace objik::sim {
namespace {

using testing::MujocoTest;

// A free ball in empty space: gravity only, no contacts, no damping.
constexpr char kFreeBall[] = R"(
<mujoco>
  <option timestep="0.002"/>
  <worldbody>
    <body name="ball" pos="0 0 2">
      <freejoint/>
      <geom type="sphere" size="0.037" mass="0.145" contype="0" conaffinity="0"/>
    </body>
  </worldbody>
</mujoco>)";

// MuJoCo 2.2.2's Euler step is semi-implicit: v += dt g, then x += dt v.
TEST_F(MujocoTest, EulerIsSemiImplicitAndDepartsFromTheParabola) {
  Scene& scene = Load(kFreeBall);
  mjModel* m = scene.model();
  mjData* d = scene.data();
  ASSERT_EQ(m->opt.integrator, mjINT_EULER);
  const ik::Vec3 p0(0, 0, 2), v0(5, 1, 4), g(0, 0, -9.81);
  FromVec3(v0, d->qvel);
  mj_forward(m, d);
  ik::Vec3 p = p0, v = v0;
  double max_recurrence_err = 0;
  double bias_at_800ms = 0;
  for (int n = 1; n <= 500; ++n) {
    mj_step(m, d);
    v += m->opt.timestep * g;
    p += m->opt.timestep * v;
    max_recurrence_err =
        std::max(max_recurrence_err, glm::length(ToVec3(d->qpos) - p));
    if (n == 400) {
      const double t = d->time;
      const ik::Vec3 parabola = p0 + t * v0 + 0.5 * t * t * g;
      bias_at_800ms = glm::length(ToVec3(d->qpos) - parabola);
    }
  }
  EXPECT_LT(max_recurrence_err, 1e-12);
  EXPECT_LT(glm::length(ToVec3(d->qvel) - v), 1e-12);
  // ½ g dt t = 7.848 mm at 0.8 s
  EXPECT_NEAR(bias_at_800ms, 0.5 * 9.81 * 0.002 * 0.8, 1e-12);
  RecordProperty("parabola_bias_mm_at_800ms",
                 std::to_string(bias_at_800ms * 1e3));
}

TEST_F(MujocoTest, ObserverDeliversGroundTruthEveryStepByDefault) {
  Scene& scene = Load(kFreeBall);
  ObjectObserver observer(&scene, "ball");
  ik::ObservationWindow window(16);
  for (int n = 0; n < 10; ++n) {
    EXPECT_EQ(observer.Update(&window), 1);
    EXPECT_EQ(window.newest().t, scene.data()->time);
    EXPECT_EQ(window.newest().p_WO, ToVec3(scene.data()->qpos));
    mj_step(scene.model(), scene.data());
  }
}

TEST_F(MujocoTest, ObserverSamplesAtItsRateAndDeliversLate) {
  Scene& scene = Load(kFreeBall);
  ObserverOptions options;
  options.rate_hz = 50;
  options.latency_ms = 100;
  ObjectObserver observer(&scene, "ball", options);
  ik::ObservationWindow window(64);
  std::vector<ik::Vec3> truth;  // qpos at every step
  for (int n = 0; n <= 300; ++n) {
    truth.push_back(ToVec3(scene.data()->qpos));
    const int got = observer.Update(&window);
    if (got > 0) {
      // capture time = now − latency, and the pose of that time
      const ik::Observation& o = window.newest();
      EXPECT_NEAR(scene.data()->time - o.t, 0.100, 1e-9);
      EXPECT_EQ(o.p_WO, truth[static_cast<size_t>(std::lround(o.t / 0.002))]);
    }
    mj_step(scene.model(), scene.data());
  }
  // captures at 0, 20, ..., 500 ms delivered by 600 ms: 26
  ASSERT_EQ(window.size(), 26);
  for (int i = 1; i < window.size(); ++i) {
    EXPECT_NEAR(window[i].t - window[i - 1].t, 0.02, 1e-9);
  }
}

TEST_F(MujocoTest, ObserverNoiseIsSeededGaussian) {
  Scene& scene = Load(kFreeBall);
  ObserverOptions options;
  options.noise_mm = 5;
  ik::ObservationWindow a(2000), b(2000);
  ObjectObserver first(&scene, "ball", options),
      second(&scene, "ball", options);
  double sum_sq = 0;
  for (int n = 0; n < 2000; ++n) {
    first.Update(&a);
    second.Update(&b);
    EXPECT_EQ(a.newest().p_WO, b.newest().p_WO);  // same seed, same noise
    sum_sq += std::pow(a.newest().p_WO.x - scene.data()->qpos[0], 2);
    mj_step(scene.model(), scene.data());
  }
  EXPECT_NEAR(std::sqrt(sum_sq / 2000) * 1e3, 5.0, 0.25);
}

TEST_F(MujocoTest, ObserverRejectsBadOptions) {
  Scene& scene = Load(kFreeBall);
  ObserverOptions bad;
  bad.latency_ms = -1;
  EXPECT_THROW(ObjectObserver(&scene, "ball", bad), SceneError);
  EXPECT_THROW(ObjectObserver(&scene, "no_such_body"), SceneError);
}

TEST_F(MujocoTest, ThrowsStartFarFlyLongEnoughAndKeepTheShare) {
  Scene& scene = LoadFile("scenes/catch.xml");
  ThrowOptions options;
  options.catchable_share = 0.7;
  Thrower thrower(&scene, options, 42);
  Thrower twin(&scene, options, 42);
  int catchable = 0;
  for (int i = 0; i < 100; ++i) {
    const Throw t = thrower.Next();
    const Throw u = twin.Next();
    EXPECT_EQ(t.p_WO, u.p_WO);  // same seed, same throws
    EXPECT_EQ(t.v_WO, u.v_WO);
    EXPECT_EQ(t.w_W, u.w_W);
    EXPECT_EQ(t.object, u.object);
    const double d = std::hypot(t.p_WO.x, t.p_WO.y);
    EXPECT_GE(d, 2.0);
    EXPECT_LE(d, 5.0);
    EXPECT_GE(t.flight_s, 0.5 - 1e-9);
    EXPECT_LE(t.flight_s, 1.2 + 1e-9);
    EXPECT_EQ(t.catchable, t.clearance_m <= 0) << "throw " << i;
    if (!t.catchable) {
      EXPECT_GE(t.clearance_m, options.miss_margin_m - 1e-9);
    }
    catchable += t.catchable;
  }
  // shuffled bags of 20 with 14 catchable each: exactly 70 % per 100
  EXPECT_EQ(catchable, 70);
  Thrower other(&scene, options, 43);
  EXPECT_NE(other.Next().p_WO, Thrower(&scene, options, 42).Next().p_WO);
}

// The label (issue 6 §1, throws.h): a catchable throw enters the envelope
// at a speed the hand can match there (ik::MatchableJob with the options'
// limits); asking the hand for twice its acceleration makes fewer of the
// same geometric throws catchable, never more.
TEST_F(MujocoTest, CatchableThrowsPassWhereTheHandCanMatchTheirSpeed) {
  Scene& scene = LoadFile("scenes/catch.xml");
  ThrowOptions options;
  options.catchable_share = 1.0;
  Thrower thrower(&scene, options, 7);
  const ReachEnvelope& envelope = thrower.envelope();
  EXPECT_NEAR(envelope.forward_W.x, 1, 1e-6);  // the character faces +x
  int weaker_catchable = 0;
  for (int i = 0; i < 30; ++i) {
    const Throw t = thrower.Next();
    ASSERT_TRUE(t.catchable);
    EXPECT_TRUE(t.enters);
    const ik::BallisticPath path = thrower.PathOf(t, 0.0);
    ik::MatchableJob job;
    job.path = &path;
    job.arms = envelope.arms;
    job.forward_W = envelope.forward_W;
    job.t_earliest_start = options.reaction_s;
    job.t_end = t.flight_s + options.label_tail_s;
    job.limits = options.limits;
    EXPECT_TRUE(job.Run()) << "throw " << i;
    job.limits.max_accel_mps2 /= 2;
    job.limits.stop_accel_mps2 /= 2;
    weaker_catchable += job.Run();
  }
  EXPECT_LT(weaker_catchable, 30);
}

TEST_F(MujocoTest, ThrowerRejectsAnObjectWithItsMassOffCentre) {
  Scene& scene = Load(R"(
<mujoco>
  <worldbody>
    <body name="r_upper_arm" pos="0 -0.2 1.4"/>
    <body name="l_upper_arm" pos="0 0.2 1.4"/>
    <body name="lopsided" pos="3 0 1">
      <freejoint/>
      <geom type="sphere" size="0.03" pos="0.02 0 0" mass="0.1"/>
    </body>
  </worldbody>
</mujoco>)");
  ThrowOptions options;
  options.objects = {"lopsided"};
  EXPECT_THROW(Thrower(&scene, options, 1), SceneError);
  options.objects = {"r_upper_arm"};
  EXPECT_THROW(Thrower(&scene, options, 1), SceneError);
}

// True if any contact involves `body`.
bool Touches(const mjModel* m, const mjData* d, int body) {
  for (int i = 0; i < d->ncon; ++i) {
    if (m->geom_bodyid[d->contact[i].geom1] == body ||
        m->geom_bodyid[d->contact[i].geom2] == body) {
      return true;
    }
  }
  return false;
}

// Simulated flights hit their target exactly and agree with their label
// (up to the first contact: a catchable throw flies on into the body, an
// uncatchable one may land before the end of the label's tail).
TEST_F(MujocoTest, ThrowLabelsAgreeWithTheSimulatedFlights) {
  Scene& scene = LoadFile("scenes/catch.xml");
  const mjModel* m = scene.model();
  ThrowOptions options;
  Thrower thrower(&scene, options, 5);
  const ReachEnvelope& envelope = thrower.envelope();
  int early_contacts = 0;
  for (int k = 0; k < 40; ++k) {
    const Throw t = thrower.Next();
    const double t_release = thrower.Launch(t);
    const mjtNum* qpos =
        scene.data()->qpos + m->jnt_qposadr[m->body_jntadr[t.body]];
    const int arrival = static_cast<int>(std::lround(t.flight_s / 0.002));
    const int steps = static_cast<int>(
        std::lround((t.flight_s + options.label_tail_s) / 0.002));
    double clearance = envelope.Clearance(t.p_WO);
    double t_contact = -1;
    for (int n = 1; n <= steps; ++n) {
      mj_step(scene.model(), scene.data());
      if (Touches(m, scene.data(), t.body)) {
        t_contact = scene.data()->time - t_release;
        break;
      }
      clearance = std::min(clearance, envelope.Clearance(ToVec3(qpos)));
      if (n == arrival) {
        EXPECT_LT(glm::length(ToVec3(qpos) - t.p_W_target), 1e-9) << k;
      }
    }
    if (t_contact < 0) {
      EXPECT_NEAR(clearance, t.clearance_m, 1e-3) << "throw " << k;
    } else if (t.catchable) {
      EXPECT_LT(t.enter_s, t_contact) << "throw " << k;  // entered first
      EXPECT_LE(clearance, 1e-3) << "throw " << k;
    } else {
      EXPECT_GE(clearance, options.miss_margin_m - 1e-3) << "throw " << k;
    }
    early_contacts += t_contact >= 0 && t_contact < t.flight_s;
  }
  // the object reaches its target untouched (bar the odd graze of an arm)
  EXPECT_LE(early_contacts, 4);
}

// --air-drag (issue 6 §1): the scene filled with air, so MuJoCo's fluid
// forces slow a thrown ball; without it the scene's own medium (none).
TEST(WorldOptions, AirDragFillsTheSceneWithAirAndSlowsAThrownBall) {
  ik::Vec3 landed[2];
  for (int drag = 0; drag < 2; ++drag) {
    WorldOptions options;
    options.air_drag = drag == 1;
    std::unique_ptr<World> world = World::Load(
        std::string(OBJIK_SOURCE_DIR) + "/scenes/catch.xml", options);
    const mjModel* m = world->scene().model();
    EXPECT_EQ(m->opt.density, drag ? kAirDensity_kgpm3 : 0.0);
    EXPECT_EQ(m->opt.viscosity, drag ? kAirViscosity_Pas : 0.0);
    mjData* d = world->scene().data();
    const int body = world->scene().BodyId("ball");
    const int qpos = m->jnt_qposadr[m->body_jntadr[body]];
    const int dof = m->jnt_dofadr[m->body_jntadr[body]];
    FromVec3(ik::Vec3(-3, 3, 2.5), d->qpos + qpos);  // high above the table
    FromVec3(ik::Vec3(6, 0, 2), d->qvel + dof);
    for (int n = 0; n < 250; ++n) mj_step(m, d);  // 0.5 s
    landed[drag] = ToVec3(d->qpos + qpos);
  }
  // air slows the ball along its flight by centimetres in half a second
  EXPECT_GT(landed[0].x - landed[1].x, 0.01);
}

}  // namespace
}  // namespace objik::sim
