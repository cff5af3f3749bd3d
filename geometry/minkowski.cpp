// Minkowski sums, erosions, disk offsets and rotation sweeps. Instantiates CGAL's reduced
// convolution on the exact kernel (heavy to compile); the convex fast path is hand-written.

#include <CGAL/convex_hull_2.h>
#include <CGAL/minkowski_sum_2.h>

#include <algorithm>
#include <cmath>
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

}  // namespace

PolygonSet PolygonSet::MinkowskiSum(const PolygonSet& other) const {
  const auto& as = PolygonSetAccess::Polygons(*this);
  const auto& bs = PolygonSetAccess::Polygons(other);
  if (as.empty() || bs.empty()) return {};
  std::vector<Pwh> pieces;
  for (const Pwh& a : as) {
    for (const Pwh& b : bs) {
      if (IsConvexPwh(a) && IsConvexPwh(b)) {
        pieces.emplace_back(internal::ConvexMinkowskiSum(a.outer_boundary(), b.outer_boundary()));
      } else {
        pieces.push_back(CGAL::minkowski_sum_2(a, b));
      }
    }
  }
  return SumOfPieces(std::move(pieces));
}

PolygonSet PolygonSet::ErodedBy(const PolygonSet& k) const {
  if (k.IsEmpty()) throw std::invalid_argument("PolygonSet::ErodedBy: the structuring set K is empty");
  if (IsEmpty()) return {};
  // x survives iff x + K ⊆ P. Then x + k0 ∈ P for a vertex k0 of K, so x ∈ P - k0 (K need not
  // contain the origin), and x + K misses the complement of P. For x ∈ P - k0, the points x + k
  // lie within Bounds(P) grown by K's diameter, so the complement only matters inside that box.
  const Box2d bp = Bounds(), bk = k.Bounds();
  const double reach = 2 * bk.min.cwiseAbs().cwiseMax(bk.max.cwiseAbs()).maxCoeff() + 1.0;
  const PolygonSet box = Rectangle(bp.min - Vec2(reach, reach), bp.max + Vec2(reach, reach));
  const internal::Vector minus_k0 = CGAL::ORIGIN - PolygonSetAccess::Polygons(k)[0].outer_boundary()[0];
  const PolygonSet candidates = PolygonSetAccess::Make(
      internal::MapVertices(PolygonSetAccess::Polygons(*this), [&](const Point& p) { return p + minus_k0; }));
  return candidates.Difference(box.Difference(*this).MinkowskiSum(k.Reflected()));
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
