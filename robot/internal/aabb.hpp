#pragma once
/// Closed axis-aligned boxes in double precision for the culling stages of CollisionWorld: exact
/// comparisons, no widening (callers widen where rounding needs it).

#include <algorithm>
#include <limits>
#include <span>

#include "geometry/mesh.hpp"

namespace pushgrasp::robot::internal {

using geometry::Vec3;

/// A closed axis-aligned box: lo[i] <= x[i] <= hi[i].
struct Box {
  double lo[3];
  double hi[3];
};

/// The box of a triangle's vertices, exactly.
inline Box BoxOf(const Vec3& a, const Vec3& b, const Vec3& c) {
  Box box;
  for (int i = 0; i < 3; ++i) {
    box.lo[i] = std::min({a[i], b[i], c[i]});
    box.hi[i] = std::max({a[i], b[i], c[i]});
  }
  return box;
}

/// The smallest box containing every box; lo = +inf and hi = -inf (meeting nothing) for none.
inline Box BoundingBox(std::span<const Box> boxes) {
  Box box;
  for (int i = 0; i < 3; ++i) {
    box.lo[i] = std::numeric_limits<double>::infinity();
    box.hi[i] = -std::numeric_limits<double>::infinity();
  }
  for (const Box& b : boxes) {
    for (int i = 0; i < 3; ++i) {
      box.lo[i] = std::min(box.lo[i], b.lo[i]);
      box.hi[i] = std::max(box.hi[i], b.hi[i]);
    }
  }
  return box;
}

/// The closed boxes share a point.
inline bool Overlap(const Box& a, const Box& b) {
  return a.lo[0] <= b.hi[0] && b.lo[0] <= a.hi[0] && a.lo[1] <= b.hi[1] && b.lo[1] <= a.hi[1] &&
         a.lo[2] <= b.hi[2] && b.lo[2] <= a.hi[2];
}

inline bool Contains(const Box& b, const Vec3& p) {
  return b.lo[0] <= p[0] && p[0] <= b.hi[0] && b.lo[1] <= p[1] && p[1] <= b.hi[1] && b.lo[2] <= p[2] &&
         p[2] <= b.hi[2];
}

/// The common part of two boxes (lo > hi somewhere if they do not overlap).
inline Box Intersection(const Box& a, const Box& b) {
  Box box;
  for (int i = 0; i < 3; ++i) {
    box.lo[i] = std::max(a.lo[i], b.lo[i]);
    box.hi[i] = std::min(a.hi[i], b.hi[i]);
  }
  return box;
}

/// Squared distance from p to the closed box (0 inside).
inline double SquaredDistance(const Box& b, const Vec3& p) {
  double sum = 0.0;
  for (int i = 0; i < 3; ++i) {
    const double d = std::max({b.lo[i] - p[i], 0.0, p[i] - b.hi[i]});
    sum += d * d;
  }
  return sum;
}

}  // namespace pushgrasp::robot::internal
