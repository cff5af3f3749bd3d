#include "planner/io/scene_file.hpp"
#include "support/diagnostics.hpp"
#include "geometry/physical_limits.hpp"
#include "unit/planner/io/special_files.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace pushgrasp::planner {
namespace {

namespace fs = std::filesystem;

fs::path DataDir() {
  const char* env = std::getenv("PUSHGRASP_DATA_DIR");
  return env != nullptr ? fs::path(env) : fs::path(PUSHGRASP_SOURCE_DATA_DIR);
}

std::string ReadText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

/// A valid scene; the bad-input cases below edit it. Line numbers in the expectations refer to it.
constexpr const char* kBase =
    "name: test\n"                                                          // 1
    "support:\n"                                                            // 2
    "  name: table\n"                                                       // 3
    "  height: 0.75\n"                                                      // 4
    "  polygon: [[-0.5, -0.5], [0.5, -0.5], [0.5, 0.5], [-0.5, 0.5]]\n"     // 5
    "objects:\n"                                                            // 6
    "  - name: can\n"                                                       // 7
    "    type: cylinder\n"                                                  // 8
    "    dimensions: [0.12, 0.033]\n"                                       // 9
    "    pose:\n"                                                           // 10
    "      position: [0.0, 0.0]\n"                                          // 11
    "  - name: box\n"                                                       // 12
    "    type: box\n"                                                       // 13
    "    dimensions: [0.1, 0.06, 0.2]\n"                                    // 14
    "    pose:\n"                                                           // 15
    "      position: [0.2, 0.1]\n"                                          // 16
    "      yaw: 0.3\n"                                                      // 17
    "    sigma: [0.01, 0.01, 0.05]\n"                                       // 18
    "goal:\n"                                                               // 19
    "  object: can\n";                                                      // 20

/// kBase with the single occurrence of `from` replaced by `to`.
using testing::Joined;

std::string Edited(const std::string& from, const std::string& to) {
  return testing::EditedOnce(kBase, from, to, "scene");
}

/// kBase with `line` added to the box's entry (at line 19).
std::string WithBoxField(const std::string& line) {
  return Edited("    sigma: [0.01, 0.01, 0.05]\n", "    sigma: [0.01, 0.01, 0.05]\n    " + line + "\n");
}

/// kBase's support section (lines 2 to 5).
constexpr const char* kSupportLines =
    "support:\n"
    "  name: table\n"
    "  height: 0.75\n"
    "  polygon: [[-0.5, -0.5], [0.5, -0.5], [0.5, 0.5], [-0.5, 0.5]]\n";

std::string Without(const std::string& text) { return Edited(text, ""); }

/// kBase with two supports instead of one (7 lines, so objects start at line 9 and the can's
/// position is at line 14): the table, and a board `shelf` over x in [-0.5, 0.1] at z =
/// `shelf_height` (whose text, `old_height`, may be edited); then the single occurrence of `from`
/// replaced by `to`.
std::string TwoSupports(const std::string& from, const std::string& to, const std::string& old_height = "1.0",
                        const std::string& shelf_height = "1.0") {
  std::string shelf =
      "supports:\n"
      "  - name: table\n"
      "    height: 0.75\n"
      "    polygon: [[-0.5, -0.5], [0.5, -0.5], [0.5, 0.5], [-0.5, 0.5]]\n"
      "  - name: shelf\n"
      "    height: 1.0\n"
      "    polygon: [[-0.5, -0.5], [0.1, -0.5], [0.1, 0.5], [-0.5, 0.5]]\n"
      "objects:\n";
  shelf = testing::EditedOnce(shelf, "height: " + old_height, "height: " + shelf_height, "scene");
  // The box at (0.2, 0.1) is off the shelf; on the table (its z gives 0.75).
  const std::string text =
      testing::EditedOnce(Edited(std::string(kSupportLines) + "objects:\n", shelf), "[0.2, 0.1]", "[0.2, 0.1, 0.75]",
                          "scene");
  return testing::EditedOnce(text, from, to, "scene");
}

/// The fields of a box obstacle `wall` clear of kBase's objects (lines 23 to 27 in WithObstacle).
constexpr const char* kWallBox =
    "    type: box\n"                     // 23
    "    dimensions: [0.05, 0.4, 0.3]\n"   // 24
    "    pose:\n"                          // 25
    "      position: [0.4, 0.0, 1.0]\n"    // 26
    "      yaw: 0\n";                      // 27

/// kBase with an obstacle `wall` (line 22) whose fields after its name are `fields`; then, if
/// given, the single occurrence of `from` replaced by `to`.
std::string WithObstacle(const std::string& fields, const std::string& from = "", const std::string& to = "") {
  const std::string text = std::string(kBase) + "obstacles:\n  - name: wall\n" + fields;
  return from.empty() ? text : testing::EditedOnce(text, from, to, "scene");
}

/// The diagnostics ParseScene reports for `text` (empty if it loads).
std::vector<Diagnostic> Problems(const std::string& text) {
  return testing::DiagnosticsOf([&] { ParseScene(text, "test.yaml"); });
}


TEST(Diagnostic, FormatsLocationParts) {
  EXPECT_EQ((Diagnostic{"a.yaml", 3, 7, "bad"}).ToString(), "a.yaml:3:7: error: bad");
  EXPECT_EQ((Diagnostic{"a.yaml", 3, 0, "bad"}).ToString(), "a.yaml:3: error: bad");
  EXPECT_EQ((Diagnostic{"a.yaml", 0, 0, "bad"}).ToString(), "a.yaml: error: bad");
}

TEST(InputError, WhatJoinsAllDiagnostics) {
  const InputError error({{"a.yaml", 1, 2, "first"}, {"a.yaml", 4, 0, "second"}});
  EXPECT_STREQ(error.what(), "a.yaml:1:2: error: first\na.yaml:4: error: second");
  EXPECT_EQ(error.diagnostics().size(), 2u);
  EXPECT_THROW(InputError(std::vector<Diagnostic>{}), std::invalid_argument);
}

TEST(ParseScene, BaseSceneLoadsWithDefaults) {
  const Scene scene = ParseScene(kBase, "test.yaml");
  EXPECT_EQ(scene.name, "test");
  EXPECT_EQ(scene.file, "test.yaml");
  EXPECT_EQ(scene.supports[0].name, "table");
  EXPECT_DOUBLE_EQ(scene.supports[0].height, 0.75);
  ASSERT_EQ(scene.supports[0].ring.size(), 4u);
  EXPECT_DOUBLE_EQ(scene.supports[0].area.Area(), 1.0);
  ASSERT_EQ(scene.objects.size(), 2u);
  EXPECT_EQ(scene.goal_object, "can");
  EXPECT_EQ(&scene.GoalObject(), &scene.objects[0]);

  const SceneObject& can = scene.objects[0];
  EXPECT_EQ(can.shape.kind(), mechanics::ObjectShape::Kind::kCylinder);
  EXPECT_DOUBLE_EQ(can.shape.radius(), 0.033);
  EXPECT_DOUBLE_EQ(can.shape.height(), 0.12);
  EXPECT_DOUBLE_EQ(can.estimate.theta, 0.0);
  EXPECT_DOUBLE_EQ(can.estimate.sigma_x, kDefaultSigmaXy);
  EXPECT_DOUBLE_EQ(can.estimate.sigma_y, kDefaultSigmaXy);
  EXPECT_DOUBLE_EQ(can.estimate.sigma_theta, kDefaultSigmaTheta);

  const SceneObject& box = scene.objects[1];
  EXPECT_EQ(box.shape.kind(), mechanics::ObjectShape::Kind::kBox);
  EXPECT_DOUBLE_EQ(box.shape.size_x(), 0.1);
  EXPECT_DOUBLE_EQ(box.shape.size_y(), 0.06);
  EXPECT_DOUBLE_EQ(box.shape.height(), 0.2);
  EXPECT_DOUBLE_EQ(box.estimate.x, 0.2);
  EXPECT_DOUBLE_EQ(box.estimate.y, 0.1);
  EXPECT_DOUBLE_EQ(box.estimate.theta, 0.3);
  EXPECT_DOUBLE_EQ(box.estimate.sigma_theta, 0.05);

  EXPECT_DOUBLE_EQ(scene.options.epsilon, 0.01);
  EXPECT_EQ(scene.options.uncertainty_slices, 16);
  EXPECT_EQ(scene.options.goal_slices, 36);
}

TEST(ParseScene, OrientationQuaternionGivesYaw) {
  // A yaw of 2.5 rad as the quaternion (0, 0, sin 1.25, cos 1.25); also a 3D position on the support.
  const Scene scene = ParseScene(Edited("      yaw: 0.3\n", "      orientation: [0, 0, " + std::to_string(std::sin(1.25)) +
                                                               ", " + std::to_string(std::cos(1.25)) + "]\n"),
                                 "test.yaml");
  EXPECT_NEAR(scene.objects[1].estimate.theta, 2.5, 1e-5);
  const Scene on_support = ParseScene(Edited("[0.2, 0.1]", "[0.2, 0.1, 0.7500000004]"), "test.yaml");
  EXPECT_DOUBLE_EQ(on_support.objects[1].estimate.x, 0.2);
}

TEST(ParseScene, YawIsWrapped) {
  const Scene scene = ParseScene(Edited("yaw: 0.3", "yaw: 6.5"), "test.yaml");
  EXPECT_NEAR(scene.objects[1].estimate.theta, 6.5 - 2 * M_PI, 1e-12);
}

TEST(ParseScene, OptionsAreRead) {
  const Scene scene =
      ParseScene(std::string(kBase) + "options:\n  epsilon: 0.05\n  uncertainty_slices: 8\n  goal_slices: 12\n", "t");
  EXPECT_DOUBLE_EQ(scene.options.epsilon, 0.05);
  EXPECT_EQ(scene.options.uncertainty_slices, 8);
  EXPECT_EQ(scene.options.goal_slices, 12);
  EXPECT_EQ(scene.options.Uncertainty().slices, 8);
  EXPECT_EQ(scene.options.Goal().slices, 12);
}

TEST(LoadScene, DefaultScene) {
  const Scene scene = LoadScene((DataDir() / "scenes/tabletop.yaml").string());
  EXPECT_EQ(scene.name, "tabletop");
  EXPECT_EQ(scene.supports[0].name, "table");
  EXPECT_DOUBLE_EQ(scene.supports[0].height, 0.75);
  EXPECT_NEAR(scene.supports[0].area.Area(), 1.2 * 0.8, 1e-12);
  EXPECT_EQ(scene.objects.size(), 7u);
  EXPECT_EQ(scene.goal_object, "can");
  const SceneObject& can = scene.GoalObject();
  EXPECT_EQ(can.shape.kind(), mechanics::ObjectShape::Kind::kCylinder);
  EXPECT_DOUBLE_EQ(can.shape.radius(), 0.033);
  EXPECT_DOUBLE_EQ(can.shape.height(), 0.12);
  EXPECT_DOUBLE_EQ(can.estimate.sigma_x, 0.02);
  EXPECT_DOUBLE_EQ(can.estimate.sigma_y, 0.02);
  EXPECT_DOUBLE_EQ(can.estimate.sigma_theta, 0.05);
  for (const SceneObject& object : scene.objects) {
    if (object.name == "cereal_box") {
      EXPECT_NEAR(object.estimate.theta, -0.2, 1e-8);  // given as a quaternion
      EXPECT_DOUBLE_EQ(object.shape.size_x(), 0.20);
      EXPECT_DOUBLE_EQ(object.shape.size_y(), 0.15);
    }
    if (object.name != "can") {
      EXPECT_DOUBLE_EQ(object.estimate.sigma_x, 0.01) << object.name;
    }
  }
}

TEST(LoadScene, DefaultSceneHasTheRobotBesideTheTable) {
  const Scene scene = LoadScene((DataDir() / "scenes/tabletop.yaml").string());
  ASSERT_TRUE(scene.robot.has_value());
  EXPECT_EQ(fs::path(scene.robot->description).filename(), "wam.yaml");
  EXPECT_TRUE(fs::is_regular_file(scene.robot->description));
  EXPECT_NEAR((scene.robot->base.translation() - Eigen::Vector3d(0, -0.7, 1.0)).norm(), 0, 1e-12);
  // Facing +y: the base's x axis is the world's y.
  EXPECT_NEAR((scene.robot->base.linear().col(0) - Eigen::Vector3d::UnitY()).norm(), 0, 1e-12);
}

TEST(LoadScene, BoxGoalScene) {
  const Scene scene = LoadScene((DataDir() / "scenes/box_goal.yaml").string());
  EXPECT_EQ(scene.name, "box_goal");
  const SceneObject& goal = scene.GoalObject();
  EXPECT_EQ(goal.name, "tea_box");
  EXPECT_EQ(goal.shape.kind(), mechanics::ObjectShape::Kind::kBox);
  EXPECT_DOUBLE_EQ(goal.shape.size_x(), 0.10);
  EXPECT_DOUBLE_EQ(goal.shape.size_y(), 0.06);
  EXPECT_DOUBLE_EQ(goal.shape.height(), 0.20);
  EXPECT_DOUBLE_EQ(goal.estimate.theta, 0.3);
}

TEST(LoadScene, UnreadableFiles) {
  const std::string missing = (DataDir() / "scenes/no_such_scene.yaml").string();
  try {
    LoadScene(missing);
    FAIL() << "loaded a missing file";
  } catch (const InputError& e) {
    ASSERT_EQ(e.diagnostics().size(), 1u);
    EXPECT_EQ(e.diagnostics()[0].ToString(), missing + ": error: cannot open the scene file: No such file or directory");
  }
  const std::string directory = (DataDir() / "scenes").string();
  try {
    LoadScene(directory);
    FAIL() << "loaded a directory";
  } catch (const InputError& e) {
    EXPECT_EQ(e.diagnostics().at(0).ToString(), directory + ": error: cannot read the scene file: it is a directory");
  }
}

// Issue 10, item 10: a FIFO, a directory or an endless stream as the scene file is refused at once,
// and so is one as the robot description the scene names (there, at the field naming it).
TEST(LoadScene, FilesThatAreNotFilesAreRefusedAtOnce) {
  const testing::ScratchFolder folder("pushgrasp_scene_special");
  const testing::Fifo fifo((folder.path() / "scene.yaml").string());
  const std::vector<std::pair<std::string, std::string>> cases = {
      {fifo.path(), "it is a FIFO"},
      {folder.path().string(), "it is a directory"},
      {"/dev/zero", "it is a character device"},
  };
  for (const auto& [path, kind] : cases) {
    std::string errors;
    const double seconds = testing::SecondsTaken([&, p = path] { errors = Joined(testing::DiagnosticsOf([&] { LoadScene(p); })); });
    EXPECT_EQ(errors, path + ": error: cannot read the scene file: " + kind + "\n");
    EXPECT_LT(seconds, 1.0) << path;
  }

  const testing::Fifo robot((folder.path() / "robot.yaml").string());
  const std::string scene = folder.Write(
      "with_robot.yaml", std::string(kBase) + "robot:\n  description: robot.yaml\n  base:\n    position: [0, 0, 1]\n");
  std::string errors;
  const double seconds = testing::SecondsTaken([&] { errors = Joined(testing::DiagnosticsOf([&] { LoadScene(scene); })); });
  EXPECT_EQ(errors, scene + ":22:16: error: robot.description: '" + robot.path() +
                        "': cannot read the robot description file: it is a FIFO\n");
  EXPECT_LT(seconds, 1.0);
}

TEST(LoadScene, FixtureDiagnosticsNameTheFile) {
  const std::string path = std::string(PUSHGRASP_TEST_DATA_DIR) + "/scenes/unknown_field.yaml";
  try {
    LoadScene(path);
    FAIL() << "loaded " << path;
  } catch (const InputError& e) {
    ASSERT_EQ(e.diagnostics().size(), 1u);
    EXPECT_EQ(e.diagnostics()[0].ToString(),
              path + ":11:5: error: objects[0]: unknown field 'colour' (allowed fields: name, type, dimensions, pose, sigma, mass, mu, c, movable)");
  }
}

// Full diagnostics for a few cases: file, line, column and text.
TEST(ParseSceneErrors, FullDiagnosticText) {
  EXPECT_EQ(Joined(Problems(Edited("    type: box\n", "    type: box\n    colour: red\n"))),
            "test.yaml:14:5: error: objects[1]: unknown field 'colour' (allowed fields: name, type, dimensions, pose, "
            "sigma, mass, mu, c, movable)\n");
  EXPECT_EQ(Joined(Problems(Edited("height: 0.75", "height: [0.75]"))),
            "test.yaml:4:11: error: support.height: expected a number, got a sequence\n");
  EXPECT_EQ(Joined(Problems(Edited("    dimensions: [0.1, 0.06, 0.2]\n", ""))),
            "test.yaml:12:5: error: objects[1]: missing field 'dimensions'\n");
  EXPECT_EQ(Joined(Problems(Edited("dimensions: [0.1, 0.06, 0.2]", "dimensions: [0.1, -0.06, 0.2]"))),
            "test.yaml:14:23: error: objects[1].dimensions[1]: y must be in [0.001, 1] m, got -0.06\n");
  EXPECT_EQ(Joined(Problems(Edited("object: can", "object: mug"))),
            "test.yaml:20:11: error: goal.object: no object named 'mug' (objects: can, box)\n");
  EXPECT_EQ(Joined(Problems(Edited("[0.2, 0.1]", "[0.03, 0.0]"))),
            "test.yaml:16:17: error: objects[1] 'box' overlaps objects[0] 'can' at their estimated poses\n");
  // A misspelt key: the typo, with a suggestion, and the field it failed to give.
  EXPECT_EQ(Joined(Problems(Edited("dimensions: [0.12, 0.033]", "dimension: [0.12, 0.033]"))),
            "test.yaml:7:5: error: objects[0]: missing field 'dimensions'\n"
            "test.yaml:9:5: error: objects[0]: unknown field 'dimension' (did you mean 'dimensions'?)\n");
}

struct BadCase {
  const char* name;
  std::string text;
  int line;
  const char* message;  // a substring of the diagnostic's message
};

TEST(ParseSceneErrors, EachProblemIsLocatedAndNamed) {
  const std::vector<BadCase> cases = {
      {"not a number", Edited("height: 0.75", "height: abc"), 4, "support.height: expected a number, got 'abc'"},
      {"quoted number", Edited("height: 0.75", "height: \"0.75\""), 4,
       "support.height: expected a number, got the quoted string '0.75'"},
      {"infinite", Edited("height: 0.75", "height: .inf"), 4, "support.height: expected a finite number, got '.inf'"},
      {"null value", Edited("height: 0.75", "height:"), 4, "support.height: expected a number, got nothing (null)"},
      {"zero radius", Edited("[0.12, 0.033]", "[0.12, 0]"), 9, "objects[0].dimensions[1]: radius must be in [0.001, 1] m, got 0"},
      {"cylinder arity", Edited("[0.12, 0.033]", "[0.12]"), 9,
       "objects[0].dimensions: a cylinder needs 2 dimensions [height, radius], got 1"},
      {"box arity", Edited("[0.1, 0.06, 0.2]", "[0.1, 0.06, 0.2, 0.3]"), 14,
       "objects[1].dimensions: a box needs 3 dimensions [x, y, z], got 4"},
      {"dimension not a number", Edited("[0.1, 0.06, 0.2]", "[0.1, wide, 0.2]"), 14,
       "objects[1].dimensions[1]: expected a number, got 'wide'"},
      {"unknown type", Edited("type: box", "type: sphere"), 13,
       "objects[1].type: unknown type 'sphere' (allowed: box, cylinder)"},
      {"type not a scalar", Edited("type: box", "type: [box]"), 13, "objects[1].type: expected a type (box or cylinder)"},
      {"duplicate name", Edited("- name: box", "- name: can"), 12,
       "objects[1]: duplicate object name 'can' (first used by objects[0] at line 7)"},
      {"duplicate field", Edited("    type: box\n", "    type: box\n    type: box\n"), 14,
       "objects[1]: duplicate field 'type' (first given at line 13)"},
      {"not about z", Edited("      yaw: 0.3\n", "      orientation: [0.6, 0.0, 0.0, 0.8]\n"), 17,
       "objects[1].pose.orientation: not a rotation about z: x and y must be 0, got x = 0.6, y = 0"},
      {"non-unit quaternion", Edited("      yaw: 0.3\n", "      orientation: [0, 0, 0.1, 0.9]\n"), 17,
       "objects[1].pose.orientation: not a unit quaternion: its norm is 0.905539"},
      {"quaternion arity", Edited("      yaw: 0.3\n", "      orientation: [0, 0, 1]\n"), 17,
       "objects[1].pose.orientation: expected a quaternion [x, y, z, w], got 3 numbers"},
      {"yaw and orientation", Edited("      yaw: 0.3\n", "      yaw: 0.3\n      orientation: [0, 0, 0, 1]\n"), 16,
       "objects[1].pose: give either 'yaw' or 'orientation', not both"},
      {"z off the support", Edited("[0.0, 0.0]", "[0.0, 0.0, 0.8]"), 11,
       "objects[0].pose.position: z = 0.8 but objects rest on the support, at z = 0.75"},
      {"position arity", Edited("[0.0, 0.0]", "[0.0]"), 11, "objects[0].pose.position: expected [x, y] or [x, y, z], got 1 number"},
      {"missing position", Edited("      position: [0.2, 0.1]\n", ""), 16, "objects[1].pose: missing field 'position'"},
      {"pose not a map", Edited("    pose:\n      position: [0.0, 0.0]\n", "    pose: 3\n"), 10,
       "objects[0].pose: expected a map, got '3'"},
      {"self-intersecting polygon", Edited("[[-0.5, -0.5], [0.5, -0.5], [0.5, 0.5], [-0.5, 0.5]]",
                                           "[[-0.5, -0.5], [0.5, 0.5], [0.5, -0.5], [-0.5, 0.5]]"),
       5, "support.polygon: invalid polygon: "},
      {"two-point polygon", Edited("[[-0.5, -0.5], [0.5, -0.5], [0.5, 0.5], [-0.5, 0.5]]", "[[-0.5, -0.5], [0.5, -0.5]]"),
       5, "support.polygon: invalid polygon: "},
      {"polygon point arity", Edited("[0.5, 0.5], [-0.5", "[0.5, 0.5, 1], [-0.5"), 5,
       "support.polygon[2]: expected a point [x, y], got 3 numbers"},
      {"off the table", Edited("[0.2, 0.1]", "[0.47, 0.1]"), 16,
       "objects[1] 'box': footprint at the estimated pose is not inside support 'table'"},
      {"sigma zero", Edited("[0.01, 0.01, 0.05]", "[0.01, 0, 0.05]"), 18, "objects[1].sigma[1]: sigma_y must be in (0, 1] m, got 0"},
      {"sigma theta negative", Edited("[0.01, 0.01, 0.05]", "[0.01, 0.01, -1]"), 18,
       "objects[1].sigma[2]: sigma_theta must be in [0, 3.14159] rad, got -1"},
      // Issue 10, item 7: every size and position within its physical range, with the range in the message.
      {"huge dimension", Edited("[0.1, 0.06, 0.2]", "[0.1, 0.06, 1e308]"), 14,
       "objects[1].dimensions[2]: z must be in [0.001, 1] m, got 1e+308"},
      {"tiny box", Edited("[0.1, 0.06, 0.2]", "[1e-300, 0.06, 0.2]"), 14,
       "objects[1].dimensions[0]: x must be in [0.001, 1] m, got 1e-300"},
      {"huge radius", Edited("[0.12, 0.033]", "[0.12, 1e308]"), 9,
       "objects[0].dimensions[1]: radius must be in [0.001, 1] m, got 1e+308"},
      {"huge position", Edited("[0.2, 0.1]", "[1e308, 0.1]"), 16,
       "objects[1].pose.position[0]: must be in [-100, 100] m, got 1e+308"},
      {"huge z", Edited("[0.0, 0.0]", "[0.0, 0.0, -1e308]"), 11,
       "objects[0].pose.position[2]: must be in [-100, 100] m, got -1e+308"},
      {"huge yaw", Edited("yaw: 0.3", "yaw: 1e308"), 17, "objects[1].pose.yaw: must be in [-1000, 1000] rad, got 1e+308"},
      {"huge sigma", Edited("[0.01, 0.01, 0.05]", "[1e308, 0.01, 0.05]"), 18,
       "objects[1].sigma[0]: sigma_x must be in (0, 1] m, got 1e+308"},
      {"sigma theta beyond pi", Edited("[0.01, 0.01, 0.05]", "[0.01, 0.01, 4]"), 18,
       "objects[1].sigma[2]: sigma_theta must be in [0, 3.14159] rad, got 4"},
      {"huge support height", Edited("height: 0.75", "height: 1e308"), 4,
       "support.height: must be in [-100, 100] m, got 1e+308"},
      {"huge support point", Edited("[0.5, 0.5], [-0.5", "[0.5, 1e308], [-0.5"), 5,
       "support.polygon[2][1]: must be in [-100, 100] m, got 1e+308"},
      {"tiny epsilon", std::string(kBase) + "options:\n  epsilon: 1e-300\n", 22,
       "options.epsilon: must be in [1e-06, 0.5], got 1e-300"},
      {"robot base huge", std::string(kBase) + "robot:\n  description: t.yaml\n  base:\n    position: [0, 0, 1e308]\n",
       24, "robot.base.position[2]: must be in [-100, 100] m, got 1e+308"},
      {"robot base yaw huge",
       std::string(kBase) + "robot:\n  description: t.yaml\n  base:\n    position: [0, 0, 1]\n    yaw: -1e308\n", 25,
       "robot.base.yaw: must be in [-1000, 1000] rad, got -1e+308"},
      {"sigma arity", Edited("[0.01, 0.01, 0.05]", "[0.01, 0.01]"), 18,
       "objects[1].sigma: expected [sigma_x, sigma_y, sigma_theta], got 2 numbers"},
      {"epsilon range", std::string(kBase) + "options:\n  epsilon: 1.5\n", 22, "options.epsilon: must be in [1e-06, 0.5], got 1.5"},
      {"slices not an integer", std::string(kBase) + "options:\n  goal_slices: 3.5\n", 22,
       "options.goal_slices: expected an integer, got '3.5'"},
      {"slices range", std::string(kBase) + "options:\n  uncertainty_slices: 0\n", 22,
       "options.uncertainty_slices: must be in [1, 32], got 0"},
      {"unknown option", std::string(kBase) + "options:\n  tolerance: 1\n", 22,
       "options: unknown field 'tolerance' (allowed fields: epsilon, uncertainty_slices, goal_slices, mass, mu, c)"},
      {"unknown top-level field", std::string(kBase) + "arm: ur5\n", 21,
       "unknown field 'arm' (allowed fields: name, support, supports, obstacles, objects, goal, options, robot)"},
      {"robot not a map", std::string(kBase) + "robot: ur5\n", 21, "robot: expected a map"},
      {"robot description missing", std::string(kBase) + "robot:\n  description: nowhere.yaml\n  base:\n    position: [0, 0, 1]\n",
       22, "robot.description: 'nowhere.yaml': cannot open the robot description file: No such file or directory"},
      {"robot base position arity", std::string(kBase) + "robot:\n  description: t.yaml\n  base:\n    position: [0, 1]\n", 24,
       "robot.base.position: expected [x, y, z], got 2 numbers"},
      {"robot base quaternion", std::string(kBase) + "robot:\n  description: t.yaml\n  base:\n    position: [0, 0, 1]\n"
       "    orientation: [0, 0, 0, 2]\n", 25, "robot.base.orientation: not a unit quaternion: its norm is 2"},
      {"missing goal", Edited("goal:\n  object: can\n", ""), 1, "missing field 'goal'"},
      {"objects not a sequence", Edited("objects:\n", "objects: 3\nunused:\n"), 6,
       "objects: expected a sequence of objects, got '3'"},
      {"non-scalar key", std::string(kBase) + "[a, b]: 1\n", 21, "expected a field name, got a sequence"},
      {"empty name", Edited("- name: box", "- name: ''"), 12, "objects[1].name: expected a non-empty name"},
      {"name with a newline", Edited("- name: box", "- name: \"bo\\nx\""), 12,
       "objects[1].name: a name must not contain control characters, got 'bo\\nx'"},
      {"name not UTF-8", Edited("- name: box", "- name: \"b\xc3x\""), 12, "objects[1].name: a name must be valid UTF-8"},
      {"key with a tab", std::string(kBase) + "\"a\\tb\": 1\n", 21, "unknown field 'a\\x09b'"},
      {"syntax error", Edited("[0.12, 0.033]", "[0.12, 0.033"), 10, "invalid YAML: end of sequence flow not found"},
      {"top level not a map", "- a\n- b\n", 1,
       "expected a map of scene fields (name, support or supports, obstacles, objects, goal, options, robot), got a "
       "sequence"},
      // Physical parameters of objects, and their scene-wide defaults.
      {"mass zero", WithBoxField("mass: 0"), 19, "objects[1].mass: must be in (0, 100] kg, got 0"},
      {"mass huge", WithBoxField("mass: 1e9"), 19, "objects[1].mass: must be in (0, 100] kg, got 1e+09"},
      {"mass not a number", WithBoxField("mass: heavy"), 19, "objects[1].mass: expected a number, got 'heavy'"},
      {"mu reversed", WithBoxField("mu: [0.8, 0.2]"), 19, "objects[1].mu: expected lo <= hi, got [0.8, 0.2]"},
      {"mu beyond the maximum", WithBoxField("mu: [0, 11]"), 19, "objects[1].mu[1]: must be in [0, 10], got 11"},
      {"mu negative", WithBoxField("mu: -0.1"), 19, "objects[1].mu: must be in [0, 10], got -0.1"},
      {"mu arity", WithBoxField("mu: [0.1, 0.2, 0.3]"), 19,
       "objects[1].mu: expected a range [lo, hi] or one number, got 3 numbers"},
      {"c beyond the bounding radius", WithBoxField("c: [0.01, 0.07]"), 19,
       "objects[1].c: c must be <= the bounding radius 0.0583095 m of the object (no pressure distribution has "
       "more), got 0.07"},
      {"c zero", WithBoxField("c: [0, 0.01]"), 19, "objects[1].c[0]: must be in [0.0001, 1] m, got 0"},
      {"movable not a bool", WithBoxField("movable: yes"), 19, "objects[1].movable: expected true or false, got 'yes'"},
      {"movable quoted", WithBoxField("movable: 'true'"), 19,
       "objects[1].movable: expected true or false, got the quoted string 'true'"},
      {"options mass", std::string(kBase) + "options:\n  mass: -1\n", 22, "options.mass: must be in (0, 100] kg, got -1"},
      {"options mu reversed", std::string(kBase) + "options:\n  mu: [1, 0]\n", 22,
       "options.mu: expected lo <= hi, got [1, 0]"},
      {"options c beyond an object's radius", std::string(kBase) + "options:\n  c: [0.01, 0.05]\n", 22,
       "options.c: c must be <= the bounding radius 0.033 m of objects[0] 'can' (no pressure distribution has more), "
       "got 0.05; give that object its own 'c'"},
      // Supports.
      {"support and supports", std::string(kBase) + "supports: []\n", 21, "give either 'support' or 'supports', not both"},
      {"no support", Without(kSupportLines), 1, "missing field 'support' (or 'supports', a list of them)"},
      {"supports empty", Edited(kSupportLines, "supports: []\n"), 2, "supports: expected a sequence of supports, got an empty one"},
      {"supports not a list", Edited(kSupportLines, "supports: 3\n"), 2, "supports: expected a sequence of supports, got '3'"},
      {"supports entry bad", Edited(kSupportLines, "supports:\n  - name: table\n    height: 0.75\n"), 3,
       "supports[0]: missing field 'polygon'"},
      {"z at no support", TwoSupports("[0.0, 0.0]", "[0.0, 0.0, 0.9]"), 14,
       "objects[0] 'can': z = 0.9 but no support is at that height ('table' at z = 0.75, 'shelf' at z = 1)"},
      {"on several supports", TwoSupports("[0.0, 0.0]", "[-0.2, 0.0]"), 14,
       "objects[0] 'can': footprint at the estimated pose lies on several supports ('table' at z = 0.75, 'shelf' at "
       "z = 1): give the position's z to choose one"},
      {"on no support", TwoSupports("[0.0, 0.0]", "[0.6, 0.0]"), 14,
       "objects[0] 'can': footprint at the estimated pose is not inside any support ('table' at z = 0.75, 'shelf' at "
       "z = 1)"},
      {"on no support at its z", TwoSupports("[0.0, 0.0]", "[0.6, 0.0, 1.0]"), 14,
       "objects[0] 'can': footprint at the estimated pose is not inside support 'shelf'"},
      {"under another support's slab", TwoSupports("[0.0, 0.0]", "[-0.2, 0.0, 0.75]", "1.0", "0.8"), 14,
       "objects[0] 'can' overlaps support 'shelf' at its estimated pose"},
      {"duplicate support name", TwoSupports("name: shelf", "name: table"), 6,
       "supports[1]: duplicate name 'table' (first used by supports[0] at line 3; supports and obstacles share one set "
       "of names)"},
      // Obstacles.
      {"obstacles not a list", std::string(kBase) + "obstacles: 3\n", 21, "obstacles: expected a sequence of obstacles, got '3'"},
      {"obstacle type unknown", WithObstacle("    type: sphere\n"), 23,
       "obstacles[0].type: unknown obstacle type 'sphere' (allowed: box, mesh)"},
      {"obstacle type missing", WithObstacle(""), 22, "obstacles[0]: missing field 'type'"},
      {"obstacle box without dimensions", WithObstacle("    type: box\n"), 22,
       "obstacles[0]: missing field 'dimensions' (a box's [x, y, z] full sizes)"},
      {"obstacle box arity", WithObstacle("    type: box\n    dimensions: [0.1, 0.1]\n"), 24,
       "obstacles[0].dimensions: a box needs 3 dimensions [x, y, z], got 2 numbers"},
      {"obstacle box huge", WithObstacle("    type: box\n    dimensions: [0.1, 0.1, 20]\n"), 24,
       "obstacles[0].dimensions[2]: must be in [0.001, 10] m, got 20"},
      {"obstacle box with a mesh", WithObstacle("    type: box\n    dimensions: [0.1, 0.1, 0.1]\n    mesh: a.obj\n"), 25,
       "obstacles[0]: 'mesh' is for obstacles of type 'mesh'"},
      {"obstacle mesh with dimensions", WithObstacle("    type: mesh\n    mesh: a.obj\n    dimensions: [1, 1, 1]\n"), 25,
       "obstacles[0]: 'dimensions' is for obstacles of type 'box' (a mesh's size is its file's, times 'scale')"},
      {"obstacle mesh missing", WithObstacle("    type: mesh\n"), 22,
       "obstacles[0]: missing field 'mesh' (the mesh file, relative to the scene file)"},
      {"obstacle mesh file missing", WithObstacle("    type: mesh\n    mesh: nowhere.obj\n"), 24,
       "obstacles[0].mesh: 'nowhere.obj': cannot open the mesh file"},
      {"obstacle mesh scale zero", WithObstacle("    type: mesh\n    mesh: a.obj\n    scale: 0\n"), 25,
       "obstacles[0].scale: must be in [1e-06, 1e+06], got 0"},
      {"obstacle mesh scale arity", WithObstacle("    type: mesh\n    mesh: a.obj\n    scale: [1, 1]\n"), 25,
       "obstacles[0].scale: expected a factor or [x, y, z], got 2 numbers"},
      {"obstacle position arity", WithObstacle(kWallBox, "[0.4, 0.0, 1.0]", "[0.4, 0.0]"), 26,
       "obstacles[0].pose.position: expected [x, y, z], got 2 numbers"},
      {"obstacle not about z", WithObstacle(kWallBox, "      yaw: 0\n", "      orientation: [0.6, 0, 0, 0.8]\n"), 27,
       "obstacles[0].pose.orientation: not a rotation about z: x and y must be 0, got x = 0.6, y = 0"},
      {"obstacle yaw and orientation",
       WithObstacle(kWallBox, "      yaw: 0\n", "      yaw: 0\n      orientation: [0, 0, 0, 1]\n"), 26,
       "obstacles[0].pose: give either 'yaw' or 'orientation', not both"},
      {"obstacle without a pose", WithObstacle(kWallBox, "    pose:\n      position: [0.4, 0.0, 1.0]\n      yaw: 0\n", ""),
       22, "obstacles[0]: missing field 'pose'"},
      {"obstacle out of range", WithObstacle(kWallBox, "[0.4, 0.0, 1.0]", "[99.99, 0.0, 1.0]"), 26,
       "obstacles[0].pose: the obstacle reaches beyond 100 m of the world origin"},
      {"obstacle overlapping an object", WithObstacle(kWallBox, "[0.4, 0.0, 1.0]", "[0.0, 0.0, 1.0]"), 11,
       "objects[0] 'can' overlaps obstacle 'wall' at its estimated pose"},
      {"obstacle named like the support", WithObstacle(kWallBox, "name: wall", "name: table"), 22,
       "obstacles[0]: duplicate name 'table' (first used by support at line 3; supports and obstacles share one set of "
       "names)"},
      {"obstacle unknown field", WithObstacle(kWallBox + std::string("    colour: red\n")), 28,
       "obstacles[0]: unknown field 'colour' (allowed fields: name, type, dimensions, mesh, scale, pose)"},
  };
  for (const BadCase& c : cases) {
    const std::vector<Diagnostic> problems = Problems(c.text);
    const std::string all = Joined(problems);
    bool found = false;
    for (const Diagnostic& d : problems) {
      found = found || (d.message.find(c.message) != std::string::npos && d.line == c.line);
      EXPECT_EQ(d.file, "test.yaml") << c.name;
    }
    EXPECT_TRUE(found) << c.name << ": expected line " << c.line << ": " << c.message << "\ngot:\n" << all;
  }
}

// Issue 10, item 8: the counts the region report's cost grows with are limited, and a list past
// its limit is refused at once, with one diagnostic (not one per element, not read).
TEST(ParseSceneErrors, TooManySupportPointsOrObjects) {
  std::string ring;
  const int points = limits::kMaxSupportVertices + 1;
  for (int i = 0; i < points; ++i) {
    const double angle = 2 * M_PI * i / points;
    ring += (i == 0 ? "" : ", ") + std::string("[") + std::to_string(0.7 * std::cos(angle)) + ", " +
            std::to_string(0.7 * std::sin(angle)) + "]";
  }
  EXPECT_EQ(Joined(Problems(Edited("[[-0.5, -0.5], [0.5, -0.5], [0.5, 0.5], [-0.5, 0.5]]", "[" + ring + "]"))),
            "test.yaml:5:12: error: support.polygon: at most 64 points, got 65\n");
  // The 200,000-vertex polygon (past 60 s before): refused without a point being read.
  std::string huge = "[[0, 0]";
  for (int i = 1; i < 200000; ++i) huge += ", [" + std::to_string(i) + ", 0]";
  huge += "]";
  EXPECT_EQ(Joined(Problems(Edited("[[-0.5, -0.5], [0.5, -0.5], [0.5, 0.5], [-0.5, 0.5]]", huge))),
            "test.yaml:5:12: error: support.polygon: at most 64 points, got 200000\n");

  std::string objects;
  for (int i = 0; i <= limits::kMaxSceneObjects; ++i) {
    objects += "  - name: can" + std::to_string(i) + "\n    type: cylinder\n    dimensions: [0.12, 0.01]\n"
               "    pose:\n      position: [" + std::to_string(-0.4 + 0.05 * i) + ", 0.0]\n";
  }
  const std::string text = "name: many\nsupport:\n  name: table\n  height: 0.75\n"
                           "  polygon: [[-0.5, -0.5], [0.5, -0.5], [0.5, 0.5], [-0.5, 0.5]]\nobjects:\n" + objects +
                           "goal:\n  object: can0\n";
  EXPECT_EQ(Joined(Problems(text)), "test.yaml:7:3: error: objects: at most 16 objects, got 17\n");
  // One object fewer loads.
  const std::string last = "  - name: can" + std::to_string(limits::kMaxSceneObjects);
  EXPECT_NO_THROW(ParseScene(text.substr(0, text.find(last)) + "goal:\n  object: can0\n", "test.yaml"));
}

// The ranges are closed where the message says so: a scene at every limit loads.
TEST(ParseScene, ValuesAtTheLimitsLoad) {
  const std::string text =
      "name: limits\nsupport:\n  name: table\n  height: -100\n"
      "  polygon: [[-100, -100], [100, -100], [100, 100], [-100, 100]]\n"
      "objects:\n"
      "  - name: big\n    type: box\n    dimensions: [1, 1, 1]\n    pose: {position: [99, -99, -100], yaw: -1000}\n"
      "    sigma: [1, 1, 3.141592653589793]\n"
      "  - name: small\n    type: cylinder\n    dimensions: [0.001, 0.001]\n    pose: {position: [0, 0], yaw: 1000}\n"
      "    sigma: [1e-300, 1e-300, 0]\n"
      "goal:\n  object: big\n"
      "options: {epsilon: 1e-6, uncertainty_slices: 32, goal_slices: 180}\n";
  const Scene scene = ParseScene(text, "limits.yaml");
  EXPECT_EQ(scene.objects[0].shape.size_x(), 1.0);
  EXPECT_EQ(scene.objects[1].shape.radius(), 0.001);
  EXPECT_EQ(scene.options.epsilon, 1e-6);
}

TEST(ParseSceneErrors, EmptyFileHasNoLocation) {
  for (const std::string text : {"", "\n", "# only a comment\n", "~\n"}) {
    EXPECT_EQ(Joined(Problems(text)), "test.yaml: error: the scene file is empty\n") << "'" << text << "'";
  }
}

TEST(ParseSceneErrors, EveryProblemIsReportedInFileOrder) {
  std::string text = Edited("height: 0.75", "height: high");
  text.replace(text.find("type: box"), 9, "type: cube");
  text.replace(text.find("object: can"), 11, "object: cup");
  text += "options:\n  goal_slices: -1\n";
  const std::vector<Diagnostic> problems = Problems(text);
  ASSERT_EQ(problems.size(), 4u) << Joined(problems);
  EXPECT_EQ(problems[0].line, 4);
  EXPECT_NE(problems[0].message.find("support.height"), std::string::npos);
  EXPECT_EQ(problems[1].line, 13);
  EXPECT_NE(problems[1].message.find("unknown type 'cube'"), std::string::npos);
  EXPECT_EQ(problems[2].line, 20);
  EXPECT_NE(problems[2].message.find("no object named 'cup'"), std::string::npos);
  EXPECT_EQ(problems[3].line, 22);
  EXPECT_NE(problems[3].message.find("options.goal_slices"), std::string::npos);
}

TEST(ParseSceneErrors, FixtureWithSeveralProblems) {
  const std::string path = std::string(PUSHGRASP_TEST_DATA_DIR) + "/scenes/several_problems.yaml";
  try {
    LoadScene(path);
    FAIL() << "loaded " << path;
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              path + ":5:11: error: support.height: expected a number, got a sequence\n" + path +
                  ":9:11: error: objects[0].type: unknown type 'sphere' (allowed: box, cylinder)\n" + path +
                  ":15:17: error: objects[1].dimensions: a box needs 3 dimensions [x, y, z], got 2\n" + path +
                  ":19:11: error: goal.object: no object named 'mug' (objects: can, box)");
  }
}

