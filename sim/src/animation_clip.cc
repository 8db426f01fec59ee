#include "objik/sim/animation_clip.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <utility>

#include "objik/sim/errors.h"

namespace objik::sim {
namespace {

constexpr double kDegToRad = mjPI / 180.0;
constexpr char kKeyPrefix[] = "clip:";  // MJCF keys that form clips

[[noreturn]] void Fail(const std::string& source, int line,
                       const std::string& what) {
  throw SceneError("clip '" + source + "' line " + std::to_string(line) + ": " +
                   what);
}

// Whitespace-separated words of a line.
std::vector<std::string_view> Words(std::string_view line) {
  std::vector<std::string_view> words;
  size_t pos = 0;
  while ((pos = line.find_first_not_of(" \t\r", pos)) != line.npos) {
    size_t end = std::min(line.find_first_of(" \t\r", pos), line.size());
    words.push_back(line.substr(pos, end - pos));
    pos = end;
  }
  return words;
}

// Locale-independent, whole-word, finite number.
bool ParseNumber(std::string_view word, double* value) {
  if (!word.empty() && word.front() == '+') word.remove_prefix(1);
  const char* end = word.data() + word.size();
  auto [ptr, ec] = std::from_chars(word.data(), end, *value);
  return ec == std::errc() && ptr == end && std::isfinite(*value);
}

std::string Quoted(std::string_view word) {
  return "'" + std::string(word) + "'";
}

// One `key: value` header line before the `time` row.
void ParseHeader(std::string_view text, int line, ClipSpec* spec) {
  size_t colon = text.find(':');
  std::vector<std::string_view> key = Words(text.substr(0, colon));
  std::vector<std::string_view> value = Words(text.substr(colon + 1));
  const std::string& src = spec->source;
  if (key.size() != 1 || value.size() != 1) {
    Fail(src, line,
         "expected 'key: value' with one word each, got " + Quoted(text));
  }
  const std::string_view k = key[0], v = value[0];
  auto choose = [&](std::string_view a, std::string_view b) {
    if (v != a && v != b) {
      Fail(src, line,
           "expected '" + std::string(k) + ": " + std::string(a) + "|" +
               std::string(b) + "', got " + Quoted(v));
    }
    return v == a;
  };
  if (k == "name") {
    spec->name = std::string(v);
  } else if (k == "loop") {
    spec->loop = choose("true", "false");
  } else if (k == "interp") {
    spec->interp =
        choose("linear", "smooth") ? ClipInterp::kLinear : ClipInterp::kSmooth;
  } else if (k == "units") {
    spec->degrees = choose("deg", "rad");
  } else {
    Fail(src, line,
         "unknown header " + Quoted(k) +
             "; expected name, loop, interp or units");
  }
}

// The `time <joint> <joint> ...` row.
void ParseJointsRow(const std::vector<std::string_view>& words, int line,
                    ClipSpec* spec) {
  if (words.size() < 2) Fail(spec->source, line, "expected 'time <joint> ...'");
  const std::vector<std::string>& joints = spec->joints;
  for (size_t i = 1; i < words.size(); ++i) {
    if (std::find(joints.begin(), joints.end(), words[i]) != joints.end()) {
      Fail(spec->source, line,
           "joint " + Quoted(words[i]) + " twice; expected each once");
    }
    spec->joints.emplace_back(words[i]);
  }
  spec->joints_line = line;
}

// One key row: time and one value per joint.
void ParseKeyRow(const std::vector<std::string_view>& words, int line,
                 ClipSpec* spec) {
  const std::string& src = spec->source;
  size_t columns = spec->joints.size() + 1;
  if (words.size() != columns) {
    Fail(src, line,
         "expected " + std::to_string(columns) + " columns (time + " +
             std::to_string(columns - 1) + " joints), got " +
             std::to_string(words.size()));
  }
  std::vector<double> row(columns);
  for (size_t i = 0; i < columns; ++i) {
    if (!ParseNumber(words[i], &row[i])) {
      std::string what =
          i == 0 ? "the time"
                 : "a value for joint '" + spec->joints[i - 1] + "'";
      Fail(src, line,
           "expected a finite number as " + what + ", got " + Quoted(words[i]));
    }
  }
  if (spec->times.empty() ? row[0] != 0 : row[0] <= spec->times.back()) {
    Fail(src, line,
         "time " + Quoted(words[0]) +
             (spec->times.empty() ? "; expected the first key at time 0"
                                  : " is not after the previous key; expected "
                                    "increasing times"));
  }
  spec->times.push_back(row[0]);
  spec->values.insert(spec->values.end(), row.begin() + 1, row.end());
}

// Checks a ClipSpec built by hand or by ParseClip.
void ValidateSpec(const ClipSpec& spec) {
  bool ok = !spec.joints.empty() && !spec.times.empty() &&
            spec.values.size() == spec.times.size() * spec.joints.size() &&
            spec.times[0] == 0;
  for (size_t k = 1; ok && k < spec.times.size(); ++k) {
    ok = spec.times[k] > spec.times[k - 1];
  }
  if (!ok) {
    throw SceneError("clip '" + spec.source +
                     "': expected joints, keys x joints values and times "
                     "increasing from 0");
  }
}

// The keys "clip:NAME:label[:loop][:smooth]" of one clip, in model order.
struct KeyGroup {
  std::string clip;
  bool loop = false;
  bool smooth = false;
  std::vector<int> keys;
};

// Groups the "clip:" keys of a model by clip name, in order of appearance.
std::vector<KeyGroup> GroupClipKeys(const mjModel* model,
                                    const std::string& source) {
  std::vector<KeyGroup> groups;
  std::map<std::string, size_t> index;
  for (int k = 0; k < model->nkey; ++k) {
    std::string key = model->names + model->name_keyadr[k];
    if (key.rfind(kKeyPrefix, 0) != 0) continue;
    std::stringstream fields(key.substr(sizeof(kKeyPrefix) - 1));
    std::string clip, field;
    std::getline(fields, clip, ':');
    if (clip.empty()) {
      throw SceneError("scene '" + source + "': key " + Quoted(key) +
                       " has no clip name; expected 'clip:NAME:...'");
    }
    auto [it, added] = index.emplace(clip, groups.size());
    if (added) groups.emplace_back().clip = clip;
    KeyGroup& group = groups[it->second];
    while (std::getline(fields, field, ':')) {
      group.loop |= field == "loop";
      group.smooth |= field == "smooth";
    }
    group.keys.push_back(k);
  }
  return groups;
}

}  // namespace

ClipSpec ParseClip(std::string_view text, const std::string& source) {
  ClipSpec spec;
  spec.source = source;
  spec.name = std::filesystem::path(source).stem().string();
  int line = 0;
  size_t pos = 0;
  while (pos < text.size()) {
    size_t end = std::min(text.find('\n', pos), text.size());
    std::string_view row = text.substr(pos, end - pos);
    pos = end + 1;
    ++line;
    row = row.substr(0, row.find('#'));
    std::vector<std::string_view> words = Words(row);
    if (words.empty()) continue;
    bool header = row.find(':') != std::string_view::npos;
    if (!spec.joints.empty() && !header) {
      ParseKeyRow(words, line, &spec);
    } else if (spec.joints.empty() && words[0] == "time") {
      ParseJointsRow(words, line, &spec);
    } else if (spec.joints.empty() && header) {
      ParseHeader(row, line, &spec);
    } else {
      Fail(source, line,
           spec.joints.empty()
               ? "expected a header 'key: value' or 'time <joint> ...'"
               : "expected a key row; headers come before 'time <joint> ...'");
    }
  }
  if (spec.times.empty()) {
    Fail(source, line,
         spec.joints.empty()
             ? "expected a 'time <joint> ...' row before the end"
             : "expected at least one key row");
  }
  return spec;
}

AnimationClip AnimationClip::FromFile(const std::string& path,
                                      const mjModel* model) {
  std::ifstream file(path, std::ios::binary);
  if (!file) throw SceneError("clip '" + path + "': file not found");
  std::stringstream text;
  text << file.rdbuf();
  return Resolve(ParseClip(text.str(), path), model);
}

AnimationClip AnimationClip::Resolve(const ClipSpec& spec,
                                     const mjModel* model) {
  if (!model) throw SceneError("clip '" + spec.source + "': no model");
  ValidateSpec(spec);
  AnimationClip clip;
  clip.name_ = spec.name;
  clip.source_ = spec.source;
  clip.loop_ = spec.loop;
  clip.interp_ = spec.interp;
  clip.nq_ = model->nq;
  clip.times_ = spec.times;
  clip.values_ = spec.values;
  const int njoint = static_cast<int>(spec.joints.size());
  for (int j = 0; j < njoint; ++j) {
    const std::string& name = spec.joints[j];
    int id = mj_name2id(model, mjOBJ_JOINT, name.c_str());
    if (id < 0) {
      Fail(spec.source, spec.joints_line,
           "no joint " + Quoted(name) + " in model " + Quoted(model->names));
    }
    int type = model->jnt_type[id];
    if (type == mjJNT_BALL || type == mjJNT_FREE) {
      Fail(spec.source, spec.joints_line,
           "joint " + Quoted(name) +
               (type == mjJNT_BALL ? " is ball" : " is free") +
               " (unsupported); expected a hinge or slide joint");
    }
    clip.joint_ids_.push_back(id);
    clip.qpos_adr_.push_back(model->jnt_qposadr[id]);
    const double scale = type == mjJNT_HINGE && spec.degrees ? kDegToRad : 1;
    for (size_t k = 0; k < spec.times.size(); ++k) {
      clip.values_[k * njoint + j] *= scale;
    }
  }
  clip.ComputeTangents();
  return clip;
}

std::vector<AnimationClip> AnimationClip::FromModelKeys(
    const mjModel* model, const std::string& source) {
  std::vector<KeyGroup> groups = GroupClipKeys(model, source);
  // every hinge and slide joint of the model, in id order
  std::vector<int> joints;
  for (int j = 0; j < model->njnt; ++j) {
    int type = model->jnt_type[j];
    if (type == mjJNT_HINGE || type == mjJNT_SLIDE) joints.push_back(j);
  }
  if (!groups.empty() && joints.empty()) {
    throw SceneError("scene '" + source + "': clip " + Quoted(groups[0].clip) +
                     " from keys needs a hinge or slide joint; found none");
  }
  std::vector<AnimationClip> clips;
  for (const KeyGroup& group : groups) {
    const std::vector<int>& keys = group.keys;
    AnimationClip clip;
    clip.name_ = group.clip;
    clip.source_ = "scene '" + source + "'";
    clip.loop_ = group.loop;
    clip.interp_ = group.smooth ? ClipInterp::kSmooth : ClipInterp::kLinear;
    clip.nq_ = model->nq;
    clip.joint_ids_ = joints;
    for (int j : joints) clip.qpos_adr_.push_back(model->jnt_qposadr[j]);
    for (int k : keys) {
      double t = model->key_time[k] - model->key_time[keys[0]];
      if (!clip.times_.empty() && !(t > clip.times_.back())) {
        throw SceneError("scene '" + source + "': key " +
                         Quoted(mj_id2name(model, mjOBJ_KEY, k)) +
                         " is not later than the previous key of clip " +
                         Quoted(group.clip) + "; expected increasing times");
      }
      clip.times_.push_back(t);
      for (int adr : clip.qpos_adr_) {
        clip.values_.push_back(model->key_qpos[k * model->nq + adr]);
      }
    }
    clip.ComputeTangents();
    clips.push_back(std::move(clip));
  }
  return clips;
}

void AnimationClip::ComputeTangents() {
  tangents_.clear();
  if (interp_ != ClipInterp::kSmooth) return;
  const int n = num_keys(), nj = num_joints();
  tangents_.assign(values_.size(), 0.0);
  if (n < 2) return;
  // secant of segment i (keys i and i + 1) for joint j, and its length
  auto secant = [&](int i, int j) {
    return (values_[(i + 1) * nj + j] - values_[i * nj + j]) /
           (times_[i + 1] - times_[i]);
  };
  auto span = [&](int i) { return times_[i + 1] - times_[i]; };
  for (int k = 0; k < n; ++k) {
    // neighbouring segments; loops wrap, the ends of non-loops stay at rest
    int before = k - 1, after = k;
    if (k == 0) before = loop_ ? n - 2 : -1;
    if (k == n - 1) after = loop_ ? 0 : -1;
    if (before < 0 || after < 0) continue;
    for (int j = 0; j < nj; ++j) {
      double s0 = secant(before, j), s1 = secant(after, j);
      // at a local extremum the tangent is 0: the curve never overshoots
      if (s0 * s1 <= 0) continue;
      // Catmull-Rom tangent, limited to 3x the smaller secant (monotone)
      double m =
          (s0 * span(before) + s1 * span(after)) / (span(before) + span(after));
      double limit = 3.0 * std::min(std::abs(s0), std::abs(s1));
      tangents_[k * nj + j] = std::clamp(m, -limit, limit);
    }
  }
}

double AnimationClip::ClipTime(double t) const {
  const double duration = Duration();
  if (duration <= 0) return 0;
  if (!loop_) return std::clamp(t, 0.0, duration);
  double wrapped = std::fmod(t, duration);
  if (wrapped < 0) wrapped += duration;
  return wrapped < duration ? wrapped : 0.0;
}

void AnimationClip::Locate(double t, int* k, double* u) const {
  const int n = num_keys();
  *k = 0;
  *u = 0;
  if (n < 2) return;
  double tau = ClipTime(t);
  int seg = static_cast<int>(
      std::upper_bound(times_.begin(), times_.end(), tau) - times_.begin() - 1);
  seg = std::clamp(seg, 0, n - 2);
  *k = seg;
  *u = std::clamp((tau - times_[seg]) / (times_[seg + 1] - times_[seg]), 0.0,
                  1.0);
}

double AnimationClip::Evaluate(int k, double u, int j) const {
  const int nj = num_joints();
  const double a = values_[k * nj + j];
  if (num_keys() < 2) return a;
  const double b = values_[(k + 1) * nj + j];
  if (interp_ == ClipInterp::kLinear) return a + u * (b - a);
  // cubic Hermite basis on segment k
  const double h = times_[k + 1] - times_[k];
  const double u2 = u * u, u3 = u2 * u;
  return (2 * u3 - 3 * u2 + 1) * a +
         (u3 - 2 * u2 + u) * h * tangents_[k * nj + j] +
         (-2 * u3 + 3 * u2) * b + (u3 - u2) * h * tangents_[(k + 1) * nj + j];
}

void AnimationClip::SampleValues(double t, double* values) const {
  int k;
  double u;
  Locate(t, &k, &u);
  for (int j = 0; j < num_joints(); ++j) values[j] = Evaluate(k, u, j);
}

bool AnimationClip::Sample(double t, std::vector<double>* qpos) const {
  if (!qpos || static_cast<int>(qpos->size()) != nq_ || !std::isfinite(t)) {
    return false;
  }
  int k;
  double u;
  Locate(t, &k, &u);
  for (int j = 0; j < num_joints(); ++j) {
    (*qpos)[qpos_adr_[j]] = Evaluate(k, u, j);
  }
  return true;
}

}  // namespace objik::sim
