#pragma once
/// The action environment of a loaded scene and robot: the arm at the scene's robot base, the
/// supports as static slabs, the objects with their uncertainty regions and parameter ranges.

#include "planner/actions/environment.hpp"
#include "planner/io/robot_file.hpp"
#include "planner/scene.hpp"

namespace pushgrasp::planner {

/// Throws std::invalid_argument if the scene has no robot section. `captures`: as in
/// ActionEnvironment's constructor (null: memory only).
ActionEnvironment MakeActionEnvironment(const Scene& scene, const LoadedRobot& robot, ActionOptions options = {},
                                        std::shared_ptr<regions::CaptureLibrary> captures = nullptr);

/// G for moving `object` with nothing else placed: StablePoses on every support, NGR empty.
GoalSpec StableGoal(const ActionEnvironment& env);

/// avoidVol for acting on `object` with everything else left where it is: the union of the
/// other objects' Volume(i, U(i)).
regions::WorkspaceVolume AllOtherObjects(const ActionEnvironment& env, const std::string& object);

}  // namespace pushgrasp::planner
