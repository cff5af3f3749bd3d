#include "robot/collision_world.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "geometry/errors/contract.hpp"
#include "geometry/exact_predicates.hpp"
#include "geometry/mesh_queries.hpp"
#include "geometry/triangle_intersection.hpp"
#include "robot/internal/aabb.hpp"
#include "robot/internal/embree_scene.hpp"

namespace pushgrasp::robot {
namespace {

using Eigen::Isometry3d;
using geometry::ComponentRepresentatives;
using geometry::Orient2d;
using geometry::PointInSolid;
using geometry::SolidsPenetrate;
using geometry::Triangle;
using geometry::TrianglesIntersect;
using geometry::Vec3;
using internal::Box;
using internal::BoxTree;
using internal::Contains;
using internal::Intersection;
using internal::Overlap;
using internal::SquaredDistance;

/// Culling bounds are widened by this times the scale of the coordinates involved (1 + the
/// largest magnitude in metres): rounding errors of posing are ~1e-15 of it, and a linear part
/// orthonormal to kOrthonormalTolerance distorts distances by ~1e-9 of it. Widening only costs
/// candidates that the exact tests then reject.
constexpr double kMargin = 1e-7;
constexpr double kOrthonormalTolerance = 1e-9;

/// Why `mesh` cannot stand for a solid, as the end of "mesh of 'name' ...", or "" if it can: it
/// fails CheckInvariants, or it is not closed.
std::string SolidMeshProblem(const TriangleMesh& mesh) {
  try {
    mesh.CheckInvariants();
  } catch (const std::logic_error& e) {
    return std::string("is invalid: ") + e.what();
  }
  if (mesh.IsClosed()) return "";
  // Appended piece by piece: `"literal" + std::string&&` trips GCC 12's bogus -Wrestrict (bug 105329).
  std::string problem = "(";
  problem += std::to_string(mesh.triangles.size());
  problem += " triangles) is not closed: every edge must be used by exactly two triangles, once in each direction";
  return problem;
}

std::string Num(double v) {
  std::ostringstream out;
  out.precision(17);
  out << v;
  return out.str();
}

/// A mesh with the data every query needs: per-triangle boxes, the overall box and the
/// component representatives, and (when large) its Embree BVH over the triangle boxes.
struct CullingMesh {
  TriangleMesh mesh;
  std::vector<Box> triangle_boxes;
  Box box{};
  std::vector<int> representatives;
  std::optional<BoxTree> tree;

  void Prepare() {
    triangle_boxes.clear();
    triangle_boxes.reserve(mesh.triangles.size());
    for (const Triangle& t : mesh.triangles) {
      triangle_boxes.push_back(internal::BoxOf(mesh.vertices[static_cast<std::size_t>(t[0])],
                                               mesh.vertices[static_cast<std::size_t>(t[1])],
                                               mesh.vertices[static_cast<std::size_t>(t[2])]));
    }
    box = internal::BoundingBox(triangle_boxes);
    representatives = ComponentRepresentatives(mesh);
  }
  int TriangleCount() const { return static_cast<int>(mesh.triangles.size()); }
  const Vec3& Vertex(const Triangle& t, int i) const { return mesh.vertices[static_cast<std::size_t>(t[static_cast<std::size_t>(i)])]; }
};

struct Body : CullingMesh {
  std::string name;
  bool is_static = false;
  int id = 0;
  // Prism objects: the footprint rings (concatenated; ring r is [ring_start[r], ring_start[r+1]))
  // and heights, for the exact containment test.
  bool is_prism = false;
  std::vector<Eigen::Vector2d> ring_points;
  std::vector<int> ring_start;
  double z0 = 0.0, z1 = 0.0;

