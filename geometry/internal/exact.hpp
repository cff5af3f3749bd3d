#pragma once
/// Internal: the exact CGAL types behind PolygonSet and RigidTransform2. Include only from
/// geometry/*.cpp; it pulls in CGAL's kernel (the Boolean-operation headers stay in the .cpp
/// files that instantiate them).

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Polygon_2.h>
#include <CGAL/Polygon_with_holes_2.h>

#include <CGAL/Bbox_2.h>

#include <memory>
#include <mutex>
#include <vector>

#include "geometry/polygon_set.hpp"
#include "geometry/rigid_transform.hpp"
#include "geometry/rotation.hpp"

namespace pushgrasp::geometry::internal {

using Kernel = CGAL::Exact_predicates_exact_constructions_kernel;
using FT = Kernel::FT;
using Point = Kernel::Point_2;
using Vector = Kernel::Vector_2;
using Polygon = CGAL::Polygon_2<Kernel>;
using Pwh = CGAL::Polygon_with_holes_2<Kernel>;

/// Canonical representation: polygons with pairwise disjoint interiors, outer boundaries
/// counter-clockwise, holes clockwise (CGAL's Polygon_set_2 output convention).
struct PolygonSetImpl {
  std::vector<Pwh> polygons;

  /// A boundary edge with its (conservative, interval-based) bounding box.
  struct Edge {
    CGAL::Bbox_2 box;
    const Point* source;
    const Point* target;
  };
  /// Every boundary edge (outer and holes), computed once on first use: containment queries scan
  /// these boxes instead of re-deriving them from lazy exact points each time.
  const std::vector<Edge>& Edges() const {
    std::call_once(edges_once_, [this] {
      auto add_ring = [this](const Polygon& ring) {
        for (std::size_t i = 0; i < ring.size(); ++i) {
          const Point& a = ring[i];
          const Point& b = ring[(i + 1) % ring.size()];
          edges_.push_back({a.bbox() + b.bbox(), &a, &b});
        }
      };
      for (const Pwh& pwh : polygons) {
        add_ring(pwh.outer_boundary());
        for (const Polygon& h : pwh.holes()) add_ring(h);
      }
    });
    return edges_;
  }

 private:
  mutable std::once_flag edges_once_;
  mutable std::vector<Edge> edges_;
};

struct RigidTransformImpl {
  FT cos{1}, sin{0};  ///< exactly on the unit circle
  FT tx{0}, ty{0};

  Point Apply(const Point& p) const {
    return Point(cos * p.x() - sin * p.y() + tx, sin * p.x() + cos * p.y() + ty);
  }
};

/// Exact (cos, sin) of a rational rotation.
inline void ExactCosSin(const Rotation2& r, FT* c, FT* s) {
  const FT t = FT(r.Tangent());  // exact: a dyadic rational
  const FT den = FT(1) + t * t;
  FT cc = (FT(1) - t * t) / den, ss = FT(2) * t / den;
  for (int q = 0; q < r.quarter_turns(); ++q) {
    FT next_c = -ss;
    ss = cc;
    cc = next_c;
  }
  *c = cc;
  *s = ss;
}

inline Point ToPoint(const Vec2& p) { return Point(p.x(), p.y()); }
inline Vec2 ToVec2(const Point& p) { return {CGAL::to_double(p.x()), CGAL::to_double(p.y())}; }

struct PolygonSetAccess {
  static PolygonSet Make(std::vector<Pwh> polygons) {
    auto impl = std::make_shared<PolygonSetImpl>();
    impl->polygons = std::move(polygons);
    PolygonSet result(std::move(impl));
#if PUSHGRASP_EXPENSIVE_CHECKS
    result.CheckInvariants();
#endif
    return result;
  }
  static const std::vector<Pwh>& Polygons(const PolygonSet& s) { return s.impl_->polygons; }
};

/// Applies f to every vertex of every boundary, returning a new canonical list. f must be an
/// orientation-preserving injective map (a rigid motion, a translation or a positive scaling).
template <class F>
std::vector<Pwh> MapVertices(const std::vector<Pwh>& polygons, F f) {
  std::vector<Pwh> out;
  out.reserve(polygons.size());
  auto map_ring = [&](const Polygon& ring) {
    Polygon mapped;
    for (const Point& p : ring.vertices()) mapped.push_back(f(p));
    return mapped;
  };
  for (const Pwh& pwh : polygons) {
    std::vector<Polygon> holes;
    for (const Polygon& h : pwh.holes()) holes.push_back(map_ring(h));
    out.emplace_back(map_ring(pwh.outer_boundary()), holes.begin(), holes.end());
  }
  return out;
}

/// The union of arbitrary polygons with holes (overlapping allowed), canonicalised.
std::vector<Pwh> UnionOf(const std::vector<Pwh>& polygons);

/// Minkowski sum of two convex counter-clockwise polygons by merging their edge sequences.
Polygon ConvexMinkowskiSum(const Polygon& a, const Polygon& b);

}  // namespace pushgrasp::geometry::internal
