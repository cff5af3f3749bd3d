#pragma once
/// `pushgrasp robot [ROBOT.yaml] [--scene SCENE.yaml] [--q Q1 ... QN] [--base X Y YAW] [--json
/// PATH] [--svg PATH]`: loads a robot description (planner/io/robot_file.hpp), prints its arm chain
/// with joint limits and the tool pose at a configuration (forward kinematics), and writes the
/// link poses as JSON and the arm's top-down footprint (each link's collision mesh projected on
/// the floor) as SVG. With a scene, the robot and its base come from the scene's `robot`
/// section, the scene is drawn under the arm, and what the arm penetrates there (support,
/// objects at their estimates; Embree world, planner/collision_scene.hpp) is reported.

#include <ostream>
#include <string>
#include <vector>

#include "apps/pushgrasp/output.hpp"

namespace pushgrasp::apps {

struct RobotArguments {
  std::string robot = "data/robots/wam.yaml";
  bool robot_given = false;                   ///< the robot file was named (not with `scene`)
  std::string scene;                          ///< optional: robot, base and obstacles from a scene
  std::vector<double> q;                      ///< chain joint values; empty: all zero
  std::vector<double> base = {0.0, 0.0, 0.0};  ///< x, y (m) and yaw (rad) of the base in the world
  std::string json = "out/robot.json";
  std::string svg = "out/robot.svg";
};

/// Adds the `robot` subcommand to `app`, parsing into `args` (which must outlive the parse).
CLI::App* RegisterRobot(CLI::App& app, RobotArguments& args);

/// Loads the robot, writes both files (all-or-nothing, nothing on bad input) and prints the
/// chain, its limits and FK. Returns kExitOk; throws as Command::run documents.
int RunRobot(const RobotArguments& args, std::ostream& out);

/// RegisterRobot and RunRobot as a Command owning its arguments.
Command AddRobotCommand(CLI::App& app);

}  // namespace pushgrasp::apps
