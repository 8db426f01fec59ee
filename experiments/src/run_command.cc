// `objik run`: the runner over the experiment registry (experiment.h) and
// the CLI entry point (commands.h).
#include <chrono>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <sstream>

#include "commands.h"
#include "objik/exp/cli.h"
#include "objik/exp/experiment.h"
#include "objik/exp/results_io.h"

namespace objik::exp {
namespace {

namespace fs = std::filesystem;

// `scene` relative to the source tree when it lies inside it (so summaries
// read "scenes/table.xml" on every machine), else as given.
std::string SceneForSummary(const std::string& scene,
                            const std::string& source_dir) {
  std::error_code ec;
  const fs::path file = fs::weakly_canonical(scene, ec);
  const fs::path root = fs::weakly_canonical(source_dir, ec);
  if (ec || root.empty()) return scene;
  const fs::path relative = file.lexically_relative(root);
  if (relative.empty() || *relative.begin() == "..") return scene;
  return relative.string();
}

// The file stem of a table: EXPERIMENT or EXPERIMENT_NAME.
std::string TableStem(const std::string& experiment, const std::string& name) {
  return name.empty() ? experiment : experiment + "_" + name;
}

// `text` on one line (line breaks become "; ").
std::string OneLine(const std::string& text) {
  std::string line;
  for (char c : text) {
    if (c == '\n' || c == '\r') {
      if (!line.empty() && line.back() != ' ') line += "; ";
    } else {
      line += c;
    }
  }
  while (!line.empty() && (line.back() == ' ' || line.back() == ';'))
    line.pop_back();
  return line;
}

// "a, b and c".
std::string ListText(const std::vector<std::string>& names) {
  std::string text;
  for (size_t i = 0; i < names.size(); ++i) {
    if (i > 0) text += i + 1 == names.size() ? " and " : ", ";
    text += names[i];
  }
  return text;
}

// Runs one experiment and writes its outputs; prints one line on `out`.
void RunOne(const Experiment& experiment, RunConfig config,
            const std::string& commit, const std::string& source_dir,
            std::ostream& out, std::ostream& err) {
  config.experiment = experiment.Name();
  if (config.trials <= 0) config.trials = experiment.DefaultTrials();
  ResultSink sink(experiment.Name(), &err, config.progress);
  const auto start = std::chrono::steady_clock::now();
  experiment.Run(config, &sink);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start)
          .count();
  WriteRunOutputs(config, sink, commit, source_dir);
  char time[32];
  std::snprintf(time, sizeof time, "%.1f s", seconds);
  out << "objik run " << experiment.Name() << ": " << config.trials
      << " trials in " << time << "; wrote "
      << (fs::path(config.out_dir) / (experiment.Name() + ".summary.json"))
             .string()
      << "\n";
}

// The experiments `config.experiment` names; prints why on failure.
int Select(const ExperimentRegistry& registry, const RunConfig& config,
           std::vector<const Experiment*>* selected, std::ostream& out,
           std::ostream& err) {
  const std::vector<std::string>& known = SuiteOrder();
  if (config.experiment == "all") {
    *selected = registry.Suite();
    std::vector<std::string> missing;
    for (const std::string& name : known) {
      if (registry.Find(name) == nullptr) missing.push_back(name);
    }
    if (selected->empty()) {
      out << "objik run all: 0 of " << known.size()
          << " experiments are implemented yet (" << ListText(missing)
          << " arrive with issue 5); nothing was run and nothing written to '"
          << config.out_dir << "'\n";
    } else if (!missing.empty()) {
      out << "objik run all: not implemented yet, skipped: "
          << ListText(missing) << "\n";
    }
    return kExitOk;
  }
  if (const Experiment* experiment = registry.Find(config.experiment)) {
    selected->push_back(experiment);
    return kExitOk;
  }
  if (std::find(known.begin(), known.end(), config.experiment) != known.end()) {
    err << "objik run " << config.experiment
        << ": not implemented yet (issue 5); scene '" << config.scene
        << "' loads\n";
    return kExitRuntimeError;
  }
  err << "objik run: unknown experiment '" << config.experiment
      << "'; expected one of " << ListText(known) << " or all\n";
  return kExitUsageError;
}

// The runs `config` asks for: itself, or with --method all / --mode all one
// per method and mode, each in the sub-folder METHOD_MODE of --out (the
// report of --out then tabulates them side by side).
std::vector<RunConfig> Sweep(const RunConfig& config) {
  const bool all_methods = config.method == "all";
  const bool all_modes = config.mode == "all";
  if (!all_methods && !all_modes) return {config};
  const std::vector<std::string> methods =
      all_methods ? MethodNames() : std::vector<std::string>{config.method};
  const std::vector<std::string> modes =
      all_modes ? ModeNames() : std::vector<std::string>{config.mode};
  std::vector<RunConfig> sweep;
  for (const std::string& method : methods) {
    for (const std::string& mode : modes) {
      RunConfig run = config;
      run.method = method;
      run.mode = mode;
      run.out_dir = (fs::path(config.out_dir) / (method + "_" + mode)).string();
      sweep.push_back(run);
    }
  }
  return sweep;
}

}  // namespace

