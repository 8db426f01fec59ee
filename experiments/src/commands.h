// The subcommands of `objik`; each returns an exit code and may throw
// SceneError / std::runtime_error, which RunCli reports in one line.
#ifndef OBJIK_EXP_SRC_COMMANDS_H_
#define OBJIK_EXP_SRC_COMMANDS_H_

#include <ostream>
#include <string>

namespace objik::exp {

// `objik view`.
struct ViewArgs {
  std::string scene;
  std::string character;
  std::string mode = "kinematic";
  bool headless = false;
  int frames = 0;
  int width = 1280;
  int height = 720;
  std::string screenshot;
  std::string record;
  std::string script;
  std::string clip = "idle";
  bool mode_given = false;  // --mode was on the command line
  // --catch: seeded throws at the character, one per T key (headless: one
  // at the start), the catcher's prediction drawn; dynamic unless --mode
  bool catch_throws = false;
  int seed = 1;           // the throws' seed
  bool air_drag = false;  // --air-drag: the scene filled with air
};
int RunView(const ViewArgs& args, std::ostream& out, std::ostream& err);

// `objik identify`.
struct IdentifyArgs {
  std::string scene;
  std::string character;
  bool json = false;
};
int RunIdentify(const IdentifyArgs& args, std::ostream& out, std::ostream& err);

// `objik run`.
struct RunArgs {
  std::string experiment;
  std::string scene;
  int seed = 1;
  int trials = 0;  // 0 = the experiment's default
  std::string out = "results/latest";
  std::string mode = "kinematic";
  std::string method = "analytic";
  bool mode_given = false;  // --mode was on the command line
  double obs_noise_mm = 0;  // --obs-noise-mm (catch)
  double obs_rate_hz = 0;   // --obs-rate-hz (catch; 0 = every step)
  double latency_ms = 0;    // --latency-ms (catch)
  bool air_drag = false;    // --air-drag (catch)
};
int RunExperiment(const RunArgs& args, std::ostream& out, std::ostream& err);

// `objik list`.
int RunList(std::ostream& out);

// The scene `make view` and the experiments use by default.
std::string DefaultScenePath();

}  // namespace objik::exp

#endif  // OBJIK_EXP_SRC_COMMANDS_H_
