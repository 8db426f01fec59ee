#include "objik/sim/clip_player.h"

#include <algorithm>
#include <cmath>

namespace objik::sim {
namespace {

bool ValidAmount(double value) { return std::isfinite(value) && value >= 0; }

// A fade time [s]: finite; <= 0 means "at once".
bool ValidFade(double fade_s) { return std::isfinite(fade_s); }

}  // namespace

void ClipPlayer::StartFade(Layer* layer, double target, double fade_s) {
  layer->target = target;
  if (fade_s > 0) {
    layer->rate = std::abs(target - layer->weight) / fade_s;
  } else {
    layer->weight = target;
    layer->rate = 0;
  }
}

void ClipPlayer::StopLayer(Layer* layer, double fade_out_s) {
  // a layer already fading out keeps its fade unless stopped at once
  if (layer->stopping && fade_out_s > 0) return;
  layer->stopping = true;
  StartFade(layer, 0, fade_out_s);
}

void ClipPlayer::DropFadedOut() {
  layers_.erase(std::remove_if(layers_.begin(), layers_.end(),
                               [](const Layer& layer) {
                                 return layer.stopping && layer.weight <= 0;
                               }),
                layers_.end());
}

bool ClipPlayer::Play(const AnimationClip& clip, double fade_in_s,
                      double weight) {
  if (!ValidAmount(weight) || !ValidFade(fade_in_s)) return false;
  // an older instance of the same clip cross-fades out
  for (Layer& layer : layers_) {
    if (layer.clip->name() == clip.name()) StopLayer(&layer, fade_in_s);
  }
  Layer layer;
  layer.clip = std::make_shared<const AnimationClip>(clip);
  StartFade(&layer, weight, fade_in_s);
  layers_.push_back(std::move(layer));
  if (static_cast<int>(values_.size()) < clip.num_joints()) {
    values_.resize(clip.num_joints());
  }
  DropFadedOut();
  return true;
}

bool ClipPlayer::Stop(const std::string& name, double fade_out_s) {
  if (!ValidFade(fade_out_s)) return false;
  bool found = false;
  for (Layer& layer : layers_) {
    if (layer.clip->name() != name) continue;
    found = true;
    StopLayer(&layer, fade_out_s);
  }
  DropFadedOut();
  return found;
}

void ClipPlayer::StopAll(double fade_out_s) {
  if (!ValidFade(fade_out_s)) return;
  for (Layer& layer : layers_) StopLayer(&layer, fade_out_s);
  DropFadedOut();
}

bool ClipPlayer::FadeTo(const std::string& name, double weight, double fade_s) {
  if (!ValidAmount(weight) || !ValidFade(fade_s)) return false;
  int index = NewestIndex(name);
  if (index < 0 || layers_[index].stopping) return false;
  StartFade(&layers_[index], weight, fade_s);
  return true;
}

void ClipPlayer::Advance(double dt) {
  if (!std::isfinite(dt) || dt < 0) return;
  for (Layer& layer : layers_) {
    layer.time += dt;
    if (layer.rate <= 0) continue;
    // linear fade toward the target, landing on it exactly
    double step = layer.rate * dt;
    if (std::abs(layer.target - layer.weight) <= step) {
      layer.weight = layer.target;
      layer.rate = 0;
    } else {
      layer.weight += layer.target > layer.weight ? step : -step;
    }
  }
  DropFadedOut();
}

bool ClipPlayer::Apply(const mjModel* model, std::vector<double>* qpos_target) {
  if (!model || !qpos_target ||
      static_cast<int>(qpos_target->size()) != model->nq) {
    return false;
  }
  for (const Layer& layer : layers_) {
    if (layer.clip->nq() != model->nq) return false;
  }
  if (static_cast<int>(sum_w_.size()) != model->nq) {
    sum_w_.resize(model->nq);
    sum_wv_.resize(model->nq);
  }
  std::fill(sum_w_.begin(), sum_w_.end(), 0.0);
  std::fill(sum_wv_.begin(), sum_wv_.end(), 0.0);
  // weighted sums per qpos entry over the clips that animate it
  for (const Layer& layer : layers_) {
    if (layer.weight <= 0) continue;
    const AnimationClip& clip = *layer.clip;
    clip.SampleValues(layer.time, values_.data());
    for (int j = 0; j < clip.num_joints(); ++j) {
      int adr = clip.qpos_addresses()[j];
      sum_w_[adr] += layer.weight;
      sum_wv_[adr] += layer.weight * values_[j];
    }
  }
  // normalised mean; a weight sum below 1 leaves the rest to the target
  for (int i = 0; i < model->nq; ++i) {
    if (sum_w_[i] <= 0) continue;
    double mean = sum_wv_[i] / sum_w_[i];
    double cover = std::min(1.0, sum_w_[i]);
    (*qpos_target)[i] += cover * (mean - (*qpos_target)[i]);
  }
  return true;
}

int ClipPlayer::NewestIndex(const std::string& name) const {
  int any = -1;
  for (int i = num_layers() - 1; i >= 0; --i) {
    if (layers_[i].clip->name() != name) continue;
    if (!layers_[i].stopping) return i;
    if (any < 0) any = i;
  }
  return any;
}

const ClipPlayer::Layer* ClipPlayer::Newest(const std::string& name) const {
  int index = NewestIndex(name);
  return index < 0 ? nullptr : &layers_[index];
}

bool ClipPlayer::IsPlaying(const std::string& name) const {
  return Newest(name) != nullptr;
}

double ClipPlayer::Weight(const std::string& name) const {
  const Layer* layer = Newest(name);
  return layer ? layer->weight : 0.0;
}

double ClipPlayer::Time(const std::string& name) const {
  const Layer* layer = Newest(name);
  return layer ? layer->time : -1.0;
}

bool ClipPlayer::Finished(const std::string& name) const {
  const Layer* layer = Newest(name);
  return layer && !layer->clip->loop() &&
         layer->time >= layer->clip->Duration();
}

}  // namespace objik::sim
