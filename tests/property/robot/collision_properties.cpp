// CollisionWorld against the brute-force oracle on random robot-like link sets (boxes and
// cylinder meshes) among random object prisms (convex footprints, thin rectangles and slivers
// among them) on a table, with a shelf: zero disagreements, with Embree on every mesh and with
// the default threshold. Many cases are built to be exactly degenerate: faces resting on faces,
// corners on side faces, one ulp apart, links deep inside objects and objects inside links.
// (The narrow phase on its own: tests/property/geometry/mesh_queries_properties.cpp.)

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "geometry/mesh_queries.hpp"
#include "robot/collision_world.hpp"
#include "support/mesh_generators.hpp"
#include "support/meshes.hpp"

namespace pushgrasp::robot {
namespace {

using Eigen::Isometry3d;
using Eigen::Vector2d;
using geometry::ComponentRepresentatives;
using geometry::Prism;
using geometry::PrismMesh;
using geometry::Ring2d;
using geometry::Vec3;
using testing::AxisBox;
using testing::Dyadic;
using testing::GenAxisRotation;
using testing::GenFootprint;
using testing::GenLinkShape;
using testing::GenRotation;
using testing::InteriorPoint;
using testing::LinkShape;
using testing::Uniform;

constexpr double kTableTop = 0.75;

struct Object {
  Ring2d footprint;
  double z0 = 0, z1 = 0;
};

/// A pose for a link: generic, or built to be exactly (or nearly) degenerate against an object.
Isometry3d GenLinkPose(const LinkShape& link, const std::vector<Object>& objects, std::string& how) {
  Isometry3d X = Isometry3d::Identity();
  const Object& o = objects[static_cast<std::size_t>(Uniform(0, static_cast<int>(objects.size())))];
  const Vector2d inside = InteriorPoint(o.footprint);
  switch (Uniform(0, 9)) {
    case 0:  // generic
      X.linear() = GenRotation();
      X.translation() = Vec3(Dyadic(-0.75, 0.75, 10), Dyadic(-0.75, 0.75, 10), Dyadic(0.5, 1.25, 10));
      how = "generic";
      break;
    case 1:  // axis-aligned on a coarse grid: faces coincide with object heights and the table
      X.translation() = Vec3(Dyadic(-0.75, 0.75, 6), Dyadic(-0.75, 0.75, 6), Dyadic(0.5, 1.25, 6));
      how = "grid";
      break;
    case 2:  // resting on an object's top face (or one ulp above it)
      X.translation() = Vec3(inside.x(), inside.y(), o.z1 - link.bottom);
      if (Uniform(0, 2) == 0) {
        X.translation().z() = std::nextafter(X.translation().z(), 10.0);
        how = "one ulp above a top face";
      } else {
        how = "on a top face";
      }
      break;
    case 3: {  // a corner of the link's box on a side face, the link outside the object
      const std::size_t n = o.footprint.size();
      const std::size_t e = static_cast<std::size_t>(Uniform(0, static_cast<int>(n)));
      const Vector2d u = o.footprint[e], v = o.footprint[(e + 1) % n];
      const double t = Dyadic(0, 1, 4);
      const Vector2d on_edge = u + t * (v - u);
      const Vector2d outward(v.y() - u.y(), u.x() - v.x());  // right of a counter-clockwise edge
      const Eigen::AlignedBox3d box = link.mesh.Bounds();
      const Vec3 corner(outward.x() >= 0 ? box.min().x() : box.max().x(),
                        outward.y() >= 0 ? box.min().y() : box.max().y(), box.min().z());
      X.translation() = Vec3(on_edge.x(), on_edge.y(), Dyadic(o.z0, o.z1, 8)) - corner;
      how = "corner on a side face";
      break;
    }
    case 4:  // deep inside an object (tiny links only touch nothing)
      X.linear() = GenAxisRotation();
      X.translation() = Vec3(inside.x(), inside.y(), 0.5 * (o.z0 + o.z1));
      how = "centred inside an object";
      break;
    case 5: {  // around a whole object
      double lo_x = 1e9, hi_x = -1e9, lo_y = 1e9, hi_y = -1e9;
      for (const Vector2d& p : o.footprint) {
        lo_x = std::min(lo_x, p.x()), hi_x = std::max(hi_x, p.x()), lo_y = std::min(lo_y, p.y()), hi_y = std::max(hi_y, p.y());
      }
      X.translation() = Vec3(0.5 * (lo_x + hi_x), 0.5 * (lo_y + hi_y), 0.5 * (o.z0 + o.z1));
      how = "centred on an object's box";
      break;
    }
    case 6: {  // rotated, lowest vertex placed on a top face as well as rounding allows
      X.linear() = GenRotation();
      double lowest = 1e9;
      for (const Vec3& p : link.mesh.vertices) lowest = std::min(lowest, (X.linear() * p).z());
      X.translation() = Vec3(inside.x(), inside.y(), o.z1 - lowest);
      how = "rotated, lowest vertex on a top face";
      break;
    }
    case 7: {  // the link's first vertex level with a footprint vertex, over the interior point
      const Vector2d& v = o.footprint[static_cast<std::size_t>(Uniform(0, static_cast<int>(o.footprint.size())))];
      const Vec3& first = link.mesh.vertices[static_cast<std::size_t>(ComponentRepresentatives(link.mesh)[0])];
      X.translation() = Vec3(inside.x(), v.y(), Dyadic(o.z0, o.z1, 8)) - first;
      how = "a vertex level with a footprint vertex";
      break;
    }
    default:  // resting on the table top
      X.linear() = GenAxisRotation();
      X.translation() = Vec3(Dyadic(-0.75, 0.75, 8), Dyadic(-0.75, 0.75, 8), kTableTop - link.bottom);
      how = "on the table";
      break;
  }
  return X;
}

std::string Describe(const std::vector<Object>& objects, const std::vector<LinkShape>& links,
                     const std::vector<Isometry3d>& poses, const std::vector<std::string>& how) {
  std::ostringstream out;
  out.precision(17);
  for (std::size_t i = 0; i < objects.size(); ++i) {
    out << "object " << i << ": z [" << objects[i].z0 << ", " << objects[i].z1 << "], footprint";
    for (const Vector2d& p : objects[i].footprint) out << " (" << p.x() << ", " << p.y() << ")";
    out << "\n";
  }
  for (std::size_t i = 0; i < links.size(); ++i) {
    out << "link " << i << ": " << links[i].description << " (" << how[i] << "), X_WL =\n"
        << poses[i].matrix() << "\n";
  }
  return out.str();
}

struct RandomScene {
  std::vector<Object> objects;
  bool shelf = false;
  std::vector<LinkShape> links;
};

RandomScene GenScene(int max_links, int max_sides) {
  RandomScene scene;
  const int n = Uniform(1, 5);
  for (int i = 0; i < n; ++i) {
    Object o;
    o.footprint = GenFootprint(Vector2d(Dyadic(-0.5, 0.5, 6), Dyadic(-0.5, 0.5, 6)));
    o.z0 = kTableTop;
    o.z1 = kTableTop + Dyadic(0.015625, 0.25, 8);
    scene.objects.push_back(o);
  }
  scene.shelf = Uniform(0, 2) == 1;
  const int links = Uniform(1, max_links + 1);
  for (int i = 0; i < links; ++i) scene.links.push_back(GenLinkShape(max_sides));
  return scene;
}

CollisionWorld BuildWorld(const RandomScene& scene, CollisionWorld::Options options) {
  CollisionWorld world(options);
  world.AddStatic("table", AxisBox(Vec3(-1, -1, 0.5), Vec3(1, 1, kTableTop)));
  if (scene.shelf) {
    // A shelf over the right part of the table: two posts and a ceiling at z = 1.
    world.AddStatic("post_a", AxisBox(Vec3(0.25, -0.5, kTableTop), Vec3(0.3125, -0.4375, 1)));
    world.AddStatic("post_b", AxisBox(Vec3(0.25, 0.4375, kTableTop), Vec3(0.3125, 0.5, 1)));
    world.AddStatic("ceiling", AxisBox(Vec3(0.25, -0.5, 1), Vec3(0.75, 0.5, 1.0625)));
  }
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const Object& o = scene.objects[i];
    world.AddObject("object_" + std::to_string(i), Prism({{o.footprint, {}}}, o.z0, o.z1));
  }
  std::vector<TriangleMesh> meshes;
  for (const LinkShape& l : scene.links) meshes.push_back(l.mesh);
  world.SetRobot(meshes);
  world.Commit();
  return world;
}

/// The world with Embree on every mesh and the default world both equal the oracle on a few
/// pose sets; RobotIsFree agrees with them for a random set of ignored objects.
void CheckAgainstOracle(int max_links, int max_sides) {
  const RandomScene scene = GenScene(max_links, max_sides);
  const CollisionWorld all_embree = BuildWorld(scene, CollisionWorld::Options{0});
  const CollisionWorld by_default = BuildWorld(scene, CollisionWorld::Options{});
  int free_rounds = 0, object_rounds = 0;
  for (int round = 0; round < 10; ++round) {
    std::vector<Isometry3d> poses;
    std::vector<std::string> how(scene.links.size());
    for (std::size_t i = 0; i < scene.links.size(); ++i) poses.push_back(GenLinkPose(scene.links[i], scene.objects, how[i]));
    const CollisionWorld::Penetrations oracle = by_default.RobotPenetrationsBruteForce(poses);
    const CollisionWorld::Penetrations a = all_embree.RobotPenetrations(poses);
    const CollisionWorld::Penetrations b = by_default.RobotPenetrations(poses);
    if (a != oracle || b != oracle) RC_LOG() << Describe(scene.objects, scene.links, poses, how);
    RC_ASSERT(a == oracle);
    RC_ASSERT(b == oracle);
    std::vector<int> ignored;
    for (int id = 0; id < by_default.NumObjects(); ++id) {
      if (Uniform(0, 2) == 1) ignored.push_back(id);
    }
    const bool free_expected =
        !oracle.static_hit && std::all_of(oracle.objects.begin(), oracle.objects.end(), [&](int id) {
          return std::find(ignored.begin(), ignored.end(), id) != ignored.end();
        });
    RC_ASSERT(by_default.RobotIsFree(poses, ignored) == free_expected);
    RC_ASSERT(all_embree.RobotIsFree(poses) == oracle.Free());
    free_rounds += oracle.Free() ? 1 : 0;
    object_rounds += oracle.objects.empty() ? 0 : 1;
  }
  RC_CLASSIFY(free_rounds > 0, "some pose set free");
  RC_CLASSIFY(object_rounds > 0, "some pose set hits an object");
}

RC_GTEST_PROP(CollisionWorldVsOracle, SmallLinksAgreeOnEveryCase, ()) { CheckAgainstOracle(6, 12); }

RC_GTEST_PROP(CollisionWorldVsOracle, LargeCylinderLinksAgreeOnEveryCase, ()) { CheckAgainstOracle(4, 51); }

}  // namespace
}  // namespace pushgrasp::robot
