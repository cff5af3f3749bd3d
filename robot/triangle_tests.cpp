#include "robot/triangle_tests.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <stdexcept>
#include <string>

namespace pushgrasp::robot {
namespace {

using Vec2 = Eigen::Vector2d;

// ---------------------------------------------------------------------------------------------
// Exact arithmetic (Shewchuk, "Adaptive Precision Floating-Point Arithmetic and Fast Robust
// Geometric Predicates", 1997): error-free transformations and nonoverlapping expansions.

constexpr double kEpsilon = 0x1p-53;  // half an ulp of 1: the unit roundoff
constexpr double kOrient3dErrorBound = (7.0 + 56.0 * kEpsilon) * kEpsilon;
constexpr double kOrient2dErrorBound = (3.0 + 16.0 * kEpsilon) * kEpsilon;

/// x + y == a + b exactly, x = fl(a + b).
inline void TwoSum(double a, double b, double& x, double& y) {
  x = a + b;
  const double b_virtual = x - a;
  const double a_virtual = x - b_virtual;
  y = (a - a_virtual) + (b - b_virtual);
}

/// x + y == a - b exactly, x = fl(a - b).
inline void TwoDiff(double a, double b, double& x, double& y) {
  x = a - b;
  const double b_virtual = a - x;
  const double a_virtual = x + b_virtual;
  y = (a - a_virtual) + (b_virtual - b);
}

/// x + y == a * b exactly (barring underflow), x = fl(a * b). std::fma is exact by definition,
/// whatever the compiler's contraction settings.
inline void TwoProduct(double a, double b, double& x, double& y) {
  x = a * b;
  y = std::fma(a, b, -x);
}

/// A nonoverlapping expansion: components in increasing magnitude, zeros eliminated, whose exact
/// sum is the represented value; its sign is the sign of the largest component.
template <int kCapacity>
class Expansion {
 public:
  /// Adds b exactly (Shewchuk's GROW-EXPANSION with zero elimination, in place).
  void Add(double b) {
    if (b == 0.0) return;
    double q = b;
    int h = 0;
    for (int i = 0; i < size_; ++i) {
      double sum, error;
      TwoSum(q, e_[static_cast<std::size_t>(i)], sum, error);
      q = sum;
      if (error != 0.0) e_[static_cast<std::size_t>(h++)] = error;
    }
    if (q != 0.0 || h == 0) e_[static_cast<std::size_t>(h++)] = q;
    size_ = h;
  }

  /// Adds sign * x * y * z exactly: four doubles.
  void AddProduct(int sign, double x, double y, double z) {
    if (x == 0.0 || y == 0.0 || z == 0.0) return;
    double p1, p0, a1, a0, b1, b0;
    TwoProduct(x, y, p1, p0);
    TwoProduct(p1, z, a1, a0);
    TwoProduct(p0, z, b1, b0);
    const double s = sign;
    Add(s * b0);
    Add(s * b1);
    Add(s * a0);
    Add(s * a1);
  }

  /// Adds sign * x * y exactly: two doubles.
  void AddProduct(int sign, double x, double y) {
    if (x == 0.0 || y == 0.0) return;
    double p1, p0;
    TwoProduct(x, y, p1, p0);
    const double s = sign;
    Add(s * p0);
    Add(s * p1);
  }

  int Sign() const {
    if (size_ == 0) return 0;
    const double top = e_[static_cast<std::size_t>(size_ - 1)];
    return top > 0.0 ? 1 : (top < 0.0 ? -1 : 0);
  }

