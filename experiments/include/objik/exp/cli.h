// The `objik` command line (CONTRACT.md "Commands").
#ifndef OBJIK_EXP_CLI_H_
#define OBJIK_EXP_CLI_H_

#include <ostream>

namespace objik::exp {

// Exit codes of every objik command (CONTRACT.md).
inline constexpr int kExitOk = 0;
inline constexpr int kExitRuntimeError = 1;
inline constexpr int kExitUsageError = 2;

// Runs `objik` with its arguments; normal output goes to `out`, the one-line
// error messages to `err`. Never throws; returns the exit code.
int RunCli(int argc, const char* const* argv, std::ostream& out,
           std::ostream& err);

}  // namespace objik::exp

#endif  // OBJIK_EXP_CLI_H_
