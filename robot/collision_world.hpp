#pragma once
/// Penetration queries of the robot against the scene: a static part (support surfaces, shelf
/// walls and ceiling) and movable objects (prisms or meshes), all in the world frame, and a robot
/// given as one collision mesh per link in the link's frame, posed per query.
///
/// Semantics (geometry/mesh_queries.hpp): every body and link is the closed solid its closed mesh
/// bounds; a link penetrates a body iff the two solids intersect, touching included, and a link
/// wholly inside a body (or a body wholly inside a link) penetrates it. Every answer equals the
/// brute-force oracle SolidsPenetrate(link mesh posed in the world, body mesh) exactly, touching
/// cases included: the culling stages below are conservative (they only discard pairs that
/// provably cannot meet, with bounds widened far beyond rounding), and the final decision on
/// every surviving pair is made by the same exact narrow phase on the same double coordinates
/// (link vertices are posed as X_WL * p_L, the arithmetic of TriangleMesh::Transformed).
/// Robot self-collision is not checked here: robot/self_collision.hpp checks it.
///
/// How a query runs, per link L at pose X_WL:
///  1. The link's world box (its link-frame box posed with |R| and widened) against each body's
///     box; most pairs end here, without touching a triangle or Embree.
///  2. For an overlapping pair, with Q = (link box) ∩ (body box): the body triangles whose boxes
///     meet Q, and, if there are any, the link triangles whose link-frame boxes lie within the
///     sphere about Q (mapped into the link frame) and whose posed boxes meet Q. A mesh with at
///     least Options::embree_min_triangles triangles answers its side with an Embree BVH (user
///     geometry whose primitive bounds are the triangle boxes rounded outward to floats,
///     rtcPointQuery with the sphere widened for float rounding); a smaller one by a linear scan,
///     which is faster there (bench/collision_bench.cpp measures both).
///  3. Candidate pairs whose boxes meet go to TrianglesIntersect (link vertices are posed only
///     here, once per query); the first hit decides the pair.
///  4. No triangle meets: containment. A component representative of the link inside the body
///     (a prism: z in [z0, z1] and an exact crossing-parity test in the footprint; a mesh:
///     PointInSolid), or one of the body inside the link (an oriented-box rejection, then
///     PointInSolid on the posed link mesh).
/// Culling bounds are widened by 1e-7 of the coordinates' scale (posing rounds at ~1e-16 of
/// it), so no pair the narrow phase would accept is ever culled. The Embree scenes are built once
/// in Commit(); a query allocates nothing once its per-thread scratch has grown to the world's
/// size (except the result's object list). Cost: about 4.5 us per configuration of a 9-link arm
/// (712 triangles) among 20 prisms and a shelf, ~1400x faster than the oracle
/// (bench/collision_bench.cpp). The pair stage is a nested loop over the candidates, so two
/// meshes of thousands of triangles in deep contact cost O(n^2) box tests.

#include <Eigen/Geometry>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "geometry/mesh.hpp"

namespace pushgrasp::robot {

using geometry::TriangleMesh;

class CollisionWorld {
 public:
  struct Options {
    /// Bodies and links with at least this many triangles get an Embree BVH for step 2; smaller
    /// ones are scanned linearly. 0: Embree for every mesh. Any value gives the same answers.
    int embree_min_triangles = 64;
  };

  /// What the robot penetrates.
  struct Penetrations {
    bool static_hit = false;   ///< some link penetrates some static body
    std::vector<int> objects;  ///< ids (as returned by AddObject*) of penetrated objects, ascending

    bool operator==(const Penetrations&) const = default;
    /// True when nothing is penetrated.
    bool Free() const { return !static_hit && objects.empty(); }
  };

