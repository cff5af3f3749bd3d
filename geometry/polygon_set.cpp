// PolygonSet: construction, validation, queries and rigid motions. The Boolean operations, which
// instantiate CGAL's arrangement machinery, are in polygon_set_booleans.cpp.

#include "geometry/polygon_set.hpp"

#include <CGAL/Bbox_2.h>
#include <CGAL/convex_hull_2.h>

#include <cmath>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include "geometry/errors/invalid_geometry.hpp"
#include "geometry/internal/exact.hpp"

namespace pushgrasp::geometry {

using internal::FT;
using internal::Point;
using internal::Polygon;
using internal::PolygonSetAccess;
using internal::Pwh;

namespace {

std::string FormatPoint(const Vec2& p) {
  std::ostringstream out;
  out << std::setprecision(17) << '(' << p.x() << ", " << p.y() << ')';
  return out.str();
}

/// Cleans and validates one ring; `what` names it in messages ("ring", "hole 1").
Polygon ValidatedRing(const Ring2d& ring, const std::string& what) {
  for (std::size_t i = 0; i < ring.size(); ++i) {
    if (!std::isfinite(ring[i].x()) || !std::isfinite(ring[i].y())) {
      throw InvalidGeometry(what + ": vertex " + std::to_string(i) + " has a non-finite coordinate " +
                            FormatPoint(ring[i]));
    }
  }
  // Vertices with their input indices, so that messages point into the caller's data.
  std::vector<std::pair<Point, std::size_t>> v;
  for (std::size_t i = 0; i < ring.size(); ++i) {
    Point p = internal::ToPoint(ring[i]);
    if (v.empty() || v.back().first != p) v.emplace_back(p, i);
  }
  while (v.size() > 1 && v.front().first == v.back().first) v.pop_back();
  // Remove collinear vertices (including zero-area spikes) until none is left.
  bool changed = true;
  while (changed && v.size() >= 3) {
    changed = false;
    for (std::size_t i = 0; i < v.size() && v.size() >= 3; ++i) {
      const Point& prev = v[(i + v.size() - 1) % v.size()].first;
      const Point& next = v[(i + 1) % v.size()].first;
      if (CGAL::collinear(prev, v[i].first, next)) {
        v.erase(v.begin() + static_cast<std::ptrdiff_t>(i));
        changed = true;
        --i;
      }
    }
  }
  if (v.size() < 3) {
    throw InvalidGeometry(what + ": zero area (fewer than three non-collinear vertices among " +
                          std::to_string(ring.size()) + ")");
  }
  Polygon polygon;
  for (const auto& [p, index] : v) polygon.push_back(p);
  if (!polygon.is_simple()) {
    // Name the first pair of non-adjacent edges that meet (only on this error path: O(n^2)).
    const std::size_t n = v.size();
    for (std::size_t i = 0; i < n; ++i) {
      for (std::size_t j = i + 1; j < n; ++j) {
        if (j == i + 1 || (i == 0 && j == n - 1)) continue;
        internal::Kernel::Segment_2 a(v[i].first, v[(i + 1) % n].first);
        internal::Kernel::Segment_2 b(v[j].first, v[(j + 1) % n].first);
        if (CGAL::do_intersect(a, b)) {
          throw InvalidGeometry(what + ": self-intersecting: edge " + std::to_string(v[i].second) +
                                "-" + std::to_string(v[(i + 1) % n].second) + " meets edge " +
                                std::to_string(v[j].second) + "-" + std::to_string(v[(j + 1) % n].second) +
                                " (from " + FormatPoint(internal::ToVec2(v[i].first)) + ")");
        }
      }
    }
    throw InvalidGeometry(what + ": self-intersecting");
  }
  if (polygon.is_clockwise_oriented()) polygon.reverse_orientation();
  return polygon;
}

CGAL::Bbox_2 BboxOf(const std::vector<Pwh>& polygons) {
  CGAL::Bbox_2 box;
  for (const Pwh& pwh : polygons) box += pwh.outer_boundary().bbox();
  return box;
}

bool IsConvexRing(const Polygon& ring) { return ring.size() >= 3 && ring.is_convex(); }

}  // namespace

PolygonSet::PolygonSet() : impl_(std::make_shared<internal::PolygonSetImpl>()) {}
PolygonSet::PolygonSet(std::shared_ptr<const internal::PolygonSetImpl> impl) : impl_(std::move(impl)) {}

PolygonSet PolygonSet::FromRing(const Ring2d& ring) {
  return PolygonSetAccess::Make({Pwh(ValidatedRing(ring, "ring"))});
}

PolygonSet PolygonSet::FromPolygon(const PolygonWithHoles2d& polygon) {
  const PolygonSet outer = PolygonSetAccess::Make({Pwh(ValidatedRing(polygon.outer, "outer ring"))});
  PolygonSet holes;
  for (std::size_t i = 0; i < polygon.holes.size(); ++i) {
    const std::string what = "hole " + std::to_string(i);
    PolygonSet hole = PolygonSetAccess::Make({Pwh(ValidatedRing(polygon.holes[i], what))});
    if (!outer.Contains(hole)) throw InvalidGeometry(what + ": not inside the outer ring");
    holes = holes.Union(hole);
  }
  return holes.IsEmpty() ? outer : outer.Difference(holes);
}

PolygonSet PolygonSet::FromPolygons(const std::vector<PolygonWithHoles2d>& polygons) {
  PolygonSet result;
  for (std::size_t i = 0; i < polygons.size(); ++i) {
    try {
      result = result.Union(FromPolygon(polygons[i]));
    } catch (const InvalidGeometry& e) {
      throw InvalidGeometry("polygon " + std::to_string(i) + ", " + e.what());
    }
  }
  return result;
}

PolygonSet PolygonSet::Rectangle(const Vec2& min, const Vec2& max) {
  if (!(min.x() < max.x() && min.y() < max.y())) {
    throw std::invalid_argument("PolygonSet::Rectangle: need min < max, got min " + FormatPoint(min) +
                                " max " + FormatPoint(max));
  }
  return FromRing({min, {max.x(), min.y()}, max, {min.x(), max.y()}});
}

namespace {
/// Exact unit vectors at the rational rotations nearest 2*pi*j/sides.
std::vector<std::pair<FT, FT>> UnitDirections(int sides) {
  std::vector<std::pair<FT, FT>> dirs;
  for (int j = 0; j < sides; ++j) {
    FT c, s;
    internal::ExactCosSin(Rotation2::Nearest(2 * M_PI * j / sides), &c, &s);
    dirs.emplace_back(c, s);
  }
  return dirs;
}
}  // namespace

PolygonSet PolygonSet::Ellipse(const Vec2& centre, double a, double b, int sides, Bound bound) {
  if (!(a > 0 && b > 0 && std::isfinite(a) && std::isfinite(b)) || sides < 3 || !centre.allFinite()) {
    throw std::invalid_argument("PolygonSet::Ellipse: need finite a, b > 0 and sides >= 3, got a=" +
                                std::to_string(a) + " b=" + std::to_string(b) +
                                " sides=" + std::to_string(sides));
  }
  const auto dirs = UnitDirections(sides);
  const FT cx(centre.x()), cy(centre.y()), fa(a), fb(b);
  Polygon ring;
  for (int j = 0; j < sides; ++j) {
    const auto& [c0, s0] = dirs[j];
    FT ux = c0, uy = s0;
    if (bound == Bound::kOuter) {
      // The tangents to the unit circle at u_j and u_{j+1} meet at (u_j + u_{j+1}) / (1 + u_j.u_{j+1}).
      const auto& [c1, s1] = dirs[(j + 1) % sides];
      const FT den = FT(1) + c0 * c1 + s0 * s1;
      ux = (c0 + c1) / den;
      uy = (s0 + s1) / den;
    }
    ring.push_back(Point(cx + fa * ux, cy + fb * uy));
  }
  return PolygonSetAccess::Make({Pwh(ring)});
}

PolygonSet PolygonSet::Disk(const Vec2& centre, double radius, int sides, Bound bound) {
  return Ellipse(centre, radius, radius, sides, bound);
}

bool PolygonSet::IsEmpty() const { return impl_->polygons.empty(); }
std::size_t PolygonSet::NumPolygons() const { return impl_->polygons.size(); }

std::size_t PolygonSet::NumVertices() const {
  std::size_t n = 0;
  for (const Pwh& pwh : impl_->polygons) {
    n += pwh.outer_boundary().size();
    for (const Polygon& h : pwh.holes()) n += h.size();
  }
  return n;
}

bool PolygonSet::IsConvexPolygon() const {
  return impl_->polygons.size() == 1 && !impl_->polygons[0].has_holes() &&
         IsConvexRing(impl_->polygons[0].outer_boundary());
}

namespace {

/// Does the closed segment [e0, e1] meet the interior of the convex CCW polygon a? Exact: by the
/// separating axis theorem in the plane, interiors-disjoint is witnessed by the line of an edge of
/// a (segment in its closed outer half-plane) or by the segment's own line (a on one closed side).
bool SegmentMeetsConvexInterior(const Point& e0, const Point& e1, const Polygon& a) {
  const std::size_t n = a.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Point& p = a[i];
    const Point& q = a[(i + 1) % n];
    if (CGAL::orientation(p, q, e0) != CGAL::LEFT_TURN && CGAL::orientation(p, q, e1) != CGAL::LEFT_TURN) {
      return false;
    }
  }
  bool any_left = false, any_right = false;
  for (const Point& p : a.vertices()) {
    const CGAL::Orientation o = CGAL::orientation(e0, e1, p);
    any_left |= o == CGAL::LEFT_TURN;
    any_right |= o == CGAL::RIGHT_TURN;
  }
  return any_left && any_right;
}

/// Closed point membership in one polygon with holes.
bool PwhContainsPoint(const Pwh& pwh, const Point& p) {
  if (pwh.outer_boundary().bounded_side(p) == CGAL::ON_UNBOUNDED_SIDE) return false;
  for (const Polygon& h : pwh.holes()) {
    if (h.bounded_side(p) == CGAL::ON_BOUNDED_SIDE) return false;
  }
  return true;
}

/// a (convex, CCW) ⊆ set. If no boundary edge of `set` meets int(a), then int(a) lies wholly
/// inside or wholly outside the set; an interior point of a (its vertex centroid) decides.
bool ConvexPolygonInside(const Polygon& a, const internal::PolygonSetImpl& set) {
  const CGAL::Bbox_2 box = a.bbox();
  for (const internal::PolygonSetImpl::Edge& e : set.Edges()) {
    if (CGAL::do_overlap(box, e.box) && SegmentMeetsConvexInterior(*e.source, *e.target, a)) return false;
  }
  FT sx = 0, sy = 0;
  for (const Point& p : a.vertices()) {
    sx += p.x();
    sy += p.y();
  }
  const Point centroid(sx / FT(static_cast<int>(a.size())), sy / FT(static_cast<int>(a.size())));
  for (const Pwh& pwh : set.polygons) {
    if (PwhContainsPoint(pwh, centroid)) return true;
  }
  return false;
}

}  // namespace

