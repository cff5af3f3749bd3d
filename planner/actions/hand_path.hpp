#pragma once
/// The arm along a hand path made of straight Cartesian segments (approach, push, lift, retreat):
/// IK for the first tool pose, then each segment by robot::StraightLinePath, and tau's times from
/// the joints' velocity limits. Shared by the pushing actions.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <functional>
#include <string>
#include <vector>

#include "geometry/errors/outcome.hpp"
#include "planner/actions/action.hpp"
#include "planner/actions/action_world.hpp"
#include "planner/actions/environment.hpp"

namespace pushgrasp::planner {

/// One straight segment of the tool's origin, in the world.
struct HandSegment {
  std::string stage;          ///< its name in the trajectory ("approach", "push", "lift", ...)
  Eigen::Vector3d direction;  ///< world frame (normalised by the path)
  double distance = 0;        ///< m; segments of length 0 are skipped
};

enum class HandPathStatus { kSucceeded, kNoIk };

struct HandPath : Outcome<HandPathStatus> {
  std::vector<Eigen::VectorXd> waypoints;  ///< chain configurations, the first at the start pose
  std::vector<TrajectoryStage> stages;     ///< indices into waypoints
  bool accepted = true;                    ///< the acceptance test passed (true without one)
};

/// Whether a path's waypoints are acceptable (e.g. clear of the static scene).
using PathAcceptance = std::function<bool(const std::vector<Eigen::VectorXd>&)>;

/// The start configurations of the IK solutions a search found last, one per attempt (empty: none
/// yet). Candidates of a search lie close together, so seeding attempt k with attempt k's last
/// solution follows the same arm branch (elbow, wrist) from candidate to candidate and converges
/// in a few iterations instead of a fresh random restart's dozens.
using WarmStarts = std::vector<Eigen::VectorXd>;

/// The arm's waypoints for the tool starting at X_WT_start (world) and following `segments`.
/// IK of the start pose is seeded with `seed` (then env.options().ik's restarts). An arm reaches
/// most poses in several ways (elbow up or down, wrist flipped), and only some clear the table:
/// when `accept` is given, up to `attempts` IK solutions (from differently seeded restarts) are
/// tried until one gives an acceptable path; the last one tried is returned otherwise, with
/// `accepted` false (and only its start configuration when `accept` refused that alone: the
/// start is tested first, since most refused paths are refused there). With `warm`, attempt k starts from (*warm)[k] when there is one, and each
/// attempt that reaches the start pose leaves its solution there.
HandPath PlanHandPath(const ActionEnvironment& env, const Eigen::Isometry3d& X_WT_start,
                      const std::vector<HandSegment>& segments, const Eigen::VectorXd& seed,
                      const PathAcceptance& accept = {}, int attempts = 1, WarmStarts* warm = nullptr);

/// The arm along a hand path from the hand frame X_WH_start at height z, in either roll
/// (HandRoll: the profile is symmetric), each with up to ik_attempts IK solutions, until one is
/// clear of `world`'s static scene. `contacts` are the clear path's (ActionWorld::ArmAlong); when
/// every path reached hits the static scene, only their static_hit is set; `reached` says whether
/// any roll had IK for the start pose and, unless it hit the static scene there, the whole path. Adds its time to `times`
/// (IK with the static checks of its paths; those checks also to collision_ms). A search passes
/// the same `warm` to each of its calls.
struct ArmPath {
  HandPath path;
  Contacts contacts;
  bool reached = false;
};
struct ArmWarmStarts {
  WarmStarts by_roll[2];  ///< HandRoll::kToolXUp, kToolXDown
};
ArmPath PlanArmPath(const ActionEnvironment& env, const ActionWorld& world,
                    const geometry::Pose2<frames::World, frames::Hand>& X_WH_start, double z,
                    const std::vector<HandSegment>& segments, StageTimes& times, ArmWarmStarts* warm = nullptr);

/// tau with times: consecutive waypoints are max_i |dq_i| / (speed_fraction v_i) apart (joints
/// without a velocity limit count as 1 rad/s), starting at `start_time`.
std::vector<TimedConfiguration> Timed(const ActionEnvironment& env, const std::vector<Eigen::VectorXd>& waypoints,
                                      double start_time = 0);

}  // namespace pushgrasp::planner
