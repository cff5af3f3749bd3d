#include "geometry/triangle_intersection.hpp"

#include <algorithm>
#include <array>
#include <stdexcept>
#include <utility>

#include "geometry/exact_predicates.hpp"
#include "geometry/internal/triangle_predicates.hpp"

namespace pushgrasp::geometry {

using internal::Collinear;
using internal::CoplanarSegmentTriangle;
using internal::MixedStrictSigns;
using internal::ProjectionAxis;

namespace {

/// Coordinates of p in the plane that drops axis k, in cyclic order, so that
/// Orient2d(Project(a, k), Project(b, k), Project(c, k)) has the sign of the k-th component of
/// (b - a) x (c - a).
inline Vec2 Project(const Vec3& p, int k) {
  switch (k) {
    case 0: return {p.y(), p.z()};
    case 1: return {p.z(), p.x()};
    default: return {p.x(), p.y()};
  }
}

inline int Orient2dAxis(const Vec3& a, const Vec3& b, const Vec3& c, int k) {
  return Orient2d(Project(a, k), Project(b, k), Project(c, k));
}

inline bool SameStrictSign(int s0, int s1, int s2) { return (s0 > 0 && s1 > 0 && s2 > 0) || (s0 < 0 && s1 < 0 && s2 < 0); }

/// p inside the closed axis-aligned box spanned by a and b, componentwise.
template <class V>
bool InBox(const V& p, const V& a, const V& b) {
  for (int i = 0; i < p.size(); ++i) {
    if (p[i] < std::min(a[i], b[i]) || p[i] > std::max(a[i], b[i])) return false;
  }
  return true;
}

/// Closed 2D segments p1q1 and p2q2 (either may be a point) share a point.
bool SegmentsIntersect2d(const Vec2& p1, const Vec2& q1, const Vec2& p2, const Vec2& q2) {
  const int o1 = Orient2d(p1, q1, p2);
  const int o2 = Orient2d(p1, q1, q2);
  const int o3 = Orient2d(p2, q2, p1);
  const int o4 = Orient2d(p2, q2, q1);
  if (o1 * o2 < 0 && o3 * o4 < 0) return true;
  return (o1 == 0 && InBox(p2, p1, q1)) || (o2 == 0 && InBox(q2, p1, q1)) || (o3 == 0 && InBox(p1, p2, q2)) ||
         (o4 == 0 && InBox(q1, p2, q2));
}

/// p in the closed non-degenerate 2D triangle (a, b, c) of either orientation.
bool PointInTriangle2d(const Vec2& p, const Vec2& a, const Vec2& b, const Vec2& c) {
  return !MixedStrictSigns(Orient2d(a, b, p), Orient2d(b, c, p), Orient2d(c, a, p));
}

/// Closed segment pq (p != q) against the non-degenerate triangle t, given the exact sides
/// sp = Orient3d(t, p) and sq = Orient3d(t, q).
bool SegmentMeetsTriangle(const Vec3& p, const Vec3& q, int sp, int sq, const Vec3* const t[3]) {
  if (sp * sq > 0) return false;
  if (sp == 0 && sq == 0) return CoplanarSegmentTriangle(p, q, t, ProjectionAxis(*t[0], *t[1], *t[2]));
  // The line pq meets the plane in one point, inside the segment; it is in the closed triangle
  // iff the line passes no edge on the wrong side.
  return !MixedStrictSigns(Orient3d(p, q, *t[0], *t[1]), Orient3d(p, q, *t[1], *t[2]),
                           Orient3d(p, q, *t[2], *t[0]));
}

bool SegmentMeetsTriangle(const Vec3& p, const Vec3& q, const Vec3* const t[3]) {
  return SegmentMeetsTriangle(p, q, Orient3d(*t[0], *t[1], *t[2], p), Orient3d(*t[0], *t[1], *t[2], q), t);
}

bool PointOnSegment(const Vec3& p, const Vec3& a, const Vec3& b) { return Collinear(a, b, p) && InBox(p, a, b); }

/// Closed 3D segments (p1 != q1, p2 != q2) share a point.
bool SegmentsIntersect3d(const Vec3& p1, const Vec3& q1, const Vec3& p2, const Vec3& q2) {
  if (Orient3d(p1, q1, p2, q2) != 0) return false;
  const Vec3* const points[4] = {&p1, &q1, &p2, &q2};
  // Coplanar: a non-collinear triple fixes the plane and an injective projection of it.
  for (int skip = 0; skip < 4; ++skip) {
    const Vec3* triple[3];
    int n = 0;
    for (int i = 0; i < 4; ++i) {
      if (i != skip) triple[n++] = points[i];
    }
    for (int k = 0; k < 3; ++k) {
      if (Orient2dAxis(*triple[0], *triple[1], *triple[2], k) != 0) {
        return SegmentsIntersect2d(Project(p1, k), Project(q1, k), Project(p2, k), Project(q2, k));
      }
    }
  }
  // All four collinear: order along a coordinate in which they are not all equal.
  for (int c = 0; c < 3; ++c) {
    if (p1[c] == q1[c] && p1[c] == p2[c] && p1[c] == q2[c]) continue;
    return std::max(std::min(p1[c], q1[c]), std::min(p2[c], q2[c])) <=
           std::min(std::max(p1[c], q1[c]), std::max(p2[c], q2[c]));
  }
  return true;
}

/// What a possibly degenerate triangle is as a point set.
struct Simplex {
  int dimension = 2;  // 0: a point, 1: a segment, 2: a triangle
  const Vec3* v[3] = {nullptr, nullptr, nullptr};
};

Simplex Classify(const Vec3& a, const Vec3& b, const Vec3& c) {
  Simplex s;
  s.v[0] = &a;
  s.v[1] = &b;
  s.v[2] = &c;
  if (!Collinear(a, b, c)) return s;
  for (int axis = 0; axis < 3; ++axis) {
    if (a[axis] == b[axis] && a[axis] == c[axis]) continue;
    // Collinear points are ordered along any coordinate in which they differ.
    const Vec3* lo = s.v[0];
    const Vec3* hi = s.v[0];
    for (const Vec3* p : s.v) {
      if ((*p)[axis] < (*lo)[axis]) lo = p;
      if ((*p)[axis] > (*hi)[axis]) hi = p;
    }
    s.dimension = 1;
    s.v[0] = lo;
    s.v[1] = hi;
    return s;
  }
  s.dimension = 0;
  return s;
}

bool PointOnSimplex(const Vec3& p, const Simplex& s) {
  switch (s.dimension) {
    case 0: return p == *s.v[0];
    case 1: return PointOnSegment(p, *s.v[0], *s.v[1]);
    default:
      return Orient3d(*s.v[0], *s.v[1], *s.v[2], p) == 0 &&
             CoplanarSegmentTriangle(p, p, s.v, ProjectionAxis(*s.v[0], *s.v[1], *s.v[2]));
  }
}

/// Two non-degenerate coplanar triangles.
bool CoplanarTrianglesIntersect(const Vec3* const a[3], const Vec3* const b[3]) {
  const int k = ProjectionAxis(*a[0], *a[1], *a[2]);
  Vec2 p[3], q[3];
  for (int i = 0; i < 3; ++i) {
    p[i] = Project(*a[i], k);
    q[i] = Project(*b[i], k);
  }
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      if (SegmentsIntersect2d(p[i], p[(i + 1) % 3], q[j], q[(j + 1) % 3])) return true;
    }
  }
  // No edges meet: disjoint, or one inside the other.
  return PointInTriangle2d(p[0], q[0], q[1], q[2]) || PointInTriangle2d(q[0], p[0], p[1], p[2]);
}

