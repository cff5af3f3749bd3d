#pragma once
// rapidcheck generators for the penetration queries: dyadic coordinates (exact in binary, so that
// coincidences are exact and touching cases are frequent), convex footprints (hulls, thin
// rectangles, slivers), robot-like link shapes (boxes, outer cylinder meshes) and rotations.

#include <rapidcheck.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "geometry/exact_predicates.hpp"
#include "geometry/mesh.hpp"

namespace pushgrasp::testing {

using geometry::Bound;
using geometry::BoxMesh;
using geometry::CylinderMesh;
using geometry::Orient2d;
using geometry::Ring2d;
using geometry::TriangleMesh;
using geometry::Vec3;
using Eigen::Vector2d;

/// Uniform in [a, b), whatever rapidcheck's current size (gen::inRange narrows its range at small
/// sizes, which would keep early cases in a corner of the scene).
inline int Uniform(int a, int b) { return *rc::gen::resize(100, rc::gen::inRange(a, b)); }

/// A multiple of 2^-bits in [lo, hi] (exact in binary, so that coincidences are exact).
inline double Dyadic(double lo, double hi, int bits) {
  const double scale = std::ldexp(1.0, bits);
  const int a = static_cast<int>(std::ceil(lo * scale)), b = static_cast<int>(std::floor(hi * scale));
  return std::ldexp(static_cast<double>(Uniform(a, b + 1)), -bits);
}

inline Vector2d DyadicPoint(const Vector2d& centre, double half, int bits) {
  return {centre.x() + Dyadic(-half, half, bits), centre.y() + Dyadic(-half, half, bits)};
}

/// Strictly convex hull, counter-clockwise (Andrew's monotone chain on exact orientations).
inline Ring2d ConvexHull(std::vector<Vector2d> points) {
  std::sort(points.begin(), points.end(),
            [](const Vector2d& a, const Vector2d& b) { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); });
  points.erase(std::unique(points.begin(), points.end()), points.end());
  if (points.size() < 3) return {};
  Ring2d hull(2 * points.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    while (k >= 2 && Orient2d(hull[k - 2], hull[k - 1], points[i]) <= 0) --k;
    hull[k++] = points[i];
  }
  for (std::size_t i = points.size() - 1, t = k + 1; i-- > 0;) {
    while (k >= t && Orient2d(hull[k - 2], hull[k - 1], points[i]) <= 0) --k;
    hull[k++] = points[i];
  }
  hull.resize(k - 1);
  return hull.size() >= 3 ? hull : Ring2d{};
}

/// A convex footprint about `centre`: a random hull, a thin rectangle at a random angle, or a
/// sliver triangle. Dyadic vertices.
inline Ring2d GenFootprint(const Vector2d& centre) {
  const int kind = Uniform(0, 4);
  const Vector2d p = DyadicPoint(centre, 0.0625, 10);
  Vector2d u(Dyadic(-0.125, 0.125, 8), Dyadic(-0.125, 0.125, 8));
  if (u.isZero()) u = Vector2d(0.0625, 0);
  if (kind == 1) {  // thin rectangle: w exactly perpendicular to u, 1/64 to 1/8 of its length
    const Vector2d w = Vector2d(-u.y(), u.x()) * std::ldexp(1.0, -Uniform(3, 7));
    return ConvexHull({p, p + u, p + u + w, p + w});
  }
  if (kind == 2) {  // sliver: apex 2^-10 .. 2^-6 of the base length off the base's midpoint
    const Vector2d w = Vector2d(-u.y(), u.x()) * std::ldexp(1.0, -Uniform(6, 11));
    return ConvexHull({p, p + u, p + 0.5 * u + w});
  }
  for (int attempt = 0;; ++attempt) {
    std::vector<Vector2d> points;
    const int n = Uniform(3, 11);
    for (int i = 0; i < n; ++i) points.push_back(DyadicPoint(centre, 0.125, 9));
    Ring2d hull = ConvexHull(points);
    if (!hull.empty()) return hull;
    if (attempt > 5) return ConvexHull({p, p + Vector2d(0.0625, 0), p + Vector2d(0, 0.0625)});
  }
}

/// A point strictly inside the convex ring (a dyadic combination of three of its vertices).
inline Vector2d InteriorPoint(const Ring2d& ring) { return 0.25 * ring[0] + 0.25 * ring[1] + 0.5 * ring[2]; }

struct LinkShape {
  TriangleMesh mesh;
  std::string description;
  double bottom = 0;  // lowest z of the mesh in its frame
};

inline LinkShape GenLinkShape(int max_sides) {
  if (Uniform(0, 2) == 0) {
    const Vec3 h(Dyadic(0.015625, 0.25, 6), Dyadic(0.015625, 0.25, 6), Dyadic(0.015625, 0.25, 6));
    std::ostringstream d;
    d << "box half extents (" << h.x() << ", " << h.y() << ", " << h.z() << ")";
    return {BoxMesh(h), d.str(), -h.z()};
  }
  const double radius = Dyadic(0.015625, 0.125, 6), half_height = Dyadic(0.015625, 0.25, 6);
  const int sides = Uniform(3, max_sides + 1);
  std::ostringstream d;
  d << "cylinder r " << radius << " half height " << half_height << " sides " << sides;
  return {CylinderMesh(radius, half_height, sides, Bound::kOuter), d.str(), -half_height};
}

inline Eigen::Matrix3d GenRotation() {
  Eigen::Quaterniond q(Uniform(-1000, 1001), Uniform(-1000, 1001), Uniform(-1000, 1001),
                       Uniform(-1000, 1001));
  if (q.norm() == 0) return Eigen::Matrix3d::Identity();
  return q.normalized().toRotationMatrix();
}

/// A rotation by quarter turns about the axes: entries 0 and +-1, exact.
inline Eigen::Matrix3d GenAxisRotation() {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  const int turns = Uniform(0, 4);
  for (int i = 0; i < turns; ++i) {
    Eigen::Matrix3d quarter;
    quarter << 0, -1, 0, 1, 0, 0, 0, 0, 1;
    R = quarter * R;
  }
  return R;
}

}  // namespace pushgrasp::testing