bool PolygonSet::Contains(const PolygonSet& other) const {
  std::vector<Pwh> rest;
  for (const Pwh& pwh : other.impl_->polygons) {
    if (!pwh.has_holes() && IsConvexRing(pwh.outer_boundary())) {
      if (!ConvexPolygonInside(pwh.outer_boundary(), *impl_)) return false;
    } else {
      rest.push_back(pwh);
    }
  }
  return rest.empty() || PolygonSetAccess::Make(std::move(rest)).Difference(*this).IsEmpty();
}

namespace {

/// Whether segments ab and cd cross properly: in one point inside both, each strictly crossing
/// the other's line.
bool CrossProperly(const Point& a, const Point& b, const Point& c, const Point& d) {
  const CGAL::Orientation c_side = CGAL::orientation(a, b, c), d_side = CGAL::orientation(a, b, d);
  if (c_side == CGAL::COLLINEAR || d_side == CGAL::COLLINEAR || c_side == d_side) return false;
  const CGAL::Orientation a_side = CGAL::orientation(c, d, a), b_side = CGAL::orientation(c, d, b);
  return a_side != CGAL::COLLINEAR && b_side != CGAL::COLLINEAR && a_side != b_side;
}

/// A simple ring's edges with their boxes.
struct RingEdges {
  CGAL::Bbox_2 box;
  std::vector<CGAL::Bbox_2> boxes;  ///< boxes[i]: edge (ring[i], ring[i + 1])

