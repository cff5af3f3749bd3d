#include "planner/actions/arm_volume.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "geometry/errors/contract.hpp"
#include "geometry/polygon_set.hpp"

namespace pushgrasp::planner {

using geometry::PolygonSet;
using geometry::Vec2;

namespace {

/// The exact convex hull of `points`; points on one line (a link seen edge-on from above) get
/// their bounding box grown by a micrometre instead, which holds them too.
PolygonSet HullOf(const std::vector<Vec2>& points) {
  try {
    return PolygonSet::ConvexHullOf(points);
  } catch (const std::exception&) {
    Vec2 lo = points.front(), hi = points.front();
    for (const Vec2& p : points) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
    return PolygonSet::Rectangle(lo - Vec2(1e-6, 1e-6), hi + Vec2(1e-6, 1e-6));
  }
}

/// One link over one window of configurations.
struct LinkWindow {
  std::vector<Vec2> xy;
  double z_min = std::numeric_limits<double>::infinity();
  double z_max = -std::numeric_limits<double>::infinity();
};

}  // namespace

regions::WorkspaceVolume ArmVolumeOuter(const robot::Arm& arm, const std::vector<TimedConfiguration>& trajectory,
                                        double z_lo, double z_hi, const ArmVolumeOptions& options) {
  PUSHGRASP_REQUIRE(std::isfinite(z_lo) && std::isfinite(z_hi) && z_lo < z_hi,
                    "ArmVolumeOuter: need finite heights z_lo < z_hi");
  PUSHGRASP_REQUIRE(std::isfinite(options.window_motion) && options.window_motion >= 0,
                    "ArmVolumeOuter: window_motion must be finite and >= 0");
  PUSHGRASP_REQUIRE(std::isfinite(options.z_step) && options.z_step > 0, "ArmVolumeOuter: z_step must be finite and > 0");
  PUSHGRASP_REQUIRE(std::isfinite(options.step_motion) && options.step_motion > 0,
                    "ArmVolumeOuter: step_motion must be finite and > 0");
  for (const TimedConfiguration& c : trajectory) {
    PUSHGRASP_REQUIRE(c.q.size() == arm.Dof(), "ArmVolumeOuter: a configuration has " + std::to_string(c.q.size()) +
                                                   " values, the arm " + std::to_string(arm.Dof()) + " joints");
  }
  if (trajectory.empty()) return {};
  const std::vector<geometry::TriangleMesh> meshes = arm.LinkMeshes();
  std::vector<regions::WorkspaceVolume> prisms;
  const auto flush = [&](std::vector<LinkWindow>& links, double margin) {
    for (LinkWindow& link : links) {
      if (link.xy.empty()) continue;
      const double z0 = std::max(z_lo, link.z_min - margin), z1 = std::min(z_hi, link.z_max + margin);
      if (!(z0 < z1)) continue;  // wholly above or below the heights asked for
      PolygonSet area = HullOf(link.xy);
      // An octagon circumscribes the disk 8 % wide of it: under 0.4 mm for a 5 mm margin, and a
      // quarter of the 32-gon's vertices for the union.
      if (margin > 0) area = area.DilatedByDisk(margin, geometry::Bound::kOuter, 8);
      prisms.push_back(regions::WorkspaceVolume::Prism(std::move(area), std::floor(z0 / options.z_step) * options.z_step,
                                                       std::ceil(z1 / options.z_step) * options.z_step));
      link = LinkWindow{};
    }
  };

  std::vector<LinkWindow> window(meshes.size());
  const auto add = [&](const std::vector<Eigen::Isometry3d>& poses) {
    for (std::size_t link = 0; link < meshes.size(); ++link) {
      for (const geometry::Vec3& v : meshes[link].vertices) {
        const Eigen::Vector3d p = poses[link] * v;
        window[link].xy.emplace_back(p.x(), p.y());
        window[link].z_min = std::min(window[link].z_min, p.z());
        window[link].z_max = std::max(window[link].z_max, p.z());
      }
    }
  };
  // tau with every step cut into equal parts of motion bound at most step_motion (linear in
  // joint space, so the parts lie on tau's own motion).
  std::vector<Eigen::VectorXd> q;
  for (std::size_t k = 0; k < trajectory.size(); ++k) {
    if (k > 0) {
      const Eigen::VectorXd& a = trajectory[k - 1].q;
      const Eigen::VectorXd& b = trajectory[k].q;
      const int parts = std::max(1, static_cast<int>(std::ceil(arm.MotionBound(a, b) / options.step_motion)));
      for (int i = 1; i < parts; ++i) q.push_back(a + (b - a) * (static_cast<double>(i) / parts));
    }
    q.push_back(trajectory[k].q);
  }
  double window_travel = 0, window_margin = 0;
  for (std::size_t k = 0; k < q.size(); ++k) {
    const std::vector<Eigen::Isometry3d> poses = arm.LinkPoses(q[k]);
    add(poses);
    if (k + 1 == q.size()) break;
    // The step to the next configuration: within L / 2 of one of its ends at every time.
    const double step = arm.MotionBound(q[k], q[k + 1]);
    if (window_travel + step > options.window_motion && window_travel > 0) {
      // Close the window at configuration k; the next one starts there (the step from it
      // belongs to the next window, whose hull holds both of its ends).
      flush(window, window_margin);
      window_travel = 0;
      window_margin = 0;
      add(poses);
    }
    window_travel += step;
    window_margin = std::max(window_margin, step / 2);
  }
  flush(window, window_margin);
  return regions::WorkspaceVolume::UnionOf(prisms);
}

}  // namespace pushgrasp::planner
