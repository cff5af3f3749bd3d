#include "robot/self_collision.hpp"

#include <algorithm>
#include <cstdint>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "geometry/errors/contract.hpp"
#include "geometry/mesh_queries.hpp"
#include "geometry/triangle_intersection.hpp"
#include "robot/internal/aabb.hpp"

namespace pushgrasp::robot {

namespace {

using Eigen::Isometry3d;
using geometry::PointInSolid;
using geometry::SolidsPenetrate;
using geometry::Triangle;
using geometry::TrianglesIntersect;
using internal::Box;
using internal::Contains;
using internal::Intersection;
using internal::Overlap;

/// As in CollisionWorld: stage 1's posed boxes are widened by this times the coordinates' scale
/// (posing rounds at ~1e-16 of it; an orthonormal tolerance of 1e-9 distorts by ~1e-9 of it).
constexpr double kMargin = 1e-7;
constexpr double kOrthonormalTolerance = 1e-9;

std::string Num(double v) {
  std::ostringstream out;
  out.precision(17);
  out << v;
  return out.str();
}

/// A link with collision geometry and what queries need of it.
struct GeometryLink {
  int index = 0;  // in model.links
  TriangleMesh mesh;
  Vec3 center = Vec3::Zero(), half = Vec3::Zero();  // link-frame box
  double radius = 0;                                 // largest |p_L|
  std::vector<int> representatives;
  int vertex_offset = 0, triangle_offset = 0;  // into the scratch arrays
};

/// Per-thread workspace: posed vertices and triangle boxes (valid where stamp == epoch), and
/// each link's stage-1 and exact boxes.
struct Scratch {
  std::vector<Vec3> world;
  std::vector<Box> triangle_boxes;
  std::vector<Box> coarse, exact;  // per geometry link
  std::vector<std::uint32_t> stamp;  // per geometry link: its vertices and exact boxes are posed
  std::uint32_t epoch = 0;
  std::vector<int> candidates_a, candidates_b;

  void Begin(int links, int vertices, int triangles) {
    if (world.size() < static_cast<std::size_t>(vertices)) world.resize(static_cast<std::size_t>(vertices));
    if (triangle_boxes.size() < static_cast<std::size_t>(triangles)) triangle_boxes.resize(static_cast<std::size_t>(triangles));
    if (coarse.size() < static_cast<std::size_t>(links)) {
      coarse.resize(static_cast<std::size_t>(links));
      exact.resize(static_cast<std::size_t>(links));
      stamp.resize(static_cast<std::size_t>(links), 0);
    }
    if (++epoch == 0) {
      std::fill(stamp.begin(), stamp.end(), 0);
      epoch = 1;
    }
  }
};

Scratch& ThreadScratch() {
  thread_local Scratch scratch;
  return scratch;
}

}  // namespace

struct SelfCollision::Impl {
  std::vector<std::string> names;      // every link, model order
  std::vector<int> geometry_of;        // model index -> index into links, or -1
  std::vector<GeometryLink> links;     // the links with geometry, model order
  std::vector<LinkPair> checked, adjacent;      // model indices
  std::vector<std::pair<int, int>> checked_geometry;  // the checked pairs as indices into links
  int vertices = 0, triangles = 0;

