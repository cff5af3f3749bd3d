#include "planner/collision_scene.hpp"

#include "regions/uncertainty_region.hpp"
#include "regions/volume.hpp"

namespace pushgrasp::planner {

CollisionScene BuildCollisionScene(const Scene& scene, const robot::Arm& arm, ObjectPlacement placement) {
  CollisionScene out;
  const double top = scene.support.height;
  out.world.AddStatic(scene.support.name,
                      geometry::PrismMesh(geometry::Prism(scene.support.area.ToDoubles(), top - kSupportThickness, top)));
  for (const SceneObject& object : scene.objects) {
    const geometry::PolygonSet footprint =
        placement == ObjectPlacement::kAtEstimate
            ? FootprintAtEstimateOuter(object)
            : regions::FootprintVolumeOuter(
                  object.shape, regions::UncertaintyRegionOuter(object.shape, object.estimate, scene.options.Uncertainty()));
    out.world.AddObject(object.name, geometry::Prism(footprint.ToDoubles(), top, top + object.shape.height()));
    out.object_names.push_back(object.name);
  }
  out.world.SetRobot(arm.LinkMeshes());
  out.world.Commit();
  return out;
}

}  // namespace pushgrasp::planner
