#pragma once
/// `pushgrasp simulate SIM.yaml [--json PATH] [--svg PATH]`: one straight push of one object by
/// one pusher (mechanics::SimulatePush), described by a simulation file (planner/io/simulation_file.hpp);
/// a summary on stdout, the trajectory and final pose as JSON, and a top-down SVG of the motion.

#include <ostream>
#include <string>
#include <vector>

#include "apps/pushgrasp/output.hpp"
#include "geometry/svg.hpp"
#include "planner/io/simulation_file.hpp"
#include "regions/mechanics/push_simulator.hpp"

namespace pushgrasp::apps {

struct SimulateArguments {
  std::string simulation;
  std::string json = "out/simulate.json";
  std::string svg = "out/simulate.svg";
};

/// Adds the `simulate` subcommand to `app`, parsing into `args` (which must outlive the parse).
CLI::App* RegisterSimulate(CLI::App& app, SimulateArguments& args);

/// Loads the simulation file, runs the push, writes both files (all-or-nothing, nothing on bad
/// input) and prints the summary. Returns kExitOk; throws as Command::run documents.
int RunSimulate(const SimulateArguments& args, std::ostream& out);

/// RegisterSimulate and RunSimulate as a Command owning its arguments.
Command AddSimulateCommand(CLI::App& app);

/// The result of a simulation file's push, with the trajectory in the world frame.
struct SimulatedPush {
  mechanics::SimulationResult result;  ///< as SimulatePush returned it (pusher frame)
  /// result.trajectory in the world frame: (travel, x, y, theta), theta continuous from the
  /// start pose's (wrapped) yaw.
  std::vector<mechanics::SimulatedPose> world_trajectory;
  mechanics::SimulatedPose world_final;  ///< result.final_pose in the world frame, theta wrapped
};

/// Runs SimulatePush for `simulation` in its pusher frame and converts the poses to the world.
SimulatedPush RunSimulation(const planner::Simulation& simulation);

/// The JSON file `pushgrasp simulate` writes (format in the top README).
Json SimulationJson(const planner::Simulation& simulation, const SimulatedPush& push);

/// The push drawn top-down in the world frame: the pusher at its start and at the final travel,
/// its path, the object every ~1 cm of travel and at its start and final poses, the centre's
/// path, a legend and a title with the outcome and the parameters.
geometry::SvgDocument DrawSimulation(const planner::Simulation& simulation, const SimulatedPush& push);

}  // namespace pushgrasp::apps