  explicit RingEdges(const Polygon& ring) : box(ring.bbox()) {
    boxes.reserve(ring.size());
    for (std::size_t i = 0; i < ring.size(); ++i) boxes.push_back(ring[i].bbox() + ring[(i + 1) % ring.size()].bbox());
  }
};

enum class Overlap { kNo, kYes, kUndecided };

/// Whether the interiors of two simple polygons (no holes) meet, decided without Booleans when
/// their boundaries cross properly (then, near the crossing, each interior fills a half-disc on
/// its side of its edge, and the two half-discs overlap) or do not meet at all (then one lies
/// inside the other or they are apart, and a vertex of each decides). Boundaries that only
/// touch (shared vertices, collinear overlaps) are left undecided.
Overlap SimplePolygonsOverlap(const Polygon& a, const RingEdges& a_edges, const Polygon& b, const RingEdges& b_edges) {
  bool touch = false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (!CGAL::do_overlap(a_edges.boxes[i], b_edges.box)) continue;
    const Point& a0 = a[i];
    const Point& a1 = a[(i + 1) % a.size()];
    for (std::size_t j = 0; j < b.size(); ++j) {
      if (!CGAL::do_overlap(a_edges.boxes[i], b_edges.boxes[j])) continue;
      const Point& b0 = b[j];
      const Point& b1 = b[(j + 1) % b.size()];
      if (CrossProperly(a0, a1, b0, b1)) return Overlap::kYes;
      touch = touch || CGAL::do_intersect(internal::Kernel::Segment_2(a0, a1), internal::Kernel::Segment_2(b0, b1));
    }
  }
  if (touch) return Overlap::kUndecided;
  const bool nested = b.bounded_side(a[0]) == CGAL::ON_BOUNDED_SIDE || a.bounded_side(b[0]) == CGAL::ON_BOUNDED_SIDE;
  return nested ? Overlap::kYes : Overlap::kNo;
}

}  // namespace

