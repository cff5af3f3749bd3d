#include "planner/actions/verify.hpp"

#include <cmath>

#include "planner/actions/pick_up.hpp"
#include "planner/actions/push_grasp.hpp"
#include "planner/actions/sweep.hpp"
#include "regions/goal_region.hpp"
#include "regions/volume.hpp"
#include "robot/trajectory_checks.hpp"

namespace pushgrasp::planner {

namespace {

using HandPose = geometry::Pose2<frames::World, frames::Hand>;

/// The arm's meshes against the static scene and avoidVol, at dense configurations of tau.
void CheckArm(const ActionEnvironment& env, const Action& action, const regions::WorkspaceVolume& avoid,
              const VerifyOptions& options, std::vector<std::string>& problems) {
  robot::CollisionWorld world;
  for (const StaticBody& body : env.statics()) world.AddStatic(body.name, body.mesh);
  for (const regions::HeightBand& band : avoid.bands())
    world.AddObject("avoid", geometry::Prism(band.area.ToDoubles(), band.z0, band.z1));
  world.SetRobot(env.arm().LinkMeshes());
  world.Commit();
  std::vector<Eigen::VectorXd> waypoints;
  for (const TimedConfiguration& c : action.trajectory) waypoints.push_back(c.q);
  const double step = std::min(env.options().max_check_motion, robot::ThinnestBody(world));
  int index = 0;
  for (const Eigen::VectorXd& q : robot::DenseConfigurations(env.arm(), waypoints, step)) {
    if (!env.arm().chain().WithinLimits(q)) {
      problems.push_back("configuration " + std::to_string(index) + " of tau is outside the joint limits");
      return;
    }
    const std::vector<Eigen::Isometry3d> poses = env.arm().LinkPoses(q);
    const robot::CollisionWorld::Penetrations hits =
        options.brute_force ? world.RobotPenetrationsBruteForce(poses) : world.RobotPenetrations(poses);
    if (!hits.Free()) {
      problems.push_back("the arm at dense configuration " + std::to_string(index) + " of tau meets " +
                         (hits.static_hit ? "the static scene" : "avoidVol"));
      return;
    }
    ++index;
  }
}

/// The tool at the first and last configuration of `stage` is at the given hand poses.
void CheckStage(const ActionEnvironment& env, const Action& action, const std::string& stage_name,
                const HandPose& from, const HandPose& to, double z, std::vector<std::string>& problems) {
  for (const TrajectoryStage& stage : action.stages) {
    if (stage.name != stage_name) continue;
    const double tolerance = env.options().path.tolerance + env.options().ik.position_tolerance;
    const auto off = [&](int index, const HandPose& X_WH) {
      const Eigen::Vector3d p = env.arm().ToolPose(action.trajectory.at(index).q).translation();
      return (p - Eigen::Vector3d(X_WH.x, X_WH.y, z)).norm();
    };
    if (off(stage.first, from) > tolerance || off(stage.last, to) > tolerance)
      problems.push_back("the " + stage_name + " stage of tau does not move the tool along the recorded hand line");
    return;
  }
  problems.push_back("tau has no " + stage_name + " stage");
}

void VerifyPushGrasp(const ActionEnvironment& env, const Action& action, const GoalSpec& goal,
                     const regions::WorkspaceVolume& avoid, std::vector<std::string>& problems) {
  const ObjectState& object = env.Object(action.object);
  const PushChoice& push = *action.push;
  const double support_z = env.supports().at(object.support).z;
  const regions::PushGraspCapture capture(object.shape, env.hand(), push.aperture, object.ranges);
  const HandPose& X_WH = push.hand_start;
  const regions::OuterRegion<frames::Hand> u_in_hand = object.uncertainty.ChangedFrame(X_WH.Inverse());
  const bool direct = push.distance == 0;
  if (direct) {
    if (!regions::CertainlyInside(u_in_hand, regions::DirectGraspRegionInner(object.shape, env.hand(), push.aperture)))
      problems.push_back("U is not inside the direct-grasp region at the recorded hand pose");
  } else if (!regions::CertainlyInside(u_in_hand, capture.RegionOver(push.distance, {-M_PI, M_PI}).region)) {
    problems.push_back("U is not inside C(a, d) at the recorded hand pose");
  }

  // nu re-derived: the capture regions for the rest of the push, in the moving hand frame; a
  // direct grasp does not move the object.
  std::vector<regions::OuterRegion<frames::World>> nu{object.uncertainty};
  if (!direct) {
    const int steps = std::max(1, static_cast<int>(std::ceil(push.distance / env.options().nu_step)));
    for (const auto& during : capture.UncertaintyDuringPush(push.distance, steps)) {
      if (during.travel == 0) continue;
      nu.push_back(
          during.region.ChangedFrame(X_WH * geometry::Pose2<frames::Hand, frames::Hand>{0, during.travel, 0}));
    }
  }
  const HandPose X_WH_end = X_WH * geometry::Pose2<frames::Hand, frames::Hand>{0, push.distance, 0};
  const regions::OuterRegion<frames::World> last =
      direct ? object.uncertainty : capture.InHandOuter().ChangedFrame(X_WH_end);
  bool in_goal = false;
  for (const regions::SupportSurface& support : goal.supports) {
    if (support.z != support_z) continue;
    const regions::InnerRegion<frames::World> g = regions::GoalRegionInner(object.shape, support, goal.ngr);
    if (regions::CertainlyInside(last, g)) in_goal = true;
  }
  if (!in_goal) problems.push_back("nu's last region is not inside G");

  const double pushing_z = env.PushingHeight(object.support);
  if (!direct) CheckStage(env, action, "push", X_WH, X_WH_end, pushing_z, problems);
  const double r = env.hand().finger_radius;
  // The hand's approach: from its first configuration's tool position to the push's start.
  const Eigen::Vector3d p0 = env.arm().ToolPose(action.trajectory.front().q).translation();
  const double approach = (p0 - Eigen::Vector3d(X_WH.x, X_WH.y, pushing_z)).norm();
  const regions::WorkspaceVolume profile =
      SweptProfileOuter(PushGraspProfilePiecesOuter(env.hand(), push.aperture), X_WH, -approach, push.distance,
                        pushing_z - r, pushing_z + r + env.options().lift_height);
  for (const regions::HeightBand& band : profile.bands())
    if (avoid.Penetrates(band.area, band.z0, band.z1)) problems.push_back("the hand's pushing profile meets avoidVol");
  for (const auto& region : nu) {
    const regions::WorkspaceVolume volume = regions::VolumeOuter(object.shape, region, support_z);
    bool meets = false;
    for (const regions::HeightBand& band : volume.bands()) meets = meets || avoid.Penetrates(band.area, band.z0, band.z1);
    if (meets) {
      problems.push_back("Volume(o, nu) meets avoidVol");
      break;
    }
  }
}

void VerifySweep(const ActionEnvironment& env, const Action& action, const GoalSpec& goal,
                 const regions::WorkspaceVolume& avoid, std::vector<std::string>& problems) {
  const ObjectState& object = env.Object(action.object);
  const PushChoice& push = *action.push;
  if (!push.sweep_start) {
    problems.push_back("a sweep without its sweep frame");
    return;
  }
  const double support_z = env.supports().at(object.support).z;
  // Cylinders: a capture object of its own (closed form); boxes: the environment's traces.
  std::optional<regions::SweepCapture> own;
  if (object.shape.kind() == mechanics::ObjectShape::Kind::kCylinder)
    own.emplace(object.shape, env.hand(), push.aperture, object.ranges);
  const regions::SweepCapture& capture = own ? *own : env.SweepCaptureOf(object);
  const geometry::Pose2<frames::World, frames::Sweep>& X_WS = *push.sweep_start;
  const regions::OuterRegion<frames::Sweep> u_in_sweep = object.uncertainty.ChangedFrame(X_WS.Inverse());
  if (!regions::CertainlyInside(u_in_sweep, capture.Region(push.distance).region))
    problems.push_back("U is not inside the sweep capture region at the recorded sweep frame");
  const int steps = std::max(1, static_cast<int>(std::ceil(push.distance / env.options().nu_step)));
  const auto nu = SweepUncertainty(capture, object.uncertainty, X_WS, push.distance, steps);
  bool in_goal = false;
  for (const regions::SupportSurface& support : goal.supports) {
    if (support.z != support_z) continue;
    if (regions::CertainlyInside(nu.back().region, regions::GoalRegionInner(object.shape, support, goal.ngr)))
      in_goal = true;
  }
  if (!in_goal) problems.push_back("nu's last region is not inside G");
  const HandPose& X_WH = push.hand_start;
  const geometry::Pose2<frames::Sweep, frames::Hand> X_SH = SweepFrameInHand(env.hand(), push.aperture).Inverse();
  const HandPose X_WH_end = (X_WS * geometry::Pose2<frames::Sweep, frames::Sweep>{0, push.distance, 0}) * X_SH;
  const double pushing_z = env.PushingHeight(object.support);
  CheckStage(env, action, "sweep", X_WH, X_WH_end, pushing_z, problems);
  for (const auto& sample : nu) {
    const regions::WorkspaceVolume volume = regions::VolumeOuter(object.shape, sample.region, support_z);
    bool meets = false;
    for (const regions::HeightBand& band : volume.bands()) meets = meets || avoid.Penetrates(band.area, band.z0, band.z1);
    if (meets) {
      problems.push_back("Volume(o, nu) meets avoidVol");
      break;
    }
  }
}

}  // namespace

Verification VerifyAction(const ActionEnvironment& env, const Action& action, const GoalSpec& goal,
                          const regions::WorkspaceVolume& avoid, const VerifyOptions& options) {
  Verification verification;
  if (action.trajectory.empty()) verification.problems.push_back("tau is empty");
  for (std::size_t k = 1; k < action.trajectory.size(); ++k)
    if (!(action.trajectory[k].time >= action.trajectory[k - 1].time))
      verification.problems.push_back("tau's times decrease at " + std::to_string(k));
  if (!verification.Ok()) return verification;
  switch (action.kind) {
    case ActionKind::kPushGrasp:
      if (!action.push) {
        verification.problems.push_back("a push-grasp without its push parameters");
        return verification;
      }
      VerifyPushGrasp(env, action, goal, avoid, verification.problems);
      break;
    case ActionKind::kSweep:
      if (!action.push) {
        verification.problems.push_back("a sweep without its push parameters");
        return verification;
      }
      VerifySweep(env, action, goal, avoid, verification.problems);
      break;
    case ActionKind::kPickUp:
      return VerifyPickUp(env, action, goal, avoid, options);
    case ActionKind::kGoTo:
      verification.problems.push_back("a GoTo is re-checked by VerifyGoTo (go_to.hpp), which needs what it carries");
      return verification;
  }
  CheckArm(env, action, avoid, options, verification.problems);
  return verification;
}

}  // namespace pushgrasp::planner
