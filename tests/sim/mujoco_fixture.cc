#include "sim/mujoco_fixture.h"

namespace objik::sim::testing {

std::string SourcePath(const std::string& relative) {
  return std::string(OBJIK_SOURCE_DIR) + "/" + relative;
}

void MujocoTest::SetUp() {
  previous_ = SetWarningSink([](const std::string& message) {
    ADD_FAILURE() << "MuJoCo warning: " << message;
  });
}

void MujocoTest::TearDown() {
  for (const Scene& scene : scenes_) {
    EXPECT_EQ(scene.WarningCount(), 0)
        << "MuJoCo counted warnings in " << scene.path();
  }
  scenes_.clear();
  SetWarningSink(previous_);
}

Scene& MujocoTest::Load(std::string_view xml,
                        const std::vector<VirtualFile>& files) {
  scenes_.push_back(Scene::FromString(xml, "inline.xml", files));
  return scenes_.back();
}

Scene& MujocoTest::LoadFile(const std::string& relative) {
  scenes_.push_back(Scene::FromFile(SourcePath(relative)));
  return scenes_.back();
}

}  // namespace objik::sim::testing
