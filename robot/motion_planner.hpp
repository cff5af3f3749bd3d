#pragma once
/// GoTo: arm motion between two configurations with OMPL's RRT-Connect in joint space (paper,
/// section III-C), collision-checked by a validity function the caller gives (the planner uses
/// the Embree collision world).
///
/// - Only exact solutions count: a path is returned only if it reaches the goal configuration;
///   a timeout or an enclosed goal is a failure, never an approximate path.
/// - Deterministic for a fixed seed: states are drawn by our own sampler from
///   std::mt19937_64(seed), nearest neighbours are searched exhaustively (OMPL's GNAT draws from
///   its global generator), the path is shortcut greedily (OMPL's simplifier does too), and
///   OMPL's global generator is seeded once, before any planner exists, for whatever else draws
///   from it. A search that times out may of course stop at a different point.
/// - Motions are checked at `resolution` (rad, in the L2 joint-space metric): with
///   CheckResolution, no point of the arm moves further than a given distance between checks.
/// - A start in contact (the end of a push): if the start is invalid but `valid_near_start`
///   accepts it, states within `start_escape_radius` of the start are checked with
///   `valid_near_start` (which ignores the objects touched at the start) and all others with
///   `valid`; so the arm may leave the contact, but nothing else is relaxed.

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "geometry/errors/outcome.hpp"
#include "robot/kinematics.hpp"

namespace pushgrasp::robot {

using StateValidity = std::function<bool(const Eigen::VectorXd&)>;

struct GoToOptions {
  double time_limit = 5.0;  ///< s
  std::uint64_t seed = 1;
  double resolution = 0.01;  ///< rad between motion checks (L2 in joint space); see CheckResolution
  double range = 0.0;        ///< RRT-Connect's step; 0: OMPL's default (a fraction of the space's extent)
  bool simplify = true;      ///< greedy shortcutting of the found path
  double start_escape_radius = 0.2;  ///< rad (L2), see the file comment
  void Validate() const;
};

struct GoToRequest {
  Eigen::VectorXd start, goal;
  Eigen::VectorXd lower, upper;  ///< joint limits (finite: continuous joints need a range here)
  StateValidity valid;
  StateValidity valid_near_start;  ///< optional: for a start in contact
};

/// How a GoTo ended. RRT-Connect cannot prove that no path exists, so both failures of the search
/// mean the time limit passed; they differ in whether the search got anywhere.
enum class GoToStatus {
  kSucceeded,
  kInvalidStart,  ///< the start is in collision (and valid_near_start, if given, refuses it too)
  kInvalidGoal,   ///< the goal is in collision
  kNoPath,        ///< the search explored until the time limit without reaching the goal
                  ///< (OMPL: an approximate solution); e.g. an enclosed goal
  kTimedOut,      ///< the time limit passed before the start tree grew at all (OMPL: TIMEOUT):
                  ///< too short a limit for the problem, or a start boxed in
};

/// "succeeded", "invalid start", "invalid goal", "no path" or "timed out".
std::string ToString(GoToStatus status);

/// On failure, `reason` says what stopped it, with the configuration in collision or the time
/// limit, the states checked and (for kNoPath) how close the search came to the goal.
struct GoToResult : Outcome<GoToStatus> {
  std::vector<Eigen::VectorXd> path;  ///< start ... goal, every segment valid at `resolution`
  bool planned = false;               ///< RRT-Connect found the path (false: the straight motion was valid)
  double planning_seconds = 0;
  int states_checked = 0;
};

/// Plans a GoTo. Throws std::invalid_argument for sizes that disagree, infinite limits, a start
/// or goal outside them, or bad options.
GoToResult PlanGoTo(const GoToRequest& request, const GoToOptions& options = {});

/// Whether the straight joint-space motion from a to b is valid, checked at `resolution` (both
/// ends included).
bool MotionIsValid(const Eigen::VectorXd& a, const Eigen::VectorXd& b, const StateValidity& valid, double resolution);

/// Upper bounds on how far any point of the arm below each chain variable can be from that
/// joint's axis (m): the lengths of the joint offsets down the tree plus each link's farthest
/// collision vertex, the worst over all links below. A joint change dq moves no point further
/// than sum_i lever_i |dq_i|.
Eigen::VectorXd LeverArms(const RobotModel& model, const KinematicChain& chain);

/// The joint-space (L2) resolution at which no point of the arm moves more than `max_motion`
/// (m) between two checks: max_motion / |lever arms| (Cauchy-Schwarz on sum_i lever_i |dq_i|).
double CheckResolution(const Eigen::VectorXd& lever_arms, double max_motion);

}  // namespace pushgrasp::robot
