// The --script format (scenes/demo/README.md): what parses, and errors that
// name the file and the line.
#include "objik/exp/script_file.h"

#include <gtest/gtest.h>

#include <string>

#include "objik/exp/scenario.h"

namespace objik::exp {
namespace {

// The message of the ScriptError that parsing `text` throws ("" if none).
std::string ErrorOf(const std::string& text) {
  try {
    ParseScript(text, "demo.script");
  } catch (const ScriptError& e) {
    return e.what();
  }
  return "";
}

TEST(ParseScript, ReadsCommandsWithArgumentsAndOptions) {
  const Script s = ParseScript(
      "# a comment\n"
      "\n"
      "0.1 grab crate arm=both duration=0.8 primitive=1 direction=-1\n"
      "0.5 carry_steady crate   # trailing comment\n"
      "1.0 move card 0.4 -0.2 1.1 over=0.5\n"
      "1.0 turn lever -35 over=1\n"
      "1.2 play carry fade=0.4 weight=0.5 character=0\n"
      "1.5 release crate clear=0.1\n"
      "2.5 end\n",
      "demo.script");
  ASSERT_EQ(s.commands.size(), 6u);
  const ScriptCommand& grab = s.commands[0];
  EXPECT_EQ(grab.kind, CommandKind::kAction);
  EXPECT_EQ(grab.action, ik::Action::kGrab);
  EXPECT_EQ(grab.target, "crate");
  EXPECT_EQ(grab.arm, ik::Arm::kBoth);
  EXPECT_DOUBLE_EQ(grab.duration, 0.8);
  EXPECT_EQ(grab.primitive, 1);
  EXPECT_EQ(grab.direction, -1);
  EXPECT_EQ(grab.line, 3);
  EXPECT_EQ(s.commands[1].action, ik::Action::kCarrySteady);
  EXPECT_EQ(s.commands[2].kind, CommandKind::kMove);
  EXPECT_DOUBLE_EQ(s.commands[2].value.y, -0.2);
  EXPECT_DOUBLE_EQ(s.commands[2].over, 0.5);
  EXPECT_DOUBLE_EQ(s.commands[3].value.x, -35);
  EXPECT_DOUBLE_EQ(s.commands[4].weight, 0.5);
  EXPECT_DOUBLE_EQ(s.commands[5].clear, 0.1);
  EXPECT_DOUBLE_EQ(s.end_s, 2.5);
}

TEST(ParseScript, CarryBothDefaultsToBothArmsAndAsNamesTheInteraction) {
  const Script s = ParseScript("0 carry_both crate\n0 grab book as=b\n", "x");
  EXPECT_EQ(s.commands[0].arm, ik::Arm::kBoth);
  EXPECT_EQ(s.commands[0].action, ik::Action::kCarry);
  EXPECT_EQ(InteractionName(s.commands[1]), "b");
  EXPECT_EQ(InteractionName(s.commands[0]), "crate");
}

TEST(ParseScript, WithoutEndLastsOneSecondAfterTheLastCommand) {
  EXPECT_DOUBLE_EQ(ParseScript("0.5 grab book\n", "x").end_s, 1.5);
  EXPECT_DOUBLE_EQ(ParseScript("0.5 turn lever 10 over=2\n", "x").end_s, 3.5);
}

TEST(ParseScript, ErrorsNameTheFileAndTheLine) {
  EXPECT_EQ(ErrorOf("0 grab book\n\n1 grap book\n"),
            "script 'demo.script' line 3: unknown command 'grap' (grab, hold, "
            "carry, carry_steady, carry_as_is, carry_both, release, play, "
            "stop, move, rotate, pin, unpin, turn, end)");
  EXPECT_EQ(ErrorOf("x grab book\n"),
            "script 'demo.script' line 1: time 'x' is not a finite number");
}

TEST(ParseScript, RejectsEveryKindOfBadLine) {
  const char* bad[] = {
      "-1 grab book",               // negative time
      "1",                          // no command
      "0 grab",                     // missing object
      "0 grab book mug",            // too many arguments
      "0 move card 0.4 0.1",        // a coordinate short
      "0 move card 0.4 0.1 z",      // not a number
      "0 grab book arm=up",         // bad arm
      "0 grab book primitive=1.5",  // not an integer
      "0 grab book duration=-1",    // negative duration
      "0 grab book colour=red",     // unknown option
      "0 grab book =1",             // empty key
      "0 grab book inf=1",          // unknown option
      "0 turn lever nan",           // not finite
  };
  for (const char* line : bad) {
    const std::string error = ErrorOf(std::string(line) + "\n");
    EXPECT_EQ(error.rfind("script 'demo.script' line 1: ", 0), 0u)
        << line << " -> '" << error << "'";
  }
}

TEST(ParseScript, RejectsDecreasingTimesAndCommandsAfterEnd) {
  EXPECT_NE(ErrorOf("1 grab book\n0.5 release book\n").find("line 2"),
            std::string::npos);
  EXPECT_NE(ErrorOf("1 end\n2 grab book\n").find("line 2: command after"),
            std::string::npos);
}

TEST(ReadScriptFile, NamesAMissingFile) {
  try {
    ReadScriptFile("/nonexistent/x.script");
    FAIL();
  } catch (const ScriptError& e) {
    EXPECT_EQ(std::string(e.what()),
              "script '/nonexistent/x.script': cannot be read");
  }
}

TEST(ReadScriptFile, ParsesEveryDemoScript) {
  for (const Scenario& scenario : DemoScenarios()) {
    const std::string path =
        std::string(OBJIK_SOURCE_DIR) + "/" + scenario.script;
    EXPECT_NO_THROW(ReadScriptFile(path)) << path;
  }
}

}  // namespace
}  // namespace objik::exp
