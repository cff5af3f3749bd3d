#pragma once
/// What an action of the library returns (paper, eq. 1: (tau, nu) <- a(o, G, avoidVol)): the arm's
/// joint trajectory tau, the object's uncertainty over the action nu, the parameters chosen and
/// the objects the action's volumes meet; or, when no action exists, why (ActionStatus) and the
/// best candidate found, with the objects it would have penetrated.
///
/// Every returned action satisfies both postconditions of the paper, re-derived independently by
/// VerifyAction (verify.hpp): nu's last region lies inside G, and Volume(robot, tau) and
/// Volume(o, nu) are free of avoidVol.

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "geometry/errors/outcome.hpp"
#include "geometry/pose2.hpp"
#include "regions/capture_region.hpp"

namespace pushgrasp::planner {

namespace frames = geometry::frames;

enum class ActionKind { kPushGrasp, kSweep, kGoTo, kPickUp };
/// "push-grasp", "sweep", "goto", "pickup".
std::string ToString(ActionKind kind);

/// Why an action was not found (the first failing test of the best candidate; ActionResult).
enum class ActionStatus {
  kSucceeded,
  kNoAperture,        ///< the object fits none of the hand's apertures (push-grasp, pickup)
  kNotLiftable,       ///< pickup: the object is heavier than the arm's payload, or not movable
  kNotCapturable,     ///< U is not inside any capture region within the longest push
  kNotInGoal,         ///< nu's last region is not certainly inside G
  kNoIk,              ///< no arm configuration for some hand pose of the path
  kCollidesWithAvoid, ///< Volume(robot, tau) or Volume(o, nu) meets avoidVol or the static scene
  kNoPath,            ///< GoTo: the motion planner found no path
  kTimeLimit,         ///< the search stopped at ActionOptions::deadline
};
/// "succeeded", "no aperture fits", "not liftable", "not capturable", "not in the goal region", "no IK",
/// "collides with avoidVol", "no path", "time limit reached".
std::string ToString(ActionStatus status);

/// One configuration of tau, at a time (s) from the action's start.
struct TimedConfiguration {
  double time = 0;
  Eigen::VectorXd q;
};

/// Where a stage of tau starts in `trajectory` (indices into it), for reports and checks.
struct TrajectoryStage {
  std::string name;    ///< "approach", "push", "lift", "retreat", "transit", "place"
  int first = 0;       ///< index of the stage's first configuration
  int last = 0;        ///< index of its last configuration (inclusive)
};

/// The pushing parameters of a push-grasp or sweep: the hand frame at the start of the push
/// (and for sweeps the sweep frame) in the world, and the push itself.
struct PushChoice {
  double direction = 0;        ///< rad: the push direction v in the world (angle of +y of the frame)
  double aperture = 0;         ///< m
  double lateral_offset = 0;   ///< m, along the frame's x from the object's estimate
  double back_off = 0;         ///< m, along -v from the object's estimate
  double distance = 0;         ///< m: the push distance d
  geometry::Pose2<frames::World, frames::Hand> hand_start;  ///< the hand frame when the push starts
  /// Sweeps: the sweep frame when the sweep starts (HandGeometry::SweepProfile; hand_start is
  /// the same hand pose in the hand frame).
  std::optional<geometry::Pose2<frames::World, frames::Sweep>> sweep_start;
};

/// Time spent per stage of the search (ms), summed over the candidates tried.
struct StageTimes {
  double ordering_ms = 0;   ///< direction ordering
  double capture_ms = 0;    ///< capture-region tests (minimum distance, nu, goal test)
  double ik_ms = 0;         ///< IK along the hand paths
  double collision_ms = 0;  ///< collision checks of the arm and of nu
  double planning_ms = 0;   ///< GoTo motion planning
  int candidates = 0;       ///< (direction, aperture, offset) triples tried
};

struct Action {
  ActionKind kind = ActionKind::kPushGrasp;
  std::string object;  ///< the object acted on (empty for a GoTo without an object)
  /// tau: the arm's chain configurations over time (the arm's joints, base to tool).
  std::vector<TimedConfiguration> trajectory;
  std::vector<TrajectoryStage> stages;
  /// nu: outer bounds of the object's poses (world frame) at sampled travels of the push, from
  /// U (travel 0) to the end (nu.back(): the last region, which must lie inside G).
  std::vector<regions::PosesAfterTravel<frames::World>> nu;
  std::optional<PushChoice> push;  ///< push-grasps, sweeps and pickups
  /// The other objects whose Volume(i, U(i)) the arm's or the object's volumes meet (names).
  std::vector<std::string> penetrated;
};

struct ActionResult : Outcome<ActionStatus> {
  std::optional<Action> action;  ///< set iff Succeeded()
  /// On failure: the candidate that got furthest with the fewest penetrated objects (its
  /// `penetrated` names them), if any candidate got as far as a trajectory.
  std::optional<Action> best_candidate;
  StageTimes times;
};

}  // namespace pushgrasp::planner
