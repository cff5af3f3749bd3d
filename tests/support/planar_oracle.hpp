#pragma once
// Plain double-precision planar predicates for test oracles: independent of PolygonSet's exact
// operations, so that a bound can be checked against raw polygons by code it does not share.
// Degenerate configurations (a sample exactly on an edge) have probability zero for the random
// samples these serve and are not treated specially.

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "geometry/planar.hpp"

namespace pushgrasp::testing {

using geometry::PolygonWithHoles2d;
using geometry::Ring2d;
using geometry::Vec2;

inline double Cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

/// Whether p lies inside the ring (crossing number; either orientation).
inline bool PointInRing(const Ring2d& ring, const Vec2& p) {
  bool inside = false;
  for (std::size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++) {
    const Vec2 &a = ring[i], &b = ring[j];
    if ((a.y() > p.y()) != (b.y() > p.y()) && p.x() < a.x() + (p.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y())) {
      inside = !inside;
    }
  }
  return inside;
}

/// Whether p lies inside the outer ring and outside every hole.
inline bool PointInPolygon(const PolygonWithHoles2d& polygon, const Vec2& p) {
  if (!PointInRing(polygon.outer, p)) return false;
  return std::none_of(polygon.holes.begin(), polygon.holes.end(), [&](const Ring2d& h) { return PointInRing(h, p); });
}

inline bool PointInPolygons(const std::vector<PolygonWithHoles2d>& polygons, const Vec2& p) {
  return std::any_of(polygons.begin(), polygons.end(), [&](const PolygonWithHoles2d& q) { return PointInPolygon(q, p); });
}

/// Whether segments ab and cd cross at a point interior to both (strict orientation tests).
inline bool SegmentsCross(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  const double abc = Cross(b - a, c - a), abd = Cross(b - a, d - a);
  const double cda = Cross(d - c, a - c), cdb = Cross(d - c, b - c);
  return ((abc > 0 && abd < 0) || (abc < 0 && abd > 0)) && ((cda > 0 && cdb < 0) || (cda < 0 && cdb > 0));
}

inline double PointSegmentDistance(const Vec2& p, const Vec2& a, const Vec2& b) {
  const double t = std::clamp((p - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
  return (a + t * (b - a) - p).norm();
}

/// Every ring of `polygons` (outer boundaries and holes).
inline std::vector<Ring2d> Rings(const std::vector<PolygonWithHoles2d>& polygons) {
  std::vector<Ring2d> rings;
  for (const PolygonWithHoles2d& q : polygons) {
    rings.push_back(q.outer);
    rings.insert(rings.end(), q.holes.begin(), q.holes.end());
  }
  return rings;
}

/// Distance from p to the nearest edge of any ring.
inline double BoundaryDistance(const std::vector<Ring2d>& rings, const Vec2& p) {
  double best = INFINITY;
  for (const Ring2d& ring : rings) {
    for (std::size_t i = 0; i < ring.size(); ++i) best = std::min(best, PointSegmentDistance(p, ring[i], ring[(i + 1) % ring.size()]));
  }
  return best;
}

/// Whether a vertex of `ring` lies strictly inside the convex polygon `convex` or an edge of
/// `ring` crosses one of `convex`.
inline bool RingEntersConvex(const Ring2d& ring, const Ring2d& convex) {
  for (std::size_t i = 0; i < ring.size(); ++i) {
    if (PointInRing(convex, ring[i])) return true;
    for (std::size_t j = 0; j < convex.size(); ++j) {
      if (SegmentsCross(ring[i], ring[(i + 1) % ring.size()], convex[j], convex[(j + 1) % convex.size()])) return true;
    }
  }
  return false;
}

/// Whether the convex polygon `convex` lies inside the closed region `polygons`: its vertices
/// are inside and no boundary ring of the region enters it.
inline bool ConvexInside(const Ring2d& convex, const std::vector<PolygonWithHoles2d>& polygons) {
  if (!std::all_of(convex.begin(), convex.end(), [&](const Vec2& v) { return PointInPolygons(polygons, v); })) return false;
  const std::vector<Ring2d> rings = Rings(polygons);
  return std::none_of(rings.begin(), rings.end(), [&](const Ring2d& ring) { return RingEntersConvex(ring, convex); });
}

/// Whether the interiors of the convex polygon `convex` and the simple polygon `ring` are
/// disjoint: no vertex of `convex` strictly inside `ring` and `ring` does not enter `convex`.
inline bool InteriorsDisjoint(const Ring2d& convex, const Ring2d& ring) {
  return std::none_of(convex.begin(), convex.end(), [&](const Vec2& v) { return PointInRing(ring, v); }) &&
         !RingEntersConvex(ring, convex);
}

/// A point in the shell of width 2 * max_offset around the rings: uniform (by length) on their
/// edges, moved along the edge normal by a uniform offset in [-max_offset, max_offset]. This is
/// where a bound that is slightly wrong fails; uniform samples of the volume rarely land there.
inline Vec2 PointNearBoundary(const std::vector<Ring2d>& rings, double max_offset, std::mt19937_64& rng) {
  std::vector<std::pair<Vec2, Vec2>> edges;
  std::vector<double> lengths;
  for (const Ring2d& ring : rings) {
    for (std::size_t i = 0; i < ring.size(); ++i) {
      edges.emplace_back(ring[i], ring[(i + 1) % ring.size()]);
      lengths.push_back((edges.back().second - edges.back().first).norm());
    }
  }
  const auto& [a, b] = edges[std::discrete_distribution<std::size_t>(lengths.begin(), lengths.end())(rng)];
  const Vec2 along = b - a;
  const Vec2 normal = Vec2(-along.y(), along.x()).normalized();
  const double t = std::uniform_real_distribution<double>(0, 1)(rng);
  return a + t * along + std::uniform_real_distribution<double>(-max_offset, max_offset)(rng) * normal;
}

}  // namespace pushgrasp::testing
