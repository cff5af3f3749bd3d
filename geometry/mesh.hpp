#pragma once
/// 3D triangle meshes in double precision and the extruded prisms that model objects, walls and
/// swept hands in 3D. CGAL stays inside mesh.cpp.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <vector>

#include "geometry/planar.hpp"

namespace pushgrasp::geometry {

/// A point or vector in space, metres.
using Vec3 = Eigen::Vector3d;

/// An indexed triangle mesh; a triangle's vertices are counter-clockwise seen from the side its
/// normal points to (outward for a solid).
struct TriangleMesh {
  std::vector<Vec3> vertices;
  std::vector<std::array<int, 3>> triangles;

  /// Axis-aligned bounding box of the vertices (all of them, used or not); empty when there are
  /// none. O(vertices).
  Eigen::AlignedBox3d Bounds() const;

  /// Signed enclosed volume by the divergence theorem, sum of det(a - c, b - c, d - c) / 6 over
  /// triangles (a, b, d) with c the bounding-box centre; positive for a closed outward-oriented
  /// mesh. Meaningful only when IsClosed(). Precondition: CheckInvariants() passes. O(triangles).
  double SignedVolume() const;

  /// True when every undirected edge is used by exactly two triangles, once in each direction
  /// (so the orientation is consistent); true for a mesh without triangles. Combinatorial only:
  /// does not detect self-intersections. Precondition: CheckInvariants() passes.
  /// O(triangles log triangles).
  bool IsClosed() const;

  /// This mesh with every vertex mapped by `X_BA` (A = this mesh's frame); if the linear part is a
  /// reflection the triangles are rewound so that outward stays outward. O(size).
  TriangleMesh Transformed(const Eigen::Isometry3d& X_BA) const;

  /// Adds `other`'s vertices and triangles (indices shifted) to this mesh. O(size of other).
  void Append(const TriangleMesh& other);

  /// Throws std::logic_error naming the triangle (or vertex) if a triangle index is out of range,
  /// a triangle repeats an index, or a vertex is not finite. O(size).
  void CheckInvariants() const;
};

/// The solid footprint x [z0, z1]: an extrusion of planar polygons (with holes) along z.
struct Prism {
  /// Validates and stores the prism. Throws std::invalid_argument naming the values unless z0 and
  /// z1 are finite and z0 < z1.
  Prism(std::vector<PolygonWithHoles2d> footprint_in, double z0_in, double z1_in);

  /// Throws std::invalid_argument naming the values unless z0 and z1 are finite and z0 < z1
  /// (fields are public, so PrismMesh re-checks). O(1).
  void CheckInvariants() const;

  /// Polygons with pairwise disjoint interiors (as from PolygonSet::ToDoubles); rings may be
  /// clockwise or counter-clockwise.
  std::vector<PolygonWithHoles2d> footprint;
  double z0;
  double z1;
};

/// A closed, outward-oriented triangle mesh of the prism: caps triangulated by a constrained
/// Delaunay triangulation with the holes left out, and a wall quad (two triangles) per boundary
/// edge, hole walls facing into the hole; where the footprint is pinched (a hole touching the
/// outer ring at a vertex) the vertex is duplicated so that the mesh stays edge-manifold. Each
/// footprint polygon becomes its own closed shell, so volumes add; overlapping polygons are not
/// merged. Represents the prism itself (up to rounding), not a bound.
/// Throws std::invalid_argument (with the polygon's coordinates) if a ring has fewer than three
/// distinct vertices or a non-finite vertex, rings cross, or a hole is not inside its outer ring.
/// O(n log n) in the number of ring vertices.
TriangleMesh PrismMesh(const Prism& prism);

/// The box [-h, h] (componentwise) as 8 vertices and 12 outward triangles; exact, not a bound.
/// Throws std::invalid_argument unless every half extent is finite and > 0. O(1).
TriangleMesh BoxMesh(const Vec3& half_extents);

/// A `sides`-gon prism about the z axis, z in [-half_height, half_height], approximating the
/// cylinder of `radius`: for Bound::kOuter the polygon circumscribes the circle (apothem =
/// radius, a superset of the cylinder); for Bound::kInner it is inscribed (vertices on the
/// circle, a subset). Throws std::invalid_argument unless radius and half_height are finite and
/// > 0 and sides >= 3. O(sides).
TriangleMesh CylinderMesh(double radius, double half_height, int sides, Bound bound);

}  // namespace pushgrasp::geometry