bool PolygonSet::Intersects(const PolygonSet& other) const {
  if (IsEmpty() || other.IsEmpty()) return false;
  if (!CGAL::do_overlap(BboxOf(impl_->polygons), BboxOf(other.impl_->polygons))) return false;
  // Interiors meet iff those of some pair of polygons (with holes) do: pairs apart by their
  // boxes are skipped, pairs of simple polygons mostly decided by their edges, and only the rest
  // go to the Boolean intersection.
  std::vector<RingEdges> theirs;
  theirs.reserve(other.impl_->polygons.size());
  for (const Pwh& q : other.impl_->polygons) theirs.emplace_back(q.outer_boundary());
  for (const Pwh& p : impl_->polygons) {
    const RingEdges mine(p.outer_boundary());
    for (std::size_t k = 0; k < other.impl_->polygons.size(); ++k) {
      const Pwh& q = other.impl_->polygons[k];
      if (!CGAL::do_overlap(mine.box, theirs[k].box)) continue;
      Overlap overlap = Overlap::kUndecided;
      if (!p.has_holes() && !q.has_holes())
        overlap = SimplePolygonsOverlap(p.outer_boundary(), mine, q.outer_boundary(), theirs[k]);
      if (overlap == Overlap::kUndecided)
        overlap = PolygonSetAccess::Make({p}).Intersection(PolygonSetAccess::Make({q})).IsEmpty() ? Overlap::kNo
                                                                                                 : Overlap::kYes;
      if (overlap == Overlap::kYes) return true;
    }
  }
  return false;
}

bool PolygonSet::ContainsPoint(const Vec2& p) const {
  const Point q = internal::ToPoint(p);
  for (const Pwh& pwh : impl_->polygons) {
    if (PwhContainsPoint(pwh, q)) return true;
  }
  return false;
}

bool PolygonSet::operator==(const PolygonSet& other) const {
  return impl_ == other.impl_ || SymmetricDifference(other).IsEmpty();
}

double PolygonSet::Area() const {
  FT area = 0;
  for (const Pwh& pwh : impl_->polygons) {
    area += pwh.outer_boundary().area();
    for (const Polygon& h : pwh.holes()) area -= CGAL::abs(h.area());
  }
  return CGAL::to_double(area);
}

Box2d PolygonSet::Bounds() const {
  Box2d box;
  if (IsEmpty()) return box;
  const CGAL::Bbox_2 b = BboxOf(impl_->polygons);
  box.min = {b.xmin(), b.ymin()};
  box.max = {b.xmax(), b.ymax()};
  return box;
}

PolygonSet PolygonSet::Translated(const Vec2& offset) const {
  const internal::Vector v(offset.x(), offset.y());
  return PolygonSetAccess::Make(internal::MapVertices(impl_->polygons, [&](const Point& p) { return p + v; }));
}

PolygonSet PolygonSet::Rotated(const Rotation2& rotation) const {
  return Transformed(RigidTransform2(rotation, Vec2::Zero()));
}

PolygonSet PolygonSet::Transformed(const RigidTransform2& transform) const {
  const internal::RigidTransformImpl& t = transform.impl();
  return PolygonSetAccess::Make(internal::MapVertices(impl_->polygons, [&](const Point& p) { return t.Apply(p); }));
}

PolygonSet PolygonSet::Reflected() const {
  return PolygonSetAccess::Make(
      internal::MapVertices(impl_->polygons, [](const Point& p) { return Point(-p.x(), -p.y()); }));
}

