#include "robot/primitive_meshes.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "geometry/errors/contract.hpp"

namespace pushgrasp::robot {

using geometry::TriangleMesh;
using geometry::Vec3;

namespace {

void RequireSize(double value, const char* what) {
  PUSHGRASP_REQUIRE(std::isfinite(value) && value > 0,
                    std::string(what) + " must be finite and > 0, got " + std::to_string(value));
}

}  // namespace

TriangleMesh BoxPrimitiveMesh(const Vec3& size) {
  RequireSize(size.x(), "box size x");
  RequireSize(size.y(), "box size y");
  RequireSize(size.z(), "box size z");
  return geometry::BoxMesh(size / 2);
}

TriangleMesh CylinderPrimitiveMesh(double radius, double length, int sides) {
  RequireSize(radius, "cylinder radius");
  RequireSize(length, "cylinder length");
  // The circumscribed polygon: its edges touch the circle, so it contains it.
  return geometry::CylinderMesh(radius, length / 2, sides, geometry::Bound::kOuter);
}

TriangleMesh SpherePrimitiveMesh(double radius, int sides) {
  RequireSize(radius, "sphere radius");
  PUSHGRASP_REQUIRE(sides >= 4, "sphere: need at least 4 sides, got " + std::to_string(sides));
  const int rings = std::max(2, sides / 2);
  TriangleMesh mesh;
  mesh.vertices.emplace_back(0, 0, -1);
  for (int i = 1; i < rings; ++i) {
    const double polar = M_PI * i / rings;
    for (int k = 0; k < sides; ++k) {
      const double a = 2 * M_PI * k / sides;
      mesh.vertices.emplace_back(std::sin(polar) * std::cos(a), std::sin(polar) * std::sin(a), -std::cos(polar));
    }
  }
  const int top = static_cast<int>(mesh.vertices.size());
  mesh.vertices.emplace_back(0, 0, 1);
  auto at = [&](int ring, int k) { return 1 + (ring - 1) * sides + (k % sides); };
  for (int k = 0; k < sides; ++k) {
    mesh.triangles.push_back({0, at(1, k + 1), at(1, k)});
    mesh.triangles.push_back({top, at(rings - 1, k), at(rings - 1, k + 1)});
    for (int i = 1; i + 1 < rings; ++i) {
      mesh.triangles.push_back({at(i, k), at(i, k + 1), at(i + 1, k + 1)});
      mesh.triangles.push_back({at(i, k), at(i + 1, k + 1), at(i + 1, k)});
    }
  }
  // Vertices on the unit sphere: the face planes cut into it. Scale out by the nearest plane's
  // distance so that every face lies outside the sphere.
  double nearest = 1;
  for (const auto& t : mesh.triangles) {
    const Vec3 &a = mesh.vertices[t[0]], &b = mesh.vertices[t[1]], &c = mesh.vertices[t[2]];
    nearest = std::min(nearest, std::abs((b - a).cross(c - a).normalized().dot(a)));
  }
  for (Vec3& v : mesh.vertices) v *= radius / nearest;
  return mesh;
}

}  // namespace pushgrasp::robot
