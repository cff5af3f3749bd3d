#pragma once
/// Scenes: support surfaces, static obstacles (a shelf's walls, back and ceiling), the objects
/// resting on the supports with their pose estimates, uncertainty and physical parameters, the
/// goal object, the robot and planner options. Loaded from YAML by planner/io/scene_file.hpp;
/// the types know nothing of files (no line numbers).

#include <Eigen/Geometry>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "geometry/mesh.hpp"
#include "geometry/planar.hpp"
#include "geometry/polygon_set.hpp"
#include "regions/goal_region.hpp"
#include "regions/mechanics/object_shape.hpp"
#include "regions/mechanics/parameter_ranges.hpp"
#include "regions/uncertainty_region.hpp"

namespace pushgrasp::planner {

/// Pose uncertainty of an object whose entry gives no `sigma` (metres, metres, radians).
inline constexpr double kDefaultSigmaXy = 0.005;
inline constexpr double kDefaultSigmaTheta = 0.02;

/// Mass of an object whose entry and the scene's options give no `mass` (kg): a full soda can
/// weighs 0.35 kg, a cereal box about 0.5 kg.
inline constexpr double kDefaultMass = 0.5;

/// A closed interval [lo, hi] of a physical parameter.
struct ParameterInterval {
  double lo = 0;
  double hi = 0;
  bool operator==(const ParameterInterval&) const = default;
};

/// A horizontal surface objects rest on (a table top, a shelf board).
struct SceneSupport {
  std::string name;
  double height = 0;           ///< z of the top surface, metres
  geometry::Ring2d ring;       ///< the polygon exactly as given in the file (world x, y)
  geometry::PolygonSet area;   ///< the same polygon, exact (a simple polygon)

  regions::SupportSurface Surface() const { return {area, height}; }
};

/// An object resting on one of the scene's supports.
struct SceneObject {
  std::string name;
  mechanics::ObjectShape shape;
  regions::PoseGaussian estimate;  ///< world frame; theta wrapped to [-pi, pi]
  double mass = kDefaultMass;      ///< kg, in (0, limits::kMaxObjectMass]
  /// False for fixed clutter: the planner never pushes, sweeps or picks it up.
  bool movable = true;
  std::size_t support = 0;  ///< index into Scene::supports of the surface it rests on
  /// Pusher-object Coulomb friction range, within [0, limits::kMaxFriction].
  ParameterInterval mu{0.0, 1.0};
  /// Limit-surface constant range (m), within (0, shape.BoundingRadius()]; none: the shape's
  /// default, PushParameterRanges::Defaults(shape).
  std::optional<ParameterInterval> c;
};

/// The ranges capture regions of `object` must hold for: its mu and c (or the shape's default c),
/// the centre of friction at the footprint centre. Validated: throws std::invalid_argument (from
/// PushParameterRanges::Validate) for ranges a loaded scene cannot have.
mechanics::PushParameterRanges PushRanges(const SceneObject& object);

/// A box obstacle as given: full sizes along its own axes and its pose in the world (a rotation
/// about z; the position is the box's centre).
struct ObstacleBox {
  geometry::Vec3 size = geometry::Vec3::Zero();
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
};

/// A static body the planner never moves (a shelf's side wall, back or ceiling).
struct SceneObstacle {
  std::string name;             ///< unique among the supports and obstacles
  geometry::TriangleMesh mesh;  ///< world frame, closed and outward: the solid it bounds
  std::optional<ObstacleBox> box;  ///< set for `type: box`, which `mesh` is exactly
  std::string mesh_file;        ///< for `type: mesh`: the file, resolved against the scene's folder
};

/// Planner options; every field has a default and may be left out of the file.
struct SceneOptions {
  double epsilon = 0.01;        ///< probability mass left outside each uncertainty region
  int uncertainty_slices = 16;  ///< theta slices of U for orientation-dependent shapes
  int goal_slices = 36;         ///< theta slices of goal regions over [-pi, pi]
  /// Defaults of the objects' physical parameters (an object's own value wins).
  double mass = kDefaultMass;
  ParameterInterval mu{0.0, 1.0};
  std::optional<ParameterInterval> c;  ///< none: each shape's default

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
  /// At least one (the file's `support`, or its `supports` in file order); names unique.
  std::vector<SceneSupport> supports;
  std::vector<SceneObstacle> obstacles;  ///< in file order
  std::vector<SceneObject> objects;  ///< in file order; names unique
  std::string goal_object;           ///< the name of one of `objects`
  SceneOptions options;
  std::optional<SceneRobot> robot;   ///< the `robot` section, if the file has one

  /// The object named goal_object. Throws std::logic_error if there is none (cannot happen for
  /// a loaded scene).
  const SceneObject& GoalObject() const;
  /// The support `object` rests on, supports[object.support]. Throws std::logic_error if the
  /// index is out of range (cannot happen for a loaded scene).
  const SceneSupport& SupportOf(const SceneObject& object) const;
};

/// Outer bound of the object's footprint at its estimated pose (world frame): the shape's
/// FootprintOuter (exact rectangle; circumscribed polygon for a cylinder) moved by the exact
/// transform of the estimate (rotation rounded to the nearest rational rotation, <= 1e-9 rad).
geometry::PolygonSet FootprintAtEstimateOuter(const SceneObject& object);

}  // namespace pushgrasp::planner
