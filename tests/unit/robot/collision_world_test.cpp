// The exact narrow phase (orientation predicates, triangle-triangle, point in solid, the oracle)
// and CollisionWorld on hand-made cases with known answers: disjoint, touching face to face, at
// an edge and at a vertex, containment both ways, shelf walls, ignored objects, input checks.

#include "robot/collision_world.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <random>
#include <stdexcept>
#include <thread>
#include <vector>

#include "robot/triangle_tests.hpp"

namespace pushgrasp::robot {
namespace {

using geometry::BoxMesh;
using geometry::Prism;
using geometry::PrismMesh;
using geometry::Ring2d;
using Eigen::Isometry3d;
using Eigen::Vector2d;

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

/// The axis-aligned box [lo, hi] as a mesh whose vertices are exactly lo and hi componentwise.
TriangleMesh AxisBox(const Vec3& lo, const Vec3& hi) {
  TriangleMesh box = BoxMesh(Vec3(1, 1, 1));
  for (Vec3& v : box.vertices) {
    for (int i = 0; i < 3; ++i) v[i] = v[i] < 0 ? lo[i] : hi[i];
  }
  return box;
}

Prism RectanglePrism(double x0, double y0, double x1, double y1, double z0, double z1) {
  return Prism({{Ring2d{{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}, {}}}, z0, z1);
}

// ---------------------------------------------------------------------------------------------
// Predicates.

TEST(Orient3d, SignFollowsTheRightHandRule) {
  const Vec3 o(0, 0, 0), x(1, 0, 0), y(0, 1, 0);
  EXPECT_EQ(Orient3d(o, x, y, Vec3(0, 0, 1)), 1);
  EXPECT_EQ(Orient3d(o, x, y, Vec3(0, 0, -1)), -1);
  EXPECT_EQ(Orient3d(o, x, y, Vec3(5, -3, 0)), 0);
  EXPECT_EQ(Orient2d(Vector2d(0, 0), Vector2d(1, 0), Vector2d(0, 1)), 1);
  EXPECT_EQ(Orient2d(Vector2d(0, 0), Vector2d(0, 1), Vector2d(1, 0)), -1);
  EXPECT_EQ(Orient2d(Vector2d(0, 0), Vector2d(1, 1), Vector2d(3, 3)), 0);
}

/// 128-bit integers for exact reference determinants (a GCC/Clang extension).
__extension__ typedef __int128 Int128;

/// Exact determinant of integer points in 128-bit arithmetic.
int ExactSign3(const std::array<std::int64_t, 12>& c) {
  using I = Int128;
  const I bx = c[3] - c[0], by = c[4] - c[1], bz = c[5] - c[2];
  const I cx = c[6] - c[0], cy = c[7] - c[1], cz = c[8] - c[2];
  const I dx = c[9] - c[0], dy = c[10] - c[1], dz = c[11] - c[2];
  const I det = (by * cz - bz * cy) * dx + (bz * cx - bx * cz) * dy + (bx * cy - by * cx) * dz;
  return det > 0 ? 1 : (det < 0 ? -1 : 0);
}

TEST(Orient3d, ExactOnNearlyCoplanarPointsWhereDoublesFail) {
  // Integer coordinates (exact in doubles) whose products overflow 53 bits, so the floating-point
  // determinant is rounded: points on a common plane, then nudged by one unit.
  std::mt19937_64 rng(7);
  std::uniform_int_distribution<std::int64_t> big(-(std::int64_t{1} << 36), std::int64_t{1} << 36);
  std::uniform_int_distribution<int> coefficient(-3, 3), nudge(-1, 1);
  int zeros = 0, nonzeros = 0;
  for (int trial = 0; trial < 20000; ++trial) {
    std::array<std::int64_t, 12> c{};
    for (int i = 0; i < 3; ++i) {
      const auto k = static_cast<std::size_t>(i);
      c[k] = big(rng);
      c[3 + k] = c[k] + big(rng);
      c[6 + k] = c[k] + big(rng);
    }
    // d = a + s (b - a) + t (c - a) with small integers s, t: exactly coplanar, then nudged.
    const int s = coefficient(rng), t = coefficient(rng);
    for (int i = 0; i < 3; ++i) {
      const auto k = static_cast<std::size_t>(i);
      c[9 + k] = c[k] + s * (c[3 + k] - c[k]) + t * (c[6 + k] - c[k]) + nudge(rng);
    }
    const auto p = [&](int i) {
      const auto k = static_cast<std::size_t>(3 * i);
      // Scaling by 2^-30 is exact and keeps the sign.
      return Vec3(std::ldexp(static_cast<double>(c[k]), -30), std::ldexp(static_cast<double>(c[k + 1]), -30),
                  std::ldexp(static_cast<double>(c[k + 2]), -30));
    };
    const int expected = ExactSign3(c);
    ASSERT_EQ(Orient3d(p(0), p(1), p(2), p(3)), expected) << "trial " << trial;
    ASSERT_EQ(Orient3d(p(1), p(2), p(0), p(3)), expected) << "trial " << trial;
    ASSERT_EQ(Orient3d(p(1), p(0), p(2), p(3)), -expected) << "trial " << trial;
    (expected == 0 ? zeros : nonzeros)++;
  }
  EXPECT_GT(zeros, 500);  // all three nudges zero: 1 in 27
  EXPECT_GT(nonzeros, 10000);
}

TEST(Orient3d, ExactWhenCoordinateDifferencesAreNotRepresentable) {
  // Points on the plane z = x with coordinates of mixed magnitudes (full mantissas), so that even
  // the differences are rounded: the determinant is exactly zero; lifting d by one ulp gives the
  // sign of the triangle's xy orientation.
  std::mt19937_64 rng(13);
  std::uniform_real_distribution<double> exponent(-3, 3), unit(-1, 1);
  const auto coordinate = [&] { return unit(rng) * std::pow(10.0, exponent(rng)); };
  for (int trial = 0; trial < 5000; ++trial) {
    std::array<Vec3, 4> p;
    for (Vec3& v : p) {
      const double x = coordinate();
      v = Vec3(x, coordinate(), x);
    }
    ASSERT_EQ(Orient3d(p[0], p[1], p[2], p[3]), 0) << "trial " << trial;
    const int xy = Orient2d(Vector2d(p[0].x(), p[0].y()), Vector2d(p[1].x(), p[1].y()), Vector2d(p[2].x(), p[2].y()));
    const Vec3 up(p[3].x(), p[3].y(), std::nextafter(p[3].z(), 1e300));
    const Vec3 down(p[3].x(), p[3].y(), std::nextafter(p[3].z(), -1e300));
    ASSERT_EQ(Orient3d(p[0], p[1], p[2], up), xy) << "trial " << trial;
    ASSERT_EQ(Orient3d(p[0], p[1], p[2], down), -xy) << "trial " << trial;
  }
}

TEST(Orient2d, ExactOnNearlyCollinearPoints) {
  std::mt19937_64 rng(11);
  std::uniform_int_distribution<std::int64_t> big(-(std::int64_t{1} << 50), std::int64_t{1} << 50);
  std::uniform_int_distribution<std::int64_t> difference(-(std::int64_t{1} << 40), std::int64_t{1} << 40);
  std::uniform_int_distribution<int> coefficient(-7, 7), nudge(-1, 1);
  for (int trial = 0; trial < 20000; ++trial) {
    const std::int64_t ax = big(rng), ay = big(rng), ux = difference(rng), uy = difference(rng), s = coefficient(rng);
    const std::int64_t bx = ax + ux, by = ay + uy, cx = ax + s * ux + nudge(rng), cy = ay + s * uy + nudge(rng);
    using I = Int128;
    const I det = I(bx - ax) * I(cy - ay) - I(by - ay) * I(cx - ax);
    const int expected = det > 0 ? 1 : (det < 0 ? -1 : 0);
    const auto d = [](std::int64_t v) { return static_cast<double>(v); };
    ASSERT_EQ(Orient2d(Vector2d(d(ax), d(ay)), Vector2d(d(bx), d(by)), Vector2d(d(cx), d(cy))), expected)
        << "trial " << trial;
  }
}

// ---------------------------------------------------------------------------------------------
// Triangle-triangle.

bool Intersect(const std::array<Vec3, 3>& a, const std::array<Vec3, 3>& b) {
  return TrianglesIntersect(a[0], a[1], a[2], b[0], b[1], b[2]);
}

TEST(TrianglesIntersect, SeparatedCrossingAndTouchingCases) {
  const std::array<Vec3, 3> a{Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)};
  // Separated above the plane.
  EXPECT_FALSE(Intersect(a, {Vec3(0, 0, 1), Vec3(1, 0, 1), Vec3(0, 1, 2)}));
  // Piercing.
  EXPECT_TRUE(Intersect(a, {Vec3(0.25, 0.25, -1), Vec3(0.25, 0.25, 1), Vec3(2, 2, 0.5)}));
  // A vertex touching the interior; then one ulp above it (in the plane z = 1, so that one ulp
  // is not subnormal).
  EXPECT_TRUE(Intersect(a, {Vec3(0.25, 0.25, 0), Vec3(0.25, 0.5, 1), Vec3(0.5, 0.25, 1)}));
  const std::array<Vec3, 3> a1{Vec3(0, 0, 1), Vec3(1, 0, 1), Vec3(0, 1, 1)};
  EXPECT_TRUE(Intersect(a1, {Vec3(0.25, 0.25, 1), Vec3(0.25, 0.5, 2), Vec3(0.5, 0.25, 2)}));
  EXPECT_FALSE(Intersect(a1, {Vec3(0.25, 0.25, std::nextafter(1.0, 2.0)), Vec3(0.25, 0.5, 2), Vec3(0.5, 0.25, 2)}));
  // Vertex to vertex.
  EXPECT_TRUE(Intersect(a, {Vec3(1, 0, 0), Vec3(2, 0, 1), Vec3(2, 1, 1)}));
  // Edge crossing edge at a single point (non-coplanar).
  EXPECT_TRUE(Intersect(a, {Vec3(0.5, -1, 0), Vec3(0.5, 0, 0), Vec3(0.5, -1, 1)}));
  // Coplanar: overlapping, sharing an edge, one inside the other, disjoint, touching at a vertex.
  EXPECT_TRUE(Intersect(a, {Vec3(0.5, 0.5, 0), Vec3(-1, 0.25, 0), Vec3(0.25, -1, 0)}));
  EXPECT_TRUE(Intersect(a, {Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(1, 1, 0)}));
  EXPECT_TRUE(Intersect(a, {Vec3(0.1, 0.1, 0), Vec3(0.2, 0.1, 0), Vec3(0.1, 0.2, 0)}));
  EXPECT_TRUE(Intersect({Vec3(0.1, 0.1, 0), Vec3(0.2, 0.1, 0), Vec3(0.1, 0.2, 0)}, a));
  EXPECT_FALSE(Intersect(a, {Vec3(1, 1, 0), Vec3(2, 1, 0), Vec3(1, 2, 0)}));
  EXPECT_TRUE(Intersect(a, {Vec3(0.5, 0.5, 0), Vec3(2, 1, 0), Vec3(1, 2, 0)}));
}

TEST(TrianglesIntersect, DegenerateTrianglesAreTheirSegmentsAndPoints) {
  const std::array<Vec3, 3> a{Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)};
  // A segment (three collinear points, the middle one listed last) piercing the triangle.
  EXPECT_TRUE(Intersect(a, {Vec3(0.25, 0.25, -1), Vec3(0.25, 0.25, 1), Vec3(0.25, 0.25, 0.5)}));
  EXPECT_FALSE(Intersect(a, {Vec3(0.25, 0.25, 0.5), Vec3(0.25, 0.25, 1), Vec3(0.25, 0.25, 0.75)}));
  // A segment in the plane crossing an edge, and one outside.
  EXPECT_TRUE(Intersect(a, {Vec3(-1, 0.5, 0), Vec3(1, 0.5, 0), Vec3(0, 0.5, 0)}));
  EXPECT_FALSE(Intersect(a, {Vec3(-1, 2, 0), Vec3(1, 2, 0), Vec3(0, 2, 0)}));
  // A point on the triangle and off it.
  EXPECT_TRUE(Intersect(a, {Vec3(0.5, 0.5, 0), Vec3(0.5, 0.5, 0), Vec3(0.5, 0.5, 0)}));
  EXPECT_FALSE(Intersect(a, {Vec3(0.5, 0.5, 1e-9), Vec3(0.5, 0.5, 1e-9), Vec3(0.5, 0.5, 1e-9)}));
  // Segment against segment: crossing, collinear overlapping, collinear apart, skew.
  const std::array<Vec3, 3> s{Vec3(0, 0, 0), Vec3(2, 2, 2), Vec3(1, 1, 1)};
  EXPECT_TRUE(Intersect(s, {Vec3(0, 2, 0), Vec3(2, 0, 2), Vec3(1, 1, 1)}));
  EXPECT_TRUE(Intersect(s, {Vec3(1.5, 1.5, 1.5), Vec3(3, 3, 3), Vec3(2.5, 2.5, 2.5)}));
  EXPECT_FALSE(Intersect(s, {Vec3(2.5, 2.5, 2.5), Vec3(3, 3, 3), Vec3(2.75, 2.75, 2.75)}));
  EXPECT_FALSE(Intersect(s, {Vec3(0, 2, 0), Vec3(2, 0, 0), Vec3(1, 1, 0)}));
  // A point against a segment.
  EXPECT_TRUE(Intersect(s, {Vec3(0.5, 0.5, 0.5), Vec3(0.5, 0.5, 0.5), Vec3(0.5, 0.5, 0.5)}));
  EXPECT_FALSE(Intersect(s, {Vec3(0.5, 0.5, 0.75), Vec3(0.5, 0.5, 0.75), Vec3(0.5, 0.5, 0.75)}));
}

/// Independent oracle for small integer triangles: the separating axis theorem on the Minkowski
/// difference, with candidate axes generated from all edge directions and vertex differences
/// (pairwise and triple cross products), which covers the flat and degenerate cases.
bool SeparatingAxisIntersect(const std::array<Eigen::Vector3i, 3>& a, const std::array<Eigen::Vector3i, 3>& b) {
  using V = Eigen::Matrix<std::int64_t, 3, 1>;
  std::vector<V> gen;
  for (int i = 0; i < 3; ++i) {
    gen.push_back((a[static_cast<std::size_t>((i + 1) % 3)] - a[static_cast<std::size_t>(i)]).cast<std::int64_t>());
    gen.push_back((b[static_cast<std::size_t>((i + 1) % 3)] - b[static_cast<std::size_t>(i)]).cast<std::int64_t>());
    for (int j = 0; j < 3; ++j) gen.push_back((a[static_cast<std::size_t>(i)] - b[static_cast<std::size_t>(j)]).cast<std::int64_t>());
  }
  std::vector<V> axes = gen;
  for (const V& u : gen) {
    for (const V& v : gen) {
      const V uv = u.cross(v);
      if (uv.isZero()) continue;
      axes.push_back(uv);
      for (const V& w : gen) {
        const V t = uv.cross(w);
        if (!t.isZero()) axes.push_back(t);
      }
    }
  }
  for (const V& n : axes) {
    std::int64_t amin = INT64_MAX, amax = INT64_MIN, bmin = INT64_MAX, bmax = INT64_MIN;
    for (int i = 0; i < 3; ++i) {
      const std::int64_t pa = n.dot(a[static_cast<std::size_t>(i)].cast<std::int64_t>());
      const std::int64_t pb = n.dot(b[static_cast<std::size_t>(i)].cast<std::int64_t>());
      amin = std::min(amin, pa), amax = std::max(amax, pa), bmin = std::min(bmin, pb), bmax = std::max(bmax, pb);
    }
    if (amax < bmin || bmax < amin) return false;
  }
  return true;
}

TEST(TrianglesIntersect, AgreesWithSeparatingAxesOnDegenerateGridTriangles) {
  // Coordinates on a tiny grid make coplanar, collinear, touching and degenerate pairs common.
  std::mt19937_64 rng(3);
  std::uniform_int_distribution<int> coordinate(-2, 2);
  int hits = 0, degenerate = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    std::array<Eigen::Vector3i, 3> a, b;
    for (auto* t : {&a, &b}) {
      for (auto& v : *t) v = Eigen::Vector3i(coordinate(rng), coordinate(rng), coordinate(rng));
    }
    // Flatten some pairs into one plane, so that coplanar cases are frequent too.
    if (trial % 3 == 0) {
      for (auto* t : {&a, &b}) {
        for (auto& v : *t) v.z() = 0;
      }
    }
    const bool expected = SeparatingAxisIntersect(a, b);
    // Scale by 2^-3 and shift by a dyadic offset: exact, so the answer must not change.
    const auto f = [](const Eigen::Vector3i& v) { return Vec3(v.cast<double>() * 0.125 + Vec3(0.75, -1.5, 2.25)); };
    const std::array<Vec3, 3> fa{f(a[0]), f(a[1]), f(a[2])}, fb{f(b[0]), f(b[1]), f(b[2])};
    ASSERT_EQ(Intersect(fa, fb), expected) << "trial " << trial;
    ASSERT_EQ(Intersect(fb, fa), expected) << "trial " << trial;
    ASSERT_EQ(Intersect({fa[1], fa[2], fa[0]}, {fb[2], fb[1], fb[0]}), expected) << "trial " << trial;
    hits += expected ? 1 : 0;
    const Eigen::Vector3i na = (a[1] - a[0]).cross(a[2] - a[0]);
    degenerate += na.isZero() ? 1 : 0;
  }
  EXPECT_GT(hits, 300);
  EXPECT_GT(degenerate, 100);
}

