// `pushgrasp capture`: a cylinder run writes a complete JSON whose region matches the library's,
// and every kind of bad input gives exit code 2, a clear message and no output files. (Box runs
// trace with the simulator for minutes, so they are exercised through the library tests.)

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

#include "apps/pushgrasp/cli.hpp"
#include "planner/io/hand_file.hpp"
#include "regions/capture_region.hpp"
#include "regions/sweep_capture.hpp"

namespace pushgrasp::apps {
namespace {

namespace fs = std::filesystem;

fs::path DataDir() {
  const char* env = std::getenv("PUSHGRASP_DATA_DIR");
  return env != nullptr ? fs::path(env) : fs::path(PUSHGRASP_SOURCE_DATA_DIR);
}

class CaptureCommandTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("pushgrasp_capture_test_" + std::string(info->name()) + "_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  /// Runs `pushgrasp capture` with the hand file and output paths filled in.
  int Run(std::vector<std::string> args) {
    args.insert(args.begin(), "capture");
    for (const std::string& extra : {std::string("--hand"), Hand(), std::string("--json"), Json(), std::string("--svg"), Svg()}) {
      args.push_back(extra);
    }
    out_.str("");
    err_.str("");
    return RunPushgrasp(args, out_, err_);
  }
  std::string Hand() const { return hand_.empty() ? (DataDir() / "hands" / "barrett.yaml").string() : hand_; }
  std::string Json() const { return (dir_ / "capture.json").string(); }
  std::string Svg() const { return (dir_ / "capture.svg").string(); }
  bool NothingWritten() const { return fs::is_empty(dir_); }

  fs::path dir_;
  std::string hand_;
  std::ostringstream out_, err_;
};

TEST_F(CaptureCommandTest, CylinderRegionIsWrittenAsTheLibraryComputesIt) {
  ASSERT_EQ(Run({"--cylinder", "0.033", "--aperture", "0.16", "--distance", "0.12"}), kExitOk) << err_.str();
  std::ifstream in(Json());
  const nlohmann::json json = nlohmann::json::parse(in);
  EXPECT_EQ(json["object"]["type"], "cylinder");
  EXPECT_EQ(json["bound"], "inner");
  EXPECT_DOUBLE_EQ(json["aperture"].get<double>(), 0.16);
  EXPECT_DOUBLE_EQ(json["distance"].get<double>(), 0.12);
  EXPECT_LE(json["tolerance"].get<double>(), 1e-4);
  ASSERT_EQ(json["slices"].size(), 1u);
  const mechanics::ObjectShape can = mechanics::ObjectShape::Cylinder(0.033, 0.12);
  const regions::CaptureRegion expected = regions::PushGraspCaptureRegionInner(
      can, planner::LoadHand(Hand()), 0.16, 0.12, mechanics::PushParameterRanges::Defaults(can));
  EXPECT_NEAR(json["slices"][0]["area"].get<double>(), expected.region.slices()[0].xy.Area(), 1e-12);
  EXPECT_EQ(json["slices"][0]["polygons"][0]["outer"].size(), expected.region.slices()[0].xy.NumVertices());
  ASSERT_EQ(json["trajectories"].size(), 5u);
  for (const auto& t : json["trajectories"]) EXPECT_EQ(t["outcome"], "captured");
  EXPECT_NE(out_.str().find("closed form"), std::string::npos);
  EXPECT_NE(out_.str().find("certainty: certified"), std::string::npos) << out_.str();
  EXPECT_EQ(json["certainty"]["kind"], "certified");
  EXPECT_TRUE(fs::file_size(Svg()) > 1000);
}

TEST_F(CaptureCommandTest, CylinderSweepRegionIsWrittenInTheSweepFrame) {
  ASSERT_EQ(Run({"--cylinder", "0.033", "--aperture", "0.16", "--distance", "0.12", "--action", "sweep"}), kExitOk)
      << err_.str();
  std::ifstream in(Json());
  const nlohmann::json json = nlohmann::json::parse(in);
  EXPECT_EQ(json["action"], "sweep");
  EXPECT_NE(json["frame"].get<std::string>().find("sweep"), std::string::npos);
  const mechanics::ObjectShape can = mechanics::ObjectShape::Cylinder(0.033, 0.12);
  const regions::SweepCapture expected(can, planner::LoadHand(Hand()), 0.16, mechanics::PushParameterRanges::Defaults(can));
  ASSERT_EQ(json["slices"].size(), 1u);
  EXPECT_NEAR(json["slices"][0]["area"].get<double>(), expected.Region(0.12).region.slices()[0].xy.Area(), 1e-12);
  ASSERT_EQ(json["trajectories"].size(), 5u);
  for (const auto& t : json["trajectories"]) EXPECT_TRUE(t["succeeded"].get<bool>());
  EXPECT_NE(out_.str().find("sweep capture region"), std::string::npos);
}

TEST_F(CaptureCommandTest, BadInputGivesExitCode2AndWritesNothing) {
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"--cylinder", "-0.01", "--aperture", "0.16", "--distance", "0.1"}, "--cylinder: must be a number in [0.001, 1] m, got '-0.01'"},
      {{"--box", "0.1", "0", "--aperture", "0.16", "--distance", "0.1"}, "--box: must be a number in [0.001, 1] m, got '0'"},
      {{"--cylinder", "0.033", "--box", "0.1", "0.06", "--aperture", "0.16", "--distance", "0.1"}, "exactly one object"},
      {{"--aperture", "0.16", "--distance", "0.1"}, "exactly one object"},
      {{"--cylinder", "0.033", "--aperture", "0.08", "--distance", "0.1"}, "too small for a disk"},
      {{"--box", "0.10", "0.07", "--aperture", "0.08", "--distance", "0.1"}, "too small for box"},
      {{"--cylinder", "0.033", "--aperture", "0.5", "--distance", "0.1"}, "aperture"},
      {{"--cylinder", "0.033", "--aperture", "0.16", "--distance", "-1"}, "--distance: must be a number in [0.001, 1] m"},
      {{"--cylinder", "0.033", "--aperture", "0.16", "--distance", "0.1", "--tolerance", "0"}, "--tolerance: must be"},
      {{"--cylinder", "0.033", "--aperture", "0.16", "--distance", "0.1", "--mu", "0", "1e308"}, "--mu: must be"},
      {{"--cylinder", "0.033", "--aperture", "0.16", "--distance", "0.1", "--c", "0.01", "inf"}, "--c: must be"},
      {{"--cylinder", "0.033", "--aperture", "0.16", "--distance", "0.1", "--height", "0x10"}, "--height: must be"},
      {{"--cylinder", "0.033", "--aperture", "0.16", "--distance", "0.1", "--slices", "2.5"}, "--slices: must be an integer"},
      {{"--cylinder", "0.033", "--aperture", "0.16", "--distance", "0.1", "--trajectories", "-1"}, "--trajectories: must be"},
      {{"--cylinder", "0.033", "--aperture", "0.16", "--distance", "0.1", "--mu", "1", "0"}, "--mu needs"},
      {{"--cylinder", "0.033", "--aperture", "0.16", "--distance", "0.1", "--c", "0.01", "0.5"}, "bounding radius"},
      {{"--cylinder", "0.033", "--aperture", "0.16"}, "--distance is required"},
      {{"--cylinder", "0.033", "--aperture", "0.16", "--distance", "0.1", "--action", "poke"}, "--action must be push-grasp or sweep"},
      {{"--box", "0.1", "0.06", "--aperture", "0.16", "--distance", "0.4", "--action", "sweep"}, "sweeps up to 0.3 m"},
  };
  for (const auto& [args, message] : cases) {
    EXPECT_EQ(Run(args), kExitBadInput) << message;
    EXPECT_NE(err_.str().find(message), std::string::npos) << "expected '" << message << "' in: " << err_.str();
    EXPECT_TRUE(NothingWritten()) << message;
  }
}

