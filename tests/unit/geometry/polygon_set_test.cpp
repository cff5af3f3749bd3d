// Unit tests of PolygonSet: construction and validation (degenerate inputs), Booleans, queries.

#include "geometry/polygon_set.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "geometry/errors/invalid_geometry.hpp"

namespace pushgrasp::geometry {
namespace {

PolygonSet Square(double x0, double y0, double size) {
  return PolygonSet::Rectangle({x0, y0}, {x0 + size, y0 + size});
}

std::string ErrorOf(const Ring2d& ring) {
  try {
    PolygonSet::FromRing(ring);
  } catch (const InvalidGeometry& e) {
    return e.what();
  }
  return "";
}

TEST(PolygonSetTest, EmptySetBehaves) {
  const PolygonSet empty;
  EXPECT_TRUE(empty.IsEmpty());
  EXPECT_EQ(empty.Area(), 0.0);
  EXPECT_TRUE(empty.Bounds().IsEmpty());
  EXPECT_TRUE(Square(0, 0, 1).Contains(empty));
  EXPECT_FALSE(empty.Contains(Square(0, 0, 1)));
  EXPECT_TRUE(empty.Union(Square(0, 0, 1)) == Square(0, 0, 1));
}

TEST(PolygonSetTest, RingOrientationDoesNotMatter) {
  const PolygonSet ccw = PolygonSet::FromRing({{0, 0}, {1, 0}, {1, 1}, {0, 1}});
  const PolygonSet cw = PolygonSet::FromRing({{0, 0}, {0, 1}, {1, 1}, {1, 0}});
  EXPECT_TRUE(ccw == cw);
  EXPECT_DOUBLE_EQ(cw.Area(), 1.0);
  cw.CheckInvariants();
}

TEST(PolygonSetTest, CollinearAndRepeatedVerticesAreRemoved) {
  const PolygonSet s = PolygonSet::FromRing(
      {{0, 0}, {0.5, 0}, {0.5, 0}, {1, 0}, {1, 1}, {1, 1}, {0, 1}, {0, 0.5}, {0, 0}});
  EXPECT_EQ(s.NumVertices(), 4u);
  EXPECT_TRUE(s == Square(0, 0, 1));
}

TEST(PolygonSetTest, ZeroAreaRingIsRejectedWithReason) {
  EXPECT_NE(ErrorOf({{0, 0}, {1, 1}, {2, 2}}).find("zero area"), std::string::npos);
  EXPECT_NE(ErrorOf({{0, 0}, {1, 0}}).find("zero area"), std::string::npos);
  EXPECT_NE(ErrorOf({{3, 3}, {3, 3}, {3, 3}, {3, 3}}).find("zero area"), std::string::npos);
  EXPECT_NE(ErrorOf({}).find("zero area"), std::string::npos);
}

TEST(PolygonSetTest, SelfIntersectingRingIsRejectedNamingTheEdges) {
  // A bow tie: edge 0-1 crosses edge 2-3.
  const std::string error = ErrorOf({{0, 0}, {1, 1}, {1, 0}, {0, 1}});
  EXPECT_NE(error.find("self-intersecting"), std::string::npos) << error;
  EXPECT_NE(error.find("edge 0-1"), std::string::npos) << error;
  EXPECT_NE(error.find("edge 2-3"), std::string::npos) << error;
  // A ring that touches itself at a vertex is not simple either.
  EXPECT_NE(ErrorOf({{0, 0}, {2, 0}, {1, 1}, {2, 2}, {0, 2}, {1, 1}}).find("self-intersecting"), std::string::npos);
}

TEST(PolygonSetTest, NonFiniteCoordinateIsRejected) {
  const std::string error = ErrorOf({{0, 0}, {1, 0}, {NAN, 1}});
  EXPECT_NE(error.find("vertex 2 has a non-finite coordinate"), std::string::npos) << error;
}

TEST(PolygonSetTest, HoleOutsideOuterRingIsRejected) {
  PolygonWithHoles2d p{{{0, 0}, {1, 0}, {1, 1}, {0, 1}}, {{{2, 2}, {3, 2}, {3, 3}}}};
  EXPECT_THROW(PolygonSet::FromPolygon(p), InvalidGeometry);
  try {
    PolygonSet::FromPolygon(p);
  } catch (const InvalidGeometry& e) {
    EXPECT_NE(std::string(e.what()).find("hole 0: not inside the outer ring"), std::string::npos) << e.what();
  }
}

TEST(PolygonSetTest, HolesAreSubtracted) {
  PolygonWithHoles2d p{{{0, 0}, {4, 0}, {4, 4}, {0, 4}}, {{{1, 1}, {2, 1}, {2, 2}, {1, 2}}}};
  const PolygonSet s = PolygonSet::FromPolygon(p);
  EXPECT_DOUBLE_EQ(s.Area(), 15.0);
  EXPECT_FALSE(s.ContainsPoint({1.5, 1.5}));
  EXPECT_TRUE(s.ContainsPoint({1, 1.5}));  // boundary belongs to the closed set
  EXPECT_TRUE(s.ContainsPoint({3, 3}));
  s.CheckInvariants();
}

TEST(PolygonSetTest, TouchingSquaresUniteAndDoNotIntersect) {
  const PolygonSet a = Square(0, 0, 1), b = Square(1, 0, 1);
  EXPECT_FALSE(a.Intersects(b));  // they share an edge only
  EXPECT_TRUE(a.Intersection(b).IsEmpty());
  const PolygonSet u = a.Union(b);
  EXPECT_DOUBLE_EQ(u.Area(), 2.0);
  EXPECT_EQ(u.NumPolygons(), 1u);
  EXPECT_TRUE(u == PolygonSet::Rectangle({0, 0}, {2, 1}));
}

TEST(PolygonSetTest, OverlappingEdgesAndCornerTouch) {
  const PolygonSet a = Square(0, 0, 2), b = Square(1, 0, 2);  // overlapping bottom edges
  EXPECT_DOUBLE_EQ(a.Union(b).Area(), 6.0);
  EXPECT_DOUBLE_EQ(a.Intersection(b).Area(), 2.0);
  const PolygonSet corner = Square(2, 2, 1);  // touches a at one point
  EXPECT_FALSE(a.Intersects(corner));
  EXPECT_DOUBLE_EQ(a.Union(corner).Area(), 5.0);
  a.Union(corner).CheckInvariants();
}

TEST(PolygonSetTest, ContainmentIsExactAtTheBoundary) {
  const PolygonSet big = Square(0, 0, 1);
  EXPECT_TRUE(big.Contains(big));
  EXPECT_TRUE(big.Contains(Square(0, 0, 0.5)));                         // touching from inside
  EXPECT_FALSE(big.Contains(Square(0.5, 0.5, 0.5 + std::ldexp(1.0, -40))));  // out by 2^-40
  PolygonWithHoles2d with_hole{{{0, 0}, {4, 0}, {4, 4}, {0, 4}}, {{{1, 1}, {3, 1}, {3, 3}, {1, 3}}}};
  const PolygonSet frame = PolygonSet::FromPolygon(with_hole);
  EXPECT_FALSE(frame.Contains(Square(0.5, 0.5, 3)));  // covers the hole
  EXPECT_TRUE(frame.Contains(Square(0, 0, 1)));
  EXPECT_FALSE(frame.Contains(Square(1.5, 1.5, 1)));  // inside the hole
}

TEST(PolygonSetTest, DiskBoundsBracketTheCircle) {
  const double r = 0.033;
  const PolygonSet outer = PolygonSet::Disk({0.1, -0.2}, r, 32, Bound::kOuter);
  const PolygonSet inner = PolygonSet::Disk({0.1, -0.2}, r, 32, Bound::kInner);
  EXPECT_TRUE(outer.Contains(inner));
  EXPECT_GT(outer.Area(), M_PI * r * r);
  EXPECT_LT(inner.Area(), M_PI * r * r);
  EXPECT_NEAR(outer.Area(), 32 * r * r * std::tan(M_PI / 32), 1e-12);
  EXPECT_NEAR(inner.Area(), 16 * r * r * std::sin(2 * M_PI / 32), 1e-12);
}

TEST(PolygonSetTest, RotationByQuarterTurnsIsExactAndRoundTrips) {
  const PolygonSet s = PolygonSet::FromRing({{0.1, 0}, {0.3, 0.05}, {0.2, 0.2}});
  EXPECT_TRUE(s.Rotated(Rotation2::QuarterTurns(4)) == s);
  const Rotation2 r = Rotation2::Nearest(0.7);
  EXPECT_NEAR(r.Angle(), 0.7, Rotation2::kAngleError);
  EXPECT_TRUE(s.Rotated(r).Rotated(r.Inverse()) == s);
  EXPECT_NEAR(s.Rotated(r).Area(), s.Area(), 1e-15);
}

TEST(PolygonSetTest, RotationRoundingDirectionsHold) {
  for (double a : {-3.0, -1.0, -0.2, 0.0, 0.3, 1.2, 2.9, 3.14}) {
    EXPECT_LE(Rotation2::AtMost(a).Angle(), a) << a;
    EXPECT_GE(Rotation2::AtMost(a).Angle(), a - Rotation2::kAngleError) << a;
    EXPECT_GE(Rotation2::AtLeast(a).Angle(), a) << a;
    EXPECT_LE(Rotation2::AtLeast(a).Angle(), a + Rotation2::kAngleError) << a;
  }
}

TEST(PolygonSetTest, ConvexMinkowskiSumOfSquares) {
  const PolygonSet sum = Square(0, 0, 1).MinkowskiSum(Square(-0.5, -0.5, 1));
  EXPECT_TRUE(sum == PolygonSet::Rectangle({-0.5, -0.5}, {1.5, 1.5}));
}

TEST(PolygonSetTest, ErosionOfRectangleByDisk) {
  const PolygonSet table = PolygonSet::Rectangle({-0.5, -0.3}, {0.5, 0.3});
  const PolygonSet inner = table.ErodedByDisk(0.05, Bound::kInner);
  const PolygonSet outer = table.ErodedByDisk(0.05, Bound::kOuter);
  // Eroding an axis-aligned rectangle by K shrinks it by K's extents; the true disk erosion is
  // the rectangle shrunk by r, which is the erosion by the square [-r, r]^2 (exact rationals).
  const PolygonSet exact = table.ErodedBy(PolygonSet::Rectangle({-0.05, -0.05}, {0.05, 0.05}));
  // Both polygonal disks reach exactly r along the axes (a vertex of the inscribed 32-gon, an edge
  // of the circumscribed one), so both bounds are exact here.
  EXPECT_TRUE(inner == exact);
  EXPECT_TRUE(outer == exact);
  // A rotated table exposes the difference: inner strictly inside outer.
  const PolygonSet tilted = table.Rotated(Rotation2::Nearest(0.1));
  const PolygonSet tilted_inner = tilted.ErodedByDisk(0.05, Bound::kInner);
  const PolygonSet tilted_outer = tilted.ErodedByDisk(0.05, Bound::kOuter);
  EXPECT_TRUE(tilted_outer.Contains(tilted_inner));
  EXPECT_GT(tilted_outer.Area(), tilted_inner.Area());
  EXPECT_NEAR(inner.Area(), 0.9 * 0.5, 0.002);
}

TEST(PolygonSetTest, ErosionByASetAwayFromTheOrigin) {
  // { x : x + K ⊆ P } is not inside P when K does not contain the origin.
  const PolygonSet k = PolygonSet::FromRing({{5, 5}, {6, 5}, {5, 6}});
  EXPECT_TRUE(PolygonSet::Rectangle({0, 0}, {10, 10}).ErodedBy(k) == PolygonSet::Rectangle({-5, -5}, {4, 4}));
}

TEST(PolygonSetTest, RegressionErosionKeepsTheComponentCgal55ConvolutionDropped) {
  // Found by the property test Erosion.ErosionIsTheLargestSetWhoseSumFits (seed 1): CGAL 5.5's
  // reduced convolution lost a hole of (box - P) ⊕ -K, so the erosion lost the component
  // containing q. P ⊖ K must contain q because q ⊕ K ⊆ P.
  const PolygonSet q = PolygonSet::FromRing({{-0.1328125, -0.11328125}, {-0.1064453125, -0.185546875}, {-0.1017578125, -0.185546875}});
  const PolygonSet k = PolygonSet::FromRing(
      {{-0.169921875, -0.109375}, {-0.1630859375, -0.15234375}, {-0.16455078125, -0.109375}, {-0.169921875, -0.10400390625}});
  const PolygonSet noise = PolygonSet::FromRing({{-0.353759765625, -0.324462890625}, {-0.409912109375, -0.392822265625},
                                                 {-0.33544921875, -0.447998046875}, {-0.31298828125, -0.438720703125},
                                                 {-0.26611328125, -0.38671875}, {-0.3017578125, -0.23583984375}});
  const PolygonSet p = q.MinkowskiSum(k).Union(noise);
  EXPECT_TRUE(p.ErodedBy(k).Contains(q));
  EXPECT_TRUE(p.Contains(p.ErodedBy(k).MinkowskiSum(k)));
}

TEST(PolygonSetTest, SelfIntersectionDetectedForErrorsInPolygonList) {
  try {
    PolygonSet::FromPolygons({{{{0, 0}, {1, 0}, {1, 1}}, {}}, {{{0, 0}, {1, 1}, {1, 0}, {0, 1}}, {}}});
    FAIL();
  } catch (const InvalidGeometry& e) {
    EXPECT_NE(std::string(e.what()).find("polygon 1, outer ring: self-intersecting"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace pushgrasp::geometry
