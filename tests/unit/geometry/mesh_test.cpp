#include "geometry/mesh.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

namespace pushgrasp::geometry {
namespace {

Ring2d Square(double x0, double y0, double x1, double y1) {
  return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};  // Counter-clockwise.
}

Ring2d Reversed(Ring2d ring) {
  std::reverse(ring.begin(), ring.end());
  return ring;
}

Ring2d Rotated(Ring2d ring, std::size_t k) {
  std::rotate(ring.begin(), ring.begin() + static_cast<std::ptrdiff_t>(k), ring.end());
  return ring;
}

Vec3 Normal(const TriangleMesh& mesh, const std::array<int, 3>& t) {
  const Vec3& a = mesh.vertices[static_cast<std::size_t>(t[0])];
  const Vec3& b = mesh.vertices[static_cast<std::size_t>(t[1])];
  const Vec3& c = mesh.vertices[static_cast<std::size_t>(t[2])];
  return (b - a).cross(c - a);
}

Vec3 Centroid(const TriangleMesh& mesh, const std::array<int, 3>& t) {
  return (mesh.vertices[static_cast<std::size_t>(t[0])] +
          mesh.vertices[static_cast<std::size_t>(t[1])] +
          mesh.vertices[static_cast<std::size_t>(t[2])]) /
         3.0;
}

/// Checks what every solid mesh must satisfy and returns its volume.
double SolidVolume(const TriangleMesh& mesh) {
  EXPECT_NO_THROW(mesh.CheckInvariants());
  EXPECT_TRUE(mesh.IsClosed());
  return mesh.SignedVolume();
}

TEST(BoxMesh, ClosedWithVolumeAndBounds) {
  const Vec3 h(0.1, 0.2, 0.35);
  const TriangleMesh box = BoxMesh(h);
  EXPECT_EQ(box.vertices.size(), 8u);
  EXPECT_EQ(box.triangles.size(), 12u);
  EXPECT_NEAR(SolidVolume(box), 8.0 * h.x() * h.y() * h.z(), 1e-15);
  EXPECT_TRUE(box.Bounds().min().isApprox(-h));
  EXPECT_TRUE(box.Bounds().max().isApprox(h));
  EXPECT_THROW(BoxMesh(Vec3(0.1, 0.0, 0.1)), std::invalid_argument);
  EXPECT_THROW(BoxMesh(Vec3(0.1, NAN, 0.1)), std::invalid_argument);
}

TEST(TriangleMesh, IsClosedDetectsMissingAndFlippedTriangles) {
  TriangleMesh missing = BoxMesh(Vec3(1.0, 1.0, 1.0));
  missing.triangles.pop_back();
  EXPECT_FALSE(missing.IsClosed());

  TriangleMesh flipped = BoxMesh(Vec3(1.0, 1.0, 1.0));
  std::swap(flipped.triangles[3][1], flipped.triangles[3][2]);
  EXPECT_FALSE(flipped.IsClosed());

  TriangleMesh doubled = BoxMesh(Vec3(1.0, 1.0, 1.0));
  doubled.triangles.push_back(doubled.triangles[0]);
  EXPECT_FALSE(doubled.IsClosed());
}

TEST(TriangleMesh, SignedVolumeChangesSignWithOrientation) {
  TriangleMesh box = BoxMesh(Vec3(1.0, 2.0, 3.0));
  for (auto& t : box.triangles) std::swap(t[1], t[2]);
  EXPECT_TRUE(box.IsClosed());
  EXPECT_NEAR(box.SignedVolume(), -48.0, 1e-12);
  EXPECT_EQ(TriangleMesh{}.SignedVolume(), 0.0);
}

TEST(TriangleMesh, TransformedPreservesVolumeAndOutwardOrientation) {
  const TriangleMesh box = BoxMesh(Vec3(0.1, 0.2, 0.3));
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
  X_WB.rotate(Eigen::AngleAxisd(0.7, Vec3(1.0, 2.0, -0.5).normalized()));
  X_WB.pretranslate(Vec3(3.0, -2.0, 5.0));
  const TriangleMesh moved = box.Transformed(X_WB);
  EXPECT_NEAR(SolidVolume(moved), box.SignedVolume(), 1e-14);
  EXPECT_TRUE(moved.vertices[5].isApprox(X_WB * box.vertices[5]));

  Eigen::Isometry3d X_mirror = Eigen::Isometry3d::Identity();
  X_mirror.linear() = Vec3(-1.0, 1.0, 1.0).asDiagonal();
  EXPECT_NEAR(SolidVolume(box.Transformed(X_mirror)), box.SignedVolume(), 1e-14);
}

TEST(TriangleMesh, AppendShiftsIndicesAndAddsVolumes) {
  TriangleMesh mesh = BoxMesh(Vec3(0.5, 0.5, 0.5));
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translate(Vec3(5.0, 0.0, 0.0));
  mesh.Append(BoxMesh(Vec3(1.0, 1.0, 1.0)).Transformed(X));
  EXPECT_EQ(mesh.vertices.size(), 16u);
  EXPECT_EQ(mesh.triangles.size(), 24u);
  EXPECT_NEAR(SolidVolume(mesh), 1.0 + 8.0, 1e-12);
  EXPECT_DOUBLE_EQ(mesh.Bounds().max().x(), 6.0);
}

TEST(TriangleMesh, CheckInvariantsNamesTheBadTriangle) {
  TriangleMesh mesh = BoxMesh(Vec3(1.0, 1.0, 1.0));
  mesh.triangles[7] = {0, 1, 8};
  try {
    mesh.CheckInvariants();
    FAIL() << "expected std::logic_error";
  } catch (const std::logic_error& e) {
    EXPECT_NE(std::string(e.what()).find("triangle 7 "), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("index 8"), std::string::npos) << e.what();
  }
  mesh.triangles[7] = {0, -1, 2};
  EXPECT_THROW(mesh.CheckInvariants(), std::logic_error);
  mesh.triangles[7] = {2, 3, 2};
  try {
    mesh.CheckInvariants();
    FAIL() << "expected std::logic_error";
  } catch (const std::logic_error& e) {
    EXPECT_NE(std::string(e.what()).find("triangle 7 (2, 3, 2) repeats"), std::string::npos)
        << e.what();
  }
  TriangleMesh bad_vertex = BoxMesh(Vec3(1.0, 1.0, 1.0));
  bad_vertex.vertices[2].y() = NAN;
  EXPECT_THROW(bad_vertex.CheckInvariants(), std::logic_error);
}

TEST(Prism, RejectsEmptyOrInvertedHeightNamingValues) {
  try {
    Prism({}, 1.0, 0.5);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("z0 = 1, z1 = 0.5"), std::string::npos) << e.what();
  }
  EXPECT_THROW(Prism({}, 0.0, 0.0), std::invalid_argument);
  EXPECT_THROW(Prism({}, NAN, 1.0), std::invalid_argument);
  Prism prism({}, 0.0, 1.0);
  prism.z1 = -1.0;
  EXPECT_THROW(PrismMesh(prism), std::invalid_argument);
}