// Every distance up to the limit (1 m) works: long pushes used to end in "internal error: ring:
// self-intersecting" (issue 10, item 6), and the written tolerance is a number.
TEST_F(CaptureCommandTest, LongPushesUpToTheLimitGiveARegion) {
  for (const auto& [radius, distance] : std::vector<std::pair<std::string, std::string>>{
           {"0.033", "1"}, {"0.033", "0.75"}, {"0.01", "1"}, {"0.001", "1"}, {"0.033", "0.001"}}) {
    ASSERT_EQ(Run({"--cylinder", radius, "--aperture", "0.16", "--distance", distance}), kExitOk)
        << radius << " " << distance << ": " << err_.str();
    std::ifstream in(Json());
    const nlohmann::json json = nlohmann::json::parse(in);
    EXPECT_TRUE(json["tolerance"].is_number()) << radius << " " << distance;
    EXPECT_LE(json["tolerance"].get<double>(), 1e-4) << radius << " " << distance;
    EXPECT_GT(json["measure"].get<double>(), 0.0) << radius << " " << distance;
  }
}

TEST_F(CaptureCommandTest, BadHandFileIsReportedWithItsLocation) {
  hand_ = (dir_ / "hand.yaml").string();
  std::ofstream(hand_) << "name: h\npalm_width: 0.28\nfinger_radius: -0.012\n";
  EXPECT_EQ(Run({"--cylinder", "0.033", "--aperture", "0.16", "--distance", "0.1"}), kExitBadInput);
  EXPECT_NE(err_.str().find("hand.yaml:3:16: error: finger_radius"), std::string::npos) << err_.str();
  fs::remove(hand_);
  EXPECT_TRUE(NothingWritten());
}

}  // namespace
}  // namespace pushgrasp::apps
