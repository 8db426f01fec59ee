// Runs `objik` in-process for tests, capturing exit code and output.
#ifndef OBJIK_TESTS_EXPERIMENTS_CLI_RUNNER_H_
#define OBJIK_TESTS_EXPERIMENTS_CLI_RUNNER_H_

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "objik/exp/cli.h"

namespace objik::exp::testing {

// What one `objik` call returned.
struct Result {
  int code;
  std::string out;
  std::string err;
};

// Runs `objik args...` through RunCli.
inline Result Objik(std::vector<std::string> args) {
  args.insert(args.begin(), "objik");
  std::vector<const char*> argv;
  for (const std::string& arg : args) argv.push_back(arg.c_str());
  std::ostringstream out, err;
  const int code = RunCli(static_cast<int>(argv.size()), argv.data(), out, err);
  return {code, out.str(), err.str()};
}

// A file of the source tree.
inline std::string Source(const std::string& relative) {
  return std::string(OBJIK_SOURCE_DIR) + "/" + relative;
}

// Writes `text` to a scene file in the temporary folder `folder`.
inline std::string WriteScene(const std::string& folder,
                              const std::string& name,
                              const std::string& text) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / folder;
  std::filesystem::create_directories(dir);
  const std::filesystem::path path = dir / name;
  std::ofstream(path) << text;
  return path.string();
}

// The whole file as bytes ("" when it cannot be read).
inline std::string ReadFile(const std::filesystem::path& path) {
  std::ifstream file(path, std::ios::binary);
  std::ostringstream text;
  text << file.rdbuf();
  return text.str();
}

// An empty folder `folder`/`name` under the temporary directory (created
// when `create`).
inline std::filesystem::path FreshDir(const std::string& folder,
                                      const std::string& name,
                                      bool create = true) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / folder / name;
  std::filesystem::remove_all(dir);
  if (create) std::filesystem::create_directories(dir);
  return dir;
}

// True when `text` is exactly one newline-terminated line.
inline bool OneLine(const std::string& text) {
  return !text.empty() && text.find('\n') == text.size() - 1;
}

}  // namespace objik::exp::testing

#endif  // OBJIK_TESTS_EXPERIMENTS_CLI_RUNNER_H_
