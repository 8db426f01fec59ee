#include "objik/exp/cli.h"

#include <CLI/CLI.hpp>
#include <exception>
#include <vector>

#include "commands.h"
#include "objik/exp/experiment.h"

namespace objik::exp {
namespace {

// `names` and "all"
std::vector<std::string> WithAll(std::vector<std::string> names) {
  names.push_back("all");
  return names;
}
const std::vector<std::string> kExperiments = {"reach", "jitter", "track",
                                               "catch", "demo",   "all"};

void AddView(CLI::App& app, ViewArgs* args) {
  CLI::App* view = app.add_subcommand("view", "Open the viewer on a scene");
  view->add_option("scene", args->scene, "MJCF scene file")
      ->default_str(args->scene);
  view->add_option("--character", args->character, "character root body");
  view->add_option("--mode", args->mode, "kinematic | dynamic")
      ->check(CLI::IsMember(ModeNames()));
  view->add_flag("--headless", args->headless, "render offscreen, no window");
  view->add_option("--frames", args->frames,
                   "frames to show (0: until the window closes; headless: the "
                   "initial state)")
      ->check(CLI::NonNegativeNumber);
  view->add_option("--width", args->width, "image width [px]")
      ->check(CLI::Range(16, 7680));
  view->add_option("--height", args->height, "image height [px]")
      ->check(CLI::Range(16, 4320));
  view->add_option("--screenshot", args->screenshot,
                   "write the last frame (PNG)");
  view->add_option("--record", args->record, "write all frames (MP4, ffmpeg)");
  view->add_option("--script", args->script, "timed interaction commands");
  view->add_option("--clip", args->clip, "animation clip to play ('' = none)");
  view->add_flag("--catch", args->catch_throws,
                 "throw objects at the character (T; headless: one at the "
                 "start) and draw the catcher's prediction; dynamic unless "
                 "--mode");
  view->add_option("--seed", args->seed, "--catch: the throws' seed");
  view->add_flag("--air-drag", args->air_drag,
                 "fill the scene with air (MuJoCo's fluid forces)");
}

void AddIdentify(CLI::App& app, IdentifyArgs* args) {
  CLI::App* identify = app.add_subcommand(
      "identify", "Identify the skeletons of a scene (SPEC §3)");
  identify->add_option("scene", args->scene, "MJCF scene file")->required();
  identify->add_option("--character", args->character, "character root body");
  identify->add_flag("--json", args->json, "print JSON (CONTRACT.md)");
}

void AddRun(CLI::App& app, RunArgs* args) {
  CLI::App* run = app.add_subcommand("run", "Run an experiment");
  run->add_option("experiment", args->experiment,
                  "reach | jitter | track | catch | demo | all")
      ->required()
      ->check(CLI::IsMember(kExperiments));
  run->add_option("--scene", args->scene, "MJCF scene file");
  run->add_option("--seed", args->seed, "random seed");
  run->add_option("--trials", args->trials, "number of trials")
      ->check(CLI::NonNegativeNumber);
  run->add_option("--out", args->out, "output folder");
  run->add_option("--mode", args->mode,
                  "kinematic | dynamic | all (a sub-folder of --out each)")
      ->check(CLI::IsMember(WithAll(ModeNames())));
  run->add_option("--method", args->method,
                  "analytic | ccd | fabrik | dls | all (a sub-folder of --out "
                  "each)")
      ->check(CLI::IsMember(WithAll(MethodNames())));
  run->add_option("--obs-noise-mm", args->obs_noise_mm,
                  "catch: observation noise per axis [mm]")
      ->check(CLI::NonNegativeNumber);
  run->add_option("--obs-rate-hz", args->obs_rate_hz,
                  "catch: observation rate [Hz] (0: every step)")
      ->check(CLI::NonNegativeNumber);
  run->add_option("--latency-ms", args->latency_ms,
                  "catch: observation latency [ms]")
      ->check(CLI::NonNegativeNumber);
  run->add_flag("--air-drag", args->air_drag,
                "fill the scene with air (MuJoCo's fluid forces); catch: the "
                "predictor fits the drag");
}

}  // namespace

int RunCli(int argc, const char* const* argv, std::ostream& out,
           std::ostream& err) {
  CLI::App app{"objik: object-based IK on a MuJoCo humanoid", "objik"};
  app.require_subcommand(1);
  ViewArgs view;
  view.scene = DefaultScenePath();
  IdentifyArgs identify;
  RunArgs run;
  run.scene = DefaultScenePath();
  AddView(app, &view);
  AddIdentify(app, &identify);
  AddRun(app, &run);
  app.add_subcommand("list", "List scenes, experiments and clips");
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e, out, err);  // help of the subcommand asked about
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e, out, err);
  } catch (const CLI::ParseError& e) {
    err << "objik: " << e.what() << " (see objik --help)\n";
    return kExitUsageError;
  }
  try {
    if (app.got_subcommand("view")) {
      view.mode_given = app.get_subcommand("view")->count("--mode") > 0;
      return RunView(view, out, err);
    }
    if (app.got_subcommand("identify")) return RunIdentify(identify, out, err);
    if (app.got_subcommand("run")) {
      run.mode_given = app.get_subcommand("run")->count("--mode") > 0;
      return RunExperiment(run, out, err);
    }
    return RunList(out);
  } catch (const std::exception& e) {
    err << "objik: " << e.what() << "\n";
    return kExitRuntimeError;
  }
}

}  // namespace objik::exp
