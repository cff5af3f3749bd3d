#pragma once
/// The independent re-check of an action's postconditions (paper, eq. 1): whatever the search did,
/// VerifyAction re-derives from the action's parameters and trajectory alone, with its own capture
/// regions, its own goal region (built whole) and its own dense collision checks:
///  - push-grasps: U, expressed in the hand frame at the recorded start, lies inside C(a, d); the
///    trajectory's push stage moves the tool along the recorded hand line;
///  - nu's last region (re-derived: the in-hand region at the end of the push for push-grasps)
///    lies inside G = StablePoses - NGR (GoalRegionInner, CertainlyInside);
///  - Volume(robot, tau) is free of avoidVol and of the static scene (the arm's meshes at its own
///    dense configurations, optionally against the brute-force oracle; the hand's pushing profile
///    swept over the push, 2.5D), and Volume(o, nu) is free of avoidVol (nu re-derived).
/// The tests call it on every action the library returns.

#include <string>
#include <vector>

#include "planner/actions/action.hpp"
#include "planner/actions/environment.hpp"

namespace pushgrasp::planner {

struct Verification {
  std::vector<std::string> problems;  ///< empty: both postconditions hold
  bool Ok() const { return problems.empty(); }
};

struct VerifyOptions {
  /// Decide every arm configuration with CollisionWorld's brute-force oracle instead of its
  /// culled query (slow: for tests on small scenes).
  bool brute_force = false;
};

Verification VerifyAction(const ActionEnvironment& env, const Action& action, const GoalSpec& goal,
                          const regions::WorkspaceVolume& avoid, const VerifyOptions& options = {});

}  // namespace pushgrasp::planner
