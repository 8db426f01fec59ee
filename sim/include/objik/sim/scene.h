// A loaded MuJoCo scene: owns mjModel and mjData (RAII).
#ifndef OBJIK_SIM_SCENE_H_
#define OBJIK_SIM_SCENE_H_

#include <mujoco/mujoco.h>

#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace objik::sim {

// An in-memory file for Scene::FromString (name, contents), e.g. an include.
using VirtualFile = std::pair<std::string, std::string>;

// Owns one mjModel and its mjData. Movable, not copyable. All loaders throw
// SceneError with a message that starts with "scene '<file>': " and carries
// MuJoCo's parser message.
class Scene {
 public:
  // Loads an MJCF (or .mjb) file. Throws SceneError if the file does not
  // exist or does not compile.
  static Scene FromFile(const std::string& path);
  // Compiles MJCF text through MuJoCo's virtual file system; `files` are
  // further files the text may <include> or reference.
  static Scene FromString(std::string_view xml,
                          const std::string& name = "inline.xml",
                          const std::vector<VirtualFile>& files = {});

  Scene(Scene&&) noexcept;
  Scene& operator=(Scene&&) noexcept;
  ~Scene();

  const mjModel* model() const { return model_.get(); }
  mjModel* model() { return model_.get(); }
  const mjData* data() const { return data_.get(); }
  mjData* data() { return data_.get(); }
  // The file the scene came from (or the inline name).
  const std::string& path() const { return path_; }

  // mj_resetData then mj_forward.
  void Reset();
  // mj_forward.
  void Forward();
  // Poses (xpos, xquat) are stale after a qpos write: InvalidatePoses() says
  // so, RefreshPoses() runs mj_kinematics only when needed.
  void InvalidatePoses() { poses_dirty_ = true; }
  void RefreshPoses();
  // Time spent in RefreshPoses's mj_kinematics since the scene was made
  // [µs] (so a caller can tell MuJoCo's part of its own time).
  double refresh_us() const { return refresh_us_; }

  // Id of a named element; throws SceneError "scene '<file>': no body
  // 'name'" when it does not exist.
  int BodyId(const std::string& name) const;
  int JointId(const std::string& name) const;
  int ActuatorId(const std::string& name) const;
  int SiteId(const std::string& name) const;
  // Name of an element, "" when it has none.
  std::string BodyName(int body) const;
  std::string JointName(int joint) const;
  std::string SiteName(int site) const;

  // The first value of the <custom><numeric> named `name`, or `fallback`
  // when the scene has none.
  double Numeric(const std::string& name, double fallback) const;

  // Total number of MuJoCo warnings raised on this data (sum over
  // mjData::warning[i].number).
  int WarningCount() const;
  // Time step [s].
  double timestep() const { return model_->opt.timestep; }

 private:
  struct ModelDeleter {
    void operator()(mjModel* m) const { mj_deleteModel(m); }
  };
  struct DataDeleter {
    void operator()(mjData* d) const { mj_deleteData(d); }
  };
  Scene(mjModel* model, std::string path);
  int IdOrThrow(mjtObj type, const char* kind, const std::string& name) const;

  std::unique_ptr<mjModel, ModelDeleter> model_;
  std::unique_ptr<mjData, DataDeleter> data_;
  std::string path_;
  double refresh_us_ = 0;
  bool poses_dirty_ = false;
};

}  // namespace objik::sim

#endif  // OBJIK_SIM_SCENE_H_
