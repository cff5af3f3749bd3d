#pragma once
/// URDF primitive collision geometry as closed, outward triangle meshes that contain the
/// primitive (outer bounds: a collision check against them never misses a contact of the true
/// shape).

#include "geometry/mesh.hpp"

namespace pushgrasp::robot {

/// Sides of the polygons standing in for circles.
inline constexpr int kPrimitiveSides = 16;

/// The box of full sizes `size`, centred at the origin (exact). Throws std::invalid_argument
/// unless every size is finite and > 0.
geometry::TriangleMesh BoxPrimitiveMesh(const geometry::Vec3& size);
/// The cylinder of `radius` and `length` along z, centred at the origin, as a prism over the
/// circumscribed polygon (contains the cylinder). Throws std::invalid_argument for a bad size.
geometry::TriangleMesh CylinderPrimitiveMesh(double radius, double length, int sides = kPrimitiveSides);
/// The sphere of `radius` at the origin as a latitude/longitude polyhedron scaled out until
/// every face plane is at least `radius` from the centre (contains the sphere).
geometry::TriangleMesh SpherePrimitiveMesh(double radius, int sides = kPrimitiveSides);

}  // namespace pushgrasp::robot
