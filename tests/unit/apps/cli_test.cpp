#include "apps/pushgrasp/cli.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

namespace pushgrasp::apps {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

fs::path DataDir() {
  const char* env = std::getenv("PUSHGRASP_DATA_DIR");
  return env != nullptr ? fs::path(env) : fs::path(PUSHGRASP_SOURCE_DATA_DIR);
}

std::string DefaultScene() { return (DataDir() / "scenes/tabletop.yaml").string(); }

std::string Fixture(const std::string& name) { return std::string(PUSHGRASP_TEST_DATA_DIR) + "/scenes/" + name; }

std::string ReadText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

/// A fresh empty directory per test, removed afterwards.
class CliTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("pushgrasp_cli_test_" + std::string(info->name()) + "_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  int Run(const std::vector<std::string>& args) {
    out_.str("");
    err_.str("");
    return RunPushgrasp(args, out_, err_);
  }

  std::vector<std::string> Listing() const {
    std::vector<std::string> names;
    for (const fs::directory_entry& entry : fs::recursive_directory_iterator(dir_)) {
      names.push_back(fs::relative(entry.path(), dir_).string());
    }
    return names;
  }

  fs::path dir_;
  std::ostringstream out_, err_;
};

void ExpectRingsValid(const Json& polygons, const std::string& what) {
  ASSERT_TRUE(polygons.is_array()) << what;
  for (const Json& polygon : polygons) {
    ASSERT_GE(polygon.at("outer").size(), 3u) << what;
    for (const Json& point : polygon.at("outer")) {
      ASSERT_EQ(point.size(), 2u) << what;
      ASSERT_TRUE(point[0].is_number() && point[1].is_number()) << what;
    }
    for (const Json& hole : polygon.at("holes")) ASSERT_GE(hole.size(), 3u) << what;
  }
}

TEST_F(CliTest, RegionsOnTheDefaultSceneWritesSvgAndJson) {
  const fs::path svg = dir_ / "pictures/deeper/regions.svg";
  const fs::path json = dir_ / "data/regions.json";
  ASSERT_EQ(Run({"regions", DefaultScene(), "--svg", svg.string(), "--json", json.string()}), kExitOk) << err_.str();
  EXPECT_EQ(err_.str(), "");

  const std::string picture = ReadText(svg);
  EXPECT_EQ(picture.rfind("<svg ", 0), 0u);
  EXPECT_EQ(picture.substr(picture.size() - 7), "</svg>\n");
  EXPECT_NE(picture.find("tabletop: regions for goal &apos;can&apos;"), std::string::npos);
  EXPECT_NE(picture.find("G at theta = 0.00 (inner)"), std::string::npos);

  const Json report = Json::parse(ReadText(json));
  EXPECT_EQ(report.at("scene"), "tabletop");
  EXPECT_EQ(report.at("goal_object"), "can");
  EXPECT_EQ(report.at("objects").size(), 7u);
  const Json& regions = report.at("regions");
  EXPECT_EQ(regions.at("uncertainty").at("bound"), "outer");
  EXPECT_EQ(regions.at("volume").at("bound"), "outer");
  EXPECT_EQ(regions.at("ngr_footprint").at("bound"), "outer");
  EXPECT_EQ(regions.at("goal_region").at("bound"), "inner");
  const Json& numbers = report.at("numbers");
  const Json& g_slices = regions.at("goal_region").at("slices");
  EXPECT_EQ(g_slices.size(), numbers.at("goal_slices").get<std::size_t>());
  EXPECT_EQ(g_slices.size(), 1u);  // the goal is a can
  EXPECT_EQ(regions.at("uncertainty").at("slices").size(), numbers.at("uncertainty_slices").get<std::size_t>());
  for (const Json& slice : g_slices) {
    EXPECT_LT(slice.at("theta")[0].get<double>(), slice.at("theta")[1].get<double>());
    ExpectRingsValid(slice.at("polygons"), "G slice");
  }
  ExpectRingsValid(regions.at("volume").at("polygons"), "volume");
  ExpectRingsValid(regions.at("ngr_footprint").at("polygons"), "ngr");
  EXPECT_GT(numbers.at("goal_slice_at_estimate").at("area_m2").get<double>(), 0.0);
  EXPECT_TRUE(numbers.at("goal_contains_uncertainty").is_boolean());
  EXPECT_GT(numbers.at("ngr_area_m2").get<double>(), 0.0);
  EXPECT_TRUE(report.at("timings_ms").at("goal_region").is_number());

  const std::string summary = out_.str();
  EXPECT_NE(summary.find("scene 'tabletop'"), std::string::npos) << summary;
  EXPECT_NE(summary.find("G (inner)"), std::string::npos) << summary;
  EXPECT_NE(summary.find("wrote " + svg.string()), std::string::npos) << summary;
  EXPECT_NE(summary.find("wrote " + json.string()), std::string::npos) << summary;
  // No temporaries left behind.
  for (const std::string& name : Listing()) EXPECT_EQ(name.find(".tmp"), std::string::npos) << name;
}

