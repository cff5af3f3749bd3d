#pragma once
// Meshes with exactly known coordinates for tests of the penetration queries.

#include "geometry/mesh.hpp"

namespace pushgrasp::testing {

/// The axis-aligned box [lo, hi] as a closed outward mesh whose vertices are exactly lo and hi
/// componentwise.
inline geometry::TriangleMesh AxisBox(const geometry::Vec3& lo, const geometry::Vec3& hi) {
  geometry::TriangleMesh box = geometry::BoxMesh(geometry::Vec3(1, 1, 1));
  for (geometry::Vec3& v : box.vertices) {
    for (int i = 0; i < 3; ++i) v[i] = v[i] < 0 ? lo[i] : hi[i];
  }
  return box;
}

}  // namespace pushgrasp::testing
