#pragma once
/// Robot self-collision: whether two of the robot's link solids penetrate each other at given
/// link poses, over the pairs that can collide (MoveIt's convention: adjacent links and the
/// SRDF's disabled pairs are not checked).
///
/// The checked pairs: every two links with collision geometry, except
///  - adjacent links: two links are adjacent iff the path between them in the joint tree passes
///    only through links without collision geometry (none, for the parent and child of one
///    joint). So a link without geometry is skipped through: its neighbours (parent side and
///    every child side) are adjacent to each other, as MoveIt's setup assistant connects them.
///    For the WAM: wam_link7 and bhand_palm (through wam_tool), bhand_palm and bhand_finger1
///    (through bhand_finger1_knuckle);
///  - the disabled pairs given (an SRDF's <disable_collisions>, srdf_loader.hpp).
///
/// Semantics as CollisionWorld's (geometry/mesh_queries.hpp): each link is the closed solid its
/// closed mesh bounds, posed by its link pose; a pair collides iff the two solids intersect,
/// touching included, or one lies inside the other. Every answer equals the brute-force oracle
/// SolidsPenetrate(mesh_a.Transformed(X_Wa), mesh_b.Transformed(X_Wb)) exactly: the culling is
/// conservative and every surviving triangle pair is decided by the same exact narrow phase on
/// the same posed double coordinates.
///
/// How a query runs, per checked pair (a, b):
///  1. The links' world boxes (link-frame boxes posed with |R|, widened by 1e-7 of the scale)
///     must overlap, and then the oriented boxes must not be separated by any of their 15 axes
///     (projections compared in the world, widened likewise); most pairs end here, without
///     posing a vertex.
///  2. The links' vertices are posed (once per query and link), and their exact boxes, and
///     each triangle's, computed from the posed vertices. Q = (box a) ∩ (box b); the triangles of
///     each link whose boxes meet Q are the candidates, and candidate pairs whose boxes meet go to
///     TrianglesIntersect. The first hit decides the pair.
///  3. No triangle meets: containment, by the component representatives of each link inside the
///     other's box and solid (PointInSolid).
/// Cost, for the shipped WAM (12 links with geometry, 55 checked pairs): 1.1 us median per
/// configuration with the hand open, ~16,000x faster than the oracle; 49 us when fingers
/// interpenetrate (robot/README.md; bench/robot_bench.cpp measures it).

#include <Eigen/Geometry>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "robot/robot_model.hpp"
#include "robot/srdf_loader.hpp"

namespace pushgrasp::robot {

class SelfCollision {
 public:
  /// Two links by index (model.links order), first < second.
  struct LinkPair {
    int first = 0, second = 0;
    bool operator==(const LinkPair&) const = default;
    auto operator<=>(const LinkPair&) const = default;
  };

  /// The checker for `model`'s links and collision meshes (copied), with the pairs in `disabled`
  /// not checked. Throws std::invalid_argument naming the link unless every link's mesh passes
  /// CheckInvariants and IsClosed (an empty mesh is a link without geometry), and naming the
  /// pair if a disabled pair names a link the model does not have or one link twice.
  explicit SelfCollision(const RobotModel& model, std::span<const DisabledCollision> disabled = {});
  ~SelfCollision();
  SelfCollision(SelfCollision&&) noexcept;
  SelfCollision& operator=(SelfCollision&&) noexcept;
  SelfCollision(const SelfCollision&) = delete;
  SelfCollision& operator=(const SelfCollision&) = delete;

  /// The pairs every query checks, ascending.
  const std::vector<LinkPair>& CheckedPairs() const;
  /// The pairs of links with geometry left out as adjacent (the rule in the file comment),
  /// ascending. Disabled pairs that are not adjacent are in neither list.
  const std::vector<LinkPair>& AdjacentPairs() const;
  int NumLinks() const;
  /// Throws std::out_of_range for a bad index.
  const std::string& LinkName(int link) const;
  /// "'wam_link3' and 'wam_link5'", for messages.
  std::string Describe(const LinkPair& pair) const;

  /// The checked pairs whose solids penetrate with link i at pose link_poses[i] = X_WL_i
  /// (model.links order: Arm::LinkPoses), ascending. Exact (see the file comment). Thread-safe
  /// (const; per-thread scratch). Throws std::invalid_argument unless there is one pose per link
  /// and those of the links with geometry are finite with an orthonormal linear part (to 1e-9).
  std::vector<LinkPair> CollidingPairs(std::span<const Eigen::Isometry3d> link_poses) const;

  /// The first colliding pair in CheckedPairs() order, or nullopt: stops at the first hit.
  /// Throws as CollidingPairs does.
  std::optional<LinkPair> FirstCollidingPair(std::span<const Eigen::Isometry3d> link_poses) const;

  /// True iff no checked pair penetrates (FirstCollidingPair is nullopt). Throws as
  /// CollidingPairs does.
  bool IsFree(std::span<const Eigen::Isometry3d> link_poses) const;

  /// The oracle: SolidsPenetrate on the posed meshes (TriangleMesh::Transformed) of every
  /// checked pair, no culling. For tests and benchmarks; O(triangles^2) per pair. Throws as
  /// CollidingPairs does.
  std::vector<LinkPair> CollidingPairsBruteForce(std::span<const Eigen::Isometry3d> link_poses) const;

 private:
  struct Impl;
  /// *impl_; throws std::logic_error for a moved-from checker.
  const Impl& Checked() const;
  std::unique_ptr<Impl> impl_;
};

}  // namespace pushgrasp::robot
