// Test fixture that turns any MuJoCo warning into a test failure (STYLE.md).
#ifndef OBJIK_TESTS_SIM_MUJOCO_FIXTURE_H_
#define OBJIK_TESTS_SIM_MUJOCO_FIXTURE_H_

#include <gtest/gtest.h>

#include <string>
#include <string_view>
#include <vector>

#include "objik/sim/errors.h"
#include "objik/sim/scene.h"

namespace objik::sim::testing {

// Path of a file in the source tree, e.g. SourcePath("scenes/table.xml").
std::string SourcePath(const std::string& relative);

// MuJoCo errors already throw (InstallMujocoHandlers); this fixture also fails
// the test on any warning, and on warnings counted in mjData at TearDown of a
// scene loaded through Load().
class MujocoTest : public ::testing::Test {
 protected:
  void SetUp() override;
  void TearDown() override;

  // Compiles inline MJCF through the VFS.
  Scene& Load(std::string_view xml, const std::vector<VirtualFile>& files = {});
  // Loads a scene file of the source tree (relative path).
  Scene& LoadFile(const std::string& relative);

 private:
  WarningSink previous_;
  std::vector<Scene> scenes_;
};

}  // namespace objik::sim::testing

#endif  // OBJIK_TESTS_SIM_MUJOCO_FIXTURE_H_
