// Interaction scripts (`objik view --script FILE`, the demo scenarios): one
// timed command per line, applied through the framework (SPEC §2). The
// format is documented in scenes/demo/README.md:
//
//   # time  command  arguments            options (key=value)
//   0.2     grab     book                 duration=0.8 arm=right
//   1.2     carry    book
//   1.2     play     carry                fade=0.4
//   2.6     release  book
//   3.0     end
#ifndef OBJIK_EXP_SCRIPT_FILE_H_
#define OBJIK_EXP_SCRIPT_FILE_H_

#include <stdexcept>
#include <string>
#include <vector>

#include "objik/ik/framework.h"
#include "objik/ik/types.h"

namespace objik::exp {

// A script that does not parse or does not fit its scene; the message names
// the file and line: "script 'x.script' line 3: unknown command 'grap'".
class ScriptError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// What a script line does.
enum class CommandKind {
  kAction,   // grab | hold | carry | carry_steady | carry_as_is | carry_both
  kRelease,  // release NAME: TerminateInteraction
  kPlay,     // play CLIP: start a clip on a character
  kStop,     // stop CLIP: fade a clip out
  kMove,     // move OBJECT X Y Z: pin a free object and move it in a line
  kRotate,   // rotate OBJECT RX RY RZ: pinned object to these xyz Euler
             // angles [deg] (with the next move or on its own)
  kPin,      // pin OBJECT: hold a free object where it is (physics and
             // collisions off) until unpin, a CARRY's release, or a move
  kUnpin,    // unpin OBJECT: hand a pinned object back to physics
  kTurn,     // turn OBJECT DEG: drive the object's hinge to DEG
  kEnd,      // end: the script's length
};

// One timed command.
struct ScriptCommand {
  double t = 0;  // when it applies, sim time [s]
  CommandKind kind = CommandKind::kEnd;
  int line = 0;        // 1-based line in the file (for messages)
  std::string verb;    // the command word as written
  std::string target;  // object, interaction or clip name
  ik::Action action = ik::Action::kGrab;  // kAction
  ik::Vec3 value{0.0};  // move: position [m]; rotate: angles [deg];
                        // turn: x = angle [deg]
  // options (defaults as in Framework::NewInteraction)
  std::string name;  // interaction name; "" = the object's name
  ik::Arm arm = ik::Arm::kRight;
  int primitive = 0;
  int direction = 0;
  int left_primitive = -1;
  double duration = 0.6;  // GRAB duration [s]
  int character = 0;      // index into World::characters()
  double over = 0;        // move / rotate / turn: duration [s]
  double fade = 0.2;      // play / stop: fade [s]
  double weight = 1;      // play: clip weight
  double clear = 0;       // release: the object collides with
                          // nothing for this long [s] (the hand
                          // opening out of its way)
};

// A parsed script.
struct Script {
  std::string path;                     // for messages ("" = inline text)
  std::vector<ScriptCommand> commands;  // sorted by time (stable)
  double end_s = 0;                     // `end`, else last command + 1 s
};

// The interaction name a command refers to (its `as=` option, else target).
std::string InteractionName(const ScriptCommand& command);

// Parses script text; `path` only names the source in messages. Throws
// ScriptError "script 'PATH' line N: ..." on the first bad line.
Script ParseScript(const std::string& text, const std::string& path);
// Reads and parses a file. Throws ScriptError when it cannot be read.
Script ReadScriptFile(const std::string& path);

// Formats a command back into one script line (the viewer's log).
std::string FormatCommand(const ScriptCommand& command);

}  // namespace objik::exp

#endif  // OBJIK_EXP_SCRIPT_FILE_H_
