// Result files of `objik run` (CONTRACT.md): CSV tables, the summary JSON,
// atomic writes, the source commit, progress on a terminal, and the
// REPORT.md + gnuplot step over an output folder.
//
// Numbers are written with 9 significant digits ("%.9g" in the C locale,
// via std::to_chars), so the same values always give the same bytes,
// whatever the user's locale. Keep wall-clock measurements out of CSVs (put
// them in the summary's metrics): same build + same seed = same CSV bytes.
#ifndef OBJIK_EXP_RESULTS_IO_H_
#define OBJIK_EXP_RESULTS_IO_H_

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <ostream>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace objik::exp {

// "%.9g" of `value` in the C locale; "nan", "inf", "-inf" when not finite.
std::string FormatNumber(double value);

// A CSV cell or a configuration value: a number, an integer or a text.
class Value {
 public:
  // A number (written "%.9g").
  Value(double number) : number_(number) {}  // NOLINT: implicit by design
  // An integer (bool as 0/1), written exactly.
  template <typename T, std::enable_if_t<std::is_integral_v<T>, int> = 0>
  Value(T integer)  // NOLINT
      : kind_(Kind::kInteger), integer_(static_cast<std::int64_t>(integer)) {}
  // A text.
  Value(std::string text)  // NOLINT
      : kind_(Kind::kText), text_(std::move(text)) {}
  // A text.
  Value(const char* text) : kind_(Kind::kText), text_(text) {}  // NOLINT

  // The CSV field: a number, or the text quoted when it holds a comma,
  // quote or line break (RFC 4180).
  std::string Csv() const;
  // The JSON value: a number (null when not finite) or a quoted string.
  std::string Json() const;
  // The value as a number (NaN for a text).
  double AsNumber() const;

 private:
  enum class Kind { kNumber, kInteger, kText };
  Kind kind_ = Kind::kNumber;
  double number_ = 0;
  std::int64_t integer_ = 0;
  std::string text_;
};

// One CSV row, one cell per header column.
using CsvRow = std::vector<Value>;

// A CSV table kept in memory: a header and rows of the same width.
class CsvTable {
 public:
  // Throws std::invalid_argument when the header is empty or has a
  // repeated name.
  explicit CsvTable(std::vector<std::string> header);

  // Appends a row; throws std::invalid_argument when its width is not the
  // header's.
  void AddRow(CsvRow row);
  // The values of column `name` as numbers (NaN for texts). Throws
  // std::invalid_argument when there is no such column.
  std::vector<double> Column(const std::string& name) const;

  // The column names.
  const std::vector<std::string>& header() const { return header_; }
  // The rows, in the order added.
  const std::vector<CsvRow>& rows() const { return rows_; }

 private:
  std::vector<std::string> header_;
  std::vector<CsvRow> rows_;
};

// Writes `path` atomically: `write` streams into a temporary file in the
// same folder (".NAME.tmp-PID"), which is renamed onto `path` only once it
// is complete and flushed. If `write` throws or the disk fails, the
// temporary file is removed, a previous `path` stays as it was, and the
// exception propagates (std::runtime_error naming the file for I/O errors).
// Missing parent folders are created.
void WriteFileAtomically(const std::filesystem::path& path,
                         const std::function<void(std::ostream&)>& write);

// Writes a CSV atomically: the header row, then `row_count` rows that
// `fill_row(i, &row)` produces (the row arrives empty). Throws
// std::invalid_argument (leaving no file) when a row has the wrong width;
// whatever `fill_row` throws leaves the previous file intact.
void WriteCsv(const std::filesystem::path& path,
              const std::vector<std::string>& header, std::size_t row_count,
              const std::function<void(std::size_t, CsvRow*)>& fill_row);
// Writes an in-memory table atomically.
void WriteCsv(const std::filesystem::path& path, const CsvTable& table);

// Keys with values in insertion order; Set() on an existing key replaces
// its value in place.
template <typename T>
class OrderedMap {
 public:
  // Sets `key` (appended the first time).
  void Set(const std::string& key, T value) {
    for (auto& entry : entries_) {
      if (entry.first == key) {
        entry.second = std::move(value);
        return;
      }
    }
    entries_.emplace_back(key, std::move(value));
  }
  // The value of `key`, or nullptr.
  const T* Find(const std::string& key) const {
    for (const auto& entry : entries_) {
      if (entry.first == key) return &entry.second;
    }
    return nullptr;
  }
  // The (key, value) pairs in order.
  const std::vector<std::pair<std::string, T>>& entries() const {
    return entries_;
  }

 private:
  std::vector<std::pair<std::string, T>> entries_;
};

// The summary of one run (CONTRACT.md `EXPERIMENT.summary.json`).
struct Summary {
  std::string experiment;      // e.g. "reach"
  std::int64_t seed = 1;       // --seed
  std::int64_t trials = 0;     // trials actually run
  std::string commit;          // SourceCommit(), e.g. "abc1234-dirty"
  OrderedMap<Value> config;    // mode, method, scene, then extras
  OrderedMap<double> metrics;  // NaN / inf are written as null
};

// The summary as JSON text: keys in the order experiment, seed, trials,
// commit, config, metrics; one metric per line; ends with a newline.
std::string SummaryJson(const Summary& summary);
// Writes SummaryJson() atomically.
void WriteSummary(const std::filesystem::path& path, const Summary& summary);
// Reads a summary file (null metrics become NaN). Throws std::runtime_error
// naming the file when it cannot be read or does not have the schema.
Summary ReadSummary(const std::filesystem::path& path);

// The commit of the source tree at `source_dir`: `git rev-parse --short
// HEAD`, with "-dirty" appended when `git status --porcelain` lists
// anything; "unknown" when git or the repository is missing.
std::string SourceCommit(const std::string& source_dir);

// True when stderr is a terminal (progress is shown only then).
bool StderrIsTerminal();

// A progress line "LABEL: done/total (pct%)" rewritten in place ('\r') on a
// terminal, at most once per `min_interval`; silent when disabled.
class Progress {
 public:
  // Shows progress of `total` steps on `err` when `enabled`.
  Progress(
      std::string label, std::int64_t total, std::ostream* err, bool enabled,
      std::chrono::milliseconds min_interval = std::chrono::milliseconds(250));
  // Ends the line if one was shown.
  ~Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  // Reports that `done` of the total steps are done (rate-limited).
  void Update(std::int64_t done);
  // Shows the final count and ends the line (idempotent).
  void Finish();

 private:
  void Show(std::int64_t done);

  std::string label_;
  std::int64_t total_;
  std::ostream* err_;
  bool enabled_;
  std::chrono::milliseconds min_interval_;
  std::chrono::steady_clock::time_point last_shown_{};
  std::int64_t done_ = 0;
  bool shown_ = false;
  bool finished_ = false;
};

// Which way a metric is better, for the regression tests against
// results/baseline/*.summary.json (issue 5 §5).
enum class Better {
  kLower,    // errors, jitter, lag, flips, violation fractions
  kHigher,   // success fractions, SPARC, LDLJ, *_pass
  kIgnored,  // wall-clock timings and counts
};

// How far a metric may move the wrong way before a regression test fails:
// the limit is baseline +- (absolute + relative * |baseline|).
struct BaselineRule {
  Better better = Better::kLower;  // direction
  double absolute = 1e-6;          // slack in the metric's unit
  double relative = 0.10;          // slack as a fraction of |baseline|
};

// The rule a metric gets by its name: *_us_* and *_ns_* timings and the
// counts (trials, reachable, throws, catchable) are ignored; SPARC, LDLJ,
// *_pass and the success fractions are higher-is-better; all else is
// lower-is-better; slack 10 % + 1e-6.
BaselineRule DefaultBaselineRule(const std::string& metric);

// One metric of a run worse than its baseline allows.
struct Regression {
  std::string metric;  // key in `metrics`
  double baseline;     // the baseline's value
  double current;      // this run's (NaN: missing or null)
  double limit;        // the worst value allowed
};

// Compares every metric of `baseline` (except ignored and null ones) with
// `current`; a metric missing from `current`, or null there, is a
// regression.
std::vector<Regression> CompareWithBaseline(
    const Summary& current, const Summary& baseline,
    const std::function<BaselineRule(const std::string&)>& rule =
        DefaultBaselineRule);

// "reach: palm_err_mm_p95 = 1.2, worse than the limit 0.45 (baseline 0.4)".
std::string Describe(const std::string& experiment,
                     const Regression& regression);

// What kind of picture a PlotSpec draws.
enum class PlotKind {
  kLines,   // y over x, one line through the rows in order
  kPoints,  // y over x as dots (e.g. many trials' profiles in one table)
  kCdf,     // the empirical distribution (cumulative fraction) of y
};

// A plot of one CSV of a run, drawn by gnuplot in the report step.
struct PlotSpec {
  std::string name;            // the PNG is DIR/EXPERIMENT_NAME.png
  std::string title;           // plot title
  std::string table;           // "" = EXPERIMENT.csv, else EXPERIMENT_TABLE.csv
  std::string x;               // x column (unused for kCdf)
  std::vector<std::string> y;  // one series per column
  PlotKind kind = PlotKind::kLines;
};

// Writes DIR/EXPERIMENT.gp atomically: a gnuplot script that, run in DIR,
// draws every plot of `plots` to DIR/EXPERIMENT_NAME.png.
void WritePlotScript(const std::filesystem::path& dir,
                     const std::string& experiment,
                     const std::vector<PlotSpec>& plots);

// What the report step did.
struct ReportOutcome {
  std::filesystem::path report;  // DIR/REPORT.md
  int summaries = 0;             // summaries tabulated
  int plots = 0;                 // PNGs listed
  std::string note;              // e.g. "plots skipped: gnuplot not found"
};

// The report step: runs every DIR/*.gp with gnuplot when `gnuplot` is on the
// PATH (otherwise notes that plots were skipped), then writes DIR/REPORT.md
// atomically, tabulating every *.summary.json in DIR and its immediate
// sub-folders (one table per experiment, one column per run, e.g. the
// methods x modes of reach in sub-folders) and listing the PNGs.
ReportOutcome WriteReport(const std::filesystem::path& dir);

}  // namespace objik::exp

#endif  // OBJIK_EXP_RESULTS_IO_H_
