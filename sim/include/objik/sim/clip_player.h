// Plays keyframe clips with weights and cross-fades and blends them into a
// qpos target: the host animation that the IK overrides (SPEC §1, §7).
#ifndef OBJIK_SIM_CLIP_PLAYER_H_
#define OBJIK_SIM_CLIP_PLAYER_H_

#include <mujoco/mujoco.h>

#include <memory>
#include <string>
#include <vector>

#include "objik/sim/animation_clip.h"

namespace objik::sim {

// A stack of playing clips ("layers"), each with a time and a weight that
// fades linearly. Apply blends per joint: the clips animating a joint are
// averaged by weight; when their weights sum to less than 1 the remainder
// keeps the value already in the target (the caller's rest pose), so clips
// fade in from and out to it. Deterministic (layers in Play order); Advance
// and Apply do not allocate after the first Apply. Not thread-safe.
class ClipPlayer {
 public:
  // Starts a copy of `clip` at clip time 0, fading its weight from 0 to
  // `weight` (>= 0) over fade_in_s [s] (<= 0: at once). An instance of the
  // same clip name already playing fades out over the same time (a
  // cross-fade with itself). Returns false, changing nothing, for a
  // negative or non-finite weight or a non-finite fade.
  bool Play(const AnimationClip& clip, double fade_in_s = 0.2,
            double weight = 1.0);
  // Fades every instance of clip `name` out over fade_out_s [s] (<= 0: at
  // once) and then drops it. Returns false if no such clip is playing.
  bool Stop(const std::string& name, double fade_out_s = 0.2);
  // Stops every clip.
  void StopAll(double fade_out_s = 0.2);
  // Fades the newest instance of `name` to `weight` over fade_s [s] without
  // restarting it. Returns false if not playing or the values are invalid.
  bool FadeTo(const std::string& name, double weight, double fade_s);
  // Moves every clip's time and weight on by dt [s]; negative or non-finite
  // dt is ignored. Drops clips that faded out completely.
  void Advance(double dt);
  // Blends the playing clips into qpos_target (size model->nq), writing only
  // joints some clip animates. Returns false, writing nothing, if the model
  // is null, the size is wrong, or a clip was resolved against a model with
  // another nq.
  bool Apply(const mjModel* model, std::vector<double>* qpos_target);

  // True while an instance of `name` is playing (also while fading out).
  bool IsPlaying(const std::string& name) const;
  // Current weight of the newest instance of `name`; 0 if not playing.
  double Weight(const std::string& name) const;
  // Time since the newest instance of `name` started [s]; -1 if not playing.
  double Time(const std::string& name) const;
  // True if the newest instance of a non-looping `name` reached its end.
  bool Finished(const std::string& name) const;
  // Number of playing instances, including those fading out.
  int num_layers() const { return static_cast<int>(layers_.size()); }

 private:
  // One playing instance of a clip.
  struct Layer {
    std::shared_ptr<const AnimationClip> clip;
    double time = 0;        // since Play [s]
    double weight = 0;      // current blend weight
    double target = 0;      // weight the fade moves toward
    double rate = 0;        // fade speed [1/s], > 0 while fading
    bool stopping = false;  // dropped once its weight reaches 0
  };
  // Index of the newest instance of `name` that is not stopping, else of the
  // newest of any; -1 if none.
  int NewestIndex(const std::string& name) const;
  // The layer at NewestIndex(name); null if none.
  const Layer* Newest(const std::string& name) const;
  // Sets a layer's fade toward `target` over fade_s [s] (<= 0: at once).
  static void StartFade(Layer* layer, double target, double fade_s);
  // Starts a layer's fade-out unless it is already fading out.
  static void StopLayer(Layer* layer, double fade_out_s);
  // Erases the layers that finished fading out (no allocation).
  void DropFadedOut();

  std::vector<Layer> layers_;
  std::vector<double> values_;  // (max clip joints) scratch for sampling
  std::vector<double> sum_w_;   // (nq) weight sum per qpos entry
  std::vector<double> sum_wv_;  // (nq) weighted value sum per qpos entry
};

}  // namespace objik::sim

#endif  // OBJIK_SIM_CLIP_PLAYER_H_
