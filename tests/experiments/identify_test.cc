// `objik identify` (CONTRACT.md): the JSON shape, the text table, exit codes
// and one-line messages.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "objik/exp/cli.h"

#include "cli_runner.h"

namespace objik::exp {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

using testing::Objik;
using testing::OneLine;
using testing::Result;
using testing::Source;

std::string WriteScene(const std::string& name, const std::string& text) {
  return testing::WriteScene("objik_identify_test", name, text);
}

// A world child of 9 bodies in a chain: a candidate, but no humanoid.
constexpr char kSnake[] = R"(<mujoco><worldbody><body name="snake">
  <geom size="0.05"/>
  <body pos="0 0 0.1"><geom size="0.05"/><body pos="0 0 0.1"><geom size="0.05"/>
  <body pos="0 0 0.1"><geom size="0.05"/><body pos="0 0 0.1"><geom size="0.05"/>
  <body pos="0 0 0.1"><geom size="0.05"/><body pos="0 0 0.1"><geom size="0.05"/>
  <body pos="0 0 0.1"><geom size="0.05"/><body pos="0 0 0.1"><geom size="0.05"/>
  </body></body></body></body></body></body></body></body>
</body></worldbody></mujoco>)";

TEST(Identify, PrintsTheContractJsonForTheTableScene) {
  const Result r = Objik({"identify", Source("scenes/table.xml"), "--json"});
  ASSERT_EQ(r.code, kExitOk) << r.err;
  EXPECT_EQ(r.err, "");
  const json j = json::parse(r.out);
  ASSERT_EQ(j["characters"].size(), 1u);
  const json& c = j["characters"][0];
  EXPECT_EQ(c["root"], "pelvis");
  EXPECT_EQ(c["ok"], true);
  EXPECT_EQ(c["reason"], "");
  EXPECT_EQ(c["spine"], json({"lumbar", "thorax", "chest", "neck", "head"}));
  EXPECT_EQ(c["legs_bone"], "pelvis");
  EXPECT_EQ(c["arms_bone"], "chest");
  const json& right = c["arms"]["right"];
  EXPECT_EQ(right["clavicles"], json({"r_clavicle"}));
  EXPECT_EQ(right["upper_arm"], "r_upper_arm");
  EXPECT_EQ(right["forearm"], "r_forearm");
  EXPECT_EQ(right["twist"], json({"r_forearm_twist"}));
  EXPECT_EQ(right["hand"], "r_hand");
  ASSERT_EQ(right["fingers"].size(), 5u);
  EXPECT_EQ(right["fingers"][0], json({"r_thumb1", "r_thumb2", "r_thumb3"}));
  EXPECT_EQ(right["fingers"][4], json({"r_little1", "r_little2", "r_little3"}));
  EXPECT_EQ(right["upper_len"], 0.326);  // 0.3255 rounded to 1e-3
  EXPECT_EQ(right["fore_len"], 0.256);
  EXPECT_EQ(right["hand_len"], 0.189);
  EXPECT_EQ(c["arms"]["left"]["upper_arm"], "l_upper_arm");
  EXPECT_EQ(c["axes"]["x"], json({0.0, -1.0, 0.0}));
  EXPECT_EQ(c["axes"]["y"], json({0.0, 0.0, 1.0}));
  EXPECT_EQ(c["axes"]["z"], json({1.0, 0.0, 0.0}));
  EXPECT_EQ(c["axes"]["up"], json({0.0, 0.0, 1.0}));
  // keys in CONTRACT.md's order
  EXPECT_LT(r.out.find("\"root\""), r.out.find("\"spine\""));
  EXPECT_LT(r.out.find("\"arms\""), r.out.find("\"axes\""));
}

TEST(Identify, PrintsAReadableTableWithoutJson) {
  const Result r = Objik({"identify", Source("scenes/humanoid.xml")});
  ASSERT_EQ(r.code, kExitOk) << r.err;
  for (const char* text :
       {"character 'pelvis': identified", "arms bone  chest", "right arm",
        "r_upper_arm  0.326 m", "r_forearm_twist  (in series)", "left arm",
        "x (right) (0, -1, 0)"}) {
    EXPECT_NE(r.out.find(text), std::string::npos) << text << "\n" << r.out;
  }
}