PolygonSet PolygonSet::MirroredX() const {
  std::vector<Pwh> mirrored =
      internal::MapVertices(impl_->polygons, [](const Point& p) { return Point(-p.x(), p.y()); });
  // A reflection turns every ring round; turn them back so outer rings stay counter-clockwise.
  for (Pwh& pwh : mirrored) {
    pwh.outer_boundary().reverse_orientation();
    for (auto hole = pwh.holes_begin(); hole != pwh.holes_end(); ++hole) hole->reverse_orientation();
  }
  return PolygonSetAccess::Make(std::move(mirrored));
}

PolygonSet PolygonSet::ConvexHull() const {
  std::vector<Point> points;
  for (const Pwh& pwh : impl_->polygons) {
    points.insert(points.end(), pwh.outer_boundary().vertices_begin(), pwh.outer_boundary().vertices_end());
  }
  if (points.empty()) return {};
  Polygon hull;
  CGAL::convex_hull_2(points.begin(), points.end(), std::back_inserter(hull));
  return PolygonSetAccess::Make({Pwh(hull)});
}

PolygonSet PolygonSet::SweptHull(const Vec2& from, const Vec2& to) const {
  const internal::Vector a(from.x(), from.y()), b(to.x(), to.y());
  std::vector<Point> points;
  for (const Pwh& pwh : impl_->polygons) {
    for (const Point& p : pwh.outer_boundary().vertices()) {
      points.push_back(p + a);
      points.push_back(p + b);
    }
  }
  if (points.empty()) return {};
  Polygon hull;
  CGAL::convex_hull_2(points.begin(), points.end(), std::back_inserter(hull));
  return PolygonSetAccess::Make({Pwh(hull)});
}

PolygonSet PolygonSet::ConvexHullOf(const std::vector<Vec2>& points) {
  std::vector<Point> exact;
  for (const Vec2& p : points) {
    if (!p.allFinite()) throw InvalidGeometry("ConvexHullOf: non-finite point " + FormatPoint(p));
    exact.push_back(internal::ToPoint(p));
  }
  Polygon hull;
  CGAL::convex_hull_2(exact.begin(), exact.end(), std::back_inserter(hull));
  if (hull.size() < 3) throw InvalidGeometry("ConvexHullOf: the points are collinear (zero area)");
  return PolygonSetAccess::Make({Pwh(hull)});
}

std::vector<PolygonWithHoles2d> PolygonSet::ToDoubles() const {
  auto ring = [](const Polygon& p) {
    Ring2d r;
    r.reserve(p.size());
    for (const Point& q : p.vertices()) r.push_back(internal::ToVec2(q));
    return r;
  };
  std::vector<PolygonWithHoles2d> out;
  for (const Pwh& pwh : impl_->polygons) {
    PolygonWithHoles2d d{ring(pwh.outer_boundary()), {}};
    for (const Polygon& h : pwh.holes()) d.holes.push_back(ring(h));
    out.push_back(std::move(d));
  }
  return out;
}

std::string PolygonSet::Describe() const {
  std::ostringstream out;
  out << std::setprecision(17) << "PolygonSet{";
  auto ring = [&](const Polygon& p) {
    out << '[';
    for (const Point& q : p.vertices()) out << '(' << CGAL::to_double(q.x()) << ',' << CGAL::to_double(q.y()) << ')';
    out << ']';
  };
  for (const Pwh& pwh : impl_->polygons) {
    out << "outer=";
    ring(pwh.outer_boundary());
    for (const Polygon& h : pwh.holes()) {
      out << " hole=";
      ring(h);
    }
    out << "; ";
  }
  out << '}';
  return out.str();
}

void PolygonSet::CheckInvariants() const {
  for (std::size_t i = 0; i < impl_->polygons.size(); ++i) {
    const Pwh& pwh = impl_->polygons[i];
    const std::string where = "PolygonSet polygon " + std::to_string(i);
    // Boolean outputs may be only "relatively simple" (a ring may touch itself at a vertex), so
    // orientation is checked by the sign of the area rather than by CGAL's simple-polygon tests.
    if (pwh.outer_boundary().size() < 3 || pwh.outer_boundary().area() <= 0) {
      throw std::logic_error(where + ": outer boundary not counter-clockwise with positive area: " + Describe());
    }
    for (const Polygon& h : pwh.holes()) {
      if (h.size() < 3 || h.area() >= 0) {
        throw std::logic_error(where + ": hole not clockwise with non-zero area: " + Describe());
      }
      for (const Point& p : h.vertices()) {
        if (pwh.outer_boundary().bounded_side(p) == CGAL::ON_UNBOUNDED_SIDE) {
          throw std::logic_error(where + ": hole vertex outside the outer boundary: " + Describe());
        }
      }
    }
  }
}

}  // namespace pushgrasp::geometry
