// A scene in the robot's collision world: the support and the objects (at their estimates, or
// swept over their uncertainty) as the world decides them agree with the brute-force oracle, and
// the swept prisms hold the ones at the estimates.

#include "planner/collision_scene.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <random>

#include "planner/io/robot_file.hpp"
#include "planner/io/scene_file.hpp"

namespace pushgrasp::planner {
namespace {

const std::filesystem::path kData = PUSHGRASP_SOURCE_DATA_DIR;

TEST(CollisionSceneTest, TheDefaultSceneAgreesWithTheOracleAtRandomConfigurations) {
  const Scene scene = LoadScene((kData / "scenes/tabletop.yaml").string());
  const LoadedRobot loaded = LoadRobot(scene.robot->description);
  const robot::Arm arm(loaded.model, loaded.chain, scene.robot->base);
  for (const ObjectPlacement placement : {ObjectPlacement::kAtEstimate, ObjectPlacement::kOverUncertainty}) {
    const CollisionScene world = BuildCollisionScene(scene, arm, placement);
    EXPECT_EQ(world.world.NumStatics(), 1);
    EXPECT_EQ(world.world.NumObjects(), static_cast<int>(scene.objects.size()));
    std::mt19937_64 rng(5);
    int touching = 0;
    for (int k = 0; k < 30; ++k) {
      Eigen::VectorXd q(7);
      for (int j = 0; j < 7; ++j) {
        q[j] = std::uniform_real_distribution<double>(arm.chain().Lower()[j], arm.chain().Upper()[j])(rng);
      }
      // Leaning over the table, reaching down.
      q[0] = std::uniform_real_distribution<double>(-0.8, 0.8)(rng);
      q[1] = std::uniform_real_distribution<double>(0.8, 1.8)(rng);
      q[3] = std::uniform_real_distribution<double>(0.5, 2.2)(rng);
      const std::vector<Eigen::Isometry3d> poses = arm.LinkPoses(q);
      const robot::CollisionWorld::Penetrations hit = world.world.RobotPenetrations(poses);
      EXPECT_EQ(hit, world.world.RobotPenetrationsBruteForce(poses)) << "configuration " << k;
      touching += !hit.Free();
    }
    EXPECT_GT(touching, 5);  // the configurations reach the table and its objects
  }
}

TEST(CollisionSceneTest, ObjectsSweptOverTheirUncertaintyHoldThemAtTheirEstimates) {
  const Scene scene = LoadScene((kData / "scenes/tabletop.yaml").string());
  const LoadedRobot loaded = LoadRobot(scene.robot->description);
  const robot::Arm arm(loaded.model, loaded.chain, scene.robot->base);
  const CollisionScene at = BuildCollisionScene(scene, arm, ObjectPlacement::kAtEstimate);
  const CollisionScene over = BuildCollisionScene(scene, arm, ObjectPlacement::kOverUncertainty);
  for (int i = 0; i < at.world.NumObjects(); ++i) {
    const Eigen::AlignedBox3d a = at.world.ObjectMesh(i).Bounds(), b = over.world.ObjectMesh(i).Bounds();
    EXPECT_TRUE(b.contains(a)) << at.object_names[static_cast<std::size_t>(i)];
    EXPECT_GT(b.volume(), a.volume()) << at.object_names[static_cast<std::size_t>(i)];
  }
}

}  // namespace
}  // namespace pushgrasp::planner