TEST(Identify, PicksOneCharacterByItsRootBody) {
  const Result r = Objik({"identify", Source("scenes/table.xml"), "--character",
                          "pelvis", "--json"});
  ASSERT_EQ(r.code, kExitOk) << r.err;
  EXPECT_EQ(json::parse(r.out)["characters"][0]["root"], "pelvis");
}

TEST(Identify, FailsInOneLineForABodyThatIsNoHumanoid) {
  const Result r = Objik(
      {"identify", Source("scenes/table.xml"), "--character", "mug", "--json"});
  EXPECT_EQ(r.code, kExitRuntimeError);
  EXPECT_TRUE(OneLine(r.err)) << r.err;
  EXPECT_NE(r.err.find("character 'mug' not identified"), std::string::npos)
      << r.err;
  const json c = json::parse(r.out)["characters"][0];  // still printed
  EXPECT_EQ(c["ok"], false);
  EXPECT_NE(c["reason"].get<std::string>().find("bone 'mug'"),
            std::string::npos);
}

TEST(Identify, FailsInOneLineWhenACandidateIsNoHumanoid) {
  const std::string path = WriteScene("snake.xml", kSnake);
  const Result r = Objik({"identify", path, "--json"});
  EXPECT_EQ(r.code, kExitRuntimeError);
  EXPECT_TRUE(OneLine(r.err)) << r.err;
  EXPECT_NE(r.err.find("'snake'"), std::string::npos) << r.err;
  EXPECT_EQ(json::parse(r.out)["characters"][0]["ok"], false);
}

TEST(Identify, FailsInOneLineForAnUnknownOrInnerCharacterBody) {
  for (const char* body : {"nobody", "r_hand"}) {
    const Result r =
        Objik({"identify", Source("scenes/table.xml"), "--character", body});
    EXPECT_EQ(r.code, kExitRuntimeError);
    EXPECT_TRUE(OneLine(r.err)) << r.err;
    EXPECT_NE(r.err.find(std::string("'") + body + "'"), std::string::npos)
        << r.err;
  }
}

TEST(Identify, FailsInOneLineForASceneWithoutCharacters) {
  const std::string path =
      WriteScene("empty.xml",
                 "<mujoco><worldbody><geom size='1 1 0.1' type='plane'/>"
                 "</worldbody></mujoco>");
  const Result r = Objik({"identify", path, "--json"});
  EXPECT_EQ(r.code, kExitRuntimeError);
  EXPECT_TRUE(OneLine(r.err)) << r.err;
  EXPECT_NE(r.err.find("no character found"), std::string::npos) << r.err;
  EXPECT_EQ(json::parse(r.out)["characters"], json::array());
}

TEST(Identify, FailsInOneLineForAMissingSceneFile) {
  const Result r = Objik({"identify", "no/such/scene.xml"});
  EXPECT_EQ(r.code, kExitRuntimeError);
  EXPECT_TRUE(OneLine(r.err)) << r.err;
  EXPECT_NE(r.err.find("no/such/scene.xml"), std::string::npos) << r.err;
}

TEST(Identify, IdentifiesMujocosSampleHumanoids) {
  const std::string dir = "/usr/share/mujoco/model/humanoid/";
  if (!fs::exists(dir + "22_humanoids.xml")) {
    GTEST_SKIP() << dir << " is not installed (libmujoco-samples)";
  }
  const Result one = Objik({"identify", dir + "humanoid.xml", "--json"});
  ASSERT_EQ(one.code, kExitOk) << one.err;
  const json c = json::parse(one.out)["characters"][0];
  EXPECT_EQ(c["arms"]["right"]["upper_arm"], "right_upper_arm");
  EXPECT_EQ(c["arms"]["right"]["clavicles"], json::array());
  // 22 of them, half turned by 180° about z
  const Result all = Objik({"identify", dir + "22_humanoids.xml", "--json"});
  ASSERT_EQ(all.code, kExitOk) << all.err;
  const json characters = json::parse(all.out)["characters"];
  ASSERT_EQ(characters.size(), 22u);
  for (const json& ch : characters) {
    const std::string root = ch["root"];
    const bool turned = root.find("b_") != std::string::npos;
    EXPECT_EQ(ch["axes"]["z"], json({turned ? -1.0 : 1.0, 0.0, 0.0})) << root;
    const std::string prefix = root.substr(0, root.find('_') + 1);
    EXPECT_EQ(ch["arms"]["right"]["upper_arm"], prefix + "right_upper_arm");
  }
}

}  // namespace
}  // namespace objik::exp
