#pragma once
/// PolygonSet: an exact, regularised planar point set bounded by straight edges (a finite union of
/// polygons with holes), on CGAL's Exact_predicates_exact_constructions_kernel.
///
/// Every operation here is exact unless its comment says "bound": then it says which side (inner
/// or outer, see DESIGN.md section 3) its approximation lies on. Values are immutable and share
/// their representation, so copies are cheap. CGAL types stay out of this header: the heavy
/// instantiations live in polygon_set.cpp (Booleans) and minkowski.cpp (sums, offsets).
///
/// Conversions to and from double happen only at the named boundaries: the From*() factories
/// (each double is converted to an exact rational without rounding) and ToDoubles()/Area()/
/// Bounds() (rounded to nearest).

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "geometry/planar.hpp"
#include "geometry/rigid_transform.hpp"
#include "geometry/rotation.hpp"

namespace pushgrasp::geometry {

namespace internal {
struct PolygonSetImpl;
struct PolygonSetAccess;
}  // namespace internal

class PolygonSet {
 public:
  /// The empty set.
  PolygonSet();

  /// The region bounded by one simple ring (either orientation). Consecutive repeated vertices and
  /// collinear vertices are removed first. Throws InvalidGeometry naming the problem when the ring
  /// has a non-finite coordinate, fewer than three distinct vertices, zero area, or crossing or
  /// overlapping edges (self-intersection). Cost O(n log n).
  static PolygonSet FromRing(const Ring2d& ring);
  /// Outer ring minus its holes. Each ring is validated as in FromRing; each hole must lie inside
  /// the outer ring (InvalidGeometry otherwise). Holes may touch or overlap each other.
  static PolygonSet FromPolygon(const PolygonWithHoles2d& polygon);
  /// The union of several polygons with holes (they may overlap or touch).
  static PolygonSet FromPolygons(const std::vector<PolygonWithHoles2d>& polygons);
  /// The closed axis-aligned rectangle [min, max]. Precondition: min < max componentwise.
  static PolygonSet Rectangle(const Vec2& min, const Vec2& max);
  /// A regular-ish `sides`-gon bounding the disk of `radius` about `centre`: kOuter circumscribes
  /// the disk (contains it), kInner is inscribed in it (contained). Vertex directions are rational
  /// rotations, so the polygon is exact and the bound holds exactly. Max gap to the circle:
  /// radius * (1/cos(pi/sides) - 1) for kOuter, radius * (1 - cos(pi/sides)) for kInner.
  static PolygonSet Disk(const Vec2& centre, double radius, int sides, Bound bound);
  /// The axis-aligned ellipse with semi-axes (a, b), bounded as in Disk() (an affine image of it).
  static PolygonSet Ellipse(const Vec2& centre, double a, double b, int sides, Bound bound);

  bool IsEmpty() const;
  /// Number of polygons with holes in the canonical decomposition.
  std::size_t NumPolygons() const;
  /// Total number of vertices over all boundaries.
  std::size_t NumVertices() const;
  /// True iff the set is one convex polygon without holes.
  bool IsConvexPolygon() const;

  /// The union of many sets in one sweep (faster than repeated Union). Exact.
  static PolygonSet UnionOf(const std::vector<PolygonSet>& sets);

  // Boolean operations (exact, regularised).
  PolygonSet Union(const PolygonSet& other) const;
  PolygonSet Intersection(const PolygonSet& other) const;
  PolygonSet Difference(const PolygonSet& other) const;
  PolygonSet SymmetricDifference(const PolygonSet& other) const;

  /// other ⊆ this (exact). Convex pieces of `other` take a fast path (edge/interior separation
  /// tests with bounding-box pruning, O(n_other * k) for k nearby edges); others a difference.
  bool Contains(const PolygonSet& other) const;
  /// The interiors intersect (touching along edges or at points does not count). Exact. Pairs of
  /// hole-free polygons are decided by their edges (a proper crossing, or no contact and a vertex
  /// inside); only touching pairs and polygons with holes take a Boolean intersection.
  bool Intersects(const PolygonSet& other) const;
  /// p lies in the closed set (boundary included). Exact for the double point p.
  bool ContainsPoint(const Vec2& p) const;
  /// Exact set equality.
  bool operator==(const PolygonSet& other) const;

