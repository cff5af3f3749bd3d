// The shipped robot: it loads (every mesh through assimp, one missing visual mesh warned
// about), its forward kinematics are the WAM's published DH kinematics, its hand agrees with the
// hand description, and a push is a straight Cartesian hand path.

#include <gtest/gtest.h>

#include <random>

#include "robot/inverse_kinematics.hpp"
#include "robot/kinematics.hpp"
#include "support/wam.hpp"

namespace pushgrasp::robot {
namespace {

using testing::LoadWam;

void ExpectPoseNear(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b, double tolerance) {
  EXPECT_LE((a.matrix() - b.matrix()).cwiseAbs().maxCoeff(), tolerance) << a.matrix() << "\nvs\n" << b.matrix();
}

TEST(WamTest, LoadsWithClosedMeshesAndOneVisualWarning) {
  const LoadedRobot loaded = LoadUrdf(testing::WamFolder() / "wam7.urdf", {{{"wam_description", testing::WamFolder()}}, {}});
  EXPECT_EQ(loaded.model.links.size(), 16u);
  EXPECT_EQ(loaded.model.joints.size(), 15u);
  ASSERT_EQ(loaded.warnings.size(), 1u);
  EXPECT_NE(loaded.warnings[0].find("wam_link3_fine.dae"), std::string::npos);
  int with_geometry = 0;
  for (const Link& link : loaded.model.links) {
    if (link.collision.triangles.empty()) continue;
    ++with_geometry;
    EXPECT_TRUE(link.collision.IsClosed()) << link.name;
    EXPECT_GT(link.collision.SignedVolume(), 0) << link.name;
  }
  EXPECT_EQ(with_geometry, 12);
  ASSERT_NE(loaded.model.FindJoint("bhand_spread2"), nullptr);
  EXPECT_EQ(loaded.model.FindJoint("bhand_spread2")->mimic->joint, "bhand_spread");
}

TEST(WamTest, ForwardKinematicsIsTheDhProduct) {
  const KinematicChain chain(LoadWam(), "wam_base", "wam_tool");
  ASSERT_EQ(chain.Dof(), 7);
  // The flange at q = 0: straight up, 0.55 + 0.3 + 0.06 m above the shoulder.
  Eigen::Isometry3d up = Eigen::Isometry3d::Identity();
  up.translation() = Eigen::Vector3d(0, 0, 0.91);
  ExpectPoseNear(chain.ToolPose(Eigen::VectorXd::Zero(7)), up, 1e-12);
  // One configuration written out (computed independently from the DH table).
  Eigen::VectorXd q(7);
  q << 0.3, -0.5, 0.7, 1.2, -0.4, 0.8, 0.2;
  Eigen::Matrix4d expected;
  expected << 0.301660714840190, -0.546622481949910, 0.781155986566720, -0.135035962449395,  //
      -0.242363086951466, 0.748444244878943, 0.617325964455526, 0.188671198957621,             //
      -0.922095953361396, -0.375546368021992, 0.093295113805756, 0.733526137050879,            //
      0, 0, 0, 1;
  EXPECT_LE((chain.ToolPose(q).matrix() - expected).cwiseAbs().maxCoeff(), 1e-12);
  // And the DH product at configurations across the limits.
  std::mt19937_64 rng(3);
  for (int k = 0; k < 20; ++k) {
    for (int j = 0; j < 7; ++j) q[j] = std::uniform_real_distribution<double>(chain.Lower()[j], chain.Upper()[j])(rng);
    ExpectPoseNear(chain.ToolPose(q), testing::WamDhPose(q), 1e-12);
  }
}

TEST(WamTest, JointLimitsAreTheWams) {
  const KinematicChain chain(LoadWam(), "wam_base", "bhand_grasp_frame");
  Eigen::VectorXd lower(7), upper(7);
  lower << -2.6, -2.0, -2.8, -0.9, -4.76, -1.6, -3.0;
  upper << 2.6, 2.0, 2.8, 3.1, 1.24, 1.6, 3.0;
  EXPECT_EQ(chain.Lower(), lower);
  EXPECT_EQ(chain.Upper(), upper);
  EXPECT_TRUE((chain.MaxVelocity().array() > 0).all());
}

TEST(WamTest, FingersAreTheHandFilesCapsules) {
  // data/hands/barrett.yaml: finger_radius 0.012, finger_length 0.09 (palm line to fingertip).
  const RobotModel model = LoadWam();
  const Eigen::AlignedBox3d finger = model.FindLink("bhand_finger3")->collision.Bounds();
  const Eigen::Vector3d size = finger.sizes();
  EXPECT_NEAR(std::min(size.x(), size.y()), 2 * 0.012, 0.002);  // the circumscribed polygon is a bit wider
  EXPECT_NEAR(size.z(), 0.09, 0.002);
}

TEST(WamTest, APushIsAStraightHandPathWithoutJumps) {
  const KinematicChain chain(LoadWam(), "wam_base", "bhand_grasp_frame");
  Eigen::VectorXd q(7);
  q << 0.2, 0.9, 0.1, 1.6, 0.1, 0.6, 0.0;
  // Push 20 cm along the palm normal (the grasp frame's z).
  const Eigen::Vector3d direction = chain.ToolPose(q).linear().col(2);
  const CartesianPath path = StraightLinePath(chain, q, direction, 0.2);
  ASSERT_TRUE(path.Succeeded()) << path.reason;
  EXPECT_EQ(path.waypoints.size(), 41u);
  EXPECT_LE(path.max_deviation, 1e-3);
  EXPECT_LE(path.max_turn, 1e-3);
  const Eigen::Isometry3d start = chain.ToolPose(q), end = chain.ToolPose(path.waypoints.back());
  EXPECT_NEAR((end.translation() - start.translation() - 0.2 * direction).norm(), 0, 1e-4);
  for (std::size_t k = 1; k < path.waypoints.size(); ++k) {
    EXPECT_LE((path.waypoints[k] - path.waypoints[k - 1]).cwiseAbs().maxCoeff(), 0.1);
    EXPECT_TRUE(chain.WithinLimits(path.waypoints[k]));
  }
}

TEST(WamTest, AnUnreachablePushFailsAndSaysWhere) {
  const KinematicChain chain(LoadWam(), "wam_base", "bhand_grasp_frame");
  const Eigen::VectorXd q = Eigen::VectorXd::Zero(7);
  // Straight up from the fully stretched arm: nothing is left to reach with.
  const CartesianPath path = StraightLinePath(chain, q, Eigen::Vector3d::UnitZ(), 0.1);
  EXPECT_FALSE(path.Succeeded());
  EXPECT_NE(path.reason.find("waypoint 1 of 20"), std::string::npos) << path.reason;
  EXPECT_EQ(path.waypoints.size(), 1u);
  // The nearest IK solution folds the elbow: a jump, not a straight push.
  EXPECT_EQ(path.status, CartesianPathStatus::kJointJump) << path.reason;
  EXPECT_EQ(ToString(path.status), "joint jump");
  EXPECT_NE(path.reason.find("would move"), std::string::npos) << path.reason;
}

TEST(WamTest, APushThatJumpsLeavesTheSegmentOrFindsNoIkSaysWhichAndByHowMuch) {
  const KinematicChain chain(LoadWam(), "wam_base", "bhand_grasp_frame");
  Eigen::VectorXd q(7);
  q << 0.2, 0.9, 0.1, 1.6, 0.1, 0.6, 0.0;
  const Eigen::Vector3d direction = chain.ToolPose(q).linear().col(2);
  CartesianPathOptions jumpy;
  jumpy.max_joint_step = 1e-6;  // every 5 mm step moves some joint by more
  const CartesianPath jump = StraightLinePath(chain, q, direction, 0.2, jumpy);
  EXPECT_EQ(jump.status, CartesianPathStatus::kJointJump) << jump.reason;
  EXPECT_NE(jump.reason.find("waypoint 1 of 40"), std::string::npos) << jump.reason;
  EXPECT_NE(jump.reason.find("(at most 1e-06)"), std::string::npos) << jump.reason;
  EXPECT_EQ(jump.waypoints.size(), 1u);
  CartesianPathOptions strict;
  strict.tolerance = 1e-7;  // tighter than the IK's own tolerances
  const CartesianPath left = StraightLinePath(chain, q, direction, 0.2, strict);
  EXPECT_EQ(left.status, CartesianPathStatus::kLeftTheSegment) << left.reason;
  EXPECT_NE(left.reason.find("the hand leaves the segment"), std::string::npos) << left.reason;
  EXPECT_NE(left.reason.find("tolerance 0.0001 mm"), std::string::npos) << left.reason;
  CartesianPathOptions starved;
  starved.ik.position_tolerance = 1e-12;  // out of reach of one iteration from the previous waypoint
  starved.ik.max_iterations = 1;
  const CartesianPath no_ik = StraightLinePath(chain, q, direction, 0.2, starved);
  EXPECT_EQ(no_ik.status, CartesianPathStatus::kNoIk) << no_ik.reason;
  EXPECT_EQ(ToString(no_ik.status), "no IK");
  EXPECT_NE(no_ik.reason.find("waypoint 1 of 40"), std::string::npos) << no_ik.reason;
  EXPECT_NE(no_ik.reason.find("after 1 attempts (1 iterations)"), std::string::npos) << no_ik.reason;
}

TEST(WamTest, IkOfAnUnreachablePoseFailsWithTheClosestItGot) {
  const KinematicChain chain(LoadWam(), "wam_base", "bhand_grasp_frame");
  Eigen::Isometry3d target = Eigen::Isometry3d::Identity();
  target.translation() = Eigen::Vector3d(3, 0, 0);  // the arm reaches about 1 m
  IkOptions options;
  options.restarts = 2;
  const IkResult ik = SolveIk(chain, target, Eigen::VectorXd::Zero(7), options);
  EXPECT_EQ(ik.status, IkStatus::kNotConverged);
  EXPECT_EQ(ToString(ik.status), "not converged");
  EXPECT_EQ(ik.attempts, 3);
  EXPECT_GT(ik.position_error, 1.0);
  EXPECT_NE(ik.reason.find("after 3 attempts"), std::string::npos) << ik.reason;
  EXPECT_NE(ik.reason.find("the closest is"), std::string::npos) << ik.reason;
  EXPECT_TRUE(chain.WithinLimits(ik.q));
}

}  // namespace
}  // namespace pushgrasp::robot
