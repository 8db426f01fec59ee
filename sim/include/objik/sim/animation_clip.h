// Keyframe clips of the host animation (SPEC §1: the IK overrides the bones
// it sets on top of them). File format: scenes/clips/README.md.
#ifndef OBJIK_SIM_ANIMATION_CLIP_H_
#define OBJIK_SIM_ANIMATION_CLIP_H_

#include <mujoco/mujoco.h>

#include <string>
#include <string_view>
#include <vector>

#include "objik/sim/scene.h"

namespace objik::sim {

// How a clip interpolates between its keys.
enum class ClipInterp {
  kLinear,  // piecewise linear
  kSmooth,  // cubic Hermite, Catmull-Rom tangents clamped to never overshoot
};

// A clip as written in a clip file, before it is resolved against a model.
struct ClipSpec {
  std::string source;                       // file path, for messages
  std::string name;                         // `name:`, else the file stem
  bool loop = false;                        // `loop:`
  ClipInterp interp = ClipInterp::kLinear;  // `interp:`
  bool degrees = true;                      // `units: deg` (default) | rad
  int joints_line = 0;                      // line of the `time ...` row
  std::vector<std::string> joints;          // joint names, in column order
  std::vector<double> times;                // (nkey) [s], from 0, increasing
  std::vector<double> values;               // (nkey x njoint), file units
};

// Parses clip text (no model needed). Throws SceneError
// "clip '<source>' line <n>: <what was expected>".
ClipSpec ParseClip(std::string_view text, const std::string& source);

// A keyframe clip resolved against one mjModel: the hinge and slide joints it
// animates, their qpos addresses, and per key one value per joint in radians
// (hinge) or metres (slide). Immutable after loading; copyable.
class AnimationClip {
 public:
  // Parses a clip file and resolves it against `model`. Throws SceneError
  // "clip '<path>' line <n>: ..." on any format error, unknown joint or
  // ball/free joint, and "clip '<path>': file not found" when unreadable.
  static AnimationClip FromFile(const std::string& path, const mjModel* model);
  // Same as FromFile for clip text; `source` names it in messages.
  static AnimationClip FromString(std::string_view text,
                                  const std::string& source,
                                  const mjModel* model) {
    return Resolve(ParseClip(text, source), model);
  }
  // One clip per name from the model's keyframes named "clip:NAME:...",
  // animating every hinge and slide joint; empty when the model has none.
  // Throws SceneError "scene '<source>': key '<name>' ..." on bad key times.
  static std::vector<AnimationClip> FromModelKeys(const mjModel* model,
                                                  const std::string& source);
  // FromModelKeys with the scene's path as source.
  static std::vector<AnimationClip> FromModelKeys(const Scene& scene) {
    return FromModelKeys(scene.model(), scene.path());
  }
  // Resolves a parsed clip: joint names to ids, degrees to radians. Throws
  // SceneError "clip '<source>' line <n>: ..." for an unknown joint or a
  // ball/free joint.
  static AnimationClip Resolve(const ClipSpec& spec, const mjModel* model);

  // The clip's name (the `name:` header, else the file stem).
  const std::string& name() const { return name_; }
  // Where the clip came from (file path or "scene 'x.xml'").
  const std::string& source() const { return source_; }
  // True when time wraps around; false: the last key is held.
  bool loop() const { return loop_; }
  // Interpolation between keys.
  ClipInterp interp() const { return interp_; }
  // Time of the last key [s]; keys start at 0.
  double Duration() const { return times_.back(); }
  // Number of keys (>= 1).
  int num_keys() const { return static_cast<int>(times_.size()); }
  // Number of animated joints (>= 1).
  int num_joints() const { return static_cast<int>(joint_ids_.size()); }
  // mjModel::nq of the model the clip was resolved against.
  int nq() const { return nq_; }
  // Animated joint ids. (num_joints)
  const std::vector<int>& joint_ids() const { return joint_ids_; }
  // qpos address of each animated joint. (num_joints)
  const std::vector<int>& qpos_addresses() const { return qpos_adr_; }
  // Time of key k [s], 0 <= k < num_keys().
  double KeyTime(int k) const { return times_[k]; }
  // Value of joint j at key k [rad or m].
  double KeyValue(int k, int j) const { return values_[k * num_joints() + j]; }

  // Writes the clip's joints at time t [s] into qpos (size nq()); other
  // entries are untouched. Loops wrap t, non-loops clamp it to
  // [0, Duration()]. Returns false, writing nothing, if qpos is null, has the
  // wrong size or t is not finite. Does not allocate.
  bool Sample(double t, std::vector<double>* qpos) const;
  // Writes the joint values at time t into values (num_joints), in
  // joint_ids() order. Precondition: t finite. Does not allocate.
  void SampleValues(double t, double* values) const;
  // Maps t to clip time: wrapped into [0, Duration()) for loops, clamped to
  // [0, Duration()] otherwise.
  double ClipTime(double t) const;

 private:
  AnimationClip() = default;
  // Fills tangents_ (smooth clips) from times_ and values_.
  void ComputeTangents();
  // Segment k (key k to k + 1) and its fraction u in [0, 1] at time t.
  void Locate(double t, int* k, double* u) const;
  // Value of joint j at fraction u of segment k.
  double Evaluate(int k, double u, int j) const;

  std::string name_;
  std::string source_;
  bool loop_ = false;
  ClipInterp interp_ = ClipInterp::kLinear;
  int nq_ = 0;
  std::vector<int> joint_ids_;
  std::vector<int> qpos_adr_;
  std::vector<double> times_;     // (num_keys)
  std::vector<double> values_;    // (num_keys x num_joints)
  std::vector<double> tangents_;  // (num_keys x num_joints) [unit/s], smooth
};

}  // namespace objik::sim

#endif  // OBJIK_SIM_ANIMATION_CLIP_H_
