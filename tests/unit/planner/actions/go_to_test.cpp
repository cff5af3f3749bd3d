#include "planner/actions/go_to.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <optional>
#include <random>

#include "planner/actions/hand_path.hpp"
#include "planner/actions/push_grasp.hpp"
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

/// An arm configuration with the tool at the hand frame (origin, direction) at height z, IK
/// seeded by `seed` (default: the home configuration), then by random configurations until one
/// passes `accept` (if given).
Eigen::VectorXd ConfigurationAt(const ActionEnvironment& env, const geometry::Vec2& origin, double direction,
                                double z, const std::function<bool(const Eigen::VectorXd&)>& accept = {},
                                const Eigen::VectorXd* seed = nullptr) {
  const Eigen::Isometry3d X_BT = env.arm().base().inverse() * ToolPoseOfHand(HandFrame(origin, direction), z);
  const robot::KinematicChain& chain = env.arm().chain();
  std::mt19937_64 generator(7);
  Eigen::VectorXd start = seed ? *seed : env.HomeConfiguration();
  for (int attempt = 0; attempt < 20; ++attempt) {
    const robot::IkResult ik = robot::SolveIk(chain, X_BT, start, env.options().ik);
    if (ik.Succeeded() && (!accept || accept(ik.q))) return ik.q;
    for (int i = 0; i < chain.Dof(); ++i)
      start[i] = std::uniform_real_distribution<double>(chain.Lower()[i], chain.Upper()[i])(generator);
  }
  ADD_FAILURE() << "no acceptable IK solution at (" << origin.transpose() << ", " << z << ")";
  return env.HomeConfiguration();
}

std::vector<Eigen::VectorXd> Waypoints(const Action& action) {
  std::vector<Eigen::VectorXd> waypoints;
  for (const TimedConfiguration& c : action.trajectory) waypoints.push_back(c.q);
  return waypoints;
}

// The hand inside the shelf above the can, and in front of the shelf at the board's height.
const geometry::Vec2 kInside(0.1, -0.1);
const geometry::Vec2 kOutside(0.3, -0.45);