/// The coplanar and degenerate cases of TrianglesIntersect.
bool SpecialTrianglesIntersect(const Vec3* const a[3], const Vec3* const b[3]) {
  Simplex s = Classify(*a[0], *a[1], *a[2]);
  Simplex t = Classify(*b[0], *b[1], *b[2]);
  if (s.dimension < t.dimension) std::swap(s, t);
  if (t.dimension == 0) return PointOnSimplex(*t.v[0], s);
  if (t.dimension == 1) {
    if (s.dimension == 1) return SegmentsIntersect3d(*s.v[0], *s.v[1], *t.v[0], *t.v[1]);
    return SegmentMeetsTriangle(*t.v[0], *t.v[1], s.v);
  }
  return CoplanarTrianglesIntersect(s.v, t.v);
}

}  // namespace

namespace internal {

bool Collinear(const Vec3& a, const Vec3& b, const Vec3& c) {
  return Orient2dAxis(a, b, c, 0) == 0 && Orient2dAxis(a, b, c, 1) == 0 && Orient2dAxis(a, b, c, 2) == 0;
}

int ProjectionAxis(const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 n = (b - a).cross(c - a).cwiseAbs();
  std::array<int, 3> order{0, 1, 2};
  std::sort(order.begin(), order.end(), [&](int i, int j) { return n[i] > n[j]; });
  for (const int k : order) {
    if (Orient2dAxis(a, b, c, k) != 0) return k;
  }
  throw std::logic_error("ProjectionAxis: degenerate triangle");
}

bool CoplanarSegmentTriangle(const Vec3& p, const Vec3& q, const Vec3* const t[3], int k) {
  const Vec2 p2 = Project(p, k), q2 = Project(q, k);
  const Vec2 a = Project(*t[0], k), b = Project(*t[1], k), c = Project(*t[2], k);
  return PointInTriangle2d(p2, a, b, c) || PointInTriangle2d(q2, a, b, c) || SegmentsIntersect2d(p2, q2, a, b) ||
         SegmentsIntersect2d(p2, q2, b, c) || SegmentsIntersect2d(p2, q2, c, a);
}

}  // namespace internal

