#include "planner/actions/go_to.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include "planner/actions/hand_path.hpp"
#include "regions/volume.hpp"
#include "robot/motion_planner.hpp"
#include "robot/trajectory_checks.hpp"

namespace pushgrasp::planner {

namespace {

using Clock = std::chrono::steady_clock;

double MsSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

int ToolLinkIndex(const robot::RobotModel& model, const std::string& tool) {
  for (std::size_t i = 0; i < model.links.size(); ++i)
    if (model.links[i].name == tool) return static_cast<int>(i);
  throw std::logic_error("the tool link '" + tool + "' is not a link of robot '" + model.name + "'");
}

void CheckSize(const ActionEnvironment& env, const Eigen::VectorXd& q, const char* name) {
  if (q.size() != env.arm().Dof())
    throw std::invalid_argument(std::string("GoTo: ") + name + " has " + std::to_string(q.size()) +
                                " values, the arm has " + std::to_string(env.arm().Dof()) + " joints");
  if (!env.arm().chain().WithinLimits(q))
    throw std::invalid_argument(std::string("GoTo: ") + name + " is outside the joint limits");
}

}  // namespace

Eigen::Isometry3d HandInTool(const Eigen::Isometry3d& X_WT) {
  const double up = X_WT.linear()(2, 0);  // the world z of the tool's x axis
  if (!(std::abs(std::abs(up) - 1.0) <= 1e-3))
    throw std::invalid_argument("HandInTool: the tool's x axis is not vertical (its world z is " +
                                std::to_string(up) + "): not a hand pose of ToolPoseOfHand's convention");
  const double sign = up > 0 ? 1.0 : -1.0;
  Eigen::Matrix3d R_TH;
  R_TH.col(1) = Eigen::Vector3d::UnitZ();          // y_H = z_T
  R_TH.col(2) = sign * Eigen::Vector3d::UnitX();   // z_H = +-x_T (up)
  R_TH.col(0) = R_TH.col(1).cross(R_TH.col(2));    // x_H = y_H x z_H
  Eigen::Isometry3d X_TH = Eigen::Isometry3d::Identity();
  X_TH.linear() = R_TH;
  return X_TH;
}

geometry::TriangleMesh CarriedMeshInTool(const ActionEnvironment& env, const CarriedObject& carried,
                                         const Eigen::Isometry3d& X_WT) {
  const ObjectState& object = env.Object(carried.name);
  const Eigen::Isometry3d X_TH = HandInTool(X_WT);
  // FootprintVolumeOuter works in the world frame; the hand frame's coordinates are taken as
  // such (the identity pose), so the footprint is in hand coordinates.
  const regions::OuterRegion<frames::World> in_hand_coordinates =
      carried.in_hand.ChangedFrame(geometry::Pose2<frames::World, frames::Hand>{0, 0, 0});
  const geometry::PolygonSet footprint = regions::FootprintVolumeOuter(object.shape, in_hand_coordinates);
  if (footprint.IsEmpty()) return {};
  const double base = -env.hand().pushing_height;
  const geometry::TriangleMesh in_hand =
      geometry::PrismMesh(geometry::Prism(footprint.ToDoubles(), base, base + object.shape.height()));
  return in_hand.Transformed(X_TH);
}

robot::Arm CarryingArm(const ActionEnvironment& env, const geometry::TriangleMesh& carried_in_tool) {
  const robot::Arm& arm = env.arm();
  robot::RobotModel model = arm.model();
  model.links.at(ToolLinkIndex(model, arm.chain().ToolLink())).collision.Append(carried_in_tool);
  return robot::Arm(std::move(model), arm.chain(), arm.base());
}

GoToWorld::GoToWorld(const ActionEnvironment& env, const std::string& acting, regions::WorkspaceVolume avoid,
                     const geometry::TriangleMesh& carried_in_tool)
    : env_(env),
      arm_(carried_in_tool.triangles.empty() ? env.arm() : CarryingArm(env, carried_in_tool)),
      self_(env.arm().model(), env.disabled_collisions()) {
  for (const StaticBody& body : env.statics()) world_.AddStatic(body.name, body.mesh);
  for (std::size_t i = 0; i < env.objects().size(); ++i) {
    const ObjectState& object = env.objects()[i];
    if (object.name == acting) continue;
    for (const regions::HeightBand& band : env.UncertaintyVolumeOf(object).bands()) {
      penetrable_.push_back(world_.AddObject(object.name, geometry::Prism(band.area.ToDoubles(), band.z0, band.z1)));
      object_of_id_.push_back(static_cast<int>(i));
    }
  }
  int band_index = 0;
  for (const regions::HeightBand& band : avoid.bands()) {
    world_.AddObject("avoid band " + std::to_string(band_index++),
                     geometry::Prism(band.area.ToDoubles(), band.z0, band.z1));
    object_of_id_.push_back(-1);
  }
  world_.SetRobot(arm_.LinkMeshes());
  world_.Commit();
  check_motion_ = std::min(env.options().max_check_motion, robot::ThinnestBody(world_));
  resolution_ = robot::CheckResolution(arm_.Levers(), check_motion_);
}

bool GoToWorld::Valid(const Eigen::VectorXd& q) const {
  const std::vector<Eigen::Isometry3d> poses = arm_.LinkPoses(q);
  return world_.RobotIsFree(poses, penetrable_) && self_.IsFree(poses);
}

std::string GoToWorld::WhatHits(const Eigen::VectorXd& q) const {
  const std::vector<Eigen::Isometry3d> poses = arm_.LinkPoses(q);
  std::vector<std::string> hits;
  const robot::CollisionWorld::Penetrations penetrations = world_.RobotPenetrations(poses);
  if (penetrations.static_hit) {
    // Which static bodies: each as an object of a world of its own kind (only on failure).
    robot::CollisionWorld statics;
    for (const StaticBody& body : env_.statics()) statics.AddObjectMesh(body.name, body.mesh);
    statics.SetRobot(arm_.LinkMeshes());
    statics.Commit();
    for (int id : statics.RobotPenetrations(poses).objects)
      hits.push_back("the static body '" + statics.ObjectName(id) + "'");
  }
  for (int id : penetrations.objects) {
    if (object_of_id_.at(id) < 0) {
      hits.push_back("avoidVol");
      break;
    }
  }
  if (const auto pair = self_.FirstCollidingPair(poses)) hits.push_back("self-collision of " + self_.Describe(*pair));
  std::string text;
  for (const std::string& hit : hits) text += (text.empty() ? "" : ", ") + hit;
  return text;
}

PathContacts GoToWorld::Along(const std::vector<Eigen::VectorXd>& waypoints) const {
  PathContacts contacts;
  std::vector<bool> penetrated(env_.objects().size(), false);
  for (const Eigen::VectorXd& q : robot::DenseConfigurations(arm_, waypoints, check_motion_)) {
    const std::vector<Eigen::Isometry3d> poses = arm_.LinkPoses(q);
    const robot::CollisionWorld::Penetrations hits = world_.RobotPenetrations(poses);
    contacts.world.static_hit = contacts.world.static_hit || hits.static_hit;
    for (int id : hits.objects) {
      const int object = object_of_id_.at(id);
      if (object < 0) {
        contacts.world.avoid_hit = true;
      } else {
        penetrated[object] = true;
      }
    }
    if (!contacts.self)
      if (const auto pair = self_.FirstCollidingPair(poses)) contacts.self = self_.Describe(*pair);
  }
  for (std::size_t i = 0; i < penetrated.size(); ++i)
    if (penetrated[i]) contacts.world.penetrated.push_back(env_.objects()[i].name);
  return contacts;
}

ActionResult GoTo(const ActionEnvironment& env, const Eigen::VectorXd& q_start, const Eigen::VectorXd& q_goal,
                  const regions::WorkspaceVolume& avoid, const std::optional<CarriedObject>& carried) {
  CheckSize(env, q_start, "q_start");
  CheckSize(env, q_goal, "q_goal");
  ActionResult result;
  Clock::time_point start = Clock::now();
  const geometry::TriangleMesh carried_mesh =
      carried ? CarriedMeshInTool(env, *carried, env.arm().ToolPose(q_start)) : geometry::TriangleMesh{};
  const GoToWorld world(env, carried ? carried->name : std::string(), avoid, carried_mesh);
  result.times.collision_ms += MsSince(start);
  const std::string carrying = carried ? " (carrying '" + carried->name + "')" : "";
  for (const auto& [q, name] : {std::pair{&q_start, "start"}, std::pair{&q_goal, "goal"}}) {
    if (world.Valid(*q)) continue;
    result.Fail(ActionStatus::kCollidesWithAvoid,
                std::string("GoTo: the ") + name + " configuration" + carrying + " meets " + world.WhatHits(*q));
    return result;
  }

  robot::GoToRequest request;
  request.start = q_start;
  request.goal = q_goal;
  const robot::KinematicChain& chain = env.arm().chain();
  request.lower = chain.Lower();
  request.upper = chain.Upper();
  for (int i = 0; i < chain.Dof(); ++i) {
    // Continuous joints: one turn about the two ends.
    if (!std::isfinite(request.lower[i])) request.lower[i] = std::min(q_start[i], q_goal[i]) - M_PI;
    if (!std::isfinite(request.upper[i])) request.upper[i] = std::max(q_start[i], q_goal[i]) + M_PI;
  }
  request.valid = [&world](const Eigen::VectorXd& q) { return world.Valid(q); };
  robot::GoToOptions options = env.options().go_to;
  options.resolution = world.Resolution();
  if (const auto& deadline = env.options().deadline) {
    const double left = std::chrono::duration<double>(*deadline - Clock::now()).count();
    if (left <= 0) {
      result.Fail(ActionStatus::kTimeLimit, "GoTo" + carrying + ": the time limit was reached");
      return result;
    }
    options.time_limit = std::min(options.time_limit, left);
  }
  start = Clock::now();
  const robot::GoToResult plan = robot::PlanGoTo(request, options);
  result.times.planning_ms += MsSince(start);
  if (!plan.Succeeded()) {
    result.Fail(ActionStatus::kNoPath, "GoTo" + carrying + ": " + robot::ToString(plan.status) + ": " + plan.reason);
    return result;
  }

  start = Clock::now();
  const PathContacts contacts = world.Along(plan.path);
  result.times.collision_ms += MsSince(start);
  Action action;
  action.kind = ActionKind::kGoTo;
  action.object = carried ? carried->name : "";
  action.trajectory = Timed(env, plan.path);
  action.stages = {{"transit", 0, static_cast<int>(plan.path.size()) - 1}};
  action.penetrated = contacts.world.penetrated;
  if (!contacts.Free()) {
    // PlanGoTo checked every segment at the same bound on motion; the dense steps differ, so a
    // graze between its checks and ours is possible only within CheckMotion().
    result.best_candidate = std::move(action);
    result.Fail(ActionStatus::kCollidesWithAvoid,
                "GoTo" + carrying + ": the planned path meets " +
                    (contacts.self ? "self-collision of " + *contacts.self
                                   : contacts.world.static_hit ? std::string("the static scene") : std::string("avoidVol")) +
                    " at a dense check between the planner's checks");
    return result;
  }
  result.action = std::move(action);
  return result;
}

void VerifyArmPath(const ActionEnvironment& env, const std::vector<Eigen::VectorXd>& waypoints,
                   const regions::WorkspaceVolume& avoid, const geometry::TriangleMesh& carried_in_tool,
                   const VerifyOptions& options, const std::string& label, std::vector<std::string>& problems) {
  const robot::Arm arm = carried_in_tool.triangles.empty() ? env.arm() : CarryingArm(env, carried_in_tool);
  const robot::SelfCollision self(env.arm().model(), env.disabled_collisions());
  robot::CollisionWorld world;
  for (const StaticBody& body : env.statics()) world.AddStatic(body.name, body.mesh);
  for (const regions::HeightBand& band : avoid.bands())
    world.AddObject("avoid", geometry::Prism(band.area.ToDoubles(), band.z0, band.z1));
  world.SetRobot(arm.LinkMeshes());
  world.Commit();
  const double step = std::min(env.options().max_check_motion, robot::ThinnestBody(world));
  int index = 0;
  for (const Eigen::VectorXd& q : robot::DenseConfigurations(arm, waypoints, step)) {
    const std::string where = label + ": dense configuration " + std::to_string(index);
    if (!arm.chain().WithinLimits(q)) {
      problems.push_back(where + " is outside the joint limits");
      return;
    }
    const std::vector<Eigen::Isometry3d> poses = arm.LinkPoses(q);
    const robot::CollisionWorld::Penetrations hits =
        options.brute_force ? world.RobotPenetrationsBruteForce(poses) : world.RobotPenetrations(poses);
    if (!hits.Free()) {
      problems.push_back(where + " meets " + (hits.static_hit ? "the static scene" : "avoidVol"));
      return;
    }
    const std::vector<robot::SelfCollision::LinkPair> pairs =
        options.brute_force ? self.CollidingPairsBruteForce(poses) : self.CollidingPairs(poses);
    if (!pairs.empty()) {
      problems.push_back(where + ": self-collision of " + self.Describe(pairs.front()));
      return;
    }
    ++index;
  }
}

Verification VerifyGoTo(const ActionEnvironment& env, const Action& action, const regions::WorkspaceVolume& avoid,
                        const std::optional<CarriedObject>& carried, const VerifyOptions& options) {
  Verification verification;
  std::vector<std::string>& problems = verification.problems;
  if (action.kind != ActionKind::kGoTo) problems.push_back("not a GoTo: " + ToString(action.kind));
  if (action.trajectory.empty()) problems.push_back("tau is empty");
  for (std::size_t k = 1; k < action.trajectory.size(); ++k)
    if (!(action.trajectory[k].time >= action.trajectory[k - 1].time))
      problems.push_back("tau's times decrease at " + std::to_string(k));
  if (!verification.Ok()) return verification;
  std::vector<Eigen::VectorXd> waypoints;
  for (const TimedConfiguration& c : action.trajectory) waypoints.push_back(c.q);
  const geometry::TriangleMesh carried_mesh =
      carried ? CarriedMeshInTool(env, *carried, env.arm().ToolPose(waypoints.front())) : geometry::TriangleMesh{};
  VerifyArmPath(env, waypoints, avoid, carried_mesh, options, "transit", problems);
  return verification;
}

}  // namespace pushgrasp::planner
