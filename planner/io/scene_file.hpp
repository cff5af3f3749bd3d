#pragma once
/// The scene file format (YAML, documented in planner/README.md; names follow MoveIt's
/// PlanningScene where they can): ParseScene and LoadScene, with located diagnostics.

#include <cstddef>
#include <string>

#include "geometry/errors/diagnostics.hpp"
#include "planner/scene.hpp"

namespace pushgrasp::planner {

/// Tolerance of the checks that a quaternion is a unit rotation about z, and that a position's z
/// equals the support height.
inline constexpr double kSceneTolerance = 1e-6;

/// The ranges of the scene options. Each is one `pushgrasp regions` meets in seconds on the
/// shipped scenes (planner/README.md, "Limits"); below kMinEpsilon the uncertainty regions grow
/// no more for any use, and MahalanobisRadius is accurate only above 1e-80.
inline constexpr double kMinEpsilon = 1e-6;
inline constexpr double kMaxEpsilon = 0.5;
inline constexpr int kMaxUncertaintySlices = 32;
inline constexpr int kMaxGoalSlices = 180;

/// Parses a scene from YAML text. `file_name` is used only to locate diagnostics.
/// Throws InputError listing every problem found, each located at file:line:column of
/// the offending node: YAML syntax errors; missing, unknown (a misspelt key is never ignored) or
/// duplicate fields; values of the wrong type or out of range (sizes, positions, sigmas and angles
/// against geometry/physical_limits.hpp, with the range in the message; options against the
/// constants above; at most limits::kMaxSupportVertices support points and
/// limits::kMaxSceneObjects objects); unknown object types; wrong
/// numbers of dimensions; duplicate object names; a goal object that does not exist; an
/// orientation that is not a unit quaternion about z, or given together with yaw; a position z
/// other than the support height; an invalid support polygon; objects whose footprints overlap
/// at their estimates or are not inside the support polygon (both tested on the outer
/// footprints, so a scene that passes is collision-free for the true shapes too); a robot
/// description that is not a readable regular file (at `robot.description`).
Scene ParseScene(const std::string& yaml_text, const std::string& file_name);

/// Reads and parses the scene file at `path` (diagnostics name `path`). Throws
/// InputError as ParseScene does, and also when the file cannot be read or exceeds
/// kMaxSceneFileBytes.
Scene LoadScene(const std::string& path);

/// Scene files larger than this are rejected unread (a scene is a few kilobytes).
inline constexpr std::size_t kMaxSceneFileBytes = 16u << 20;

}  // namespace pushgrasp::planner
