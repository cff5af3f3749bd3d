// CollisionWorld on hand-made cases with known answers, each also checked against the brute-force
// oracle: disjoint, touching face to face, at an edge and at a vertex, containment both ways,
// shelf walls, ignored objects, Embree against linear scans, threads, input checks. (The exact
// narrow phase it decides with is tested in tests/unit/geometry.)

#include "robot/collision_world.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <random>
#include <stdexcept>
#include <thread>
#include <vector>

#include "geometry/mesh_queries.hpp"
#include "support/meshes.hpp"

namespace pushgrasp::robot {
namespace {

using geometry::BoxMesh;
using geometry::ComponentRepresentatives;
using geometry::Prism;
using geometry::PrismMesh;
using geometry::Ring2d;
using geometry::Vec3;
using Eigen::Isometry3d;
using Eigen::Vector2d;
using testing::AxisBox;

Isometry3d Translation(double x, double y, double z) {
  Isometry3d X = Isometry3d::Identity();
  X.translation() = Vec3(x, y, z);
  return X;
}

/// A rotation by a multiple of 90 degrees about z (exact entries), then a translation.
Isometry3d QuarterTurnsAboutZ(int quarter_turns, const Vec3& t) {
  Isometry3d X = Isometry3d::Identity();
  const int q = ((quarter_turns % 4) + 4) % 4;
  const double c = q == 0 ? 1 : (q == 2 ? -1 : 0), s = q == 1 ? 1 : (q == 3 ? -1 : 0);
  X.linear() << c, -s, 0, s, c, 0, 0, 0, 1;
  X.translation() = t;
  return X;
}

Isometry3d RandomRotation(std::mt19937_64& rng, const Vec3& t) {
  std::normal_distribution<double> n;
  Isometry3d X = Isometry3d::Identity();
  X.linear() = Eigen::Quaterniond(n(rng), n(rng), n(rng), n(rng)).normalized().toRotationMatrix();
  X.translation() = t;
  return X;
}

Prism RectanglePrism(double x0, double y0, double x1, double y1, double z0, double z1) {
  return Prism({{Ring2d{{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}, {}}}, z0, z1);
}

// ---------------------------------------------------------------------------------------------
// CollisionWorld.

/// A table top, two objects and a shelf (bottom, two side walls, back, ceiling), all dyadic.
struct Scene {
  CollisionWorld world;
  int table = -1, wall_left = -1, ceiling = -1, can = -1, box = -1;

  explicit Scene(CollisionWorld::Options options = {}) : world(options) {
    table = world.AddStatic("table", AxisBox(Vec3(-1, -1, 0.5), Vec3(1, 1, 0.75)));
    world.AddStatic("shelf_bottom", AxisBox(Vec3(2, -0.5, 0.75), Vec3(2.5, 0.5, 0.8125)));
    wall_left = world.AddStatic("shelf_left", AxisBox(Vec3(2, 0.5, 0.75), Vec3(2.5, 0.5625, 1.5)));
    world.AddStatic("shelf_right", AxisBox(Vec3(2, -0.5625, 0.75), Vec3(2.5, -0.5, 1.5)));
    world.AddStatic("shelf_back", AxisBox(Vec3(2.5, -0.5625, 0.75), Vec3(2.5625, 0.5625, 1.5)));
    ceiling = world.AddStatic("shelf_ceiling", AxisBox(Vec3(2, -0.5625, 1.5), Vec3(2.5625, 0.5625, 1.5625)));
    // An octagonal "can" and a box on the table.
    Ring2d octagon;
    for (const auto& [x, y] : std::vector<std::pair<double, double>>{
             {0.125, 0}, {0.1875, 0.0625}, {0.1875, 0.125}, {0.125, 0.1875}, {0, 0.1875}, {-0.0625, 0.125},
             {-0.0625, 0.0625}, {0, 0}}) {
      octagon.emplace_back(x, y);
    }
    can = world.AddObject("can", Prism({{octagon, {}}}, 0.75, 1.0));
    box = world.AddObject("box", RectanglePrism(0.5, 0.5, 0.75, 0.625, 0.75, 1.0));
  }

  /// Robot: one link, a box of half extents h.
  void SetBoxRobot(const Vec3& h) {
    world.SetRobot({BoxMesh(h)});
    world.Commit();
  }

  CollisionWorld::Penetrations Query(const Isometry3d& X) const {
    const std::vector<Isometry3d> poses{X};
    const CollisionWorld::Penetrations fast = world.RobotPenetrations(poses);
    EXPECT_EQ(fast, world.RobotPenetrationsBruteForce(poses)) << "world and oracle disagree";
    EXPECT_EQ(world.RobotIsFree(poses), fast.Free());
    return fast;
  }
};

using Hits = std::vector<int>;

TEST(CollisionWorld, DisjointRobotPenetratesNothing) {
  Scene scene;
  scene.SetBoxRobot(Vec3(0.0625, 0.0625, 0.0625));
  const auto hit = scene.Query(Translation(0, -0.5, 1.25));
  EXPECT_FALSE(hit.static_hit);
  EXPECT_TRUE(hit.objects.empty());
  EXPECT_TRUE(hit.Free());
}

TEST(CollisionWorld, TouchingFaceToFaceCountsAsPenetration) {
  Scene scene;
  scene.SetBoxRobot(Vec3(0.0625, 0.0625, 0.0625));
  // Resting on the box object's top face (z = 1.0): touches it, and nothing else.
  auto hit = scene.Query(Translation(0.625, 0.5625, 1.0625));
  EXPECT_FALSE(hit.static_hit);
  EXPECT_EQ(hit.objects, Hits{scene.box});
  // One ulp higher: free.
  hit = scene.Query(Translation(0.625, 0.5625, std::nextafter(1.0625, 2.0)));
  EXPECT_TRUE(hit.Free());
  // Resting on the table beside the objects: a static hit only.
  hit = scene.Query(Translation(-0.5, -0.5, 0.8125));
  EXPECT_TRUE(hit.static_hit);
  EXPECT_TRUE(hit.objects.empty());
  // Against the can's side face x = 0.1875, the link turned a quarter turn (exact entries).
  hit = scene.Query(QuarterTurnsAboutZ(1, Vec3(0.25, 0.0625, 0.875)));
  EXPECT_EQ(hit.objects, Hits{scene.can});
  EXPECT_FALSE(hit.static_hit);
}

TEST(CollisionWorld, TouchingAtAnEdgeOrAVertexCountsAsPenetration) {
  Scene scene;
  scene.SetBoxRobot(Vec3(0.0625, 0.0625, 0.0625));
  // The box object spans x [0.5, 0.75], y [0.5, 0.625], z [0.75, 1]. Edge to edge along y:
  auto hit = scene.Query(Translation(0.8125, 0.5625, 1.0625));
  EXPECT_EQ(hit.objects, Hits{scene.box});
  // Vertex to vertex at (0.75, 0.625, 1):
  hit = scene.Query(Translation(0.8125, 0.6875, 1.0625));
  EXPECT_EQ(hit.objects, Hits{scene.box});
  // A rotated link whose lowest vertex (a corner) touches the can's top face (z = 1) from above.
  Isometry3d X = Isometry3d::Identity();
  X.linear() = (Eigen::AngleAxisd(0.3, Vec3::UnitX()) * Eigen::AngleAxisd(0.4, Vec3::UnitY())).toRotationMatrix();
  const TriangleMesh link = BoxMesh(Vec3(0.0625, 0.0625, 0.0625));
  double lowest = 1e9;
  for (const Vec3& p : link.Transformed(X).vertices) lowest = std::min(lowest, p.z());
  X.translation() = Vec3(0.0625, 0.0625, 1.0 - lowest);
  hit = scene.Query(X);  // the oracle decides; the corner lies on the plane z = 1 up to rounding
  const auto above = scene.Query(Translation(0, 0, 1e-6) * X);
  EXPECT_TRUE(above.Free());
}

TEST(CollisionWorld, LinkDeepInsideAnObjectPenetratesIt) {
  Scene scene;
  scene.SetBoxRobot(Vec3(0.015625, 0.015625, 0.015625));
  const auto hit = scene.Query(Translation(0.0625, 0.09375, 0.875));  // inside the can, no faces meet
  EXPECT_EQ(hit.objects, Hits{scene.can});
  EXPECT_FALSE(hit.static_hit);
}

TEST(CollisionWorld, ObjectDeepInsideALinkPenetratesIt) {
  Scene scene;
  // z in [0.6875, 1.1875] around the box object's [0.75, 1], x and y well around it: no face of
  // the link meets the object (the link dips into the table top, a static hit).
  scene.SetBoxRobot(Vec3(0.25, 0.25, 0.25));
  const auto hit = scene.Query(Translation(0.625, 0.5625, 0.9375));
  EXPECT_EQ(hit.objects, Hits{scene.box});
  EXPECT_TRUE(hit.static_hit);
}

TEST(CollisionWorld, ContainmentIsExactWhenTheParityRayPassesThroughFootprintVertices) {
  // A hexagon with vertices at y = 0, 2 on both sides and a bottom vertex at y = -1, in units of
  // 1/16 m, floating in the air. Tiny links whose first vertex (the component representative)
  // lies level with those vertices: the +x parity ray of the prism test runs through them.
  const double u = 0.0625;
  Ring2d hexagon;
  for (const auto& [x, y] : std::vector<std::pair<double, double>>{{0, 0}, {2, -1}, {4, 0}, {4, 2}, {2, 3}, {0, 2}}) {
    hexagon.emplace_back(x * u, y * u);
  }
  const Prism prism({{hexagon, {}}}, 1.0, 1.25);
  for (const int threshold : {0, 1 << 30}) {
    CollisionWorld world(CollisionWorld::Options{threshold});
    const int as_prism = world.AddObject("prism", prism);
    const int as_mesh = world.AddObjectMesh("mesh", PrismMesh(prism));
    const double h = 1.0 / 512;
    const TriangleMesh link = BoxMesh(Vec3(h, h, h));
    ASSERT_EQ(ComponentRepresentatives(link), std::vector<int>{0});
    world.SetRobot({link});
    world.Commit();
    const Vec3 first = link.vertices[0];
    const auto at = [&](double x, double y) {
      const std::vector<Isometry3d> poses{Translation(x * u - first.x(), y * u - first.y(), 1.125 - first.z())};
      const auto hit = world.RobotPenetrations(poses);
      EXPECT_EQ(hit, world.RobotPenetrationsBruteForce(poses)) << x << ", " << y;
      return hit.objects;
    };
    EXPECT_EQ(at(1, 0), (Hits{as_prism, as_mesh}));  // the ray passes through (4, 0)
    EXPECT_EQ(at(1, 2 - 0x1p-5), (Hits{as_prism, as_mesh}));
    EXPECT_EQ(at(2, 2), (Hits{as_prism, as_mesh}));  // through (4, 2)
    EXPECT_EQ(at(0.25, -1), Hits{});               // below the hexagon, level with its bottom vertex
    EXPECT_EQ(at(3, 3), Hits{});                   // beside the top vertex (2, 3)
  }
}

TEST(CollisionWorld, ShelfWallAndCeilingHitsAreStatic) {
  Scene scene;
  scene.SetBoxRobot(Vec3(0.0625, 0.0625, 0.0625));
  // Inside the shelf, clear of everything.
  auto hit = scene.Query(Translation(2.25, 0, 1.125));
  EXPECT_TRUE(hit.Free());
  // Pushed into the left wall (y >= 0.5).
  hit = scene.Query(Translation(2.25, 0.46875, 1.125));
  EXPECT_TRUE(hit.static_hit);
  EXPECT_TRUE(hit.objects.empty());
  // Up against the ceiling (z = 1.5), touching.
  hit = scene.Query(Translation(2.25, 0, 1.4375));
  EXPECT_TRUE(hit.static_hit);
}

TEST(CollisionWorld, IgnoredObjectsDoNotCountButStaticsAlwaysDo) {
  Scene scene;
  scene.SetBoxRobot(Vec3(0.0625, 0.0625, 0.0625));
  const std::vector<Isometry3d> in_box{Translation(0.625, 0.5625, 0.9375)};  // inside the box object, off the table
  EXPECT_FALSE(scene.world.RobotIsFree(in_box));
  const std::vector<int> ignore_box{scene.box}, ignore_can{scene.can};
  EXPECT_TRUE(scene.world.RobotIsFree(in_box, ignore_box));
  EXPECT_FALSE(scene.world.RobotIsFree(in_box, ignore_can));
  const std::vector<Isometry3d> on_table{Translation(-0.5, -0.5, 0.8125)};
  const std::vector<int> both{scene.box, scene.can};
  EXPECT_FALSE(scene.world.RobotIsFree(on_table, both));
  EXPECT_THROW(scene.world.RobotIsFree(in_box, std::vector<int>{7}), std::invalid_argument);
}

TEST(CollisionWorld, ManyLinksReportEveryPenetratedObjectOnceAscending) {
  Scene scene;
  scene.world.SetRobot({BoxMesh(Vec3(0.0625, 0.0625, 0.0625)), TriangleMesh{}, BoxMesh(Vec3(0.03125, 0.03125, 0.5))});
  scene.world.Commit();
  // Link 0 touches the box object; link 2 (a tall thin post) pierces the can and the table.
  const std::vector<Isometry3d> poses{Translation(0.625, 0.5625, 1.0625), Translation(0.625, 0.5625, 0.875),
                                      Translation(0.0625, 0.0625, 1.0)};
  const auto hit = scene.world.RobotPenetrations(poses);
  EXPECT_EQ(hit, scene.world.RobotPenetrationsBruteForce(poses));
  EXPECT_TRUE(hit.static_hit);
  EXPECT_EQ(hit.objects, (Hits{scene.can, scene.box}));
}

TEST(CollisionWorld, EmbreeAndLinearScansGiveTheSameAnswers) {
  // Every mesh through Embree, then none: the same answers as the oracle on random poses of a
  // 100-triangle cylinder link among the scene.
  Scene with_embree(CollisionWorld::Options{0});
  Scene without(CollisionWorld::Options{1 << 30});
  const TriangleMesh cylinder = geometry::CylinderMesh(0.05, 0.2, 26, geometry::Bound::kOuter);
  for (Scene* s : {&with_embree, &without}) {
    s->world.SetRobot({cylinder, BoxMesh(Vec3(0.1, 0.05, 0.02))});
    s->world.Commit();
  }
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> x(-0.5, 2.75), y(-0.75, 0.75), z(0.6, 1.7);
  int hits = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const std::vector<Isometry3d> poses{RandomRotation(rng, Vec3(x(rng), y(rng), z(rng))),
                                        RandomRotation(rng, Vec3(x(rng), y(rng), z(rng)))};
    const auto a = with_embree.world.RobotPenetrations(poses);
    ASSERT_EQ(a, without.world.RobotPenetrations(poses)) << "trial " << trial;
    ASSERT_EQ(a, without.world.RobotPenetrationsBruteForce(poses)) << "trial " << trial;
    hits += a.Free() ? 0 : 1;
  }
  EXPECT_GT(hits, 30);
  EXPECT_LT(hits, 270);
}

TEST(CollisionWorld, ConcurrentQueriesFromSeveralThreadsGiveTheSingleThreadedAnswers) {
  Scene scene;
  scene.world.SetRobot({geometry::CylinderMesh(0.05, 0.2, 26, geometry::Bound::kOuter), BoxMesh(Vec3(0.1, 0.05, 0.02))});
  scene.world.Commit();
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> x(-0.5, 2.75), y(-0.75, 0.75), z(0.6, 1.7);
  std::vector<std::vector<Isometry3d>> poses;
  std::vector<CollisionWorld::Penetrations> expected;
  for (int i = 0; i < 200; ++i) {
    poses.push_back({RandomRotation(rng, Vec3(x(rng), y(rng), z(rng))), RandomRotation(rng, Vec3(x(rng), y(rng), z(rng)))});
    expected.push_back(scene.world.RobotPenetrations(poses.back()));
  }
  std::vector<int> mismatches(4, 0);
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t) {
    threads.emplace_back([&, t] {
      for (int round = 0; round < 5; ++round) {
        for (std::size_t i = 0; i < poses.size(); ++i) {
          const std::size_t j = (i * 7 + static_cast<std::size_t>(t) * 13) % poses.size();
          if (scene.world.RobotPenetrations(poses[j]) != expected[j]) ++mismatches[static_cast<std::size_t>(t)];
          if (scene.world.RobotIsFree(poses[j]) != expected[j].Free()) ++mismatches[static_cast<std::size_t>(t)];
        }
      }
    });
  }
  for (std::thread& thread : threads) thread.join();
  EXPECT_EQ(mismatches, (std::vector<int>{0, 0, 0, 0}));
}

TEST(CollisionWorld, RejectsBadInputWithClearErrors) {
  CollisionWorld world;
  TriangleMesh open = BoxMesh(Vec3(1, 1, 1));
  open.triangles.pop_back();
  EXPECT_THROW(world.AddStatic("open", open), std::invalid_argument);
  EXPECT_THROW(world.SetRobot({open}), std::invalid_argument);
  EXPECT_THROW(world.AddObject("flat", RectanglePrism(0, 0, 0, 1, 0, 1)), std::invalid_argument);
  world.SetRobot({BoxMesh(Vec3(1, 1, 1))});
  const std::vector<Isometry3d> one{Isometry3d::Identity()};
  EXPECT_THROW(world.RobotPenetrations(one), std::logic_error);  // not committed
  world.Commit();
  EXPECT_NO_THROW(world.RobotPenetrations(one));
  EXPECT_THROW(world.RobotPenetrations(std::vector<Isometry3d>{}), std::invalid_argument);
  Isometry3d scaled = Isometry3d::Identity();
  scaled.linear() *= 1.01;
  EXPECT_THROW(world.RobotPenetrations(std::vector<Isometry3d>{scaled}), std::invalid_argument);
  Isometry3d nan = Isometry3d::Identity();
  nan.translation().x() = NAN;
  EXPECT_THROW(world.RobotIsFree(std::vector<Isometry3d>{nan}), std::invalid_argument);
  world.AddStatic("floor", AxisBox(Vec3(-2, -2, -2), Vec3(2, 2, -1.5)));
  EXPECT_THROW(world.RobotPenetrations(one), std::logic_error);  // changed since Commit
  EXPECT_THROW(world.ObjectName(0), std::out_of_range);
  EXPECT_EQ(world.StaticName(0), "floor");
  EXPECT_THROW((void)CollisionWorld(CollisionWorld::Options{-1}), std::invalid_argument);
  try {
    world.AddObjectMesh("lid", open);
    FAIL() << "open mesh accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'lid'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("not closed"), std::string::npos) << e.what();
  }
  CollisionWorld moved = std::move(world);
  EXPECT_EQ(moved.NumStatics(), 1);
  EXPECT_THROW(world.NumStatics(), std::logic_error);  // NOLINT(bugprone-use-after-move): tested on purpose
}

}  // namespace
}  // namespace pushgrasp::robot