/// Square [0, 1]^2 with the hole [0.25, 0.75]^2, z in [z0, z0 + 2]; volume 1.5.
TEST(PrismMesh, SquareWithSquareHoleInEveryRingOrientation) {
  const Ring2d outer = Square(0.0, 0.0, 1.0, 1.0);
  const Ring2d hole = Reversed(Square(0.25, 0.25, 0.75, 0.75));
  const double z0 = -0.5;
  const double z1 = 1.5;
  const Vec2 c(0.5, 0.5);
  for (const bool flip_outer : {false, true}) {
    for (const bool flip_hole : {false, true}) {
      for (const std::size_t start : {0u, 1u, 3u}) {
        SCOPED_TRACE("flip_outer " + std::to_string(flip_outer) + " flip_hole " +
                     std::to_string(flip_hole) + " start " + std::to_string(start));
        const PolygonWithHoles2d polygon{
            Rotated(flip_outer ? Reversed(outer) : outer, start),
            {Rotated(flip_hole ? Reversed(hole) : hole, start)}};
        const TriangleMesh mesh = PrismMesh(Prism({polygon}, z0, z1));
        EXPECT_NEAR(SolidVolume(mesh), (1.0 - 0.25) * (z1 - z0), 1e-12);

        double top_area = 0.0;
        for (const auto& t : mesh.triangles) {
          const Vec3 n = Normal(mesh, t);
          const Vec3 m = Centroid(mesh, t);
          const double r = (m.head<2>() - c).lpNorm<Eigen::Infinity>();  // 0.5 outer, 0.25 hole.
          if (std::abs(n.z()) > 1e-12) {
            // Cap: faces up on top, down at the bottom, never inside the hole.
            EXPECT_GT(r, 0.25);
            EXPECT_GT(n.z() * (m.z() - 0.5 * (z0 + z1)), 0.0);
            if (n.z() > 0.0) top_area += 0.5 * n.z();
          } else {
            // Wall: outer walls face away from the centre, hole walls face into the hole.
            const double outward = n.head<2>().dot(m.head<2>() - c);
            if (std::abs(r - 0.5) < 1e-12) {
              EXPECT_GT(outward, 0.0);
            } else {
              EXPECT_NEAR(r, 0.25, 1e-12);
              EXPECT_LT(outward, 0.0);
            }
          }
        }
        EXPECT_NEAR(top_area, 0.75, 1e-12);
      }
    }
  }
}

