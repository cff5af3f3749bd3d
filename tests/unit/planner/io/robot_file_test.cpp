// Robot description files: the shipped robot loads (URDF, chain, hand, payload, SRDF), and each
// bad input is reported where it is: in the description file (typos, a chain that does not
// exist, chain joints that differ from the URDF's, a payload out of range), or in the URDF or
// SRDF it names.

#include "planner/io/robot_file.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>
#include <unistd.h>

#include "support/diagnostics.hpp"
#include "unit/planner/io/special_files.hpp"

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
         "hand: " + (kRobots / "../hands/barrett.yaml").string() + "\n"            // 8
         "payload: 4\n"                                                            // 9
         "srdf: " + (kRobots / "wam/wam7.srdf").string() + "\n";                   // 10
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
    const std::string errors = testing::Joined(testing::DiagnosticsOf([&] { LoadRobot(Path()); }));
    // Paths relative to the folder, as the user wrote them.
    std::string relative = errors;
    for (std::size_t at = relative.find(Path()); at != std::string::npos; at = relative.find(Path(), at)) {
      relative.replace(at, Path().size(), "robot.yaml");
    }
    return relative;
  }
  std::string Edited(const std::string& from, const std::string& to, const std::string& base = Base()) const {
    return testing::EditedOnce(base, from, to, "robot description");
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
  EXPECT_EQ(robot.payload(), 4.0);
  EXPECT_EQ(robot.description.srdf, kRobots / "wam/wam7.srdf");
  EXPECT_TRUE(robot.disabled_collisions.empty());  // data/robots/README.md: none are needed
}

TEST_F(RobotFileTest, TheSrdfIsOptionalAndItsPairsAreLoaded) {
  const std::string srdf = (kRobots / "wam/wam7.srdf").string();
  const std::string no_srdf = Edited("srdf: " + srdf + "\n", "");
  std::ofstream(Path()) << no_srdf;
  EXPECT_TRUE(LoadRobot(Path()).description.srdf.empty());
  std::ofstream(dir_ / "pairs.srdf") << "<robot name=\"wam7\">\n"
                                        "  <disable_collisions link1=\"wam_base\" link2=\"wam_link2\" reason=\"Never\"/>\n"
                                        "</robot>\n";
  std::ofstream(Path()) << Edited(srdf, "pairs.srdf");
  const LoadedRobot robot = LoadRobot(Path());
  ASSERT_EQ(robot.disabled_collisions.size(), 1u);
  EXPECT_EQ(robot.disabled_collisions[0].link1, "wam_base");
  EXPECT_EQ(robot.disabled_collisions[0].link2, "wam_link2");
  EXPECT_EQ(robot.disabled_collisions[0].reason, "Never");
}

TEST_F(RobotFileTest, PayloadIsRequiredAndRangeChecked) {
  EXPECT_EQ(Errors(Edited("payload: 4\n", "")), "robot.yaml:1:1: error: missing field 'payload'\n");
  EXPECT_EQ(Errors(Edited("payload: 4", "payload: 200")), "robot.yaml:9:10: error: payload: must be in [0, 100] kg, got 200\n");
  EXPECT_EQ(Errors(Edited("payload: 4", "payload: -1")), "robot.yaml:9:10: error: payload: must be in [0, 100] kg, got -1\n");
  EXPECT_EQ(Errors(Edited("payload: 4", "payload: heavy")),
            "robot.yaml:9:10: error: payload: expected a number, got 'heavy'\n");
  std::ofstream(Path()) << Edited("payload: 4", "payload: 0");
  EXPECT_EQ(LoadRobot(Path()).payload(), 0.0);
}

