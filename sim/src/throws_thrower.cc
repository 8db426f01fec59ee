// Thrower: seeded throws toward the character (issue 6 §1).
#include <algorithm>
#include <cmath>

#include "objik/sim/errors.h"
#include "objik/sim/mj_math.h"
#include "objik/sim/throws.h"

namespace objik::sim {
namespace {

// Draws per throw before giving up on a label (never reached in practice).
constexpr int kMaxDraws = 10000;
// Catchable targets: in front of the body, not too close to the shoulder.
constexpr double kMinTargetX = 0.2;        // [m]
constexpr double kMaxTargetX = 0.6;        // [m]
constexpr double kMinShoulderDist = 0.25;  // [m]
// Uncatchable targets: how far the box around the character extends.
constexpr double kMissBoxY = 2.0;  // |y| <= [m]
constexpr double kMissMinZ = 0.3;  // [m]
constexpr double kMissMaxZ = 2.8;  // [m]
// Centre of mass offset still taken as "at the body origin" [m].
constexpr double kComTolerance = 1e-9;

// A uniformly random rotation (normalised 4D Gaussian).
ik::Quat RandomRotation(std::mt19937_64* rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  const double w = n(*rng), x = n(*rng), y = n(*rng), z = n(*rng);
  return glm::normalize(ik::Quat(w, x, y, z));
}

// A uniformly random unit vector.
ik::Vec3 RandomDirection(std::mt19937_64* rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  ik::Vec3 v(0.0);
  while (glm::length(v) < 1e-6) v = ik::Vec3(n(*rng), n(*rng), n(*rng));
  return glm::normalize(v);
}

}  // namespace

Thrower::Thrower(Scene* scene, const ThrowOptions& options, uint64_t seed)
    : scene_(scene),
      options_(options),
      rng_(seed),
      envelope_(ShoulderEnvelope(*scene, options.reach_radius_m)) {
  Validate();
  const mjModel* m = scene->model();
  for (const std::string& name : options_.objects) {
    const int body = scene->BodyId(name);
    const int jnt = m->body_jntadr[body];
    const auto fail = [&](const std::string& why) {
      return SceneError("scene '" + scene->path() + "': thrown object '" +
                        name + "' " + why);
    };
    if (jnt < 0 || m->jnt_type[jnt] != mjJNT_FREE) {
      throw fail("has no free joint; expected a free body");
    }
    if (mju_norm3(m->body_ipos + 3 * body) > kComTolerance) {
      throw fail(
          "has its centre of mass off its body origin; expected at "
          "the origin so the observed point flies ballistically");
    }
    thrown_.push_back({body, m->jnt_qposadr[jnt], m->jnt_dofadr[jnt]});
  }
}

void Thrower::Validate() const {
  const ThrowOptions& o = options_;
  const auto fail = [&](const char* why) {
    return SceneError("scene '" + scene_->path() + "': throw options: " + why);
  };
  if (o.objects.empty()) throw fail("no objects to throw");
  if (!(0 < o.min_distance_m && o.min_distance_m <= o.max_distance_m)) {
    throw fail("expected 0 < min_distance_m <= max_distance_m");
  }
  if (!(0 < o.min_flight_s && o.min_flight_s <= o.max_flight_s)) {
    throw fail("expected 0 < min_flight_s <= max_flight_s");
  }
  if (!(o.min_release_z <= o.max_release_z)) {
    throw fail("expected min_release_z <= max_release_z");
  }
  if (!(0 <= o.catchable_share && o.catchable_share <= 1)) {
    throw fail("expected catchable_share in [0, 1]");
  }
  if (!(o.max_spin_radps >= 0) || !(o.miss_margin_m >= 0)) {
    throw fail("expected max_spin_radps >= 0 and miss_margin_m >= 0");
  }
}

ik::Vec3 Thrower::DrawRelease() {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double d =
      options_.min_distance_m +
      u(rng_) * (options_.max_distance_m - options_.min_distance_m);
  const double az = (2 * u(rng_) - 1) * options_.max_azimuth_deg * M_PI / 180;
  const double z = options_.min_release_z +
                   u(rng_) * (options_.max_release_z - options_.min_release_z);
  return ik::Vec3(d * std::cos(az), d * std::sin(az), z);
}

ik::Vec3 Thrower::DrawTarget(bool catchable) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double r = envelope_.arms[0].radius;
  for (int k = 0; k < kMaxDraws; ++k) {
    if (catchable) {
      // a point inside one arm's sphere, in front of the body
      const ik::Sphere& s = envelope_.arms[u(rng_) < 0.5 ? 0 : 1];
      const ik::Vec3 p(kMinTargetX + u(rng_) * (kMaxTargetX - kMinTargetX),
                       s.centre_W.y + (2 * u(rng_) - 1) * r,
                       s.centre_W.z + (2 * u(rng_) - 1) * r);
      const double dist = glm::length(p - s.centre_W);
      if (dist >= kMinShoulderDist && dist <= r - options_.miss_margin_m) {
        return p;
      }
    } else {
      // a point beside, above or below the envelope: a near or clear miss
      const ik::Vec3 p(u(rng_) * kMaxTargetX, (2 * u(rng_) - 1) * kMissBoxY,
                       kMissMinZ + u(rng_) * (kMissMaxZ - kMissMinZ));
      if (envelope_.Clearance(p) >= options_.miss_margin_m) return p;
    }
  }
  throw SceneError("scene '" + scene_->path() +
                   "': thrower found no target point; check reach_radius_m");
}

