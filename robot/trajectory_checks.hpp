#pragma once
/// What an arm trajectory (straight joint-space segments between waypoints) does in the world:
/// which objects it penetrates, checked densely enough that nothing slips between checks, and
/// the workspace volume it sweeps (2.5D, an outer bound), for the negative goal region.
///
/// Resolution: Arm::MotionBound bounds how far any point of the arm moves over a joint-space
/// step (sum_i lever_i |dq_i|). Every segment is cut into steps of at most `max_motion` of it,
/// so between two checked configurations no point of the arm moves more than max_motion. An
/// object can then only be passed through unseen by moving a link across it by more than its
/// thickness in one step: with max_motion at most the thinnest body's thinnest side
/// (ThinnestBody), no body is missed. In time, at the joints' velocity limits v, the steps
/// are max_motion / sum_i lever_i v_i seconds apart (CheckInterval).

#include <Eigen/Core>
#include <vector>

#include "geometry/polygon_set.hpp"
#include "robot/arm.hpp"
#include "robot/collision_world.hpp"

namespace pushgrasp::robot {

/// The configurations checked along the trajectory: every waypoint, and each segment cut into
/// ceil(MotionBound / max_motion) equal steps. Throws std::invalid_argument for max_motion <= 0
/// or waypoints of the wrong size.
std::vector<Eigen::VectorXd> DenseConfigurations(const Arm& arm, const std::vector<Eigen::VectorXd>& waypoints,
                                                 double max_motion);

/// Everything the arm penetrates at the dense configurations (objects ascending, and whether it
/// hits the static scene). Exact at each of them (CollisionWorld), and nothing thicker than
/// max_motion is passed between them.
CollisionWorld::Penetrations TrajectoryPenetrations(const Arm& arm, const CollisionWorld& world,
                                                    const std::vector<Eigen::VectorXd>& waypoints, double max_motion);

/// The thinnest side of the thinnest body in the world, objects and static parts alike: the
/// least of its height and of the minimum width of its top-down footprint (over the hull; a
/// slanted thin body counts as thicker than it is, so give such bodies a smaller step by hand).
/// The natural max_motion for TrajectoryPenetrations. +infinity for an empty world.
double ThinnestBody(const CollisionWorld& world);

/// The time between checks at the chain's velocity limits (s): max_motion / sum_i lever_i v_i.
/// +infinity if no joint has a velocity limit.
double CheckInterval(const Arm& arm, double max_motion);

/// A height band of a 2.5D volume: `area` x [z0, z1].
struct VolumeSlab {
  double z0 = 0, z1 = 0;
  geometry::PolygonSet area;
};

/// Outer bound of the space the arm's links sweep along the trajectory, in the height bands
/// [band_edges[k], band_edges[k+1]] (increasing; what leaves them is not represented, so make
/// them cover the workspace): for each link, band and pair of consecutive dense configurations,
/// the convex hull of the link's solid at both, clipped to the band widened by max_motion / 2,
/// seen from above and dilated by the square of half-side max_motion / 2 (a point between two
/// checks is within max_motion / 2 of its position at one of them). Empty bands are left out.
std::vector<VolumeSlab> SweptVolumeOuter(const Arm& arm, const std::vector<Eigen::VectorXd>& waypoints,
                                         double max_motion, const std::vector<double>& band_edges);

}  // namespace pushgrasp::robot
