// CSV and summary files (CONTRACT.md): schema, number format, determinism,
// atomic writes, the commit, progress lines and the report step.
#include "objik/exp/results_io.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <locale>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <string>

#include "cli_runner.h"

namespace objik::exp {
namespace {

namespace fs = std::filesystem;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// A fresh, empty folder under the temporary directory.
fs::path FreshDir(const std::string& name) {
  return testing::FreshDir("objik_results_io_test", name, true);
}

std::string Read(const fs::path& path) { return testing::ReadFile(path); }

// The names of the files in `dir`, sorted, hidden ones included.
std::vector<std::string> Names(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir)) {
    names.push_back(entry.path().filename().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

// A locale whose decimal point is a comma, as in de_DE.
struct CommaDecimal : std::numpunct<char> {
  char do_decimal_point() const override { return ','; }
};

Summary ExampleSummary() {
  Summary summary;
  summary.experiment = "reach";
  summary.seed = 1;
  summary.trials = 300;
  summary.commit = "abc123";
  summary.config.Set("mode", "kinematic");
  summary.config.Set("method", "analytic");
  summary.config.Set("scene", "scenes/table.xml");
  summary.config.Set("speed_mps", 1.5);
  summary.metrics.Set("palm_err_mm_p95", 0.4);
  summary.metrics.Set("reachable", 250);
  summary.metrics.Set("lag_ms", kNaN);
  summary.metrics.Set("track_err_mm_max", kInf);
  return summary;
}

TEST(FormatNumber, IsPercent9gWhateverTheLocale) {
  const std::locale previous = std::locale::global(
      std::locale(std::locale::classic(), new CommaDecimal));
  EXPECT_EQ(FormatNumber(0.5), "0.5");
  EXPECT_EQ(FormatNumber(1.0 / 3), "0.333333333");
  EXPECT_EQ(FormatNumber(123456789012.0), "1.23456789e+11");
  EXPECT_EQ(FormatNumber(1e-12), "1e-12");
  EXPECT_EQ(FormatNumber(300), "300");
  EXPECT_EQ(FormatNumber(-0.0), "-0");
  EXPECT_EQ(FormatNumber(kNaN), "nan");
  EXPECT_EQ(FormatNumber(-kInf), "-inf");
  std::locale::global(previous);
}

TEST(Value, QuotesCsvTextOnlyWhenNeeded) {
  EXPECT_EQ(Value("cylinder").Csv(), "cylinder");
  EXPECT_EQ(Value("a,b").Csv(), "\"a,b\"");
  EXPECT_EQ(Value("say \"hi\"").Csv(), "\"say \"\"hi\"\"\"");
  EXPECT_EQ(Value(42).Csv(), "42");
  EXPECT_EQ(Value(true).Csv(), "1");
  EXPECT_EQ(Value(0.25).Csv(), "0.25");
  EXPECT_EQ(Value(kNaN).Json(), "null");
  EXPECT_EQ(Value("tab\there \"q\"").Json(), "\"tab\\u0009here \\\"q\\\"\"");
}

TEST(WriteCsv, WritesTheHeaderThenOneLinePerRow) {
  const fs::path dir = FreshDir("csv");
  CsvTable table({"trial", "primitive", "palm_err_mm", "grabbed"});
  table.AddRow({0, "cylinder", 0.123456789123, true});
  table.AddRow({1, "box, edge", kNaN, false});
  WriteCsv(dir / "reach.csv", table);
  EXPECT_EQ(Read(dir / "reach.csv"),
            "trial,primitive,palm_err_mm,grabbed\n"
            "0,cylinder,0.123456789,1\n"
            "1,\"box, edge\",nan,0\n");
  EXPECT_EQ(table.Column("palm_err_mm")[0], 0.123456789123);
  EXPECT_THROW(table.Column("nope"), std::invalid_argument);
}

TEST(WriteCsv, RejectsRowsOfTheWrongWidth) {
  CsvTable table({"a", "b"});
  EXPECT_THROW(table.AddRow({1}), std::invalid_argument);
  EXPECT_THROW(CsvTable({"a", "a"}), std::invalid_argument);
  const fs::path dir = FreshDir("width");
  EXPECT_THROW(WriteCsv(dir / "x.csv", {"a", "b"}, 2,
                        [](size_t, CsvRow* row) { row->push_back(1); }),
               std::invalid_argument);
  EXPECT_TRUE(Names(dir).empty());  // nothing half-written
}

TEST(WriteCsv, IsByteIdenticalForTheSameInputs) {
  const fs::path dir = FreshDir("determinism");
  const auto fill = [](size_t i, CsvRow* row) {
    *row = {static_cast<int>(i), std::sin(0.1 * i) * 1e-3, "x"};
  };
  WriteCsv(dir / "a.csv", {"i", "err", "tag"}, 1000, fill);
  WriteCsv(dir / "b.csv", {"i", "err", "tag"}, 1000, fill);
  EXPECT_EQ(Read(dir / "a.csv"), Read(dir / "b.csv"));
  EXPECT_EQ(Read(dir / "a.csv").size(), fs::file_size(dir / "b.csv"));
}

TEST(WriteFileAtomically, CreatesTheFolderAndLeavesNoTemporaryFile) {
  const fs::path dir = FreshDir("atomic") / "deep" / "er";
  WriteFileAtomically(dir / "f.txt", [](std::ostream& out) { out << "one"; });
  EXPECT_EQ(Read(dir / "f.txt"), "one");
  WriteFileAtomically(dir / "f.txt", [](std::ostream& out) { out << "two"; });
  EXPECT_EQ(Read(dir / "f.txt"), "two");
  EXPECT_EQ(Names(dir), std::vector<std::string>{"f.txt"});
}

TEST(WriteFileAtomically, KeepsThePreviousFileWhenTheWriterFails) {
  const fs::path dir = FreshDir("interrupted");
  CsvTable table({"i"});
  table.AddRow({7});
  WriteCsv(dir / "reach.csv", table);
  const std::string before = Read(dir / "reach.csv");
  // a writer that dies after 500 rows (as an interrupted run would)
  EXPECT_THROW(WriteCsv(dir / "reach.csv", {"i"}, 1000,
                        [](size_t i, CsvRow* row) {
                          if (i == 500) throw std::runtime_error("interrupted");
                          row->push_back(static_cast<int>(i));
                        }),
               std::runtime_error);
  EXPECT_EQ(Read(dir / "reach.csv"), before);
  EXPECT_EQ(Names(dir), std::vector<std::string>{"reach.csv"});
}

TEST(WriteFileAtomically, NamesTheFileWhenTheFolderCannotBeCreated) {
  const fs::path file = FreshDir("blocked") / "file";
  std::ofstream(file) << "x";  // a file where a folder should be
  try {
    WriteFileAtomically(file / "out.csv", [](std::ostream&) {});
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos)
        << e.what();
  }
}

TEST(SummaryJson, HasTheContractShapeAndOrder) {
  EXPECT_EQ(SummaryJson(ExampleSummary()),
            "{\n"
            "  \"experiment\": \"reach\",\n"
            "  \"seed\": 1,\n"
            "  \"trials\": 300,\n"
            "  \"commit\": \"abc123\",\n"
            "  \"config\": {\"mode\": \"kinematic\", \"method\": \"analytic\", "
            "\"scene\": \"scenes/table.xml\", \"speed_mps\": 1.5},\n"
            "  \"metrics\": {\n"
            "    \"palm_err_mm_p95\": 0.4,\n"
            "    \"reachable\": 250,\n"
            "    \"lag_ms\": null,\n"
            "    \"track_err_mm_max\": null\n"
            "  }\n"
            "}\n");
}

TEST(SummaryJson, ReadsBackInTheSameOrder) {
  const fs::path dir = FreshDir("summary");
  WriteSummary(dir / "reach.summary.json", ExampleSummary());
  const Summary read = ReadSummary(dir / "reach.summary.json");
  EXPECT_EQ(SummaryJson(read).substr(0, 60),
            SummaryJson(ExampleSummary()).substr(0, 60));
  ASSERT_EQ(read.metrics.entries().size(), 4u);
  EXPECT_EQ(read.metrics.entries()[1].first, "reachable");
  EXPECT_TRUE(std::isnan(*read.metrics.Find("lag_ms")));
  EXPECT_EQ(read.config.entries()[3].first, "speed_mps");
  std::ofstream(dir / "bad.summary.json") << "{\"experiment\": 3}";
  EXPECT_THROW(ReadSummary(dir / "bad.summary.json"), std::runtime_error);
}

TEST(SourceCommit, IsAShortHashOrUnknown) {
  const std::string commit = SourceCommit(OBJIK_SOURCE_DIR);
  EXPECT_TRUE(
      std::regex_match(commit, std::regex("([0-9a-f]{4,40}(-dirty)?)|unknown")))
      << commit;
  EXPECT_EQ(SourceCommit(FreshDir("not_a_repo").string()), "unknown");
}

TEST(Progress, IsSilentUnlessEnabled) {
  std::ostringstream err;
  {
    Progress progress("objik run reach", 10, &err, false);
    progress.Update(5);
  }
  EXPECT_EQ(err.str(), "");
}

TEST(Progress, IsRateLimitedAndEndsTheLine) {
  std::ostringstream err;
  {
    Progress progress("objik run reach", 1000, &err, true,
                      std::chrono::hours(1));
    for (int i = 1; i <= 1000; ++i) progress.Update(i);
  }
  EXPECT_EQ(
      err.str(),
      "\robjik run reach: 1/1000 (0%)\robjik run reach: 1000/1000 (100%)\n");
}

TEST(WriteReport, TabulatesEverySummaryAndNotesMissingGnuplot) {
  const fs::path dir = FreshDir("report");
  WriteSummary(dir / "reach.summary.json", ExampleSummary());
  Summary dynamic = ExampleSummary();
  dynamic.config.Set("mode", "dynamic");
  dynamic.metrics.Set("palm_err_mm_p95", 3.25);
  WriteSummary(dir / "dynamic" / "reach.summary.json", dynamic);
  const std::string path = std::getenv("PATH");
  setenv("PATH", "/nonexistent", 1);
  const ReportOutcome outcome = WriteReport(dir);
  setenv("PATH", path.c_str(), 1);
  EXPECT_EQ(outcome.summaries, 2);
  EXPECT_NE(outcome.note.find("gnuplot not found"), std::string::npos);
  const std::string report = Read(dir / "REPORT.md");
  EXPECT_NE(report.find("## reach"), std::string::npos) << report;
  EXPECT_NE(report.find("| **palm_err_mm_p95** | 0.4 | 3.25 |"),
            std::string::npos)
      << report;
  EXPECT_NE(report.find("| mode | kinematic | dynamic |"), std::string::npos);
  EXPECT_NE(report.find("| **lag_ms** | — | — |"), std::string::npos);
  EXPECT_NE(report.find("gnuplot not found"), std::string::npos);
}

TEST(WriteReport, DrawsThePlotsWithGnuplot) {
  if (std::system("command -v gnuplot >/dev/null 2>&1") != 0) {
    GTEST_SKIP() << "gnuplot not installed";
  }
  const fs::path dir = FreshDir("plots");
  CsvTable table({"t", "speed", "err_mm"});
  for (int i = 0; i < 100; ++i)
    table.AddRow({i * 0.002, std::sin(i * 0.03), i % 7});
  WriteCsv(dir / "jitter_profile.csv", table);
  WriteCsv(dir / "jitter.csv", table);
  WritePlotScript(
      dir, "jitter",
      {{"speed", "palm speed", "profile", "t", {"speed"}, PlotKind::kLines},
       {"err", "error distribution", "", "", {"err_mm"}, PlotKind::kCdf}});
  WriteSummary(dir / "jitter.summary.json", ExampleSummary());
  const ReportOutcome outcome = WriteReport(dir);
  EXPECT_EQ(outcome.note, "");
  EXPECT_EQ(outcome.plots, 2);
  EXPECT_GT(fs::file_size(dir / "jitter_speed.png"), 1000u);
  EXPECT_GT(fs::file_size(dir / "jitter_err.png"), 1000u);
  EXPECT_NE(Read(dir / "REPORT.md").find("![jitter_err](jitter_err.png)"),
            std::string::npos);
}

TEST(CompareWithBaseline, FailsOnlyBeyondTheToleranceInTheWorseDirection) {
  Summary baseline = ExampleSummary();
  baseline.metrics.Set("reach_sparc_p50", -1.5);
  baseline.metrics.Set("step_us_p50", 100);
  Summary current = baseline;
  current.metrics.Set("palm_err_mm_p95", 0.43);   // within 10 %
  current.metrics.Set("reach_sparc_p50", -1.70);  // 13 % worse
  current.metrics.Set("step_us_p50", 900);        // timings are ignored
  current.metrics.Set("lag_ms", 12);              // null baseline: ignored
  const std::vector<Regression> regressions =
      CompareWithBaseline(current, baseline);
  ASSERT_EQ(regressions.size(), 1u);
  EXPECT_EQ(regressions[0].metric, "reach_sparc_p50");
  EXPECT_DOUBLE_EQ(regressions[0].limit, -1.5 - 0.15 - 1e-6);
  EXPECT_NE(Describe("jitter", regressions[0]).find("reach_sparc_p50 = -1.7"),
            std::string::npos);
  current.metrics.Set("palm_err_mm_p95", 0.5);  // 25 % worse
  EXPECT_EQ(CompareWithBaseline(current, baseline).size(), 2u);
  current.metrics.Set("palm_err_mm_p95", 0.1);  // better is fine
  current.metrics.Set("reach_sparc_p50", -1.2);
  EXPECT_TRUE(CompareWithBaseline(current, baseline).empty());
}

TEST(CompareWithBaseline, AMissingMetricIsARegression) {
  const Summary baseline = ExampleSummary();
  Summary current;
  const std::vector<Regression> regressions =
      CompareWithBaseline(current, baseline);
  ASSERT_EQ(regressions.size(), 1u);  // reachable: a count; lag, max: null
  EXPECT_EQ(regressions[0].metric, "palm_err_mm_p95");
  EXPECT_EQ(DefaultBaselineRule("grabbed_fraction").better, Better::kHigher);
  EXPECT_EQ(DefaultBaselineRule("solve_ns_p50").better, Better::kIgnored);
  EXPECT_EQ(DefaultBaselineRule("swivel_flips").better, Better::kLower);
}

}  // namespace
}  // namespace objik::exp