void Thrower::Label(Throw* t) const {
  const ik::BallisticPath path = PathOf(*t, 0.0);
  const double t_end = t->flight_s + options_.label_tail_s;
  int arm = -1;
  const ik::SphereCrossing c = envelope_.Cross(path, 0.0, t_end, &arm);
  t->enters = c.enters;
  ik::MatchableJob match;
  match.path = &path;
  match.arms = envelope_.arms;
  match.forward_W = envelope_.forward_W;
  match.has_palms = options_.has_palms;
  match.p_W_palm = options_.p_W_palm;
  match.t_earliest_start = options_.reaction_s;
  match.t_end = t_end;
  match.limits = options_.limits;
  t->catchable = c.enters && match.Run();
  t->arm = arm;
  t->enter_s = c.enters ? c.t_enter : 0.0;
  double clearance = 1e9;
  for (const ik::Sphere& s : envelope_.arms) {
    const ik::ClosestApproach a =
        ik::ClosestApproachTo(path, s.centre_W, 0, t_end);
    clearance = std::min(clearance, a.distance - s.radius);
  }
  t->clearance_m = clearance;
}

bool Thrower::DrawLabel() {
  if (bag_next_ == kThrowBag) {
    const int n =
        static_cast<int>(std::lround(kThrowBag * options_.catchable_share));
    for (int i = 0; i < kThrowBag; ++i) bag_[i] = i < n;
    std::shuffle(bag_.begin(), bag_.end(), rng_);
    bag_next_ = 0;
  }
  return bag_[bag_next_++];
}

Throw Thrower::Next() {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const mjModel* m = scene_->model();
  const double dt = m->opt.timestep;
  const ik::Vec3 g = ToVec3(m->opt.gravity);
  Throw t;
  t.index = count_++;
  t.object = static_cast<int>(u(rng_) * options_.objects.size()) %
             static_cast<int>(options_.objects.size());
  t.body = thrown_[t.object].body;
  const bool want_catchable = DrawLabel();
  for (int k = 0; k < kMaxDraws; ++k) {
    t.p_WO = DrawRelease();
    t.p_W_target = DrawTarget(want_catchable);
    // a whole number of steps, so the path is at the target exactly
    const double span = options_.max_flight_s - options_.min_flight_s;
    const double steps =
        std::round((options_.min_flight_s + u(rng_) * span) / dt);
    t.flight_s = steps * dt;
    // invert p(T) = p0 + v0 T + ½ g T (T + dt) for v0
    t.v_WO =
        (t.p_W_target - t.p_WO - 0.5 * t.flight_s * (t.flight_s + dt) * g) /
        t.flight_s;
    t.q_WO = RandomRotation(&rng_);
    t.w_W = u(rng_) * options_.max_spin_radps * RandomDirection(&rng_);
    Label(&t);
    const bool clear_miss = t.clearance_m >= options_.miss_margin_m;
    if (t.catchable == want_catchable && (t.catchable || clear_miss)) return t;
  }
  throw SceneError("scene '" + scene_->path() +
                   "': thrower could not draw a throw with the wanted label");
}

ik::BallisticPath Thrower::PathOf(const Throw& t, double t_release) const {
  const mjModel* m = scene_->model();
  ik::BallisticPath path;
  path.t0 = t_release;
  path.p0_W = t.p_WO;
  path.v0_W = t.v_WO;
  path.model.g_W = ToVec3(m->opt.gravity);
  path.model.dt = m->opt.timestep;
  return path;
}

void Thrower::Park(const Thrown& o) {
  const mjModel* m = scene_->model();
  mjData* d = scene_->data();
  mju_copy(d->qpos + o.qpos, m->qpos0 + o.qpos, 7);
  mju_zero(d->qvel + o.dof, 6);
  mju_zero(d->qacc_warmstart + o.dof, 6);
}

void Thrower::ParkAll() {
  for (const Thrown& o : thrown_) Park(o);
  scene_->Forward();
}

double Thrower::Launch(const Throw& t) {
  for (const Thrown& o : thrown_) Park(o);
  const Thrown& o = thrown_[t.object];
  mjData* d = scene_->data();
  FromVec3(t.p_WO, d->qpos + o.qpos);
  FromQuat(t.q_WO, d->qpos + o.qpos + 3);
  // free joint: linear velocity in W, angular velocity in the body frame
  FromVec3(t.v_WO, d->qvel + o.dof);
  FromVec3(glm::conjugate(t.q_WO) * t.w_W, d->qvel + o.dof + 3);
  scene_->Forward();
  return d->time;
}

}  // namespace objik::sim