  void CheckQuery(const char* function, std::span<const Isometry3d> poses) const {
    PUSHGRASP_REQUIRE(poses.size() == names.size(), std::string(function) + ": got " + std::to_string(poses.size()) +
                                                        " link poses for a robot of " + std::to_string(names.size()) +
                                                        " links");
    for (const GeometryLink& link : links) {
      const Isometry3d& pose = poses[static_cast<std::size_t>(link.index)];
      PUSHGRASP_REQUIRE(pose.matrix().allFinite(), std::string(function) + ": pose of link '" +
                                                       names[static_cast<std::size_t>(link.index)] + "' is not finite");
      const Eigen::Matrix3d R = pose.linear();
      const double error = (R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
      PUSHGRASP_REQUIRE(error <= kOrthonormalTolerance,
                        std::string(function) + ": pose of link '" + names[static_cast<std::size_t>(link.index)] +
                            "' is not rigid: |R^T R - I| = " + Num(error) + " > " + Num(kOrthonormalTolerance));
    }
  }

  /// Stage 1: every link's link-frame box posed with |R| and widened; contains every posed vertex.
  void CoarseBoxes(std::span<const Isometry3d> poses, Scratch& s) const {
    for (std::size_t g = 0; g < links.size(); ++g) {
      const GeometryLink& link = links[g];
      const Isometry3d& X = poses[static_cast<std::size_t>(link.index)];
      const Vec3 c = X * link.center;
      const Vec3 h = X.linear().cwiseAbs() * link.half;
      const double margin = kMargin * (1.0 + X.translation().cwiseAbs().maxCoeff() + link.radius);
      Box& box = s.coarse[g];
      for (int i = 0; i < 3; ++i) {
        box.lo[i] = c[i] - h[i] - margin;
        box.hi[i] = c[i] + h[i] + margin;
      }
    }
  }

  /// Poses link g's vertices (X_WL * p_L: the arithmetic of TriangleMesh::Transformed) and computes
  /// its triangle boxes and exact box from them, once per query.
  void Pose(std::size_t g, std::span<const Isometry3d> poses, Scratch& s) const {
    if (s.stamp[g] == s.epoch) return;
    s.stamp[g] = s.epoch;
    const GeometryLink& link = links[g];
    const Isometry3d& X = poses[static_cast<std::size_t>(link.index)];
    Vec3* world = s.world.data() + link.vertex_offset;
    for (std::size_t v = 0; v < link.mesh.vertices.size(); ++v) world[v] = X * link.mesh.vertices[v];
    Box* boxes = s.triangle_boxes.data() + link.triangle_offset;
    for (std::size_t k = 0; k < link.mesh.triangles.size(); ++k) {
      const Triangle& t = link.mesh.triangles[k];
      boxes[k] = internal::BoxOf(world[t[0]], world[t[1]], world[t[2]]);
    }
    s.exact[g] = internal::BoundingBox({boxes, link.mesh.triangles.size()});
  }

  /// False only if the posed link-frame boxes of ga and gb (oriented boxes; parallelepipeds for
  /// a linear part orthonormal only to 1e-9) are certainly disjoint: a separating axis among the
  /// 15 of the two boxes (their axes and the cross products of axis pairs), with the projections
  /// compared in the world and widened by the margin, which covers the rounding of posing and of
  /// this test. Any direction may separate, so a badly rounded cross product only costs culling.
  bool OrientedBoxesMayMeet(std::size_t ga, std::size_t gb, std::span<const Isometry3d> poses) const {
    const GeometryLink& a = links[ga];
    const GeometryLink& b = links[gb];
    const Isometry3d& Xa = poses[static_cast<std::size_t>(a.index)];
    const Isometry3d& Xb = poses[static_cast<std::size_t>(b.index)];
    const Eigen::Matrix3d A = Xa.linear(), B = Xb.linear();
    const Vec3 d = Xb * b.center - Xa * a.center;
    const double margin = kMargin * (1.0 + Xa.translation().cwiseAbs().maxCoeff() +
                                     Xb.translation().cwiseAbs().maxCoeff() + a.radius + b.radius);
    const auto separates = [&](const Vec3& L) {
      const double reach = (L.transpose() * A).cwiseAbs().dot(a.half) + (L.transpose() * B).cwiseAbs().dot(b.half);
      return std::abs(L.dot(d)) > reach + margin * L.cwiseAbs().sum();
    };
    for (int i = 0; i < 3; ++i) {
      if (separates(A.col(i)) || separates(B.col(i))) return false;
    }
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) {
        if (separates(A.col(i).cross(B.col(j)))) return false;
      }
    }
    return true;
  }

  /// Exactly SolidsPenetrate of the posed links ga and gb (indices into links).
  bool Penetrate(std::size_t ga, std::size_t gb, std::span<const Isometry3d> poses, Scratch& s) const {
    if (!Overlap(s.coarse[ga], s.coarse[gb]) || !OrientedBoxesMayMeet(ga, gb, poses)) return false;
    Pose(ga, poses, s);
    Pose(gb, poses, s);
    const Box& box_a = s.exact[ga];
    const Box& box_b = s.exact[gb];
    // Every solid lies in its vertices' box, and the boxes are exact for the posed coordinates.
    if (!Overlap(box_a, box_b)) return false;
    const GeometryLink& a = links[ga];
    const GeometryLink& b = links[gb];
    const Vec3* world_a = s.world.data() + a.vertex_offset;
    const Vec3* world_b = s.world.data() + b.vertex_offset;
    const Box* boxes_a = s.triangle_boxes.data() + a.triangle_offset;
    const Box* boxes_b = s.triangle_boxes.data() + b.triangle_offset;
    // A triangle of a lies in box a, so it can meet b only if its box meets Q = box a ∩ box b.
    const Box region = Intersection(box_a, box_b);
    s.candidates_a.clear();
    s.candidates_b.clear();
    for (int k = 0; k < static_cast<int>(a.mesh.triangles.size()); ++k) {
      if (Overlap(boxes_a[k], region)) s.candidates_a.push_back(k);
    }
    if (!s.candidates_a.empty()) {
      for (int k = 0; k < static_cast<int>(b.mesh.triangles.size()); ++k) {
        if (Overlap(boxes_b[k], region)) s.candidates_b.push_back(k);
      }
    }
    for (const int i : s.candidates_a) {
      const Triangle& t = a.mesh.triangles[static_cast<std::size_t>(i)];
      for (const int j : s.candidates_b) {
        if (!Overlap(boxes_a[i], boxes_b[j])) continue;
        const Triangle& u = b.mesh.triangles[static_cast<std::size_t>(j)];
        if (TrianglesIntersect(world_a[t[0]], world_a[t[1]], world_a[t[2]], world_b[u[0]], world_b[u[1]], world_b[u[2]])) {
          return true;
        }
      }
    }
    // No triangles meet: one solid inside the other, decided by component representatives.
    const std::span<const Vec3> all_a(world_a, a.mesh.vertices.size()), all_b(world_b, b.mesh.vertices.size());
    for (const int v : a.representatives) {
      if (Contains(box_b, world_a[v]) && PointInSolid(world_a[v], all_b, b.mesh.triangles)) return true;
    }
    for (const int v : b.representatives) {
      if (Contains(box_a, world_b[v]) && PointInSolid(world_b[v], all_a, a.mesh.triangles)) return true;
    }
    return false;
  }

