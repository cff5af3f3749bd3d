// Property tests of the exact region algebra: Boolean laws, Minkowski sums against independent
// computations, equivariance and monotonicity, the containment fast path against Booleans.

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include "support/generators.hpp"

namespace pushgrasp::geometry {
namespace {

using testing::GenConvexPolygon;
using testing::GenPoint;
using testing::GenPolygonSet;
using testing::GenStarPolygon;
using testing::StarPolygon;

RC_GTEST_PROP(BooleanLaws, UnionContainsBothOperands, ()) {
  const PolygonSet a = *GenPolygonSet(), b = *GenPolygonSet();
  const PolygonSet u = a.Union(b);
  RC_ASSERT(u.Contains(a));
  RC_ASSERT(u.Contains(b));
  u.CheckInvariants();
}

RC_GTEST_PROP(BooleanLaws, DifferenceIsDisjointFromSubtrahend, ()) {
  const PolygonSet a = *GenPolygonSet(), b = *GenPolygonSet();
  RC_ASSERT(a.Difference(b).Intersection(b).IsEmpty());
  RC_ASSERT(!a.Difference(b).Intersects(b));
}

RC_GTEST_PROP(BooleanLaws, DeMorganWithinABoundingBox, ()) {
  const PolygonSet a = *GenPolygonSet(), b = *GenPolygonSet();
  const PolygonSet box = PolygonSet::Rectangle({-2, -2}, {2, 2});
  RC_ASSERT(box.Difference(a.Union(b)) == box.Difference(a).Intersection(box.Difference(b)));
  RC_ASSERT(box.Difference(a.Intersection(b)) == box.Difference(a).Union(box.Difference(b)));
}

RC_GTEST_PROP(BooleanLaws, DifferenceAndIntersectionPartitionExactly, ()) {
  const PolygonSet a = *GenPolygonSet(), b = *GenPolygonSet();
  RC_ASSERT(a.Difference(b).Union(a.Intersection(b)) == a);
  // Areas add up too (rounded once each, so compare with a tolerance of a few ulps).
  RC_ASSERT(std::abs(a.Difference(b).Area() + a.Intersection(b).Area() - a.Area()) <= 1e-14);
}

RC_GTEST_PROP(BooleanLaws, SymmetricDifferenceIsUnionMinusIntersection, ()) {
  const PolygonSet a = *GenPolygonSet(), b = *GenPolygonSet();
  RC_ASSERT(a.SymmetricDifference(b) == a.Union(b).Difference(a.Intersection(b)));
}

/// A small offset that is often zero: candidates touch the container's boundary exactly, or
/// cross it by one grid step, or lie well off.
rc::Gen<Vec2> GenNudge() {
  return rc::gen::exec([] {
    auto one = [] { return *rc::gen::element(0.0, 0.0, 0.0, 0x1p-12, -0x1p-12, 0x1p-6, -0x1p-6); };
    return Vec2(one(), one());
  });
}

RC_GTEST_PROP(Containment, FastPathAgreesWithDifference, ()) {
  // A fan triangle of a star is a convex subset sharing an edge with its boundary; nudged, it
  // may leave the set by one grid step. The container has other components and holes too.
  const StarPolygon star = *GenStarPolygon();
  const PolygonSet b = star.set.Union(*GenPolygonSet()).Difference(*GenPolygonSet(0.3));
  const PolygonSet a = star.fan[*rc::gen::inRange<std::size_t>(0, star.fan.size())].Translated(*GenNudge());
  RC_PRE(a.IsConvexPolygon());
  const bool contained = b.Contains(a);
  RC_CLASSIFY(contained);  // the report shows both outcomes occur
  RC_ASSERT(contained == a.Difference(b).IsEmpty());
}

RC_GTEST_PROP(Containment, GeneralSetsAgreeWithDifference, ()) {
  // Non-convex candidates (a star minus a piece, nudged) take the Boolean path.
  const StarPolygon star = *GenStarPolygon();
  const PolygonSet b = star.set.Union(*GenPolygonSet());
  const PolygonSet a = star.set.Difference(*GenConvexPolygon(0.3)).Translated(*GenNudge());
  const bool contained = b.Contains(a);
  RC_CLASSIFY(contained);
  RC_ASSERT(contained == a.Difference(b).IsEmpty());
}

RC_GTEST_PROP(Intersects, AgreesWithTheIntersectionOfGeneralSets, ()) {
  // Sets with several components and holes, nudged so that edges often touch or overlap.
  const PolygonSet a = *GenPolygonSet();
  const PolygonSet b = (*GenPolygonSet()).Translated(*GenNudge());
  const bool meets = a.Intersects(b);
  RC_CLASSIFY(meets);
  RC_ASSERT(meets == !a.Intersection(b).IsEmpty());
  RC_ASSERT(meets == b.Intersects(a));
}

RC_GTEST_PROP(Intersects, AgreesWithTheIntersectionOfTouchingPieces, ()) {
  // A fan triangle of a star against the rest of the star: they share edges exactly (no
  // overlap) until the nudge moves the triangle in or out; nested and crossing cases too.
  const StarPolygon star = *GenStarPolygon();
  const PolygonSet& piece = star.fan[*rc::gen::inRange<std::size_t>(0, star.fan.size())];
  const PolygonSet rest = star.set.Difference(piece);
  RC_PRE(!rest.IsEmpty());
  const PolygonSet a = piece.Translated(*GenNudge());
  const bool meets = a.Intersects(rest);
  RC_CLASSIFY(meets);
  RC_ASSERT(meets == !a.Intersection(rest).IsEmpty());
  RC_ASSERT(star.set.Intersects(a) == !star.set.Intersection(a).IsEmpty());
}

RC_GTEST_PROP(SweptHull, EqualsTheHullOfTheUnionOfBothCopies, ()) {
  const PolygonSet a = *GenPolygonSet();
  const Vec2 from = *GenPoint(), to = *GenPoint();
  RC_ASSERT(a.SweptHull(from, to) == a.Translated(from).Union(a.Translated(to)).ConvexHull());
}

RC_GTEST_PROP(Minkowski, ConvexSumEqualsHullOfVertexSums, ()) {
  const PolygonSet a = *GenConvexPolygon(), b = *GenConvexPolygon();
  const Ring2d ra = a.ToDoubles()[0].outer, rb = b.ToDoubles()[0].outer;
  std::vector<Vec2> sums;
  for (const Vec2& u : ra) {
    for (const Vec2& v : rb) sums.push_back(u + v);  // exact: few-bit dyadics
  }
  RC_ASSERT(a.MinkowskiSum(b) == PolygonSet::ConvexHullOf(sums));
}

RC_GTEST_PROP(Minkowski, ReducedConvolutionEqualsUnionOfConvexPieceSums, ()) {
  // Star polygons are non-convex: their fans are an independent convex decomposition, and
  // A ⊕ B = union of (T_i ⊕ T'_j) over the pieces (each piece sum is a convex merge).
  const StarPolygon a = *GenStarPolygon(), b = *GenStarPolygon();
  std::vector<PolygonSet> piece_sums;
  for (const PolygonSet& ta : a.fan) {
    for (const PolygonSet& tb : b.fan) piece_sums.push_back(ta.MinkowskiSum(tb));
  }
  RC_ASSERT(a.set.MinkowskiSum(b.set) == PolygonSet::UnionOf(piece_sums));
}

RC_GTEST_PROP(Minkowski, PolygonWithHoleAgreesWithEdgeStripFormula, ()) {
  // A star with a square hole at its centre (dyadic vertices, so ToDoubles is exact). Oracle, for
  // convex B and a vertex b0 of B: A ⊕ B = (A + b0) ∪ ⋃_e hull(e ⊕ B) over A's boundary edges.
  const StarPolygon star = *GenStarPolygon();
  const double half = std::ldexp(*rc::gen::inRange(4, 33), -10);
  const PolygonSet hole = PolygonSet::Rectangle(star.centre - Vec2(half, half), star.centre + Vec2(half, half));
  RC_PRE(star.set.Contains(hole));
  const PolygonSet a = star.set.Difference(hole);
  const PolygonSet b = *GenConvexPolygon(0.2);
  const Ring2d rb = b.ToDoubles()[0].outer;
  std::vector<PolygonSet> pieces{a.Translated(rb[0])};
  for (const PolygonWithHoles2d& polygon : a.ToDoubles()) {
    std::vector<Ring2d> rings = polygon.holes;
    rings.push_back(polygon.outer);
    for (const Ring2d& ring : rings) {
      for (std::size_t i = 0; i < ring.size(); ++i) {
        std::vector<Vec2> points;
        for (const Vec2& v : rb) {
          points.push_back(ring[i] + v);
          points.push_back(ring[(i + 1) % ring.size()] + v);
        }
        pieces.push_back(PolygonSet::ConvexHullOf(points));
      }
    }
  }
  const PolygonSet sum = a.MinkowskiSum(b);
  RC_CLASSIFY(sum.ToDoubles()[0].holes.empty(), "hole filled");
  RC_ASSERT(sum == PolygonSet::UnionOf(pieces));
}

RC_GTEST_PROP(Minkowski, TranslationEquivariance, ()) {
  const PolygonSet a = *GenPolygonSet(), b = (*GenStarPolygon()).set;
  const Vec2 t = *GenPoint();
  RC_ASSERT(a.Translated(t).MinkowskiSum(b) == a.MinkowskiSum(b).Translated(t));
}

RC_GTEST_PROP(Minkowski, Monotonicity, ()) {
  const PolygonSet a = *GenPolygonSet(), extra = *GenPolygonSet(), b = (*GenStarPolygon()).set;
  const PolygonSet bigger = a.Union(extra);
  RC_ASSERT(bigger.MinkowskiSum(b).Contains(a.MinkowskiSum(b)));
}

// The morphological opening (P ⊖ K) ⊕ K is a subset of P. An empty erosion passes trivially, so
// the cases are counted (shrink steps included, which only matters once a case fails) and most
// must have a non-empty erosion.
TEST(Erosion, ErosionThenDilationStaysInside) {
  int cases = 0, non_empty = 0;
  EXPECT_TRUE(rc::check("(P ⊖ K) ⊕ K ⊆ P", [&] {
    const PolygonSet p = *GenPolygonSet(), k = (*GenConvexPolygon(0.2));
    const PolygonSet eroded = p.ErodedBy(k);
    ++cases;
    non_empty += !eroded.IsEmpty();
    RC_CLASSIFY(eroded.IsEmpty(), "empty erosion");
    RC_ASSERT(p.Contains(eroded.MinkowskiSum(k)));
  }));
  EXPECT_GE(non_empty, cases / 2) << non_empty << " of " << cases << " erosions are non-empty";
}

RC_GTEST_PROP(Erosion, ErosionIsTheLargestSetWhoseSumFits, ()) {
  // Dilating the complement's contribution back: P ⊖ K ⊇ Q for any Q with Q ⊕ K ⊆ P; take Q a
  // small convex polygon and P = Q ⊕ K ∪ noise.
  const PolygonSet q = *GenConvexPolygon(0.3), k = *GenConvexPolygon(0.2), noise = *GenPolygonSet();
  const PolygonSet p = q.MinkowskiSum(k).Union(noise);
  RC_ASSERT(p.ErodedBy(k).Contains(q));
}

RC_GTEST_PROP(RigidMotion, RotationRoundTripIsExact, ()) {
  const PolygonSet a = *GenPolygonSet();
  const double angle = *rc::gen::inRange(-3141, 3142) / 1000.0;
  const RigidTransform2 x = RigidTransform2::FromPose(*testing::GenCoordinate(), *testing::GenCoordinate(), angle);
  RC_ASSERT(a.Transformed(x).Transformed(x.Inverse()) == a);
  RC_ASSERT(std::abs(a.Transformed(x).Area() - a.Area()) <= 1e-13);
}

}  // namespace
}  // namespace pushgrasp::geometry