 private:
  std::array<double, kCapacity> e_{};
  int size_ = 0;
};

/// An exact difference a - b as two doubles (hi + lo).
struct Diff {
  double part[2];
  Diff(double a, double b) { TwoDiff(a, b, part[1], part[0]); }
};

/// Adds sign * x * y * z for two-component x, y, z (8 triple products).
template <class E>
void AddProduct3(E& e, int sign, const Diff& x, const Diff& y, const Diff& z) {
  for (const double xi : x.part) {
    for (const double yj : y.part) {
      for (const double zk : z.part) e.AddProduct(sign, xi, yj, zk);
    }
  }
}

/// Shewchuk's orient3d determinant det[a - d; b - d; c - d], exactly; positive when d lies on the
/// negative side of the counter-clockwise triangle (a, b, c).
int ShewchukOrient3dExact(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  const Diff adx(a.x(), d.x()), ady(a.y(), d.y()), adz(a.z(), d.z());
  const Diff bdx(b.x(), d.x()), bdy(b.y(), d.y()), bdz(b.z(), d.z());
  const Diff cdx(c.x(), d.x()), cdy(c.y(), d.y()), cdz(c.z(), d.z());
  Expansion<6 * 8 * 4 + 4> e;
  AddProduct3(e, +1, adz, bdx, cdy);
  AddProduct3(e, -1, adz, cdx, bdy);
  AddProduct3(e, +1, bdz, cdx, ady);
  AddProduct3(e, -1, bdz, adx, cdy);
  AddProduct3(e, +1, cdz, adx, bdy);
  AddProduct3(e, -1, cdz, bdx, ady);
  return e.Sign();
}

int Orient2dExact(const Vec2& a, const Vec2& b, const Vec2& c) {
  const Diff acx(a.x(), c.x()), acy(a.y(), c.y()), bcx(b.x(), c.x()), bcy(b.y(), c.y());
  Expansion<2 * 4 * 2 + 4> e;
  for (const double x : acx.part) {
    for (const double y : bcy.part) e.AddProduct(+1, x, y);
  }
  for (const double x : acy.part) {
    for (const double y : bcx.part) e.AddProduct(-1, x, y);
  }
  return e.Sign();
}

// ---------------------------------------------------------------------------------------------
// Derived predicates.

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

/// Exactly collinear (or coincident): the cross product vanishes in all three components.
bool Collinear(const Vec3& a, const Vec3& b, const Vec3& c) {
  return Orient2dAxis(a, b, c, 0) == 0 && Orient2dAxis(a, b, c, 1) == 0 && Orient2dAxis(a, b, c, 2) == 0;
}

/// An axis whose projection is injective on the plane of the non-degenerate triangle (a, b, c):
/// one where the normal's component is non-zero, the largest in floating point first.
int ProjectionAxis(const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 n = (b - a).cross(c - a).cwiseAbs();
  std::array<int, 3> order{0, 1, 2};
  std::sort(order.begin(), order.end(), [&](int i, int j) { return n[i] > n[j]; });
  for (const int k : order) {
    if (Orient2dAxis(a, b, c, k) != 0) return k;
  }
  throw std::logic_error("ProjectionAxis: degenerate triangle");
}

inline bool SameStrictSign(int s0, int s1, int s2) { return (s0 > 0 && s1 > 0 && s2 > 0) || (s0 < 0 && s1 < 0 && s2 < 0); }
inline bool MixedStrictSigns(int s0, int s1, int s2) {
  return (s0 > 0 || s1 > 0 || s2 > 0) && (s0 < 0 || s1 < 0 || s2 < 0);
}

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

/// Closed segment pq (or point) and non-degenerate triangle t, all in one plane; k projects that
/// plane injectively.
bool CoplanarSegmentTriangle(const Vec3& p, const Vec3& q, const Vec3* const t[3], int k) {
  const Vec2 p2 = Project(p, k), q2 = Project(q, k);
  const Vec2 a = Project(*t[0], k), b = Project(*t[1], k), c = Project(*t[2], k);
  return PointInTriangle2d(p2, a, b, c) || PointInTriangle2d(q2, a, b, c) || SegmentsIntersect2d(p2, q2, a, b) ||
         SegmentsIntersect2d(p2, q2, b, c) || SegmentsIntersect2d(p2, q2, c, a);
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

/// A fixed pseudo-random sequence of ray directions for the parity count (splitmix64).
Vec3 RayDirection(int attempt) {
  std::uint64_t state = 0x9E3779B97F4A7C15ull * static_cast<std::uint64_t>(attempt + 1);
  Vec3 d;
  for (int i = 0; i < 3; ++i) {
    state += 0x9E3779B97F4A7C15ull;
    std::uint64_t z = state;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    z ^= z >> 31;
    d[i] = static_cast<double>(z >> 11) * 0x1p-53 * 2.0 - 1.0;
  }
  return d;
}

}  // namespace

int Orient3d(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  const double adx = a.x() - d.x(), bdx = b.x() - d.x(), cdx = c.x() - d.x();
  const double ady = a.y() - d.y(), bdy = b.y() - d.y(), cdy = c.y() - d.y();
  const double adz = a.z() - d.z(), bdz = b.z() - d.z(), cdz = c.z() - d.z();
  const double bdxcdy = bdx * cdy, cdxbdy = cdx * bdy;
  const double cdxady = cdx * ady, adxcdy = adx * cdy;
  const double adxbdy = adx * bdy, bdxady = bdx * ady;
  const double det = adz * (bdxcdy - cdxbdy) + bdz * (cdxady - adxcdy) + cdz * (adxbdy - bdxady);
  const double permanent = (std::abs(bdxcdy) + std::abs(cdxbdy)) * std::abs(adz) +
                           (std::abs(cdxady) + std::abs(adxcdy)) * std::abs(bdz) +
                           (std::abs(adxbdy) + std::abs(bdxady)) * std::abs(cdz);
  const double bound = kOrient3dErrorBound * permanent;
  // Shewchuk's determinant has the opposite sign of ours.
  if (det > bound) return -1;
  if (-det > bound) return 1;
  // Every product is zero, and a rounded difference is zero only if it is exactly zero.
  if (permanent == 0.0) return 0;
  return -ShewchukOrient3dExact(a, b, c, d);
}

int Orient2d(const Vec2& a, const Vec2& b, const Vec2& c) {
  const double left = (a.x() - c.x()) * (b.y() - c.y());
  const double right = (a.y() - c.y()) * (b.x() - c.x());
  const double det = left - right;
  // Opposite signs (or a zero) cannot cancel: the rounded sign is right.
  if ((left > 0.0 && right <= 0.0) || (left < 0.0 && right >= 0.0) || (left == 0.0 && right == 0.0)) {
    return det > 0.0 ? 1 : (det < 0.0 ? -1 : 0);
  }
  const double bound = kOrient2dErrorBound * (std::abs(left) + std::abs(right));
  if (det > bound) return 1;
  if (-det > bound) return -1;
  return Orient2dExact(a, b, c);
}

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

bool PointInSolid(const Vec3& p, std::span<const Vec3> vertices, std::span<const Triangle> triangles) {
  if (triangles.empty()) return false;
  Eigen::AlignedBox3d box;
  for (const Triangle& t : triangles) {
    for (const int v : t) box.extend(vertices[static_cast<std::size_t>(v)]);
  }
  if (!box.contains(p)) return false;
  const double reach = (p - box.center()).cwiseAbs().maxCoeff() + box.diagonal().norm();
  constexpr int kAttempts = 64;
  for (int attempt = 0; attempt < kAttempts; ++attempt) {
    const Vec3 d = RayDirection(attempt);
    double length = 2.0 * reach + 1.0;
    Vec3 q = p + length * d;
    while (box.contains(q)) q = p + (length *= 2.0) * d;
    bool crossing = false;
    bool clean = true;
    for (const Triangle& t : triangles) {
      const Vec3& v0 = vertices[static_cast<std::size_t>(t[0])];
      const Vec3& v1 = vertices[static_cast<std::size_t>(t[1])];
      const Vec3& v2 = vertices[static_cast<std::size_t>(t[2])];
      const int sp = Orient3d(v0, v1, v2, p);
      if (sp == 0 && PointOnTriangle(p, v0, v1, v2)) return true;
      const int sq = Orient3d(v0, v1, v2, q);
      if (sp * sq > 0) continue;
      if (sp == 0 && sq == 0) {
        if (Collinear(v0, v1, v2)) continue;  // no area, no parity
        const Vec3* const tri[3] = {&v0, &v1, &v2};
        if (CoplanarSegmentTriangle(p, q, tri, ProjectionAxis(v0, v1, v2))) {
          clean = false;  // the segment runs through the triangle in its plane
          break;
        }
        continue;
      }
      // One end on the plane: p (not on the triangle) or q (outside the box): no crossing.
      if (sp == 0 || sq == 0) continue;
      const int o0 = Orient3d(p, q, v0, v1), o1 = Orient3d(p, q, v1, v2), o2 = Orient3d(p, q, v2, v0);
      if (MixedStrictSigns(o0, o1, o2)) continue;
      if (o0 == 0 || o1 == 0 || o2 == 0) {
        clean = false;  // through an edge or a vertex
        break;
      }
      crossing = !crossing;
    }
    if (clean) return crossing;
  }
  throw std::logic_error("PointInSolid: every one of " + std::to_string(kAttempts) +
                         " ray directions passed through an edge or vertex of the mesh");
}

bool PointInSolid(const Vec3& p, const TriangleMesh& mesh) { return PointInSolid(p, mesh.vertices, mesh.triangles); }

std::vector<int> ComponentRepresentatives(std::span<const Triangle> triangles, int vertex_count) {
  std::vector<int> parent(static_cast<std::size_t>(vertex_count), -1);  // -1: not used
  const auto find = [&](int v) {
    while (parent[static_cast<std::size_t>(v)] != v) {
      int& up = parent[static_cast<std::size_t>(v)];
      up = parent[static_cast<std::size_t>(up)];
      v = up;
    }
    return v;
  };
  for (const Triangle& t : triangles) {
    for (const int v : t) {
      if (parent[static_cast<std::size_t>(v)] == -1) parent[static_cast<std::size_t>(v)] = v;
    }
    // Union by smaller index, so a root is its component's smallest vertex.
    for (int i = 1; i < 3; ++i) {
      const int r0 = find(t[0]);
      const int r1 = find(t[static_cast<std::size_t>(i)]);
      if (r0 != r1) parent[static_cast<std::size_t>(std::max(r0, r1))] = std::min(r0, r1);
    }
  }
  std::vector<int> representatives;
  for (int v = 0; v < vertex_count; ++v) {
    if (parent[static_cast<std::size_t>(v)] == v) representatives.push_back(v);
  }
  return representatives;
}

std::vector<int> ComponentRepresentatives(const TriangleMesh& mesh) {
  return ComponentRepresentatives(mesh.triangles, static_cast<int>(mesh.vertices.size()));
}

bool SolidsPenetrate(const TriangleMesh& a, const TriangleMesh& b) {
  for (const Triangle& s : a.triangles) {
    const Vec3& s0 = a.vertices[static_cast<std::size_t>(s[0])];
    const Vec3& s1 = a.vertices[static_cast<std::size_t>(s[1])];
    const Vec3& s2 = a.vertices[static_cast<std::size_t>(s[2])];
    for (const Triangle& t : b.triangles) {
      if (TrianglesIntersect(s0, s1, s2, b.vertices[static_cast<std::size_t>(t[0])],
                             b.vertices[static_cast<std::size_t>(t[1])], b.vertices[static_cast<std::size_t>(t[2])])) {
        return true;
      }
    }
  }
  for (const int v : ComponentRepresentatives(a)) {
    if (PointInSolid(a.vertices[static_cast<std::size_t>(v)], b)) return true;
  }
  for (const int v : ComponentRepresentatives(b)) {
    if (PointInSolid(b.vertices[static_cast<std::size_t>(v)], a)) return true;
  }
  return false;
}

}  // namespace pushgrasp::robot
