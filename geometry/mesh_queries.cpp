#include "geometry/mesh_queries.hpp"

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "geometry/exact_predicates.hpp"
#include "geometry/internal/triangle_predicates.hpp"
#include "geometry/triangle_intersection.hpp"

namespace pushgrasp::geometry {

using internal::Collinear;
using internal::CoplanarSegmentTriangle;
using internal::MixedStrictSigns;
using internal::ProjectionAxis;

namespace {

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

}  // namespace pushgrasp::geometry