TEST(ParseSceneErrors, OverlapAndOffTableFixture) {
  const std::string path = std::string(PUSHGRASP_TEST_DATA_DIR) + "/scenes/overlapping.yaml";
  try {
    LoadScene(path);
    FAIL() << "loaded " << path;
  } catch (const InputError& e) {
    ASSERT_EQ(e.diagnostics().size(), 2u) << e.what();
    EXPECT_EQ(e.diagnostics()[0].ToString(),
              path + ":17:17: error: objects[1] 'box' overlaps objects[0] 'can' at their estimated poses");
    EXPECT_EQ(e.diagnostics()[1].ToString(),
              path + ":22:17: error: objects[2] 'edge_can': footprint at the estimated pose is not inside support 'table'");
  }
}

/// Parses `text` and fails the test unless it loads or throws an InputError whose diagnostics
/// are located inside the text.
void ExpectLoadsOrDiagnoses(const std::string& text, const std::string& what) {
  const int lines = static_cast<int>(std::count(text.begin(), text.end(), '\n')) + 1;
  try {
    ParseScene(text, "fuzz.yaml");
  } catch (const InputError& e) {
    ASSERT_FALSE(e.diagnostics().empty()) << what;
    for (const Diagnostic& d : e.diagnostics()) {
      ASSERT_EQ(d.file, "fuzz.yaml") << what;
      ASSERT_GE(d.line, 0) << what;
      ASSERT_LE(d.line, lines + 1) << what << ": " << d.ToString();
      ASSERT_FALSE(d.message.empty()) << what;
      ASSERT_EQ(d.message.find('\n'), std::string::npos) << what << ": " << d.message;
    }
  } catch (const std::exception& e) {
    FAIL() << what << ": unexpected " << e.what();
  }
}