TEST_F(CliTest, DefaultOutputsGoToOutInTheWorkingDirectory) {
  const fs::path previous = fs::current_path();
  fs::current_path(dir_);
  const int code = Run({"regions", DefaultScene()});
  fs::current_path(previous);
  ASSERT_EQ(code, kExitOk) << err_.str();
  EXPECT_TRUE(fs::is_regular_file(dir_ / "out/regions.svg"));
  EXPECT_TRUE(fs::is_regular_file(dir_ / "out/regions.json"));
}

TEST_F(CliTest, BadSceneReturns2WithLocatedDiagnosticsAndWritesNothing) {
  const fs::path out = dir_ / "out";
  const std::string scene = Fixture("several_problems.yaml");
  EXPECT_EQ(Run({"regions", scene, "--svg", (out / "r.svg").string(), "--json", (out / "r.json").string()}),
            kExitBadInput);
  EXPECT_EQ(err_.str(), scene + ":5:11: error: support.height: expected a number, got a sequence\n" + scene +
                            ":9:11: error: objects[0].type: unknown type 'sphere' (allowed: box, cylinder)\n" + scene +
                            ":15:17: error: objects[1].dimensions: a box needs 3 dimensions [x, y, z], got 2\n" + scene +
                            ":19:11: error: goal.object: no object named 'mug' (objects: can, box)\n");
  EXPECT_EQ(out_.str(), "");
  EXPECT_TRUE(Listing().empty()) << "the output directory was created";
}

TEST_F(CliTest, SyntaxErrorAndMissingFileReturn2) {
  const std::string broken = Fixture("syntax_error.yaml");
  const fs::path svg = dir_ / "r.svg";
  const fs::path json = dir_ / "r.json";
  EXPECT_EQ(Run({"regions", broken, "--svg", svg.string(), "--json", json.string()}), kExitBadInput);
  EXPECT_EQ(err_.str(), broken + ":7:1: error: invalid YAML: end of sequence flow not found\n");
  const std::string missing = (dir_ / "missing.yaml").string();
  EXPECT_EQ(Run({"regions", missing, "--svg", svg.string(), "--json", json.string()}), kExitBadInput);
  EXPECT_EQ(err_.str(), missing + ": error: cannot open the scene file: No such file or directory\n");
  EXPECT_TRUE(Listing().empty());
}

TEST_F(CliTest, BadArgumentsReturn2) {
  const std::vector<std::vector<std::string>> bad = {
      {},                                                         // no subcommand
      {"execute", DefaultScene()},                                // unknown subcommand
      {"regions"},                                                // no scene
      {"regions", DefaultScene(), "--colour", "red"},             // unknown option
      {"regions", DefaultScene(), "--svg"},                       // option without its value
      {"regions", DefaultScene(), "extra.yaml"},                  // one scene only
  };
  for (const std::vector<std::string>& args : bad) {
    std::string joined;
    for (const std::string& a : args) joined += a + " ";
    EXPECT_EQ(Run(args), kExitBadInput) << joined;
    EXPECT_EQ(err_.str().rfind("pushgrasp: error: ", 0), 0u) << joined << "-> " << err_.str();
    EXPECT_NE(err_.str().find("--help"), std::string::npos) << joined;
  }
  EXPECT_TRUE(Listing().empty());
}

TEST_F(CliTest, SameFileForSvgAndJsonIsRejected) {
  const std::string path = (dir_ / "r.out").string();
  EXPECT_EQ(Run({"regions", DefaultScene(), "--svg", path, "--json", path}), kExitBadInput);
  EXPECT_EQ(err_.str(), "pushgrasp: error: --svg and --json name the same file '" + path + "'\n");
  EXPECT_EQ(Run({"regions", DefaultScene(), "--svg", "", "--json", path}), kExitBadInput);
  EXPECT_EQ(err_.str(), "pushgrasp: error: --svg and --json need a file name\n");
  EXPECT_TRUE(Listing().empty());
}

TEST_F(CliTest, UnwritableOutputReturns1AndWritesNeitherFile) {
  // A regular file where a directory is needed: the JSON cannot be written, so the SVG (whose
  // temporary was already written) must not appear either.
  std::ofstream(dir_ / "blocker") << "not a directory\n";
  const fs::path svg = dir_ / "r.svg";
  EXPECT_EQ(Run({"regions", DefaultScene(), "--svg", svg.string(), "--json", (dir_ / "blocker/r.json").string()}),
            kExitFailure);
  EXPECT_EQ(err_.str().rfind("pushgrasp: error: cannot create directory", 0), 0u) << err_.str();
  EXPECT_EQ(Listing(), std::vector<std::string>{"blocker"});
}

TEST_F(CliTest, HelpAndVersion) {
  EXPECT_EQ(Run({"--help"}), kExitOk);
  EXPECT_NE(out_.str().find("regions"), std::string::npos) << out_.str();
  EXPECT_NE(out_.str().find("Exit codes"), std::string::npos) << out_.str();
  EXPECT_EQ(Run({"regions", "--help"}), kExitOk);
  EXPECT_NE(out_.str().find("--svg"), std::string::npos) << out_.str();
  EXPECT_NE(out_.str().find("out/regions.svg"), std::string::npos) << out_.str();
  EXPECT_EQ(Run({"--version"}), kExitOk);
  EXPECT_EQ(out_.str(), std::string("pushgrasp ") + PUSHGRASP_VERSION + "\n");
  EXPECT_TRUE(Listing().empty());
}

}  // namespace
}  // namespace pushgrasp::apps