  /// p in the prism, for p not on its boundary (the caller has established that no triangle of
  /// the link meets the body, so a link vertex is off it): z in [z0, z1] and odd crossing parity
  /// of a ray towards +x over all rings (half-open rule, exact orientation tests). The XOR over
  /// rings and polygons is the parity of the prism mesh, so the two agree everywhere off it.
  bool PrismContains(const Vec3& p) const {
    if (p.z() < z0 || p.z() > z1) return false;
    const Eigen::Vector2d q(p.x(), p.y());
    bool inside = false;
    for (std::size_t r = 0; r + 1 < ring_start.size(); ++r) {
      const int begin = ring_start[r], end = ring_start[r + 1];
      for (int i = begin; i < end; ++i) {
        const Eigen::Vector2d& u = ring_points[static_cast<std::size_t>(i)];
        const Eigen::Vector2d& v = ring_points[static_cast<std::size_t>(i + 1 < end ? i + 1 : begin)];
        if ((u.y() > q.y()) == (v.y() > q.y())) continue;
        const int o = Orient2d(u, v, q);
        if (v.y() > u.y() ? o > 0 : o < 0) inside = !inside;
      }
    }
    return inside;
  }

  bool SolidContains(const Vec3& p) const { return is_prism ? PrismContains(p) : PointInSolid(p, mesh); }
};

struct Link : CullingMesh {
  Vec3 center = Vec3::Zero();  // of the link-frame box
  Vec3 half = Vec3::Zero();
  double radius = 0.0;  // largest |p_L| over the vertices
  int vertex_offset = 0;
  // Each triangle's link-frame box as centre and half extents, to pose it without its vertices.
  std::vector<Vec3> triangle_centres, triangle_halves;

  void PrepareLink() {
    Prepare();
    triangle_centres.clear();
    triangle_halves.clear();
    for (const Box& b : triangle_boxes) {
      const Vec3 lo(b.lo[0], b.lo[1], b.lo[2]), hi(b.hi[0], b.hi[1], b.hi[2]);
      triangle_centres.push_back(0.5 * (lo + hi));
      triangle_halves.push_back(0.5 * (hi - lo));
    }
    if (mesh.triangles.empty()) return;
    const Vec3 lo(box.lo[0], box.lo[1], box.lo[2]), hi(box.hi[0], box.hi[1], box.hi[2]);
    center = 0.5 * (lo + hi);
    half = 0.5 * (hi - lo);
    radius = 0.0;
    for (const Vec3& p : mesh.vertices) radius = std::max(radius, p.norm());
  }
};

/// Per-thread workspace of the queries: posed link vertices (valid where stamp == epoch),
/// candidate lists and per-body flags. Grows to the largest world used on the
/// thread and is reused, so queries do not allocate.
struct Scratch {
  std::vector<Vec3> world;
  std::vector<std::uint32_t> stamp;
  std::uint32_t epoch = 0;
  std::vector<char> body_done;
  std::vector<int> body_candidates;
  std::vector<std::pair<int, Box>> link_candidates;

  void Begin(int vertices, int bodies) {
    if (world.size() < static_cast<std::size_t>(vertices)) {
      world.resize(static_cast<std::size_t>(vertices));
      stamp.resize(static_cast<std::size_t>(vertices), 0);
    }
    if (++epoch == 0) {
      std::fill(stamp.begin(), stamp.end(), 0);
      epoch = 1;
    }
    body_done.assign(static_cast<std::size_t>(bodies), 0);
  }
};

Scratch& ThreadScratch() {
  thread_local Scratch scratch;
  return scratch;
}

/// One link at its pose during a query.
struct PosedLink {
  const Link* link;
  const Isometry3d* X_WL;
  Scratch* scratch;
  Eigen::Matrix3d abs_R;  // |R_WL| componentwise, to pose boxes
  double margin;          // kMargin times the scale of the posed coordinates

  PosedLink(const Link* l, const Isometry3d* X, Scratch* s)
      : link(l),
        X_WL(X),
        scratch(s),
        abs_R(X->linear().cwiseAbs()),
        margin(kMargin * (1.0 + X->translation().cwiseAbs().maxCoeff() + l->radius)) {}

  /// A world box containing the posed link-frame box (centre c, half extents h), rounding
  /// included.
  Box PoseBox(const Vec3& c, const Vec3& h) const {
    const Vec3 centre = (*X_WL) * c;
    const Vec3 half = abs_R * h;
    Box box;
    for (int i = 0; i < 3; ++i) {
      box.lo[i] = centre[i] - half[i] - margin;
      box.hi[i] = centre[i] + half[i] + margin;
    }
    return box;
  }

