// The script format of script_file.h (documented in scenes/demo/README.md).
#include "objik/exp/script_file.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace objik::exp {
namespace {

// What a bad line throws, with the file and line.
[[noreturn]] void Fail(const std::string& path, int line,
                       const std::string& what) {
  throw ScriptError("script '" + path + "' line " + std::to_string(line) +
                    ": " + what);
}

// The line's words, without the comment.
std::vector<std::string> Words(const std::string& line) {
  const std::string code = line.substr(0, line.find('#'));
  std::istringstream in(code);
  std::vector<std::string> words;
  for (std::string word; in >> word;) words.push_back(word);
  return words;
}

// Parses a finite number or fails naming `what`.
double Number(const std::string& text, const std::string& what,
              const std::string& path, int line) {
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !std::isfinite(value)) {
    Fail(path, line, what + " '" + text + "' is not a finite number");
  }
  return value;
}

// Parses an integer or fails naming `what`.
int Integer(const std::string& text, const std::string& what,
            const std::string& path, int line) {
  const double value = Number(text, what, path, line);
  if (value != std::floor(value) || std::fabs(value) > 1e6) {
    Fail(path, line, what + " '" + text + "' is not an integer");
  }
  return static_cast<int>(value);
}

struct Verb {
  const char* word;
  CommandKind kind;
  int args;  // positional arguments after the verb
  ik::Action action;
};

constexpr Verb kVerbs[] = {
    {"grab", CommandKind::kAction, 1, ik::Action::kGrab},
    {"hold", CommandKind::kAction, 1, ik::Action::kHold},
    {"carry", CommandKind::kAction, 1, ik::Action::kCarry},
    {"carry_steady", CommandKind::kAction, 1, ik::Action::kCarrySteady},
    {"carry_as_is", CommandKind::kAction, 1, ik::Action::kCarryAsIs},
    {"carry_both", CommandKind::kAction, 1, ik::Action::kCarry},
    {"release", CommandKind::kRelease, 1, ik::Action::kGrab},
    {"play", CommandKind::kPlay, 1, ik::Action::kGrab},
    {"stop", CommandKind::kStop, 1, ik::Action::kGrab},
    {"move", CommandKind::kMove, 4, ik::Action::kGrab},
    {"rotate", CommandKind::kRotate, 4, ik::Action::kGrab},
    {"pin", CommandKind::kPin, 1, ik::Action::kGrab},
    {"unpin", CommandKind::kUnpin, 1, ik::Action::kGrab},
    {"turn", CommandKind::kTurn, 2, ik::Action::kGrab},
    {"end", CommandKind::kEnd, 0, ik::Action::kGrab},
};

const Verb* FindVerb(const std::string& word) {
  for (const Verb& verb : kVerbs) {
    if (word == verb.word) return &verb;
  }
  return nullptr;
}

ik::Arm ParseArm(const std::string& text, const std::string& path, int line) {
  if (text == "right") return ik::Arm::kRight;
  if (text == "left") return ik::Arm::kLeft;
  if (text == "both") return ik::Arm::kBoth;
  Fail(path, line, "arm '" + text + "': expected right, left or both");
}

// Applies one key=value option.
void ApplyOption(const std::string& word, const std::string& path, int line,
                 ScriptCommand* c) {
  const size_t eq = word.find('=');
  if (eq == std::string::npos || eq == 0) {
    Fail(path, line,
         "'" + word + "': expected key=value after the " +
             std::string("arguments"));
  }
  const std::string key = word.substr(0, eq);
  const std::string value = word.substr(eq + 1);
  if (key == "as") {
    c->name = value;
  } else if (key == "arm") {
    c->arm = ParseArm(value, path, line);
  } else if (key == "primitive") {
    c->primitive = Integer(value, key, path, line);
  } else if (key == "direction") {
    c->direction = Integer(value, key, path, line);
  } else if (key == "left_primitive") {
    c->left_primitive = Integer(value, key, path, line);
  } else if (key == "character") {
    c->character = Integer(value, key, path, line);
    if (c->character < 0) Fail(path, line, "character must be >= 0");
  } else if (key == "duration" || key == "over" || key == "fade" ||
             key == "weight" || key == "clear") {
    const double number = Number(value, key, path, line);
    if (number < 0) Fail(path, line, key + " must be >= 0");
    if (key == "duration") c->duration = number;
    if (key == "over") c->over = number;
    if (key == "fade") c->fade = number;
    if (key == "weight") c->weight = number;
    if (key == "clear") c->clear = number;
  } else {
    Fail(path, line,
         "unknown option '" + key +
             "' (as, arm, primitive, direction, left_primitive, "
             "character, duration, over, fade, weight, clear)");
  }
}