TEST_F(RobotFileTest, SrdfProblemsAreReportedAtTheFieldAndInTheSrdf) {
  const std::string srdf = (kRobots / "wam/wam7.srdf").string();
  EXPECT_EQ(Errors(Edited(srdf, "absent.srdf")), "robot.yaml:10:7: error: srdf: '" + (dir_ / "absent.srdf").string() +
                                                    "': cannot open the SRDF file: No such file or directory\n");
  const testing::Fifo fifo((dir_ / "fifo").string());
  EXPECT_EQ(Errors(Edited(srdf, fifo.path())),
            "robot.yaml:10:7: error: srdf: '" + fifo.path() + "': cannot read the SRDF file: it is a FIFO\n");
  const std::string bad = (dir_ / "bad.srdf").string();
  std::ofstream(bad) << "<robot name=\"wam7\">\n  <disable_collisions link1=\"wam_base\" link2=\"wam_lnk2\"/>\n</robot>\n";
  EXPECT_EQ(Errors(Edited(srdf, bad)),
            "robot.yaml:10:7: error: srdf: cannot load the SRDF file '" + bad + "' (its diagnostics follow this file's)\n" +
                bad + ":2: error: <disable_collisions>: link2: link 'wam_lnk2' is not in the URDF's robot 'wam7' (did you "
                      "mean 'wam_link2'?)\n");
  EXPECT_EQ(Errors(Edited("srdf: " + srdf, "srdf: [a]")), "robot.yaml:10:7: error: srdf: expected a non-empty name, got a sequence\n");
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
      {Edited("wam/wam7.urdf", "wam/absent.urdf"),
       "robot.yaml:2:7: error: urdf: '" + (kRobots / "wam/absent.urdf").string() + "': cannot open the URDF file: No such file or directory"},
      {Edited("wam_description: ", "other_name: "), "error: link 'wam_base' collision: unknown package 'wam_description'"},
      {Edited("hand: ", "hand: /nowhere"), "robot.yaml:8:7: error: hand: '/nowhere"},
  };
  for (const auto& [text, message] : cases) {
    const std::string errors = Errors(text);
    EXPECT_NE(errors.find(message), std::string::npos) << "expected '" << message << "' in:\n" << errors;
  }
}

// Every problem is told, the URDF's and the hand's together: a missing URDF does not hide a bad hand.
TEST_F(RobotFileTest, TheUrdfAndTheHandAreBothChecked) {
  const std::string hand = (dir_ / "hand.yaml").string();
  std::ofstream(hand) << "name: bad\npalm_width: 1e308\nfinger_radius: 0.012\nfinger_length: 0.09\n"
                         "wrist_length: 0.12\npushing_height: 0.03\napertures: [0.08]\n";
  const std::string urdf = (kRobots / "wam/absent.urdf").string();
  EXPECT_EQ(Errors(Edited("wam/wam7.urdf", "wam/absent.urdf", Edited("hand: " + (kRobots / "../hands/barrett.yaml").string(),
                                                                      "hand: " + hand))),
            "robot.yaml:2:7: error: urdf: '" + urdf + "': cannot open the URDF file: No such file or directory\n"
            "robot.yaml:8:7: error: hand: cannot load the hand file '" + hand + "' (its diagnostics follow this file's)\n" +
            hand + ":2:13: error: palm_width: must be in [0.001, 1] m, got 1e+308\n");
}

// Issue 10, item 10: a FIFO, a directory or an endless stream as the robot description, or as the
// URDF or the hand file it names, is refused at once, at the field naming it.
TEST_F(RobotFileTest, FilesThatAreNotFilesAreRefusedAtOnce) {
  const testing::Fifo fifo((dir_ / "fifo").string());
  for (const auto& [path, kind] : std::vector<std::pair<std::string, std::string>>{
           {fifo.path(), "it is a FIFO"}, {"/dev/zero", "it is a character device"}, {dir_.string(), "it is a directory"}}) {
    std::string errors;
    const double seconds =
        testing::SecondsTaken([&, p = path] { errors = testing::Joined(testing::DiagnosticsOf([&] { LoadRobot(p); })); });
    EXPECT_EQ(errors, path + ": error: cannot read the robot description file: " + kind + "\n");
    EXPECT_LT(seconds, 1.0) << path;
  }
  const std::string urdf = (kRobots / "wam/wam7.urdf").string();
  const std::string hand = (kRobots / "../hands/barrett.yaml").string();
  for (const auto& [path, kind] : std::vector<std::pair<std::string, std::string>>{
           {fifo.path(), "it is a FIFO"}, {"/dev/zero", "it is a character device"}, {dir_.string(), "it is a directory"}}) {
    std::string errors;
    double seconds = testing::SecondsTaken([&, p = path] { errors = Errors(Edited(urdf, p)); });
    EXPECT_EQ(errors, "robot.yaml:2:7: error: urdf: '" + path + "': cannot read the URDF file: " + kind + "\n");
    EXPECT_LT(seconds, 1.0) << path;
    seconds = testing::SecondsTaken([&, p = path] { errors = Errors(Edited(hand, p)); });
    EXPECT_EQ(errors, "robot.yaml:8:7: error: hand: '" + path + "': cannot read the hand file: " + kind + "\n");
    EXPECT_LT(seconds, 1.0) << path;
  }
}

}  // namespace
}  // namespace pushgrasp::planner
