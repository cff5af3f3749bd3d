#pragma once
/// Internal to apps/: how the commands that find actions (`grasp`, `plan`) show one: its JSON
/// (parameters, trajectory, nu) and the pieces of its top-down picture (the region that decided
/// it, the hand's start and end, the arm's swept footprint).

#include <optional>
#include <string>
#include <vector>

#include "apps/pushgrasp/output.hpp"
#include "geometry/svg.hpp"
#include "planner/actions/action.hpp"
#include "planner/actions/environment.hpp"
#include "planner/scene.hpp"

namespace pushgrasp::apps {

using HandPose = geometry::Pose2<geometry::frames::World, geometry::frames::Hand>;

double Degrees(double radians);

/// The hand frame at the end of the push: its start moved by d along the push direction.
HandPose HandAtPushEnd(const planner::PushChoice& push);

/// {"x", "y", "theta"}.
Json PoseJson(const HandPose& X_WH);

/// {"bound": bound, "bands": [{"z": [z0, z1], "polygons": ...}, ...]}.
Json VolumeJson(const regions::WorkspaceVolume& volume, const char* bound);

/// An object: name, shape, estimate, movable, U and Volume(o, U) (outer bounds).
Json ObjectJson(const planner::ActionEnvironment& env, const planner::ObjectState& object);

/// [{"z", "polygons"}, ...], the supports' areas.
Json SupportsJson(const planner::ActionEnvironment& env);

/// The action as JSON: kind (`kind_name`, e.g. "direct-grasp"), object, the push's parameters
/// and hand poses (push-grasps, sweeps, pickups), the trajectory with the arm's joint names, its
/// stages, nu's regions and the objects it penetrates.
Json ActionJson(const planner::ActionEnvironment& env, const planner::Action& action, const std::string& kind_name);

/// The region that decided a push (world frame, inner bound): C(a, d) for push-grasps and
/// pickups, the direct-grasp region when d = 0 or `direct`, the sweep capture region for sweeps,
/// moved to the push's start. None for GoTos.
std::optional<regions::InnerRegion<geometry::frames::World>> CaptureRegionInWorld(
    const planner::ActionEnvironment& env, const planner::Action& action, bool direct);

/// The arm's swept footprint over tau (robot::SweptVolumeOuter at the planner's check resolution,
/// one band over the whole workspace height, seen from above): an outer bound. About 0.5 s for
/// a push-grasp of the tabletop.
geometry::PolygonSet SweptFootprint(const planner::ActionEnvironment& env, const planner::Action& action);

/// The scene's supports and obstacles (their meshes' convex hulls seen from above).
void DrawSupportsAndObstacles(const planner::ActionEnvironment& env, const planner::Scene& scene,
                              geometry::SvgDocument& svg);

/// The hand (its push-grasp profile at the push's aperture) at the push's start, at its end
/// (dashed) and an arrow between them.
void DrawHandMotion(const planner::ActionEnvironment& env, const planner::PushChoice& push,
                    const geometry::SvgStyle& at_start, const geometry::SvgStyle& at_end, geometry::SvgDocument& svg);

/// The scene object named `name` (its shape and estimate). Throws std::logic_error if none.
const planner::SceneObject& SceneObjectNamed(const planner::Scene& scene, const std::string& name);

}  // namespace pushgrasp::apps