bool TrianglesIntersect(const Vec3& a0, const Vec3& a1, const Vec3& a2, const Vec3& b0, const Vec3& b1,
                        const Vec3& b2) {
  const Vec3* const a[3] = {&a0, &a1, &a2};
  const Vec3* const b[3] = {&b0, &b1, &b2};
  // Sides of b's vertices with respect to a's plane and vice versa (zero for a degenerate plane).
  const int sb[3] = {Orient3d(a0, a1, a2, b0), Orient3d(a0, a1, a2, b1), Orient3d(a0, a1, a2, b2)};
  if (SameStrictSign(sb[0], sb[1], sb[2])) return false;
  const int sa[3] = {Orient3d(b0, b1, b2, a0), Orient3d(b0, b1, b2, a1), Orient3d(b0, b1, b2, a2)};
  if (SameStrictSign(sa[0], sa[1], sa[2])) return false;
  const bool a_in_b_plane = sa[0] == 0 && sa[1] == 0 && sa[2] == 0;
  const bool b_in_a_plane = sb[0] == 0 && sb[1] == 0 && sb[2] == 0;
  if (a_in_b_plane || b_in_a_plane) return SpecialTrianglesIntersect(a, b);
  // Both non-degenerate (each has a vertex off the other's plane), planes distinct.
  for (int i = 0; i < 3; ++i) {
    const int j = (i + 1) % 3;
    if (SegmentMeetsTriangle(*a[i], *a[j], sa[i], sa[j], b)) return true;
    if (SegmentMeetsTriangle(*b[i], *b[j], sb[i], sb[j], a)) return true;
  }
  return false;
}

bool PointOnTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  if (!InBox<Vec3>(p, a.cwiseMin(b).cwiseMin(c), a.cwiseMax(b).cwiseMax(c))) return false;
  return PointOnSimplex(p, Classify(a, b, c));
}

}  // namespace pushgrasp::geometry