// Parses the words of one non-empty line.
ScriptCommand ParseLine(const std::vector<std::string>& words,
                        const std::string& path, int line) {
  ScriptCommand c;
  c.line = line;
  c.t = Number(words[0], "time", path, line);
  if (c.t < 0) Fail(path, line, "time " + words[0] + " is negative");
  if (words.size() < 2) Fail(path, line, "expected a command after the time");
  c.verb = words[1];
  const Verb* verb = FindVerb(c.verb);
  if (!verb) {
    Fail(path, line,
         "unknown command '" + c.verb +
             "' (grab, hold, carry, carry_steady, carry_as_is, "
             "carry_both, release, play, stop, move, rotate, "
             "pin, unpin, turn, end)");
  }
  c.kind = verb->kind;
  c.action = verb->action;
  if (c.verb == "carry_both") c.arm = ik::Arm::kBoth;
  const size_t given = words.size() - 2;
  size_t positional = 0;
  while (positional < given &&
         words[2 + positional].find('=') == std::string::npos) {
    ++positional;
  }
  if (positional != static_cast<size_t>(verb->args)) {
    Fail(path, line,
         "'" + c.verb + "' takes " + std::to_string(verb->args) +
             " argument(s), got " + std::to_string(positional));
  }
  if (verb->args > 0) c.target = words[2];
  for (int i = 1; i < verb->args; ++i) {
    c.value[i - 1] = Number(words[2 + i], c.verb + " value", path, line);
  }
  for (size_t i = 2 + positional; i < words.size(); ++i) {
    ApplyOption(words[i], path, line, &c);
  }
  return c;
}

}  // namespace

std::string InteractionName(const ScriptCommand& command) {
  return command.name.empty() ? command.target : command.name;
}

Script ParseScript(const std::string& text, const std::string& path) {
  Script script;
  script.path = path;
  std::istringstream in(text);
  std::string raw;
  bool has_end = false;
  double last = 0;
  for (int line = 1; std::getline(in, raw); ++line) {
    const std::vector<std::string> words = Words(raw);
    if (words.empty()) continue;
    ScriptCommand command = ParseLine(words, path, line);
    if (has_end) Fail(path, line, "command after 'end'");
    if (command.t < last) {
      Fail(path, line,
           "time " + words[0] +
               " is earlier than the line before; times must "
               "not decrease");
    }
    last = command.t;
    if (command.kind == CommandKind::kEnd) {
      has_end = true;
      script.end_s = command.t;
      continue;
    }
    script.end_s = std::max(script.end_s, command.t + command.over + 1.0);
    script.commands.push_back(std::move(command));
  }
  return script;
}

Script ReadScriptFile(const std::string& path) {
  std::ifstream file(path);
  if (!file) throw ScriptError("script '" + path + "': cannot be read");
  std::ostringstream text;
  text << file.rdbuf();
  return ParseScript(text.str(), path);
}

std::string FormatCommand(const ScriptCommand& c) {
  std::ostringstream out;
  out << c.t << " " << c.verb;
  if (!c.target.empty()) out << " " << c.target;
  if (c.kind == CommandKind::kMove || c.kind == CommandKind::kRotate) {
    out << " " << c.value.x << " " << c.value.y << " " << c.value.z;
  } else if (c.kind == CommandKind::kTurn) {
    out << " " << c.value.x;
  }
  if (!c.name.empty()) out << " as=" << c.name;
  if (c.kind == CommandKind::kAction) {
    const char* arms[] = {"right", "left", "both"};
    out << " arm=" << arms[static_cast<int>(c.arm)];
    if (c.primitive != 0) out << " primitive=" << c.primitive;
    if (c.direction != 0) out << " direction=" << c.direction;
  }
  if (c.character != 0) out << " character=" << c.character;
  if (c.over > 0) out << " over=" << c.over;
  return out.str();
}

}  // namespace objik::exp