  /// Creates the Embree device. Throws std::runtime_error if Embree cannot create one.
  CollisionWorld();
  explicit CollisionWorld(Options options);
  ~CollisionWorld();
  CollisionWorld(CollisionWorld&&) noexcept;
  CollisionWorld& operator=(CollisionWorld&&) noexcept;
  CollisionWorld(const CollisionWorld&) = delete;
  CollisionWorld& operator=(const CollisionWorld&) = delete;

  /// Adds a static body (support surface, shelf wall, ...) in the world frame and returns its
  /// static id (0, 1, ... in the order added). Prefer one call per part over one merged mesh:
  /// each body is culled by its own box. Throws std::invalid_argument naming the body unless the
  /// mesh passes CheckInvariants and IsClosed (a mesh without triangles is allowed and never
  /// penetrated). Invalidates Commit().
  int AddStatic(std::string name, TriangleMesh mesh_in_world);

  /// Adds a movable object, the prism footprint x [z0, z1] in the world frame, and returns its
  /// object id (0, 1, ... over AddObject and AddObjectMesh in the order added). Its mesh is
  /// PrismMesh(prism); its containment test is the exact prism test, which agrees with that mesh
  /// (the mesh is the prism exactly). Precondition of Prism: footprint polygons with disjoint
  /// interiors. Throws std::invalid_argument (from PrismMesh) for an invalid prism.
  int AddObject(std::string name, const geometry::Prism& prism);

  /// Adds a movable object given as a closed mesh in the world frame; returns its object id.
  /// Throws as AddStatic does.
  int AddObjectMesh(std::string name, TriangleMesh mesh_in_world);

  /// Sets (or replaces) the robot: one collision mesh per link, each in its link's frame (empty
  /// for a link without collision geometry). Throws std::invalid_argument naming the link index
  /// unless each mesh passes CheckInvariants and IsClosed. Invalidates Commit().
  void SetRobot(std::vector<TriangleMesh> link_meshes_in_link_frames);

  /// Builds the culling data and the Embree BVHs. Call after the last Add*/SetRobot and before
  /// any query. Throws std::runtime_error with the body's name and size if Embree fails.
  void Commit();

  /// What the robot penetrates with link i at pose link_poses[i] = X_WL_i. Exact (see the file
  /// comment). Thread-safe (const; per-thread scratch). Throws std::logic_error before Commit()
  /// and std::invalid_argument unless there is one pose per link, each finite with an orthonormal
  /// linear part (to 1e-9).
  Penetrations RobotPenetrations(std::span<const Eigen::Isometry3d> link_poses) const;

  /// True iff no link penetrates a static body or an object outside `ignored_objects`; stops at
  /// the first penetration. Equals RobotPenetrations(...) with the ignored objects removed being
  /// free. Throws as RobotPenetrations does, and std::invalid_argument for an unknown object id.
  bool RobotIsFree(std::span<const Eigen::Isometry3d> link_poses, std::span<const int> ignored_objects = {}) const;

  /// The oracle on this world's meshes: SolidsPenetrate(LinkMesh(i).Transformed(X_WL_i), body
  /// mesh) for every link and body, no culling, no Embree. For tests and benchmarks; slow
  /// (O(link triangles x body triangles)). Throws as RobotPenetrations does.
  Penetrations RobotPenetrationsBruteForce(std::span<const Eigen::Isometry3d> link_poses) const;

  int NumLinks() const;
  int NumStatics() const;
  int NumObjects() const;
  /// Throw std::out_of_range for a bad id or index.
  const std::string& StaticName(int static_id) const;
  const std::string& ObjectName(int object_id) const;
  /// The mesh each body or link is decided with (for a prism object: PrismMesh(prism)).
  const TriangleMesh& StaticMesh(int static_id) const;
  const TriangleMesh& ObjectMesh(int object_id) const;
  const TriangleMesh& LinkMesh(int link) const;

 private:
  struct Impl;
  /// *impl_; throws std::logic_error for a moved-from world.
  Impl& Checked() const;
  std::unique_ptr<Impl> impl_;
};

}  // namespace pushgrasp::robot