TEST(ParseSceneRobustness, EveryTruncationOfTheDefaultSceneLoadsOrDiagnoses) {
  const std::string text = ReadText(DataDir() / "scenes/tabletop.yaml");
  ASSERT_GT(text.size(), 500u);
  for (std::size_t length = 0; length <= text.size(); ++length) {
    ExpectLoadsOrDiagnoses(text.substr(0, length), "prefix of " + std::to_string(length) + " bytes");
    if (HasFatalFailure()) return;
  }
}

TEST(ParseSceneRobustness, CharacterMutationsLoadOrDiagnose) {
  const std::string text = ReadText(DataDir() / "scenes/tabletop.yaml");
  using namespace std::string_literals;
  const std::string replacements = ":-[]{},#&*!|>'\"%@` \n\t0.e\0\xff"s;
  for (std::size_t at = 0; at < text.size(); at += 11) {
    for (const char c : replacements) {
      std::string mutated = text;
      mutated[at] = c;
      ExpectLoadsOrDiagnoses(mutated, "byte " + std::to_string(at) + " set to " + std::to_string(int(c)));
      if (HasFatalFailure()) return;
    }
    ExpectLoadsOrDiagnoses(std::string(text).erase(at, 1), "byte " + std::to_string(at) + " deleted");
  }
}