// ---------------------------------------------------------------------------------------------
// Point in solid and the oracle.

TEST(PointInSolid, ClosedBoxIncludesItsBoundaryExactly) {
  const TriangleMesh box = AxisBox(Vec3(0, 0, 0), Vec3(1, 1, 1));
  EXPECT_TRUE(PointInSolid(Vec3(0.5, 0.5, 0.5), box));
  EXPECT_TRUE(PointInSolid(Vec3(1, 0.5, 0.5), box));   // on a face
  EXPECT_TRUE(PointInSolid(Vec3(1, 1, 0.5), box));     // on an edge
  EXPECT_TRUE(PointInSolid(Vec3(1, 1, 1), box));       // a vertex
  EXPECT_TRUE(PointInSolid(Vec3(0.5, 0.5, 0), box));   // on a face diagonal
  EXPECT_FALSE(PointInSolid(Vec3(std::nextafter(1.0, 2.0), 0.5, 0.5), box));
  EXPECT_FALSE(PointInSolid(Vec3(2, 0.5, 0.5), box));
}

TEST(PointInSolid, GridPointsOfAPrismWithAHoleMatchTheFootprint) {
  // Outer square [0, 4]^2, hole [1, 2]^2, z in [0, 1]; query points on a grid that lines rays up
  // with edges and vertices all the time.
  const Prism prism({{Ring2d{{0, 0}, {4, 0}, {4, 4}, {0, 4}}, {Ring2d{{1, 1}, {1, 2}, {2, 2}, {2, 1}}}}}, 0, 1);
  const TriangleMesh mesh = PrismMesh(prism);
  ASSERT_TRUE(mesh.IsClosed());
  for (int i = -2; i <= 18; ++i) {
    for (int j = -2; j <= 18; ++j) {
      for (const double z : {-0.5, 0.0, 0.5, 1.0, 1.5}) {
        const double x = 0.25 * i, y = 0.25 * j;
        const bool in_outer = x >= 0 && x <= 4 && y >= 0 && y <= 4;
        const bool in_open_hole = x > 1 && x < 2 && y > 1 && y < 2;
        const bool expected = in_outer && !in_open_hole && z >= 0 && z <= 1;
        ASSERT_EQ(PointInSolid(Vec3(x, y, z), mesh), expected) << x << ", " << y << ", " << z;
      }
    }
  }
}

