#include "apps/pushgrasp/action_output.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "apps/pushgrasp/drawing.hpp"
#include "planner/actions/push_grasp.hpp"
#include "robot/trajectory_checks.hpp"

namespace pushgrasp::apps {

namespace {

using geometry::PolygonSet;
using geometry::Vec2;

/// `set` (hand frame) drawn in the world at X_WH: its double vertices mapped one by one.
std::vector<geometry::PolygonWithHoles2d> InWorld(const PolygonSet& set, const HandPose& X_WH) {
  std::vector<geometry::PolygonWithHoles2d> polygons = set.ToDoubles();
  for (geometry::PolygonWithHoles2d& polygon : polygons) {
    for (Vec2& p : polygon.outer) p = X_WH * p;
    for (geometry::Ring2d& hole : polygon.holes)
      for (Vec2& p : hole) p = X_WH * p;
  }
  return polygons;
}

}  // namespace

double Degrees(double radians) { return radians * 180 / M_PI; }

HandPose HandAtPushEnd(const planner::PushChoice& push) {
  return {push.hand_start.x + push.distance * std::cos(push.direction),
          push.hand_start.y + push.distance * std::sin(push.direction), push.hand_start.theta};
}

Json PoseJson(const HandPose& X_WH) { return {{"x", X_WH.x}, {"y", X_WH.y}, {"theta", X_WH.theta}}; }

Json VolumeJson(const regions::WorkspaceVolume& volume, const char* bound) {
  Json bands = Json::array();
  for (const regions::HeightBand& band : volume.bands()) {
    bands.push_back({{"z", {band.z0, band.z1}}, {"polygons", PolygonsJson(band.area)}});
  }
  return {{"bound", bound}, {"bands", std::move(bands)}};
}

Json ObjectJson(const planner::ActionEnvironment& env, const planner::ObjectState& object) {
  return {{"name", object.name},
          {"shape", object.shape.Describe()},
          {"estimate", {object.estimate.x(), object.estimate.y()}},
          {"movable", object.movable},
          {"uncertainty", RegionJson(object.uncertainty)},
          {"volume", VolumeJson(env.UncertaintyVolumeOf(object), "outer")}};
}

Json SupportsJson(const planner::ActionEnvironment& env) {
  Json supports = Json::array();
  for (const regions::SupportSurface& s : env.supports()) {
    supports.push_back({{"z", s.z}, {"polygons", PolygonsJson(s.area)}});
  }
  return supports;
}

Json ActionJson(const planner::ActionEnvironment& env, const planner::Action& action, const std::string& kind_name) {
  Json json = {{"kind", kind_name}, {"object", action.object}};
  if (action.push) {
    const planner::PushChoice& p = *action.push;
    const planner::ObjectState& object = env.Object(action.object);
    json["push"] = {{"direction_rad", p.direction},
                    {"direction_deg", Degrees(p.direction)},
                    {"aperture_m", p.aperture},
                    {"lateral_offset_m", p.lateral_offset},
                    {"back_off_m", p.back_off},
                    {"distance_m", p.distance},
                    {"hand_start", PoseJson(p.hand_start)},
                    {"hand_at_end", PoseJson(HandAtPushEnd(p))},
                    {"pushing_height_m", env.PushingHeight(object.support)},
                    {"hand_profile",  // PushGraspProfileOuter in the hand frame (+y the push direction)
                     {{"bound", "outer"},
                      {"polygons", PolygonsJson(planner::PushGraspProfileOuter(env.hand(), p.aperture))}}}};
  }
  Json waypoints = Json::array();
  for (const planner::TimedConfiguration& c : action.trajectory) {
    waypoints.push_back({{"time", c.time}, {"q", std::vector<double>(c.q.data(), c.q.data() + c.q.size())}});
  }
  json["trajectory"] = {{"joint_names", env.arm().chain().JointNames()},
                        {"waypoints", action.trajectory.size()},
                        {"duration_s", action.trajectory.empty() ? 0.0 : action.trajectory.back().time},
                        {"configurations", std::move(waypoints)}};
  Json stages = Json::array();
  for (const planner::TrajectoryStage& s : action.stages) {
    stages.push_back({{"name", s.name}, {"first", s.first}, {"last", s.last}});
  }
  json["stages"] = std::move(stages);
  Json nu = Json::array();
  for (const auto& sample : action.nu) nu.push_back({{"travel_m", sample.travel}, {"region", RegionJson(sample.region)}});
  json["nu"] = std::move(nu);
  json["penetrated"] = action.penetrated;
  return json;
}

std::optional<regions::InnerRegion<geometry::frames::World>> CaptureRegionInWorld(
    const planner::ActionEnvironment& env, const planner::Action& action, bool direct) {
  if (!action.push) return std::nullopt;
  const planner::ObjectState& object = env.Object(action.object);
  const planner::PushChoice& push = *action.push;
  if (action.kind == planner::ActionKind::kSweep) {
    if (!push.sweep_start) return std::nullopt;
    return env.SweepCaptureOf(object).Region(push.distance).region.ChangedFrame(*push.sweep_start);
  }
  const regions::InnerRegion<geometry::frames::Hand> in_hand =
      direct || push.distance == 0 ? regions::DirectGraspRegionInner(object.shape, env.hand(), push.aperture)
                                   : env.PushGraspCaptureOf(object, push.aperture).Region(push.distance).region;
  return in_hand.ChangedFrame(push.hand_start);
}

PolygonSet SweptFootprint(const planner::ActionEnvironment& env, const planner::Action& action) {
  std::vector<Eigen::VectorXd> waypoints;
  for (const planner::TimedConfiguration& c : action.trajectory) waypoints.push_back(c.q);
  if (waypoints.empty()) return PolygonSet();
  const double base_z = env.arm().base().translation().z();
  double low = base_z;
  for (const regions::SupportSurface& support : env.supports()) low = std::min(low, support.z);
  std::vector<PolygonSet> areas;
  for (robot::VolumeSlab& slab : robot::SweptVolumeOuter(env.arm(), waypoints, env.options().max_check_motion,
                                                          {low - 2.0, base_z + 3.0}))
    areas.push_back(std::move(slab.area));
  return PolygonSet::UnionOf(areas);
}

void DrawSupportsAndObstacles(const planner::ActionEnvironment& env, const planner::Scene& scene,
                              geometry::SvgDocument& svg) {
  const geometry::SvgStyle support = Style("#f2efe6", 1.0, "#8c7b5a", 1.0);
  // Light: a shelf's ceiling, seen from above, covers everything under it.
  const geometry::SvgStyle obstacle = Style("#969696", 0.25, "#404040", 1.0);
  for (const regions::SupportSurface& s : env.supports()) svg.AddPolygons(s.area.ToDoubles(), support);
  for (const planner::SceneObstacle& o : scene.obstacles) {
    std::vector<Vec2> projected;
    for (const geometry::Vec3& v : o.mesh.vertices) projected.push_back(v.head<2>());
    svg.AddPolygons(PolygonSet::ConvexHullOf(projected).ToDoubles(), obstacle);
  }
}

void DrawHandMotion(const planner::ActionEnvironment& env, const planner::PushChoice& push,
                    const geometry::SvgStyle& at_start, const geometry::SvgStyle& at_end, geometry::SvgDocument& svg) {
  const PolygonSet profile = planner::PushGraspProfileOuter(env.hand(), push.aperture);
  svg.AddPolygons(InWorld(profile, push.hand_start), at_start);
  if (push.distance <= 0) return;
  const HandPose end = HandAtPushEnd(push);
  svg.AddPolygons(InWorld(profile, end), at_end);
  const Vec2 from = push.hand_start.Translation(), to = end.Translation();
  svg.AddPolyline({from, to}, Style("none", 1.0, "#333333", 1.6), false);
  const Vec2 v(std::cos(push.direction), std::sin(push.direction)), n(-v.y(), v.x());
  const double head = 0.012;
  svg.AddPolygons({{{to, to - head * v + 0.4 * head * n, to - head * v - 0.4 * head * n}, {}}},
                  Style("#333333", 1.0, "#333333", 1.0));
}

const planner::SceneObject& SceneObjectNamed(const planner::Scene& scene, const std::string& name) {
  const auto it = std::find_if(scene.objects.begin(), scene.objects.end(),
                               [&](const planner::SceneObject& o) { return o.name == name; });
  if (it == scene.objects.end()) throw std::logic_error("no scene object '" + name + "'");
  return *it;
}

}  // namespace pushgrasp::apps