TEST(PrismMesh, TranslationEquivariant) {
  const PolygonWithHoles2d polygon{{{0.0, 0.0}, {0.3, 0.0}, {0.3, 0.1}, {0.1, 0.1}, {0.1, 0.3},
                                    {0.0, 0.3}},  // An L.
                                   {}};
  const Vec2 d(12.5, -3.25);
  PolygonWithHoles2d moved = polygon;
  for (Vec2& p : moved.outer) p += d;
  const TriangleMesh a = PrismMesh(Prism({polygon}, 0.0, 0.2));
  const TriangleMesh b = PrismMesh(Prism({moved}, 7.0, 7.2));
  const double l_area = 0.3 * 0.1 + 0.1 * 0.2;
  EXPECT_NEAR(SolidVolume(a), l_area * 0.2, 1e-12);
  EXPECT_NEAR(SolidVolume(b), SolidVolume(a), 1e-12);
  EXPECT_TRUE(b.Bounds().min().isApprox(a.Bounds().min() + Vec3(d.x(), d.y(), 7.0)));
}

TEST(PrismMesh, SeveralPolygonsGiveSeparateShellsWhoseVolumesAdd) {
  const PolygonWithHoles2d a{Square(0.0, 0.0, 1.0, 1.0), {}};
  const PolygonWithHoles2d b{Reversed(Square(2.0, 0.0, 4.0, 1.0)), {}};
  const TriangleMesh mesh = PrismMesh(Prism({a, b}, 0.0, 0.5));
  EXPECT_NEAR(SolidVolume(mesh), (1.0 + 2.0) * 0.5, 1e-12);
  EXPECT_EQ(PrismMesh(Prism({}, 0.0, 1.0)).triangles.size(), 0u);
}

TEST(PrismMesh, RepeatedClosingVertexIsIgnored) {
  Ring2d closed = Square(0.0, 0.0, 1.0, 1.0);
  closed.push_back(closed.front());
  const TriangleMesh with = PrismMesh(Prism({{closed, {}}}, 0.0, 1.0));
  const TriangleMesh without = PrismMesh(Prism({{Square(0.0, 0.0, 1.0, 1.0), {}}}, 0.0, 1.0));
  EXPECT_EQ(with.vertices.size(), without.vertices.size());
  EXPECT_NEAR(SolidVolume(with), 1.0, 1e-12);
}

TEST(PrismMesh, HoleTouchingOuterRingAtAVertexStaysClosed) {
  // The hole's vertex (1.5, 0) lies on the outer ring's bottom edge: a pinched footprint.
  const PolygonWithHoles2d polygon{Square(0.0, 0.0, 3.0, 3.0),
                                   {{{1.5, 0.0}, {1.0, 1.0}, {2.0, 1.0}}}};
  const TriangleMesh mesh = PrismMesh(Prism({polygon}, 0.0, 2.0));
  EXPECT_NEAR(SolidVolume(mesh), (9.0 - 0.5) * 2.0, 1e-12);
}

