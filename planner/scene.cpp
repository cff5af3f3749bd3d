#include "planner/scene.hpp"

#include <stdexcept>
#include <string>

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

const SceneSupport& Scene::SupportOf(const SceneObject& object) const {
  if (object.support >= supports.size()) {
    throw std::logic_error("Scene::SupportOf: object '" + object.name + "' rests on support " +
                           std::to_string(object.support) + " but scene '" + name + "' has " +
                           std::to_string(supports.size()));
  }
  return supports[object.support];
}

mechanics::PushParameterRanges PushRanges(const SceneObject& object) {
  mechanics::PushParameterRanges ranges = mechanics::PushParameterRanges::Defaults(object.shape);
  ranges.mu_lo = object.mu.lo;
  ranges.mu_hi = object.mu.hi;
  if (object.c) {
    ranges.c_lo = object.c->lo;
    ranges.c_hi = object.c->hi;
  }
  ranges.Validate(object.shape);
  return ranges;
}

PolygonSet FootprintAtEstimateOuter(const SceneObject& object) {
  const regions::PoseGaussian& e = object.estimate;
  return object.shape.FootprintOuter().Transformed(geometry::RigidTransform2::FromPose(e.x, e.y, e.theta));
}

}  // namespace pushgrasp::planner
