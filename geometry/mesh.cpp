#include "geometry/mesh.hpp"

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_2.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <list>
#include <numbers>
#include <stdexcept>
#include <string>
#include <utility>

namespace pushgrasp::geometry {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;

/// Nesting level of a face: the number of constrained edges crossed to reach it from the
/// unbounded face; -1 while unvisited. Domain faces are then numbered 0, 1, ...
struct FaceInfo {
  int nesting_level = -1;
  int domain_index = -1;
  bool InDomain() const { return nesting_level % 2 == 1; }
};

using VertexBase = CGAL::Triangulation_vertex_base_2<K>;
using FaceBase = CGAL::Constrained_triangulation_face_base_2<
    K, CGAL::Triangulation_face_base_with_info_2<FaceInfo, K>>;
using Tds = CGAL::Triangulation_data_structure_2<VertexBase, FaceBase>;
// Crossing rings would need constructed (inexact) intersection points: reject them instead.
using Cdt = CGAL::Constrained_Delaunay_triangulation_2<
    K, Tds, CGAL::No_constraint_intersection_requiring_constructions_tag>;

/// Shortest text that reads back as exactly `v`.
std::string Num(double v) {
  char buf[32];
  return std::string(buf, std::to_chars(buf, buf + sizeof(buf), v).ptr);
}

std::string Serialise(const Ring2d& ring) {
  std::string s = "{";
  for (std::size_t i = 0; i < ring.size(); ++i) {
    s += (i == 0 ? "{" : ", {") + Num(ring[i].x()) + ", " + Num(ring[i].y()) + "}";
  }
  return s + "}";
}

/// The polygon as a C++ initialiser, ready to paste into a regression test.
std::string Serialise(const PolygonWithHoles2d& polygon) {
  std::string s = "{" + Serialise(polygon.outer) + ", {";
  for (std::size_t h = 0; h < polygon.holes.size(); ++h) {
    s += (h == 0 ? "" : ", ") + Serialise(polygon.holes[h]);
  }
  return s + "}}";
}

double SignedArea(const Ring2d& ring) {
  double twice = 0.0;
  for (std::size_t i = 0; i < ring.size(); ++i) {
    const Vec2& a = ring[i];
    const Vec2& b = ring[(i + 1) % ring.size()];
    twice += a.x() * b.y() - a.y() * b.x();
  }
  return 0.5 * twice;
}

/// Flood-fills nesting level `level` from `start` without crossing constraints; constrained
/// edges met on the way go to `border` (the CGAL polygon-triangulation example).
void MarkDomain(Cdt& cdt, Cdt::Face_handle start, int level, std::list<Cdt::Edge>& border) {
  if (start->info().nesting_level != -1) return;
  std::list<Cdt::Face_handle> queue{start};
  while (!queue.empty()) {
    const Cdt::Face_handle f = queue.front();
    queue.pop_front();
    if (f->info().nesting_level != -1) continue;
    f->info().nesting_level = level;
    for (int i = 0; i < 3; ++i) {
      const Cdt::Face_handle n = f->neighbor(i);
      if (n->info().nesting_level != -1) continue;
      if (cdt.is_constrained(Cdt::Edge(f, i))) {
        border.emplace_back(f, i);
      } else {
        queue.push_back(n);
      }
    }
  }
}

void MarkDomains(Cdt& cdt) {
  std::list<Cdt::Edge> border;
  MarkDomain(cdt, cdt.infinite_face(), 0, border);
  while (!border.empty()) {
    const Cdt::Edge e = border.front();
    border.pop_front();
    const Cdt::Face_handle n = e.first->neighbor(e.second);
    if (n->info().nesting_level == -1) {
      MarkDomain(cdt, n, e.first->info().nesting_level + 1, border);
    }
  }
}

/// Inserts `ring` as a closed chain of constraints, skipping repeated consecutive vertices.
void InsertRing(Cdt& cdt, const Ring2d& ring, const std::string& what,
                const PolygonWithHoles2d& polygon) {
  Ring2d distinct;
  for (const Vec2& p : ring) {
    if (!p.allFinite()) {
      throw std::invalid_argument("PrismMesh: " + what + " has a non-finite vertex in polygon " +
                                  Serialise(polygon));
    }
    if (distinct.empty() || p != distinct.back()) distinct.push_back(p);
  }
  while (distinct.size() > 1 && distinct.front() == distinct.back()) distinct.pop_back();
  if (distinct.size() < 3 || SignedArea(distinct) == 0.0) {
    throw std::invalid_argument("PrismMesh: " + what +
                                " needs three distinct vertices and non-zero area in polygon " +
                                Serialise(polygon));
  }
  std::vector<Cdt::Vertex_handle> handles;
  handles.reserve(distinct.size());
  for (const Vec2& p : distinct) handles.push_back(cdt.insert(K::Point_2(p.x(), p.y())));
  for (std::size_t i = 0; i < handles.size(); ++i) {
    cdt.insert_constraint(handles[i], handles[(i + 1) % handles.size()]);
  }
}

/// Appends the closed shell of `polygon` x [z0, z1] to `mesh`.
void AppendPolygonPrism(const PolygonWithHoles2d& polygon, double z0, double z1,
                        TriangleMesh& mesh) {
  Cdt cdt;
  try {
    InsertRing(cdt, polygon.outer, "outer ring", polygon);
    for (std::size_t h = 0; h < polygon.holes.size(); ++h) {
      InsertRing(cdt, polygon.holes[h], "hole " + std::to_string(h), polygon);
    }
  } catch (const Cdt::Intersection_of_constraints_exception&) {
    throw std::invalid_argument("PrismMesh: rings cross in polygon " + Serialise(polygon));
  } catch (const CGAL::Failure_exception& e) {
    throw std::invalid_argument("PrismMesh: CGAL failed (" + std::string(e.what()) +
                                ") on polygon " + Serialise(polygon));
  }
  MarkDomains(cdt);

  // Nesting parity alone would accept a hole outside its outer ring or nested holes; the cap
  // area must equal |outer| - sum |holes|.
  double expected_area = std::abs(SignedArea(polygon.outer));
  double total_area = expected_area;
  for (const Ring2d& hole : polygon.holes) {
    expected_area -= std::abs(SignedArea(hole));
    total_area += std::abs(SignedArea(hole));
  }
  double cap_area = 0.0;
  for (const Cdt::Face_handle f : cdt.finite_face_handles()) {
    if (f->info().InDomain()) cap_area += std::abs(CGAL::area(
        f->vertex(0)->point(), f->vertex(1)->point(), f->vertex(2)->point()));
  }
  if (std::abs(cap_area - expected_area) > 1e-9 * total_area) {
    throw std::invalid_argument(
        "PrismMesh: holes must lie inside the outer ring and be pairwise disjoint (cap area " +
        Num(cap_area) + " != outer minus holes " + Num(expected_area) + ") in polygon " +
        Serialise(polygon));
  }

  // Where the footprint is pinched (a hole touching the outer ring or another hole at a vertex)
  // one CDT vertex bounds several fans of domain faces; each fan gets its own mesh vertex so
  // that every wall edge is shared by exactly two triangles. Corner (face k, vertex j) is
  // element 3k + j of a union-find joining corners that meet across interior edges.
  std::vector<Cdt::Face_handle> faces;
  for (const Cdt::Face_handle f : cdt.finite_face_handles()) {
    if (!f->info().InDomain()) continue;
    f->info().domain_index = static_cast<int>(faces.size());
    faces.push_back(f);
  }
  std::vector<std::size_t> parent(3 * faces.size());
  for (std::size_t c = 0; c < parent.size(); ++c) parent[c] = c;
  const auto find = [&](std::size_t c) {
    while (parent[c] != c) c = parent[c] = parent[parent[c]];
    return c;
  };
  const auto corner = [](Cdt::Face_handle f, Cdt::Vertex_handle v) {
    return 3 * static_cast<std::size_t>(f->info().domain_index) +
           static_cast<std::size_t>(f->index(v));
  };
  for (const Cdt::Face_handle f : faces) {
    for (int i = 0; i < 3; ++i) {
      const Cdt::Face_handle g = f->neighbor(i);
      if (!g->info().InDomain()) continue;
      for (const Cdt::Vertex_handle v : {f->vertex(Cdt::ccw(i)), f->vertex(Cdt::cw(i))}) {
        parent[find(corner(f, v))] = find(corner(g, v));
      }
    }
  }

  // Bottom copy of a fan's vertex at mesh index `first[root]`, top copy right after it.
  std::vector<int> first(parent.size(), -1);
  const auto index = [&](Cdt::Face_handle f, int j) {
    int& i = first[find(corner(f, f->vertex(j)))];
    if (i == -1) {
      const K::Point_2& p = f->vertex(j)->point();
      i = static_cast<int>(mesh.vertices.size());
      mesh.vertices.emplace_back(p.x(), p.y(), z0);
      mesh.vertices.emplace_back(p.x(), p.y(), z1);
    }
    return i;
  };
  for (const Cdt::Face_handle f : faces) {
    const std::array<int, 3> v{index(f, 0), index(f, 1), index(f, 2)};
    // CGAL faces are counter-clockwise: the top cap keeps that order, the bottom reverses it.
    mesh.triangles.push_back({v[0] + 1, v[1] + 1, v[2] + 1});
    mesh.triangles.push_back({v[0], v[2], v[1]});
    for (int i = 0; i < 3; ++i) {
      if (f->neighbor(i)->info().InDomain()) continue;
      // Boundary edge a -> b runs counter-clockwise around the face, material on its left.
      const int a = v[static_cast<std::size_t>(Cdt::ccw(i))];
      const int b = v[static_cast<std::size_t>(Cdt::cw(i))];
      mesh.triangles.push_back({a, b, b + 1});
      mesh.triangles.push_back({a, b + 1, a + 1});
    }
  }
}

/// The prism of a convex counter-clockwise ring over [z0, z1], caps fan-triangulated.
TriangleMesh ExtrudeConvex(const Ring2d& ring, double z0, double z1) {
  const int n = static_cast<int>(ring.size());
  TriangleMesh mesh;
  for (const double z : {z0, z1}) {
    for (const Vec2& p : ring) mesh.vertices.emplace_back(p.x(), p.y(), z);
  }
  for (int i = 1; i + 1 < n; ++i) {
    mesh.triangles.push_back({0, i + 1, i});
    mesh.triangles.push_back({n, n + i, n + i + 1});
  }
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n;
    mesh.triangles.push_back({i, j, n + j});
    mesh.triangles.push_back({i, n + j, n + i});
  }
  return mesh;
}

}  // namespace

