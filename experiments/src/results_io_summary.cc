// The summary JSON, the source commit and progress lines (results_io.h).
#include <unistd.h>

#include <cctype>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "objik/sim/shell_quote.h"
#include "objik/exp/results_io.h"

namespace objik::exp {
namespace {

namespace fs = std::filesystem;

using sim::ShellQuote;

// Runs a shell command; its standard output goes to `output`. True when it
// exits with 0.
bool Capture(const std::string& command, std::string* output) {
  FILE* pipe = ::popen(command.c_str(), "r");
  if (pipe == nullptr) return false;
  char buffer[256];
  output->clear();
  while (std::fgets(buffer, sizeof buffer, pipe) != nullptr) *output += buffer;
  return ::pclose(pipe) == 0;
}

// A JSON object of `entries` on one line: {"k": v, ...}.
std::string JsonObjectLine(const OrderedMap<Value>& entries) {
  std::string out = "{";
  for (size_t i = 0; i < entries.entries().size(); ++i) {
    const auto& [key, value] = entries.entries()[i];
    if (i > 0) out += ", ";
    out += Value(key).Json() + ": " + value.Json();
  }
  return out + "}";
}

// A config value read back from JSON.
Value ConfigValue(const nlohmann::ordered_json& value) {
  if (value.is_string()) return Value(value.get<std::string>());
  if (value.is_boolean()) return Value(value.get<bool>());
  if (value.is_number_integer()) return Value(value.get<std::int64_t>());
  if (value.is_number()) return Value(value.get<double>());
  return Value(value.dump());
}

}  // namespace

std::string SummaryJson(const Summary& summary) {
  std::string out = "{\n";
  out += "  \"experiment\": " + Value(summary.experiment).Json() + ",\n";
  out += "  \"seed\": " + std::to_string(summary.seed) + ",\n";
  out += "  \"trials\": " + std::to_string(summary.trials) + ",\n";
  out += "  \"commit\": " + Value(summary.commit).Json() + ",\n";
  out += "  \"config\": " + JsonObjectLine(summary.config) + ",\n";
  out += "  \"metrics\": {";
  const auto& metrics = summary.metrics.entries();
  for (size_t i = 0; i < metrics.size(); ++i) {
    out += i == 0 ? "\n" : ",\n";
    out += "    " + Value(metrics[i].first).Json() + ": " +
           Value(metrics[i].second).Json();
  }
  out += metrics.empty() ? "}\n" : "\n  }\n";
  return out + "}\n";
}

void WriteSummary(const fs::path& path, const Summary& summary) {
  const std::string text = SummaryJson(summary);
  WriteFileAtomically(path, [&](std::ostream& out) { out << text; });
}

Summary ReadSummary(const fs::path& path) {
  std::ifstream file(path);
  if (!file) throw std::runtime_error("cannot read '" + path.string() + "'");
  try {
    // ordered_json keeps the file's key order
    const nlohmann::ordered_json json = nlohmann::ordered_json::parse(file);
    Summary summary;
    summary.experiment = json.at("experiment").get<std::string>();
    summary.seed = json.at("seed").get<std::int64_t>();
    summary.trials = json.at("trials").get<std::int64_t>();
    summary.commit = json.at("commit").get<std::string>();
    for (const auto& [key, value] : json.at("config").items()) {
      summary.config.Set(key, ConfigValue(value));
    }
    for (const auto& [key, value] : json.at("metrics").items()) {
      summary.metrics.Set(key, value.is_number()
                                   ? value.get<double>()
                                   : std::numeric_limits<double>::quiet_NaN());
    }
    return summary;
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error("summary '" + path.string() +
                             "': not the CONTRACT.md schema (" + e.what() +
                             ")");
  }
}

std::string SourceCommit(const std::string& source_dir) {
  const std::string git = "git -C " + ShellQuote(source_dir) + " ";
  std::string commit;
  if (!Capture(git + "rev-parse --short HEAD 2>/dev/null", &commit)) {
    return "unknown";
  }
  while (!commit.empty() &&
         std::isspace(static_cast<unsigned char>(commit.back()))) {
    commit.pop_back();
  }
  if (commit.empty()) return "unknown";
  std::string status;
  if (Capture(git + "status --porcelain 2>/dev/null", &status) &&
      !status.empty()) {
    commit += "-dirty";
  }
  return commit;
}

bool StderrIsTerminal() { return ::isatty(STDERR_FILENO) == 1; }

Progress::Progress(std::string label, std::int64_t total, std::ostream* err,
                   bool enabled, std::chrono::milliseconds min_interval)
    : label_(std::move(label)),
      total_(total),
      err_(err),
      enabled_(enabled && err != nullptr),
      min_interval_(min_interval) {}

Progress::~Progress() { Finish(); }

void Progress::Update(std::int64_t done) {
  done_ = done;
  if (!enabled_ || finished_) return;
  const auto now = std::chrono::steady_clock::now();
  if (shown_ && now - last_shown_ < min_interval_) return;
  last_shown_ = now;
  Show(done);
}

void Progress::Finish() {
  if (!enabled_ || finished_) return;
  finished_ = true;
  Show(done_);
  *err_ << "\n" << std::flush;
}

void Progress::Show(std::int64_t done) {
  shown_ = true;
  const double percent =
      total_ > 0 ? 100.0 * static_cast<double>(done) / total_ : 100.0;
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, " (%.0f%%)", percent);
  *err_ << "\r" << label_ << ": " << done << "/" << total_ << buffer
        << std::flush;
}

}  // namespace objik::exp
