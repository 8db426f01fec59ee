// The report step: gnuplot scripts and PNGs, REPORT.md (results_io.h).
#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <system_error>

#include "objik/exp/results_io.h"

namespace objik::exp {
namespace {

namespace fs = std::filesystem;

// A gnuplot single-quoted string ('' is a quote).
std::string GnuplotText(const std::string& text) {
  std::string out = "'";
  for (char c : text) {
    out += c;
    if (c == '\'') out += '\'';
  }
  return out + "'";
}

// A single-quoted shell word.
std::string ShellWord(const std::string& text) {
  std::string out = "'";
  for (char c : text)
    out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

// The gnuplot commands of one plot.
std::string PlotCommands(const std::string& experiment, const PlotSpec& plot) {
  const std::string csv =
      experiment + (plot.table.empty() ? "" : "_" + plot.table) + ".csv";
  std::ostringstream out;
  out << "set output " << GnuplotText(experiment + "_" + plot.name + ".png")
      << "\nset title " << GnuplotText(plot.title) << "\n";
  const bool cdf = plot.kind == PlotKind::kCdf;
  out << "set xlabel "
      << GnuplotText(cdf ? (plot.y.empty() ? "" : plot.y[0]) : plot.x)
      << "\nset ylabel "
      << GnuplotText(cdf ? "cumulative fraction"
                         : (plot.y.size() == 1 ? plot.y[0] : ""))
      << "\nplot ";
  for (size_t i = 0; i < plot.y.size(); ++i) {
    if (i > 0) out << ", \\\n     ";
    out << GnuplotText(csv) << " using ";
    if (cdf) {
      out << GnuplotText(plot.y[i]) << ":(1) smooth cnormal with steps";
    } else {
      out << GnuplotText(plot.x) << ":" << GnuplotText(plot.y[i])
          << (plot.kind == PlotKind::kPoints ? " with dots" : " with lines");
    }
    out << " title " << GnuplotText(plot.y[i]);
  }
  out << "\nunset output\n\n";
  return out.str();
}

// Files in `dir` whose names end with `suffix`, sorted.
std::vector<fs::path> FilesEndingWith(const fs::path& dir,
                                      const std::string& suffix) {
  std::vector<fs::path> files;
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end;
       it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (it->is_regular_file(ec) && name.size() > suffix.size() &&
        name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0 &&
        name[0] != '.') {
      files.push_back(it->path());
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

// `dir` and its immediate sub-folders, sorted.
std::vector<fs::path> RunFolders(const fs::path& dir) {
  std::vector<fs::path> folders = {dir};
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end;
       it.increment(ec)) {
    if (it->is_directory(ec)) folders.push_back(it->path());
  }
  std::sort(folders.begin() + 1, folders.end());
  return folders;
}

bool GnuplotOnPath() {
  return std::system("command -v gnuplot >/dev/null 2>&1") == 0;
}

// Runs the scripts of `dir` with gnuplot; returns a note on failures.
std::string RunGnuplot(const fs::path& dir) {
  std::string note;
  for (const fs::path& script : FilesEndingWith(dir, ".gp")) {
    const std::string command =
        "cd " + ShellWord(dir.string()) + " && gnuplot " +
        ShellWord(script.filename().string()) + " >/dev/null 2>&1";
    if (std::system(command.c_str()) != 0) {
      note += (note.empty() ? "gnuplot failed on " : ", ") + script.string();
    }
  }
  return note;
}

// A table cell for a metric: 4 significant digits, "—" for null.
std::string Cell(double value) {
  if (!std::isfinite(value)) return "—";
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value,
                                    std::chars_format::general, 4);
  return std::string(buffer, result.ptr);
}

// Markdown-safe text of a table cell.
std::string Escaped(std::string text) {
  for (size_t at = text.find('|'); at != std::string::npos;
       at = text.find('|', at + 2)) {
    text.insert(at, "\\");
  }
  return text;
}

// `text` with line breaks as spaces.
std::string OneLineText(std::string text) {
  std::replace(text.begin(), text.end(), '\n', ' ');
  return text;
}

// One summary and the folder it was found in.
struct Run {
  std::string folder;  // relative to the report folder ("." = itself)
  Summary summary;
};

// One experiment's runs as a Markdown table: a column per run.
std::string ExperimentTable(const std::vector<const Run*>& runs) {
  std::ostringstream out;
  out << "| |";
  for (const Run* run : runs) out << " `" << Escaped(run->folder) << "` |";
  out << "\n|---|";
  for (size_t i = 0; i < runs.size(); ++i) out << "---|";
  out << "\n";
  const auto row = [&](const std::string& name, auto value_of) {
    out << "| " << Escaped(name) << " |";
    for (const Run* run : runs) out << " " << Escaped(value_of(*run)) << " |";
    out << "\n";
  };
  // the union of config and metric keys, in first-seen order
  OrderedMap<bool> config_keys, metric_keys;
  for (const Run* run : runs) {
    for (const auto& entry : run->summary.config.entries())
      config_keys.Set(entry.first, true);
    for (const auto& entry : run->summary.metrics.entries())
      metric_keys.Set(entry.first, true);
  }
  row("seed", [](const Run& r) { return std::to_string(r.summary.seed); });
  row("trials", [](const Run& r) { return std::to_string(r.summary.trials); });
  row("commit", [](const Run& r) { return r.summary.commit; });
  for (const auto& [key, unused] : config_keys.entries()) {
    row(key, [&key = key](const Run& r) {
      const Value* value = r.summary.config.Find(key);
      if (value == nullptr) return std::string("—");
      const std::string json = value->Json();
      return json.front() == '"' ? json.substr(1, json.size() - 2) : json;
    });
  }
  for (const auto& [key, unused] : metric_keys.entries()) {
    row("**" + key + "**", [&key = key](const Run& r) {
      const double* value = r.summary.metrics.Find(key);
      return value == nullptr ? std::string("—") : Cell(*value);
    });
  }
  return out.str();
}

// What the report folder holds.
struct Found {
  std::vector<Run> runs;              // readable summaries
  std::vector<std::string> problems;  // unreadable ones, why
  std::vector<fs::path> pngs;         // relative to the folder
};

// The summaries and PNGs of `dir` and its immediate sub-folders.
Found Collect(const fs::path& dir) {
  Found found;
  for (const fs::path& folder : RunFolders(dir)) {
    const std::string name =
        folder == dir ? "." : folder.lexically_relative(dir).string();
    for (const fs::path& file : FilesEndingWith(folder, ".summary.json")) {
      try {
        found.runs.push_back({name, ReadSummary(file)});
      } catch (const std::exception& e) {
        found.problems.push_back(e.what());
      }
    }
    for (const fs::path& png : FilesEndingWith(folder, ".png")) {
      found.pngs.push_back(png.lexically_relative(dir));
    }
  }
  return found;
}

// REPORT.md: one table per experiment (in order of appearance), the plots.
std::string ReportMarkdown(const Found& found, const std::string& note) {
  OrderedMap<std::vector<const Run*>> by_experiment;
  for (const Run& run : found.runs) {
    const auto* existing = by_experiment.Find(run.summary.experiment);
    std::vector<const Run*> list =
        existing ? *existing : std::vector<const Run*>{};
    list.push_back(&run);
    by_experiment.Set(run.summary.experiment, list);
  }
  std::ostringstream md;
  md << "# ObjIK results\n\nThe summaries (`*.summary.json`) in this folder "
        "and its sub-folders, as `objik run` wrote them (CONTRACT.md). "
        "Null values show as —.\n\n";
  if (found.runs.empty()) md << "No summaries found.\n\n";
  for (const auto& [experiment, list] : by_experiment.entries()) {
    md << "## " << experiment << "\n\n" << ExperimentTable(list) << "\n";
  }
  for (const std::string& problem : found.problems) {
    md << "- skipped: " << OneLineText(problem) << "\n";
  }
  md << "## Plots\n\n";
  if (!note.empty()) md << "_" << note << "_\n\n";
  for (const fs::path& png : found.pngs) {
    md << "![" << png.stem().string() << "](" << png.string() << ")\n\n";
  }
  if (found.pngs.empty()) md << "No plots.\n";
  return md.str();
}

}  // namespace

void WritePlotScript(const fs::path& dir, const std::string& experiment,
                     const std::vector<PlotSpec>& plots) {
  std::string script =
      "# Plots of `objik run " + experiment +
      "` (written by objik; the report step runs it in this folder).\n"
      "set terminal pngcairo size 960,600 noenhanced\n"
      "set datafile separator comma\nset datafile missing 'nan'\n"
      "set grid\nset key outside right top\n\n";
  for (const PlotSpec& plot : plots) script += PlotCommands(experiment, plot);
  WriteFileAtomically(dir / (experiment + ".gp"),
                      [&](std::ostream& out) { out << script; });
}

ReportOutcome WriteReport(const fs::path& dir) {
  ReportOutcome outcome;
  outcome.report = dir / "REPORT.md";
  // plots first, so the report lists what exists
  if (GnuplotOnPath()) {
    for (const fs::path& folder : RunFolders(dir)) {
      const std::string failed = RunGnuplot(folder);
      if (failed.empty()) continue;
      outcome.note += (outcome.note.empty() ? "" : "; ") + failed;
    }
  } else {
    outcome.note =
        "plots skipped: gnuplot not found on the PATH "
        "(Debian: apt-get install gnuplot-nox)";
  }
  const Found found = Collect(dir);
  const std::string text = ReportMarkdown(found, outcome.note);
  WriteFileAtomically(outcome.report, [&](std::ostream& out) { out << text; });
  outcome.summaries = static_cast<int>(found.runs.size());
  outcome.plots = static_cast<int>(found.pngs.size());
  return outcome;
}

}  // namespace objik::exp