TEST(ParseSceneRobustness, HostileDocuments) {
  const std::vector<std::string> texts = {
      std::string(10000, '['),                                   // deep nesting
      "a: &x [*x]\n",                                            // alias to itself (undefined while parsed)
      "name: &n test\nsupport: *n\nobjects: *n\ngoal: *n\n",     // aliases in the wrong places
      "name: t\nsupport:\n  name: s\n  height: 0\n  polygon: [[0, 0], [1e300, 0], [0, 1e300]]\nobjects: []\ngoal: {object: x}\n",
      "--- \n...\n--- \nname: two documents\n",
      std::string("name: \0nul\n", 11),
  };
  for (std::size_t i = 0; i < texts.size(); ++i) ExpectLoadsOrDiagnoses(texts[i], "hostile document " + std::to_string(i));
}

// Scenes for the action library: physical parameters, supports, obstacles. -------------------

fs::path TestScenes() { return fs::path(PUSHGRASP_TEST_DATA_DIR) / "scenes"; }

void ExpectRanges(const mechanics::PushParameterRanges& got, const mechanics::PushParameterRanges& want,
                  const std::string& what) {
  EXPECT_EQ(got.mu_lo, want.mu_lo) << what;
  EXPECT_EQ(got.mu_hi, want.mu_hi) << what;
  EXPECT_EQ(got.c_lo, want.c_lo) << what;
  EXPECT_EQ(got.c_hi, want.c_hi) << what;
  EXPECT_EQ(got.cof_offsets, want.cof_offsets) << what;
}

