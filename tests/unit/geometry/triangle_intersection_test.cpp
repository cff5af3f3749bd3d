// Closed triangle-triangle intersection on hand-made cases (separated, piercing, touching at a
// vertex, an edge, coplanar, degenerate segments and points) and against an independent
// separating-axis oracle on small grid triangles.

#include "geometry/triangle_intersection.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

namespace pushgrasp::geometry {
namespace {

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

}  // namespace
}  // namespace pushgrasp::geometry
