#pragma once
/// Robots from URDF: the XML is read with tinyxml2 first and checked against the subset we accept,
/// so that every problem is reported with its line (`file:line: error: ...`), then urdfdom builds
/// the model (any message it logs is an error), and collision geometry
/// is loaded (meshes through assimp, primitives tessellated as outer bounds) into one mesh per
/// link, in the link frame.
///
/// Collision geometry is what counts: a missing or unreadable collision mesh is an error, a
/// missing visual mesh only a warning (visual geometry is not loaded). Supported joints:
/// revolute, continuous, prismatic and fixed, with mimic joints; floating and planar joints are
/// refused. Loading either returns a complete model or throws with every problem found: nothing
/// half-loads.

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "geometry/errors/diagnostics.hpp"
#include "robot/package_paths.hpp"
#include "robot/robot_model.hpp"

namespace pushgrasp::robot {

/// The largest URDF file read (16 MiB).
inline constexpr std::size_t kMaxUrdfFileBytes = std::size_t{16} << 20;
/// The most mesh data one URDF may load, over its distinct mesh files (256 MiB).
inline constexpr std::size_t kMaxUrdfMeshBytes = std::size_t{256} << 20;

struct LoadedRobot {
  RobotModel model;
  /// `file:line: warning: ...` for what was skipped (missing visual meshes).
  std::vector<std::string> warnings;
};

/// The robot the URDF `text` describes, checked strictly (robot/README.md, "The URDF subset"):
/// unknown elements and attributes, malformed or out-of-range numbers, anything urdfdom
/// complains about, and unreadable, flat or non-finite collision meshes are errors. Every link
/// with a <collision> element has collision geometry in the result. Diagnostics name
/// `file_name`; mesh paths resolve through `packages` (package://) or relative to `folder`.
/// Throws only InputError, with every problem found (`file:line: error: ...`; the line is 0
/// where none is known). Not thread-safe: urdfdom reports through console_bridge's global
/// output handler, which is redirected into the error while it parses.
LoadedRobot ParseUrdf(const std::string& text, const std::string& file_name, const std::filesystem::path& folder,
                      const PackagePaths& packages = {});

/// ParseUrdf of the file `urdf` (named by its path, meshes relative to its folder), read as a
/// regular file of at most kMaxUrdfFileBytes (a FIFO or device is refused without blocking).
LoadedRobot LoadUrdf(const std::filesystem::path& urdf, const PackagePaths& packages = {});

}  // namespace pushgrasp::robot
