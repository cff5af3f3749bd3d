#include "planner/actions/scene_environment.hpp"

#include <stdexcept>

#include "planner/collision_scene.hpp"

namespace pushgrasp::planner {

ActionEnvironment MakeActionEnvironment(const Scene& scene, const LoadedRobot& robot, ActionOptions options,
                                        std::shared_ptr<regions::CaptureLibrary> captures) {
  if (!scene.robot) throw std::invalid_argument("scene '" + scene.name + "' has no robot section");
  robot::Arm arm(robot.model, robot.chain, scene.robot->base);
  std::vector<regions::SupportSurface> supports;
  std::vector<StaticBody> statics;
  for (const SceneSupport& support : scene.supports) {
    supports.push_back(support.Surface());
    statics.push_back({support.name, SupportSlabMesh(support)});
  }
  for (const SceneObstacle& obstacle : scene.obstacles) statics.push_back({obstacle.name, obstacle.mesh});
  std::vector<ObjectState> objects;
  for (const SceneObject& scene_object : scene.objects) {
    ObjectState object;
    object.name = scene_object.name;
    object.shape = scene_object.shape;
    object.ranges = PushRanges(scene_object);
    object.uncertainty =
        regions::UncertaintyRegionOuter(scene_object.shape, scene_object.estimate, scene.options.Uncertainty());
    object.estimate = {scene_object.estimate.x, scene_object.estimate.y};
    object.support = static_cast<int>(scene_object.support);
    object.mass = scene_object.mass;
    object.movable = scene_object.movable;
    objects.push_back(std::move(object));
  }
  return ActionEnvironment(std::move(arm), robot.hand, robot.payload(), robot.disabled_collisions, std::move(supports),
                           std::move(statics), std::move(objects), std::move(options), std::move(captures));
}

GoalSpec StableGoal(const ActionEnvironment& env) { return GoalSpec{env.supports(), {}}; }

regions::WorkspaceVolume AllOtherObjects(const ActionEnvironment& env, const std::string& object) {
  std::vector<regions::WorkspaceVolume> volumes;
  for (const ObjectState& other : env.objects())
    if (other.name != object) volumes.push_back(env.UncertaintyVolumeOf(other));
  return regions::WorkspaceVolume::UnionOf(volumes);
}

}  // namespace pushgrasp::planner
