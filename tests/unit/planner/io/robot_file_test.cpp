// Robot description files: the shipped robot loads (URDF, chain, hand), and each bad input is
// reported where it is: in the description file (typos, a chain that does not exist, chain
// joints that differ from the URDF's), or in the URDF it names.

#include "planner/io/robot_file.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

#include "support/diagnostics.hpp"

namespace pushgrasp::planner {
namespace {

namespace fs = std::filesystem;

const fs::path kRobots = fs::path(PUSHGRASP_SOURCE_DATA_DIR) / "robots";

/// A description of the shipped robot with absolute paths, so that copies load from anywhere.
std::string Base() {
  return "name: wam7\n"                                                            // 1
         "urdf: " + (kRobots / "wam/wam7.urdf").string() + "\n"                   // 2
         "base_link: wam_base\n"                                                   // 3
         "tool_link: bhand_grasp_frame\n"                                          // 4
         "chain_joints: [wam_j1, wam_j2, wam_j3, wam_j4, wam_j5, wam_j6, wam_j7]\n"  // 5
         "packages:\n"                                                             // 6
         "  wam_description: " + (kRobots / "wam").string() + "\n"                 // 7
         "hand: " + (kRobots / "../hands/barrett.yaml").string() + "\n";           // 8
}

class RobotFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("pushgrasp_robot_file_test_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string Path() const { return (dir_ / "robot.yaml").string(); }
  std::string Errors(const std::string& text) {
    std::ofstream(Path()) << text;
    return testing::Joined(testing::DiagnosticsOf([&] { LoadRobot(Path()); }));
  }
  std::string Edited(const std::string& from, const std::string& to) const {
    return testing::EditedOnce(Base(), from, to, "robot description");
  }
  fs::path dir_;
};

TEST_F(RobotFileTest, TheShippedRobotLoadsWithItsChainAndHand) {
  const LoadedRobot robot = LoadRobot((kRobots / "wam.yaml").string());
  EXPECT_EQ(robot.description.name, "wam7");
  EXPECT_EQ(robot.chain.Dof(), 7);
  EXPECT_EQ(robot.chain.ToolLink(), "bhand_grasp_frame");
  EXPECT_EQ(robot.hand.name, "barrett_like");
  EXPECT_EQ(robot.hand.apertures.size(), 9u);
  EXPECT_EQ(robot.model.links.size(), 16u);
  EXPECT_EQ(robot.warnings.size(), 1u);  // the missing visual mesh, on purpose
}

TEST_F(RobotFileTest, EachBadInputIsReportedWhereItIs) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {Edited("tool_link:", "tool_lnk:"), "robot.yaml:4:1: error: unknown field 'tool_lnk' (did you mean 'tool_link'?)"},
      {Edited("tool_link: bhand_grasp_frame", "tool_link: bhand_gone"),
       "robot.yaml:4:12: error: chain: tool link 'bhand_gone' does not exist in"},
      {Edited("base_link: wam_base", "base_link: wam_link9"),
       "robot.yaml:3:12: error: chain: base link 'wam_link9' does not exist in"},
      {Edited("base_link: wam_base", "base_link: bhand_finger1"),
       "robot.yaml:4:12: error: chain: tool link 'bhand_grasp_frame' is not below base link 'bhand_finger1'"},
      {Edited(", wam_j7]", "]"), "robot.yaml:5:15: error: chain_joints: the URDF's chain from 'wam_base' to "
                                 "'bhand_grasp_frame' moves [wam_j1, wam_j2, wam_j3, wam_j4, wam_j5, wam_j6, wam_j7], the "
                                 "file says [wam_j1, wam_j2, wam_j3, wam_j4, wam_j5, wam_j6]"},
      {Edited("chain_joints: [", "chain_joints: 3 #["), "robot.yaml:5:15: error: chain_joints: expected a non-empty sequence"},
      {Edited("wam/wam7.urdf", "wam/absent.urdf"), "absent.urdf: error: cannot open the URDF file"},
      {Edited("wam_description: ", "other_name: "), "error: link 'wam_base' collision: unknown package 'wam_description'"},
      {Edited("hand: ", "hand: /nowhere"), "error: cannot open"},
  };
  for (const auto& [text, message] : cases) {
    const std::string errors = Errors(text);
    EXPECT_NE(errors.find(message), std::string::npos) << "expected '" << message << "' in:\n" << errors;
  }
}

}  // namespace
}  // namespace pushgrasp::planner
