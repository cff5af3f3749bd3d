#pragma once
/// Plain double-precision planar types: the boundary where exact geometry meets the outside
/// world (files, drawing, sampling). Nothing here is exact; see polygon_set.hpp for that.

#include <Eigen/Core>
#include <limits>
#include <vector>

namespace pushgrasp::geometry {

/// A point or vector in the plane, metres.
using Vec2 = Eigen::Vector2d;

/// A closed polygonal chain given by its vertices (the closing edge is implicit).
using Ring2d = std::vector<Vec2>;

/// A polygon with holes in double coordinates: outer boundary counter-clockwise, holes clockwise
/// (as produced by PolygonSet::ToDoubles; inputs may use either orientation).
struct PolygonWithHoles2d {
  Ring2d outer;
  std::vector<Ring2d> holes;
};

/// Axis-aligned box; empty when min > max.
struct Box2d {
  Vec2 min{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
  Vec2 max{-std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};

  bool IsEmpty() const { return min.x() > max.x() || min.y() > max.y(); }
  void Extend(const Vec2& p) {
    min = min.cwiseMin(p);
    max = max.cwiseMax(p);
  }
  void Extend(const Box2d& b) {
    if (b.IsEmpty()) return;
    Extend(b.min);
    Extend(b.max);
  }
  Vec2 Size() const { return IsEmpty() ? Vec2::Zero() : Vec2(max - min); }
};

/// Which side of the true set an approximation lies on (DESIGN.md section 3).
/// kOuter: a superset (occupancy, uncertainty, swept volumes, NGRs).
/// kInner: a subset (capture regions, goal regions, stable poses).
enum class Bound { kInner, kOuter };

}  // namespace pushgrasp::geometry
