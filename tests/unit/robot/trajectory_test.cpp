// Trajectories of the shipped arm in an Embree world: dense checks catch a thin plate passed
// between two free waypoints, the swept volume holds every sampled point of the moving links,
// the check resolution follows the thinnest object, and GoTo plans around a wall.

#include <gtest/gtest.h>

#include <random>

#include "robot/arm.hpp"
#include "robot/motion_planner.hpp"
#include "robot/trajectory_checks.hpp"
#include "support/wam.hpp"

namespace pushgrasp::robot {
namespace {

Arm Wam() {
  RobotModel model = testing::LoadWam();
  KinematicChain chain(model, "wam_base", "bhand_grasp_frame");
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
  base.translation() = Eigen::Vector3d(0, 0, 0.6);  // the shoulder 60 cm above the floor
  return Arm(std::move(model), std::move(chain), base);
}

/// A box body in the world: [min, max].
geometry::TriangleMesh Box(const Eigen::Vector3d& min, const Eigen::Vector3d& max) {
  return geometry::BoxMesh((max - min) / 2).Transformed(Eigen::Isometry3d(Eigen::Translation3d((min + max) / 2)));
}

Eigen::VectorXd Q(std::initializer_list<double> values) {
  Eigen::VectorXd q(static_cast<Eigen::Index>(values.size()));
  int k = 0;
  for (const double v : values) q[k++] = v;
  return q;
}

TEST(TrajectoryTest, DenseConfigurationsMoveNoPointFurtherThanTheStep) {
  const Arm arm = Wam();
  const std::vector<Eigen::VectorXd> waypoints = {Q({0, 0.5, 0, 1.5, 0, 0.5, 0}), Q({1.5, 0.9, 0.3, 1.0, 0.2, -0.4, 1.0}),
                                                  Q({1.5, 0.9, 0.3, 1.0, 0.2, -0.4, 1.0})};
  const std::vector<Eigen::VectorXd> dense = DenseConfigurations(arm, waypoints, 0.01);
  EXPECT_EQ(dense.front(), waypoints[0]);
  EXPECT_EQ(dense.back(), waypoints[2]);
  for (std::size_t k = 1; k < dense.size(); ++k) EXPECT_LE(arm.MotionBound(dense[k - 1], dense[k]), 0.01 + 1e-12);
  // The bound holds for real points: the fingertips never move more than it says.
  const std::vector<Eigen::Isometry3d> a = arm.LinkPoses(dense[0]), b = arm.LinkPoses(dense[1]);
  for (std::size_t l = 0; l < a.size(); ++l) {
    for (const geometry::Vec3& v : arm.model().links[l].collision.vertices) {
      EXPECT_LE((a[l] * v - b[l] * v).norm(), arm.MotionBound(dense[0], dense[1]) + 1e-12);
    }
  }
}

TEST(TrajectoryTest, AThinPlateBetweenTwoFreeWaypointsIsFound) {
  const Arm arm = Wam();
  CollisionWorld world;
  // A 5 mm plate standing in front of the robot; the hand sweeps through it from left to right.
  const int plate = world.AddObjectMesh("plate", Box({0.45, -0.005, 0.0}, {0.95, 0.005, 1.2}));
  world.SetRobot(arm.LinkMeshes());
  world.Commit();
  const Eigen::VectorXd left = Q({-0.7, 1.2, 0, 1.2, 0, 0.3, 0}), right = Q({0.7, 1.2, 0, 1.2, 0, 0.3, 0});
  ASSERT_TRUE(world.RobotIsFree(arm.LinkPoses(left)));
  ASSERT_TRUE(world.RobotIsFree(arm.LinkPoses(right)));
  const double step = ThinnestBody(world);
  EXPECT_NEAR(step, 0.01, 1e-12);
  const CollisionWorld::Penetrations hit = TrajectoryPenetrations(arm, world, {left, right}, step);
  EXPECT_EQ(hit.objects, std::vector<int>{plate});
  // Checking the waypoints alone misses it.
  EXPECT_TRUE(TrajectoryPenetrations(arm, world, {left, right}, 100.0).Free());
  EXPECT_GT(CheckInterval(arm, step), 0);
  EXPECT_LT(CheckInterval(arm, step), 0.01);  // at the WAM's speeds, checks are under 10 ms apart
}

TEST(TrajectoryTest, SweptVolumeHoldsEveryPointOfTheMovingLinks) {
  const Arm arm = Wam();
  const std::vector<Eigen::VectorXd> waypoints = {Q({-0.6, 1.0, 0.2, 1.4, 0.1, 0.4, 0}), Q({0.6, 0.7, -0.2, 1.7, -0.3, 0.6, 1.0})};
  const double step = 0.02;
  std::vector<double> bands;
  for (int k = 0; k <= 30; ++k) bands.push_back(-0.2 + 0.05 * k);
  const std::vector<VolumeSlab> slabs = SweptVolumeOuter(arm, waypoints, step, bands);
  ASSERT_FALSE(slabs.empty());
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> unit(0, 1);
  int checked = 0, outside = 0;
  for (int sample = 0; sample < 400; ++sample) {
    const double t = unit(rng);
    const std::vector<Eigen::Isometry3d> poses = arm.LinkPoses(waypoints[0] + t * (waypoints[1] - waypoints[0]));
    for (std::size_t l = 0; l < poses.size(); ++l) {
      const geometry::TriangleMesh& mesh = arm.model().links[l].collision;
      if (mesh.triangles.empty()) continue;
      // A random point on a random triangle, and a vertex.
      const auto& tri = mesh.triangles[static_cast<std::size_t>(rng() % mesh.triangles.size())];
      double u = unit(rng), v = unit(rng);
      if (u + v > 1) u = 1 - u, v = 1 - v;
      const geometry::Vec3 local = mesh.vertices[tri[0]] + u * (mesh.vertices[tri[1]] - mesh.vertices[tri[0]]) +
                                   v * (mesh.vertices[tri[2]] - mesh.vertices[tri[0]]);
      for (const geometry::Vec3& p : {geometry::Vec3(poses[l] * local), geometry::Vec3(poses[l] * mesh.vertices[tri[1]])}) {
        for (const VolumeSlab& slab : slabs) {
          if (p.z() < slab.z0 || p.z() > slab.z1) continue;
          ++checked;
          outside += !slab.area.ContainsPoint(p.head<2>());
        }
      }
    }
  }
  EXPECT_GT(checked, 5000);
  EXPECT_EQ(outside, 0);
}

TEST(TrajectoryTest, GoToPlansTheArmAroundAWall) {
  const Arm arm = Wam();
  CollisionWorld world;
  // A wall 1 m tall between the hand's start (to the right) and its goal (to the left).
  world.AddStatic("wall", Box({0.35, -0.02, 0.0}, {1.2, 0.02, 1.0}));
  world.SetRobot(arm.LinkMeshes());
  world.Commit();
  GoToRequest request;
  request.start = Q({-0.8, 1.3, 0, 1.0, 0, 0.5, 0});
  request.goal = Q({0.8, 1.3, 0, 1.0, 0, 0.5, 0});
  request.lower = arm.chain().Lower();
  request.upper = arm.chain().Upper();
  request.valid = [&](const Eigen::VectorXd& q) { return world.RobotIsFree(arm.LinkPoses(q)); };
  ASSERT_TRUE(request.valid(request.start));
  ASSERT_TRUE(request.valid(request.goal));
  const double max_motion = 0.01;
  GoToOptions options;
  options.resolution = CheckResolution(arm.Levers(), max_motion);
  ASSERT_FALSE(MotionIsValid(request.start, request.goal, request.valid, options.resolution));
  const GoToResult result = PlanGoTo(request, options);
  ASSERT_TRUE(result.Succeeded()) << result.reason;
  EXPECT_EQ(result.path.front(), request.start);
  EXPECT_EQ(result.path.back(), request.goal);
  // Checked at least as densely by the trajectory check: nothing is touched on the way.
  EXPECT_TRUE(TrajectoryPenetrations(arm, world, result.path, max_motion).Free());
  const GoToResult again = PlanGoTo(request, options);
  EXPECT_EQ(again.path, result.path);  // deterministic for a fixed seed
}

}  // namespace
}  // namespace pushgrasp::robot
