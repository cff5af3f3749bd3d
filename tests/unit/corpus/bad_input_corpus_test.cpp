// Every case of the bad-input corpus (tests/data/bad/README.md) is refused with exactly its
// expected message, and no case of the command line writes anything.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "apps/pushgrasp/cli.hpp"
#include "geometry/errors/diagnostics.hpp"
#include "planner/io/hand_file.hpp"
#include "planner/io/robot_file.hpp"
#include "planner/io/scene_file.hpp"
#include "planner/io/simulation_file.hpp"
#include "robot/srdf_loader.hpp"
#include "robot/urdf_loader.hpp"

namespace pushgrasp {
namespace {

namespace fs = std::filesystem;

const fs::path kCorpus = fs::path(PUSHGRASP_TEST_DATA_DIR) / "bad";

std::string ReadText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

/// With PUSHGRASP_CORPUS_UPDATE=1 the test writes what it got as the case's expectation (for a new
/// case: write the input, run, read the .expected it wrote, and keep it only if it says the right thing).
bool Updating() {
  const char* update = std::getenv("PUSHGRASP_CORPUS_UPDATE");
  return update != nullptr && std::string(update) == "1";
}

void WriteExpectation(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

std::string Replaced(std::string text, const std::string& from, const std::string& to) {
  for (std::size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size())) {
    text.replace(at, from.size(), to);
  }
  return text;
}

/// Sets the working directory for one case and restores it.
class WorkingDirectory {
 public:
  explicit WorkingDirectory(const fs::path& dir) : previous_(fs::current_path()) { fs::current_path(dir); }
  ~WorkingDirectory() { fs::current_path(previous_); }
  WorkingDirectory(const WorkingDirectory&) = delete;
  WorkingDirectory& operator=(const WorkingDirectory&) = delete;

 private:
  fs::path previous_;
};

/// The shipped WAM's model: SRDF cases are checked against its links.
const robot::RobotModel& Wam() {
  static const robot::RobotModel model = [] {
    const fs::path wam = fs::path(PUSHGRASP_SOURCE_DATA_DIR) / "robots" / "wam";
    return robot::LoadUrdf(wam / "wam7.urdf", {{{"wam_description", wam}}, {}}).model;
  }();
  return model;
}

/// The loader each file folder is read with; it must throw InputError.
using Loader = std::function<void(const std::string& file)>;
const std::map<std::string, std::pair<std::string, Loader>>& FileLoaders() {
  static const std::map<std::string, std::pair<std::string, Loader>> loaders = {
      {"urdf", {".urdf", [](const std::string& f) { robot::LoadUrdf(f); }}},
      {"srdf", {".srdf", [](const std::string& f) { robot::LoadSrdf(f, Wam()); }}},
      {"scene", {".yaml", [](const std::string& f) { planner::LoadScene(f); }}},
      {"hand", {".yaml", [](const std::string& f) { planner::LoadHand(f); }}},
      {"robot", {".yaml", [](const std::string& f) { planner::LoadRobot(f); }}},
      {"simulation", {".yaml", [](const std::string& f) { planner::LoadSimulation(f); }}},
  };
  return loaders;
}

struct Case {
  std::string folder;  ///< "urdf", ..., "cli"
  fs::path input;      ///< the case's input file
  fs::path expected;   ///< NAME.expected
};

std::vector<Case> AllCases() {
  std::vector<Case> cases;
  for (const auto& [folder, loader] : FileLoaders()) {
    for (const fs::directory_entry& entry : fs::directory_iterator(kCorpus / folder)) {
      if (entry.path().extension() == loader.first) {
        cases.push_back({folder, entry.path(), fs::path(entry.path()).replace_extension(".expected")});
      }
    }
  }
  for (const fs::directory_entry& entry : fs::directory_iterator(kCorpus / "cli")) {
    if (entry.path().extension() == ".args") {
      cases.push_back({"cli", entry.path(), fs::path(entry.path()).replace_extension(".expected")});
    }
  }
  std::sort(cases.begin(), cases.end(), [](const Case& a, const Case& b) { return a.input < b.input; });
  return cases;
}

std::string CaseName(const testing::TestParamInfo<Case>& info) {
  std::string name = info.param.folder + "_" + info.param.input.stem().string();
  std::replace_if(name.begin(), name.end(), [](char c) { return !std::isalnum(static_cast<unsigned char>(c)); }, '_');
  return name;
}

class BadInputCorpusTest : public testing::TestWithParam<Case> {};

TEST_P(BadInputCorpusTest, IsRefusedWithItsExpectedMessage) {
  const Case& c = GetParam();
  if (!Updating()) {
    ASSERT_TRUE(fs::is_regular_file(c.expected)) << c.expected << " is missing: every case says what it expects";
  }
  const std::string expected = Updating() ? "" : ReadText(c.expected);
  if (c.folder == "cli") {
    const fs::path scratch = fs::path(testing::TempDir()) / ("corpus_" + c.input.stem().string());
    fs::remove_all(scratch);
    fs::create_directories(scratch);
    std::vector<std::string> args;
    std::istringstream lines(ReadText(c.input));
    for (std::string line; std::getline(lines, line);) {
      line = Replaced(Replaced(line, "{data}", PUSHGRASP_SOURCE_DATA_DIR), "{bad}", kCorpus.string());
      args.push_back(line);
    }
    std::ostringstream out, err;
    int code = 0;
    {
      const WorkingDirectory in_scratch(scratch);
      code = apps::RunPushgrasp(args, out, err);
    }
    EXPECT_EQ(code, 2) << "stdout:\n" << out.str() << "stderr:\n" << err.str();
    if (Updating()) WriteExpectation(c.expected, err.str());
    else EXPECT_EQ(err.str(), expected);
    EXPECT_TRUE(fs::is_empty(scratch)) << "a refused command wrote into " << scratch;
    fs::remove_all(scratch);
    return;
  }
  const WorkingDirectory in_case_folder(c.input.parent_path());
  std::string diagnostics;
  try {
    FileLoaders().at(c.folder).second(c.input.filename().string());
    ADD_FAILURE() << c.input << " was accepted";
  } catch (const InputError& e) {
    for (const Diagnostic& d : e.diagnostics()) diagnostics += d.ToString() + "\n";
  }
  if (Updating()) WriteExpectation(c.expected, diagnostics);
  else EXPECT_EQ(diagnostics, expected) << c.input;
}

INSTANTIATE_TEST_SUITE_P(Cases, BadInputCorpusTest, testing::ValuesIn(AllCases()), CaseName);

TEST(BadInputCorpus, HasCasesInEveryFolder) {
  std::map<std::string, int> counts;
  for (const Case& c : AllCases()) ++counts[c.folder];
  for (const auto& [folder, loader] : FileLoaders()) EXPECT_GT(counts[folder], 0) << folder;
  EXPECT_GT(counts["cli"], 0);
}

TEST(BadInputCorpus, EveryExpectationHasACase) {
  for (const char* folder : {"urdf", "scene", "hand", "robot", "simulation", "cli"}) {
    for (const fs::directory_entry& entry : fs::directory_iterator(kCorpus / folder)) {
      if (entry.path().extension() != ".expected") continue;
      const std::string ext = std::string(folder) == "cli" ? ".args" : FileLoaders().at(folder).first;
      EXPECT_TRUE(fs::exists(fs::path(entry.path()).replace_extension(ext))) << entry.path() << " has no input";
    }
  }
}

}  // namespace
}  // namespace pushgrasp
