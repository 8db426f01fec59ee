// ObjectObserver: the perception model of issue 6 §2.
#include <cmath>
#include <limits>

#include "objik/sim/errors.h"
#include "objik/sim/mj_math.h"
#include "objik/sim/throws.h"

namespace objik::sim {
namespace {

// Slack on clock comparisons: sim time is a sum of timesteps [s].
constexpr double kClockSlack = 1e-9;

// Unit quaternion of a small rotation vector r [rad].
ik::Quat Rotation(const ik::Vec3& r) {
  const double angle = glm::length(r);
  if (angle < 1e-12) return ik::Quat(1, 0, 0, 0);
  return glm::angleAxis(angle, r / angle);
}

void CheckOptions(const Scene& scene, const std::string& body,
                  const ObserverOptions& o) {
  const auto bad = [&](const char* what) {
    return SceneError("scene '" + scene.path() + "': observer of '" + body +
                      "': " + what);
  };
  if (!(o.rate_hz >= 0) || !std::isfinite(o.rate_hz)) {
    throw bad("rate_hz must be >= 0 (0 = every step)");
  }
  if (!(o.noise_mm >= 0) || !(o.orientation_noise_deg >= 0)) {
    throw bad("noise must be >= 0");
  }
  if (!(o.latency_ms >= 0) || !std::isfinite(o.latency_ms)) {
    throw bad("latency_ms must be >= 0");
  }
}

}  // namespace

ObjectObserver::ObjectObserver(const Scene* scene, const std::string& body,
                               const ObserverOptions& options)
    : scene_(scene),
      body_(scene->BodyId(body)),
      name_(body),
      options_(options),
      rng_(options.seed) {
  CheckOptions(*scene, body, options);
  const mjModel* m = scene->model();
  const int jnt = m->body_jntadr[body_];
  if (jnt >= 0 && m->jnt_type[jnt] == mjJNT_FREE) qpos_ = m->jnt_qposadr[jnt];
  const double dt = m->opt.timestep;
  period_s_ = options.rate_hz > 0 ? std::max(1.0 / options.rate_hz, dt) : dt;
  // samples in flight at once: latency / period, plus slack
  const double latency_s = 1e-3 * options.latency_ms;
  pending_.resize(static_cast<size_t>(std::ceil(latency_s / period_s_)) + 3);
  Reset();
}

void ObjectObserver::Reset() {
  pending_head_ = 0;
  pending_size_ = 0;
  next_sample_s_ = -std::numeric_limits<double>::infinity();
}

ik::Observation ObjectObserver::Sample() {
  const mjData* d = scene_->data();
  ik::Observation o;
  o.t = d->time;
  if (qpos_ >= 0) {
    o.p_WO = ToVec3(d->qpos + qpos_);
    o.q_WO = ToQuat(d->qpos + qpos_ + 3);
  } else {
    o.p_WO = ToVec3(d->xpos + 3 * body_);
    o.q_WO = ToQuat(d->xquat + 4 * body_);
  }
  // noise: position per axis, orientation as a random small rotation
  if (options_.noise_mm > 0) {
    const double s = 1e-3 * options_.noise_mm;
    o.p_WO += s * ik::Vec3(normal_(rng_), normal_(rng_), normal_(rng_));
  }
  if (options_.orientation_noise_deg > 0) {
    const double s = options_.orientation_noise_deg * M_PI / 180.0;
    const ik::Vec3 r(normal_(rng_), normal_(rng_), normal_(rng_));
    o.q_WO = glm::normalize(Rotation(s * r) * o.q_WO);
  }
  return o;
}

int ObjectObserver::Update(ik::ObservationWindow* out) {
  const double now = scene_->data()->time;
  const int cap = static_cast<int>(pending_.size());
  // capture
  if (now + kClockSlack >= next_sample_s_) {
    if (pending_size_ == cap) {  // cannot happen with Update every step
      pending_head_ = (pending_head_ + 1) % cap;
      --pending_size_;
    }
    pending_[(pending_head_ + pending_size_) % cap] = Sample();
    ++pending_size_;
    next_sample_s_ = std::isfinite(next_sample_s_) ? next_sample_s_ + period_s_
                                                   : now + period_s_;
    if (next_sample_s_ <= now) next_sample_s_ = now + period_s_;
  }
  // deliver what has waited out the latency
  const double latency_s = 1e-3 * options_.latency_ms;
  int delivered = 0;
  while (pending_size_ > 0 &&
         pending_[pending_head_].t + latency_s <= now + kClockSlack) {
    out->Push(pending_[pending_head_]);
    pending_head_ = (pending_head_ + 1) % cap;
    --pending_size_;
    ++delivered;
  }
  return delivered;
}

}  // namespace objik::sim
