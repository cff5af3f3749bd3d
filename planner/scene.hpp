#pragma once
/// Scenes: a support surface, the movable objects on it with their pose estimates and
/// uncertainty, the goal object, the robot and planner options. Loaded from YAML by
/// planner/io/scene_file.hpp; the types know nothing of files (no line numbers).

#include <Eigen/Geometry>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "geometry/planar.hpp"
#include "geometry/polygon_set.hpp"
#include "regions/goal_region.hpp"
#include "regions/mechanics/object_shape.hpp"
#include "regions/uncertainty_region.hpp"

namespace pushgrasp::planner {

/// Pose uncertainty of an object whose entry gives no `sigma` (metres, metres, radians).
inline constexpr double kDefaultSigmaXy = 0.005;
inline constexpr double kDefaultSigmaTheta = 0.02;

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
  mechanics::ObjectShape shape;
  regions::PoseGaussian estimate;  ///< world frame; theta wrapped to [-pi, pi]
};

/// Planner options; every field has a default and may be left out of the file.
struct SceneOptions {
  double epsilon = 0.01;        ///< probability mass left outside each uncertainty region
  int uncertainty_slices = 16;  ///< theta slices of U for orientation-dependent shapes
  int goal_slices = 36;         ///< theta slices of goal regions over [-pi, pi]

  regions::UncertaintyOptions Uncertainty() const;
  regions::GoalRegionOptions Goal() const;
};

/// The robot working in the scene: its description file (planner/io/robot_file.hpp) and where its
/// base frame stands in the world.
struct SceneRobot {
  std::string description;  ///< path, resolved against the scene file's folder
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
};

/// A scene. One returned by ParseScene/LoadScene (planner/io/scene_file.hpp) satisfies every check
/// listed there.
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

}  // namespace pushgrasp::planner
