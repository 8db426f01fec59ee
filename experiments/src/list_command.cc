// `objik list`: scenes, clips, experiments and demo scenarios.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <vector>

#include "commands.h"
#include "objik/exp/experiment.h"
#include "objik/exp/scenario.h"
#include "objik/exp/cli.h"
#include "objik/sim/scene.h"
#include "objik/sim/world.h"

namespace objik::exp {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> FilesIn(const fs::path& dir, const std::string& ext) {
  std::vector<std::string> names;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return names;
  for (const fs::directory_entry& entry : fs::directory_iterator(dir)) {
    if (entry.path().extension() == ext) {
      names.push_back(entry.path().filename().string());
    }
  }
  std::sort(names.begin(), names.end());
  return names;
}

fs::path SourceDir() { return fs::path(OBJIK_SOURCE_DIR); }

// A loadable scene has a <worldbody>; fragments meant for <include> do not.
bool IsScene(const fs::path& path) {
  std::ifstream file(path);
  const std::string text((std::istreambuf_iterator<char>(file)),
                         std::istreambuf_iterator<char>());
  return text.find("<worldbody") != std::string::npos;
}

}  // namespace

std::string DefaultScenePath() {
  return (SourceDir() / "scenes" / "table.xml").string();
}

int RunList(std::ostream& out) {
  out << "scenes (" << (SourceDir() / "scenes").string() << "):\n";
  for (const std::string& name : FilesIn(SourceDir() / "scenes", ".xml")) {
    if (IsScene(SourceDir() / "scenes" / name)) out << "  scenes/" << name << "\n";
  }
  out << "clips (scenes/clips):\n";
  for (const std::string& name :
       FilesIn(SourceDir() / "scenes" / "clips", ".clip")) {
    out << "  " << fs::path(name).stem().string() << "\n";
  }
  out << "experiments (objik run NAME; all = the suite in this order):\n";
  const ExperimentRegistry& registry = ExperimentRegistry::BuiltIn();
  for (const std::string& name : SuiteOrder()) {
    out << "  " << name
        << (registry.Find(name) ? "" : "  (not implemented yet)") << "\n";
  }
  out << "demo scenarios (objik run demo):\n";
  for (const Scenario& scenario : DemoScenarios()) {
    out << "  " << scenario.name << ": " << scenario.what << "\n";
  }
  return kExitOk;
}

}  // namespace objik::exp
