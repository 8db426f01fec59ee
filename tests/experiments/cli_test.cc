#include "objik/exp/cli.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "cli_runner.h"

namespace objik::exp {
namespace {

namespace fs = std::filesystem;

using testing::Objik;
using testing::OneLine;
using testing::Result;
using testing::Source;

std::string WriteScene(const std::string& name, const std::string& text) {
  return testing::WriteScene("objik_cli_test", name, text);
}

TEST(Cli, HelpListsTheSubcommands) {
  Result r = Objik({"--help"});
  EXPECT_EQ(r.code, kExitOk);
  for (const char* sub : {"view", "identify", "run", "list"}) {
    EXPECT_NE(r.out.find(sub), std::string::npos) << sub;
  }
}

TEST(Cli, SubcommandHelpIsTheSubcommands) {
  Result r = Objik({"view", "--help"});
  EXPECT_EQ(r.code, kExitOk);
  EXPECT_NE(r.out.find("--headless"), std::string::npos) << r.out;
}

TEST(Cli, UsageErrorsExitWithTwoAndOneLine) {
  for (const std::vector<std::string>& args :
       std::vector<std::vector<std::string>>{
           {},
           {"bogus"},
           {"view", "--frames", "-3"},
           {"run", "sprint"},
           {"run", "reach", "--mode", "fast"}}) {
    Result r = Objik(args);
    EXPECT_EQ(r.code, kExitUsageError) << r.err;
    EXPECT_TRUE(OneLine(r.err)) << r.err;
  }
}

TEST(Cli, UnknownScenePathIsARuntimeErrorNamingIt) {
  Result r = Objik({"view", "/no/such/scene.xml", "--headless"});
  EXPECT_EQ(r.code, kExitRuntimeError);
  EXPECT_NE(r.err.find("scene '/no/such/scene.xml': file not found"),
            std::string::npos)
      << r.err;
  EXPECT_TRUE(OneLine(r.err)) << r.err;
}

TEST(Cli, MalformedSceneIsARuntimeErrorWithTheParserMessage) {
  const std::string path =
      WriteScene("broken.xml", "<mujoco><worldbody><body>");
  Result r = Objik({"run", "all", "--scene", path});
  EXPECT_EQ(r.code, kExitRuntimeError);
  EXPECT_NE(r.err.find("scene '" + path + "'"), std::string::npos) << r.err;
}

TEST(Cli, ZeroSizeGripSiteIsARuntimeErrorNamingTheSite) {
  const std::string path = WriteScene("zero_grip.xml", R"(
<mujoco><worldbody><body name="ball"><freejoint/><geom size="0.04"/>
  <site name="grip_ball" type="sphere" size="0"/></body></worldbody></mujoco>)");
  Result r = Objik({"view", path, "--headless"});
  EXPECT_EQ(r.code, kExitRuntimeError);
  EXPECT_NE(r.err.find("grip_ball"), std::string::npos) << r.err;
}

TEST(Cli, RunAllRunsTheRegisteredSuiteAndNamesWhatIsMissing) {
  // a folder of this process only: other tests run in parallel
  const fs::path out = fs::temp_directory_path() /
                       ("objik_cli_test_all_" + std::to_string(getpid()));
  fs::remove_all(out);
  Result r = Objik({"run", "all", "--trials", "1", "--out", out.string()});
  EXPECT_EQ(r.code, kExitOk) << r.err;
  EXPECT_TRUE(fs::exists(out / "demo.summary.json"));
  EXPECT_TRUE(fs::exists(out / "REPORT.md"));
  // experiments that are not registered yet are named, not silently dropped
  const std::string all = r.out + r.err;
  if (all.find("not implemented yet") == std::string::npos) {
    EXPECT_TRUE(fs::exists(out / "reach.summary.json")) << all;
  }
}

TEST(Cli, MethodAllRunsEachSolverInItsOwnFolderAndTabulatesThem) {
  const fs::path out = fs::temp_directory_path() /
                       ("objik_cli_test_methods_" + std::to_string(getpid()));
  fs::remove_all(out);
  Result r = Objik({"run", "reach", "--trials", "1", "--method", "all",
                    "--mode", "kinematic", "--out", out.string()});
  ASSERT_EQ(r.code, kExitOk) << r.err;
  std::ifstream report_file(out / "REPORT.md");
  std::stringstream report;
  report << report_file.rdbuf();
  for (const char* method : {"analytic", "ccd", "fabrik", "dls"}) {
    const std::string folder = std::string(method) + "_kinematic";
    std::ifstream summary_file(out / folder / "reach.summary.json");
    std::stringstream summary;
    summary << summary_file.rdbuf();
    EXPECT_NE(summary.str().find("\"method\": \"" + std::string(method) + "\""),
              std::string::npos)
        << folder << ": " << summary.str();
    EXPECT_NE(report.str().find("`" + folder + "`"), std::string::npos)
        << folder;
  }
  EXPECT_FALSE(fs::exists(out / "reach.summary.json"));
  fs::remove_all(out);
}

TEST(Cli, AnUnknownMethodIsAUsageErrorNamingTheOption) {
  Result r = Objik({"run", "reach", "--method", "newton"});
  EXPECT_EQ(r.code, kExitUsageError);
  EXPECT_NE(r.err.find("--method"), std::string::npos) << r.err;
}

TEST(Cli, ListShowsScenesAndClips) {
  Result r = Objik({"list"});
  EXPECT_EQ(r.code, kExitOk);
  EXPECT_NE(r.out.find("scenes/table.xml"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("idle"), std::string::npos) << r.out;
}

// CONTRACT.md: the headless screenshot works with DISPLAY unset.
TEST(Cli, HeadlessScreenshotWorksWithoutDisplay) {
  unsetenv("DISPLAY");
  const fs::path png = fs::temp_directory_path() / "objik_cli_test" / "x.png";
  fs::create_directories(png.parent_path());
  fs::remove(png);
  Result r = Objik({"view", Source("scenes/table.xml"), "--headless",
                    "--frames", "30", "--width", "320", "--height", "180",
                    "--screenshot", png.string()});
  ASSERT_EQ(r.code, kExitOk) << r.err;
  ASSERT_TRUE(fs::exists(png));
  // a blank 320x180 PNG compresses to about 1 kB; the rendered scene does not
  EXPECT_GT(fs::file_size(png), 10000u);
}

// issue 6 §5: the viewer's catch mode throws (headless: one at the start)
// and draws it; a scene without the thrown objects is refused with what it
// lacks. (What the mode draws: CatchDecorations; its throws: CatchTrials.)
TEST(Cli, ViewCatchThrowsAndRefusesASceneWithoutThrownObjects) {
  const fs::path png =
      fs::temp_directory_path() / "objik_cli_test" / "catch.png";
  fs::create_directories(png.parent_path());
  fs::remove(png);
  Result r = Objik({"view", Source("scenes/catch.xml"), "--catch", "--headless",
                    "--frames", "20", "--width", "160", "--height", "90",
                    "--screenshot", png.string()});
  ASSERT_EQ(r.code, kExitOk) << r.err;
  EXPECT_TRUE(fs::exists(png));
  Result bad =
      Objik({"view", Source("scenes/table.xml"), "--catch", "--headless"});
  EXPECT_EQ(bad.code, kExitRuntimeError);
  EXPECT_NE(bad.err.find("--catch needs the thrown objects"), std::string::npos)
      << bad.err;
}

}  // namespace
}  // namespace objik::exp