Eigen::AlignedBox3d TriangleMesh::Bounds() const {
  Eigen::AlignedBox3d box;
  for (const Vec3& v : vertices) box.extend(v);
  return box;
}

double TriangleMesh::SignedVolume() const {
  if (vertices.empty()) return 0.0;
  const Vec3 c = Bounds().center();
  double six_volume = 0.0;
  for (const auto& t : triangles) {
    const Vec3 a = vertices[static_cast<std::size_t>(t[0])] - c;
    const Vec3 b = vertices[static_cast<std::size_t>(t[1])] - c;
    const Vec3 d = vertices[static_cast<std::size_t>(t[2])] - c;
    six_volume += a.dot(b.cross(d));
  }
  return six_volume / 6.0;
}

bool TriangleMesh::IsClosed() const {
  std::vector<std::pair<int, int>> edges;
  edges.reserve(3 * triangles.size());
  for (const auto& t : triangles) {
    for (std::size_t i = 0; i < 3; ++i) edges.emplace_back(t[i], t[(i + 1) % 3]);
  }
  std::sort(edges.begin(), edges.end());
  if (std::adjacent_find(edges.begin(), edges.end()) != edges.end()) return false;
  return std::all_of(edges.begin(), edges.end(), [&](const std::pair<int, int>& e) {
    return std::binary_search(edges.begin(), edges.end(), std::make_pair(e.second, e.first));
  });
}

