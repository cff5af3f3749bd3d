#pragma once
/// Exact predicates on triangles shared by triangle_intersection.cpp and mesh_queries.cpp (the
/// crossing-parity count needs them too); for geometry's own .cpp files only.

#include "geometry/mesh.hpp"

namespace pushgrasp::geometry::internal {

/// Some of the signs are > 0 and some < 0 (zeros are neither).
inline bool MixedStrictSigns(int s0, int s1, int s2) {
  return (s0 > 0 || s1 > 0 || s2 > 0) && (s0 < 0 || s1 < 0 || s2 < 0);
}

/// Exactly collinear (or coincident): the cross product vanishes in all three components.
bool Collinear(const Vec3& a, const Vec3& b, const Vec3& c);

/// An axis whose projection is injective on the plane of the non-degenerate triangle (a, b, c):
/// one where the normal's component is non-zero, the largest in floating point first. Throws
/// std::logic_error for a degenerate triangle.
int ProjectionAxis(const Vec3& a, const Vec3& b, const Vec3& c);

/// Closed segment pq (or point) and non-degenerate triangle t, all in one plane; k projects that
/// plane injectively (ProjectionAxis).
bool CoplanarSegmentTriangle(const Vec3& p, const Vec3& q, const Vec3* const t[3], int k);

}  // namespace pushgrasp::geometry::internal