  /// Area, computed exactly then rounded to double.
  double Area() const;
  /// A box containing the set (each coordinate rounded outward). Empty box for the empty set.
  Box2d Bounds() const;

  // Rigid motions (exact).
  PolygonSet Translated(const Vec2& offset) const;
  PolygonSet Rotated(const Rotation2& rotation) const;  ///< about the origin
  PolygonSet Transformed(const RigidTransform2& transform) const;
  /// The point reflection -P = { -p : p in P }.
  PolygonSet Reflected() const;
  /// The mirror image across the y axis, (x, y) -> (-x, y) (exact).
  PolygonSet MirroredX() const;

  /// The convex hull (exact).
  PolygonSet ConvexHull() const;
  /// The convex hull of the set translated by `from` and by `to`: what a convex set sweeps moving
  /// straight from one offset to the other (exact, no Boolean operation).
  PolygonSet SweptHull(const Vec2& from, const Vec2& to) const;
  /// The convex hull of points (exact). Throws InvalidGeometry if they are all collinear.
  static PolygonSet ConvexHullOf(const std::vector<Vec2>& points);
  /// The Minkowski sum P ⊕ Q = { p + q } (exact), pair by pair of polygons: convex pairs by an
  /// O(n + m) edge merge, hole-free pairs by CGAL's full convolution, polygons with holes by
  /// subtracting the hole erosions; one union at the end. (Not CGAL's reduced convolution,
  /// which drops holes in CGAL 5.5: see minkowski.cpp.)
  PolygonSet MinkowskiSum(const PolygonSet& other) const;
  /// The erosion P ⊖ K = { x : x + K ⊆ P } (exact): for each convex piece K_j of K,
  /// (P - k0) minus ⋃_e (e ⊕ -K_j) over P's boundary edges, intersected over the pieces. K need
  /// not contain the origin. Precondition: K non-empty.
  PolygonSet ErodedBy(const PolygonSet& k) const;
  /// Bound on P ⊕ disk(r): kOuter uses the circumscribed polygon (result contains the true
  /// offset), kInner the inscribed one (result inside it). r >= 0.
  PolygonSet DilatedByDisk(double radius, Bound bound, int sides = 32) const;
  /// Bound on P ⊖ disk(r): kInner erodes by the circumscribed polygon (result inside the true
  /// erosion), kOuter by the inscribed one (result contains it). r >= 0.
  PolygonSet ErodedByDisk(double radius, Bound bound, int sides = 32) const;

  /// The polygons rounded to doubles: outer rings counter-clockwise, holes clockwise.
  std::vector<PolygonWithHoles2d> ToDoubles() const;
  /// A readable serialisation (17 significant digits) for error messages and regression files.
  std::string Describe() const;
  /// Throws std::logic_error if the representation is broken (a ring wrongly oriented or with
  /// fewer than three vertices, a hole vertex outside its polygon). Cost O(n * holes).
  void CheckInvariants() const;

 private:
  friend struct internal::PolygonSetAccess;
  explicit PolygonSet(std::shared_ptr<const internal::PolygonSetImpl> impl);
  std::shared_ptr<const internal::PolygonSetImpl> impl_;
};

/// Outer bound of the area swept by the convex footprint F (given in its own frame) rotated about
/// the origin through every angle in [theta_lo, theta_hi]: the union over consecutive rational
/// rotations R_j (covering the interval) of hull(R_j F, R_{j+1} F, T_j), where T_j are the
/// intersections of the tangents to each vertex's arc at its two ends, which contain the arcs.
/// Steps are chosen so the radial overshoot is at most `tolerance` metres. Exact construction;
/// the true swept set is contained in the result. Preconditions: F convex, theta_lo <= theta_hi.
PolygonSet RotationSweepOuter(const PolygonSet& footprint, double theta_lo, double theta_hi,
                              double tolerance = 2e-4);
/// The convex pieces hull(R_j F, R_{j+1} F, T_j) of RotationSweepOuter, not yet united: summing
/// a set with each convex piece takes the fast convex path.
std::vector<PolygonSet> RotationSweepPiecesOuter(const PolygonSet& footprint, double theta_lo, double theta_hi,
                                                 double tolerance = 2e-4);

}  // namespace pushgrasp::geometry