TriangleMesh TriangleMesh::Transformed(const Eigen::Isometry3d& X_BA) const {
  TriangleMesh out;
  out.vertices.reserve(vertices.size());
  for (const Vec3& p_A : vertices) out.vertices.push_back(X_BA * p_A);
  out.triangles = triangles;
  if (X_BA.linear().determinant() < 0.0) {
    for (auto& t : out.triangles) std::swap(t[1], t[2]);
  }
  return out;
}

void TriangleMesh::Append(const TriangleMesh& other) {
  if (vertices.size() + other.vertices.size() >
      static_cast<std::size_t>(std::numeric_limits<int>::max())) {
    throw std::length_error("TriangleMesh::Append: more than INT_MAX vertices");
  }
  const int offset = static_cast<int>(vertices.size());
  vertices.insert(vertices.end(), other.vertices.begin(), other.vertices.end());
  for (const auto& t : other.triangles) {
    triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
  }
}

void TriangleMesh::CheckInvariants() const {
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    if (!vertices[i].allFinite()) {
      throw std::logic_error("TriangleMesh: vertex " + std::to_string(i) + " is not finite");
    }
  }
  const auto n = static_cast<long long>(vertices.size());
  for (std::size_t i = 0; i < triangles.size(); ++i) {
    const auto& t = triangles[i];
    const std::string name = "TriangleMesh: triangle " + std::to_string(i) + " (" +
                             std::to_string(t[0]) + ", " + std::to_string(t[1]) + ", " +
                             std::to_string(t[2]) + ")";
    for (const int v : t) {
      if (v < 0 || v >= n) {
        throw std::logic_error(name + " has index " + std::to_string(v) + " outside [0, " +
                               std::to_string(n) + ")");
      }
    }
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) {
      throw std::logic_error(name + " repeats a vertex index");
    }
  }
}