TEST(ParseScene, PhysicalParametersDefaultToTheDocumentedValues) {
  const Scene scene = ParseScene(kBase, "test.yaml");
  ASSERT_EQ(scene.supports.size(), 1u);
  EXPECT_TRUE(scene.obstacles.empty());
  EXPECT_DOUBLE_EQ(scene.options.mass, kDefaultMass);
  for (const SceneObject& object : scene.objects) {
    EXPECT_EQ(object.mass, kDefaultMass) << object.name;
    EXPECT_TRUE(object.movable) << object.name;
    EXPECT_EQ(object.support, 0u) << object.name;
    EXPECT_EQ(&scene.SupportOf(object), &scene.supports[0]) << object.name;
    EXPECT_FALSE(object.c.has_value()) << object.name;
    // The defaults are regions' own: mu in [0, 1], c from PushParameterRanges::Defaults.
    ExpectRanges(PushRanges(object), mechanics::PushParameterRanges::Defaults(object.shape), object.name);
  }
}

TEST(ParseScene, PhysicalParametersAreReadAndTheObjectsOwnWin) {
  const Scene scene = ParseScene(WithBoxField("mass: 2.5\n    mu: [0.2, 0.5]\n    c: [0.01, 0.05]\n    movable: false") +
                                     "options:\n  mass: 0.3\n  mu: 0.4\n",
                                 "test.yaml");
  const SceneObject& can = scene.objects[0];
  const SceneObject& box = scene.objects[1];
  EXPECT_DOUBLE_EQ(can.mass, 0.3);  // the options' defaults
  EXPECT_EQ(can.mu, (ParameterInterval{0.4, 0.4}));
  EXPECT_TRUE(can.movable);
  EXPECT_DOUBLE_EQ(box.mass, 2.5);  // its own
  EXPECT_EQ(box.mu, (ParameterInterval{0.2, 0.5}));
  EXPECT_EQ(box.c, (ParameterInterval{0.01, 0.05}));
  EXPECT_FALSE(box.movable);
  const mechanics::PushParameterRanges ranges = PushRanges(box);
  EXPECT_EQ(ranges.mu_lo, 0.2);
  EXPECT_EQ(ranges.mu_hi, 0.5);
  EXPECT_EQ(ranges.c_lo, 0.01);
  EXPECT_EQ(ranges.c_hi, 0.05);
  const mechanics::PushParameterRanges can_ranges = PushRanges(can);
  EXPECT_EQ(can_ranges.mu_lo, 0.4);
  EXPECT_EQ(can_ranges.c_hi, mechanics::PushParameterRanges::Defaults(can.shape).c_hi);
}

