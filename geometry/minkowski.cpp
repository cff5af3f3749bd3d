// Minkowski sums, erosions, disk offsets and rotation sweeps, built from exact convex sums and
// one union each.
//
// We avoid CGAL's default minkowski_sum_2 (reduced convolution): in CGAL 5.5 (Debian 12) it can
// drop holes of the result (CGAL issues #5830, #7339, fixed in 5.6); our property tests found
// such a case. Instead, per pair of polygons:
//  - both convex: a hand-written O(n + m) merge of the edge sequences;
//  - neither has holes: CGAL's full convolution, which classifies faces by winding numbers
//    (Union_of_cycles_2), not by the faulty point-in-face test;
//  - a has holes h: a ⊕ b = (outer(a) ⊕ b) minus ⋃_h { x : x - b ⊆ h } = ... minus (h ⊖ -b),
//    since a connected translate x - b that misses a lies outside outer(a) or inside one hole.
// Erosions use P ⊖ K = (P - k0) minus ⋃_e (e ⊕ -K) over P's boundary edges e for convex K (each
// e ⊕ -K is convex): a translate x + K with x + k0 in P leaves P only by crossing its boundary.

#include <CGAL/Polygon_triangulation_decomposition_2.h>
#include <CGAL/convex_hull_2.h>
#include <CGAL/minkowski_sum_2.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>

#include "geometry/internal/exact.hpp"
#include "geometry/polygon_set.hpp"

