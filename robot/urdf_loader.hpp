#pragma once
/// Robots from URDF: the XML is read with tinyxml2 first so that every problem can be reported
/// with its line (`file:line: error: ...`), then urdfdom builds the model, and collision geometry
/// is loaded (meshes through assimp, primitives tessellated as outer bounds) into one mesh per
/// link, in the link frame.
///
/// Collision geometry is what counts: a missing or unreadable collision mesh is an error, a
/// missing visual mesh only a warning (visual geometry is not loaded). Supported joints:
/// revolute, continuous, prismatic and fixed, with mimic joints; floating and planar joints are
/// refused. Loading either returns a complete model or throws with every problem found: nothing
/// half-loads.

#include <filesystem>
#include <string>
#include <vector>

#include "geometry/errors/diagnostics.hpp"
#include "robot/package_paths.hpp"
#include "robot/robot_model.hpp"

namespace pushgrasp::robot {

struct LoadedRobot {
  RobotModel model;
  /// `file:line: warning: ...` for what was skipped (missing visual meshes).
  std::vector<std::string> warnings;
};

/// Loads `urdf`; mesh paths resolve through `packages` (package://) or relative to the URDF's
/// folder. Throws InputError with every problem found (`file:line: error: ...`; the
/// line is 0 where none is known). Not thread-safe: urdfdom reports through console_bridge's
/// global output handler, which is redirected into the error while it parses.
LoadedRobot LoadUrdf(const std::filesystem::path& urdf, const PackagePaths& packages = {});

}  // namespace pushgrasp::robot