TEST(ParseScene, TheOptionsCAppliesToObjectsWithoutTheirOwn) {
  const Scene scene =
      ParseScene(WithBoxField("c: [0.02, 0.05]") + "options:\n  c: [0.01, 0.03]\n", "test.yaml");
  EXPECT_EQ(scene.objects[0].c, (ParameterInterval{0.01, 0.03}));
  EXPECT_EQ(scene.objects[1].c, (ParameterInterval{0.02, 0.05}));
  EXPECT_EQ(PushRanges(scene.objects[0]).c_hi, 0.03);
}

TEST(PushRanges, RefusesRangesNoLoadedSceneHas) {
  SceneObject object = ParseScene(kBase, "test.yaml").objects[0];
  object.c = ParameterInterval{0.01, 0.5};  // beyond the can's radius
  EXPECT_THROW(PushRanges(object), std::invalid_argument);
  object.c.reset();
  object.mu = ParameterInterval{0.5, 0.1};
  EXPECT_THROW(PushRanges(object), std::invalid_argument);
}

TEST(ParseScene, SingleSupportAndAListOfOneAreTheSameScene) {
  const Scene single = ParseScene(kBase, "test.yaml");
  const Scene list = ParseScene(Edited(kSupportLines,
                                       "supports:\n"
                                       "  - name: table\n"
                                       "    height: 0.75\n"
                                       "    polygon: [[-0.5, -0.5], [0.5, -0.5], [0.5, 0.5], [-0.5, 0.5]]\n"),
                                "test.yaml");
  ASSERT_EQ(list.supports.size(), 1u);
  EXPECT_EQ(list.supports[0].name, single.supports[0].name);
  EXPECT_EQ(list.supports[0].height, single.supports[0].height);
  EXPECT_TRUE(list.supports[0].area == single.supports[0].area);
  ASSERT_EQ(list.objects.size(), single.objects.size());
  for (std::size_t i = 0; i < list.objects.size(); ++i) EXPECT_EQ(list.objects[i].support, 0u);
}

