// A scene in the robot's collision world: the support and the objects (at their estimates, or
// swept over their uncertainty) as the world decides them agree with the brute-force oracle, and
// the swept prisms hold the ones at the estimates.

#include "planner/collision_scene.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "geometry/mesh.hpp"
#include "regions/workspace_volume.hpp"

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
    EXPECT_EQ(world.static_names, std::vector<std::string>{"table"});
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

const std::filesystem::path kTestData = PUSHGRASP_TEST_DATA_DIR;

/// Replaces the world's robot by one link, the box of full sizes `size`, and commits; returns
/// what it penetrates centred at `p_W`.
robot::CollisionWorld::Penetrations BoxAt(robot::CollisionWorld& world, const Eigen::Vector3d& size,
                                          const Eigen::Vector3d& p_W) {
  world.SetRobot({geometry::BoxMesh(size / 2)});
  world.Commit();
  Eigen::Isometry3d X_WL = Eigen::Isometry3d::Identity();
  X_WL.translation() = p_W;
  return world.RobotPenetrations({&X_WL, 1});
}

TEST(CollisionSceneTest, TheShelfsWallsBackAndCeilingAreStaticBodies) {
  const Scene scene = LoadScene((kTestData / "scenes/shelf.yaml").string());
  const LoadedRobot loaded = LoadRobot(scene.robot->description);
  const robot::Arm arm(loaded.model, loaded.chain, scene.robot->base);
  CollisionScene world = BuildCollisionScene(scene, arm, ObjectPlacement::kAtEstimate);
  ASSERT_EQ(world.world.NumStatics(), 5);
  EXPECT_EQ(world.static_names, (std::vector<std::string>{"board", "left_wall", "right_wall", "back", "ceiling"}));
  for (int id = 0; id < world.world.NumStatics(); ++id) {
    EXPECT_EQ(world.world.StaticName(id), world.static_names[static_cast<std::size_t>(id)]);
  }
  const Eigen::Vector3d small(0.01, 0.01, 0.01);
  // A small box inside each wall, the back and the ceiling penetrates; one in the shelf's free
  // space (above the can, below the ceiling) does not.
  for (const SceneObstacle& obstacle : scene.obstacles) {
    const robot::CollisionWorld::Penetrations hit = BoxAt(world.world, small, obstacle.box->X_WB.translation());
    EXPECT_TRUE(hit.static_hit) << obstacle.name;
    EXPECT_TRUE(hit.objects.empty()) << obstacle.name;
  }
  EXPECT_TRUE(BoxAt(world.world, small, {0.0, -0.08, 1.2}).Free());
  // Into the board's slab.
  EXPECT_TRUE(BoxAt(world.world, small, {0.0, 0.1, 0.89}).static_hit);
  // The can, on the board.
  const robot::CollisionWorld::Penetrations can = BoxAt(world.world, small, {0.0, -0.08, 0.95});
  EXPECT_FALSE(can.static_hit);
  EXPECT_EQ(can.objects, std::vector<int>{0});
}

TEST(CollisionSceneTest, ObjectsStandOnTheirOwnSupports) {
  const Scene scene = LoadScene((kTestData / "scenes/two_tables.yaml").string());
  const LoadedRobot loaded = LoadRobot(scene.robot->description);
  const robot::Arm arm(loaded.model, loaded.chain, scene.robot->base);
  const CollisionScene world = BuildCollisionScene(scene, arm, ObjectPlacement::kAtEstimate);
  EXPECT_EQ(world.static_names, (std::vector<std::string>{"table", "side_table"}));
  for (int id = 0; id < world.world.NumObjects(); ++id) {
    const SceneObject& object = scene.objects[static_cast<std::size_t>(id)];
    const Eigen::AlignedBox3d bounds = world.world.ObjectMesh(id).Bounds();
    EXPECT_NEAR(bounds.min().z(), scene.SupportOf(object).height, 1e-12) << object.name;
    EXPECT_NEAR(bounds.max().z(), scene.SupportOf(object).height + object.shape.height(), 1e-12) << object.name;
  }
}

TEST(CollisionSceneTest, AVolumeBecomesOnePrismPerHeightBand) {
  const geometry::PolygonSet square = geometry::PolygonSet::FromRing({{0, 0}, {0.2, 0}, {0.2, 0.2}, {0, 0.2}});
  const geometry::PolygonSet wide = geometry::PolygonSet::FromRing({{0.1, 0}, {0.5, 0}, {0.5, 0.2}, {0.1, 0.2}});
  const regions::WorkspaceVolume volume = regions::WorkspaceVolume::Prism(square, 0.75, 0.9).Union(
      regions::WorkspaceVolume::Prism(wide, 0.85, 1.0));
  const LoadedRobot loaded = LoadRobot((kData / "robots/wam.yaml").string());
  const robot::Arm arm(loaded.model, loaded.chain, Eigen::Isometry3d::Identity());
  CollisionScene world = BuildVolumeCollisionScene(volume, "avoid", arm);
  ASSERT_EQ(world.world.NumObjects(), static_cast<int>(volume.bands().size()));
  EXPECT_EQ(world.world.NumStatics(), 0);
  EXPECT_EQ(world.object_names[0], "avoid band 0");
  for (std::size_t k = 0; k < volume.bands().size(); ++k) {
    const regions::HeightBand& band = volume.bands()[k];
    const Eigen::AlignedBox3d bounds = world.world.ObjectMesh(static_cast<int>(k)).Bounds();
    EXPECT_EQ(bounds.min().z(), band.z0);
    EXPECT_EQ(bounds.max().z(), band.z1);
    EXPECT_NEAR(bounds.volume(), (band.z1 - band.z0) * band.area.Bounds().Size().prod(), 1e-12);
  }
  const Eigen::Vector3d small(0.01, 0.01, 0.01);
  // Inside the square below the wide band's bottom; inside the wide band beyond the square; and
  // above the square's top where only the wide band is.
  EXPECT_FALSE(BoxAt(world.world, small, {0.05, 0.1, 0.8}).Free());
  EXPECT_FALSE(BoxAt(world.world, small, {0.4, 0.1, 0.95}).Free());
  EXPECT_TRUE(BoxAt(world.world, small, {0.4, 0.1, 0.8}).Free());
  EXPECT_TRUE(BoxAt(world.world, small, {0.05, 0.1, 0.95}).Free());
  // An empty volume: no objects, everything free.
  CollisionScene empty = BuildVolumeCollisionScene(regions::WorkspaceVolume(), "none", arm);
  EXPECT_EQ(empty.world.NumObjects(), 0);
  EXPECT_TRUE(BoxAt(empty.world, small, {0.05, 0.1, 0.8}).Free());
}

}  // namespace
}  // namespace pushgrasp::planner