Summary WriteRunOutputs(const RunConfig& config, const ResultSink& sink,
                        const std::string& commit,
                        const std::string& source_dir) {
  const fs::path dir(config.out_dir);
  for (const auto& [name, table] : sink.tables()) {
    WriteCsv(dir / (TableStem(sink.experiment(), name) + ".csv"), *table);
  }
  if (!sink.plots().empty()) {
    WritePlotScript(dir, sink.experiment(), sink.plots());
  }
  Summary summary;
  summary.experiment = sink.experiment();
  summary.seed = config.seed;
  summary.trials = config.trials;
  summary.commit = commit;
  summary.config.Set("mode", config.mode);
  summary.config.Set("method", config.method);
  summary.config.Set("air_drag", config.air_drag ? 1 : 0);
  summary.config.Set("scene", SceneForSummary(config.scene, source_dir));
  for (const auto& [key, value] : sink.config().entries()) {
    summary.config.Set(key, value);
  }
  for (const auto& [key, value] : sink.metrics().entries()) {
    summary.metrics.Set(key, value);
  }
  SetTimingMetrics(sink.timings(), &summary.metrics);
  WriteSummary(dir / (sink.experiment() + ".summary.json"), summary);
  return summary;
}

int RunExperiments(const ExperimentRegistry& registry, const RunConfig& config,
                   const std::string& source_dir, std::ostream& out,
                   std::ostream& err) {
  // the common set-up: the scene must host an experiment
  std::vector<RunConfig> sweep = Sweep(config);
  sweep.front().LoadWorld();
  std::vector<const Experiment*> selected;
  const int code = Select(registry, config, &selected, out, err);
  if (code != kExitOk || selected.empty()) return code;
  const std::string commit = SourceCommit(source_dir);
  for (const RunConfig& run : sweep) {
    for (const Experiment* experiment : selected) {
      RunOne(*experiment, run, commit, source_dir, out, err);
    }
  }
  const ReportOutcome report = WriteReport(config.out_dir);
  out << "objik run: report " << report.report.string() << " ("
      << report.summaries << " summaries, " << report.plots << " plots)"
      << (report.note.empty() ? "" : "; " + report.note) << "\n";
  return kExitOk;
}

int RunExperiment(const RunArgs& args, std::ostream& out, std::ostream& err) {
  RunConfig config;
  config.experiment = args.experiment;
  config.scene = args.scene;
  config.seed = args.seed;
  config.trials = args.trials;
  config.out_dir = args.out;
  config.mode = args.mode;
  config.method = args.method;
  config.mode_given = args.mode_given;
  config.obs_noise_mm = args.obs_noise_mm;
  config.obs_rate_hz = args.obs_rate_hz;
  config.latency_ms = args.latency_ms;
  config.air_drag = args.air_drag;
  config.progress = StderrIsTerminal();
  try {
    return RunExperiments(ExperimentRegistry::BuiltIn(), config,
                          OBJIK_SOURCE_DIR, out, err);
  } catch (const std::exception& e) {
    err << "objik run " << args.experiment << ": " << OneLine(e.what()) << "\n";
    return kExitRuntimeError;
  }
}

}  // namespace objik::exp