Prism::Prism(std::vector<PolygonWithHoles2d> footprint_in, double z0_in, double z1_in)
    : footprint(std::move(footprint_in)), z0(z0_in), z1(z1_in) {
  CheckInvariants();
}

void Prism::CheckInvariants() const {
  if (!(std::isfinite(z0) && std::isfinite(z1) && z0 < z1)) {
    throw std::invalid_argument("Prism: need finite z0 < z1, got z0 = " + Num(z0) +
                                ", z1 = " + Num(z1));
  }
}

TriangleMesh PrismMesh(const Prism& prism) {
  prism.CheckInvariants();
  TriangleMesh mesh;
  for (const PolygonWithHoles2d& polygon : prism.footprint) {
    AppendPolygonPrism(polygon, prism.z0, prism.z1, mesh);
  }
  return mesh;
}

TriangleMesh BoxMesh(const Vec3& half_extents) {
  if (!(half_extents.allFinite() && (half_extents.array() > 0.0).all())) {
    throw std::invalid_argument("BoxMesh: half_extents must be finite and > 0, got (" +
                                Num(half_extents.x()) + ", " + Num(half_extents.y()) + ", " +
                                Num(half_extents.z()) + ")");
  }
  const double hx = half_extents.x();
  const double hy = half_extents.y();
  return ExtrudeConvex({{-hx, -hy}, {hx, -hy}, {hx, hy}, {-hx, hy}}, -half_extents.z(),
                       half_extents.z());
}

TriangleMesh CylinderMesh(double radius, double half_height, int sides, Bound bound) {
  if (!(std::isfinite(radius) && radius > 0.0 && std::isfinite(half_height) &&
        half_height > 0.0 && sides >= 3)) {
    throw std::invalid_argument("CylinderMesh: need finite radius > 0, half_height > 0 and "
                                "sides >= 3, got radius = " + Num(radius) + ", half_height = " +
                                Num(half_height) + ", sides = " + std::to_string(sides));
  }
  const double step = 2.0 * std::numbers::pi / sides;
  const double vertex_radius = bound == Bound::kInner ? radius : radius / std::cos(0.5 * step);
  Ring2d ring;
  for (int k = 0; k < sides; ++k) {
    ring.emplace_back(vertex_radius * std::cos(k * step), vertex_radius * std::sin(k * step));
  }
  return ExtrudeConvex(ring, -half_height, half_height);
}

}  // namespace pushgrasp::geometry
