// `pushgrasp precompute` fills the capture cache for a scene's boxes, and a second run reads
// what the first stored without tracing; bad input exits 2 and writes nothing. `pushgrasp
// capture` of the shipped juice box with an empty writable cache reads the shipped traces
// (data/captures) and simulates nothing.

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "apps/pushgrasp/cli.hpp"

namespace pushgrasp::apps {
namespace {

namespace fs = std::filesystem;

fs::path DataDir() {
  const char* env = std::getenv("PUSHGRASP_DATA_DIR");
  return env != nullptr ? fs::path(env) : fs::path(PUSHGRASP_SOURCE_DATA_DIR);
}

/// A small box (cheap to trace) and a can, on a table; no robot.
constexpr const char* kScene = R"(name: small
support:
  name: table
  height: 0.75
  polygon: [[-0.6, -0.4], [0.6, -0.4], [0.6, 0.4], [-0.6, 0.4]]
objects:
  - name: block
    type: box
    dimensions: [0.06, 0.04, 0.1]
    pose:
      position: [0.0, 0.0]
    sigma: [0.01, 0.01, 0.05]
  - name: can
    type: cylinder
    dimensions: [0.12, 0.033]
    pose:
      position: [0.3, 0.0]
    sigma: [0.01, 0.01, 0.05]
goal:
  object: can
)";

class PrecomputeCommandTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("pushgrasp_precompute_test_" + std::string(info->name()) + "_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    std::ofstream(dir_ / "scene.yaml") << kScene;
  }
  void TearDown() override { fs::remove_all(dir_); }

  int Run(std::vector<std::string> args) {
    out_.str("");
    err_.str("");
    return RunPushgrasp(args, out_, err_);
  }
  std::vector<std::string> Precompute(std::vector<std::string> extra) const {
    std::vector<std::string> args = {"precompute", (dir_ / "scene.yaml").string(), "--hand",
                                     (DataDir() / "hands" / "barrett.yaml").string(), "--cache", Cache().string()};
    args.insert(args.end(), extra.begin(), extra.end());
    return args;
  }
  fs::path Cache() const { return dir_ / "cache"; }
  int TraceFiles() const {
    int n = 0;
    if (!fs::exists(Cache())) return 0;
    for (const fs::directory_entry& e : fs::recursive_directory_iterator(Cache())) n += e.path().extension() == ".trace";
    return n;
  }

  fs::path dir_;
  std::ostringstream out_, err_;
};

TEST_F(PrecomputeCommandTest, FillsTheCacheOnceAndReadsItTheSecondTime) {
  // The sweep only: 18 representative slices of a small box, seconds.
  ASSERT_EQ(Run(Precompute({"--action", "sweep"})), kExitOk) << err_.str();
  EXPECT_EQ(TraceFiles(), 18);
  EXPECT_NE(out_.str().find("block sweep: 18 traced, 0 read"), std::string::npos) << out_.str();
  EXPECT_NE(out_.str().find("skipped can: a cylinder"), std::string::npos) << out_.str();
  // stderr is no terminal here: a plain line per region.
  EXPECT_NE(err_.str().find("precompute: block sweep: 18 traced, 0 read (36/36 slices"), std::string::npos)
      << err_.str();
  EXPECT_EQ(err_.str().find('\r'), std::string::npos);

  ASSERT_EQ(Run(Precompute({"--action", "sweep"})), kExitOk) << err_.str();
  EXPECT_NE(out_.str().find("block sweep: 0 traced, 18 read"), std::string::npos) << out_.str();
  EXPECT_EQ(TraceFiles(), 18);
}

TEST_F(PrecomputeCommandTest, ListsApertureTheBoxDoesNotFitAsSkipped) {
  // Nothing to trace: the block fits no aperture given (0.06 needs more than 2 finger radii + 0.04).
  ASSERT_EQ(Run(Precompute({"--action", "push-grasp", "--aperture", "0.05"})), kExitOk) << err_.str();
  EXPECT_NE(out_.str().find("skipped block: push-grasp at aperture 0.05 m (the box does not fit)"), std::string::npos)
      << out_.str();
  EXPECT_EQ(TraceFiles(), 0);
}

TEST_F(PrecomputeCommandTest, BadInputGivesExitCode2AndWritesNothing) {
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {Precompute({"--object", "nosuch"}), "--object: no object 'nosuch' in scene 'small' (objects: block, can)"},
      {Precompute({"--action", "push"}), "--action must be all, push-grasp or sweep, got 'push'"},
      {Precompute({"--aperture", "0.3"}), "--aperture: hand 'barrett_like' cannot take aperture 0.3 m"},
      {Precompute({"--aperture", "nan"}), "--aperture: must be a number"},
      {{"precompute", (dir_ / "scene.yaml").string(), "--cache", Cache().string()}, "names no robot: give the hand"},
      {{"precompute", (dir_ / "missing.yaml").string(), "--cache", Cache().string()}, "missing.yaml"},
      {{"precompute", (dir_ / "scene.yaml").string(), "--no-cache"}, "--no-cache: precompute fills the cache"},
  };
  for (const auto& [args, message] : cases) {
    EXPECT_EQ(Run(args), kExitBadInput) << message;
    EXPECT_NE(err_.str().find(message), std::string::npos) << err_.str();
    EXPECT_FALSE(fs::exists(Cache())) << message;
  }
}

TEST_F(PrecomputeCommandTest, UnwritableCacheIsAnOutputError) {
  std::ofstream(dir_ / "file") << "x";
  std::vector<std::string> args = Precompute({"--action", "sweep"});
  args[5] = (dir_ / "file" / "cache").string();  // under a regular file: cannot be created, even by root
  EXPECT_EQ(Run(args), kExitFailure);
  EXPECT_NE(err_.str().find("pushgrasp: warning: capture cache: cannot create"), std::string::npos) << err_.str();
  EXPECT_NE(err_.str().find("could not write 18 trace files"), std::string::npos) << err_.str();
}

TEST_F(PrecomputeCommandTest, CaptureReadsTheShippedTracesWithAnEmptyCache) {
  // The juice box of data/scenes/tabletop.yaml, with that scene's friction range.
  const std::vector<std::string> args = {"capture", "--box", "0.10", "0.06", "--aperture", "0.16", "--distance", "0.1",
                                         "--mu", "0.1", "0.6",
                                         "--hand", (DataDir() / "hands" / "barrett.yaml").string(), "--cache",
                                         Cache().string(), "--json", (dir_ / "c.json").string(), "--svg",
                                         (dir_ / "c.svg").string(), "--trajectories", "0"};
  ASSERT_EQ(Run(args), kExitOk) << err_.str();
  std::ifstream in(dir_ / "c.json");
  const nlohmann::json json = nlohmann::json::parse(in);
  EXPECT_EQ(json["simulations"].get<long long>(), 0) << "every slice read from data/captures";
  EXPECT_NE(out_.str().find("cache: 9 slices read, 0 traced, 0 written"), std::string::npos) << out_.str();
  EXPECT_EQ(TraceFiles(), 0);
}

}  // namespace
}  // namespace pushgrasp::apps