  /// Calls on_hit(k) for each checked pair k that penetrates, in order, until it returns true.
  template <class OnHit>
  void Run(std::span<const Isometry3d> poses, OnHit&& on_hit) const {
    Scratch& s = ThreadScratch();
    s.Begin(static_cast<int>(links.size()), vertices, triangles);
    CoarseBoxes(poses, s);
    for (std::size_t k = 0; k < checked_geometry.size(); ++k) {
      const auto [ga, gb] = checked_geometry[k];
      if (Penetrate(static_cast<std::size_t>(ga), static_cast<std::size_t>(gb), poses, s) && on_hit(k)) return;
    }
  }
};

SelfCollision::SelfCollision(const RobotModel& model, std::span<const DisabledCollision> disabled)
    : impl_(std::make_unique<Impl>()) {
  Impl& impl = *impl_;
  std::map<std::string, int> index;
  for (const Link& link : model.links) {
    const int i = static_cast<int>(impl.names.size());
    impl.names.push_back(link.name);
    index.emplace(link.name, i);
    const TriangleMesh& mesh = link.collision;
    if (mesh.triangles.empty()) {
      impl.geometry_of.push_back(-1);
      continue;
    }
    std::string problem;
    try {
      mesh.CheckInvariants();
    } catch (const std::logic_error& e) {
      problem = std::string(" is invalid: ") + e.what();
    }
    if (problem.empty() && !mesh.IsClosed()) {
      problem = " (" + std::to_string(mesh.triangles.size()) +
                " triangles) is not closed: every edge must be used by exactly two triangles, once in each direction";
    }
    PUSHGRASP_REQUIRE(problem.empty(), "SelfCollision: collision mesh of link '" + link.name + "'" + problem);
    impl.geometry_of.push_back(static_cast<int>(impl.links.size()));
    GeometryLink g;
    g.index = i;
    g.mesh = mesh;
    Vec3 lo = mesh.vertices.front(), hi = mesh.vertices.front();
    for (const Vec3& p : mesh.vertices) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
      g.radius = std::max(g.radius, p.norm());
    }
    g.center = 0.5 * (lo + hi);
    g.half = 0.5 * (hi - lo);
    g.representatives = geometry::ComponentRepresentatives(mesh);
    g.vertex_offset = impl.vertices;
    g.triangle_offset = impl.triangles;
    impl.vertices += static_cast<int>(mesh.vertices.size());
    impl.triangles += static_cast<int>(mesh.triangles.size());
    impl.links.push_back(std::move(g));
  }

  // Adjacency: from each link with geometry, walk the tree (both ways) through links without
  // geometry; every link with geometry reached is adjacent to it.
  std::vector<std::vector<int>> neighbours(impl.names.size());
  for (const Joint& joint : model.joints) {
    const auto parent = index.find(joint.parent), child = index.find(joint.child);
    PUSHGRASP_REQUIRE(parent != index.end() && child != index.end(),
                      "SelfCollision: joint '" + joint.name + "' connects links the model does not have");
    neighbours[static_cast<std::size_t>(parent->second)].push_back(child->second);
    neighbours[static_cast<std::size_t>(child->second)].push_back(parent->second);
  }
  std::set<LinkPair> adjacent;
  for (const GeometryLink& link : impl.links) {
    std::vector<int> stack = {link.index};
    std::vector<char> seen(impl.names.size(), 0);
    seen[static_cast<std::size_t>(link.index)] = 1;
    while (!stack.empty()) {
      const int at = stack.back();
      stack.pop_back();
      for (const int next : neighbours[static_cast<std::size_t>(at)]) {
        if (seen[static_cast<std::size_t>(next)]) continue;
        seen[static_cast<std::size_t>(next)] = 1;
        if (impl.geometry_of[static_cast<std::size_t>(next)] >= 0) {
          adjacent.insert({std::min(link.index, next), std::max(link.index, next)});
        } else {
          stack.push_back(next);
        }
      }
    }
  }
  impl.adjacent.assign(adjacent.begin(), adjacent.end());

  std::set<LinkPair> off;
  for (const DisabledCollision& d : disabled) {
    const auto a = index.find(d.link1), b = index.find(d.link2);
    PUSHGRASP_REQUIRE(a != index.end() && b != index.end() && a->second != b->second,
                      "SelfCollision: disabled pair '" + d.link1 + "', '" + d.link2 +
                          "' must name two different links of the model");
    off.insert({std::min(a->second, b->second), std::max(a->second, b->second)});
  }
  for (std::size_t ga = 0; ga < impl.links.size(); ++ga) {
    for (std::size_t gb = ga + 1; gb < impl.links.size(); ++gb) {
      const LinkPair pair{impl.links[ga].index, impl.links[gb].index};
      if (adjacent.count(pair) || off.count(pair)) continue;
      impl.checked.push_back(pair);
      impl.checked_geometry.emplace_back(static_cast<int>(ga), static_cast<int>(gb));
    }
  }
}

