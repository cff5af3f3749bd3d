#pragma once
/// A scene as the robot's collision checks see it (robot::CollisionWorld): the support surface
/// as a static slab and each object as a prism, either at its pose estimate or swept over its
/// uncertainty region (Volume(o, U): wherever it may be), with the robot's links.

#include <string>
#include <vector>

#include "planner/scene.hpp"
#include "robot/arm.hpp"
#include "robot/collision_world.hpp"

namespace pushgrasp::planner {

/// Where an object's prism stands.
enum class ObjectPlacement {
  kAtEstimate,        ///< its footprint at the estimated pose (outer: cylinders circumscribed)
  kOverUncertainty,   ///< FootprintVolumeOuter over UncertaintyRegionOuter (outer)
};

/// The support's slab is this thick, below its top.
inline constexpr double kSupportThickness = 0.03;

struct CollisionScene {
  robot::CollisionWorld world;
  /// Object ids in the world, by scene.objects index (ids follow the file's order).
  std::vector<std::string> object_names;
};

/// The world for `scene` with `arm`'s links: the support polygon x [height - kSupportThickness,
/// height] as the one static body, and every object's prism over [height, height + its height].
/// Committed, ready for queries. Throws std::invalid_argument from the world for bad meshes.
CollisionScene BuildCollisionScene(const Scene& scene, const robot::Arm& arm, ObjectPlacement placement);

}  // namespace pushgrasp::planner
