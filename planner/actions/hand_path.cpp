#include "planner/actions/hand_path.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <random>

namespace pushgrasp::planner {

namespace {

/// A configuration drawn uniformly within the chain's limits ([-pi, pi] for unbounded joints).
Eigen::VectorXd RandomConfiguration(const robot::KinematicChain& chain, std::uint64_t seed) {
  std::mt19937_64 generator(seed);
  Eigen::VectorXd q(chain.Dof());
  for (int i = 0; i < chain.Dof(); ++i) {
    const double lo = std::isfinite(chain.Lower()[i]) ? chain.Lower()[i] : -M_PI;
    const double hi = std::isfinite(chain.Upper()[i]) ? chain.Upper()[i] : M_PI;
    q[i] = std::uniform_real_distribution<double>(lo, hi)(generator);
  }
  return q;
}

/// The path from one IK solution of the start pose; when `accept` refuses the start
/// configuration alone, the path stops there (accepted false: most refused paths are refused at
/// their start, and the straight lines cost more than the IK).
HandPath PathFrom(const ActionEnvironment& env, const Eigen::Isometry3d& X_WT_start,
                  const std::vector<HandSegment>& segments, const Eigen::VectorXd& seed, std::uint64_t ik_seed,
                  const PathAcceptance& accept) {
  const robot::Arm& arm = env.arm();
  const Eigen::Isometry3d X_BW = arm.base().inverse();
  HandPath path;
  robot::IkOptions ik_options = env.options().ik;
  ik_options.seed = ik_seed;
  const robot::IkResult ik = robot::SolveIk(arm.chain(), X_BW * X_WT_start, seed, ik_options);
  if (!ik.Succeeded()) {
    path.Fail(HandPathStatus::kNoIk, "no IK for the start pose: " + ik.reason);
    return path;
  }
  path.waypoints.push_back(ik.q);
  if (accept && !accept(path.waypoints)) {
    path.accepted = false;
    return path;
  }
  for (const HandSegment& segment : segments) {
    if (segment.distance <= 0) continue;
    const Eigen::Vector3d direction_in_base = X_BW.linear() * segment.direction.normalized();
    const robot::CartesianPath line = robot::StraightLinePath(arm.chain(), path.waypoints.back(), direction_in_base,
                                                             segment.distance, env.options().path);
    if (!line.Succeeded()) {
      path.Fail(HandPathStatus::kNoIk, "the " + segment.stage + " (" + std::to_string(segment.distance) +
                                           " m): " + robot::ToString(line.status) + ": " + line.reason);
      return path;
    }
    TrajectoryStage stage{segment.stage, static_cast<int>(path.waypoints.size()) - 1, 0};
    path.waypoints.insert(path.waypoints.end(), line.waypoints.begin() + 1, line.waypoints.end());
    stage.last = static_cast<int>(path.waypoints.size()) - 1;
    path.stages.push_back(stage);
  }
  return path;
}

}  // namespace

HandPath PlanHandPath(const ActionEnvironment& env, const Eigen::Isometry3d& X_WT_start,
                      const std::vector<HandSegment>& segments, const Eigen::VectorXd& seed,
                      const PathAcceptance& accept, int attempts, WarmStarts* warm) {
  HandPath best;
  best.Fail(HandPathStatus::kNoIk, "no IK attempt");
  bool reached = false;
  attempts = std::max(1, attempts);
  if (warm && static_cast<int>(warm->size()) < attempts) warm->resize(attempts);
  for (int attempt = 0; attempt < attempts; ++attempt) {
    // Later attempts start from a random configuration, so they find other solutions.
    Eigen::VectorXd start =
        attempt == 0 ? seed : RandomConfiguration(env.arm().chain(), env.options().ik.seed + attempt);
    if (warm && (*warm)[attempt].size() == start.size()) start = (*warm)[attempt];
    HandPath path = PathFrom(env, X_WT_start, segments, start, env.options().ik.seed + attempt, accept);
    if (warm && !path.waypoints.empty()) (*warm)[attempt] = path.waypoints.front();
    if (!path.Succeeded()) {
      if (!reached) best = std::move(path);
      continue;
    }
    reached = true;
    path.accepted = path.accepted && (!accept || accept(path.waypoints));
    best = std::move(path);
    if (best.accepted) break;
  }
  return best;
}

ArmPath PlanArmPath(const ActionEnvironment& env, const ActionWorld& world,
                    const geometry::Pose2<frames::World, frames::Hand>& X_WH_start, double z,
                    const std::vector<HandSegment>& segments, StageTimes& times, ArmWarmStarts* warm) {
  using Clock = std::chrono::steady_clock;
  const auto ms_since = [](Clock::time_point start) {
    return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
  };
  ArmPath arm;
  const PathAcceptance clear_of_statics = [&](const std::vector<Eigen::VectorXd>& waypoints) {
    const Clock::time_point check = Clock::now();
    const bool clear = world.ArmClearOfStatics(waypoints);
    times.collision_ms += ms_since(check);
    return clear;
  };
  for (HandRoll roll : {HandRoll::kToolXUp, HandRoll::kToolXDown}) {
    const Clock::time_point start = Clock::now();
    WarmStarts* roll_warm = warm ? &warm->by_roll[roll == HandRoll::kToolXUp ? 0 : 1] : nullptr;
    arm.path = PlanHandPath(env, ToolPoseOfHand(X_WH_start, z, roll), segments, env.HomeConfiguration(),
                            clear_of_statics, env.options().ik_attempts, roll_warm);
    times.ik_ms += ms_since(start);
    arm.reached = arm.reached || arm.path.Succeeded();
    if (arm.path.Succeeded() && arm.path.accepted) break;
  }
  if (arm.path.Succeeded() && arm.path.accepted) {
    // Only the path that is kept pays for the full check (avoidVol and the penetrated objects).
    const Clock::time_point check = Clock::now();
    arm.contacts = world.ArmAlong(arm.path.waypoints);
    times.collision_ms += ms_since(check);
  } else {
    arm.contacts.static_hit = arm.reached;
  }
  return arm;
}

std::vector<TimedConfiguration> Timed(const ActionEnvironment& env, const std::vector<Eigen::VectorXd>& waypoints,
                                      double start_time) {
  std::vector<TimedConfiguration> timed;
  const Eigen::VectorXd& velocity = env.arm().chain().MaxVelocity();
  const double fraction = env.options().speed_fraction;
  double time = start_time;
  for (std::size_t k = 0; k < waypoints.size(); ++k) {
    if (k > 0) {
      double step = 0;
      for (int i = 0; i < velocity.size(); ++i) {
        const double v = velocity[i] > 0 ? velocity[i] : 1.0;
        step = std::max(step, std::abs(waypoints[k][i] - waypoints[k - 1][i]) / (fraction * v));
      }
      time += step;
    }
    timed.push_back({time, waypoints[k]});
  }
  return timed;
}

}  // namespace pushgrasp::planner
