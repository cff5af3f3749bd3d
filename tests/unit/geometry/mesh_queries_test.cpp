// Point in solid (boundaries included, exactly), component representatives and the brute-force
// penetration test on boxes and prisms with known answers: disjoint, touching face to face, at an
// edge and at a vertex, one ulp apart, and containment both ways.

#include "geometry/mesh_queries.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "support/meshes.hpp"

namespace pushgrasp::geometry {
namespace {

using testing::AxisBox;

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

}  // namespace
}  // namespace pushgrasp::geometry
