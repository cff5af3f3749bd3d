#pragma once
/// Numerical inverse kinematics for a KinematicChain: damped least squares within the joint
/// limits, with random restarts from a seeded generator, and straight-line Cartesian hand paths
/// (the pushes) built from it.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <string>
#include <vector>

#include "geometry/errors/outcome.hpp"
#include "robot/kinematics.hpp"

namespace pushgrasp::robot {

struct IkOptions {
  double position_tolerance = 1e-4;     ///< m, tool origin to target
  double orientation_tolerance = 1e-3;  ///< rad, angle of the rotation from tool to target
  int max_iterations = 150;             ///< per attempt
  int restarts = 30;                    ///< random starts after the seed's attempt
  double damping = 0.05;                ///< initial lambda of (J J^T + lambda^2 I), adapted per step
  double max_step = 0.3;                ///< rad (or m): the largest joint change per iteration
  std::uint64_t seed = 1;               ///< restarts are drawn from std::mt19937_64(seed)
  /// Continuous joints are drawn from [-pi, pi] on restarts (their limits are infinite).

  /// Throws std::invalid_argument naming the field unless tolerances and steps are > 0,
  /// iterations >= 1 and restarts >= 0.
  void Validate() const;
};

/// How SolveIk ended.
enum class IkStatus {
  kSucceeded,
  kNotConverged,  ///< no attempt reached the tolerances within max_iterations
};

/// "succeeded" or "not converged".
std::string ToString(IkStatus status);

/// On failure, `reason` gives the tolerances, the attempts and iterations used and how far the
/// best configuration is from the target.
struct IkResult : Outcome<IkStatus> {
  Eigen::VectorXd q;              ///< the best configuration found (within the limits)
  double position_error = 0;     ///< m, at q
  double orientation_error = 0;  ///< rad, at q
  int attempts = 0;              ///< 1 + restarts used
  int iterations = 0;            ///< over all attempts
};

/// A q within the limits with ToolPose(q) = target (base frame) to the tolerances, starting at
/// `seed_q` (clamped into the limits), then from random starts. Each iteration takes a damped
/// least-squares step (joints at a limit the step would push past are taken out of it), kept
/// only if it lowers the error, with the damping halved after a kept step and quadrupled after
/// a refused one (Levenberg-Marquardt). Deterministic for fixed options.
/// Throws std::invalid_argument for a seed of the wrong size or bad options.
IkResult SolveIk(const KinematicChain& chain, const Eigen::Isometry3d& target, const Eigen::VectorXd& seed_q,
                 const IkOptions& options = {});

struct CartesianPathOptions {
  double waypoint_spacing = 0.005;  ///< m between the hand poses solved for
  double tolerance = 1e-3;          ///< m: how far the hand may leave the segment, and rad of turn
  double max_joint_step = 0.1;      ///< rad (m) between consecutive waypoints: no flips
  int checks_between = 4;           ///< interpolated configurations checked between waypoints
  IkOptions ik = {.max_iterations = 50, .restarts = 0};  ///< per waypoint, seeded by the previous one
  void Validate() const;
};

/// What stopped a straight Cartesian path.
enum class CartesianPathStatus {
  kSucceeded,
  kNoIk,             ///< IK found no configuration for a waypoint near the previous one
  kJointJump,        ///< a joint would move more than max_joint_step between waypoints
  kLeftTheSegment,   ///< an interpolated configuration takes the hand beyond the tolerance
};

/// "succeeded", "no IK", "joint jump" or "left the segment".
std::string ToString(CartesianPathStatus status);

/// On failure, `reason` names the waypoint ("waypoint 3 of 20 (0.015 m along): ...") and the
/// numbers that stopped it (how far IK stayed off, which joint jumped by how much, how far the
/// hand left the segment).
struct CartesianPath : Outcome<CartesianPathStatus> {
  std::vector<Eigen::VectorXd> waypoints;  ///< from q_start; on failure, up to the last good one
  double max_deviation = 0;   ///< m: the largest distance of a checked hand position from the segment
  double max_turn = 0;        ///< rad: the largest hand rotation away from the start orientation
};

/// A joint path whose hand moves from ToolPose(q_start) along `direction` (base frame; any
/// length, normalised) by `distance`, keeping its orientation: waypoints every
/// waypoint_spacing, each by IK seeded with the previous one, accepted only if no joint moves
/// more than max_joint_step from the previous waypoint, and if the linearly interpolated
/// configurations between them (checks_between of them) keep the hand within `tolerance` of
/// the segment and of the start orientation. The first waypoint is q_start.
CartesianPath StraightLinePath(const KinematicChain& chain, const Eigen::VectorXd& q_start, const Vec3& direction,
                               double distance, const CartesianPathOptions& options = {});

}  // namespace pushgrasp::robot