TEST(ParseScene, ObjectsRestOnTheSupportTheirZAndFootprintChoose) {
  // The can on the shelf by its z, the box on the table (off the shelf's polygon).
  const Scene scene = ParseScene(TwoSupports("[0.0, 0.0]", "[-0.2, 0.0, 1.0]"), "test.yaml");
  ASSERT_EQ(scene.supports.size(), 2u);
  EXPECT_EQ(scene.SupportOf(scene.objects[0]).name, "shelf");
  EXPECT_EQ(scene.SupportOf(scene.objects[1]).name, "table");
  // Footprints that overlap top-down but not in height are not an overlap: the can on the table
  // below the shelf (0.75 to 0.87 m) and a flat box on the shelf above it.
  const Scene stacked = ParseScene(
      testing::EditedOnce(TwoSupports("[0.0, 0.0]", "[-0.3, 0.0, 0.75]", "1.0", "0.95"), "[0.2, 0.1, 0.75]",
                          "[-0.3, 0.0, 0.95]", "scene"),
      "test.yaml");
  EXPECT_EQ(stacked.SupportOf(stacked.objects[0]).name, "table");
  EXPECT_EQ(stacked.SupportOf(stacked.objects[1]).name, "shelf");
}

TEST(LoadScene, TheShelfLoadsWithItsWallsBackAndCeiling) {
  const Scene scene = LoadScene((TestScenes() / "shelf.yaml").string());
  ASSERT_EQ(scene.supports.size(), 1u);
  EXPECT_EQ(scene.supports[0].name, "board");
  EXPECT_DOUBLE_EQ(scene.supports[0].height, 0.9);
  ASSERT_EQ(scene.obstacles.size(), 4u);
  const std::vector<std::string> names = {"left_wall", "right_wall", "back", "ceiling"};
  for (std::size_t i = 0; i < names.size(); ++i) {
    const SceneObstacle& obstacle = scene.obstacles[i];
    EXPECT_EQ(obstacle.name, names[i]);
    ASSERT_TRUE(obstacle.box.has_value()) << obstacle.name;
    EXPECT_TRUE(obstacle.mesh.IsClosed()) << obstacle.name;
    EXPECT_NEAR(obstacle.mesh.SignedVolume(), obstacle.box->size.prod(), 1e-12) << obstacle.name;
    // The box's position is its centre.
    EXPECT_TRUE(obstacle.mesh.Bounds().center().isApprox(obstacle.box->X_WB.translation(), 1e-12)) << obstacle.name;
  }
  const Eigen::AlignedBox3d wall = scene.obstacles[0].mesh.Bounds();
  EXPECT_NEAR(wall.min().x(), -0.44, 1e-12);
  EXPECT_NEAR(wall.max().x(), -0.40, 1e-12);
  EXPECT_NEAR(wall.max().z(), 1.34, 1e-12);
  const Eigen::AlignedBox3d ceiling = scene.obstacles[3].mesh.Bounds();
  EXPECT_NEAR(ceiling.min().z(), 1.30, 1e-12);

  ASSERT_EQ(scene.objects.size(), 5u);
  const SceneObject& tin = scene.objects[4];
  EXPECT_EQ(tin.name, "paint_tin");
  EXPECT_FALSE(tin.movable);
  EXPECT_DOUBLE_EQ(tin.mass, 4.0);
  EXPECT_EQ(scene.objects[0].mu, (ParameterInterval{0.2, 0.6}));  // the can's own
  EXPECT_EQ(scene.objects[1].mu, (ParameterInterval{0.1, 0.8}));  // the options'
  EXPECT_EQ(scene.objects[2].c, (ParameterInterval{0.03, 0.1}));
  for (const SceneObject& object : scene.objects) EXPECT_EQ(object.support, 0u) << object.name;
  ASSERT_TRUE(scene.robot.has_value());
  EXPECT_TRUE(scene.robot->base.translation().isApprox(Eigen::Vector3d(0.0, -0.7, 1.0)));
}