TEST(GoToActionTest, PathIntoTheShelfIsFreeUnderTheOracleAtEveryDenseStep) {
  ActionEnvironment env = Environment(kTestData + "/scenes/shelf.yaml");
  // Coarser dense steps (the thinnest body, the 3 cm board, still bounds them) keep the self-collision
  // oracle's run short.
  env.mutable_options().max_check_motion = 0.03;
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

TEST(GoToActionTest, AGoalInsideAWallIsRefusedNamingTheWall) {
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

TEST(GoToActionTest, AvoidVolAroundTheGoalRefusesIt) {
  const ActionEnvironment env = Environment(kTestData + "/scenes/shelf.yaml");
  const Eigen::VectorXd q_out = ConfigurationAt(env, kOutside, M_PI / 2, 1.0);
  const Eigen::VectorXd q_in = ConfigurationAt(env, kInside, M_PI / 2, 1.15);
  const regions::WorkspaceVolume avoid = regions::WorkspaceVolume::Prism(
      geometry::PolygonSet::Rectangle({0.0, -0.2}, {0.2, 0.0}), 1.1, 1.2);
  const ActionResult result = GoTo(env, q_out, q_in, avoid);
  EXPECT_EQ(result.status, ActionStatus::kCollidesWithAvoid) << result.reason;
  EXPECT_NE(result.reason.find("avoidVol"), std::string::npos) << result.reason;
}

TEST(GoToActionTest, TheCarriedObjectIsCheckedWhereTheArmAloneIsFree) {
  const ActionEnvironment env = Environment(kTestData + "/scenes/actions/can_two_tables.yaml");
  const double table = env.supports()[0].z;
  // The arm after a push-grasp's lift: the can hangs between the fingers, its base lift_height
  // above the table. An avoidVol box in front of the palm and below the fingers (hand frame x in
  // [-0.02, 0.02], y in [0.02, 0.05]; 3 to 12 mm above the lifted can's base, the fingers' lowest
  // point is 2 cm higher) meets the can but no link.
  const ActionResult grasp = PushGrasp(env, "can", StableGoal(env), {});
  ASSERT_TRUE(grasp.Succeeded()) << grasp.reason;
  const Action& grasped = *grasp.action;
  const Eigen::VectorXd q_lifted = grasped.trajectory.back().q;
  const geometry::Pose2<frames::World, frames::Hand> X_WH_end =
      grasped.push->hand_start * geometry::Pose2<frames::Hand, frames::Hand>{0, grasped.push->distance, 0};
  const double base = table + env.options().lift_height;
  const regions::WorkspaceVolume avoid = regions::WorkspaceVolume::Prism(
      geometry::PolygonSet::Rectangle({-0.02, 0.02}, {0.02, 0.05}).Transformed(X_WH_end.ToExact()), base + 0.003,
      base + 0.012);
  const ActionResult empty = GoTo(env, q_lifted, q_lifted, avoid);
  ASSERT_TRUE(empty.Succeeded()) << empty.reason;
  const ObjectState& can = env.Object("can");
  const CarriedObject carried{"can", env.PushGraspCaptureOf(can, grasped.push->aperture).InHandOuter()};
  const ActionResult carrying = GoTo(env, q_lifted, q_lifted, avoid, carried);
  EXPECT_EQ(carrying.status, ActionStatus::kCollidesWithAvoid) << carrying.reason;
  EXPECT_NE(carrying.reason.find("carrying 'can'"), std::string::npos) << carrying.reason;
  EXPECT_NE(carrying.reason.find("avoidVol"), std::string::npos) << carrying.reason;
  // The re-check agrees: the arm alone is clear of the box, with the can it is not.
  EXPECT_TRUE(VerifyGoTo(env, *empty.action, avoid).Ok());
  EXPECT_FALSE(VerifyGoTo(env, *empty.action, avoid, carried).Ok());
}

TEST(GoToActionTest, TheSrdfsDisabledPairsAreNotSelfCollisions) {
  // A configuration clear of the static scene where exactly one link pair collides: invalid for
  // GoTo and its re-check, until the robot description's SRDF disables that pair.
  ActionEnvironment env = Environment(kTestData + "/scenes/shelf.yaml");
  const robot::SelfCollision self(env.arm().model());
  const robot::KinematicChain& chain = env.arm().chain();
  std::mt19937_64 generator(3);
  std::optional<Eigen::VectorXd> q_self;
  std::optional<robot::SelfCollision::LinkPair> pair;
  for (int attempt = 0; attempt < 200000 && !q_self; ++attempt) {
    Eigen::VectorXd q(chain.Dof());
    for (int i = 0; i < chain.Dof(); ++i)
      q[i] = std::uniform_real_distribution<double>(chain.Lower()[i], chain.Upper()[i])(generator);
    const std::vector<robot::SelfCollision::LinkPair> pairs = self.CollidingPairs(env.arm().LinkPoses(q));
    if (pairs.size() != 1) continue;
    const std::string hits = GoToWorld(env, "", {}).WhatHits(q);
    if (hits.rfind("self-collision", 0) != 0 || hits.find(',') != std::string::npos) continue;
    q_self = q;
    pair = pairs.front();
  }
  ASSERT_TRUE(q_self) << "no configuration with exactly one self-colliding pair";
  Action stay;
  stay.kind = ActionKind::kGoTo;
  stay.trajectory = Timed(env, {*q_self, *q_self});
  EXPECT_FALSE(GoToWorld(env, "", {}).Valid(*q_self));
  EXPECT_FALSE(VerifyGoTo(env, stay, {}).Ok());

  env.SetDisabledCollisions({{self.LinkName(pair->first), self.LinkName(pair->second), "Never", 1}});
  EXPECT_TRUE(GoToWorld(env, "", {}).Valid(*q_self)) << GoToWorld(env, "", {}).WhatHits(*q_self);
  const Verification verification = VerifyGoTo(env, stay, {});
  for (const std::string& problem : verification.problems) ADD_FAILURE() << problem;
}

TEST(GoToActionTest, HandInToolMatchesBothRolls) {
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
