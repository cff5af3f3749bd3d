#pragma once
/// Exact orientation predicates on double coordinates: a floating-point filter, and exact
/// expansion arithmetic (Shewchuk, "Adaptive Precision Floating-Point Arithmetic and Fast Robust
/// Geometric Predicates", 1997) where the filter cannot decide, so a zero determinant (touching,
/// coplanar, collinear) is decided exactly, not up to a tolerance. The only assumption is that no
/// product of coordinate differences underflows (coordinates in metres are nowhere near 1e-150).

#include <Eigen/Core>

#include "geometry/mesh.hpp"

namespace pushgrasp::geometry {

/// Exact sign (-1, 0, +1) of (b - a) x (c - a) . (d - a): +1 when d lies on the side the normal
/// of the counter-clockwise triangle (a, b, c) points to, 0 when the four points are coplanar.
/// Cost: about 20 flops unless the points are (nearly) coplanar; then an exact evaluation of up
/// to 192 terms.
int Orient3d(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d);

/// Exact sign of (b - a) x (c - a): +1 when (a, b, c) turn counter-clockwise, 0 when collinear.
int Orient2d(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c);

}  // namespace pushgrasp::geometry
