#include "planner/actions/go_to.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "planner/actions/hand_path.hpp"
#include "planner/actions/scene_environment.hpp"
#include "planner/io/robot_file.hpp"
#include "planner/io/scene_file.hpp"
#include "robot/trajectory_checks.hpp"

namespace pushgrasp::planner {
namespace {

const std::string kTestData = PUSHGRASP_TEST_DATA_DIR;

ActionEnvironment Environment(const std::string& path) {
  const Scene scene = LoadScene(path);
  return MakeActionEnvironment(scene, LoadRobot(scene.robot->description));
}

/// An arm configuration with the tool at the hand frame (origin, direction) at height z.
Eigen::VectorXd ConfigurationAt(const ActionEnvironment& env, const geometry::Vec2& origin, double direction,
                                double z) {
  const Eigen::Isometry3d X_WT = ToolPoseOfHand(HandFrame(origin, direction), z);
  const robot::IkResult ik = robot::SolveIk(env.arm().chain(), env.arm().base().inverse() * X_WT,
                                            env.HomeConfiguration(), env.options().ik);
  EXPECT_TRUE(ik.Succeeded()) << ik.reason;
  return ik.q;
}

std::vector<Eigen::VectorXd> Waypoints(const Action& action) {
  std::vector<Eigen::VectorXd> waypoints;
  for (const TimedConfiguration& c : action.trajectory) waypoints.push_back(c.q);
  return waypoints;
}

// The hand inside the shelf above the can, and in front of the shelf at the board's height.
const geometry::Vec2 kInside(0.1, -0.1);
const geometry::Vec2 kOutside(0.3, -0.45);

TEST(GoToTest, PathIntoTheShelfIsFreeUnderTheOracleAtEveryDenseStep) {
  ActionEnvironment env = Environment(kTestData + "/scenes/shelf.yaml");
  // Coarser dense steps (still below the thinnest body, the 3 cm board) keep the self-collision
  // oracle's run short.
  env.mutable_options().max_check_motion = 0.025;
  // The hand under the board: the straight joint motion up into the shelf passes through it.
  const Eigen::VectorXd q_out = ConfigurationAt(env, kInside, M_PI / 2, 0.8);
  const Eigen::VectorXd q_in = ConfigurationAt(env, kInside, M_PI / 2, 1.15);
  const ActionResult result = GoTo(env, q_out, q_in, {});
  ASSERT_TRUE(result.Succeeded()) << result.reason;
  const Action& action = *result.action;
  EXPECT_FALSE(GoToWorld(env, "", {}).Along({q_out, q_in}).Free()) << "the straight motion should need planning";
  EXPECT_GT(action.trajectory.size(), 2u);
  EXPECT_EQ(action.kind, ActionKind::kGoTo);
  EXPECT_TRUE((action.trajectory.front().q - q_out).norm() < 1e-12);
  EXPECT_TRUE((action.trajectory.back().q - q_in).norm() < 1e-12);

  // The oracle at the dense check steps: the static scene (the shelf), and self-collision.
  const robot::SelfCollision self(env.arm().model());
  robot::CollisionWorld world;
  for (const StaticBody& body : env.statics()) world.AddStatic(body.name, body.mesh);
  world.SetRobot(env.arm().LinkMeshes());
  world.Commit();
  const GoToWorld planning_world(env, "", {});
  const std::vector<Eigen::VectorXd> dense =
      robot::DenseConfigurations(env.arm(), Waypoints(action), planning_world.CheckMotion());
  ASSERT_GT(dense.size(), action.trajectory.size());
  for (std::size_t k = 0; k < dense.size(); ++k) {
    const std::vector<Eigen::Isometry3d> poses = env.arm().LinkPoses(dense[k]);
    ASSERT_FALSE(world.RobotPenetrationsBruteForce(poses).static_hit) << "dense configuration " << k;
    ASSERT_TRUE(self.CollidingPairsBruteForce(poses).empty()) << "dense configuration " << k;
  }
  const Verification verification = VerifyGoTo(env, action, {}, std::nullopt, {.brute_force = false});
  for (const std::string& problem : verification.problems) ADD_FAILURE() << problem;
}

TEST(GoToTest, AGoalInsideAWallIsRefusedNamingTheWall) {
  const ActionEnvironment env = Environment(kTestData + "/scenes/shelf.yaml");
  const Eigen::VectorXd q_out = ConfigurationAt(env, kOutside, M_PI / 2, 1.0);
  // The palm's centre in the left wall (x in [-0.44, -0.40]).
  const Eigen::VectorXd q_wall = ConfigurationAt(env, {-0.42, 0.0}, M_PI / 2, 1.1);
  const ActionResult result = GoTo(env, q_out, q_wall, {});
  EXPECT_EQ(result.status, ActionStatus::kCollidesWithAvoid) << result.reason;
  EXPECT_NE(result.reason.find("goal"), std::string::npos) << result.reason;
  EXPECT_NE(result.reason.find("left_wall"), std::string::npos) << result.reason;
  // And the straight motion there, as a trajectory, fails the re-check.
  Action straight;
  straight.kind = ActionKind::kGoTo;
  straight.trajectory = Timed(env, {q_out, q_wall});
  EXPECT_FALSE(VerifyGoTo(env, straight, {}).Ok());
}

TEST(GoToTest, AvoidVolAroundTheGoalRefusesIt) {
  const ActionEnvironment env = Environment(kTestData + "/scenes/shelf.yaml");
  const Eigen::VectorXd q_out = ConfigurationAt(env, kOutside, M_PI / 2, 1.0);
  const Eigen::VectorXd q_in = ConfigurationAt(env, kInside, M_PI / 2, 1.15);
  const regions::WorkspaceVolume avoid = regions::WorkspaceVolume::Prism(
      geometry::PolygonSet::Rectangle({0.0, -0.2}, {0.2, 0.0}), 1.1, 1.2);
  const ActionResult result = GoTo(env, q_out, q_in, avoid);
  EXPECT_EQ(result.status, ActionStatus::kCollidesWithAvoid) << result.reason;
  EXPECT_NE(result.reason.find("avoidVol"), std::string::npos) << result.reason;
}

TEST(GoToTest, HandInToolMatchesBothRolls) {
  const geometry::Pose2<frames::World, frames::Hand> X_WH = HandFrame({0.1, 0.2}, 0.7);
  for (HandRoll roll : {HandRoll::kToolXUp, HandRoll::kToolXDown}) {
    const Eigen::Isometry3d X_WT = ToolPoseOfHand(X_WH, 1.0, roll);
    const Eigen::Matrix3d R_WH = (X_WT * HandInTool(X_WT)).linear();
    // The hand frame: x lateral (R(theta) e_x), y the push direction, z up, whatever the roll.
    EXPECT_NEAR((R_WH.col(0) - Eigen::Vector3d(std::cos(X_WH.theta), std::sin(X_WH.theta), 0)).norm(), 0, 1e-12);
    EXPECT_NEAR((R_WH.col(1) - Eigen::Vector3d(std::cos(0.7), std::sin(0.7), 0)).norm(), 0, 1e-12);
    EXPECT_NEAR((R_WH.col(2) - Eigen::Vector3d::UnitZ()).norm(), 0, 1e-12);
  }
  EXPECT_THROW(HandInTool(Eigen::Isometry3d::Identity()), std::invalid_argument);
}

}  // namespace
}  // namespace pushgrasp::planner
