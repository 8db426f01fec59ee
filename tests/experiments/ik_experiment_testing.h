// Shared helpers of the reach / jitter / track driver tests: run a driver
// in-process and read its summary back.
#ifndef OBJIK_TESTS_EXPERIMENTS_IK_EXPERIMENT_TESTING_H_
#define OBJIK_TESTS_EXPERIMENTS_IK_EXPERIMENT_TESTING_H_

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "cli_runner.h"
#include "objik/exp/experiment.h"
#include "objik/exp/results_io.h"

namespace objik::exp::testing {

// A fresh output folder under the temporary directory.
inline std::string FreshDir(const std::string& name) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / "objik_ik_experiments" / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

// Runs built-in experiment `name` on the default scene with `trials` and
// `seed`, writing into `out_dir`; returns its summary.
inline Summary RunSmall(const std::string& name, int trials, int seed,
                        const std::string& out_dir,
                        const std::string& mode = "kinematic") {
  RunConfig config;
  config.experiment = name;
  config.scene = Source("scenes/table.xml");
  config.seed = seed;
  config.trials = trials;
  config.out_dir = out_dir;
  config.mode = mode;
  const Experiment* experiment = ExperimentRegistry::BuiltIn().Find(name);
  if (experiment == nullptr) throw std::runtime_error("no experiment " + name);
  ResultSink sink(name, nullptr, false);
  experiment->Run(config, &sink);
  return WriteRunOutputs(config, sink, "test", OBJIK_SOURCE_DIR);
}

// The whole text of a file.
inline std::string ReadText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace objik::exp::testing

#endif  // OBJIK_TESTS_EXPERIMENTS_IK_EXPERIMENT_TESTING_H_