TEST(LoadScene, TwoTablesPutTheCanOnTheSideTable) {
  const Scene scene = LoadScene((TestScenes() / "two_tables.yaml").string());
  ASSERT_EQ(scene.supports.size(), 2u);
  EXPECT_EQ(scene.supports[1].name, "side_table");
  const SceneObject& can = scene.GoalObject();
  EXPECT_EQ(can.name, "can");
  EXPECT_EQ(scene.SupportOf(can).name, "side_table");
  EXPECT_EQ(scene.SupportOf(scene.objects[1]).name, "side_table");  // the mug, by its footprint alone
  EXPECT_EQ(scene.SupportOf(scene.objects[2]).name, "table");
  EXPECT_EQ(scene.SupportOf(scene.objects[3]).name, "table");
  EXPECT_DOUBLE_EQ(scene.objects[2].mass, 0.4);  // options.mass
  EXPECT_FALSE(scene.objects[3].movable);
}

TEST(LoadScene, TheShippedScenesKeepTheirObjectsAndGainMasses) {
  for (const char* name : {"tabletop.yaml", "box_goal.yaml"}) {
    const Scene scene = LoadScene((DataDir() / "scenes" / name).string());
    ASSERT_EQ(scene.supports.size(), 1u) << name;
    EXPECT_EQ(scene.supports[0].name, "table") << name;
    EXPECT_TRUE(scene.obstacles.empty()) << name;
    ASSERT_EQ(scene.objects.size(), 7u) << name;
    const SceneObject& dumbbell = scene.objects[5];
    EXPECT_EQ(dumbbell.name, "dumbbell") << name;
    EXPECT_FALSE(dumbbell.movable) << name;
    EXPECT_DOUBLE_EQ(dumbbell.mass, 4.0) << name;
    for (const SceneObject& object : scene.objects) {
      if (&object != &dumbbell) {
        EXPECT_TRUE(object.movable) << name << " " << object.name;
        EXPECT_LT(object.mass, 1.0) << name << " " << object.name << " (only the dumbbell is heavy)";
      }
      PushRanges(object);  // valid
    }
  }
}

TEST(ParseScene, MeshObstaclesAreReadBesideTheSceneFileScaledAndPosed) {
  // The shelf's back as a mesh (0.88 x 0.04 x 0.43 m about its origin), turned a quarter and halved in x.
  const std::string text = std::string(kBase) +
                           "obstacles:\n"
                           "  - name: back\n"
                           "    type: mesh\n"
                           "    mesh: meshes/shelf_back.obj\n"
                           "    scale: [0.5, 1, 1]\n"
                           "    pose:\n"
                           "      position: [0.7, 0.0, 1.0]\n"
                           "      yaw: 1.5707963267948966\n";
  const Scene scene = ParseScene(text, (TestScenes() / "inline.yaml").string());
  ASSERT_EQ(scene.obstacles.size(), 1u);
  const SceneObstacle& back = scene.obstacles[0];
  EXPECT_FALSE(back.box.has_value());
  EXPECT_EQ(fs::path(back.mesh_file), TestScenes() / "meshes/shelf_back.obj");
  EXPECT_TRUE(back.mesh.IsClosed());
  // assimp reads the file's coordinates as floats: within 1e-8 m.
  const Eigen::AlignedBox3d bounds = back.mesh.Bounds();
  EXPECT_LT((bounds.min() - Eigen::Vector3d(0.68, -0.22, 0.785)).cwiseAbs().maxCoeff(), 1e-8) << bounds.min().transpose();
  EXPECT_LT((bounds.max() - Eigen::Vector3d(0.72, 0.22, 1.215)).cwiseAbs().maxCoeff(), 1e-8) << bounds.max().transpose();
}

TEST(ParseScene, AnOpenObstacleMeshIsRefusedAtItsField) {
  const fs::path bad = fs::path(PUSHGRASP_TEST_DATA_DIR) / "bad/scene";
  const std::vector<Diagnostic> problems = testing::DiagnosticsOf([&] {
    ParseScene(std::string(kBase) + "obstacles:\n  - name: bin\n    type: mesh\n    mesh: meshes/open_box.obj\n"
                                    "    pose:\n      position: [0.7, 0.0, 1.0]\n",
               (bad / "inline.yaml").string());
  });
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems[0].line, 24);
  EXPECT_NE(problems[0].message.find("obstacles[0].mesh: '"), std::string::npos) << problems[0].message;
  EXPECT_NE(problems[0].message.find("the mesh is not closed"), std::string::npos) << problems[0].message;
}

}  // namespace
}  // namespace pushgrasp::planner
