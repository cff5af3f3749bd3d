#include "planner/actions/pick_up.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "planner/actions/action_world.hpp"
#include "planner/actions/hand_path.hpp"
#include "planner/actions/internal/search_support.hpp"
#include "planner/actions/push_grasp.hpp"
#include "planner/actions/scene_environment.hpp"
#include "regions/goal_region.hpp"
#include "regions/volume.hpp"

namespace pushgrasp::planner {

namespace {

using Clock = std::chrono::steady_clock;
using geometry::Vec2;
using HandPose = geometry::Pose2<frames::World, frames::Hand>;

double MsSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

/// How far a failed placement candidate got (a later failure is more informative).
int Progress(ActionStatus status) {
  switch (status) {
    case ActionStatus::kNotInGoal: return 0;
    case ActionStatus::kNoIk: return 1;
    case ActionStatus::kCollidesWithAvoid: return 2;
    case ActionStatus::kNoPath: return 3;
    case ActionStatus::kTimeLimit: return 5;
    default: return 4;
  }
}

/// The object's volume over [z0, z1] at the poses of `region` (outer): the lifted or lowered
/// object's vertical sweep.
regions::WorkspaceVolume VerticalSweepOuter(const ObjectState& object, const regions::OuterRegion<frames::World>& region,
                                           double z0, double z1) {
  return regions::WorkspaceVolume::Prism(regions::FootprintVolumeOuter(object.shape, region), z0, z1);
}

/// Appends `waypoints` (whose first is the trajectory's last configuration) timed after it, and
/// `stages` (indices into `waypoints`) shifted to the trajectory's indices.
void AppendPath(const ActionEnvironment& env, const std::vector<Eigen::VectorXd>& waypoints,
                const std::vector<TrajectoryStage>& stages, Action& action) {
  const int base = static_cast<int>(action.trajectory.size()) - 1;
  const std::vector<TimedConfiguration> timed = Timed(env, waypoints, action.trajectory.back().time);
  action.trajectory.insert(action.trajectory.end(), timed.begin() + 1, timed.end());
  for (TrajectoryStage stage : stages) {
    stage.first += base;
    stage.last += base;
    action.stages.push_back(stage);
  }
}

std::vector<Eigen::VectorXd> StageWaypoints(const std::vector<Eigen::VectorXd>& waypoints, const TrajectoryStage& stage) {
  return {waypoints.begin() + stage.first, waypoints.begin() + stage.last + 1};
}

/// The hand frame of a tool pose of ToolPoseOfHand's convention: the tool's origin, +y along the
/// tool's z.
HandPose HandOfTool(const Eigen::Isometry3d& X_WT) {
  const Eigen::Vector3d z = X_WT.linear().col(2);
  return HandFrame({X_WT.translation().x(), X_WT.translation().y()}, std::atan2(z.y(), z.x()));
}

enum class GraspMode { kPush, kDirect };

/// The in-hand region of a grasp (pick_up.hpp, step 1).
regions::OuterRegion<frames::Hand> InHandRegion(const ActionEnvironment& env, const ObjectState& object,
                                                const PushChoice& push, bool direct) {
  if (direct) return object.uncertainty.ChangedFrame(push.hand_start.Inverse());
  return env.PushGraspCaptureOf(object, push.aperture).InHandOuter();
}

struct Candidate {
  int support = 0;  ///< index into the goal's supports
  HandPose X_WH;    ///< the hand at the placement
  double turn = 0;  ///< rad from the grasp's direction
  double cost = 0;
};

ActionResult SearchPickUp(const ActionEnvironment& env, const std::string& object_name, const GoalSpec& goal,
                          const regions::WorkspaceVolume& avoid, const PlacementSearch& search, GraspMode mode) {
  search.Validate();
  const ObjectState& object = env.Object(object_name);
  const ActionOptions& options = env.options();
  // Liftable (object_properties.hpp): movable and within the arm's payload.
  if (!object.movable || object.mass > env.payload()) {
    ActionResult refused;
    char reason[160];
    std::snprintf(reason, sizeof reason, "'%s' (%.3g kg%s) is not liftable by an arm of payload %.3g kg",
                  object.name.c_str(), object.mass, object.movable ? "" : ", movable: false", env.payload());
    refused.Fail(ActionStatus::kNotLiftable, reason);
    return refused;
  }
  const ActionResult grasp = mode == GraspMode::kPush ? PushGrasp(env, object_name, StableGoal(env), avoid)
                                                      : DirectGrasp(env, object_name, StableGoal(env), avoid);
  ActionResult result;
  result.times = grasp.times;
  if (!grasp.Succeeded()) {
    result = grasp;
    result.reason = std::string(mode == GraspMode::kPush ? "the push-grasp" : "the direct grasp") + ": " + grasp.reason;
    return result;
  }
  const Action& grasped = *grasp.action;
  const PushChoice& push = *grasped.push;
  const double support_z = env.supports().at(object.support).z;
  const HandPose X_WH_end = push.hand_start * geometry::Pose2<frames::Hand, frames::Hand>{0, push.distance, 0};
  const CarriedObject carried{object.name, InHandRegion(env, object, push, mode == GraspMode::kDirect)};
  const geometry::Box2d in_hand_box = carried.in_hand.Projection().Bounds();
  const Vec2 c_H = (in_hand_box.min + in_hand_box.max) / 2;
  const Vec2 lifted_centre = X_WH_end * c_H;
  const Eigen::VectorXd& q_lift = grasped.trajectory.back().q;
  const Eigen::Isometry3d X_WT_lift = env.arm().ToolPose(q_lift);
  const HandRoll roll = X_WT_lift.linear()(2, 0) > 0 ? HandRoll::kToolXUp : HandRoll::kToolXDown;
  const double height = object.shape.height();

  Clock::time_point start = Clock::now();
  const ActionWorld world(env, object.name, avoid);
  Contacts contacts;
  contacts.penetrated = grasped.penetrated;
  // The lift: the object's in-hand volume swept up by lift_height.
  const Contacts lift = world.VolumeMeets(VerticalSweepOuter(object, carried.in_hand.ChangedFrame(X_WH_end), support_z,
                                                             support_z + height + options.lift_height));
  result.times.collision_ms += MsSince(start);
  if (!lift.Free()) {
    result.Fail(ActionStatus::kCollidesWithAvoid, "the lift: the object's volume meets avoidVol");
    return result;
  }
  contacts.Merge(lift, env.objects());
  start = Clock::now();
  const GoToWorld place_world(env, object.name, avoid, CarriedMeshInTool(env, carried, X_WT_lift));
  result.times.collision_ms += MsSince(start);

  // Candidates, nearest first (pick_up.hpp, step 2).
  std::vector<Candidate> candidates;
  for (std::size_t s = 0; s < goal.supports.size(); ++s) {
    const geometry::Box2d box = goal.supports[s].area.Bounds();
    if (box.IsEmpty()) continue;
    for (double x = box.min.x(); x <= box.max.x() + 1e-12; x += search.grid_step) {
      for (double y = box.min.y(); y <= box.max.y() + 1e-12; y += search.grid_step) {
        const Vec2 centre(x, y);
        for (int k = 0; k < search.directions; ++k) {
          const double turn = geometry::WrapAngle(2 * M_PI * k / search.directions);
          const double theta = geometry::WrapAngle(push.hand_start.theta + turn);
          const double c = std::cos(theta), sn = std::sin(theta);
          const Vec2 origin = centre - Vec2(c * c_H.x() - sn * c_H.y(), sn * c_H.x() + c * c_H.y());
          candidates.push_back({static_cast<int>(s), HandPose{origin.x(), origin.y(), theta}, turn,
                                (centre - lifted_centre).norm() + search.direction_cost * std::abs(turn)});
        }
      }
    }
  }
  std::stable_sort(candidates.begin(), candidates.end(),
                   [](const Candidate& a, const Candidate& b) { return a.cost < b.cost; });

  ActionStatus furthest = ActionStatus::kNotInGoal;
  std::string furthest_reason = "no placement on G's supports has the in-hand region certainly inside G";
  const auto failed = [&](ActionStatus status, std::string why) {
    if (Progress(status) >= Progress(furthest)) {
      furthest = status;
      furthest_reason = std::move(why);
    }
  };
  int ik_tried = 0, transits = 0;
  for (const Candidate& candidate : candidates) {
    if (ik_tried >= search.max_ik || transits >= search.max_transits) break;
    if (internal::PastDeadline(options)) {
      failed(ActionStatus::kTimeLimit, internal::DeadlineReason(ik_tried));
      break;
    }
    const regions::SupportSurface& support = goal.supports[candidate.support];
    const std::string where = "placement (" + std::to_string(candidate.X_WH.x) + ", " +
                              std::to_string(candidate.X_WH.y) + ") turned " +
                              std::to_string(static_cast<int>(std::lround(candidate.turn * 180 / M_PI))) + " deg";
    start = Clock::now();
    const regions::OuterRegion<frames::World> placed = carried.in_hand.ChangedFrame(candidate.X_WH);
    const bool in_goal = CertainlyInGoal(object, placed, support.z, goal);
    result.times.capture_ms += MsSince(start);
    if (!in_goal) continue;
    start = Clock::now();
    Contacts candidate_contacts = contacts;
    const Contacts lowered = world.VolumeMeets(
        VerticalSweepOuter(object, placed, support.z, support.z + height + kPlaceClearance + options.lift_height));
    result.times.collision_ms += MsSince(start);
    if (!lowered.Free()) {
      failed(ActionStatus::kCollidesWithAvoid, where + ": the lowered object's volume meets avoidVol");
      continue;
    }
    candidate_contacts.Merge(lowered, env.objects());

    // The place and retreat paths (step 4).
    ++ik_tried;
    const double z_pre = support.z + env.hand().pushing_height + kPlaceClearance + options.lift_height;
    const double direction = candidate.X_WH.theta + M_PI / 2;
    const Eigen::Vector3d v(std::cos(direction), std::sin(direction), 0);
    start = Clock::now();
    const HandPath path = PlanHandPath(env, ToolPoseOfHand(candidate.X_WH, z_pre, roll),
                                       {{"place", -Eigen::Vector3d::UnitZ(), options.lift_height},
                                        {"retreat", -v, RetreatClearingTheObject(env)}},
                                       q_lift);
    result.times.ik_ms += MsSince(start);
    if (!path.Succeeded()) {
      failed(ActionStatus::kNoIk, where + ": " + path.reason);
      continue;
    }
    start = Clock::now();
    std::optional<std::string> hit;
    for (const TrajectoryStage& stage : path.stages) {
      if (stage.name == "place") {
        const PathContacts place = place_world.Along(StageWaypoints(path.waypoints, stage));
        if (!place.Free()) {
          hit = "the place stage meets " +
                (place.self ? "self-collision of " + *place.self
                            : place.world.static_hit ? std::string("the static scene") : std::string("avoidVol"));
        }
        candidate_contacts.Merge(place.world, env.objects());
      } else {
        const Contacts retreat = world.ArmAlong(StageWaypoints(path.waypoints, stage));
        if (!retreat.Free()) hit = "the retreat meets " + std::string(retreat.static_hit ? "the static scene" : "avoidVol");
        candidate_contacts.Merge(retreat, env.objects());
      }
      if (hit) break;
    }
    result.times.collision_ms += MsSince(start);
    if (hit) {
      failed(ActionStatus::kCollidesWithAvoid, where + ": " + *hit);
      continue;
    }

    // The transit (step 5).
    ++transits;
    const ActionResult transit = GoTo(env, q_lift, path.waypoints.front(), avoid, carried);
    result.times.planning_ms += transit.times.planning_ms;
    result.times.collision_ms += transit.times.collision_ms;
    if (!transit.Succeeded()) {
      failed(transit.status, where + ": " + transit.reason);
      continue;
    }
    candidate_contacts.Merge(Contacts{false, false, transit.action->penetrated}, env.objects());

    Action action = grasped;
    action.kind = ActionKind::kPickUp;
    std::vector<Eigen::VectorXd> transit_path;
    for (const TimedConfiguration& c : transit.action->trajectory) transit_path.push_back(c.q);
    AppendPath(env, transit_path, transit.action->stages, action);
    AppendPath(env, path.waypoints, path.stages, action);
    action.nu.push_back({action.nu.back().travel, placed});
    action.penetrated = candidate_contacts.penetrated;
    result.action = std::move(action);
    return result;
  }
  result.Fail(furthest, furthest_reason + " (" + std::to_string(candidates.size()) + " candidates, " +
                            std::to_string(ik_tried) + " place paths solved for, " + std::to_string(transits) +
                            " transits planned)");
  return result;
}

}  // namespace

void PlacementSearch::Validate() const {
  if (!(grid_step > 0) || !std::isfinite(grid_step))
    throw std::invalid_argument("PlacementSearch: grid_step must be > 0, got " + std::to_string(grid_step));
  if (directions < 1)
    throw std::invalid_argument("PlacementSearch: directions must be >= 1, got " + std::to_string(directions));
  if (!(direction_cost >= 0) || !std::isfinite(direction_cost))
    throw std::invalid_argument("PlacementSearch: direction_cost must be >= 0, got " + std::to_string(direction_cost));
  if (max_ik < 1) throw std::invalid_argument("PlacementSearch: max_ik must be >= 1, got " + std::to_string(max_ik));
  if (max_transits < 1)
    throw std::invalid_argument("PlacementSearch: max_transits must be >= 1, got " + std::to_string(max_transits));
}

ActionResult PickUp(const ActionEnvironment& env, const std::string& object, const GoalSpec& goal,
                    const regions::WorkspaceVolume& avoid, const PlacementSearch& search) {
  return SearchPickUp(env, object, goal, avoid, search, GraspMode::kPush);
}

ActionResult DirectPickUp(const ActionEnvironment& env, const std::string& object, const GoalSpec& goal,
                          const regions::WorkspaceVolume& avoid, const PlacementSearch& search) {
  return SearchPickUp(env, object, goal, avoid, search, GraspMode::kDirect);
}

Verification VerifyPickUp(const ActionEnvironment& env, const Action& action, const GoalSpec& goal,
                          const regions::WorkspaceVolume& avoid, const VerifyOptions& options) {
  Verification verification;
  std::vector<std::string>& problems = verification.problems;
  if (action.kind != ActionKind::kPickUp) problems.push_back("not a pick-up: " + ToString(action.kind));
  if (!action.push) problems.push_back("a pick-up without its grasp parameters");
  if (action.trajectory.empty()) problems.push_back("tau is empty");
  if (action.nu.size() < 2) problems.push_back("nu has fewer than two regions");
  const auto stage_named = [&](const std::string& name) -> const TrajectoryStage* {
    for (const TrajectoryStage& stage : action.stages)
      if (stage.name == name) return &stage;
    problems.push_back("tau has no " + name + " stage");
    return nullptr;
  };
  const TrajectoryStage* transit = stage_named("transit");
  const TrajectoryStage* place = stage_named("place");
  const TrajectoryStage* retreat = stage_named("retreat");
  for (const TrajectoryStage& stage : action.stages)
    if (stage.first < 0 || stage.last < stage.first || stage.last >= static_cast<int>(action.trajectory.size()))
      problems.push_back("the " + stage.name + " stage's indices are outside tau");
  for (std::size_t k = 1; k < action.trajectory.size(); ++k)
    if (!(action.trajectory[k].time >= action.trajectory[k - 1].time))
      problems.push_back("tau's times decrease at " + std::to_string(k));
  if (!verification.Ok()) return verification;
  const ObjectState& object = env.Object(action.object);
  const PushChoice& push = *action.push;

  // The grasp, as the push-grasp (direct grasp) it starts with.
  Action grasp = action;
  grasp.kind = ActionKind::kPushGrasp;
  grasp.trajectory.resize(transit->first + 1);
  grasp.stages.clear();
  for (const TrajectoryStage& stage : action.stages)
    if (stage.last <= transit->first) grasp.stages.push_back(stage);
  grasp.nu.pop_back();
  for (const std::string& problem : VerifyAction(env, grasp, StableGoal(env), avoid, options).problems)
    problems.push_back("the grasp: " + problem);

  // The in-hand region, re-derived, at the hand frame read off the tool where the place starts.
  const bool direct = push.distance == 0;
  const regions::OuterRegion<frames::Hand> in_hand =
      direct ? object.uncertainty.ChangedFrame(push.hand_start.Inverse())
             : regions::PushGraspCapture(object.shape, env.hand(), push.aperture, object.ranges).InHandOuter();
  const Eigen::Isometry3d X_WT_place = env.arm().ToolPose(action.trajectory.at(place->first).q);
  const regions::OuterRegion<frames::World> placed = in_hand.ChangedFrame(HandOfTool(X_WT_place));
  const double base_z = X_WT_place.translation().z() - env.hand().pushing_height - env.options().lift_height;
  bool placed_in_goal = false, nu_in_goal = false;
  for (const regions::SupportSurface& support : goal.supports) {
    if (std::abs(support.z - base_z) > 0.01) continue;  // the object is placed on this support
    const regions::InnerRegion<frames::World> g = regions::GoalRegionInner(object.shape, support, goal.ngr);
    placed_in_goal = placed_in_goal || regions::CertainlyInside(placed, g);
    nu_in_goal = nu_in_goal || regions::CertainlyInside(action.nu.back().region, g);
  }
  if (!placed_in_goal) problems.push_back("the object placed (the in-hand region re-derived) is not inside G");
  if (!nu_in_goal) problems.push_back("nu's last region is not inside G");

  // The arm: carrying the object over transit and place, without it over the retreat.
  std::vector<Eigen::VectorXd> waypoints;
  for (const TimedConfiguration& c : action.trajectory) waypoints.push_back(c.q);
  const CarriedObject carried{object.name, in_hand};
  const geometry::TriangleMesh carried_mesh =
      CarriedMeshInTool(env, carried, env.arm().ToolPose(waypoints.at(transit->first)));
  VerifyArmPath(env, {waypoints.begin() + transit->first, waypoints.begin() + place->last + 1}, avoid, carried_mesh,
                options, "transit and place", problems);
  VerifyArmPath(env, {waypoints.begin() + retreat->first, waypoints.begin() + retreat->last + 1}, avoid, {}, options,
                "retreat", problems);
  return verification;
}

}  // namespace pushgrasp::planner