  /// X_WL * p_L, computed once per query: the arithmetic of TriangleMesh::Transformed.
  const Vec3& Vertex(int v) const {
    const std::size_t i = static_cast<std::size_t>(link->vertex_offset + v);
    if (scratch->stamp[i] != scratch->epoch) {
      scratch->world[i] = (*X_WL) * link->mesh.vertices[static_cast<std::size_t>(v)];
      scratch->stamp[i] = scratch->epoch;
    }
    return scratch->world[i];
  }
  std::span<const Vec3> AllVertices() const {
    const int n = static_cast<int>(link->mesh.vertices.size());
    for (int v = 0; v < n; ++v) Vertex(v);
    return {scratch->world.data() + link->vertex_offset, static_cast<std::size_t>(n)};
  }
};

/// What the point-query callbacks need.
struct BodyQuery {
  const Body* body;
  const Box* region;
  std::vector<int>* out;
};

struct LinkQuery {
  const PosedLink* posed;
  const Box* region;
  Vec3 center_L;
  double radius_squared;
};

/// Keeps link triangle k if it may meet the region: its link-frame box within the sphere about
/// the region (in the link frame), and its posed box (a world box containing it) meeting the
/// region. Its vertices are posed only later, for pairs whose boxes meet.
inline void CollectLinkTriangle(const LinkQuery& q, int k) {
  const Link& link = *q.posed->link;
  const std::size_t i = static_cast<std::size_t>(k);
  if (SquaredDistance(link.triangle_boxes[i], q.center_L) > q.radius_squared) return;
  const Box world_box = q.posed->PoseBox(link.triangle_centres[i], link.triangle_halves[i]);
  if (Overlap(world_box, *q.region)) q.posed->scratch->link_candidates.emplace_back(k, world_box);
}

void VisitBodyTriangle(void* user, int k) {
  const BodyQuery& q = *static_cast<const BodyQuery*>(user);
  if (Overlap(q.body->triangle_boxes[static_cast<std::size_t>(k)], *q.region)) q.out->push_back(k);
}

void VisitLinkTriangle(void* user, int k) { CollectLinkTriangle(*static_cast<const LinkQuery*>(user), k); }

}  // namespace

struct CollisionWorld::Impl {
  Options options;
  internal::EmbreeDevice device;  // declared first: outlives the BVHs in bodies and links
  std::vector<Body> bodies;  // statics and objects in the order added
  std::vector<int> static_bodies, object_bodies;  // id -> index into bodies
  std::vector<Link> links;
  int link_vertices = 0;
  bool committed = false;

  explicit Impl(Options o) : options(o) {}

  void ReleaseScenes() {
    for (Body& b : bodies) b.tree.reset();
    for (Link& l : links) l.tree.reset();
  }

  void Invalidate() {
    ReleaseScenes();
    committed = false;
  }

  int AddBody(const char* function, std::string name, TriangleMesh mesh, bool is_static) {
    const std::string problem = SolidMeshProblem(mesh);
    PUSHGRASP_REQUIRE(problem.empty(), std::string(function) + ": mesh of '" + name + "' " + problem);
    Invalidate();
    Body body;
    body.name = std::move(name);
    body.mesh = std::move(mesh);
    body.is_static = is_static;
    std::vector<int>& ids = is_static ? static_bodies : object_bodies;
    body.id = static_cast<int>(ids.size());
    ids.push_back(static_cast<int>(bodies.size()));
    bodies.push_back(std::move(body));
    return bodies.back().id;
  }

  /// Builds the Embree BVH of a mesh's triangle boxes.
  BoxTree BuildTree(const CullingMesh& m, const std::string& what) {
    try {
      return BoxTree(device, m.triangle_boxes);
    } catch (const std::runtime_error& e) {
      throw std::runtime_error("CollisionWorld::Commit: " + std::string(e.what()) + " while building the BVH of " +
                               what + " (" + std::to_string(m.TriangleCount()) + " triangles, box [" +
                               Num(m.box.lo[0]) + ", " + Num(m.box.hi[0]) + "] x [" + Num(m.box.lo[1]) + ", " +
                               Num(m.box.hi[1]) + "] x [" + Num(m.box.lo[2]) + ", " + Num(m.box.hi[2]) + "])");
    }
  }

