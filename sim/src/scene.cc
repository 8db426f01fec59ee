#include "objik/sim/scene.h"

#include <array>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <memory>

#include "objik/sim/errors.h"

namespace objik::sim {
namespace {

constexpr int kErrorSize = 1000;

std::string Prefix(const std::string& path) { return "scene '" + path + "': "; }

struct VfsDeleter {
  void operator()(mjVFS* vfs) const {
    mj_deleteVFS(vfs);
    delete vfs;
  }
};
using VfsPtr = std::unique_ptr<mjVFS, VfsDeleter>;

void AddFile(mjVFS* vfs, const std::string& scene, const VirtualFile& file) {
  const auto& [name, text] = file;
  if (mj_makeEmptyFileVFS(vfs, name.c_str(), static_cast<int>(text.size())) !=
      0) {
    throw SceneError(Prefix(scene) + "cannot add '" + name +
                     "' to the virtual file system");
  }
  int index = mj_findFileVFS(vfs, name.c_str());
  std::memcpy(vfs->filedata[index], text.data(), text.size());
}

}  // namespace

Scene::Scene(mjModel* model, std::string path)
    : model_(model), data_(mj_makeData(model)), path_(std::move(path)) {
  if (!data_) throw SceneError(Prefix(path_) + "cannot allocate mjData");
  mj_forward(model_.get(), data_.get());
}

Scene::Scene(Scene&&) noexcept = default;
Scene& Scene::operator=(Scene&&) noexcept = default;
Scene::~Scene() = default;

Scene Scene::FromFile(const std::string& path) {
  InstallMujocoHandlers();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    throw SceneError(Prefix(path) + "file not found");
  }
  std::array<char, kErrorSize> error{};
  mjModel* model = nullptr;
  try {
    if (path.size() > 4 && path.compare(path.size() - 4, 4, ".mjb") == 0) {
      model = mj_loadModel(path.c_str(), nullptr);
    } else {
      model = mj_loadXML(path.c_str(), nullptr, error.data(), kErrorSize);
    }
  } catch (const MujocoError& e) {
    throw SceneError(Prefix(path) + e.what());
  }
  if (!model) throw SceneError(Prefix(path) + error.data());
  return Scene(model, path);
}

Scene Scene::FromString(std::string_view xml, const std::string& name,
                        const std::vector<VirtualFile>& files) {
  InstallMujocoHandlers();
  VfsPtr vfs(new mjVFS);
  mj_defaultVFS(vfs.get());
  AddFile(vfs.get(), name, {name, std::string(xml)});
  for (const VirtualFile& file : files) AddFile(vfs.get(), name, file);
  std::array<char, kErrorSize> error{};
  mjModel* model = nullptr;
  try {
    model = mj_loadXML(name.c_str(), vfs.get(), error.data(), kErrorSize);
  } catch (const MujocoError& e) {
    throw SceneError(Prefix(name) + e.what());
  }
  if (!model) throw SceneError(Prefix(name) + error.data());
  return Scene(model, name);
}

void Scene::Reset() {
  mj_resetData(model_.get(), data_.get());
  Forward();
}

void Scene::Forward() {
  mj_forward(model_.get(), data_.get());
  poses_dirty_ = false;
}

void Scene::RefreshPoses() {
  if (!poses_dirty_) return;
  const auto start = std::chrono::steady_clock::now();
  mj_kinematics(model_.get(), data_.get());
  poses_dirty_ = false;
  refresh_us_ += std::chrono::duration<double, std::micro>(
                     std::chrono::steady_clock::now() - start)
                     .count();
}

int Scene::IdOrThrow(mjtObj type, const char* kind,
                     const std::string& name) const {
  int id = mj_name2id(model_.get(), type, name.c_str());
  if (id < 0)
    throw SceneError(Prefix(path_) + "no " + kind + " '" + name + "'");
  return id;
}

int Scene::BodyId(const std::string& name) const {
  return IdOrThrow(mjOBJ_BODY, "body", name);
}
int Scene::JointId(const std::string& name) const {
  return IdOrThrow(mjOBJ_JOINT, "joint", name);
}
int Scene::ActuatorId(const std::string& name) const {
  return IdOrThrow(mjOBJ_ACTUATOR, "actuator", name);
}
int Scene::SiteId(const std::string& name) const {
  return IdOrThrow(mjOBJ_SITE, "site", name);
}

std::string Scene::BodyName(int body) const {
  const char* name = mj_id2name(model_.get(), mjOBJ_BODY, body);
  return name ? name : "";
}
std::string Scene::JointName(int joint) const {
  const char* name = mj_id2name(model_.get(), mjOBJ_JOINT, joint);
  return name ? name : "";
}
std::string Scene::SiteName(int site) const {
  const char* name = mj_id2name(model_.get(), mjOBJ_SITE, site);
  return name ? name : "";
}

double Scene::Numeric(const std::string& name, double fallback) const {
  const int id = mj_name2id(model_.get(), mjOBJ_NUMERIC, name.c_str());
  if (id < 0 || model_->numeric_size[id] < 1) return fallback;
  return model_->numeric_data[model_->numeric_adr[id]];
}

int Scene::WarningCount() const {
  int count = 0;
  for (int i = 0; i < mjNWARNING; ++i) count += data_->warning[i].number;
  return count;
}

}  // namespace objik::sim
