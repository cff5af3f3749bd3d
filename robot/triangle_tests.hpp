#pragma once
/// The exact narrow phase of the penetration queries and the brute-force oracle they are tested
/// against. Everything here is exact for the double coordinates it is given: the predicates are
/// evaluated with a floating-point filter and fall back to exact expansion arithmetic (Shewchuk)
/// where the filter cannot decide, so touching (a zero determinant) is decided exactly, not up to
/// a tolerance. The only assumption is that no product of coordinate differences underflows
/// (coordinates of robots and scenes in metres are nowhere near 1e-150).
///
/// Semantics. A closed triangle mesh bounds a *solid*: the points whose crossing parity (the
/// number of mesh triangles a generic ray from the point crosses) is odd, together with the
/// mesh's triangles themselves. Solids are closed sets, so touching counts: two solids
/// *penetrate* iff their intersection is non-empty, even if it is a single point. The planner
/// treats a start in contact separately; everything else treats contact as collision.
///
/// CollisionWorld (collision_world.hpp) makes its final decision with exactly these functions on
/// exactly the same coordinates, so it agrees with SolidsPenetrate bit for bit.

#include <Eigen/Core>
#include <array>
#include <span>
#include <vector>

#include "geometry/mesh.hpp"

namespace pushgrasp::robot {

using geometry::TriangleMesh;
using geometry::Vec3;
using Triangle = std::array<int, 3>;

/// Exact sign (-1, 0, +1) of (b - a) x (c - a) . (d - a): +1 when d lies on the side the normal
/// of the counter-clockwise triangle (a, b, c) points to, 0 when the four points are coplanar.
/// Cost: about 20 flops unless the points are (nearly) coplanar; then an exact evaluation of up
/// to 192 terms.
int Orient3d(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d);

/// Exact sign of (b - a) x (c - a): +1 when (a, b, c) turn counter-clockwise, 0 when collinear.
int Orient2d(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c);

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

/// THE ORACLE. True iff the closed solids bounded by `a` and `b` (same frame, closed meshes)
/// intersect, touching included: some triangle of `a` meets some triangle of `b`
/// (TrianglesIntersect over all pairs, no culling), or a component representative of one lies in
/// the other solid (PointInSolid), which covers a solid wholly inside the other. Exact. Meshes
/// without triangles bound the empty set. Precondition: both meshes pass CheckInvariants and
/// IsClosed (not checked: this is the brute-force reference). Cost: O(|a| |b|) triangle tests.
bool SolidsPenetrate(const TriangleMesh& a, const TriangleMesh& b);

}  // namespace pushgrasp::robot