  void Commit() {
    ReleaseScenes();
    link_vertices = 0;
    for (Body& b : bodies) {
      b.Prepare();
      if (b.TriangleCount() > 0 && b.TriangleCount() >= options.embree_min_triangles) {
        b.tree = BuildTree(b, (b.is_static ? "static body '" : "object '") + b.name + "'");
      }
    }
    for (std::size_t i = 0; i < links.size(); ++i) {
      Link& l = links[i];
      l.PrepareLink();
      l.vertex_offset = link_vertices;
      link_vertices += static_cast<int>(l.mesh.vertices.size());
      if (l.TriangleCount() > 0 && l.TriangleCount() >= options.embree_min_triangles) {
        l.tree = BuildTree(l, "link " + std::to_string(i));
      }
    }
    committed = true;
  }

  void CheckQuery(const char* function, std::span<const Isometry3d> poses) const {
    if (!committed) throw std::logic_error(std::string(function) + ": call Commit() after the last change first");
    PUSHGRASP_REQUIRE(poses.size() == links.size(), std::string(function) + ": got " + std::to_string(poses.size()) +
                                                         " link poses for a robot of " + std::to_string(links.size()) +
                                                         " links");
    for (std::size_t i = 0; i < poses.size(); ++i) {
      PUSHGRASP_REQUIRE(poses[i].matrix().allFinite(),
                        std::string(function) + ": pose of link " + std::to_string(i) + " is not finite");
      const Eigen::Matrix3d R = poses[i].linear();
      const double error = (R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
      PUSHGRASP_REQUIRE(error <= kOrthonormalTolerance, std::string(function) + ": pose of link " + std::to_string(i) +
                                                            " is not rigid: |R^T R - I| = " + Num(error) + " > " +
                                                            Num(kOrthonormalTolerance));
    }
  }

  /// The link's world box: its link-frame box posed (|R| half extents) and widened; contains
  /// every posed vertex.
  static Box LinkWorldBox(const Link& link, const Isometry3d& X_WL) {
    const Vec3 c = X_WL * link.center;
    const Vec3 h = X_WL.linear().cwiseAbs() * link.half;
    const double margin = kMargin * (1.0 + X_WL.translation().cwiseAbs().maxCoeff() + link.radius);
    Box box;
    for (int i = 0; i < 3; ++i) {
      box.lo[i] = c[i] - h[i] - margin;
      box.hi[i] = c[i] + h[i] + margin;
    }
    return box;
  }

  /// False only if p is certainly outside the posed link: p mapped back to the link frame lies
  /// outside the link-frame box widened by the margin (an oriented-box test in the world).
  static bool MayContain(const PosedLink& posed, const Vec3& p) {
    const Link& link = *posed.link;
    const Vec3 p_L = posed.X_WL->linear().transpose() * (p - posed.X_WL->translation());
    const double margin = posed.margin + kMargin * p.cwiseAbs().maxCoeff();
    return ((p_L - link.center).cwiseAbs() - link.half).maxCoeff() <= margin;
  }

  /// Whether some candidate link triangle meets some candidate body triangle (both lists in the
  /// scratch): a nested loop with exact box tests before the narrow phase. (One BVH query per
  /// triangle of one list was tried instead; it was slower at every size measured, up to 4k
  /// triangles per mesh, because the boxes of long thin triangles meet many others anyway.)
  static bool CandidatePairsMeet(const PosedLink& posed, const Body& body) {
    const Link& link = *posed.link;
    for (const auto& [k, world_box] : posed.scratch->link_candidates) {
      const Triangle& t = link.mesh.triangles[static_cast<std::size_t>(k)];
      const Vec3* a[3] = {nullptr, nullptr, nullptr};  // posed on the first pair that needs them
      for (const int b : posed.scratch->body_candidates) {
        if (!Overlap(world_box, body.triangle_boxes[static_cast<std::size_t>(b)])) continue;
        if (a[0] == nullptr) {
          for (int i = 0; i < 3; ++i) a[i] = &posed.Vertex(t[static_cast<std::size_t>(i)]);
        }
        const Triangle& u = body.mesh.triangles[static_cast<std::size_t>(b)];
        if (TrianglesIntersect(*a[0], *a[1], *a[2], body.Vertex(u, 0), body.Vertex(u, 1), body.Vertex(u, 2))) return true;
      }
    }
    return false;
  }

  /// Exactly SolidsPenetrate(posed link mesh, body mesh) for a link whose world box meets the
  /// body's box.
  bool LinkPenetratesBody(const PosedLink& posed, const Box& link_box, const Body& body) const {
    const Link& link = *posed.link;
    Scratch& s = *posed.scratch;
    const Box region = Intersection(link_box, body.box);

    // Triangle pairs: both sides culled to the region, exact boxes, then the narrow phase.
    s.body_candidates.clear();
    const Vec3 lo(region.lo[0], region.lo[1], region.lo[2]), hi(region.hi[0], region.hi[1], region.hi[2]);
    const Vec3 centre_W = 0.5 * (lo + hi);
    const Vec3& t_WL = posed.X_WL->translation();
    const double scale = 1.0 + std::max(t_WL.cwiseAbs().maxCoeff(), centre_W.cwiseAbs().maxCoeff()) + link.radius;
    const double radius = 0.5 * (hi - lo).norm() + kMargin * (scale + (hi - lo).norm());
    if (body.tree) {
      BodyQuery query{&body, &region, &s.body_candidates};
      body.tree->VisitSphere(centre_W, radius, &VisitBodyTriangle, &query);
    } else {
      for (int k = 0; k < body.TriangleCount(); ++k) {
        if (Overlap(body.triangle_boxes[static_cast<std::size_t>(k)], region)) s.body_candidates.push_back(k);
      }
    }
    if (!s.body_candidates.empty()) {
      s.link_candidates.clear();
      LinkQuery query{&posed, &region, posed.X_WL->linear().transpose() * (centre_W - t_WL), radius * radius};
      if (link.tree) {
        link.tree->VisitSphere(query.center_L, radius, &VisitLinkTriangle, &query);
      } else {
        for (int k = 0; k < link.TriangleCount(); ++k) CollectLinkTriangle(query, k);
      }
      if (CandidatePairsMeet(posed, body)) return true;
    }

    // No triangles meet: one solid inside the other, decided by component representatives.
    for (const int v : link.representatives) {
      const Vec3& p = posed.Vertex(v);
      if (Contains(body.box, p) && body.SolidContains(p)) return true;
    }
    for (const int v : body.representatives) {
      const Vec3& p = body.mesh.vertices[static_cast<std::size_t>(v)];
      if (Contains(link_box, p) && MayContain(posed, p) && PointInSolid(p, posed.AllVertices(), link.mesh.triangles)) {
        return true;
      }
    }
    return false;
  }

  /// Calls on_hit(body index) for penetrated bodies not marked done in the scratch; on_hit
  /// returns true to stop. Bodies marked done (by on_hit or beforehand) are skipped.
  template <class OnHit>
  void Run(std::span<const Isometry3d> poses, Scratch& s, OnHit&& on_hit) const {
    for (std::size_t i = 0; i < links.size(); ++i) {
      const Link& link = links[i];
      if (link.mesh.triangles.empty()) continue;
      const Box link_box = LinkWorldBox(link, poses[i]);
      const PosedLink posed(&link, &poses[i], &s);
      for (std::size_t j = 0; j < bodies.size(); ++j) {
        if (s.body_done[j] || !Overlap(link_box, bodies[j].box)) continue;
        if (LinkPenetratesBody(posed, link_box, bodies[j]) && on_hit(j)) return;
      }
    }
  }

  Scratch& BeginQuery() const {
    Scratch& s = ThreadScratch();
    s.Begin(link_vertices, static_cast<int>(bodies.size()));
    return s;
  }

  Penetrations Collect(const std::vector<char>& hit) const {
    Penetrations result;
    for (std::size_t j = 0; j < bodies.size(); ++j) {
      if (!hit[j]) continue;
      if (bodies[j].is_static) {
        result.static_hit = true;
      } else {
        result.objects.push_back(bodies[j].id);
      }
    }
    std::sort(result.objects.begin(), result.objects.end());
    return result;
  }
};

CollisionWorld::CollisionWorld() : CollisionWorld(Options{}) {}
CollisionWorld::CollisionWorld(Options options) {
  PUSHGRASP_REQUIRE(options.embree_min_triangles >= 0, "CollisionWorld: Options::embree_min_triangles must be >= 0, got " +
                                                          std::to_string(options.embree_min_triangles));
  impl_ = std::make_unique<Impl>(options);
}
CollisionWorld::~CollisionWorld() = default;
CollisionWorld::CollisionWorld(CollisionWorld&&) noexcept = default;
CollisionWorld& CollisionWorld::operator=(CollisionWorld&&) noexcept = default;

CollisionWorld::Impl& CollisionWorld::Checked() const {
  if (!impl_) throw std::logic_error("CollisionWorld: used after being moved from");
  return *impl_;
}

int CollisionWorld::AddStatic(std::string name, TriangleMesh mesh_in_world) {
  return Checked().AddBody("CollisionWorld::AddStatic", std::move(name), std::move(mesh_in_world), true);
}

int CollisionWorld::AddObject(std::string name, const geometry::Prism& prism) {
  Impl& impl = Checked();
  TriangleMesh mesh = geometry::PrismMesh(prism);
  const int id = impl.AddBody("CollisionWorld::AddObject", std::move(name), std::move(mesh), false);
  Body& body = impl.bodies.back();
  body.is_prism = true;
  body.z0 = prism.z0;
  body.z1 = prism.z1;
  const auto add_ring = [&](const geometry::Ring2d& ring) {
    body.ring_start.push_back(static_cast<int>(body.ring_points.size()));
    body.ring_points.insert(body.ring_points.end(), ring.begin(), ring.end());
  };
  for (const geometry::PolygonWithHoles2d& polygon : prism.footprint) {
    add_ring(polygon.outer);
    for (const geometry::Ring2d& hole : polygon.holes) add_ring(hole);
  }
  body.ring_start.push_back(static_cast<int>(body.ring_points.size()));
  return id;
}

int CollisionWorld::AddObjectMesh(std::string name, TriangleMesh mesh_in_world) {
  return Checked().AddBody("CollisionWorld::AddObjectMesh", std::move(name), std::move(mesh_in_world), false);
}

void CollisionWorld::SetRobot(std::vector<TriangleMesh> link_meshes_in_link_frames) {
  Impl& impl = Checked();
  for (std::size_t i = 0; i < link_meshes_in_link_frames.size(); ++i) {
    const std::string problem = SolidMeshProblem(link_meshes_in_link_frames[i]);
    PUSHGRASP_REQUIRE(problem.empty(), "CollisionWorld::SetRobot: mesh of link " + std::to_string(i) + " " + problem);
  }
  impl.Invalidate();
  impl.links.clear();
  for (TriangleMesh& mesh : link_meshes_in_link_frames) {
    Link link;
    link.mesh = std::move(mesh);
    impl.links.push_back(std::move(link));
  }
}

void CollisionWorld::Commit() { Checked().Commit(); }

CollisionWorld::Penetrations CollisionWorld::RobotPenetrations(std::span<const Eigen::Isometry3d> link_poses) const {
  const Impl& impl = Checked();
  impl.CheckQuery("CollisionWorld::RobotPenetrations", link_poses);
  Scratch& s = impl.BeginQuery();
  bool static_hit = false;
  impl.Run(link_poses, s, [&](std::size_t j) {
    if (impl.bodies[j].is_static) {
      // One static hit answers for all static bodies.
      static_hit = true;
      for (const int b : impl.static_bodies) s.body_done[static_cast<std::size_t>(b)] = 1;
    }
    s.body_done[j] = 2;
    return false;
  });
  Penetrations result;
  result.static_hit = static_hit;
  for (const int b : impl.object_bodies) {
    if (s.body_done[static_cast<std::size_t>(b)] == 2) result.objects.push_back(impl.bodies[static_cast<std::size_t>(b)].id);
  }
  return result;
}

bool CollisionWorld::RobotIsFree(std::span<const Eigen::Isometry3d> link_poses,
                                 std::span<const int> ignored_objects) const {
  const Impl& impl = Checked();
  impl.CheckQuery("CollisionWorld::RobotIsFree", link_poses);
  for (const int id : ignored_objects) {
    PUSHGRASP_REQUIRE(id >= 0 && id < static_cast<int>(impl.object_bodies.size()),
                      "CollisionWorld::RobotIsFree: ignored object id " + std::to_string(id) + " is not one of the " +
                          std::to_string(impl.object_bodies.size()) + " objects");
  }
  Scratch& s = impl.BeginQuery();
  for (const int id : ignored_objects) s.body_done[static_cast<std::size_t>(impl.object_bodies[static_cast<std::size_t>(id)])] = 1;
  bool free = true;
  impl.Run(link_poses, s, [&](std::size_t) {
    free = false;
    return true;
  });
  return free;
}

CollisionWorld::Penetrations CollisionWorld::RobotPenetrationsBruteForce(
    std::span<const Eigen::Isometry3d> link_poses) const {
  const Impl& impl = Checked();
  impl.CheckQuery("CollisionWorld::RobotPenetrationsBruteForce", link_poses);
  std::vector<char> hit(impl.bodies.size(), 0);
  for (std::size_t i = 0; i < impl.links.size(); ++i) {
    const TriangleMesh posed = impl.links[i].mesh.Transformed(link_poses[i]);
    for (std::size_t j = 0; j < impl.bodies.size(); ++j) {
      if (SolidsPenetrate(posed, impl.bodies[j].mesh)) hit[j] = 1;
    }
  }
  return impl.Collect(hit);
}

int CollisionWorld::NumLinks() const { return static_cast<int>(Checked().links.size()); }
int CollisionWorld::NumStatics() const { return static_cast<int>(Checked().static_bodies.size()); }
int CollisionWorld::NumObjects() const { return static_cast<int>(Checked().object_bodies.size()); }

namespace {
template <class T>
const T& At(const std::vector<T>& items, const std::vector<int>& index, int id, const char* what) {
  if (id < 0 || id >= static_cast<int>(index.size())) {
    throw std::out_of_range(std::string("CollisionWorld: no ") + what + " with id " + std::to_string(id) + " (there are " +
                            std::to_string(index.size()) + ")");
  }
  return items[static_cast<std::size_t>(index[static_cast<std::size_t>(id)])];
}
}  // namespace

const std::string& CollisionWorld::StaticName(int static_id) const {
  const Impl& impl = Checked();
  return At(impl.bodies, impl.static_bodies, static_id, "static body").name;
}
const std::string& CollisionWorld::ObjectName(int object_id) const {
  const Impl& impl = Checked();
  return At(impl.bodies, impl.object_bodies, object_id, "object").name;
}
const TriangleMesh& CollisionWorld::StaticMesh(int static_id) const {
  const Impl& impl = Checked();
  return At(impl.bodies, impl.static_bodies, static_id, "static body").mesh;
}
const TriangleMesh& CollisionWorld::ObjectMesh(int object_id) const {
  const Impl& impl = Checked();
  return At(impl.bodies, impl.object_bodies, object_id, "object").mesh;
}
const TriangleMesh& CollisionWorld::LinkMesh(int link) const {
  const Impl& impl = Checked();
  if (link < 0 || link >= static_cast<int>(impl.links.size())) {
    throw std::out_of_range("CollisionWorld: no link " + std::to_string(link) + " (there are " +
                            std::to_string(impl.links.size()) + ")");
  }
  return impl.links[static_cast<std::size_t>(link)].mesh;
}

}  // namespace pushgrasp::robot
