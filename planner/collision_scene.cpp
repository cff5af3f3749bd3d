#include "planner/collision_scene.hpp"

#include <string>
#include <utility>

#include "regions/uncertainty_region.hpp"
#include "regions/volume.hpp"

namespace pushgrasp::planner {

geometry::TriangleMesh SupportSlabMesh(const SceneSupport& support) {
  return geometry::PrismMesh(
      geometry::Prism(support.area.ToDoubles(), support.height - kSupportThickness, support.height));
}

CollisionScene BuildCollisionScene(const Scene& scene, const robot::Arm& arm, ObjectPlacement placement) {
  CollisionScene out;
  for (const SceneSupport& support : scene.supports) {
    out.world.AddStatic(support.name, SupportSlabMesh(support));
    out.static_names.push_back(support.name);
  }
  for (const SceneObstacle& obstacle : scene.obstacles) {
    out.world.AddStatic(obstacle.name, obstacle.mesh);
    out.static_names.push_back(obstacle.name);
  }
  for (const SceneObject& object : scene.objects) {
    const geometry::PolygonSet footprint =
        placement == ObjectPlacement::kAtEstimate
            ? FootprintAtEstimateOuter(object)
            : regions::FootprintVolumeOuter(
                  object.shape, regions::UncertaintyRegionOuter(object.shape, object.estimate, scene.options.Uncertainty()));
    const double bottom = scene.SupportOf(object).height;
    out.world.AddObject(object.name, geometry::Prism(footprint.ToDoubles(), bottom, bottom + object.shape.height()));
    out.object_names.push_back(object.name);
  }
  out.world.SetRobot(arm.LinkMeshes());
  out.world.Commit();
  return out;
}

std::vector<int> AddVolumeObjects(robot::CollisionWorld& world, const regions::WorkspaceVolume& volume,
                                  const std::string& name) {
  std::vector<int> ids;
  for (const regions::HeightBand& band : volume.bands()) {
    std::string band_name = name;
    band_name += " band ";
    band_name += std::to_string(ids.size());
    ids.push_back(world.AddObject(std::move(band_name), geometry::Prism(band.area.ToDoubles(), band.z0, band.z1)));
  }
  return ids;
}

CollisionScene BuildVolumeCollisionScene(const regions::WorkspaceVolume& volume, const std::string& name,
                                         const robot::Arm& arm) {
  CollisionScene out;
  AddVolumeObjects(out.world, volume, name);
  for (int id = 0; id < out.world.NumObjects(); ++id) out.object_names.push_back(out.world.ObjectName(id));
  out.world.SetRobot(arm.LinkMeshes());
  out.world.Commit();
  return out;
}

}  // namespace pushgrasp::planner