namespace pushgrasp::geometry {

using internal::FT;
using internal::Point;
using internal::Polygon;
using internal::PolygonSetAccess;
using internal::Pwh;

namespace internal {

Polygon ConvexMinkowskiSum(const Polygon& a, const Polygon& b) {
  // Rotate both so they start at their lowest (then leftmost) vertex; then the edge vectors of
  // each are sorted by polar angle and the sum's boundary is their merge.
  auto lowest = [](const Polygon& p) {
    std::size_t best = 0;
    for (std::size_t i = 1; i < p.size(); ++i) {
      if (p[i].y() < p[best].y() || (p[i].y() == p[best].y() && p[i].x() < p[best].x())) best = i;
    }
    return best;
  };
  const std::size_t n = a.size(), m = b.size(), ia = lowest(a), ib = lowest(b);
  auto A = [&](std::size_t i) -> const Point& { return a[(ia + i) % n]; };
  auto B = [&](std::size_t j) -> const Point& { return b[(ib + j) % m]; };
  Polygon sum;
  std::size_t i = 0, j = 0;
  while (i < n || j < m) {
    sum.push_back(A(i) + (B(j) - CGAL::ORIGIN));
    const FT cross = CGAL::determinant(A(i + 1) - A(i), B(j + 1) - B(j));
    if (i < n && (cross > 0 || j == m)) {
      ++i;
    } else if (j < m && (cross < 0 || i == n)) {
      ++j;
    } else {
      ++i;
      ++j;
    }
  }
  return sum;
}

}  // namespace internal

namespace {

bool IsConvexPwh(const Pwh& p) { return !p.has_holes() && p.outer_boundary().is_convex(); }

PolygonSet SumOfPieces(std::vector<Pwh> pieces) {
  if (pieces.size() == 1) return PolygonSetAccess::Make(std::move(pieces));
  return PolygonSetAccess::Make(internal::UnionOf(pieces));
}

/// Convex pieces whose union is the set (the set's own polygons when they are convex).
std::vector<Polygon> ConvexPieces(const std::vector<Pwh>& polygons) {
  std::vector<Polygon> pieces;
  for (const Pwh& p : polygons) {
    if (IsConvexPwh(p)) {
      pieces.push_back(p.outer_boundary());
    } else {
      CGAL::Polygon_triangulation_decomposition_2<internal::Kernel> decompose;
      decompose(p, std::back_inserter(pieces));
    }
  }
  return pieces;
}

/// Appends e ⊕ k (convex: the hull of e's endpoints translated by k's vertices) for every
/// boundary edge e of p, outer and holes.
void AppendEdgeStrips(const Pwh& p, const Polygon& k, std::vector<Pwh>* pieces) {
  std::vector<Point> points;
  auto strips_of = [&](const Polygon& ring) {
    for (auto e = ring.edges_begin(); e != ring.edges_end(); ++e) {
      points.clear();
      for (const Point& kv : k.vertices()) {
        points.push_back(e->source() + (kv - CGAL::ORIGIN));
        points.push_back(e->target() + (kv - CGAL::ORIGIN));
      }
      Polygon hull;
      CGAL::convex_hull_2(points.begin(), points.end(), std::back_inserter(hull));
      pieces->emplace_back(hull);
    }
  };
  strips_of(p.outer_boundary());
  for (const Polygon& h : p.holes()) strips_of(h);
}

/// The erosion of one counter-clockwise ring's region by the convex pieces of b reflected:
/// { x : x - b ⊆ ring }.
PolygonSet ErodeRingByReflected(const Polygon& ring, const std::vector<Polygon>& b_pieces) {
  std::optional<PolygonSet> result;
  for (const Polygon& piece : b_pieces) {
    // x - piece ⊆ ring  <=>  x ∈ ring ⊖ (-piece) = (ring + p0) minus ⋃_e (e ⊕ piece).
    const internal::Vector p0 = piece[0] - CGAL::ORIGIN;
    std::vector<Pwh> strips;
    AppendEdgeStrips(Pwh(ring), piece, &strips);
    const PolygonSet shifted = PolygonSetAccess::Make(internal::MapVertices({Pwh(ring)}, [&](const Point& v) { return v + p0; }));
    const PolygonSet eroded = shifted.Difference(PolygonSetAccess::Make(internal::UnionOf(strips)));
    result = result ? result->Intersection(eroded) : eroded;
  }
  return *result;
}

/// Appends the pieces of a ⊕ b (see the file comment for the three cases).
void AppendPairSum(const Pwh& a, const Pwh& b, std::vector<Pwh>* pieces) {
  if (IsConvexPwh(a) && IsConvexPwh(b)) {
    pieces->emplace_back(internal::ConvexMinkowskiSum(a.outer_boundary(), b.outer_boundary()));
  } else if (!a.has_holes() && !b.has_holes()) {
    pieces->push_back(CGAL::minkowski_sum_by_full_convolution_2(a.outer_boundary(), b.outer_boundary()));
  } else if (b.has_holes() && !a.has_holes()) {
    AppendPairSum(b, a, pieces);
  } else if (b.has_holes()) {
    // Both have holes: split b into convex pieces (exact triangulation decomposition).
    for (const Polygon& piece : ConvexPieces({b})) AppendPairSum(a, Pwh(piece), pieces);
  } else {
    std::vector<Pwh> outer_sum;
    AppendPairSum(Pwh(a.outer_boundary()), b, &outer_sum);
    const std::vector<Polygon> b_pieces = ConvexPieces({b});
    std::vector<PolygonSet> unreachable;
    for (Polygon hole : a.holes()) {
      hole.reverse_orientation();  // holes are clockwise
      unreachable.push_back(ErodeRingByReflected(hole, b_pieces));
    }
    const PolygonSet sum = PolygonSetAccess::Make(std::move(outer_sum)).Difference(PolygonSet::UnionOf(unreachable));
    const auto& polygons = PolygonSetAccess::Polygons(sum);
    pieces->insert(pieces->end(), polygons.begin(), polygons.end());
  }
}

}  // namespace

PolygonSet PolygonSet::MinkowskiSum(const PolygonSet& other) const {
  if (IsEmpty() || other.IsEmpty()) return {};
  std::vector<Pwh> pieces;
  for (const Pwh& a : PolygonSetAccess::Polygons(*this)) {
    for (const Pwh& b : PolygonSetAccess::Polygons(other)) AppendPairSum(a, b, &pieces);
  }
  return SumOfPieces(std::move(pieces));
}

PolygonSet PolygonSet::ErodedBy(const PolygonSet& k) const {
  if (k.IsEmpty()) throw std::invalid_argument("PolygonSet::ErodedBy: the structuring set K is empty");
  // P ⊖ (K1 ∪ K2) = (P ⊖ K1) ∩ (P ⊖ K2). For convex K: x survives iff x + K ⊆ P; then
  // x + k0 ∈ P, so x ∈ P - k0, and x + K crosses no boundary edge e of P (x ∉ e ⊕ -K). K need
  // not contain the origin.
  std::optional<PolygonSet> result;  // the erosion is not inside P unless K contains the origin
  for (const Polygon& piece : ConvexPieces(PolygonSetAccess::Polygons(k))) {
    if (result && result->IsEmpty()) break;
    const internal::Vector minus_k0 = CGAL::ORIGIN - piece[0];
    Polygon reflected;
    for (const Point& v : piece.vertices()) reflected.push_back(Point(-v.x(), -v.y()));
    std::vector<Pwh> strips;
    for (const Pwh& p : PolygonSetAccess::Polygons(*this)) AppendEdgeStrips(p, reflected, &strips);
    const PolygonSet candidates = PolygonSetAccess::Make(
        internal::MapVertices(PolygonSetAccess::Polygons(*this), [&](const Point& v) { return v + minus_k0; }));
    const PolygonSet eroded = candidates.Difference(PolygonSetAccess::Make(internal::UnionOf(strips)));
    result = result ? result->Intersection(eroded) : eroded;
  }
  return *result;
}

PolygonSet PolygonSet::DilatedByDisk(double radius, Bound bound, int sides) const {
  if (!(radius >= 0)) throw std::invalid_argument("PolygonSet::DilatedByDisk: radius must be >= 0, got " + std::to_string(radius));
  if (radius == 0 || IsEmpty()) return *this;
  return MinkowskiSum(Disk(Vec2::Zero(), radius, sides, bound));
}

PolygonSet PolygonSet::ErodedByDisk(double radius, Bound bound, int sides) const {
  if (!(radius >= 0)) throw std::invalid_argument("PolygonSet::ErodedByDisk: radius must be >= 0, got " + std::to_string(radius));
  if (radius == 0 || IsEmpty()) return *this;
  // Eroding by a larger set leaves less: the circumscribed polygon gives an inner bound.
  const Bound disk_bound = bound == Bound::kInner ? Bound::kOuter : Bound::kInner;
  return ErodedBy(Disk(Vec2::Zero(), radius, sides, disk_bound));
}

PolygonSet RotationSweepOuter(const PolygonSet& footprint, double theta_lo, double theta_hi, double tolerance) {
  std::vector<Pwh> pieces;
  for (const PolygonSet& piece : RotationSweepPiecesOuter(footprint, theta_lo, theta_hi, tolerance)) {
    pieces.push_back(PolygonSetAccess::Polygons(piece)[0]);
  }
  return SumOfPieces(std::move(pieces));
}

std::vector<PolygonSet> RotationSweepPiecesOuter(const PolygonSet& footprint, double theta_lo, double theta_hi,
                                                 double tolerance) {
  if (!footprint.IsConvexPolygon()) {
    throw std::invalid_argument("RotationSweepOuter: the footprint must be one convex polygon: " + footprint.Describe());
  }
  if (!(theta_lo <= theta_hi) || !std::isfinite(theta_lo) || !std::isfinite(theta_hi) || !(tolerance > 0)) {
    throw std::invalid_argument("RotationSweepOuter: need finite theta_lo <= theta_hi and tolerance > 0, got [" +
                                std::to_string(theta_lo) + ", " + std::to_string(theta_hi) + "], " +
                                std::to_string(tolerance));
  }
  const Polygon& f = PolygonSetAccess::Polygons(footprint)[0].outer_boundary();
  double r_max = 0;
  for (const Point& v : f.vertices()) r_max = std::max(r_max, internal::ToVec2(v).norm());
  if (r_max == 0) return {footprint};

  // A vertex at radius r overshoots its arc by at most r (1/cos(step/2) - 1) at the tangent point.
  const double max_step = std::min(M_PI / 2, 2 * std::acos(1 / (1 + tolerance / r_max)));
  const double span = theta_hi - theta_lo;
  const int steps = span < 1e-6 ? 1 : static_cast<int>(std::ceil(span / max_step));
  std::vector<internal::RigidTransformImpl> rotations;
  for (int j = 0; j <= steps; ++j) {
    const Rotation2 r = j == 0        ? Rotation2::AtMost(theta_lo)
                        : j == steps ? Rotation2::AtLeast(theta_hi)
                                     : Rotation2::Nearest(theta_lo + span * j / steps);
    internal::RigidTransformImpl t;
    internal::ExactCosSin(r, &t.cos, &t.sin);
    rotations.push_back(t);
  }
  std::vector<PolygonSet> pieces;
  for (int j = 0; j < steps; ++j) {
    std::vector<Point> points;
    for (const Point& v : f.vertices()) {
      const Point qa = rotations[j].Apply(v), qb = rotations[j + 1].Apply(v);
      points.push_back(qa);
      points.push_back(qb);
      // Tangents to the arc at qa and qb meet at T with T.qa = T.qb = |v|^2 (exact: |qa| = |qb| = |v|).
      const FT r2 = (v - CGAL::ORIGIN).squared_length();
      const FT cross = qa.x() * qb.y() - qa.y() * qb.x();
      if (r2 > 0) points.emplace_back(r2 * (qb.y() - qa.y()) / cross, r2 * (qa.x() - qb.x()) / cross);
    }
    Polygon hull;
    CGAL::convex_hull_2(points.begin(), points.end(), std::back_inserter(hull));
    pieces.push_back(PolygonSetAccess::Make({Pwh(hull)}));
  }
  return pieces;
}

}  // namespace pushgrasp::geometry