SelfCollision::~SelfCollision() = default;
SelfCollision::SelfCollision(SelfCollision&&) noexcept = default;
SelfCollision& SelfCollision::operator=(SelfCollision&&) noexcept = default;

const SelfCollision::Impl& SelfCollision::Checked() const {
  if (!impl_) throw std::logic_error("SelfCollision: used after being moved from");
  return *impl_;
}

const std::vector<SelfCollision::LinkPair>& SelfCollision::CheckedPairs() const { return Checked().checked; }
const std::vector<SelfCollision::LinkPair>& SelfCollision::AdjacentPairs() const { return Checked().adjacent; }
int SelfCollision::NumLinks() const { return static_cast<int>(Checked().names.size()); }

const std::string& SelfCollision::LinkName(int link) const {
  const Impl& impl = Checked();
  if (link < 0 || link >= static_cast<int>(impl.names.size())) {
    throw std::out_of_range("SelfCollision: no link " + std::to_string(link) + " (there are " +
                            std::to_string(impl.names.size()) + ")");
  }
  return impl.names[static_cast<std::size_t>(link)];
}

std::string SelfCollision::Describe(const LinkPair& pair) const {
  return "'" + LinkName(pair.first) + "' and '" + LinkName(pair.second) + "'";
}

std::vector<SelfCollision::LinkPair> SelfCollision::CollidingPairs(std::span<const Isometry3d> link_poses) const {
  const Impl& impl = Checked();
  impl.CheckQuery("SelfCollision::CollidingPairs", link_poses);
  std::vector<LinkPair> hits;
  impl.Run(link_poses, [&](std::size_t k) {
    hits.push_back(impl.checked[k]);
    return false;
  });
  return hits;
}

std::optional<SelfCollision::LinkPair> SelfCollision::FirstCollidingPair(std::span<const Isometry3d> link_poses) const {
  const Impl& impl = Checked();
  impl.CheckQuery("SelfCollision::FirstCollidingPair", link_poses);
  std::optional<LinkPair> hit;
  impl.Run(link_poses, [&](std::size_t k) {
    hit = impl.checked[k];
    return true;
  });
  return hit;
}

bool SelfCollision::IsFree(std::span<const Isometry3d> link_poses) const {
  const Impl& impl = Checked();
  impl.CheckQuery("SelfCollision::IsFree", link_poses);
  bool free = true;
  impl.Run(link_poses, [&](std::size_t) {
    free = false;
    return true;
  });
  return free;
}

std::vector<SelfCollision::LinkPair> SelfCollision::CollidingPairsBruteForce(
    std::span<const Isometry3d> link_poses) const {
  const Impl& impl = Checked();
  impl.CheckQuery("SelfCollision::CollidingPairsBruteForce", link_poses);
  std::vector<TriangleMesh> posed;
  for (const GeometryLink& link : impl.links) posed.push_back(link.mesh.Transformed(link_poses[static_cast<std::size_t>(link.index)]));
  std::vector<LinkPair> hits;
  for (std::size_t k = 0; k < impl.checked.size(); ++k) {
    const auto [ga, gb] = impl.checked_geometry[k];
    if (SolidsPenetrate(posed[static_cast<std::size_t>(ga)], posed[static_cast<std::size_t>(gb)])) {
      hits.push_back(impl.checked[k]);
    }
  }
  return hits;
}

}  // namespace pushgrasp::robot
