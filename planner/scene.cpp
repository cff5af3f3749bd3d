#include "planner/scene.hpp"

#include <stdexcept>

#include "geometry/rigid_transform.hpp"

namespace pushgrasp::planner {

using geometry::PolygonSet;

regions::UncertaintyOptions SceneOptions::Uncertainty() const {
  regions::UncertaintyOptions options;
  options.epsilon = epsilon;
  options.slices = uncertainty_slices;
  return options;
}

regions::GoalRegionOptions SceneOptions::Goal() const {
  regions::GoalRegionOptions options;
  options.slices = goal_slices;
  return options;
}

const SceneObject& Scene::GoalObject() const {
  for (const SceneObject& object : objects) {
    if (object.name == goal_object) return object;
  }
  throw std::logic_error("Scene::GoalObject: scene '" + name + "' has no object named '" + goal_object + "'");
}

PolygonSet FootprintAtEstimateOuter(const SceneObject& object) {
  const regions::PoseGaussian& e = object.estimate;
  return object.shape.FootprintOuter().Transformed(geometry::RigidTransform2::FromPose(e.x, e.y, e.theta));
}

}  // namespace pushgrasp::planner
