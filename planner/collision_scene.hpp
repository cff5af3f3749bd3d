#pragma once
/// A scene as the robot's collision checks see it (robot::CollisionWorld): every support surface
/// as a static slab, every static obstacle as a static body, and each object as a prism, either
/// at its pose estimate or swept over its uncertainty region (Volume(o, U): wherever it may be),
/// with the robot's links. Also worlds of workspace volumes (the actions' avoidVol).

#include <string>
#include <vector>

#include "geometry/mesh.hpp"
#include "planner/scene.hpp"
#include "regions/workspace_volume.hpp"
#include "robot/arm.hpp"
#include "robot/collision_world.hpp"

namespace pushgrasp::planner {

/// Where an object's prism stands.
enum class ObjectPlacement {
  kAtEstimate,        ///< its footprint at the estimated pose (outer: cylinders circumscribed)
  kOverUncertainty,   ///< FootprintVolumeOuter over UncertaintyRegionOuter (outer)
};

/// A support's slab is this thick, below its top.
inline constexpr double kSupportThickness = 0.03;

struct CollisionScene {
  robot::CollisionWorld world;
  /// Static body names in the world, by static id: the supports (scene.supports order), then
  /// the obstacles (scene.obstacles order).
  std::vector<std::string> static_names;
  /// Object ids in the world, by scene.objects index (ids follow the file's order).
  std::vector<std::string> object_names;
};

/// The slab of `support`: its polygon x [height - kSupportThickness, height], closed and outward.
geometry::TriangleMesh SupportSlabMesh(const SceneSupport& support);

/// The world for `scene` with `arm`'s links: every support's slab (SupportSlabMesh) and every
/// obstacle's mesh as static bodies named as in the scene, and every object's prism over
/// [its support's height, + its height]. Committed, ready for queries. Throws
/// std::invalid_argument from the world for bad meshes.
CollisionScene BuildCollisionScene(const Scene& scene, const robot::Arm& arm, ObjectPlacement placement);

/// Adds `volume` to `world` as objects, one prism band.area x [band.z0, band.z1] per height band
/// (bottom to top), named "<name> band <k>" (k from 0), and returns their object ids. Exact: the
/// world's prisms are the bands (up to the rounding of PolygonSet::ToDoubles). Does not commit.
std::vector<int> AddVolumeObjects(robot::CollisionWorld& world, const regions::WorkspaceVolume& volume,
                                  const std::string& name);

/// A world of `volume` alone (AddVolumeObjects) with `arm`'s links, committed: what the actions
/// check the arm against for a volume to avoid. No static bodies; an empty volume gives a world
/// without objects, in which every configuration is free.
CollisionScene BuildVolumeCollisionScene(const regions::WorkspaceVolume& volume, const std::string& name,
                                         const robot::Arm& arm);

}  // namespace pushgrasp::planner
