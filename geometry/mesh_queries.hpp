#pragma once
/// Exact queries on the solids that closed triangle meshes bound: point in solid, the connected
/// components that decide containment, and the brute-force penetration test of two solids.
///
/// Semantics. A closed triangle mesh bounds a *solid*: the points whose crossing parity (the
/// number of mesh triangles a generic ray from the point crosses) is odd, together with the
/// mesh's triangles themselves. Solids are closed sets, so touching counts: two solids
/// *penetrate* iff their intersection is non-empty, even if it is a single point. Everything is
/// exact for the double coordinates given (exact_predicates.hpp).

#include <array>
#include <span>
#include <vector>

#include "geometry/mesh.hpp"

namespace pushgrasp::geometry {

/// The vertex indices of one triangle of a TriangleMesh.
using Triangle = std::array<int, 3>;

/// True iff p lies in the solid bounded by the closed mesh (vertices, triangles): on one of its
/// triangles, or at odd crossing parity. The parity is counted along a segment from p to beyond
/// the mesh's bounding box; a segment that passes exactly through an edge or vertex, or runs in a
/// triangle's plane through it, is discarded and another direction (a fixed pseudo-random
/// sequence) is tried, so the count is exact. Degenerate (zero-area) triangles take no part in the
/// parity. Precondition: the mesh is closed (TriangleMesh::IsClosed), or the parity depends on
/// the direction; indices are in range. Throws std::logic_error if 64 directions all hit an edge
/// (not seen in practice). Cost: O(triangles), two orientation tests per triangle.
bool PointInSolid(const Vec3& p, std::span<const Vec3> vertices, std::span<const Triangle> triangles);
bool PointInSolid(const Vec3& p, const TriangleMesh& mesh);

/// One vertex index per connected component of the mesh (triangles sharing a vertex index are
/// connected), the smallest index of each, ascending; vertices used by no triangle are left out.
/// When the boundaries of two solids do not meet, every component of one boundary lies wholly
/// inside or wholly outside the other solid, so these vertices decide containment.
/// O(triangles * alpha).
std::vector<int> ComponentRepresentatives(std::span<const Triangle> triangles, int vertex_count);
std::vector<int> ComponentRepresentatives(const TriangleMesh& mesh);

/// The brute-force penetration test (the oracle that faster queries are tested against): true
/// iff the closed solids bounded by `a` and `b` (same frame, closed meshes) intersect, touching
/// included: some triangle of `a` meets some triangle of `b` (TrianglesIntersect over all pairs,
/// no culling), or a component representative of one lies in the other solid (PointInSolid),
/// which covers a solid wholly inside the other. Exact. Meshes without triangles bound the empty
/// set. Precondition: both meshes pass CheckInvariants and IsClosed (not checked: this is the
/// reference). Cost: O(|a| |b|) triangle tests.
bool SolidsPenetrate(const TriangleMesh& a, const TriangleMesh& b);

}  // namespace pushgrasp::geometry
