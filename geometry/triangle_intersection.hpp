#pragma once
/// Exact intersection tests of closed triangles in space, on the double coordinates given (no
/// tolerance: touching at a single point counts). Built on the exact orientation predicates of
/// exact_predicates.hpp.

#include "geometry/mesh.hpp"

namespace pushgrasp::geometry {

/// True iff the closed triangles (a0, a1, a2) and (b0, b1, b2) share at least one point
/// (touching at a vertex, along an edge or over an area counts). Exact. Degenerate triangles are
/// the segments or points they span (zero area does not mean empty). Coplanar triangles are
/// intersected in an injective coordinate projection of their plane. For non-coplanar,
/// non-degenerate triangles the intersection is non-empty iff an edge of one meets the other
/// (the intersection lies on the planes' common line, and its ends lie on edges), so the test is
/// two plane-side rejections (Moller) and up to six closed segment-triangle tests
/// (Segura-Feito). Cost: 6 orientation tests for a typical separated pair, up to 24.
bool TrianglesIntersect(const Vec3& a0, const Vec3& a1, const Vec3& a2, const Vec3& b0, const Vec3& b1,
                        const Vec3& b2);

/// True iff p lies on the closed triangle (a, b, c) (which may be degenerate). Exact.
bool PointOnTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c);

}  // namespace pushgrasp::geometry
