#include "planner/actions/pick_up.hpp"
#include "planner/actions/push_grasp.hpp"

#include <gtest/gtest.h>

#include "planner/actions/scene_environment.hpp"
#include "planner/io/robot_file.hpp"
#include "planner/io/scene_file.hpp"
#include "regions/goal_region.hpp"
#include "regions/volume.hpp"
#include "robot/trajectory_checks.hpp"

namespace pushgrasp::planner {
namespace {

const std::string kTestData = PUSHGRASP_TEST_DATA_DIR;

ActionEnvironment Environment(const std::string& path) {
  const Scene scene = LoadScene(path);
  return MakeActionEnvironment(scene, LoadRobot(scene.robot->description));
}

/// G: the side table only (support 1), no NGR.
GoalSpec SideTableOnly(const ActionEnvironment& env) { return GoalSpec{{env.supports().at(1)}, {}}; }

const TrajectoryStage& Stage(const Action& action, const std::string& name) {
  for (const TrajectoryStage& stage : action.stages)
    if (stage.name == name) return stage;
  throw std::logic_error("no stage " + name);
}

TEST(PickUpTest, CarriesTheCanOntoTheSideTable) {
  const ActionEnvironment env = Environment(kTestData + "/scenes/actions/can_two_tables.yaml");
  const GoalSpec goal = SideTableOnly(env);
  const ActionResult result = PickUp(env, "can", goal, {});
  ASSERT_TRUE(result.Succeeded()) << result.reason;
  const Action& action = *result.action;
  EXPECT_EQ(action.kind, ActionKind::kPickUp);
  ASSERT_TRUE(action.push);
  EXPECT_GT(action.push->distance, 0);
  std::vector<std::string> names;
  for (const TrajectoryStage& stage : action.stages) names.push_back(stage.name);
  EXPECT_EQ(names, (std::vector<std::string>{"approach", "push", "lift", "transit", "place", "retreat"}));

  // nu.back() inside G, built whole: GoalRegionInner on the side table, exact containment.
  const ObjectState& can = env.Object("can");
  const regions::InnerRegion<frames::World> g = regions::GoalRegionInner(can.shape, goal.supports[0], goal.ngr);
  EXPECT_TRUE(regions::CertainlyInside(action.nu.back().region, g));
  // ... and not inside the table it came from (the test can fail: G is only the side table).
  const regions::InnerRegion<frames::World> table = regions::GoalRegionInner(can.shape, env.supports()[0], {});
  EXPECT_FALSE(regions::CertainlyInside(action.nu.back().region, table));

  // The carried can's volume along the transit, posed with the tool, is clear of the static
  // scene (both tables' slabs) under the oracle at every dense step.
  const CarriedObject carried{"can", env.PushGraspCaptureOf(can, action.push->aperture).InHandOuter()};
  std::vector<Eigen::VectorXd> waypoints;
  for (const TimedConfiguration& c : action.trajectory) waypoints.push_back(c.q);
  const TrajectoryStage& transit = Stage(action, "transit");
  const std::vector<Eigen::VectorXd> transit_path(waypoints.begin() + transit.first,
                                                  waypoints.begin() + transit.last + 1);
  const Eigen::Isometry3d X_WT0 = env.arm().ToolPose(transit_path.front());
  const geometry::TriangleMesh can_in_tool = CarriedMeshInTool(env, carried, X_WT0);
  ASSERT_FALSE(can_in_tool.triangles.empty());
  robot::CollisionWorld world;
  for (const StaticBody& body : env.statics()) world.AddStatic(body.name, body.mesh);
  std::vector<geometry::TriangleMesh> only_the_can(env.arm().LinkMeshes().size());
  only_the_can[0] = can_in_tool;  // posed by the tool pose below
  world.SetRobot(only_the_can);
  world.Commit();
  const GoToWorld carrying(env, "can", {}, can_in_tool);
  int steps = 0;
  for (const Eigen::VectorXd& q : robot::DenseConfigurations(carrying.arm(), transit_path, carrying.CheckMotion())) {
    std::vector<Eigen::Isometry3d> poses(only_the_can.size(), Eigen::Isometry3d::Identity());
    poses[0] = env.arm().ToolPose(q);
    ASSERT_TRUE(world.RobotPenetrationsBruteForce(poses).Free()) << "dense step " << steps;
    ++steps;
  }
  EXPECT_GT(steps, 1);

  const Verification verification = VerifyPickUp(env, action, goal, {});
  for (const std::string& problem : verification.problems) ADD_FAILURE() << problem;
  // The re-check refuses the same action for a G it does not reach.
  EXPECT_FALSE(VerifyPickUp(env, action, GoalSpec{{env.supports().at(0)}, {}}, {}).Ok());
}

TEST(PickUpTest, CarriedCanMeshHangsBelowTheToolInEitherRoll) {
  const ActionEnvironment env = Environment(kTestData + "/scenes/actions/can_two_tables.yaml");
  const ObjectState& can = env.Object("can");
  const CarriedObject carried{"can", env.PushGraspCaptureOf(can, env.hand().apertures.back()).InHandOuter()};
  const geometry::Pose2<frames::World, frames::Hand> X_WH = HandFrame({0.2, 0.1}, 1.0);
  for (HandRoll roll : {HandRoll::kToolXUp, HandRoll::kToolXDown}) {
    const Eigen::Isometry3d X_WT = ToolPoseOfHand(X_WH, 0.81, roll);
    const Eigen::AlignedBox3d box = CarriedMeshInTool(env, carried, X_WT).Transformed(X_WT).Bounds();
    // The can's base pushing_height below the palm's centre, its top `height` above that, in
    // front of the palm (along the push direction).
    EXPECT_NEAR(box.min().z(), 0.81 - env.hand().pushing_height, 1e-9);
    EXPECT_NEAR(box.max().z(), 0.81 - env.hand().pushing_height + can.shape.height(), 1e-9);
    const Eigen::Vector3d centre = box.center() - X_WT.translation();
    EXPECT_GT(centre.x() * std::cos(1.0) + centre.y() * std::sin(1.0), 0.02);
  }
}

TEST(PickUpTest, DirectPickUpOfTheLowUncertaintyCanAlsoReachesTheSideTable) {
  Scene scene = LoadScene(kTestData + "/scenes/actions/can_two_tables.yaml");
  scene.objects[0].estimate.sigma_x = scene.objects[0].estimate.sigma_y = 0.002;
  const ActionEnvironment env = MakeActionEnvironment(scene, LoadRobot(scene.robot->description));
  const ActionResult result = DirectPickUp(env, "can", SideTableOnly(env), {});
  ASSERT_TRUE(result.Succeeded()) << result.reason;
  EXPECT_EQ(result.action->push->distance, 0);
  const Verification verification = VerifyPickUp(env, *result.action, SideTableOnly(env), {});
  for (const std::string& problem : verification.problems) ADD_FAILURE() << problem;
}

TEST(PickUpTest, AnObjectHeavierThanThePayloadIsNotLifted) {
  Scene scene = LoadScene(kTestData + "/scenes/actions/can_two_tables.yaml");
  const LoadedRobot robot = LoadRobot(scene.robot->description);
  scene.objects[0].mass = robot.payload() * 1.01;
  const ActionEnvironment env = MakeActionEnvironment(scene, robot);
  for (const ActionResult& result :
       {PickUp(env, "can", SideTableOnly(env), {}), DirectPickUp(env, "can", SideTableOnly(env), {})}) {
    EXPECT_EQ(result.status, ActionStatus::kNotLiftable) << result.reason;
    EXPECT_NE(result.reason.find("payload"), std::string::npos) << result.reason;
  }
  // Pushing it is still allowed: the push-grasp does not lift.
  EXPECT_TRUE(PushGrasp(env, "can", StableGoal(env), {}).Succeeded());
}

}  // namespace
}  // namespace pushgrasp::planner
