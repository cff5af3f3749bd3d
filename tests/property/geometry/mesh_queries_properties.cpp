// The exact narrow phase on random dyadic cases, many of them exactly degenerate: triangle-triangle
// intersection is symmetric and invariant under exact rigid motions, point in solid agrees with an
// independent footprint test on prism meshes, and the brute-force penetration test is symmetric.

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <array>

#include "geometry/exact_predicates.hpp"
#include "geometry/mesh_queries.hpp"
#include "geometry/triangle_intersection.hpp"
#include "support/mesh_generators.hpp"

namespace pushgrasp::geometry {
namespace {

using Eigen::Isometry3d;
using Eigen::Vector2d;
using testing::Dyadic;
using testing::GenAxisRotation;
using testing::GenFootprint;
using testing::GenLinkShape;
using testing::GenRotation;
using testing::InteriorPoint;
using testing::LinkShape;
using testing::Uniform;

Vec3 GridPoint() { return Vec3(Dyadic(-1, 1, 2), Dyadic(-1, 1, 2), Dyadic(-1, 1, 2)); }

/// Counts the cases of a property and how many of them hit, so that a property that also holds
/// for a constant answer must see both answers often enough.
struct HitCount {
  int cases = 0, hits = 0;
  void Add(bool hit) {
    ++cases;
    hits += hit;
  }
  /// Both answers in at least `fraction` of the cases (shrink steps count too, which only matters
  /// once a case fails).
  ::testing::AssertionResult BothAtLeast(double fraction) const {
    if (hits >= fraction * cases && cases - hits >= fraction * cases) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << hits << " of " << cases << " cases hit: the property barely sees one answer";
  }
};

// Symmetry and invariance pass for a constant TrianglesIntersect: intersecting and disjoint pairs
// must both be common.
TEST(TrianglesIntersect, SymmetricAndInvariantUnderExactRigidMotions) {
  HitCount count;
  EXPECT_TRUE(rc::check("symmetric and invariant", [&] {
    const std::array<Vec3, 3> a{GridPoint(), GridPoint(), GridPoint()}, b{GridPoint(), GridPoint(), GridPoint()};
    const bool hit = TrianglesIntersect(a[0], a[1], a[2], b[0], b[1], b[2]);
    count.Add(hit);
    RC_ASSERT(TrianglesIntersect(b[2], b[0], b[1], a[1], a[0], a[2]) == hit);
    // Quarter turns about z and x and a dyadic translation map the grid to itself exactly.
    Eigen::Matrix3d R = GenAxisRotation();
    if (Uniform(0, 2) == 1) {
      Eigen::Matrix3d about_x;
      about_x << 1, 0, 0, 0, 0, -1, 0, 1, 0;
      R = about_x * R;
    }
    const Vec3 t(Dyadic(-4, 4, 3), Dyadic(-4, 4, 3), Dyadic(-4, 4, 3));
    const auto m = [&](const Vec3& p) { return Vec3(R * p + t); };
    RC_ASSERT(TrianglesIntersect(m(a[0]), m(a[1]), m(a[2]), m(b[0]), m(b[1]), m(b[2])) == hit);
    RC_CLASSIFY(hit);
  }));
  EXPECT_TRUE(count.BothAtLeast(0.05));
}

RC_GTEST_PROP(PointInSolid, PrismMeshMatchesTheFootprintTest, ()) {
  const Ring2d ring = GenFootprint(Vector2d(0, 0));
  const double z0 = Dyadic(-0.25, 0, 6), z1 = z0 + Dyadic(0.015625, 0.25, 6);
  const TriangleMesh mesh = PrismMesh(Prism({{ring, {}}}, z0, z1));
  for (int i = 0; i < 20; ++i) {
    // Often exactly on a vertex, an edge or a cap plane.
    Vec3 p(Dyadic(-0.25, 0.25, 7), Dyadic(-0.25, 0.25, 7), Dyadic(z0 - 0.0625, z1 + 0.0625, 6));
    const int snap = Uniform(0, 4);
    const std::size_t e = static_cast<std::size_t>(Uniform(0, static_cast<int>(ring.size())));
    if (snap == 1) p.head<2>() = ring[e];
    if (snap == 2) p.head<2>() = 0.5 * (ring[e] + ring[(e + 1) % ring.size()]);
    if (snap == 3) p.head<2>() = InteriorPoint(ring);
    // Closed convex counter-clockwise polygon: no vertex-edge orientation is negative.
    bool in_footprint = true;
    for (std::size_t k = 0; k < ring.size(); ++k) in_footprint &= Orient2d(ring[k], ring[(k + 1) % ring.size()], p.head<2>()) >= 0;
    const bool expected = in_footprint && p.z() >= z0 && p.z() <= z1;
    RC_ASSERT(PointInSolid(p, mesh) == expected);
  }
}

// Symmetry passes for a constant answer too: penetrating and separate pairs must both be common.
TEST(SolidsPenetrate, IsSymmetric) {
  HitCount count;
  EXPECT_TRUE(rc::check("symmetric", [&] {
    const LinkShape a = GenLinkShape(16), b = GenLinkShape(16);
    Isometry3d X = Isometry3d::Identity();
    X.linear() = Uniform(0, 2) == 0 ? GenRotation() : GenAxisRotation();
    X.translation() = Vec3(Dyadic(-0.5, 0.5, 5), Dyadic(-0.5, 0.5, 5), Dyadic(-0.5, 0.5, 5));
    const TriangleMesh moved = b.mesh.Transformed(X);
    const bool hit = SolidsPenetrate(a.mesh, moved);
    count.Add(hit);
    RC_ASSERT(SolidsPenetrate(moved, a.mesh) == hit);
    RC_CLASSIFY(hit);
  }));
  EXPECT_TRUE(count.BothAtLeast(0.05));
}

}  // namespace
}  // namespace pushgrasp::geometry