TEST(PrismMesh, RejectsInvalidFootprintsWithTheCoordinates) {
  const Ring2d outer = Square(0.0, 0.0, 1.0, 1.0);
  const auto expect_rejected = [](const PolygonWithHoles2d& polygon, const std::string& why) {
    try {
      PrismMesh(Prism({polygon}, 0.0, 1.0));
      ADD_FAILURE() << "expected std::invalid_argument: " << why;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("{{0, 0}, {1, 0}"), std::string::npos) << e.what();
    }
  };
  expect_rejected({outer, {Square(2.0, 2.0, 3.0, 3.0)}}, "hole outside the outer ring");
  expect_rejected({outer, {Square(0.5, 0.5, 1.5, 0.7)}}, "hole crossing the outer ring");
  expect_rejected({outer, {Square(0.1, 0.1, 0.9, 0.9), Square(0.2, 0.2, 0.3, 0.3)}},
                  "nested holes");
  expect_rejected({outer, {{{0.2, 0.2}, {0.4, 0.4}}}}, "two-vertex hole");
  expect_rejected({outer, {{{0.2, 0.2}, {0.4, 0.4}, {0.6, 0.6}}}}, "zero-area hole");
  expect_rejected({outer, {{{0.2, 0.2}, {0.4, NAN}, {0.6, 0.3}}}}, "non-finite vertex");
}

TEST(CylinderMesh, OuterContainsCircleContainsInner) {
  const double r = 0.04;
  const double hh = 0.06;
  const double exact = std::numbers::pi * r * r * 2.0 * hh;
  for (const int sides : {3, 4, 7, 32, 256}) {
    SCOPED_TRACE("sides " + std::to_string(sides));
    const TriangleMesh outer = CylinderMesh(r, hh, sides, Bound::kOuter);
    const TriangleMesh inner = CylinderMesh(r, hh, sides, Bound::kInner);
    const double v_outer = SolidVolume(outer);
    const double v_inner = SolidVolume(inner);
    EXPECT_GE(v_outer, exact);
    EXPECT_GE(exact, v_inner);
    const double n = sides;
    EXPECT_NEAR(v_outer, n * r * r * std::tan(std::numbers::pi / n) * 2.0 * hh, 1e-15);
    EXPECT_NEAR(v_inner, 0.5 * n * r * r * std::sin(2.0 * std::numbers::pi / n) * 2.0 * hh,
                1e-15);
    // Inner: vertices on the circle. Outer: every side wall is tangent to it (apothem = r).
    for (const Vec3& v : inner.vertices) EXPECT_NEAR(v.head<2>().norm(), r, 1e-15);
    int walls = 0;
    for (const auto& t : outer.triangles) {
      const Vec3 normal = Normal(outer, t).normalized();
      if (std::abs(normal.z()) > 1e-12) continue;
      ++walls;
      EXPECT_NEAR(normal.dot(outer.vertices[static_cast<std::size_t>(t[0])]), r, 1e-15);
    }
    EXPECT_EQ(walls, 2 * sides);
    EXPECT_DOUBLE_EQ(outer.Bounds().max().z(), hh);
    EXPECT_DOUBLE_EQ(outer.Bounds().min().z(), -hh);
  }
  EXPECT_NEAR(SolidVolume(CylinderMesh(r, hh, 256, Bound::kOuter)), exact, 1e-4 * exact);
  EXPECT_THROW(CylinderMesh(r, hh, 2, Bound::kOuter), std::invalid_argument);
  EXPECT_THROW(CylinderMesh(-r, hh, 8, Bound::kInner), std::invalid_argument);
  EXPECT_THROW(CylinderMesh(r, 0.0, 8, Bound::kInner), std::invalid_argument);
}

}  // namespace
}  // namespace pushgrasp::geometry
