#include "robot/trajectory_checks.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "geometry/errors/contract.hpp"

namespace pushgrasp::robot {

namespace {

/// The minimum width of a convex polygon (counter-clockwise ring): the least over its edges of
/// the farthest vertex from the edge's line.
double MinimumWidth(const geometry::Ring2d& hull) {
  double best = INFINITY;
  const std::size_t n = hull.size();
  for (std::size_t i = 0; i < n; ++i) {
    const geometry::Vec2 a = hull[i], b = hull[(i + 1) % n];
    const double length = (b - a).norm();
    if (length == 0) continue;
    double farthest = 0;
    for (const geometry::Vec2& p : hull) {
      farthest = std::max(farthest, std::abs((b - a).x() * (p - a).y() - (b - a).y() * (p - a).x()) / length);
    }
    best = std::min(best, farthest);
  }
  return best;
}

/// Adds the points of the solid `mesh` (posed by `pose`) within [z0, z1], seen from above: its
/// vertices there and where its edges cross the two planes. Their hull contains the projection
/// of the solid's part in the slab.
void AddSlabPoints(const geometry::TriangleMesh& mesh, const Eigen::Isometry3d& pose, double z0, double z1,
                   std::vector<geometry::Vec2>* points) {
  std::vector<geometry::Vec3> posed;
  posed.reserve(mesh.vertices.size());
  for (const geometry::Vec3& v : mesh.vertices) posed.push_back(pose * v);
  for (const geometry::Vec3& p : posed) {
    if (p.z() >= z0 && p.z() <= z1) points->emplace_back(p.head<2>());
  }
  for (const auto& t : mesh.triangles) {
    for (int e = 0; e < 3; ++e) {
      const geometry::Vec3 &a = posed[static_cast<std::size_t>(t[e])], &b = posed[static_cast<std::size_t>(t[(e + 1) % 3])];
      for (const double z : {z0, z1}) {
        if ((a.z() - z) * (b.z() - z) < 0) {
          const double s = (z - a.z()) / (b.z() - a.z());
          points->emplace_back((a + s * (b - a)).head<2>());
        }
      }
    }
  }
}

}  // namespace

std::vector<Eigen::VectorXd> DenseConfigurations(const Arm& arm, const std::vector<Eigen::VectorXd>& waypoints,
                                                 double max_motion) {
  PUSHGRASP_REQUIRE(std::isfinite(max_motion) && max_motion > 0, "trajectory: max_motion must be > 0");
  std::vector<Eigen::VectorXd> dense;
  for (std::size_t k = 0; k < waypoints.size(); ++k) {
    PUSHGRASP_REQUIRE(waypoints[k].size() == arm.Dof(), "trajectory: waypoint " + std::to_string(k) + " has " +
                                                  std::to_string(waypoints[k].size()) + " values, the arm " +
                                                  std::to_string(arm.Dof()) + " joints");
    if (k == 0) {
      dense.push_back(waypoints[0]);
      continue;
    }
    const Eigen::VectorXd &a = waypoints[k - 1], &b = waypoints[k];
    const int steps = std::max(1, static_cast<int>(std::ceil(arm.MotionBound(a, b) / max_motion)));
    for (int s = 1; s <= steps; ++s) dense.push_back(s == steps ? b : Eigen::VectorXd(a + (b - a) * (double(s) / steps)));
  }
  return dense;
}

CollisionWorld::Penetrations TrajectoryPenetrations(const Arm& arm, const CollisionWorld& world,
                                                    const std::vector<Eigen::VectorXd>& waypoints, double max_motion) {
  CollisionWorld::Penetrations all;
  for (const Eigen::VectorXd& q : DenseConfigurations(arm, waypoints, max_motion)) {
    const std::vector<Eigen::Isometry3d> poses = arm.LinkPoses(q);
    const CollisionWorld::Penetrations here = world.RobotPenetrations(poses);
    all.static_hit = all.static_hit || here.static_hit;
    all.objects.insert(all.objects.end(), here.objects.begin(), here.objects.end());
  }
  std::sort(all.objects.begin(), all.objects.end());
  all.objects.erase(std::unique(all.objects.begin(), all.objects.end()), all.objects.end());
  return all;
}

double ThinnestBody(const CollisionWorld& world) {
  double thinnest = INFINITY;
  auto consider = [&](const geometry::TriangleMesh& mesh) {
    if (mesh.vertices.empty()) return;
    std::vector<geometry::Vec2> top;
    for (const geometry::Vec3& v : mesh.vertices) top.emplace_back(v.head<2>());
    double width = mesh.Bounds().sizes().z();
    for (const geometry::PolygonWithHoles2d& p : geometry::PolygonSet::ConvexHullOf(top).ToDoubles()) {
      width = std::min(width, MinimumWidth(p.outer));
    }
    thinnest = std::min(thinnest, width);
  };
  for (int i = 0; i < world.NumObjects(); ++i) consider(world.ObjectMesh(i));
  for (int i = 0; i < world.NumStatics(); ++i) consider(world.StaticMesh(i));
  return thinnest;
}

double CheckInterval(const Arm& arm, double max_motion) {
  const double speed = arm.Levers().dot(arm.chain().MaxVelocity().cwiseAbs());
  return speed > 0 ? max_motion / speed : INFINITY;
}

std::vector<VolumeSlab> SweptVolumeOuter(const Arm& arm, const std::vector<Eigen::VectorXd>& waypoints,
                                         double max_motion, const std::vector<double>& band_edges) {
  PUSHGRASP_REQUIRE(band_edges.size() >= 2, "swept volume: need at least two band edges");
  for (std::size_t k = 1; k < band_edges.size(); ++k) {
    PUSHGRASP_REQUIRE(std::isfinite(band_edges[k - 1]) && band_edges[k] > band_edges[k - 1],
            "swept volume: band edges must be finite and increasing");
  }
  const std::vector<Eigen::VectorXd> dense = DenseConfigurations(arm, waypoints, max_motion);
  std::vector<std::vector<Eigen::Isometry3d>> poses;
  for (const Eigen::VectorXd& q : dense) poses.push_back(arm.LinkPoses(q));
  const double half = max_motion / 2;
  std::vector<VolumeSlab> slabs;
  for (std::size_t band = 0; band + 1 < band_edges.size(); ++band) {
    const double z0 = band_edges[band] - half, z1 = band_edges[band + 1] + half;
    std::vector<geometry::PolygonSet> pieces;
    for (std::size_t link = 0; link < arm.model().links.size(); ++link) {
      const geometry::TriangleMesh& mesh = arm.model().links[link].collision;
      if (mesh.triangles.empty()) continue;
      for (std::size_t k = 0; k < poses.size(); ++k) {
        // A single configuration (one waypoint) or consecutive pairs.
        if (k + 1 == poses.size() && poses.size() > 1) break;
        std::vector<geometry::Vec2> points;
        AddSlabPoints(mesh, poses[k][link], z0, z1, &points);
        if (k + 1 < poses.size()) AddSlabPoints(mesh, poses[k + 1][link], z0, z1, &points);
        if (points.empty()) continue;
        // The hull dilated by the square of half-side `half` (which contains the disk): the
        // hull of each point's square corners. Never degenerate, and no Minkowski sum.
        std::vector<geometry::Vec2> corners;
        corners.reserve(4 * points.size());
        for (const geometry::Vec2& p : points) {
          for (const geometry::Vec2& d : {geometry::Vec2(-half, -half), geometry::Vec2(half, -half),
                                          geometry::Vec2(half, half), geometry::Vec2(-half, half)}) {
            corners.push_back(p + d);
          }
        }
        pieces.push_back(geometry::PolygonSet::ConvexHullOf(corners));
      }
    }
    if (pieces.empty()) continue;
    slabs.push_back({band_edges[band], band_edges[band + 1], geometry::PolygonSet::UnionOf(pieces)});
  }
  return slabs;
}

}  // namespace pushgrasp::robot