TEST(ComponentRepresentatives, OneSmallestVertexPerShellAndUnusedVerticesLeftOut) {
  TriangleMesh two = AxisBox(Vec3(0, 0, 0), Vec3(1, 1, 1));
  two.vertices.push_back(Vec3(9, 9, 9));  // unused
  two.Append(AxisBox(Vec3(2, 0, 0), Vec3(3, 1, 1)));
  EXPECT_EQ(ComponentRepresentatives(two), (std::vector<int>{0, 9}));
}

TEST(SolidsPenetrate, DisjointTouchingAndContainedBoxes) {
  const TriangleMesh a = AxisBox(Vec3(0, 0, 0), Vec3(1, 1, 1));
  EXPECT_FALSE(SolidsPenetrate(a, AxisBox(Vec3(2, 0, 0), Vec3(3, 1, 1))));
  EXPECT_FALSE(SolidsPenetrate(a, AxisBox(Vec3(std::nextafter(1.0, 2.0), 0, 0), Vec3(3, 1, 1))));
  EXPECT_TRUE(SolidsPenetrate(a, AxisBox(Vec3(1, 0, 0), Vec3(2, 1, 1))));           // face to face
  EXPECT_TRUE(SolidsPenetrate(a, AxisBox(Vec3(1, 0.25, 0.25), Vec3(2, 0.75, 0.75))));  // face inside face
  EXPECT_TRUE(SolidsPenetrate(a, AxisBox(Vec3(1, 1, 0), Vec3(2, 2, 1))));           // edge to edge
  EXPECT_TRUE(SolidsPenetrate(a, AxisBox(Vec3(1, 1, 1), Vec3(2, 2, 2))));           // vertex to vertex
  const TriangleMesh inner = AxisBox(Vec3(0.25, 0.25, 0.25), Vec3(0.75, 0.75, 0.75));
  EXPECT_TRUE(SolidsPenetrate(a, inner));  // inner wholly inside: no triangles meet
  EXPECT_TRUE(SolidsPenetrate(inner, a));
  EXPECT_FALSE(SolidsPenetrate(a, TriangleMesh{}));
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
