// `pushgrasp robot`: the shipped robot's chain, limits and forward kinematics are printed and
// written as the library computes them, and bad arguments or files give exit code 2, a clear
// message and no output files.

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
#include "planner/io/robot_file.hpp"
#include "planner/io/scene_file.hpp"

namespace pushgrasp::apps {
namespace {

namespace fs = std::filesystem;

const fs::path kRobot = fs::path(PUSHGRASP_SOURCE_DATA_DIR) / "robots" / "wam.yaml";

class RobotCommandTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("pushgrasp_robot_command_test_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  int Run(std::vector<std::string> args) {
    args.insert(args.begin(), "robot");
    for (const std::string& extra : {std::string("--json"), Json(), std::string("--svg"), Svg()}) args.push_back(extra);
    out_.str("");
    err_.str("");
    return RunPushgrasp(args, out_, err_);
  }
  std::string Json() const { return (dir_ / "robot.json").string(); }
  std::string Svg() const { return (dir_ / "robot.svg").string(); }
  bool NothingWritten() const { return fs::is_empty(dir_); }
  fs::path dir_;
  std::ostringstream out_, err_;
};

TEST_F(RobotCommandTest, PrintsAndWritesTheChainLimitsAndForwardKinematics) {
  ASSERT_EQ(Run({kRobot.string(), "--q", "0", "0.9", "0", "1.6", "0", "0.6", "0"}), kExitOk) << err_.str();
  std::ifstream in(Json());
  const nlohmann::json json = nlohmann::json::parse(in);
  ASSERT_EQ(json["chain"].size(), 7u);
  EXPECT_EQ(json["chain"][3]["name"], "wam_j4");
  EXPECT_DOUBLE_EQ(json["chain"][3]["upper"].get<double>(), 3.1);
  EXPECT_EQ(json["links"].size(), 16u);
  const planner::LoadedRobot robot = planner::LoadRobot(kRobot.string());
  Eigen::VectorXd q(7);
  q << 0, 0.9, 0, 1.6, 0, 0.6, 0;
  const Eigen::Vector3d p = robot.chain.ToolPose(q).translation();
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(json["tool_pose_in_base"]["position"][k].get<double>(), p[k], 1e-12);
  }
  EXPECT_NE(out_.str().find("chain wam_base -> bhand_grasp_frame, 7 joints"), std::string::npos) << out_.str();
  EXPECT_NE(out_.str().find("wam_j5  [-4.760, 1.240]"), std::string::npos) << out_.str();
  EXPECT_TRUE(fs::file_size(Svg()) > 1000);
}

TEST_F(RobotCommandTest, WithASceneTheArmStandsOnItsBaseAndReportsWhatItPenetrates) {
  const fs::path scene = fs::path(PUSHGRASP_SOURCE_DATA_DIR) / "scenes" / "tabletop.yaml";
  // The hand reaches down onto the can in the middle of the table.
  ASSERT_EQ(Run({"--scene", scene.string(), "--q", "0", "1.0", "0", "1.5", "0", "0.6", "0"}), kExitOk) << err_.str();
  std::ifstream in(Json());
  const nlohmann::json json = nlohmann::json::parse(in);
  EXPECT_EQ(json["penetrations"]["objects"], nlohmann::json::array({"can"}));
  EXPECT_FALSE(json["penetrations"]["support"].get<bool>());
  EXPECT_NEAR(json["base_pose"]["position"][1].get<double>(), -0.7, 1e-12);  // the scene's base
  EXPECT_EQ(json["description"], planner::LoadScene(scene.string()).robot->description);  // the scene's robot
  EXPECT_NE(out_.str().find("in scene 'tabletop': can"), std::string::npos) << out_.str();
  // Folded up, the arm touches nothing.
  ASSERT_EQ(Run({"--scene", scene.string(), "--q", "0", "-0.8", "0", "2.6", "0", "0.3", "0"}), kExitOk) << err_.str();
  EXPECT_NE(out_.str().find("in scene 'tabletop': free"), std::string::npos) << out_.str();
}

TEST_F(RobotCommandTest, BadInputGivesExitCode2AndWritesNothing) {
  const fs::path bad = dir_ / "bad" / "robot.yaml";
  fs::create_directories(bad.parent_path());
  std::ofstream(bad) << "name: r\nurdf: none.urdf\nbase_link: a\ntool_lnk: b\n";
  // The default scene without its robot section.
  const fs::path no_robot = dir_ / "bad" / "scene.yaml";
  {
    std::ifstream scene_in(fs::path(PUSHGRASP_SOURCE_DATA_DIR) / "scenes" / "tabletop.yaml");
    std::stringstream text;
    text << scene_in.rdbuf();
    std::ofstream(no_robot) << text.str().substr(0, text.str().find("robot:"));
  }
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{kRobot.string(), "--q", "0", "0"}, "--q needs 7 values (7 chain joints), got 2"},
      {{kRobot.string(), "--q", "0", "0", "0", "4", "0", "0", "0"}, "--q: wam_j4 = 4 is outside its limits [-0.9, 3.1]"},
      {{kRobot.string(), "--base", "0", "nan", "0"}, "--base: Y must be a number in [-100, 100] m, got 'nan'"},
      {{kRobot.string(), "--base", "1e308", "0", "0"}, "--base: X must be a number in [-100, 100] m, got '1e308'"},
      {{kRobot.string(), "--q", "0", "0", "0", "", "0", "0", "0"}, "--q: must be a number in [-1000, 1000] rad, got an empty argument"},
      {{kRobot.string(), "--scene", (fs::path(PUSHGRASP_SOURCE_DATA_DIR) / "scenes" / "tabletop.yaml").string()},
       "give a robot description file or --scene (whose robot section names one), not both"},
      {{"--scene", ""}, "--scene: needs a file name"},
      {{bad.string()}, "robot.yaml:4:1: error: unknown field 'tool_lnk' (did you mean 'tool_link'?)"},
      {{(dir_ / "absent.yaml").string()}, "absent.yaml: error:"},
      {{"--scene", (fs::path(PUSHGRASP_SOURCE_DATA_DIR) / "scenes" / "tabletop.yaml").string(), "--base", "1", "0", "0"},
       "--base and --scene both give the base pose"},
      {{"--scene", no_robot.string()}, "has no robot section"},
  };
  for (const auto& [args, message] : cases) {
    EXPECT_EQ(Run(args), kExitBadInput) << message;
    EXPECT_NE(err_.str().find(message), std::string::npos) << "expected '" << message << "' in: " << err_.str();
    EXPECT_FALSE(fs::exists(Json()) || fs::exists(Svg())) << message;
  }
}

}  // namespace
}  // namespace pushgrasp::apps
