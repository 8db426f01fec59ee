// Quoting for the commands the host runs through /bin/sh (ffmpeg, git).
#ifndef OBJIK_SIM_SHELL_QUOTE_H_
#define OBJIK_SIM_SHELL_QUOTE_H_

#include <string>

namespace objik::sim {

// `text` as one single-quoted /bin/sh word.
inline std::string ShellQuote(const std::string& text) {
  std::string quoted = "'";
  for (char c : text) {
    if (c == '\'') {
      quoted += "'\\''";
    } else {
      quoted += c;
    }
  }
  return quoted + "'";
}

}  // namespace objik::sim

#endif  // OBJIK_SIM_SHELL_QUOTE_H_
