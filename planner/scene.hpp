#pragma once
/// Scenes and the scene file loader: a support surface, the movable objects on it with their pose
/// estimates and uncertainty, the goal object and planner options. The YAML format is documented
/// in planner/README.md; names follow MoveIt's PlanningScene where they can.

#include <Eigen/Geometry>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "geometry/diagnostics.hpp"
#include "geometry/planar.hpp"
#include "geometry/polygon_set.hpp"
#include "regions/goal_region.hpp"
#include "regions/object_shape.hpp"
#include "regions/uncertainty_region.hpp"

namespace pushgrasp::planner {

/// Pose uncertainty of an object whose entry gives no `sigma` (metres, metres, radians).
inline constexpr double kDefaultSigmaXy = 0.005;
inline constexpr double kDefaultSigmaTheta = 0.02;

/// Tolerance of the checks that a quaternion is a unit rotation about z, and that a position's z
/// equals the support height.
inline constexpr double kSceneTolerance = 1e-6;

/// The horizontal surface the objects rest on.
struct SceneSupport {
  std::string name;
  double height = 0;           ///< z of the top surface, metres
  geometry::Ring2d ring;       ///< the polygon exactly as given in the file (world x, y)
  geometry::PolygonSet area;   ///< the same polygon, exact (a simple polygon)

  regions::SupportSurface Surface() const { return {area, height}; }
};

struct SceneObject {
  std::string name;
  regions::ObjectShape shape;
  regions::PoseGaussian estimate;  ///< world frame; theta wrapped to [-pi, pi]
  int line = 0;                    ///< line of the object's entry in the scene file (1-based)
};

/// Planner options; every field has a default and may be left out of the file.
struct SceneOptions {
  double epsilon = 0.01;        ///< probability mass left outside each uncertainty region
  int uncertainty_slices = 16;  ///< theta slices of U for orientation-dependent shapes
  int goal_slices = 36;         ///< theta slices of goal regions over [-pi, pi]

  regions::UncertaintyOptions Uncertainty() const;
  regions::GoalRegionOptions Goal() const;
};

/// The robot working in the scene: its description file (planner/robot_file.hpp) and where its
/// base frame stands in the world.
struct SceneRobot {
  std::string description;  ///< path, resolved against the scene file's folder
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
};

/// A loaded scene. A Scene returned by ParseScene/LoadScene satisfies every check listed there.
struct Scene {
  std::string name;
  std::string file;  ///< the file name used in diagnostics
  SceneSupport support;
  std::vector<SceneObject> objects;  ///< in file order; names unique
  std::string goal_object;           ///< the name of one of `objects`
  SceneOptions options;
  std::optional<SceneRobot> robot;   ///< the `robot` section, if the file has one

  /// The object named goal_object. Throws std::logic_error if there is none (cannot happen for
  /// a loaded scene).
  const SceneObject& GoalObject() const;
};

/// Outer bound of the object's footprint at its estimated pose (world frame): the shape's
/// FootprintOuter (exact rectangle; circumscribed polygon for a cylinder) moved by the exact
/// transform of the estimate (rotation rounded to the nearest rational rotation, <= 1e-9 rad).
geometry::PolygonSet FootprintAtEstimateOuter(const SceneObject& object);

/// Parses a scene from YAML text. `file_name` is used only to locate diagnostics.
/// Throws geometry::InputError listing every problem found, each located at file:line:column of
/// the offending node: YAML syntax errors; missing, unknown (a misspelt key is never ignored) or
/// duplicate fields; values of the wrong type or out of range; unknown object types; wrong
/// numbers of dimensions; duplicate object names; a goal object that does not exist; an
/// orientation that is not a unit quaternion about z, or given together with yaw; a position z
/// other than the support height; an invalid support polygon; objects whose footprints overlap
/// at their estimates or are not inside the support polygon (both tested on the outer
/// footprints, so a scene that passes is collision-free for the true shapes too).
Scene ParseScene(const std::string& yaml_text, const std::string& file_name);

/// Reads and parses the scene file at `path` (diagnostics name `path`). Throws
/// geometry::InputError as ParseScene does, and also when the file cannot be read or exceeds
/// kMaxSceneFileBytes.
Scene LoadScene(const std::string& path);

/// Scene files larger than this are rejected unread (a scene is a few kilobytes).
inline constexpr std::size_t kMaxSceneFileBytes = 16u << 20;

}  // namespace pushgrasp::planner
